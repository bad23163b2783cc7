"""Bad input raises ValueError (or TypeError for shapes and types) with the CLI's message;
a Rust panic becomes a RuntimeError and the interpreter lives on."""

import numpy as np
import pytest

import suspopt

W = list(suspopt.W)


def with_value(k, v):
    d = W.copy()
    d[k] = v
    return [d]


@pytest.mark.parametrize("bad, field", [
    (with_value(0, float("nan")), "k_front"),
    (with_value(1, -5.0), "k_rear"),
    (with_value(2, float("inf")), "c_front"),
    (with_value(5, 0.0), "c_seat"),
])
def test_non_physical_designs_are_value_errors_naming_the_field(bad, field):
    with pytest.raises(ValueError, match=f"X\\[0\\].*{field}"):
        suspopt.evaluate(bad)


@pytest.mark.parametrize("bad", [[[1.0, 2.0, 3.0]], np.zeros((2, 7)), np.zeros((2, 3, 6)), "abc", [["a"] * 6]])
def test_wrong_shapes_and_types_are_type_errors(bad):
    with pytest.raises(TypeError):
        suspopt.evaluate(bad)


@pytest.mark.parametrize("call, match", [
    (lambda: suspopt.evaluate([W], road="nowhere.csv"), "nowhere.csv"),
    (lambda: suspopt.evaluate([W], road="iso8608:C"), "stochastic"),
    (lambda: suspopt.evaluate([W], speed=-3.0), "speed"),
    (lambda: suspopt.evaluate([W], vehicle={"sprung_mass": -1.0}), "sprung_mass"),
    (lambda: suspopt.evaluate([W], vehicle={"mass": 1.0}), "mass"),
    (lambda: suspopt.stochastic([W], road_class="Q"), 'road_class = "Q"'),
    (lambda: suspopt.stochastic([W], band=(10.0, 1.0)), "band"),
    (lambda: suspopt.stochastic([W], gd0=-1.0), "gd0 = -1"),
    (lambda: suspopt.simulate("w", sample=0.0), "sample"),
    (lambda: suspopt.simulate("x"), "unknown design"),
    (lambda: suspopt.optimize(["SA", "XX"], pop=8, generations=1), "XX"),
    (lambda: suspopt.optimize(["SA", "TF"], pop=2, generations=1), "pop = 2: expected 4 to"),
    (lambda: suspopt.optimize(["SA@max", "TF"], pop=8, generations=1), "no scenarios"),
    (lambda: suspopt.optimize(["SA", "TF"], bounds={"k_front": (9e4, 8e4)}, pop=8, generations=1), "k_front"),
])
def test_bad_settings_are_value_errors_with_the_clis_message(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_a_rust_panic_is_a_runtime_error_and_the_interpreter_survives():
    with pytest.raises(RuntimeError, match="panic"):
        suspopt._core._check_panic_guard()
    assert suspopt.evaluate([W]).shape == (1, 7)
