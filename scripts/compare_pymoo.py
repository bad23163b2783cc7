#!/usr/bin/env python3
"""Compares moea with pymoo on this machine, both measured in the same run.

    python3 scripts/compare_pymoo.py nsga2-speed     # NSGA-II on ZDT1, 100 x 250: wall times
    python3 scripts/compare_pymoo.py nsga3-igd       # NSGA-III on DTLZ1-4: median IGD (issue 10)
    python3 scripts/compare_pymoo.py nsga3-spread [N] # DTLZ4 over N seeds (default 100, ~35 min)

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


# Deb & Jain's settings (their Table I-III): problem, objectives, partitions, generations.
NSGA3_CASES = [
    ("dtlz1", 3, 12, 400),
    ("dtlz2", 3, 12, 250),
    ("dtlz2", 5, 6, 350),
    ("dtlz4", 3, 12, 600),
]


def read_front(path):
    import numpy as np

    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def nsga3_runs(name, m, p, gens, seeds, tmp):
    """Runs moea's and pymoo's NSGA-III on one DTLZ case for each seed with Deb & Jain's
    settings and returns (k, directions, population, moea IGDs, pymoo IGDs), each IGD
    against the same analytic front (pymoo's ``pareto_front(ref_dirs)`` on the run's own
    reference directions)."""
    from pymoo.algorithms.moo.nsga3 import NSGA3
    from pymoo.indicators.igd import IGD
    from pymoo.optimize import minimize
    from pymoo.problems import get_problem
    from pymoo.util.ref_dirs import get_reference_directions

    ref_dirs = get_reference_directions("das-dennis", m, n_partitions=p)
    pop = -(-len(ref_dirs) // 4) * 4
    # Deb & Jain's k (5 for DTLZ1, 10 otherwise), as moea's problems: pymoo's own
    # default n_var (7 and 10) would give DTLZ2 with 5 objectives only k = 6.
    k = 5 if name == "dtlz1" else 10
    problem = get_problem(name, n_var=m + k - 1, n_obj=m)
    indicator = IGD(problem.pareto_front(ref_dirs))
    ours, theirs = [], []
    for seed in seeds:
        out = tmp / f"{name}-{m}-{seed}.csv"
        subprocess.run(
            [str(SOLVE), "--algorithm", "nsga3", "--problem", name, "--objectives", str(m),
             # pymoo counts the initial population as generation 1: the same evaluations.
             "--partitions", str(p), "--pop", str(pop), "--generations", str(gens - 1),
             "--seed", str(seed), "--out", str(out)],
            check=True, capture_output=True,
        )
        ours.append(indicator(read_front(out)))
        res = minimize(problem, NSGA3(ref_dirs=ref_dirs, pop_size=pop), ("n_gen", gens),
                       seed=seed, verbose=False)
        theirs.append(indicator(res.F))
    return k, len(ref_dirs), pop, ours, theirs


def nsga3_igd(seeds=(1, 2, 3, 4, 5)):
    """Median IGD over five seeds of moea's and pymoo's NSGA-III (``nsga3_runs``)."""
    import tempfile

    build_solve()
    print(f"NSGA-III, median IGD over seeds {list(seeds)} (pymoo {__import__('pymoo').__version__})")
    print("| problem | M | variables | directions | population | generations | moea IGD (median) | pymoo IGD (median) | moea / pymoo |")
    print("|---|---|---|---|---|---|---|---|---|")
    tmp = Path(tempfile.mkdtemp())
    for name, m, p, gens in NSGA3_CASES:
        k, n_dirs, pop, ours, theirs = nsga3_runs(name, m, p, gens, seeds, tmp)
        mo, mt = statistics.median(ours), statistics.median(theirs)
        print(f"| {name.upper()} | {m} | {m + k - 1} | {n_dirs} | {pop} | {gens} | {mo:.3e} | {mt:.3e} | {mo / mt:.3f} |")
        sys.stdout.flush()
        print(f"    moea  {', '.join(f'{v:.3e}' for v in ours)}", file=sys.stderr)
        print(f"    pymoo {', '.join(f'{v:.3e}' for v in theirs)}", file=sys.stderr)


def nsga3_spread(n_seeds=100):
    """DTLZ4 (3 objectives, 600 generations) over seeds 1..N for both: the medians, the
    quartiles, how many runs lost part of the front (IGD > 0.1), a Mann-Whitney rank test
    of the two samples and the ratio of 5-seed medians over disjoint blocks of seeds, which
    shows how much a 5-seed median of this heavy-tailed IGD moves by chance."""
    import tempfile

    build_solve()
    gens = 600
    _, _, _, ours, theirs = nsga3_runs(
        "dtlz4", 3, 12, gens, range(1, n_seeds + 1), Path(tempfile.mkdtemp())
    )
    # Mann-Whitney U with the normal approximation (no ties in practice).
    u = sum((a < b) + 0.5 * (a == b) for a in ours for b in theirs)
    n1, n2 = len(ours), len(theirs)
    z = (u - n1 * n2 / 2) / (n1 * n2 * (n1 + n2 + 1) / 12) ** 0.5
    from math import erf, sqrt

    p_value = 2 * (1 - 0.5 * (1 + erf(abs(z) / sqrt(2))))
    q = lambda v: ", ".join(f"{x:.3e}" for x in statistics.quantiles(v, n=4))  # noqa: E731
    print(f"DTLZ4, 3 objectives, {gens} generations, seeds 1-{n_seeds}")
    print(f"  moea : median {statistics.median(ours):.3e}, quartiles {q(ours)}, "
          f"{sum(v > 0.1 for v in ours)} runs with IGD > 0.1")
    print(f"  pymoo: median {statistics.median(theirs):.3e}, quartiles {q(theirs)}, "
          f"{sum(v > 0.1 for v in theirs)} runs with IGD > 0.1")
    print(f"  ratio of medians {statistics.median(ours) / statistics.median(theirs):.3f}; "
          f"Mann-Whitney z = {z:.2f}, two-sided p = {p_value:.2f}")
    blocks = [statistics.median(ours[i:i + 5]) / statistics.median(theirs[i:i + 5])
              for i in range(0, n_seeds - 4, 5)]
    print(f"  5-seed median ratios over disjoint blocks: {', '.join(f'{r:.2f}' for r in blocks)}")
    print(f"  blocks within 10 %: {sum(r <= 1.1 for r in blocks)} of {len(blocks)}")
    # The same criterion for pymoo against itself, over all ordered pairs of its blocks.
    own = [statistics.median(theirs[i:i + 5]) for i in range(0, n_seeds - 4, 5)]
    pairs = [a / b for i, a in enumerate(own) for j, b in enumerate(own) if i != j]
    if pairs:
        print(f"  pymoo against itself: ordered block pairs within 10 %: "
              f"{sum(r <= 1.1 for r in pairs) / len(pairs):.0%}")
    import random

    rng = random.Random(1)
    boot = sorted(
        statistics.median(rng.choices(ours, k=n1)) / statistics.median(rng.choices(theirs, k=n2))
        for _ in range(10000)
    )
    print(f"  bootstrap 95 % interval of the ratio of medians: {boot[250]:.2f}-{boot[9750]:.2f}")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "nsga2-speed"
    if what == "nsga3-spread":
        nsga3_spread(int(sys.argv[2]) if len(sys.argv) > 2 else 100)
    else:
        {"nsga2-speed": nsga2_speed, "nsga3-igd": nsga3_igd}[what]()
