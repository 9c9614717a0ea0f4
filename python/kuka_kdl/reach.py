"""The reachability map of an arm (task::computeReachMap), as ``kuka-kdl reach``: a voxel grid over the work
envelope, a set of tool orientations at every voxel centre, and per voxel the fraction of them reached
inside the joint limits and the best manipulability, solved in bulk by the closed-form IK on all cores
(docs/reach.md).

``compute()`` returns a ReachMap whose ``to_json()`` is byte for byte what ``kuka-kdl reach --json`` prints
with the same options and the same robot file (the JSON's "model" field is the path), and whose
``to_csv()`` is the CLI's ``reach.csv``.
"""
import os as _os

from . import _kuka_kdl, _report

_c = _kuka_kdl._reach

__all__ = ["ReachMap", "compute", "manipulability", "MAX_VOXELS", "MAX_ORIENTATIONS", "DEFAULT_MAX_TARGETS"]

#: Most voxels a map may have (task::kMaxReachVoxels); a finer grid is a ValueError.
MAX_VOXELS = int(_c.MAX_VOXELS)
#: Most orientations per voxel, directions x turns (task::kMaxReachOrientations).
MAX_ORIENTATIONS = int(_c.MAX_ORIENTATIONS)
#: The most IK targets a map may solve by default (task::ReachOptions::max_targets).
DEFAULT_MAX_TARGETS = int(_c.DEFAULT_MAX_TARGETS)


def _chain(chain_or_robot, base, tip, what):
    """A kuka_kdl.Chain as given, or the chain base -> tip of a RobotModel, 'kr16ks' / 'kr6' or a URDF path."""
    if isinstance(chain_or_robot, _kuka_kdl.Chain):
        if base is not None or tip is not None:
            raise TypeError(f"{what}: base and tip are for a robot, not a Chain")
        return chain_or_robot
    if isinstance(chain_or_robot, (str, _os.PathLike)):
        from . import load_model
        chain_or_robot = load_model(_os.fspath(chain_or_robot))
    if isinstance(chain_or_robot, _kuka_kdl.RobotModel):
        return chain_or_robot.chain(base, tip)  # None: the CLI's defaults (RobotModel::defaultChain)
    raise TypeError(f"{what}: chain: expected a kuka_kdl.Chain, a RobotModel, 'kr16ks', 'kr6' or a URDF path, "
                    f"got {type(chain_or_robot).__name__}")


def _int(value, what):
    import numpy as np
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"reach.compute: {what}: expected an int, got {type(value).__name__}")
    return int(value)


def _float(value, what):
    import numpy as np
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"reach.compute: {what}: expected a number, got {type(value).__name__}")
    return float(value)


class ReachMap(_report._Report):
    """A computed reachability map (task::ReachMap).

    Voxels in grid order (x fastest, then y, then z; ``shape`` is (nx, ny, nz)): ``centres`` (V, 3) float64
    in the chain's base frame (m), ``reached`` (V,) uint32 the orientations reached inside the limits,
    ``fraction`` (V,) float64 = reached / orientations, ``manipulability`` (V,) float64 the best |det J|
    (m^3; 0 where none is reached). ``orientations`` (K, 3, 3): the sampled tip orientations.
    ``summary`` and ``geometry``: dicts of task::ReachSummary and task::ReachGeometry (m, m^3).
    ``to_json(slice_z=None)``, ``to_csv()``, ``summary_text()``: the CLI's reports.
    """

    __slots__ = ("resolution", "point", "shape", "centres", "reached", "fraction", "manipulability",
                 "orientations", "summary", "geometry")

    def __init__(self, native):
        self._native = native
        self.resolution = native.resolution
        self.point = native.point
        self.shape = tuple(native.shape)
        a = native.arrays()
        self.centres, self.reached, self.fraction = a["centres"], a["reached"], a["fraction"]
        self.manipulability, self.orientations = a["manipulability"], a["orientations"]
        self.summary = native.summary()
        self.geometry = native.geometry()

    def __len__(self):
        return len(self.reached)

    def grid(self, name="fraction"):
        """A per-voxel array ('fraction', 'reached' or 'manipulability') as (nz, ny, nx), indexed [k, j, i]."""
        if name not in ("fraction", "reached", "manipulability"):
            raise ValueError(f"ReachMap.grid: name: expected 'fraction', 'reached' or 'manipulability', got {name!r}")
        nx, ny, nz = self.shape
        return getattr(self, name).reshape(nz, ny, nx)

    def to_json(self, slice_z=None):
        """The JSON text of ``kuka-kdl reach --json`` (task::reachJson); slice_z: the XY slice height written
        in it (m; None: the wrist centre's height at all axes 0, as the CLI's default)."""
        if slice_z is not None:
            slice_z = float(slice_z)
        return self._native.json(slice_z)

    def __repr__(self):
        s = self.summary
        return (f"ReachMap({s['voxels']} voxels {self.shape}, resolution={self.resolution!r}, point={self.point!r}, "
                f"orientations={len(self.orientations)}, reachable={s['reachable']}, dexterous={s['dexterous']})")


