#!/usr/bin/env python3
"""Compares moea with pymoo on this machine, both measured in the same run.

    python3 scripts/compare_pymoo.py nsga2-speed     # NSGA-II on ZDT1, 100 x 250: wall times
    python3 scripts/compare_pymoo.py nsga3-igd       # NSGA-III on DTLZ1-4: median IGD (issue 10)

Not part of the tests. Needs pymoo from PyPI (``pip install pymoo``); builds moea's
``solve`` example with cargo. Every time is a median over repeated runs, as this machine is
shared and noisy; the ratio of two medians taken in one run is what to compare.
"""

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOLVE = ROOT / "target" / "release" / "examples" / "solve"


def build_solve():
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "moea", "--example", "solve"],
        cwd=ROOT,
        check=True,
    )


def moea_wall_ms(args):
    """Runs the solve example and returns the wall time it reports for the run itself."""
    out = subprocess.run([str(SOLVE), *args], capture_output=True, text=True, check=True).stdout
    return float(out.rsplit("wall ", 1)[1].split(" ms")[0]), out


def nsga2_speed(repeats=7):
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize
    from pymoo.problems import get_problem

    build_solve()
    problem = get_problem("zdt1")
    ours, theirs = [], []
    for r in range(repeats):
        seed = r % 5 + 1
        ms, _ = moea_wall_ms(
            ["--problem", "zdt1", "--seed", str(seed), "--pop", "100", "--generations", "250"]
        )
        ours.append(ms)
        t = time.perf_counter()
        minimize(problem, NSGA2(pop_size=100), ("n_gen", 250), seed=seed, verbose=False)
        theirs.append(1e3 * (time.perf_counter() - t))
    m_ours, m_theirs = statistics.median(ours), statistics.median(theirs)
    print("NSGA-II on ZDT1, population 100, 250 generations (25 100 evaluations)")
    print(f"  moea  (solve example): median {m_ours:8.1f} ms over {repeats} runs {sorted(round(x, 1) for x in ours)}")
    print(f"  pymoo {__import__('pymoo').__version__:>14}: median {m_theirs:8.1f} ms over {repeats} runs {sorted(round(x) for x in theirs)}")
    print(f"  moea is {m_theirs / m_ours:.1f}x faster")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "nsga2-speed"
    {"nsga2-speed": nsga2_speed}[what]()
