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
    with pytest.raises(ValueError, match="has no vehicle parameter"):
        suspopt.evaluate([W], vehicle=vehicle)


def test_bounds_keys_are_design_variables_not_toml_text():
    pytest.importorskip("pymoo")
    with pytest.raises(ValueError, match="has no parameter"):
        suspopt.Problem(bounds={"k_front = { lower = 1000.0, upper = 2000.0 }\n#": (1, 2)})
    with pytest.raises(ValueError, match="has no parameter"):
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


# ---- Second hostile sweep (/work/sweep2/REPORT.md items 4, 19–24, 28) ----

def test_more_rows_than_the_limit_are_refused_before_anything_is_allocated():
    """Sweep 2, item 4: 10⁸ broadcast rows were copied (4.8 GB) and evaluated for minutes."""
    X = np.broadcast_to(np.array(W), (10**8, 6))
    start = time.monotonic()
    for call in (suspopt.evaluate, suspopt.stochastic):
        with pytest.raises(ValueError, match=r"X has 100000000 rows: expected at most 10000000"):
            call(X)
    assert suspopt.MAX_DESIGNS == 10**7
    assert time.monotonic() - start < 5


NP_BOOLS = [np.True_, np.False_, np.bool_(1)]
COMPLEX = [np.complex128(20 + 5j), np.complex64(20), 20 + 0j, np.array(20 + 1j)]


@pytest.mark.parametrize("value", NP_BOOLS + COMPLEX, ids=repr)
@pytest.mark.parametrize("field, call", [
    ("speed", lambda v: suspopt.evaluate([W], speed=v)),
    ("speed", lambda v: suspopt.stochastic([W], speed=v)),
    ("waviness", lambda v: suspopt.stochastic([W], waviness=v)),
    ("gd0", lambda v: suspopt.stochastic([W], gd0=v)),
    ("band", lambda v: suspopt.stochastic([W], band=(v, 10.0))),
    ("sample", lambda v: suspopt.simulate("w", sample=v)),
    ("duration", lambda v: suspopt.simulate("w", duration=v)),
    ("tyre_damping", lambda v: suspopt.evaluate([W], vehicle={"tyre_damping": v})),
    ("sprung_mass", lambda v: suspopt.modes("w", vehicle={"sprung_mass": v})),
    ("k_front", lambda v: suspopt.default_bounds(bounds={"k_front": (v, 9e4)})),
    ("speed", lambda v: suspopt.optimize(["SA", "TF"], speed=v, pop=8, generations=1)),
])
def test_numpy_bools_and_complex_numbers_are_not_real_numbers(field, call, value):
    """Sweep 2, item 19: np.True_ ran as 1 m/s; complex values lost their imaginary part."""
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ComplexWarning is not a refusal
        with pytest.raises(TypeError, match=f"{field}.*expected a real number"):
            call(value)


def test_a_problem_refuses_a_numpy_bool_speed():
    pytest.importorskip("pymoo")
    with pytest.raises(TypeError, match="speed = .*expected a real number"):
        suspopt.Problem(["SA", "TF"], speed=np.True_)


@pytest.mark.parametrize("field", ["pop", "generations", "seed", "partitions"])
@pytest.mark.parametrize("value", [np.True_, np.array([8]), np.array([8, 9]), np.float64(8.0)], ids=repr)
def test_whole_number_keywords_name_the_keyword(field, value):
    """Sweep 2, item 28: np.array([8]) gave numpy's own message."""
    with pytest.raises(TypeError, match=f"{field} = .*expected a whole number"):
        suspopt.optimize(["SA", "PA", "TF"], **{"pop": 8, "generations": 1, field: value})


@pytest.mark.parametrize("field, expected", [
    ("pop", "4 to 10000 designs"), ("generations", "1 to 100000 generations"),
    ("seed", "0 to 9007199254740991"), ("partitions", "1 to 10000 partitions"),
])
@pytest.mark.parametrize("value", [2**200, 2**64, -2**70, -1], ids=["2**200", "2**64", "-2**70", "-1"])
def test_whole_numbers_out_of_range_are_range_errors(field, expected, value):
    """Sweep 2, item 28: 2**200 was a TypeError "expected a whole number"."""
    with pytest.raises(ValueError, match=f"{field} = .*: expected {expected}"):
        suspopt.optimize(["SA", "PA", "TF"], **{"pop": 8, "generations": 1, field: value})


