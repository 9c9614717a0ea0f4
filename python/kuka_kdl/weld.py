"""The welding job (task::runWeldJob), as ``kuka-kdl weld``: a weld program (by default the KR-16KS welding
paper's 11 points) checked against the paper, placed in the cell, solved by closed-form IK in one KUKA
Status, timed as PTP and LIN motions under the axis limits, with the torques along the path (KDL's RNE)
and every limit checked.

``run()`` returns a WeldJob whose ``to_json()`` is byte for byte what ``kuka-kdl weld --json`` prints
with the same options and the same robot file (``--robot PATH``: the JSON's "model" field is the path).
"""
import os as _os

import numpy as _np

from . import _kuka_kdl, _report
from .dynamics import _warn_massless_text

_c = _kuka_kdl._weld

__all__ = ["WeldJob", "run", "paper_program_text", "PAPER_PROGRAM_LABEL", "DEFAULT_KRL_NAME", "DEFAULT_MAX_SAMPLES",
           "PlacementSearch",
           "search_placement", "DEFAULT_GRID", "MAX_PLACEMENTS"]

#: The "program" field of a run of the built-in program.
PAPER_PROGRAM_LABEL = "built-in: programs/kr16ks_welding_paper.weld"
#: The most path samples a job may take by default (task::WeldCell::max_samples).
DEFAULT_MAX_SAMPLES = int(_c.DEFAULT_MAX_SAMPLES)
#: The KRL module name of WeldJob.krl() by default (the CLI's --krl-name default).
DEFAULT_KRL_NAME = "weld_paper"


def paper_program_text():
    """The text of the built-in program (programs/kr16ks_welding_paper.weld, built into the library)."""
    return _c.paper_program_text()


class _Samples(_report._Samples):
    """The path samples: t (M,) s, segment (M,) int32, q, qd, qdd (M, 6) rad, rad/s, rad/s^2, tau (M, 6) N m,
    tcp (M, 4, 4) the TCP frame (FK of q) in base_link."""

    __slots__ = ("t", "segment", "q", "qd", "qdd", "tau", "tcp")

    def __repr__(self):
        return (f"Samples({len(self)} samples, t={_np.array2string(self.t, threshold=6, precision=3)}, "
                f"q{self.q.shape}, tau{self.tau.shape})")


