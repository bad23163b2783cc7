"""A robust-design sweep on Dask: 25 000 random designs × 4 load cases and speeds =
100 000 exact evaluations, spread over a cluster in chunks, then the designs whose worst
case is best.

    pip install ./python "dask[distributed]"
    python docs/examples/dask_sweep.py                      # a LocalCluster of 2 processes
    python docs/examples/dask_sweep.py tcp://scheduler:8786 # an existing scheduler

On Slurm (dask-jobqueue): cluster = SLURMCluster(cores=32, memory="16GB"); cluster.scale(jobs=8);
client = Client(cluster) — then the same calls. Every worker needs the same suspopt wheel
installed (pip install ./python in the environment the jobs use).
"""

import sys
import time

import numpy as np
from distributed import Client, LocalCluster

import suspopt
import suspopt.dask

SCENARIOS = [
    ("driver, 20 m/s", 20.0, None),
    ("driver, 30 m/s", 30.0, None),
    ("laden, 20 m/s", 20.0, {"sprung_mass": 2460.0, "pitch_inertia": 4600.0}),
    ("laden, 30 m/s", 30.0, {"sprung_mass": 2460.0, "pitch_inertia": 4600.0}),
]


def main():
    client = Client(sys.argv[1]) if len(sys.argv) > 1 else Client(LocalCluster(n_workers=2, threads_per_worker=1))
    b = suspopt.default_bounds()
    X = b[:, 0] + np.random.default_rng(42).random((25_000, 6)) * (b[:, 1] - b[:, 0])
    t = time.perf_counter()
    results = [suspopt.dask.evaluate(client, X, speed=v, vehicle=veh) for _, v, veh in SCENARIOS]
    wall = time.perf_counter() - t
    F = np.stack(results)  # scenarios × designs × metrics
    worst_sa, worst_tf = F[:, :, 0].max(axis=0), F[:, :, 3].max(axis=0)
    print(f"{F.shape[0] * F.shape[1]} evaluations in {wall:.1f} s on {len(client.nthreads())} workers")
    for k in np.argsort(worst_sa)[:3]:
        print(f"  design {k}: worst SA {worst_sa[k]:.3f} m/s², worst TF {worst_tf[k]:.0f} N")
    local = suspopt.evaluate(X[:100], speed=30.0)
    assert np.array_equal(local, F[1, :100]), "the cluster gives the local results"
    client.close()


if __name__ == "__main__":
    main()
