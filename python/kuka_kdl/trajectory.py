"""The KR 6 chapter's trajectory study (task::runTrajectoryStudy, docs/dynamics.md), as ``kuka-kdl trajectory``:
a straight Cartesian path at constant tool speed and fixed orientation, joint positions by closed-form IK,
velocities by the Jacobian inverse, accelerations by central differences, torques by KDL's RNE with a
payload checked against the Lagrange-Euler model, and a simulated resolved-rate tracking along the path.

``run()`` returns a Study whose ``to_json(csv=...)`` is byte for byte what ``kuka-kdl trajectory --json
--out DIR`` prints (csv = "DIR/trajectory.csv") with the same options and robot file, and whose
``to_csv()`` is the CLI's ``trajectory.csv``.
"""
import os as _os

import numpy as _np

from . import _kuka_kdl, _report
from .dynamics import _warn_massless

_c = _kuka_kdl._trajectory

__all__ = ["Study", "run", "DEFAULT_START", "DEFAULT_END", "DEFAULT_MAX_SAMPLES"]

#: The default path's ends (m): the oblique line of task::StudyOptions (the CLI's --from, --to).
DEFAULT_START = (1.1, -0.4, 1.5)
DEFAULT_END = (-0.2, 0.3, 1.7)
#: The most samples a study may take by default (task::StudyOptions::max_samples).
DEFAULT_MAX_SAMPLES = int(_c.DEFAULT_MAX_SAMPLES)


