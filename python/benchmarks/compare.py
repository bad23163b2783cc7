#!/usr/bin/env python3
"""The Python package's benchmarks, measured in one run (BENCHMARKS.md):

    python python/benchmarks/compare.py

1. `suspopt.evaluate` on 10 000 designs against the same Rust batch timed in Rust
   (`cargo run --release -p suspopt --example batch_evaluate`): the overhead of Python.
2. Against a plain numpy implementation of the same model (`numpy_model.py`).
3. A whole pymoo `minimize` with `suspopt.Problem` against the same with a numpy problem.

Needs the package installed (`pip install ./python`), pymoo, and cargo. Medians of
repeated runs: this machine is shared and noisy.
"""

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import suspopt

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
import numpy_model  # noqa: E402


def median_time(f, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times), times


def main():
    b = suspopt.default_bounds()
    X = b[:, 0] + np.random.default_rng(1).random((10_000, 6)) * (b[:, 1] - b[:, 0])
    path = Path(tempfile.mkdtemp()) / "designs.csv"
    np.savetxt(path, X, delimiter=",", header=",".join(suspopt.DESIGN_VARIABLES), comments="", fmt="%.17g")
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "suspopt", "--example", "batch_evaluate"], cwd=ROOT, check=True)
    rust = []
    py = []
    for _ in range(5):  # alternate the two, as the machine drifts
        out = subprocess.run([str(ROOT / "target/release/examples/batch_evaluate"), str(path), "3"], capture_output=True, text=True, check=True)
        rust.append(float(out.stdout) / 1e3)
        py.append(median_time(lambda: suspopt.evaluate(X), 3)[0])
    r, p = statistics.median(rust), statistics.median(py)
    print("1. 10 000 designs on the step road, both cores")
    print(f"   Rust batch (batch_evaluate): median {1e3 * r:.1f} ms {sorted(round(1e3 * v, 1) for v in rust)}")
    print(f"   suspopt.evaluate (Python):   median {1e3 * p:.1f} ms {sorted(round(1e3 * v, 1) for v in py)}")
    print(f"   overhead {100 * (p / r - 1):+.1f} %")
    n_np = 500
    t_np, _ = median_time(lambda: numpy_model.metrics(X[:n_np]), 3)
    per_np, per_ours = t_np / n_np, p / len(X)
    err = np.max(np.abs(numpy_model.metrics(X[:50]) / suspopt.evaluate(X[:50]) - 1))
    print(f"2. numpy model (1 ms samples, ZOH, vectorised over {n_np} designs): {1e3 * per_np:.2f} ms per design "
          f"vs suspopt {1e6 * per_ours:.1f} µs: suspopt is {per_np / per_ours:.0f}x faster; "
          f"the numpy metrics differ from the exact ones by up to {100 * err:.2f} %")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    class NumpyProblem(Problem):
        def __init__(self):
            super().__init__(n_var=6, n_obj=2, xl=b[:, 0], xu=b[:, 1])

        def _evaluate(self, x, out, *args, **kwargs):
            m = numpy_model.metrics(x)
            out["F"] = m[:, [0, 3]]

    run = lambda prob: minimize(prob, NSGA2(pop_size=40), ("n_gen", 25), seed=1, verbose=False)
    t_ours, _ = median_time(lambda: run(suspopt.Problem(["SA", "TF"])), 3)
    t_numpy, _ = median_time(lambda: run(NumpyProblem()), 1)
    print(f"3. pymoo NSGA-II, 40 x 25 on SA, TF: with suspopt.Problem {t_ours:.2f} s, with the numpy problem "
          f"{t_numpy:.1f} s ({t_numpy / t_ours:.0f}x)")


if __name__ == "__main__":
    main()
