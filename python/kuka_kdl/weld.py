"""The welding job (task::runWeldJob), as ``kuka-kdl weld``: a weld program (by default the KR-16KS welding
paper's 11 points) checked against the paper, placed in the cell, solved by closed-form IK in one KUKA
Status, timed as PTP and LIN motions under the axis limits, with the torques along the path (KDL's RNE)
and every limit checked.

``run()`` returns a WeldJob whose ``to_json()`` is byte for byte what ``kuka-kdl weld --json`` prints
with the same options and the same robot file (``--robot PATH``: the JSON's "model" field is the path).
"""
import json as _json
import os as _os

import numpy as _np

from . import _kuka_kdl

_c = _kuka_kdl._weld

__all__ = ["WeldJob", "run", "paper_program_text", "PAPER_PROGRAM_LABEL"]

#: The "program" field of a run of the built-in program.
PAPER_PROGRAM_LABEL = "built-in: programs/kr16ks_welding_paper.weld"


def paper_program_text():
    """The text of the built-in program (programs/kr16ks_welding_paper.weld, built into the library)."""
    return _c.paper_program_text()


class _Samples:
    """The path samples: t (M,) s, segment (M,) int32, q, qd, qdd (M, 6) rad, rad/s, rad/s^2, tau (M, 6) N m,
    tcp (M, 4, 4) the TCP frame (FK of q) in base_link."""

    __slots__ = ("t", "segment", "q", "qd", "qdd", "tau", "tcp")

    def __init__(self, d):
        for k in self.__slots__:
            setattr(self, k, d[k])

    def __len__(self):
        return len(self.t)

    def __repr__(self):
        return (f"Samples({len(self)} samples, t={_np.array2string(self.t, threshold=6, precision=3)}, "
                f"q{self.q.shape}, tau{self.tau.shape})")


class WeldJob:
    """The result of a welding job (task::WeldResult) with its JSON report.

    ok: solved and no limit exceeded. outcome: 'ok', 'limits_exceeded', 'no_solution' or 'invalid_input'.
    solved: every point solved and the path sampled (ok or limits_exceeded). message: why not ok (None when
    ok). where: the point, move or cell field concerned ('' if none). status: the KUKA Status used (-1 if
    none). feasible_statuses, points (list of dicts as in the JSON: the paper check and errata, Status,
    Turn, q in degrees, ...), joints (per-axis usage dicts), margins, violations, notes, duration (s).
    Arrays (float64): frames (P, 4, 4) the TCP targets in base_link; task_frames (P, 4, 4) the composed
    program frames; q (P, 6) the joint solutions (rad; NaN rows for points not solved); samples (see
    _Samples). to_dict(): the parsed JSON; to_json(): the JSON text (indent 2, final newline).
    """

    __slots__ = ("_json", "_dict", "outcome", "solved", "where", "status", "frames", "task_frames", "q", "samples")

    def __init__(self, native):
        self._json = native["json"].decode("utf-8")
        self._dict = _json.loads(self._json)
        self.outcome = native["outcome"]
        self.solved = bool(native["solved"])
        self.where = native["where"]
        self.status = native["status"]
        p = native["points"]
        self.frames, self.task_frames, self.q = p["frames"], p["task_frames"], p["q"]
        self.samples = _Samples(native["samples"])

    ok = property(lambda self: self.outcome == "ok")
    message = property(lambda self: self._dict["message"])
    program = property(lambda self: self._dict["program"], doc="the program's label (path or source name)")
    program_name = property(lambda self: self._dict["program_name"])
    model = property(lambda self: self._dict["model"], doc="the robot's URDF path")
    feasible_statuses = property(lambda self: list(self._dict["feasible_statuses"]))
    points = property(lambda self: self._dict["points"])
    joints = property(lambda self: self._dict["joints"])
    margins = property(lambda self: self._dict["margins"])
    violations = property(lambda self: list(self._dict["violations"]))
    notes = property(lambda self: list(self._dict["notes"]))
    duration = property(lambda self: self._dict["duration_s"], doc="s")
    payload = property(lambda self: self._dict["payload_kg"], doc="kg")

    def to_json(self):
        """The JSON text of ``kuka-kdl weld --json`` (task::weldJson)."""
        return self._json

    def to_dict(self):
        """json.loads(self.to_json()) (a fresh copy)."""
        return _json.loads(self._json)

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
    if isinstance(program, _os.PathLike):
        return _os.fspath(program), False
    if isinstance(program, str):
        return program, "\n" in program
    raise TypeError(f"weld.run: program: expected None, a path or program text, got {type(program).__name__}")


def _number(value, what, kind=float):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise TypeError(f"weld.run: {what}: expected a number, got {type(value).__name__}")
    if kind is int:
        if isinstance(value, (float, _np.floating)):
            raise TypeError(f"weld.run: {what}: expected an int, got {type(value).__name__}")
        return int(value)
    return float(value)


def run(program=None, robot="kr16ks", *, placement=None, tool=None, payload=None, status=-1, dt=0.01,
        ptp_override=1.0, source="<string>"):
    """Runs a welding job, as ``kuka-kdl weld --json``.

    program: None (the built-in paper program), a path (os.PathLike, or a str without a newline), or the
    text of a program (a str with a newline; ``source`` names it in messages and in the result).
    robot: 'kr16ks' or 'kr6' (the package's models), a URDF path, or a RobotModel; the job runs on its
    base_link -> flange chain. placement: the workpiece (task) frame in base_link, tool: the TCP in the
    flange frame, each as KUKA X, Y, Z, A, B, C (mm, deg) or a 4x4 matrix (m; its rotation orthonormal to
    1e-6 with determinant +1); None: the documented defaults (docs/welding.md). payload: torch mass at the flange (kg; None: the default 4). status: the
    KUKA Status of every point (0..7; -1: the one with the largest margins). dt: sample period (s).
    ptp_override: PTP speed as a fraction of the axis limits (0.01..1, rounded to whole percent).

    Raises kuka_kdl.ProgramError (source, line) for a program that does not parse or cannot be read,
    kuka_kdl.ModelError for a robot that does not load, ValueError with the library's message for an
    invalid cell field (task::validateWeldCell), TypeError for arguments of the wrong type. A job that
    is not solvable is not an exception: see WeldJob.outcome. The job runs with the GIL released.
    """
    value, is_text = _program(program, source)
    if not isinstance(source, str):
        raise TypeError(f"weld.run: source: expected str, got {type(source).__name__}")
    model = _robot(robot)
    if payload is not None:
        payload = _number(payload, "payload")
    native = _c.run(model, value, is_text, source, placement, tool, payload, _number(status, "status", int),
                    _number(dt, "dt"), _number(ptp_override, "ptp_override"))
    return WeldJob(native)
