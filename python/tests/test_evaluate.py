"""Evaluation from Python against the CLI (same bits) and against the paper's Table 4."""

import subprocess

import numpy as np
import pytest

import suspopt

RNG = np.random.default_rng(7)


def random_designs(n):
    b = suspopt.default_bounds()
    return b[:, 0] + RNG.random((n, 6)) * (b[:, 1] - b[:, 0])


def cli_csv(cli, X, tmp_path, *args):
    f = tmp_path / "d.csv"
    np.savetxt(f, X, delimiter=",", header=",".join(suspopt.DESIGN_VARIABLES), comments="", fmt="%.17g")
    out = subprocess.run([cli, "evaluate", "--designs", str(f), "--format", "csv", *args],
                         check=True, capture_output=True, text=True).stdout
    lines = out.strip().splitlines()
    return lines[0].split(","), np.array([[float(v) for v in l.split(",")] for l in lines[1:]])


def test_design_w_reproduces_table_4():
    F = suspopt.evaluate([suspopt.W])
    paper = [5.2357, 2.9651, 5.4345, 39246.0, 6.4914, 0.1760]
    assert np.allclose(F[0, :6], paper, rtol=3.5e-3)
    assert F.shape == (1, 7) and F.dtype == np.float64


@pytest.mark.parametrize("road", ["step", "bumps-low", "bumps-high"])
def test_the_same_designs_give_the_same_bits_as_the_cli(cli, tmp_path, road):
    X = np.vstack([suspopt.W, random_designs(40)])
    header, theirs = cli_csv(cli, X, tmp_path, "--road", road)
    ours = suspopt.evaluate(X, road=road)
    assert header[6:] == list(suspopt.METRICS)
    assert np.array_equal(theirs[:, :6], X)
    assert np.array_equal(ours, theirs[:, 6:]), "not bit-identical to suspopt evaluate --format csv"


def test_stochastic_metrics_equal_the_cli(cli, tmp_path):
    X = np.vstack([suspopt.W, random_designs(10)])
    header, theirs = cli_csv(cli, X, tmp_path, "--road", "iso8608:C")
    ours = suspopt.stochastic(X, road_class="C", speed=20.0)
    assert header[6:] == list(suspopt.STOCHASTIC_METRICS)
    for k, code in enumerate(suspopt.STOCHASTIC_METRICS):
        assert np.array_equal(ours[code], theirs[:, 6 + k]), code
    assert abs(ours["aw_SA"][0] - 1.0307) < 1e-4


def test_named_columns_vehicle_overrides_and_profiles(tmp_path):
    X = {n: [v] for n, v in zip(suspopt.DESIGN_VARIABLES, suspopt.W)}
    assert np.array_equal(suspopt.evaluate(X), suspopt.evaluate([suspopt.W]))
    heavy = suspopt.evaluate([suspopt.W], vehicle={"sprung_mass": 2460.0})
    assert not np.array_equal(heavy, suspopt.evaluate([suspopt.W]))
    # A profile from arrays: the step as a polyline with a 10 cm ramp equals the ramped step.
    path = suspopt.profile_road(str(tmp_path / "p.csv"), [0.0, 1.0, 1.1, 50.0], height=[0, 0, 0.05, 0.05])
    F = suspopt.evaluate([suspopt.W], road=path)
    assert F.shape == (1, 7) and np.all(np.isfinite(F))


def test_simulate_and_modes():
    h = suspopt.simulate("w", road="bumps-low", comfort=True)
    assert {"time", "SA", "TF1", "SD4", "SA_Wk"} <= set(h)
    assert np.isclose(h["time"][1] - h["time"][0], 1e-3)
    # The sampled seat acceleration never exceeds the exact continuous-time peak.
    peak = suspopt.evaluate([suspopt.W], road="bumps-low")[0, 0]
    assert np.max(np.abs(h["SA"])) <= peak * (1 + 1e-9)
    m = suspopt.modes("w")
    assert len(m) == 8 and m[0]["label"] == "heave"


def test_iri_equals_the_cli(cli, tmp_path):
    road = tmp_path / "road.csv"
    subprocess.run([cli, "road", "--class", "C", "--length", "300", "--seed", "4", "--out", str(road)], check=True,
                   capture_output=True)
    out = subprocess.run([cli, "iri", "--road", str(road)], check=True, capture_output=True, text=True).stdout
    theirs = {t: float(v) for t, v in (l.split(",") for l in out.strip().splitlines()[1:])}
    assert suspopt.iri(road=str(road)) == theirs
    c = suspopt.iri(road_class="C")
    assert list(c) == ["spectrum"] and abs(c["spectrum"] - 8.6903) < 1e-4
    assert suspopt.iri(road="iso8608:C") == c
    with pytest.raises(ValueError, match="road: the IRI is of a sampled profile"):
        suspopt.iri(road="step")
