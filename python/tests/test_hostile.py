"""Hostile input to the Python package: values reach Rust typed, never as TOML text, and
every bad one is refused with a message naming the keyword (ValueError, or TypeError for a
value of the wrong type); a long call stops on Ctrl-C."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import suspopt

W = list(suspopt.W)


@pytest.mark.parametrize("vehicle", [
    {"seat_mass = 5.0 #": 1},
    {"sprung_mass = 3000.0\n[road]\nheight = 0.9\n#": 1},
    {"sprung_mass": 2160.0, "]\n[bounds]\nk_front = { lower = 1.0 }\n#": 1.0},
])
def test_dict_keys_are_keys_not_toml_text(vehicle):
    """Regression: keys were pasted into TOML text, so a key could set other keys."""
    with pytest.raises(ValueError, match="unknown vehicle key"):
        suspopt.evaluate([W], vehicle=vehicle)


def test_bounds_keys_are_design_variables_not_toml_text():
    pytest.importorskip("pymoo")
    with pytest.raises(ValueError, match="unknown design variable"):
        suspopt.Problem(bounds={"k_front = { lower = 1000.0, upper = 2000.0 }\n#": (1, 2)})
    with pytest.raises(ValueError, match="unknown design variable"):
        suspopt.default_bounds(bounds={"k_front = 1\n#": (1, 2)})


@pytest.mark.parametrize("call, error, match", [
    (lambda: suspopt.evaluate([W], speed=True), TypeError, "speed = True"),
    (lambda: suspopt.evaluate([W], speed="20"), TypeError, "speed"),
    (lambda: suspopt.evaluate([W], speed=float("nan")), ValueError, "speed = NaN"),
    (lambda: suspopt.evaluate([W], vehicle={"sprung_mass": True}), TypeError, "sprung_mass"),
    (lambda: suspopt.evaluate([W], vehicle={"sprung_mass": "2160"}), TypeError, "sprung_mass"),
    (lambda: suspopt.evaluate([W], vehicle=[("sprung_mass", 1.0)]), TypeError, "vehicle"),
    (lambda: suspopt.evaluate([W], vehicle={1: 2.0}), TypeError, "key"),
    (lambda: suspopt.stochastic([W], band=[1]), ValueError, "band"),
    (lambda: suspopt.stochastic([W], band="x"), TypeError, "band"),
    (lambda: suspopt.stochastic([W], band=(1.0, float("inf"))), ValueError, "band"),
    (lambda: suspopt.stochastic([W], coherence=3), TypeError, "coherence"),
    (lambda: suspopt.stochastic([W], coherence="partial"), ValueError, "coherence"),
    (lambda: suspopt.stochastic([W], waviness=0.0), ValueError, "waviness"),
    (lambda: suspopt.default_bounds(bounds={"k_front": (1.0,)}), ValueError, "k_front"),
    (lambda: suspopt.default_bounds(bounds={"k_front": "ab"}), TypeError, "k_front"),
    (lambda: suspopt.optimize(["SA", "TF"], pop=40.5, generations=1), TypeError, "pop"),
    (lambda: suspopt.optimize(["SA", "TF"], pop=True, generations=1), TypeError, "pop"),
    (lambda: suspopt.optimize(["SA", "TF"], seed=-1, generations=1), ValueError, "seed"),
    (lambda: suspopt.optimize(["SA", "TF"], scheme="fast", generations=1), ValueError, "scheme"),
    (lambda: suspopt.optimize(["SA", "TF"], partitions=4, pop=8, generations=1), ValueError, "partitions"),
    (lambda: suspopt.optimize("SA,TF", generations=1), ValueError, "SA,TF"),
    (lambda: suspopt.optimize([1, 2], generations=1), TypeError, "objectives"),
    (lambda: suspopt.optimize(["SA@step", "SA"], pop=8, generations=1), ValueError, "same objective"),
    (lambda: suspopt.simulate("w", sample=1e307), ValueError, "sample"),
    (lambda: suspopt.simulate("w", sample=1e9), ValueError, "sample"),
    (lambda: suspopt.simulate("w", duration=1e308), ValueError, "duration"),
    (lambda: suspopt.simulate("w", comfort="yes"), TypeError, "comfort"),
    (lambda: suspopt.evaluate([W], vehicle={"seat_lateral_offset": 5.0}), ValueError, "seat_lateral_offset"),
    (lambda: suspopt.evaluate([W], vehicle={"seat_longitudinal_offset": -9.0}), ValueError, "seat_longitudinal"),
])
def test_bad_keyword_values_are_refused_naming_the_keyword(call, error, match):
    start = time.monotonic()
    with pytest.raises(error, match=match):
        call()
    assert time.monotonic() - start < 10


def test_an_empty_objective_list_is_refused_not_silently_sa_tf():
    pytest.importorskip("pymoo")
    with pytest.raises(ValueError, match="objectives: 0 given"):
        suspopt.Problem([])
    with pytest.raises(ValueError, match="objectives: 0 given"):
        suspopt.optimize([], generations=1)


def test_nan_designs_given_to_the_problem_are_refused_not_scored():
    """Regression: a NaN design came back as F = 0, G = 1 (unmeasurable)."""
    pytest.importorskip("pymoo")
    p = suspopt.Problem(["SA", "TF"])
    X = np.array([W, W])
    X[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"X\[1\].*k_front"):
        p.batch(X)


def test_numpy_scalars_are_numbers():
    """Regression: gd0=np.float64(1e-4) was pasted into a road string as its repr."""
    ref = suspopt.stochastic([W], gd0=1e-4)["aw_SA"]
    assert np.array_equal(suspopt.stochastic([W], gd0=np.float64(1e-4))["aw_SA"], ref)
    f32 = suspopt.stochastic([W], gd0=np.float32(1e-4))["aw_SA"]
    assert np.array_equal(f32, suspopt.stochastic([W], gd0=float(np.float32(1e-4)))["aw_SA"])
    assert np.array_equal(suspopt.evaluate([W], speed=np.float64(20.0)), suspopt.evaluate([W]))
    r = suspopt.optimize(["SA", "TF"], pop=np.int64(8), generations=np.int32(2), seed=np.uint8(3))
    assert r.seed == 3


def test_ctrl_c_stops_a_long_evaluation_within_a_second():
    """Regression: a 10⁶-design call raised KeyboardInterrupt only when it had finished."""
    X = np.tile(np.array(W), (1_000_000, 1))
    fired = []

    def interrupt():
        fired.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.5, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            suspopt.evaluate(X)
        stopped = time.monotonic()
    finally:
        timer.cancel()
    assert fired and stopped - fired[0] < 1.0, f"stopped {stopped - fired[0]:.2f} s after Ctrl-C"
