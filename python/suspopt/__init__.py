"""suspopt from Python: the 8-DOF full-car ride model, its exact metrics and NSGA-II/III,
numpy in and numpy out (the Rust crates of suspopt, through PyO3).

>>> import numpy as np, suspopt
>>> F = suspopt.evaluate(np.array([suspopt.W]))          # design W on the paper's step
>>> dict(zip(suspopt.METRICS, F[0].round(4)))["SA"]
5.2357

Names and codes are those of the command line: ``DESIGN_VARIABLES`` is the column order of
``X``, ``METRICS`` of :func:`evaluate`'s result, ``STOCHASTIC_METRICS`` the keys of
:func:`stochastic`. Every error is a ``ValueError`` carrying the CLI's one-line
message (a ``TypeError`` for an array of the wrong shape or type); a Rust panic becomes a
``RuntimeError``, never a crash.

A keyword whose default is ``None`` takes ``None`` as "not given": the value of ``config``
(the whole configuration document) if it sets one, else the built-in default (the CLI's).
Numbers are real numbers: a bool (``True``, ``np.True_``), a complex number, text or an
array where one number goes is a ``TypeError``. One call takes at most ``MAX_DESIGNS``
designs; a masked array is refused if anything in it is masked.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core

__version__ = _core.version()

#: The six design variables, the columns of ``X`` (N/m, N·s/m).
DESIGN_VARIABLES = ("k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat")
#: The six peak metrics of :func:`evaluate`, in column order.
METRICS = ("SA", "PA", "RA", "TF", "TV", "SD", "BA")
#: The ten stochastic metrics of :func:`stochastic`.
STOCHASTIC_METRICS = ("aw_SA", "aw_PA", "aw_RA", "av", "rms_SA", "rms_PA", "rms_RA", "rms_TF", "rms_TV", "rms_SD",
                      "aw_BA", "rms_BA", "P_LO", "N_SD", "P_D")
#: The reference design W of Shirahatti et al. (2008), in DESIGN_VARIABLES order.
W = (96861.0, 52310.0, 2460.0, 2281.0, 98935.0, 615.0)
#: The most designs (rows of ``X``) one call takes: 10⁷, about what the CLI's largest
#: ``--designs`` file (256 MB) holds. Split larger sets (``suspopt.dask`` does).
MAX_DESIGNS: int = _core.MAX_DESIGNS

Designs = Union[np.ndarray, Sequence[Sequence[float]], Mapping[str, Sequence[float]]]


def _codes(codes: Any, field: str) -> list:
    """Objective or constraint codes as a list of str (a single str is one code)."""
    if isinstance(codes, str):
        codes = [codes]
    try:
        out = list(codes)
    except TypeError:
        raise TypeError(f"{field} = {codes!r}: expected a list of codes such as ['SA', 'TF']") from None
    for c in out:
        if not isinstance(c, str):
            raise TypeError(f"{field}: {c!r} is not a code (a str such as 'SA' or 'SD<=0.2')")
    return out


def _shown(v: Any) -> str:
    """The repr of a value, shortened, for messages."""
    r = repr(v)
    return r if len(r) <= 60 else f"{r[:60]}… ({len(r) - 60} more characters)"


def _unmasked(a: Any, name: str) -> Any:
    """The data of ``a`` if nothing of it is masked (a masked array with masked entries is
    refused: its hidden values are not the caller's)."""
    if not np.ma.isMaskedArray(a):
        return a
    n = int(np.ma.count_masked(a))
    if n:
        raise ValueError(f"{name} has {n} masked {'entry' if n == 1 else 'entries'}: expected every value "
                         "given (fill them with .filled(value) or drop them)")
    return np.ma.getdata(a)


MODELS = tuple(_core.models())
"""The model families: ``quarter``, ``half``, ``full`` (no seat) and ``full-seat`` (the paper's car)."""


def parameters(model: str = "full-seat") -> dict:
    """A model's parameter table: ``parameters`` (dicts of name, section ``vehicle`` or
    ``suspension``, unit, default, plausible range, default design bounds or None, meaning),
    ``peak_codes``, ``random_codes`` and its default design ``variables``."""
    return _core.parameters(model)


def _layout(vehicle: Any = None, config: Optional[str] = None, model: Any = None, variables: Any = None) -> tuple:
    """(model, design variables, peak codes, random-road codes) of a call's car."""
    if model is None and variables is None and config is None and vehicle is None:
        return ("full-seat", DESIGN_VARIABLES, METRICS, STOCHASTIC_METRICS)
    return _core.layout(vehicle, config, model, variables)


def _designs(X: Designs, name: str = "X", names: Sequence[str] = None) -> np.ndarray:
    """``X`` as a C-contiguous float64 (n, k) array of the k design variables ``names``
    (default the paper's six): an array, rows, or a mapping of the named columns; at most
    ``MAX_DESIGNS`` rows, checked before anything is copied."""
    names = tuple(DESIGN_VARIABLES if names is None else names)
    k = len(names)
    if isinstance(X, Mapping):
        missing = [n for n in names if n not in X]
        if missing:
            raise TypeError(f"{name} lacks the columns {missing}: expected all of {list(names)}")
        X = np.ma.column_stack([np.ma.asarray(X[n]) for n in names])
    a = np.asarray(_unmasked(X, name))
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{name} has dtype {a.dtype}: expected real numbers (float64)")
    if a.ndim == 1 and a.shape[0] == k:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != k:
        raise TypeError(f"{name} has shape {a.shape}: expected (n, {k}), columns {', '.join(names)}")
    if a.shape[0] > MAX_DESIGNS:
        raise ValueError(f"{name} has {a.shape[0]} rows: expected at most {MAX_DESIGNS} (suspopt.MAX_DESIGNS) "
                         "designs per call; evaluate them in parts")
    return np.ascontiguousarray(a, dtype=np.float64)


def _design(d: Any, names: Sequence[str] = None, w: Any = None) -> np.ndarray:
    """One design: ``"w"`` (``w``, default the paper's W) or one value per design variable
    ``names`` (a sequence, an array or named columns)."""
    names = tuple(DESIGN_VARIABLES if names is None else names)
    k = len(names)
    if isinstance(d, str):
        if d.lower() == "w":
            return np.array(W if w is None else w, dtype=np.float64)
        raise ValueError(f"unknown design {_shown(d)}: expected 'w' or {k} values")
    if d is None or isinstance(d, (bytes, bytearray)):
        raise TypeError(f"design = {_shown(d)}: expected 'w' or {k} values ({', '.join(names)})")
    a = _designs(d, "design", names)
    if a.shape[0] != 1:
        raise TypeError(f"design has shape {a.shape}: expected one design of {k} values")
    return a[0].copy()


def _reference(names: Sequence[str], model: str, vehicle: Any, config: Optional[str]) -> Any:
    """The model's reference design W over ``names`` (None: the paper's W)."""
    if tuple(names) == DESIGN_VARIABLES and model == "full-seat" and config is None and vehicle is None:
        return None
    # The CLI's --design w: the configuration's values, from the core.
    return _core.reference(vehicle, config, model, list(names))


def evaluate(X: Designs, road: Optional[str] = None, speed: Optional[float] = None,
             vehicle: Optional[Mapping[str, Any]] = None, config: Optional[str] = None,
             model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> np.ndarray:
    """The six peak metrics (``METRICS`` order) of every design of ``X`` (n, 6, at most
    ``MAX_DESIGNS`` rows) on a road of a given shape: ``step``, ``bumps-low``, ``bumps-high``
    or a profile CSV file (as ``--road``; see :func:`profile_road` for arrays); ``None``: the
    road of ``config`` (the paper's step by default). Parallel in Rust, in input order, the
    same bits as ``suspopt evaluate --format csv``. ``vehicle`` overrides ``[vehicle]`` keys
    (a dict of numbers); ``config`` is a whole configuration document (TOML text).
    ``model`` is one of ``MODELS`` and ``variables`` the design variables, X's columns in
    that order (default the model's; :func:`parameters` lists them); the columns of the
    result are the model's peak codes (the paper's car: ``METRICS``)."""
    _, names, _, _ = _layout(vehicle, config, model, variables)
    return _core.evaluate(_designs(X, names=names), road, speed, vehicle, config, model, _list(variables))


def stochastic(X: Designs, road_class: Optional[str] = None, speed: Optional[float] = None,
               coherence: Optional[str] = None, band: Optional[Sequence[float]] = None,
               waviness: Optional[float] = None, vehicle: Optional[Mapping[str, Any]] = None,
               gd0: Optional[float] = None, config: Optional[str] = None,
               model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> dict:
    """The ten stochastic metrics of every design on an ISO 8608 random road: a dict
    ``code -> (n,) array``. ``road_class`` A–H, or ``gd0`` (m³) instead (not both); neither:
    the road of ``config`` if it is a random one, else class C. ``speed`` (m/s, default the
    configuration's, 20), ``coherence`` (default isotropic), ``band`` ``(n_min, n_max)`` in
    cycles/m (default (0.01, 10)) and ``waviness`` (default 2) change that road."""
    _, names, _, codes = _layout(vehicle, config, model, variables)
    a = _core.stochastic(_designs(X, names=names), road_class, gd0, speed, coherence, band, waviness, vehicle,
                         config, model, _list(variables))
    return {c: a[:, k] for k, c in enumerate(codes)}


def simulate(design: Any = "w", road: Optional[str] = None, speed: Optional[float] = None,
             sample: Optional[float] = None, duration: Optional[float] = None, comfort: bool = False,
             vehicle: Optional[Mapping[str, Any]] = None, config: Optional[str] = None,
             model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> dict:
    """The time history of one design, every channel of ``suspopt simulate``: a dict
    ``name -> array`` (``time``, coordinates, road inputs, SA PA RA, TF1..TV4..SD4, and
    ``SA_Wk`` with ``comfort=True``). ``road`` ``None``: the road of ``config`` (the step by
    default); ``sample`` in s (default 1e-3); ``duration`` in s (default: until the response
    has decayed, as the CLI)."""
    if not isinstance(comfort, bool):
        raise TypeError(f"comfort = {comfort!r}: expected True or False")
    m, v, _, _ = _layout(vehicle, config, model, variables)
    d = _design(design, v, _reference(v, m, vehicle, config))
    names, a = _core.simulate(d, road, speed, sample, duration, comfort, vehicle, config, model, _list(variables))
    return {n: a[:, k] for k, n in enumerate(names)}


def modes(design: Any = "w", vehicle: Optional[Mapping[str, Any]] = None, config: Optional[str] = None,
          model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> list:
    """The modes of a design (the paper's car: eight): dicts of label, natural_hz,
    damped_hz, damping_ratio."""
    m, v, _, _ = _layout(vehicle, config, model, variables)
    d = _design(design, v, _reference(v, m, vehicle, config))
    return [dict(label=l, natural_hz=n, damped_hz=dd, damping_ratio=z)
            for l, n, dd, z in _core.modes(d, vehicle, config, model, _list(variables))]


def _list(v: Any) -> Any:
    """``variables=`` as a list for the core (a tuple is a list; a str is refused there)."""
    return list(v) if isinstance(v, tuple) else v


def iri(road: Optional[str] = None, road_class: Optional[str] = None, gd0: Optional[float] = None,
        band: Optional[Sequence[float]] = None, waviness: Optional[float] = None) -> dict:
    """The International Roughness Index (ASTM E1926, m/km; the golden car at 80 km/h) of each
    track of a profile file (``road="road.csv"``: ``height``, or ``left`` and ``right``), or its
    expectation on an ISO 8608 random road (``road_class="C"`` or ``gd0=``, or
    ``road="iso8608:C"``: ``spectrum``). A dict track → IRI."""
    return dict(_core.iri(road, road_class, gd0, band, waviness))


def _column(v: Any, name: str) -> np.ndarray:
    """A profile column: finite real numbers, nothing masked."""
    a = np.asarray(_unmasked(v, name))
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{name} has dtype {a.dtype}: expected real numbers (m)")
    a = a.astype(float)
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"{name}[{bad[0]}] = {a.flat[bad[0]]}: not finite, expected a number in m "
                         f"({bad.size} such values)")
    return a


def profile_road(path: str, distance: Sequence[float], height: Optional[Sequence[float]] = None,
                 left: Optional[Sequence[float]] = None, right: Optional[Sequence[float]] = None) -> str:
    """Writes a profile given as arrays to the CSV file ``path`` (one track ``height`` or two,
    ``left`` and ``right``, m; finite numbers) and returns ``path``, to pass as ``road=``."""
    if height is not None and (left is not None or right is not None):
        raise TypeError("give height, or left and right, not both")
    d = _column(distance, "distance")
    if height is not None:
        cols, header = [d, _column(height, "height")], "distance,height"
    elif left is not None and right is not None:
        cols, header = [d, _column(left, "left"), _column(right, "right")], "distance,left,right"
    else:
        raise TypeError("give height, or left and right")
    if any(c.shape != d.shape or c.ndim != 1 for c in cols):
        raise TypeError("distance and the heights must be 1-D arrays of one length")
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=header, comments="", fmt="%.17g")
    return path


def default_bounds(vehicle: Optional[Mapping[str, Any]] = None, bounds: Optional[Mapping[str, Any]] = None,
                   config: Optional[str] = None, model: Optional[str] = None,
                   variables: Optional[Sequence[str]] = None) -> np.ndarray:
    """The design variables' bounds, (k, 2): lower, upper in the variables' order (the
    paper's car: DESIGN_VARIABLES; the defaults, or ``config``'s, with ``bounds`` overriding
    some: ``{"k_front": (lower, upper)}`` or, as in TOML, ``{"k_front": {"lower": …}}``
    keeping the other end; a ``[vehicle]`` key as a variable needs both)."""
    return np.array(_core.bounds(vehicle, bounds, config, model, _list(variables)), dtype=float)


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
             bounds: Optional[Mapping[str, Any]] = None, pop: Optional[int] = None,
             generations: Optional[int] = None, seed: Optional[int] = None, scheme: Optional[str] = None,
             knee: Optional[str] = None, algorithm: Optional[str] = None, partitions: Optional[int] = None,
             config: Optional[str] = None, model: Optional[str] = None,
             variables: Optional[Sequence[str]] = None) -> Result:
    """suspopt's own study (NSGA-II, or NSGA-III for three or more objectives), run in Rust:
    the same front as ``suspopt optimize`` with the same settings, bit for bit. ``config``
    is a whole configuration document (TOML text, e.g. with ``[[scenario]]`` tables);
    ``vehicle`` and ``bounds`` override its keys (a bound is ``(lower, upper)`` or a dict
    with ``lower``, ``upper`` or both, as in TOML).

    The study settings left as ``None`` are ``config``'s ``[study]`` values, else the
    defaults: ``pop`` 200, ``generations`` 200, ``seed`` 1, ``scheme`` ``"sbx-pm"``, ``knee``
    ``"distance"``, ``algorithm`` ``"auto"``, ``partitions`` the most the population holds.
    ``road`` ``None``: the road of ``config`` (the step by default). Ctrl-C stops the run
    between generations with ``KeyboardInterrupt``."""
    r = _core.optimize(_codes(objectives, "objectives"), _codes(constraints, "constraints"), road, speed, vehicle,
                       bounds, config, pop, generations, seed, scheme, knee, algorithm, partitions, model,
                       _list(variables))
    points = {l: (r["point_X"][k], r["point_F"][k]) for k, l in enumerate(r["point_labels"])}
    history = {k: r[k] for k in ("generation", "evaluations", "hypervolume")}
    history["reference_point"] = r["reference_point"]
    return Result(X=r["X"], F=r["F"], objectives=r["objectives"], points=points, history=history,
                  columns=r["columns"], values=r["values"], algorithm=r["algorithm"], study=r["study"],
                  seed=r["seed"])


from .problem import Problem  # noqa: E402  (needs the functions above)

__all__ = ["DESIGN_VARIABLES", "MODELS", "parameters", "METRICS", "STOCHASTIC_METRICS", "W", "MAX_DESIGNS", "evaluate", "stochastic", "simulate",
           "modes", "optimize", "Result", "Problem", "profile_road", "default_bounds", "iri"]
