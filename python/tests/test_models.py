"""Models as data from Python: every family and any design variables, the same bits as the
CLI, and clear errors for what a model lacks."""

import subprocess

import numpy as np
import pytest

import suspopt

RNG = np.random.default_rng(11)


def within(bounds, n):
    b = np.asarray(bounds)
    return b[:, 0] + RNG.random((n, len(b))) * (b[:, 1] - b[:, 0])


def cli_csv(cli, tmp_path, names, X, *args):
    f = tmp_path / "d.csv"
    np.savetxt(f, X, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    out = subprocess.run([cli, "evaluate", "--designs", str(f), "--format", "csv", *args],
                         check=True, capture_output=True, text=True).stdout
    lines = out.strip().splitlines()
    return lines[0].split(","), np.array([[float(v) for v in l.split(",")] for l in lines[1:]])


def test_the_models_and_their_parameter_tables():
    assert suspopt.MODELS == ("quarter", "half", "full", "full-seat")
    q = suspopt.parameters("quarter")
    assert q["variables"] == ["k", "c"]
    assert q["peak_codes"] == ["TF", "TV", "SD", "BA"]
    assert "P_LO" in q["random_codes"] and "aw_SA" not in q["random_codes"]
    k = next(p for p in q["parameters"] if p["name"] == "k")
    assert k["section"] == "suspension" and k["default"] == 96861.0 and k["bounds"] == (75000.0, 100000.0)
    m = next(p for p in q["parameters"] if p["name"] == "sprung_mass")
    assert m["section"] == "vehicle" and m["bounds"] is None
    assert abs(m["default"] - 2160.0 * 1.156 / (2 * 2.68)) < 1e-9
    full = suspopt.parameters("full-seat")
    assert full["variables"] == list(suspopt.DESIGN_VARIABLES)
    with pytest.raises(ValueError, match="model"):
        suspopt.parameters("van")


@pytest.mark.parametrize("model", ["quarter", "half", "full"])
def test_every_model_gives_the_clis_bits(cli, tmp_path, model):
    names = suspopt.parameters(model)["variables"]
    X = within(suspopt.default_bounds(model=model), 12)
    cfg = tmp_path / "m.toml"
    cfg.write_text(f'[vehicle]\nmodel = "{model}"\n')
    for road in ["bumps-low", "iso8608:C"]:
        header, theirs = cli_csv(cli, tmp_path, names, X, "--config", str(cfg), "--road", road)
        if road.startswith("iso"):
            ours = suspopt.stochastic(X, model=model, road_class="C")
            assert list(ours) == header[len(names):]
            for k, code in enumerate(ours):
                assert np.array_equal(ours[code], theirs[:, len(names) + k]), code
        else:
            ours = suspopt.evaluate(X, model=model, road=road)
            assert header[len(names):] == suspopt.parameters(model)["peak_codes"]
            assert np.array_equal(ours, theirs[:, len(names):])


def test_any_variables_in_any_order_are_xs_columns(cli, tmp_path):
    names = ["c_front", "b_front", "k_arb_front"]
    X = within(suspopt.default_bounds(variables=names), 8)
    ours = suspopt.evaluate(X, variables=names, road="bumps-low")
    swapped = suspopt.evaluate(X[:, ::-1], variables=names[::-1], road="bumps-low")
    assert np.array_equal(ours, swapped)
    header, theirs = cli_csv(cli, tmp_path, names, X, "--variables", ",".join(names), "--road", "bumps-low")
    assert header[:3] == names and np.array_equal(ours, theirs[:, 3:])
    # An anti-roll bar rolls the paper's car (its seat sits off the centre line).
    assert not np.array_equal(ours[0], suspopt.evaluate(X[:1] * [1, 1, 0], variables=names, road="bumps-low")[0])


def test_single_designs_studies_and_problems_take_the_model():
    assert len(suspopt.modes(model="quarter")) == 2
    h = suspopt.simulate(model="half", road="bumps-low")
    assert "BA" in h and "theta" in h and "SA" not in h
    r = suspopt.optimize(("BA", "SD"), model="quarter", road="bumps-low", pop=8, generations=2)
    assert r.X.shape[1] == 2 and r.columns == ["TF", "TV", "SD", "BA"]
    pymoo = pytest.importorskip("pymoo")
    assert pymoo
    p = suspopt.Problem(["BA", "SD"], model="quarter", road="bumps-low")
    assert p.n_var == 2 and np.array_equal(p.xl, [75000.0, 875.0])
    out = p.evaluate(np.array([[80000.0, 2000.0]]), return_values_of=["F"])
    assert out.shape == (1, 2)


@pytest.mark.parametrize("call,error,match", [
    (lambda: suspopt.evaluate([[1.0, 2.0]], model="van"), ValueError, "model"),
    (lambda: suspopt.evaluate([[1.0]], model="quarter", variables=["k_seat"]), ValueError, "k_seat"),
    (lambda: suspopt.evaluate([[1.0]], model="quarter", variables="k"), ValueError, "list"),
    (lambda: suspopt.evaluate([[8e4, 2e3, 1.0]], model="quarter"), TypeError, r"\(n, 2\)"),
    (lambda: suspopt.evaluate([[8e4, -1.0]], model="quarter", variables=["k", "b"]), ValueError, "b"),
    (lambda: suspopt.default_bounds(variables=["sprung_mass"]), ValueError, "bounds.sprung_mass"),
    (lambda: suspopt.default_bounds(variables=["k_front", "k_front"]), ValueError, "twice"),
    (lambda: suspopt.optimize(("SA", "TF"), model="quarter", pop=8, generations=1), ValueError, "model quarter"),
])
def test_what_a_model_lacks_is_a_clear_error(call, error, match):
    with pytest.raises(error, match=match):
        call()
