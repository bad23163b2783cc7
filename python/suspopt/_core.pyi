"""The native module (Rust, PyO3): arrays in, arrays out. Use the wrappers in `suspopt`."""

from typing import Mapping, Optional, Sequence

import numpy as np
import numpy.typing as npt

MAX_DESIGNS: int

def version() -> str: ...
def evaluate(x: npt.NDArray[np.float64], road: Optional[str] = None, speed: Optional[float] = None,
             vehicle: Optional[Mapping[str, float]] = None, config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> npt.NDArray[np.float64]: ...
def stochastic(x: npt.NDArray[np.float64], road_class: Optional[str] = None, gd0: Optional[float] = None,
               speed: Optional[float] = None, coherence: Optional[str] = None,
               band: Optional[Sequence[float]] = None, waviness: Optional[float] = None,
               vehicle: Optional[Mapping[str, float]] = None, config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> npt.NDArray[np.float64]: ...
def simulate(d: npt.NDArray[np.float64], road: Optional[str] = None, speed: Optional[float] = None,
             sample: Optional[float] = None, duration: Optional[float] = None, comfort: bool = False,
             vehicle: Optional[Mapping[str, float]] = None,
             config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> tuple[list[str], npt.NDArray[np.float64]]: ...
def modes(d: npt.NDArray[np.float64], vehicle: Optional[Mapping[str, float]] = None,
          config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> list[tuple[str, float, float, float]]: ...
def problem_evaluate(x: npt.NDArray[np.float64], objectives: list[str], constraints: list[str],
                     road: Optional[str] = None, speed: Optional[float] = None,
                     vehicle: Optional[Mapping[str, float]] = None,
                     bounds: Optional[Mapping[str, Sequence[float]]] = None,
                     config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def bounds(vehicle: Optional[Mapping[str, float]] = None, bounds: Optional[Mapping[str, Sequence[float]]] = None,
           config: Optional[str] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> list[tuple[float, float]]: ...
def optimize(objectives: list[str], constraints: list[str], road: Optional[str] = None,
             speed: Optional[float] = None, vehicle: Optional[Mapping[str, float]] = None,
             bounds: Optional[Mapping[str, Sequence[float]]] = None, config: Optional[str] = None,
             pop: Optional[int] = None, generations: Optional[int] = None, seed: Optional[int] = None,
             scheme: Optional[str] = None, knee: Optional[str] = None, algorithm: Optional[str] = None,
             partitions: Optional[int] = None,
    model: Optional[str] = None, variables: Optional[list[str]] = None) -> dict: ...
def iri(road: Optional[str] = None, road_class: Optional[str] = None, gd0: Optional[float] = None,
        band: Optional[Sequence[float]] = None, waviness: Optional[float] = None) -> list[tuple[str, float]]: ...
def models() -> list[str]: ...
def parameters(model: str) -> dict: ...
def layout(vehicle: Optional[Mapping[str, float]] = None, config: Optional[str] = None,
           model: Optional[str] = None, variables: Optional[list[str]] = None) -> tuple[str, list[str], list[str], list[str]]: ...
def reference(vehicle: Optional[Mapping[str, float]] = None, config: Optional[str] = None,
              model: Optional[str] = None, variables: Optional[list[str]] = None) -> list[float]: ...
def _check_panic_guard() -> None: ...
