"""kuka_kdl: the KUKA KR 16 KS and KR 6 on orocos KDL, from Python and numpy.

Units are SI (m, rad, kg, N, N m) except KUKA's own X, Y, Z (mm) and A, B, C (deg); frames are 4x4
row-major homogeneous numpy arrays.
"""
import os as _os

from ._kuka_kdl import *  # noqa: F401,F403
from ._kuka_kdl import __version__  # noqa: F401
from . import collision, dynamics, reach, trajectory, validation, weld  # noqa: F401
from .validation import Finding, Report, validate  # noqa: F401

_MODELS = ("kr16ks", "kr6")


def model_path(name):
    """The path of a model shipped with the package: "kr16ks" (KR 16 KS) or "kr6" (KR 6)."""
    if name not in _MODELS:
        raise ValueError(f"model_path: unknown model {name!r}; the package ships {', '.join(_MODELS)}")
    return _os.path.join(_os.path.dirname(__file__), "urdf", name + ".urdf")


def load_model(name_or_path):
    """A RobotModel from a shipped model's name ("kr16ks", "kr6") or a URDF file's path."""
    if name_or_path in _MODELS:
        name_or_path = model_path(name_or_path)
    return RobotModel.from_file(name_or_path)  # noqa: F405