@pytest.mark.parametrize("band", [b"ab", bytearray(b"ab"), {0.01, 10.0}, frozenset({0.01, 10.0}),
                                  {"a": 0.01, "b": 10.0}, "ab"], ids=repr)
@pytest.mark.parametrize("call", [
    lambda b: suspopt.stochastic([W], band=b),
    lambda b: suspopt.iri(road_class="C", band=b),
], ids=["stochastic", "iri"])
def test_band_is_a_sequence_not_text_a_set_or_a_dict(call, band):
    """Sweep 2, item 20: b'ab' became the band 97–98 cycles/m, a set was reordered."""
    with pytest.raises(TypeError, match=r"band = .*expected two numbers \(lower, upper\)"):
        call(band)


@pytest.mark.parametrize("entry", [b"ab", {80000.0, 90000.0}], ids=repr)
def test_a_bounds_entry_is_not_bytes_or_a_set(entry):
    with pytest.raises(TypeError, match=r'bounds\["k_front"\] = .*expected two numbers'):
        suspopt.default_bounds(bounds={"k_front": entry})


@pytest.mark.parametrize("call", [
    lambda X: suspopt.evaluate(X),
    lambda X: suspopt.stochastic(X),
    lambda X: suspopt.evaluate({n: X[:, k] for k, n in enumerate(suspopt.DESIGN_VARIABLES)}),
    lambda X: suspopt.modes(X[0]),
], ids=["evaluate", "stochastic", "columns", "modes"])
def test_masked_entries_are_refused_not_evaluated_as_given(call):
    """Sweep 2, item 21: the value under the mask was used."""
    X = np.ma.masked_array([W], mask=[[1, 0, 0, 0, 0, 0]])
    with pytest.raises(ValueError, match=r"(X|design) has 1 masked entr"):
        call(X)
    # Nothing masked: the values are the values.
    assert np.array_equal(suspopt.evaluate(np.ma.masked_array([W])), suspopt.evaluate([W]))


def test_a_problem_refuses_masked_entries():
    pytest.importorskip("pymoo")
    p = suspopt.Problem(["SA", "TF"])
    with pytest.raises(ValueError, match="X has 1 masked entr"):
        p.batch(np.ma.masked_array([W], mask=[[0, 0, 0, 0, 0, 1]]))


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(height=[0.0, np.nan]), ValueError, "height.*not finite"),
    (dict(height=[0.0, np.inf]), ValueError, "height.*not finite"),
    (dict(left=[0.0, 0.1], right=[0.0, -np.inf]), ValueError, "right.*not finite"),
    (dict(height=[0.0, 0.1], left=[0.0, 0.1], right=[0.0, 0.1]), TypeError, "not both"),
    (dict(height=[0.0, 0.1], left=[0.0, 0.1]), TypeError, "not both"),
    (dict(left=[0.0, 0.1]), TypeError, "left and right"),
    (dict(height=["a", "b"]), TypeError, "height"),
    (dict(height=[0.0, 1j]), TypeError, "height"),
    (dict(height=np.ma.masked_array([0.0, 0.1], mask=[0, 1])), ValueError, "height has 1 masked"),
])
def test_profile_road_refuses_what_it_cannot_write(tmp_path, kwargs, error, match):
    path = tmp_path / "p.csv"
    with pytest.raises(error, match=match):
        suspopt.profile_road(str(path), [0.0, 1.0], **kwargs)
    assert not path.exists()


def test_profile_road_refuses_a_non_finite_distance(tmp_path):
    with pytest.raises(ValueError, match="distance.*not finite"):
        suspopt.profile_road(str(tmp_path / "p.csv"), [0.0, np.nan], height=[0.0, 0.1])


BUMPS = '[road]\nkind = "bumps"\n'


def cli_values(cli, tmp_path, command, *args):
    import subprocess
    out = subprocess.run([cli, command, *args], check=True, capture_output=True, text=True).stdout
    lines = out.strip().splitlines()
    return lines[0].split(","), np.array([[float(v) for v in l.split(",")] for l in lines[1:]])