class WeldJob(_report._Report):
    """The result of a welding job (task::WeldResult) with the CLI's reports.

    ok: solved and no limit exceeded. outcome: 'ok', 'limits_exceeded', 'no_solution' or 'invalid_input'.
    solved: every point solved and the path sampled (ok or limits_exceeded). message: why not ok (None when
    ok). where: the point, move or cell field concerned ('' if none). status: the KUKA Status used (-1 if
    none). feasible_statuses, points (list of dicts as in the JSON: the paper check and errata, Status,
    Turn, q in degrees, ...), joints (per-axis usage dicts), margins, violations, notes, duration (s).
    Arrays (float64): frames (P, 4, 4) the TCP targets in base_link; task_frames (P, 4, 4) the composed
    program frames; q (P, 6) the joint solutions (rad; NaN rows for points not solved); samples (see
    _Samples). The fields come from the C++ result, as the JSON has them. to_dict(): the parsed JSON;
    to_json(): the JSON text (indent 2, final newline); summary_text(), to_csv(): the CLI's summary.txt
    and weld_path.csv. krl(name): the KRL module (src, dat text) of a solved job; write_krl(directory, name)
    writes its two files.
    """

    __slots__ = ("_fields", "outcome", "solved", "where", "status", "frames", "task_frames", "q", "samples")

    def __init__(self, native):
        self._native = native["native"]
        self._fields = native["fields"]
        self.outcome = native["outcome"]
        self.solved = bool(native["solved"])
        self.where = native["where"]
        self.status = native["status"]
        p = native["points"]
        self.frames, self.task_frames, self.q = p["frames"], p["task_frames"], p["q"]
        self.samples = _Samples(native["samples"])

    ok = property(lambda self: self.outcome == "ok")
    message = property(lambda self: self._fields["message"])
    program = property(lambda self: self._fields["program"], doc="the program's label (path or source name)")
    program_name = property(lambda self: self._fields["program_name"])
    model = property(lambda self: self._fields["model"], doc="the robot's URDF path")
    feasible_statuses = property(lambda self: list(self._fields["feasible_statuses"]))
    points = property(lambda self: self._fields["points"])
    joints = property(lambda self: self._fields["joints"])
    margins = property(lambda self: self._fields["margins"])
    violations = property(lambda self: list(self._fields["violations"]))
    notes = property(lambda self: list(self._fields["notes"]))
    collisions = property(lambda self: self._fields["collisions"],
                          doc="stage 6: the path's collision check (checked, first_collision, min_clearance, ...)")
    duration = property(lambda self: self._fields["duration_s"], doc="s")
    payload = property(lambda self: self._fields["payload_kg"], doc="kg")

    def to_json(self):
        """The JSON text of ``kuka-kdl weld --json`` (task::weldJson)."""
        return self._native.json()

    def to_dict(self):
        """json.loads(self.to_json()) (a fresh copy)."""
        return super().to_dict()

    def krl(self, name=DEFAULT_KRL_NAME):
        """The KRL module of a solved job (task::writeKrl): (src, dat), the text of NAME.src and NAME.dat byte
        for byte as ``kuka-kdl weld --out DIR --krl-name NAME`` writes them. $BASE and $TOOL from the cell,
        PTP HOME, every point as an E6POS (in BASE with TOOL, with Status and Turn) and an E6AXIS, PTP HOME.

        name: letters, digits and '_', starting with a letter, at most 24 characters (else ValueError).
        Raises ValueError for a job that is not solved (outcome no_solution or invalid_input), and for an arm
        whose joints are not KUKA axes (KRL's axis values would be wrong; the message says which joint):
        joint_program() is for those.
        """
        if not isinstance(name, str):
            raise TypeError(f"WeldJob.krl: name: expected a str, got {type(name).__name__}")
        return tuple(self._native.krl(name))

    def joint_program(self):
        """(csv, json): the job as a joint-space program, as ``kuka-kdl weld --out`` writes weld_program.csv and
        weld_program.json for an arm without KRL: HOME, every point with its motion, LIN speed (m/s), joint values
        (deg) and configuration, HOME. Raises ValueError for a job that is not solved."""
        return tuple(self._native.joint_program())

    def write_krl(self, directory, name=DEFAULT_KRL_NAME):
        """Writes NAME.src and NAME.dat (see krl()) into directory (which must exist); returns their paths."""
        src, dat = self.krl(name)
        paths = []
        for ext, text in ((".src", src), (".dat", dat)):
            path = _os.path.join(_os.fspath(directory), name + ext)
            with open(path, "w", encoding="utf-8", newline="") as f:
                f.write(text)
            paths.append(path)
        return tuple(paths)

    def __bool__(self):
        return self.ok

    def __repr__(self):
        s = (f"WeldJob(outcome={self.outcome!r}, program={self.program!r}, status={self.status}, "
             f"points={len(self.frames)}, samples={len(self.samples)}, duration={self.duration!r}")
        if self.message:
            s += f", message={self.message!r}"
        if self.violations:
            s += f", violations={len(self.violations)}"
        return s + ")"


def _robot(robot):
    if isinstance(robot, _kuka_kdl.RobotModel):
        return robot
    if isinstance(robot, (str, _os.PathLike)):
        from . import load_model
        return load_model(robot if robot in ("kr16ks", "kr6") else _os.fspath(robot))
    raise TypeError(f"weld.run: robot: expected 'kr16ks', 'kr6', a URDF path or a kuka_kdl.RobotModel, "
                    f"got {type(robot).__name__}")


