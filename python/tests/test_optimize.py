"""suspopt.optimize against the CLI (bit-identical), and the pymoo Problem contract with a
short pymoo NSGA-II run against suspopt's own."""

import subprocess

import numpy as np
import pytest

import suspopt


def test_optimize_is_bit_identical_to_the_cli(cli, tmp_path):
    out = tmp_path / "o"
    subprocess.run([cli, "optimize", "--objectives", "SA,TF", "--constraint", "SD<=0.19", "--pop", "24",
                    "--generations", "8", "--seed", "3", "--quiet", "--out", str(out)], check=True)
    r = suspopt.optimize(["SA", "TF"], ["SD<=0.19"], pop=24, generations=8, seed=3)
    lines = (out / "fronts" / "SA-TF.csv").read_text().strip().splitlines()
    header = lines[0].split(",")
    rows = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    assert header[6:] == r.columns
    assert np.array_equal(rows[:, :6], r.X)
    assert np.array_equal(rows[:, 6:], r.values)
    assert list(r.points) == ["X", "Y", "Z"]
    assert r.F.shape == (len(rows), 2) and r.algorithm == "nsga2"
    assert np.all(r.values[:, r.columns.index("SD")] <= 0.19)


def test_three_objectives_run_nsga3_with_u_and_z():
    r = suspopt.optimize(["SA", "PA", "TF"], pop=24, generations=4)
    assert r.algorithm == "nsga3"
    assert list(r.points) == ["best SA", "best PA", "best TF", "U", "Z"]


def test_the_problem_contract():
    pytest.importorskip("pymoo")
    p = suspopt.Problem(["SA", "TF"], constraints=["SD<=0.17"])
    assert (p.n_var, p.n_obj, p.n_ieq_constr) == (6, 2, 2)
    assert np.array_equal(np.column_stack([p.xl, p.xu]), suspopt.default_bounds())
    X = np.vstack([suspopt.W, p.xl, p.xu])
    out = {}
    p._evaluate(X, out)
    assert out["F"].shape == (3, 2) and out["G"].shape == (3, 2)
    F = suspopt.evaluate(X)
    assert np.array_equal(out["F"], F[:, [0, 3]])
    # G ≤ 0 is feasible: SD − 0.17 (W's SD is 0.176, infeasible); the last is "measured".
    assert np.allclose(out["G"][:, 0], F[:, 5] - 0.17)
    assert out["G"][0, 0] > 0 and np.all(out["G"][:, 1] == 0)


def test_a_pymoo_nsga2_run_matches_suspopt_optimize_in_hypervolume():
    pytest.importorskip("pymoo")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.indicators.hv import HV
    from pymoo.optimize import minimize

    ours = suspopt.optimize(["SA", "TF"], pop=60, generations=79, seed=1)
    res = minimize(suspopt.Problem(["SA", "TF"]), NSGA2(pop_size=60), ("n_gen", 80), seed=1, verbose=False)
    ref = np.max(np.vstack([ours.F, res.F]), axis=0) * 1.02
    hv = HV(ref_point=ref)
    a, b = hv(ours.F), hv(res.F)
    assert abs(b / a - 1) < 0.01, f"pymoo {b} vs suspopt {a}"
