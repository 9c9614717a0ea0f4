# Type stubs of the package kuka_kdl (python/kuka_kdl/__init__.py): the extension's names, the models it
# ships, and its submodules.
from os import PathLike
from typing import Union

from . import collision as collision
from . import dynamics as dynamics
from . import reach as reach
from . import trajectory as trajectory
from . import validation as validation
from . import weld as weld
from .validation import Finding as Finding, Report as Report, validate as validate
from ._kuka_kdl import (
    Chain as Chain,
    CollisionError as CollisionError,
    IkSolutions as IkSolutions,
    IkSolver as IkSolver,
    IkSolverError as IkSolverError,
    InputError as InputError,
    ModelError as ModelError,
    ProgramError as ProgramError,
    RobotModel as RobotModel,
    UnitWarning as UnitWarning,
    SolverPluginError as SolverPluginError,
    __version__ as __version__,
    detected_simd_level as detected_simd_level,
    from_kuka_xyzabc as from_kuka_xyzabc,
    ik_solver_names as ik_solver_names,
    kuka_status as kuka_status,
    load_solver_plugin as load_solver_plugin,
    kuka_turn as kuka_turn,
    status_turn_text as status_turn_text,
    to_kuka_xyzabc as to_kuka_xyzabc,
)

def model_path(name: str) -> str: ...
def load_model(name_or_path: Union[str, PathLike[str]]) -> RobotModel: ...