def _program(program, source):
    """(value, is_text): None; a path (os.PathLike, or a str of one line); or program text (a str with a
    newline)."""
    if program is None:
        return None, False
    if isinstance(program, (_os.PathLike, bytes)):
        return _os.fsencode(program), False  # (bytes: a file name in any encoding survives)
    if isinstance(program, str):
        return (program, True) if "\n" in program else (_os.fsencode(program), False)
    raise TypeError(f"weld.run: program: expected None, a path or program text, got {type(program).__name__}")


def _number(value, what, kind=float, fn="weld.run"):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise TypeError(f"{fn}: {what}: expected a number, got {type(value).__name__}")
    if kind is int:
        if isinstance(value, (float, _np.floating)):
            raise TypeError(f"{fn}: {what}: expected an int, got {type(value).__name__}")
        return int(value)
    return float(value)


def _paths(paths, fn):
    if isinstance(paths, (str, bytes, _os.PathLike)):
        raise TypeError(f"{fn}: package_paths: expected a sequence of folders, got one {type(paths).__name__}")
    return [_os.fspath(p) for p in paths]


def _cell_and_robot(program, robot, cell, source, fn):
    """(program value, is_text, cell path or None, RobotModel): robot None takes the program's (or the cell
    file's) robot: line, else 'kr16ks'."""
    value, is_text = _program(program, source)
    if not isinstance(source, str):
        raise TypeError(f"{fn}: source: expected str, got {type(source).__name__}")
    if cell is not None:
        if not isinstance(cell, (str, bytes, _os.PathLike)):
            raise TypeError(f"{fn}: cell: expected a path or None, got {type(cell).__name__}")
        cell = _os.fsencode(cell)
    if robot is None:
        robot = _c.program_robot(value, is_text, source, cell) or "kr16ks"
    return value, is_text, cell, _robot(robot)


def _link(name, what, fn):
    if name is None:
        return ""
    if not isinstance(name, str):
        raise TypeError(f"{fn}: {what}: expected a link name (str) or None, got {type(name).__name__}")
    return name


def run(program=None, robot=None, *, cell=None, base=None, tip=None, home=None, placement=None, tool=None,
        payload=None, status=-1, dt=0.01, ptp_override=1.0, source="<string>", max_samples=DEFAULT_MAX_SAMPLES,
        collisions=True, package_paths=()):
    """Runs a welding job, as ``kuka-kdl weld --json``.

    program: None (the built-in paper program), a path (os.PathLike, or a str without a newline), or the
    text of a program (a str with a newline; ``source`` names it in messages and in the result).
    cell: a cell file (docs/welding.md#your-own-arm) whose cell lines replace the program's, or None.
    robot: 'kr16ks' or 'kr6' (the package's models), a URDF path, or a RobotModel; None: the program's (or the
    cell file's) robot: line, else 'kr16ks'. base, tip: the chain's ends (None: the cell's base:/tip:, else
    base_link or the root, and flange, else tool0 or the end of the serial chain); the tool is on the tip.
    home: the job's start and end, n joint values (rad); None: the cell's home:, else KUKA's HOME on a KUKA arm,
    else 0 (or the middle of the range) per axis. placement: the workpiece (task) frame in the base, tool: the
    TCP in the tip frame, each as KUKA X, Y, Z, A, B, C (mm, deg) or a 4x4 matrix (m; its rotation orthonormal to
    1e-6 with determinant +1); None: the cell's, else the documented defaults (docs/welding.md). payload: the
    tool's mass at the tip (kg; None: the cell's, else the default 4). status: the
    KUKA Status of every point (0..7; -1: the one with the largest margins). dt: sample period (s).
    ptp_override: PTP speed as a fraction of the axis limits (0.01..1, rounded to whole percent).
    max_samples: the most path samples the job may take (task::WeldCell::max_samples): a
    longer path (duration / dt) is refused before it is sampled, the WeldJob's message
    giving the estimate. collisions: check every path sample for collisions (the robot's links without the
    adjacent pairs, the program's tool_shape and object lines), as the CLI does; False: as --no-collisions.
    package_paths: folders package:// collision meshes are looked for in (then $ROS_PACKAGE_PATH).
    Ctrl-C stops the job (KeyboardInterrupt) within a fraction of a second.

    Raises kuka_kdl.ProgramError (source, line) for a program or cell file that does not parse or cannot be
    read, kuka_kdl.ModelError for a robot that does not load or a link it does not have, ValueError with the
    library's message for an invalid cell field (task::validateWeldCell; a HOME outside the limits or of the
    wrong length), TypeError for arguments of the wrong type. A job that is not solvable is not an exception:
    see WeldJob.outcome. The job runs with the GIL released.
    """
    value, is_text, cell, model = _cell_and_robot(program, robot, cell, source, "weld.run")
    if payload is not None:
        payload = _number(payload, "payload")
    native = _c.run(model, value, is_text, source, cell, _link(base, "base", "weld.run"), _link(tip, "tip", "weld.run"),
                    home, placement, tool, payload, _number(status, "status", int), _number(dt, "dt"),
                    _number(ptp_override, "ptp_override"), max_samples, bool(collisions),
                    _paths(package_paths, "weld.run"))
    _warn_massless_text(native["massless_warning"])
    return WeldJob(native)


