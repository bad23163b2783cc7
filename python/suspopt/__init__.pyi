from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from .problem import Problem as Problem

__version__: str
DESIGN_VARIABLES: tuple[str, str, str, str, str, str]
METRICS: tuple[str, ...]
MODELS: tuple[str, ...]
STOCHASTIC_METRICS: tuple[str, ...]
W: tuple[float, float, float, float, float, float]
MAX_DESIGNS: int

Designs = Union[npt.ArrayLike, Mapping[str, Sequence[float]]]

def evaluate(X: Designs, road: Optional[str] = None, speed: Optional[float] = None,
             vehicle: Optional[Mapping[str, Any]] = None, config: Optional[str] = None,
             model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> npt.NDArray[np.float64]: ...
def stochastic(X: Designs, road_class: Optional[str] = None, speed: Optional[float] = None,
               coherence: Optional[str] = None,
               band: Optional[Sequence[float]] = None, waviness: Optional[float] = None,
               vehicle: Optional[Mapping[str, Any]] = None, gd0: Optional[float] = None,
               config: Optional[str] = None,
               model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> dict[str, npt.NDArray[np.float64]]: ...
def simulate(design: Any = "w", road: Optional[str] = None, speed: Optional[float] = None,
             sample: Optional[float] = None,
             duration: Optional[float] = None, comfort: bool = False,
             vehicle: Optional[Mapping[str, Any]] = None, config: Optional[str] = None,
             model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> dict[str, npt.NDArray[np.float64]]: ...
def modes(design: Any = "w", vehicle: Optional[Mapping[str, Any]] = None,
          config: Optional[str] = None,
          model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> list[dict[str, Any]]: ...
def iri(road: Optional[str] = None, road_class: Optional[str] = None, gd0: Optional[float] = None,
        band: Optional[Sequence[float]] = None, waviness: Optional[float] = None) -> dict[str, float]: ...
def profile_road(path: str, distance: Sequence[float], height: Optional[Sequence[float]] = None,
                 left: Optional[Sequence[float]] = None, right: Optional[Sequence[float]] = None) -> str: ...
def default_bounds(vehicle: Optional[Mapping[str, Any]] = None, bounds: Optional[Mapping[str, Any]] = None,
                   config: Optional[str] = None,
                   model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> npt.NDArray[np.float64]: ...
def parameters(model: str = "full-seat") -> dict[str, Any]: ...

@dataclass
class Result:
    X: npt.NDArray[np.float64]
    F: npt.NDArray[np.float64]
    objectives: list[str]
    points: dict[str, tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]
    history: dict[str, npt.NDArray[np.float64]]
    columns: list[str]
    values: npt.NDArray[np.float64]
    algorithm: str
    study: str
    seed: int
    extra: dict[str, Any]

def optimize(objectives: Sequence[str] = ("SA", "TF"), constraints: Sequence[str] = (), road: Optional[str] = None,
             speed: Optional[float] = None, vehicle: Optional[Mapping[str, Any]] = None,
             bounds: Optional[Mapping[str, Any]] = None, pop: Optional[int] = None,
             generations: Optional[int] = None, seed: Optional[int] = None, scheme: Optional[str] = None,
             knee: Optional[str] = None, algorithm: Optional[str] = None, partitions: Optional[int] = None,
             config: Optional[str] = None,
             model: Optional[str] = None, variables: Optional[Sequence[str]] = None) -> Result: ...
