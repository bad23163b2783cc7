"""Shared fixtures: the suspopt binary built by cargo (for CLI equality) and a Dask cluster."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """The `suspopt` binary: $SUSPOPT_BIN, or the workspace's release build."""
    path = Path(os.environ.get("SUSPOPT_BIN", ROOT / "target" / "release" / "suspopt"))
    if not path.is_file():
        pytest.fail(f"{path} not found: build it with `cargo build --release` (scripts/test does)")
    return str(path)


@pytest.fixture(scope="session")
def client():
    """A LocalCluster of 2 worker processes."""
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()
