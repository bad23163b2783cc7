"""Scale-out on Dask (``distributed``): large batches of designs evaluated over a cluster in
chunks sized for its workers, results in input order and identical to the local call.

Point it at any cluster: ``Client(LocalCluster(n_workers=2))`` on one machine,
``Client("tcp://scheduler:8786")`` for an existing scheduler, or dask-jobqueue's
``SLURMCluster(...)`` then ``Client(cluster)`` on Slurm (docs/PYTHON.md).
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np


def check_client(client: Any) -> None:
    """A ``TypeError`` naming ``client`` unless it can submit and gather (a
    ``distributed.Client`` or one like it)."""
    if not all(callable(getattr(client, m, None)) for m in ("submit", "gather")):
        r = repr(client)
        r = r if len(r) <= 60 else f"{r[:60]}… ({len(r) - 60} more characters)"
        raise TypeError(f"client = {r}: expected a distributed.Client (with submit and gather)")


def _chunks(n: int, client: Any, chunk_size: Optional[int]) -> list:
    if chunk_size is None:
        try:
            workers = max(1, sum(client.nthreads().values()))
        except Exception:  # a client without workers yet
            workers = 1
        # A few chunks per worker thread, none too small to pay for its round trip.
        chunk_size = max(64, -(-n // (4 * workers)))
    if chunk_size < 1:
        raise ValueError(f"chunk_size = {chunk_size}: expected at least 1")
    return [(s, min(n, s + chunk_size)) for s in range(0, n, chunk_size)]


def evaluate(client: Any, X: Any, chunk_size: Optional[int] = None, **kwargs) -> np.ndarray:
    """:func:`suspopt.evaluate` of ``X`` over ``client`` (a ``distributed.Client``): the
    designs split in chunks, one task each, gathered in input order."""
    import suspopt

    check_client(client)
    _, names, _, _ = suspopt._layout(kwargs.get("vehicle"), kwargs.get("config"), kwargs.get("model"),
                                     kwargs.get("variables"))
    a = suspopt._designs(X, names=names)
    if len(a) == 0:  # no chunk: the local call, which checks the keywords and shapes the result
        return suspopt.evaluate(a, **kwargs)
    parts = [client.submit(suspopt.evaluate, a[s:e], pure=False, **kwargs) for s, e in _chunks(len(a), client, chunk_size)]
    return np.concatenate(client.gather(parts), axis=0)


def stochastic(client: Any, X: Any, chunk_size: Optional[int] = None, **kwargs) -> dict:
    """:func:`suspopt.stochastic` over ``client``, like :func:`evaluate`."""
    import suspopt

    check_client(client)
    _, names, _, codes = suspopt._layout(kwargs.get("vehicle"), kwargs.get("config"), kwargs.get("model"),
                                         kwargs.get("variables"))
    a = suspopt._designs(X, names=names)
    if len(a) == 0:
        return suspopt.stochastic(a, **kwargs)
    parts = client.gather([client.submit(suspopt.stochastic, a[s:e], pure=False, **kwargs)
                           for s, e in _chunks(len(a), client, chunk_size)])
    return {k: np.concatenate([p[k] for p in parts]) for k in codes}


def _batch(problem: Any, X: np.ndarray):
    return problem.batch(X)


def map_batches(client: Any, problem: Any, X: np.ndarray, chunk_size: Optional[int] = None):
    """(F, G) of a pymoo population over the cluster (used by ``suspopt.Problem(client=…)``)."""
    check_client(client)
    if len(X) == 0:
        return problem.batch(X)
    parts = client.gather([client.submit(_batch, problem, X[s:e], pure=False)
                           for s, e in _chunks(len(X), client, chunk_size)])
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
