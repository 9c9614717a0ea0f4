from typing import Any, Dict, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import Chain

_ArrayLike = npt.ArrayLike
_F64 = npt.NDArray[np.float64]

GRAVITY: Tuple[float, float, float]

class MasslessWarning(RuntimeWarning): ...

class Payload:
    def __init__(
        self,
        mass: float,
        com: Sequence[float] = ...,
        inertia: Optional[_ArrayLike] = ...,
    ) -> None: ...
    @property
    def mass(self) -> float: ...
    @property
    def com(self) -> _F64: ...
    @property
    def inertia(self) -> _F64: ...
    def __eq__(self, other: object) -> bool: ...
    def __repr__(self) -> str: ...

_PayloadLike = Union[Payload, float, None]

class LagrangeEuler:
    def __init__(self, terms: Dict[str, Any]) -> None: ...  # (built by the package, not by callers)
    mass_matrix: _F64
    coriolis: _F64
    gravity: _F64
    tau: _F64
    potential_energy: Union[float, _F64]
    coriolis_tensor: Optional[_F64]
    def __repr__(self) -> str: ...

def rne(
    chain: Chain,
    q: _ArrayLike,
    qd: Optional[_ArrayLike] = ...,
    qdd: Optional[_ArrayLike] = ...,
    payload: _PayloadLike = ...,
    gravity: Sequence[float] = ...,
    wrench: Optional[_ArrayLike] = ...,
) -> _F64: ...
def lagrange_euler(
    chain: Chain,
    q: _ArrayLike,
    qd: Optional[_ArrayLike] = ...,
    qdd: Optional[_ArrayLike] = ...,
    payload: _PayloadLike = ...,
    gravity: Sequence[float] = ...,
    wrench: Optional[_ArrayLike] = ...,
    coriolis_tensor: bool = ...,
) -> LagrangeEuler: ...
def mass_matrix(chain: Chain, q: _ArrayLike, payload: _PayloadLike = ...) -> _F64: ...
def gravity_torques(
    chain: Chain, q: _ArrayLike, payload: _PayloadLike = ..., gravity: Sequence[float] = ...
) -> _F64: ...
def kdl_dynparam(
    chain: Chain,
    q: _ArrayLike,
    qd: Optional[_ArrayLike] = ...,
    payload: _PayloadLike = ...,
    gravity: Sequence[float] = ...,
) -> Dict[str, _F64]: ...