#: The default placement grid (task::PlacementGrid, docs/welding.md): X, Y, Z (mm) ranges and step, A (deg)
#: range and step, the acceptance limits (reach ratio, wrist centre's distance from A1 in m) and the sample
#: period of the evaluated jobs (s). 80,325 placements.
DEFAULT_GRID = dict(x=(700.0, 1700.0), y=(-2100.0, -900.0), z=(-1300.0, -500.0), step=50.0, a=(0.0, 120.0),
                    a_step=15.0, max_reach_ratio=0.85, min_wrist_axis_distance=0.3, dt=0.05)
#: Most placements a grid may have (task::kMaxPlacements).
MAX_PLACEMENTS = int(_c.MAX_PLACEMENTS)


class PlacementSearch:
    """The result of a placement search (task::PlacementSearchResult).

    found: a placement was accepted; outcome: 'ok' or 'no_solution' (message: why). placement: KUKA X, Y, Z,
    A, B, C (mm, deg) of the best workpiece BASE (B = C = 0), placement_frame its 4x4 matrix (m); score: the
    smaller of the axis-limit margin along the path and |A5| (deg); evaluated, accepted: placements counted;
    rejected: the placements rejected per reason (a dict: "out of reach", "no configuration", "shoulder margin",
    "reach ratio", "path limits", "effort limit", "collision"); best_rejected: when none is found, a dict of the placement that
    came nearest (placement as KUKA X, Y, Z, A, B, C), its reason and detail (the numbers that decide); else None;
    job: the WeldJob at the best placement (with the grid's dt), None when none is found.
    """

    __slots__ = ("found", "outcome", "message", "placement", "placement_frame", "score", "evaluated", "accepted",
                 "rejected", "best_rejected", "job")

    def __init__(self, native):
        self.found = bool(native["found"])
        self.outcome = native["outcome"]
        self.message = native["message"] or None
        self.score = native["score"] if self.found else None
        self.evaluated, self.accepted = native["evaluated"], native["accepted"]
        self.rejected = dict(native["rejected"])
        b = native["best_rejected"]
        self.best_rejected = None if b is None else dict(
            placement=tuple(_kuka_kdl.to_kuka_xyzabc(b["placement"]).tolist()), reason=b["reason"], detail=b["detail"])
        self.job = WeldJob(native["job"]) if self.found else None
        self.placement_frame = native["placement"] if self.found else None
        self.placement = tuple(_kuka_kdl.to_kuka_xyzabc(self.placement_frame).tolist()) if self.found else None

    def __bool__(self):
        return self.found

    def __repr__(self):
        if not self.found:
            return f"PlacementSearch(found=False, evaluated={self.evaluated}, message={self.message!r})"
        p = ", ".join(f"{v:.0f}" for v in self.placement)
        return (f"PlacementSearch(placement=({p}), score={self.score:.1f}, accepted={self.accepted}, "
                f"evaluated={self.evaluated})")