def test_a_configs_road_is_used_when_no_road_is_given(cli, tmp_path):
    """Sweep 2, item 22: the default road="step" replaced the configuration's road."""
    (tmp_path / "c.toml").write_text(BUMPS)
    _, theirs = cli_values(cli, tmp_path, "evaluate", "--design", "w", "--config", str(tmp_path / "c.toml"),
                           "--format", "csv")
    ours = suspopt.evaluate([W], config=BUMPS)
    assert np.array_equal(ours, theirs[:, 6:])
    assert not np.array_equal(ours, suspopt.evaluate([W]))
    # The keyword still wins over the configuration.
    assert np.array_equal(suspopt.evaluate([W], road="step", config=BUMPS), suspopt.evaluate([W]))
    h = suspopt.simulate("w", config=BUMPS)
    assert not np.array_equal(h["SA"], suspopt.simulate("w")["SA"][: len(h["SA"])])
    out = tmp_path / "s.csv"
    import subprocess
    subprocess.run([cli, "simulate", "--design", "w", "--config", str(tmp_path / "c.toml"), "--out", str(out)],
                   check=True, capture_output=True)
    lines = [l for l in out.read_text().splitlines() if not l.startswith("#")]
    cols = lines[0].split(",")
    sa = np.array([float(l.split(",")[cols.index("SA")]) for l in lines[1:]])
    assert np.array_equal(h["SA"], sa)


def test_stochastic_uses_a_configs_random_road_and_otherwise_class_c():
    cfg = '[road]\nkind = "iso8608"\nclass = "E"\nspeed = 25.0\n'
    assert np.array_equal(suspopt.stochastic([W], config=cfg)["aw_SA"],
                          suspopt.stochastic([W], road_class="E", speed=25.0)["aw_SA"])
    assert np.array_equal(suspopt.stochastic([W])["aw_SA"],
                          suspopt.stochastic([W], road_class="C", speed=20.0, coherence="isotropic")["aw_SA"])


def test_road_class_and_gd0_together_are_refused_not_one_dropped():
    """Sweep 2, item 22: road_class was silently dropped when gd0 was given."""
    with pytest.raises(ValueError, match="road_class or gd0, not both"):
        suspopt.stochastic([W], road_class="D", gd0=1e-4)


def test_none_means_not_given_for_the_study_settings():
    """Sweep 2, item 22: None is the documented "not given": the config's value or the default."""
    cfg = "[study]\npopulation = 8\ngenerations = 2\nseed = 5\n"
    r = suspopt.optimize(["SA", "TF"], config=cfg)
    assert list(r.history["generation"]) == [0, 1, 2] and r.seed == 5
    again = suspopt.optimize(["SA", "TF"], pop=None, generations=None, seed=None, scheme=None, knee=None,
                             algorithm=None, partitions=None, config=cfg)
    assert np.array_equal(r.X, again.X)
    explicit = suspopt.optimize(["SA", "TF"], pop=8, generations=2, seed=5, scheme="sbx-pm", knee="distance",
                                algorithm="auto")
    assert np.array_equal(r.X, explicit.X) and np.array_equal(r.F, explicit.F)


@pytest.mark.parametrize("entry, lower, upper", [
    ({"lower": 80000.0}, 80000.0, 100000.0),
    ({"upper": 90000.0}, 75000.0, 90000.0),
    ({"lower": 80000.0, "upper": 90000.0}, 80000.0, 90000.0),
    ({}, 75000.0, 100000.0),
])
def test_a_bounds_entry_may_be_a_dict_of_lower_and_upper_as_in_toml(entry, lower, upper):
    """Sweep 2, item 23: a dict was iterated as a sequence of its keys."""
    b = suspopt.default_bounds(bounds={"k_front": entry})
    assert (b[0, 0], b[0, 1]) == (lower, upper)
    toml_form = ", ".join(f"{k} = {v}" for k, v in entry.items())
    assert np.array_equal(b, suspopt.default_bounds(config=f"[bounds]\nk_front = {{ {toml_form} }}\n"))


def test_a_dict_bound_keeps_the_configs_other_end():
    b = suspopt.default_bounds(bounds={"k_front": {"lower": 80000.0}},
                               config="[bounds]\nk_front = { upper = 95000.0 }\n")
    assert (b[0, 0], b[0, 1]) == (80000.0, 95000.0)


