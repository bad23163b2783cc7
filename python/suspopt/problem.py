"""``suspopt.Problem``: a vectorised pymoo problem whose F and G come from one Rust batch
call per population (optionally spread over a Dask cluster)."""

from __future__ import annotations

from typing import Any, Mapping, Optional, Sequence

import numpy as np

from . import _core

try:
    from pymoo.core.problem import Problem as _PymooProblem
except ImportError:  # pymoo is optional: the class then explains what is missing
    _PymooProblem = object


class Problem(_PymooProblem):
    """The suspension problem for pymoo: the design variables in their bounds (the paper's
    car's six, or ``variables`` of ``model``), the given
    objectives (the CLI's codes, ``@scenario``/``@max``/``@mean``/``@road`` included) and
    constraints ``G ≤ 0`` (one per constraint code, then one that is 1 for a design that
    cannot be measured, e.g. one that does not decay, and 0 otherwise).

    >>> from pymoo.algorithms.moo.nsga2 import NSGA2
    >>> from pymoo.optimize import minimize
    >>> res = minimize(Problem(["SA", "TF"]), NSGA2(pop_size=40), ("n_gen", 5), seed=1)  # doctest: +SKIP

    ``client`` (a ``distributed.Client``) evaluates each population on the cluster in chunks
    of ``chunk_size`` designs; the result is the same as the local call.
    """

    def __init__(self, objectives: Sequence[str] = ("SA", "TF"), constraints: Sequence[str] = (),
                 road: Optional[str] = None, speed: Optional[float] = None,
                 bounds: Optional[Mapping[str, Any]] = None, vehicle: Optional[Mapping[str, Any]] = None,
                 config: Optional[str] = None, client: Any = None, chunk_size: Optional[int] = None,
                 model: Optional[str] = None, variables: Optional[Sequence[str]] = None):
        if _PymooProblem is object:
            raise ImportError("suspopt.Problem needs pymoo: pip install pymoo")
        from . import _codes, _layout, _list, _reference, W
        self.objectives = _codes(objectives, "objectives")
        self.constraint_codes = _codes(constraints, "constraints")
        self.road, self.speed = road, speed
        self.vehicle, self.bound_overrides, self.config = vehicle, bounds, config
        self.model, self.variables = model, _list(variables)
        family, self.names, _, _ = _layout(vehicle, config, model, variables)
        self.names = tuple(self.names)
        w = _reference(self.names, family, vehicle, config)
        if client is not None:
            from .dask import check_client
            check_client(client)
        self.client, self.chunk_size = client, chunk_size
        # Checks every code now (a bad one is a ValueError here, not in the first generation).
        F, G = self.batch(np.array([W if w is None else w]))
        b = np.array(_core.bounds(vehicle, bounds, config, model, self.variables))
        super().__init__(n_var=len(self.names), n_obj=F.shape[1], n_ieq_constr=G.shape[1], xl=b[:, 0], xu=b[:, 1],
                         vtype=float)

    def batch(self, X: np.ndarray):
        """(F, G) of a batch of designs, locally."""
        from . import _designs
        return _core.problem_evaluate(_designs(X, names=self.names), self.objectives,
                                      self.constraint_codes, self.road, self.speed, self.vehicle, self.bound_overrides,
                                      self.config, self.model, self.variables)

    def evaluate(self, X, *args, **kwargs):
        """pymoo's ``evaluate``, ``X`` checked first: (n, k) or one design of k (pymoo's
        own check is an ``AssertionError``)."""
        shape = np.shape(X)
        k = len(self.names)
        if len(shape) not in (1, 2) or shape[-1] != k:
            raise TypeError(f"X has shape {shape}: expected (n, {k}) or ({k},), columns {', '.join(self.names)}")
        return super().evaluate(X, *args, **kwargs)

    def _evaluate(self, X, out, *args, **kwargs):
        if self.client is not None:
            from .dask import map_batches
            F, G = map_batches(self.client, self, X, self.chunk_size)
        else:
            F, G = self.batch(X)
        out["F"] = F
        out["G"] = G

    def __getstate__(self):
        state = self.__dict__.copy()
        state["client"] = None  # a client does not travel to the workers
        return state
