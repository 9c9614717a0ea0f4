import os
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import Chain, RobotModel

_F64 = npt.NDArray[np.float64]

DEFAULT_START: Tuple[float, float, float]
DEFAULT_END: Tuple[float, float, float]
DEFAULT_MAX_SAMPLES: int

class _Samples:
    def __init__(self, d: Dict[str, Any]) -> None: ...
    t: _F64
    desired: _F64
    q: _F64
    qd: _F64
    qdd: _F64
    tau: _F64
    tau_le: _F64
    manipulability: _F64
    control_error: _F64
    def __len__(self) -> int: ...

class Study:
    def __init__(self, native: Any) -> None: ...  # (built by the package, not by callers)
    outcome: Literal["ok", "no_solution"]
    message: Optional[str]
    where: str
    samples: _Samples
    joint_names: List[str]
    max_abs_tau: _F64
    max_abs_qd: _F64
    velocity_limit: _F64
    effort_limit: _F64
    max_rel_diff_le: float
    min_manipulability: float
    final_control_error: float
    assumed: Dict[str, str]
    @property
    def ok(self) -> bool: ...
    @property
    def joints_over_speed_limit(self) -> List[str]: ...
    def to_json(self, csv: Union[str, "os.PathLike[str]"] = ...) -> str: ...
    def to_dict(self, csv: Union[str, "os.PathLike[str]"] = ...) -> Dict[str, Any]: ...
    def to_csv(self) -> str: ...
    def summary_text(self) -> str: ...
    def __bool__(self) -> bool: ...

def run(
    robot: Union[str, "os.PathLike[str]", RobotModel, Chain] = ...,
    *,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    start: Sequence[float] = ...,
    end: Sequence[float] = ...,
    orientation: npt.ArrayLike = ...,
    speed: float = ...,
    dt: float = ...,
    payload: float = ...,
    payload_cog: Sequence[float] = ...,
    gain: float = ...,
    initial_error: float = ...,
    max_samples: int = ...,
) -> Study: ...
