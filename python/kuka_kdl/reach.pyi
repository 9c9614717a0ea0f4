import os
from typing import Any, Callable, Dict, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import Chain, RobotModel

_F64 = npt.NDArray[np.float64]

MAX_VOXELS: int
MAX_ORIENTATIONS: int
DEFAULT_MAX_TARGETS: int

class ReachMap:
    def __init__(self, native: Any) -> None: ...  # (built by the package, not by callers)
    resolution: float
    point: Literal["tip", "wrist_centre"]
    shape: Tuple[int, int, int]
    centres: _F64
    reached: npt.NDArray[np.uint32]
    fraction: _F64
    manipulability: _F64
    orientations: _F64
    summary: Dict[str, Any]
    geometry: Dict[str, Any]
    def __len__(self) -> int: ...
    def grid(self, name: Literal["fraction", "reached", "manipulability"] = ...) -> npt.NDArray[Any]: ...
    def to_json(self, slice_z: Optional[float] = ...) -> str: ...
    def to_dict(self, slice_z: Optional[float] = ...) -> Dict[str, Any]: ...
    def to_csv(self) -> str: ...
    def summary_text(self) -> str: ...

def compute(
    chain: Union[Chain, RobotModel, str, "os.PathLike[str]"],
    *,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    resolution: float = ...,
    directions: int = ...,
    turns: int = ...,
    orientation: Optional[npt.ArrayLike] = ...,
    point: Literal["tip", "wrist_centre"] = ...,
    region: Optional[npt.ArrayLike] = ...,
    threads: int = ...,
    progress: Optional[Callable[[int, int], Any]] = ...,
    max_targets: int = ...,
) -> ReachMap: ...

def manipulability(chain: Chain, q: npt.ArrayLike) -> Union[float, _F64]: ...