@pytest.mark.parametrize("entry, error, match", [
    ({"lower": 80000.0, "lowr": 1.0}, ValueError, r'bounds\["k_front"\]: unknown key "lowr"'),
    ({"lower": "8e4"}, TypeError, r'bounds\["k_front"\]\["lower"\] = .*expected a real number'),
    ({"lower": np.nan}, ValueError, r'bounds\["k_front"\]\["lower"\] = NaN'),
    ({"lower": 95000.0, "upper": 90000.0}, ValueError, "k_front"),
    ({1: 80000.0}, TypeError, r'bounds\["k_front"\]: the key 1 is not a str'),
])
def test_a_bad_dict_bound_names_the_entry(entry, error, match):
    with pytest.raises(error, match=match):
        suspopt.default_bounds(bounds={"k_front": entry})


@pytest.mark.parametrize("call", [
    lambda: suspopt.simulate(None), lambda: suspopt.simulate(b"w"), lambda: suspopt.modes(None),
    lambda: suspopt.modes(b"w"), lambda: suspopt.simulate(object()), lambda: suspopt.simulate([1.0, 2.0]),
])
def test_a_bad_design_names_design(call):
    """Sweep 2, item 28: simulate(None) spoke of X and its dtype."""
    with pytest.raises(TypeError, match="design"):
        call()


@pytest.mark.parametrize("client", [object(), None, "tcp://x:1"], ids=repr)
def test_a_client_that_is_not_a_client_is_a_type_error_naming_client(client):
    """Sweep 2, item 28: AttributeError from inside the dask helpers."""
    import suspopt.dask as sd
    with pytest.raises(TypeError, match="client = .*expected a distributed.Client"):
        sd.evaluate(client, [W])
    with pytest.raises(TypeError, match="client = .*expected a distributed.Client"):
        sd.stochastic(client, [W])


def test_a_problem_refuses_a_client_that_is_not_a_client():
    pytest.importorskip("pymoo")
    with pytest.raises(TypeError, match="client = .*expected a distributed.Client"):
        suspopt.Problem(["SA", "TF"], client=object())


@pytest.mark.parametrize("X", [np.ones((2, 5)), np.ones((2, 7)), np.ones((2, 3, 6)), np.ones(5)], ids=repr)
def test_a_problem_refuses_a_population_of_the_wrong_shape(X):
    """Sweep 2, item 28: pymoo's AssertionError. A shape is a TypeError, as everywhere in the package."""
    pytest.importorskip("pymoo")
    p = suspopt.Problem(["SA", "TF"])
    with pytest.raises(TypeError, match=r"X has shape .*: expected \(n, 6\)"):
        p.evaluate(X)


def test_zero_rows_give_an_empty_result_locally_and_on_dask(client):
    """Sweep 2, item 28: dask.stochastic of zero rows: "need at least one array to concatenate"."""
    import suspopt.dask as sd
    empty = np.empty((0, 6))
    local = suspopt.stochastic(empty)
    remote = sd.stochastic(client, empty)
    assert list(remote) == list(suspopt.STOCHASTIC_METRICS)
    assert all(remote[k].shape == local[k].shape == (0,) for k in remote)
    assert sd.evaluate(client, empty).shape == suspopt.evaluate(empty).shape == (0, 7)
    # Zero rows still check the keywords, as the local call does.
    with pytest.raises(ValueError, match="speed"):
        sd.stochastic(client, empty, speed=-1.0)


@pytest.mark.parametrize("call", [
    lambda: suspopt.default_bounds(bounds={"k_front\nx": (1.0, 2.0)}),
    lambda: suspopt.evaluate([W], vehicle={"sprung\nmass": 1.0}),
    lambda: suspopt.optimize(["SA", "TF"], scheme="sbx\npm", generations=1),
    lambda: suspopt.default_bounds(bounds={"k_front": {"lo\nwer": 1.0}}),
])
def test_keys_and_names_with_control_characters_are_escaped_in_one_line(call):
    """Sweep 2, item 24: a key with a newline made a two-line error."""
    with pytest.raises((ValueError, TypeError)) as e:
        call()
    assert "\n" not in str(e.value) and "\\n" in str(e.value)


def test_ctrl_c_stops_a_long_optimize_with_keyboard_interrupt():
    """Sweep 2, item 28: Ctrl-C gave PanicException "Failed to access NumPy array API capsule"
    (the first array built after the run met the pending signal) and only when the run was over."""
    import subprocess
    import sys
    code = ("import suspopt, sys\nprint('started', flush=True)\n"
            "suspopt.optimize(['SA', 'TF'], pop=200, generations=100000)\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.5)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=10)
    finally:
        p.kill()
        p.wait()
    assert p.returncode != 0
    assert "KeyboardInterrupt" in err and "PanicException" not in err, err
