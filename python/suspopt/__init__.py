"""suspopt from Python: the 8-DOF full-car ride model, its exact metrics and NSGA-II/III,
numpy in and numpy out (the Rust crates of suspopt, through PyO3).

>>> import numpy as np, suspopt
>>> F = suspopt.evaluate(np.array([suspopt.W]))          # design W on the paper's step
>>> dict(zip(suspopt.METRICS, F[0].round(4)))["SA"]
5.2357

Names and codes are those of the command line and SPEC §6/§7: ``DESIGN_VARIABLES`` is the
column order of ``X``, ``METRICS`` of :func:`evaluate`'s result, ``STOCHASTIC_METRICS`` the
keys of :func:`stochastic`. Every error is a ``ValueError`` carrying the CLI's one-line
message (a ``TypeError`` for an array of the wrong shape or type); a Rust panic becomes a
``RuntimeError``, never a crash.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core

__version__ = _core.version()

#: The six design variables, the columns of ``X`` (N/m, N·s/m).
DESIGN_VARIABLES = ("k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat")
#: The six peak metrics of :func:`evaluate`, in column order (SPEC §3).
METRICS = ("SA", "PA", "RA", "TF", "TV", "SD")
#: The ten stochastic metrics of :func:`stochastic` (SPEC §7).
STOCHASTIC_METRICS = ("aw_SA", "aw_PA", "aw_RA", "av", "rms_SA", "rms_PA", "rms_RA", "rms_TF", "rms_TV", "rms_SD")
#: The reference design W of Shirahatti et al. (2008), in DESIGN_VARIABLES order.
W = (96861.0, 52310.0, 2460.0, 2281.0, 98935.0, 615.0)

Designs = Union[np.ndarray, Sequence[Sequence[float]], Mapping[str, Sequence[float]]]


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.floating, np.integer)):
        f = float(v)
        if f != f:
            return "nan"
        if f in (float("inf"), float("-inf")):
            return "inf" if f > 0 else "-inf"
        return repr(f)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"{v!r}: expected a number, a string or a list of them")


def _config(vehicle: Optional[Mapping[str, Any]] = None, bounds: Optional[Mapping[str, Any]] = None,
            extra: str = "") -> str:
    """A TOML configuration for the Rust side: ``[vehicle]`` overrides (SPEC §1 names, as
    ``suspopt config --default`` prints them) and ``[bounds]`` as (lower, upper) pairs."""
    text = extra
    if vehicle:
        if not isinstance(vehicle, Mapping):
            raise TypeError(f"vehicle = {vehicle!r}: expected a dict of [vehicle] keys")
        text += "\n[vehicle]\n" + "".join(f"{k} = {_toml_value(v)}\n" for k, v in vehicle.items())
    if bounds:
        if not isinstance(bounds, Mapping):
            raise TypeError(f"bounds = {bounds!r}: expected a dict name -> (lower, upper)")
        text += "\n[bounds]\n"
        for k, v in bounds.items():
            lo, hi = v
            text += f"{k} = {{ lower = {_toml_value(lo)}, upper = {_toml_value(hi)} }}\n"
    return text


def _designs(X: Designs) -> np.ndarray:
    """``X`` as a C-contiguous float64 (n, 6) array: an array, rows, or a mapping of the
    six named columns."""
    if isinstance(X, Mapping):
        missing = [n for n in DESIGN_VARIABLES if n not in X]
        if missing:
            raise TypeError(f"X lacks the columns {missing}: expected all of {list(DESIGN_VARIABLES)}")
        X = np.column_stack([np.asarray(X[n], dtype=float) for n in DESIGN_VARIABLES])
    a = np.asarray(X)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"X has dtype {a.dtype}: expected numbers (float64)")
    if a.ndim == 1 and a.shape[0] == 6:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != 6:
        raise TypeError(f"X has shape {a.shape}: expected (n, 6), columns {', '.join(DESIGN_VARIABLES)}")
    return np.ascontiguousarray(a, dtype=np.float64)


def _design(d: Any) -> np.ndarray:
    if isinstance(d, str):
        if d.lower() == "w":
            return np.array(W, dtype=np.float64)
        raise ValueError(f"unknown design {d!r}: expected 'w' or six values")
    a = _designs(d)
    if a.shape[0] != 1:
        raise TypeError(f"design has shape {a.shape}: expected one design of 6 values")
    return a[0].copy()


def evaluate(X: Designs, road: str = "step", speed: Optional[float] = None,
             vehicle: Optional[Mapping[str, Any]] = None) -> np.ndarray:
    """The six peak metrics (``METRICS`` order) of every design of ``X`` (n, 6) on a road of
    a given shape: ``step``, ``bumps-low``, ``bumps-high`` or a profile CSV file (as
    ``--road``; see :func:`profile_road` for arrays). Parallel in Rust, in input order, the
    same bits as ``suspopt evaluate --format csv``."""
    return _core.evaluate(_designs(X), road, speed, _config(vehicle))


def stochastic(X: Designs, road_class: str = "C", speed: float = 20.0, coherence: str = "isotropic",
               band: Optional[Sequence[float]] = None, waviness: Optional[float] = None,
               vehicle: Optional[Mapping[str, Any]] = None, gd0: Optional[float] = None) -> dict:
    """The ten stochastic metrics of SPEC §7 of every design on an ISO 8608 random road:
    a dict ``code -> (n,) array``. ``road_class`` A–H, or ``gd0`` (m³) instead."""
    spec = f"iso8608:{gd0!r}" if gd0 is not None else f"iso8608:{road_class}"
    band_text = None if band is None else f"{float(band[0])!r},{float(band[1])!r}"
    a = _core.stochastic(_designs(X), spec, speed, coherence, band_text, waviness, _config(vehicle))
    return {c: a[:, k] for k, c in enumerate(STOCHASTIC_METRICS)}


def simulate(design: Any = "w", road: str = "step", speed: Optional[float] = None, sample: float = 1e-3,
             duration: Optional[float] = None, comfort: bool = False,
             vehicle: Optional[Mapping[str, Any]] = None) -> dict:
    """The time history of one design, every channel of ``suspopt simulate``: a dict
    ``name -> array`` (``time``, coordinates, road inputs, SA PA RA, TF1..TV4..SD4, and
    ``SA_Wk`` with ``comfort=True``)."""
    names, a = _core.simulate(_design(design), road, speed, sample, duration, comfort, _config(vehicle))
    return {n: a[:, k] for k, n in enumerate(names)}


def modes(design: Any = "w", vehicle: Optional[Mapping[str, Any]] = None) -> list:
    """The eight modes of a design: dicts of label, natural_hz, damped_hz, damping_ratio."""
    return [dict(label=l, natural_hz=n, damped_hz=d, damping_ratio=z)
            for l, n, d, z in _core.modes(_design(design), _config(vehicle))]


def profile_road(path: str, distance: Sequence[float], height: Optional[Sequence[float]] = None,
                 left: Optional[Sequence[float]] = None, right: Optional[Sequence[float]] = None) -> str:
    """Writes a profile given as arrays to the CSV file ``path`` (one track ``height`` or two,
    ``left`` and ``right``, m) and returns ``path``, to pass as ``road=``."""
    d = np.asarray(distance, dtype=float)
    if height is not None:
        cols, header = [d, np.asarray(height, dtype=float)], "distance,height"
    elif left is not None and right is not None:
        cols, header = [d, np.asarray(left, dtype=float), np.asarray(right, dtype=float)], "distance,left,right"
    else:
        raise TypeError("give height, or left and right")
    if any(c.shape != d.shape or c.ndim != 1 for c in cols):
        raise TypeError("distance and the heights must be 1-D arrays of one length")
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=header, comments="", fmt="%.17g")
    return path


def default_bounds(vehicle: Optional[Mapping[str, Any]] = None) -> np.ndarray:
    """The default design-variable bounds, (6, 2): lower, upper in DESIGN_VARIABLES order."""
    return np.array(_core.bounds(_config(vehicle)), dtype=float)


@dataclass
class Result:
    """A study's result, like pymoo's ``Result``: ``X`` the front's designs (n, 6), ``F`` its
    objectives (n, m); ``points`` the chosen ones (X, Y, Z, or best of each, U, Z);
    ``history`` per generation; ``values`` every metric of every scenario per design."""

    X: np.ndarray
    F: np.ndarray
    objectives: list
    points: dict
    history: dict
    columns: list
    values: np.ndarray
    algorithm: str
    study: str
    seed: int
    extra: dict = field(default_factory=dict)


def optimize(objectives: Sequence[str] = ("SA", "TF"), constraints: Sequence[str] = (), road: Optional[str] = None,
             speed: Optional[float] = None, vehicle: Optional[Mapping[str, Any]] = None,
             bounds: Optional[Mapping[str, Any]] = None, pop: int = 200, generations: int = 200, seed: int = 1,
             scheme: str = "sbx-pm", knee: str = "distance", algorithm: str = "auto",
             partitions: Optional[int] = None, config: Optional[str] = None) -> Result:
    """suspopt's own study (NSGA-II, or NSGA-III for three or more objectives), run in Rust:
    the same front as ``suspopt optimize`` with the same settings, bit for bit. ``config``
    is TOML text (e.g. ``[[scenario]]`` tables) added before ``vehicle`` and ``bounds``."""
    r = _core.optimize(list(objectives), list(constraints), road, speed, _config(vehicle, bounds, config or ""),
                       pop, generations, seed, scheme, knee, algorithm, partitions)
    points = {l: (r["point_X"][k], r["point_F"][k]) for k, l in enumerate(r["point_labels"])}
    history = {k: r[k] for k in ("generation", "evaluations", "hypervolume")}
    history["reference_point"] = r["reference_point"]
    return Result(X=r["X"], F=r["F"], objectives=r["objectives"], points=points, history=history,
                  columns=r["columns"], values=r["values"], algorithm=r["algorithm"], study=r["study"],
                  seed=r["seed"])


from .problem import Problem  # noqa: E402  (needs the functions above)

__all__ = ["DESIGN_VARIABLES", "METRICS", "STOCHASTIC_METRICS", "W", "evaluate", "stochastic", "simulate",
           "modes", "optimize", "Result", "Problem", "profile_road", "default_bounds"]