def _number(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise TypeError(f"trajectory.run: {what}: expected a number, got {type(value).__name__}")
    return float(value)


def _chain(robot, base, tip):
    if isinstance(robot, _kuka_kdl.Chain):
        if base is not None or tip is not None:
            raise TypeError("trajectory.run: base and tip are for a robot, not a Chain")
        return robot
    if isinstance(robot, (str, _os.PathLike)):
        from . import load_model
        robot = load_model(_os.fspath(robot))
    if isinstance(robot, _kuka_kdl.RobotModel):
        return robot.chain("base_link" if base is None else base, "flange" if tip is None else tip)
    raise TypeError(f"trajectory.run: robot: expected 'kr16ks', 'kr6', a URDF path, a RobotModel or a Chain, "
                    f"got {type(robot).__name__}")


class _Samples(_report._Samples):
    """The study's samples: t (M,) s; desired (M, 4, 4) the path frame; q, qd, qdd (M, 6) rad, rad/s, rad/s^2;
    tau (M, 6) N m by RNE, tau_le (M, 6) by Lagrange-Euler; manipulability (M,) sqrt(det(J J^T));
    control_error (M,) m, the simulated closed loop's position error."""

    __slots__ = ("t", "desired", "q", "qd", "qdd", "tau", "tau_le", "manipulability", "control_error")

    def __repr__(self):
        return f"Samples({len(self)} samples, q{self.q.shape}, tau{self.tau.shape})"


class Study(_report._Report):
    """A trajectory study's result (task::StudyResult).

    ok: the study succeeded; outcome: 'ok' or 'no_solution' (a sample out of reach, the IK branch lost, a
    torque not finite; ``message`` and ``where`` say which); samples (see _Samples; on failure the samples
    up to it, possibly none). joint_names, max_abs_tau (N m), max_abs_qd (rad/s), velocity_limit (rad/s),
    effort_limit (N m, inf where the URDF gives none; not checked): (6,) per joint; joints_over_speed_limit;
    max_rel_diff_le (RNE vs Lagrange-Euler), min_manipulability, final_control_error (m); assumed: the
    report's "assumed" object as a dict (key "effort_limits" for the shipped models' limits, "payload" for
    the default payload, each with its one-line explanation; empty when nothing is assumed).
    to_json(csv), to_dict(csv), to_csv(), summary_text(): the CLI's reports (a ValueError when the study did
    not succeed).
    """

    __slots__ = ("outcome", "message", "where", "samples", "joint_names", "max_abs_tau", "max_abs_qd",
                 "velocity_limit", "effort_limit", "max_rel_diff_le", "min_manipulability", "final_control_error",
                 "assumed")

    def __init__(self, native):
        self._native = native
        self.outcome = native.outcome
        self.message = native.message or None
        self.where = native.where
        self.samples = _Samples(native.arrays())
        s = native.summary()
        self.joint_names = list(s["joint_names"])
        for k in ("max_abs_tau", "max_abs_qd", "velocity_limit", "effort_limit"):
            setattr(self, k, _np.array(s[k], dtype=_np.float64))
        self.assumed = dict(s["assumed"])
        self.max_rel_diff_le = s["max_rel_diff_le"]
        self.min_manipulability = s["min_manipulability"]
        self.final_control_error = s["final_control_error"]

    ok = property(lambda self: self.outcome == "ok")

    @property
    def joints_over_speed_limit(self):
        """The joints whose largest speed exceeds their limit."""
        if not self.ok:
            return []
        return [n for n, v, lim in zip(self.joint_names, self.max_abs_qd, self.velocity_limit) if v > lim]

    def to_json(self, csv="trajectory.csv"):
        """The JSON text of ``kuka-kdl trajectory --json`` (task::trajectoryJson); csv: its "csv" field (the CLI
        writes "DIR/trajectory.csv")."""
        if not isinstance(csv, (str, _os.PathLike)):
            raise TypeError(f"Study.to_json: csv: expected a str, got {type(csv).__name__}")
        return self._native.json(_os.fspath(csv))

    def __bool__(self):
        return self.ok

    def __repr__(self):
        s = f"Study(outcome={self.outcome!r}, samples={len(self.samples)}"
        if self.message:
            s += f", message={self.message!r}"
        return s + ")"


def run(robot="kr6", *, base=None, tip=None, start=DEFAULT_START, end=DEFAULT_END, orientation=(0.0, 0.0, 0.0),
        speed=0.25, dt=0.002, payload=16.0, payload_cog=(0.0, 0.0, 0.1), gain=20.0, initial_error=0.005,
        max_samples=DEFAULT_MAX_SAMPLES):
    """Runs the trajectory study, as ``kuka-kdl trajectory --json``.

    robot: 'kr6', 'kr16ks', a URDF path or a RobotModel (its chain base -> tip, default base_link -> flange,
    the CLI's), or a kuka_kdl.Chain (6 joints, OPW-class). start, end: the path's ends, tip position in the
    base frame (m; the CLI's --from, --to). orientation: the fixed tip orientation, roll, pitch, yaw (rad;
    the CLI's --rpy, KDL::Rotation::RPY) or a 3x3 rotation / 4x4 frame. speed: tool speed (m/s). dt: sample
    period (s). payload: kg at the tip, payload_cog its centre of mass in the tip frame (m). gain: the
    resolved-rate K (1/s); initial_error: the control run's start offset along x (m). max_samples: the most
    samples the study may take (task::StudyOptions::max_samples): a longer path (length / speed / dt) is
    refused before any work (ValueError with the estimate). Ctrl-C stops the study (KeyboardInterrupt).
    A chain with links that have no mass warns with kuka_kdl.dynamics.MasslessWarning (its torques leave them
    out), as ``kuka-kdl trajectory`` does on stderr.

    Raises ValueError with the library's message for invalid options (task::validateStudyOptions, naming the
    field) or a chain that is not 6-joint OPW-class, TypeError for arguments of the wrong type. A path the arm
    cannot follow is not an exception: Study.outcome is 'no_solution'. Runs with the GIL released.
    """
    c = _chain(robot, base, tip)
    _warn_massless(c)
    native = _c.run(c, start, end, orientation, _number(speed, "speed"), _number(dt, "dt"),
                    _number(payload, "payload"), payload_cog, _number(gain, "gain"),
                    _number(initial_error, "initial_error"), max_samples)
    return Study(native)
