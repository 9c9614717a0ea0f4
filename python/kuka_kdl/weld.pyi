import os
from typing import Any, Callable, Dict, List, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import RobotModel

_F64 = npt.NDArray[np.float64]

PAPER_PROGRAM_LABEL: str
DEFAULT_KRL_NAME: str
DEFAULT_MAX_SAMPLES: int

def paper_program_text() -> str: ...

class _Samples:
    def __init__(self, d: Dict[str, Any]) -> None: ...
    t: _F64
    segment: npt.NDArray[np.int32]
    q: _F64
    qd: _F64
    qdd: _F64
    tau: _F64
    tcp: _F64
    def __len__(self) -> int: ...

class WeldJob:
    def __init__(self, native: Dict[str, Any]) -> None: ...  # (built by the package, not by callers)
    outcome: Literal["ok", "invalid_input", "no_solution", "limits_exceeded"]
    solved: bool
    where: str
    status: int
    frames: _F64
    task_frames: _F64
    q: _F64
    samples: _Samples
    @property
    def ok(self) -> bool: ...
    @property
    def message(self) -> Optional[str]: ...
    @property
    def program(self) -> str: ...
    @property
    def program_name(self) -> str: ...
    @property
    def model(self) -> str: ...
    @property
    def feasible_statuses(self) -> List[int]: ...
    @property
    def points(self) -> List[Dict[str, Any]]: ...
    @property
    def joints(self) -> List[Dict[str, Any]]: ...
    @property
    def margins(self) -> Dict[str, Any]: ...
    @property
    def violations(self) -> List[str]: ...
    @property
    def notes(self) -> List[str]: ...
    @property
    def collisions(self) -> Dict[str, Any]: ...
    @property
    def duration(self) -> float: ...
    @property
    def payload(self) -> float: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_csv(self) -> str: ...
    def summary_text(self) -> str: ...
    def krl(self, name: str = ...) -> Tuple[str, str]: ...
    def joint_program(self) -> Tuple[str, str]: ...
    def write_krl(self, directory: Union[str, "os.PathLike[str]"], name: str = ...) -> Tuple[str, str]: ...
    def __bool__(self) -> bool: ...

_Frame = Union[Sequence[float], npt.ArrayLike]

def run(
    program: Union[None, str, "os.PathLike[str]"] = ...,
    robot: Union[None, str, "os.PathLike[str]", RobotModel] = ...,
    *,
    cell: Union[None, str, bytes, "os.PathLike[str]"] = ...,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    home: Optional[Sequence[float]] = ...,
    placement: Optional[_Frame] = ...,
    tool: Optional[_Frame] = ...,
    payload: Optional[float] = ...,
    status: int = ...,
    dt: float = ...,
    ptp_override: float = ...,
    source: str = ...,
    max_samples: int = ...,
    collisions: bool = ...,
    package_paths: Sequence[Union[str, "os.PathLike[str]"]] = ...,
) -> WeldJob: ...

DEFAULT_GRID: Dict[str, Any]
MAX_PLACEMENTS: int

class PlacementSearch:
    def __init__(self, native: Dict[str, Any]) -> None: ...  # (built by the package, not by callers)
    found: bool
    outcome: Literal["ok", "no_solution"]
    message: Optional[str]
    placement: Optional[Tuple[float, float, float, float, float, float]]
    placement_frame: Optional[_F64]
    score: Optional[float]
    evaluated: int
    accepted: int
    rejected: Dict[str, int]
    best_rejected: Optional[Dict[str, Any]]
    job: Optional[WeldJob]
    def __bool__(self) -> bool: ...

def search_placement(
    program: Union[None, str, "os.PathLike[str]"] = ...,
    robot: Union[None, str, "os.PathLike[str]", RobotModel] = ...,
    *,
    cell: Union[None, str, bytes, "os.PathLike[str]"] = ...,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    home: Optional[Sequence[float]] = ...,
    x: Tuple[float, float] = ...,
    y: Tuple[float, float] = ...,
    z: Tuple[float, float] = ...,
    step: float = ...,
    a: Tuple[float, float] = ...,
    a_step: float = ...,
    max_reach_ratio: float = ...,
    min_wrist_axis_distance: float = ...,
    dt: float = ...,
    tool: Optional[_Frame] = ...,
    payload: Optional[float] = ...,
    status: int = ...,
    ptp_override: float = ...,
    threads: int = ...,
    progress: Optional[Callable[[int, int], Any]] = ...,
    source: str = ...,
    collisions: bool = ...,
    package_paths: Sequence[Union[str, "os.PathLike[str]"]] = ...,
) -> PlacementSearch: ...
