import os
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

_Severity = Literal["info", "warning", "error"]

DEFAULT_STATES: int
DEFAULT_SEED: int

class Finding:
    __match_args__ = ("code", "severity", "element", "line", "message")  # (a dataclass)
    code: str
    severity: _Severity
    element: str
    line: int
    message: str
    def __init__(self, code: str, severity: str, element: str, line: int, message: str) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Report:
    def __init__(self, native: Any, strict: bool = False) -> None: ...  # (built by the package, not by callers)
    strict: bool
    findings: List[Finding]
    metrics: Dict[str, float]
    @property
    def valid(self) -> bool: ...
    @property
    def source(self) -> str: ...
    @property
    def robot_name(self) -> str: ...
    @property
    def loaded(self) -> bool: ...
    @property
    def io_error(self) -> bool: ...
    @property
    def counts(self) -> Dict[str, int]: ...
    def has(self, code: str) -> bool: ...
    def by_severity(self, severity: _Severity) -> List[Finding]: ...
    def to_json(self, indent: int = ...) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __bool__(self) -> bool: ...
    def __repr__(self) -> str: ...

_Path = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]

def validate_file(
    path: _Path,
    *,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    chain_checks: bool = ...,
    states: int = ...,
    seed: int = ...,
    strict: bool = ...,
) -> Report: ...
def validate_string(
    text: Union[str, bytes],
    source: str = ...,
    *,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    chain_checks: bool = ...,
    states: int = ...,
    seed: int = ...,
    strict: bool = ...,
) -> Report: ...
def validate(
    path_or_text: Union[str, bytes, "os.PathLike[str]"],
    *,
    base: Optional[str] = ...,
    tip: Optional[str] = ...,
    chain_checks: bool = ...,
    states: int = ...,
    seed: int = ...,
    strict: bool = ...,
    source: str = ...,
) -> Report: ...
def codes() -> List[Tuple[str, _Severity, str]]: ...
