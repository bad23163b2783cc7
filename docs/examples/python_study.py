"""suspopt from Python, notebook style: evaluate W, run a pymoo study on suspopt's problem,
compare with suspopt's own NSGA-II, plot the fronts (if matplotlib is installed).

    pip install ./python pymoo          # matplotlib optional
    python docs/examples/python_study.py
"""

import numpy as np

import suspopt

# --- 1. The reference design W on the paper's step (Table 4) and on a class-C road. ---
F = suspopt.evaluate([suspopt.W])
print("W on the step:", {m: round(float(v), 4) for m, v in zip(suspopt.METRICS, F[0])})
s = suspopt.stochastic([suspopt.W], road_class="C", speed=20.0)
print("W on class C: aw_SA = %.4f m/s², av = %.4f m/s²" % (s["aw_SA"][0], s["av"][0]))

# Many designs at once: arrays in, arrays out, no Python loop (rayon inside, GIL released).
b = suspopt.default_bounds()
X = b[:, 0] + np.random.default_rng(0).random((1000, 6)) * (b[:, 1] - b[:, 0])
F = suspopt.evaluate(X)
print("1000 random designs: best SA %.3f, best TF %.0f" % (F[:, 0].min(), F[:, 3].min()))

# --- 2. A pymoo study on suspopt.Problem (F and G from one Rust call per generation). ---
from pymoo.algorithms.moo.nsga2 import NSGA2  # noqa: E402
from pymoo.optimize import minimize  # noqa: E402

res = minimize(suspopt.Problem(["SA", "TF"], constraints=["SD<=0.17"]), NSGA2(pop_size=100), ("n_gen", 100),
               seed=1, verbose=False)
print("pymoo NSGA-II: %d designs on the front" % len(res.F))

# --- 3. suspopt's own NSGA-II (the same run as `suspopt optimize`). ---
ours = suspopt.optimize(["SA", "TF"], ["SD<=0.17"], pop=100, generations=99, seed=1)
print("suspopt.optimize: %d designs; Z: SA %.4f, TF %.1f" % (len(ours.F), *ours.points["Z"][1]))

# --- 4. The fronts. ---
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.scatter(res.F[:, 0], res.F[:, 1], s=8, label="pymoo NSGA-II on suspopt.Problem")
    ax.scatter(ours.F[:, 0], ours.F[:, 1], s=8, label="suspopt.optimize")
    w = suspopt.evaluate([suspopt.W])[0]
    ax.scatter([w[0]], [w[3]], c="red", label="W")
    ax.set_xlabel("SA: max seat acceleration [m/s²]")
    ax.set_ylabel("TF: dynamic tyre force [N]")
    ax.legend()
    fig.savefig("python_study_front.png", dpi=120)
    print("wrote python_study_front.png")
except ImportError:
    print("(matplotlib not installed: no plot)")
