"""The Dask path against the local one, on a LocalCluster of two worker processes."""

import numpy as np
import pytest

import suspopt
import suspopt.dask as sd


def test_dask_evaluate_equals_the_local_call_in_order(client):
    b = suspopt.default_bounds()
    X = b[:, 0] + np.random.default_rng(3).random((500, 6)) * (b[:, 1] - b[:, 0])
    local = suspopt.evaluate(X, road="bumps-low")
    remote = sd.evaluate(client, X, road="bumps-low", chunk_size=64)
    assert np.array_equal(local, remote)
    s = sd.stochastic(client, X[:50], road_class="D", chunk_size=7)
    assert np.array_equal(s["aw_SA"], suspopt.stochastic(X[:50], road_class="D")["aw_SA"])


def test_a_pymoo_problem_evaluates_on_the_cluster(client):
    pytest.importorskip("pymoo")
    X = np.vstack([suspopt.W] * 3)
    local, remote = {}, {}
    suspopt.Problem(["SA", "TF"])._evaluate(X, local)
    suspopt.Problem(["SA", "TF"], client=client, chunk_size=2)._evaluate(X, remote)
    assert np.array_equal(local["F"], remote["F"]) and np.array_equal(local["G"], remote["G"])