_SEARCH = "weld.search_placement"


def _range(value, what):
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise TypeError(f"weld.search_placement: {what}: expected (min, max), got {value!r}") from None
    return _number(lo, what, fn=_SEARCH), _number(hi, what, fn=_SEARCH)


def search_placement(program=None, robot=None, *, cell=None, base=None, tip=None, home=None, x=DEFAULT_GRID["x"], y=DEFAULT_GRID["y"],
                     z=DEFAULT_GRID["z"], step=DEFAULT_GRID["step"], a=DEFAULT_GRID["a"],
                     a_step=DEFAULT_GRID["a_step"], max_reach_ratio=DEFAULT_GRID["max_reach_ratio"],
                     min_wrist_axis_distance=DEFAULT_GRID["min_wrist_axis_distance"], dt=DEFAULT_GRID["dt"],
                     tool=None, payload=None, status=-1, ptp_override=1.0, threads=0, progress=None,
                     source="<string>", collisions=True, package_paths=()):
    """Searches the grid of workpiece placements for the one that gives the job the largest margins, as
    ``kuka-kdl weld --search-placement`` (task::searchPlacement; docs/welding.md).

    program, robot, cell, base, tip, home, tool, payload, status, ptp_override, source: as run(). The grid (inclusive): x, y, z
    (min, max) in mm with step, a (min, max) in deg with a_step (B = C = 0); a placement is accepted when the
    job is solved within every limit, the reach ratio is at most max_reach_ratio and the wrist centre at least
    min_wrist_axis_distance (m) from A1; dt: the evaluated jobs' sample period (s). threads: workers (0 = all
    cores, at most 256); the result does not depend on it. progress: callable(done, total) called with the
    GIL now and then; an exception from it, and Ctrl-C, stop the search and propagate. collisions,
    package_paths: as run(); with collisions the accepted placements are run with the collision check in score
    order until one is collision-free. PlacementSearch.rejected counts the placements rejected per reason;
    PlacementSearch.best_rejected is, when none is accepted, the one that came nearest and why.

    Raises ValueError for a bad grid (a step not finite and > 0, more than MAX_PLACEMENTS placements) or cell,
    TypeError for arguments of the wrong type, as run(). No accepted placement is not an exception:
    PlacementSearch.found is False. Runs with the GIL released.
    """
    value, is_text, cell, model = _cell_and_robot(program, robot, cell, source, _SEARCH)
    if payload is not None:
        payload = _number(payload, "payload", fn=_SEARCH)
    if progress is not None and not callable(progress):
        raise TypeError("weld.search_placement: progress: expected a callable(done, total) or None")
    grid = {}
    for name, r in (("x", x), ("y", y), ("z", z), ("a", a)):
        grid[name + "_min"], grid[name + "_max"] = _range(r, name)
    for name, v in (("step", step), ("a_step", a_step), ("max_reach_ratio", max_reach_ratio),
                    ("min_wrist_axis_distance", min_wrist_axis_distance), ("dt", dt)):
        grid[name] = _number(v, name, fn=_SEARCH)
    threads = _number(threads, "threads", int, _SEARCH)
    status = _number(status, "status", int, _SEARCH)
    ptp_override = _number(ptp_override, "ptp_override", fn=_SEARCH)
    native = _c.search_placement(model, value, is_text, source, cell, _link(base, "base", _SEARCH),
                                 _link(tip, "tip", _SEARCH), home, tool, payload, status, ptp_override, grid, threads,
                                 progress, bool(collisions), _paths(package_paths, _SEARCH))
    _warn_massless_text(native["massless_warning"])
    return PlacementSearch(native)