def compute(chain, *, base=None, tip=None, resolution=0.1, directions=32, turns=4, orientation=None, point="tip",
            region=None, threads=0, progress=None, max_targets=DEFAULT_MAX_TARGETS):
    """The reachability map of a chain, as ``kuka-kdl reach --json``.

    chain: a kuka_kdl.Chain, or a RobotModel, 'kr16ks', 'kr6' or a URDF path with base (default 'base_link',
    else the root) and tip (default 'tool0', else the serial end: RobotModel.chain, the CLI's defaults). resolution: the voxel edge (m). directions x turns: the sampled tip orientations
    (Fibonacci sphere of the tip z axis, turns about it; the CLI's --orientations and --turns), or
    orientation: one fixed tip orientation, a 3x3 rotation or a 4x4 frame in the chain's base frame (KUKA's
    A, B, C: ``kuka_kdl.from_kuka_xyzabc([0, 0, 0, A, B, C])``). point: 'tip' or 'wrist_centre'. region: only
    the box (xmin, ymin, zmin, xmax, ymax, zmax) (m, base frame). threads: worker threads (0 = all cores).
    progress: callable(done, total) called with the GIL between chunks of targets; an exception from it, and
    Ctrl-C, stop the map and propagate. max_targets: the most IK targets (voxels x orientations) the map may
    solve (task::ReachOptions::max_targets): more is refused before any work (ValueError with the estimate).

    Raises ValueError with the library's message for bad options (too many voxels: more than MAX_VOXELS;
    more than MAX_ORIENTATIONS orientations; a chain that is not OPW-class), TypeError for arguments of the
    wrong type. Runs with the GIL released.
    """
    c = _chain(chain, base, tip, "reach.compute")
    if not isinstance(point, str):
        raise TypeError(f"reach.compute: point: expected 'tip' or 'wrist_centre', got {type(point).__name__}")
    native = _c.compute(c, _float(resolution, "resolution"), _int(directions, "directions"), _int(turns, "turns"),
                        orientation, point, region, _int(threads, "threads"), progress,
                        _int(max_targets, "max_targets"))
    return ReachMap(native)


def manipulability(chain, q):
    """Yoshikawa's manipulability |det J| (m^3) of an OPW-class chain at joint values q (6,) -> float, or
    (N, 6) -> (N,) float64, by its closed form (task::opwManipulability; docs/reach.md).

    Raises ValueError for a chain that is not OPW-class or q of another shape, TypeError for q not numeric.
    """
    if not isinstance(chain, _kuka_kdl.Chain):
        raise TypeError(f"reach.manipulability: chain: expected a kuka_kdl.Chain, got {type(chain).__name__}")
    return _c.manipulability(chain, q)
