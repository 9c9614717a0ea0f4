#!/usr/bin/env python3
"""Plots of a `kuka-kdl trajectory` run (the KR 6 chapter's Fig. 17-19 and more).

    python3 plot_trajectory.py DIR [--describe]   # reads DIR/trajectory.csv (and DIR/summary.json), writes DIR/*.png

Needs python3-matplotlib (Debian). Exits 2 with a message if the CSV or matplotlib is missing. Curves
are decimated to a few thousand points; each PNG is written to a temporary name and renamed. With the
folder's summary.json, the torque plot names the payload and lists each joint's effort limit with its peak
torque against it, and marks "(assumed)" what the summary's "assumed" names (the shipped models' effort
limits, the default payload), explained at the foot; without it (or without the key, an older folder) the
plots mark nothing. --describe prints what each figure says (plot_common.describe).
"""
import math
import os

from plot_common import (assumed, assumed_lines, assumed_suffix, foot_note, output_dir, pyplot, read_json, read_samples,
                         run, save)


def summary_of(out):
    """DIR/summary.json, or {} when the folder has none (the plots then say less)."""
    path = os.path.join(out, "summary.json")
    return read_json(path) if os.path.exists(path) else {}


def effort_note(summary, joints, assumptions):
    """One line: each joint's effort limit and its peak torque as a share of it; "" without the limits."""
    limits, peaks = summary.get("effort_limit"), summary.get("max_abs_tau")
    if not isinstance(limits, list) or not isinstance(peaks, list) or len(limits) != len(joints):
        return ""
    parts = []
    for j, lim, peak in zip(joints, limits, peaks):
        if isinstance(lim, (int, float)) and math.isfinite(lim) and lim > 0:
            parts.append(f"{j} {lim:g} ({100 * peak / lim:.0f} %)")
        else:
            parts.append(f"{j} none")
    return assumed_suffix("effort limit", "effort_limits", assumptions) + " [N·m] (peak |τ| / limit): " + \
        ", ".join(parts)


def main(argv):
    out = output_dir(argv, "plot_trajectory.py")
    plt = pyplot()
    rows = read_samples(os.path.join(out, "trajectory.csv"))
    summary = summary_of(out)
    assumptions = assumed(summary)
    t = [float(r["t"]) for r in rows]
    joints = [k[2:] for k in rows[0] if k.startswith("q_")]
    robot = summary.get("robot", "")
    payload = summary.get("payload_kg")
    load = "" if payload is None else ", payload " + assumed_suffix(f"{payload:g} kg", "payload", assumptions)

    def series(prefix, j, scale=1.0):
        return [scale * float(r[prefix + j]) for r in rows]

    panels = [("q_", "joint position [deg]", 57.29577951308232, "joint positions", ()),
              ("qd_", "joint velocity [deg/s]", 57.29577951308232, "joint velocities", ()),
              ("qdd_", "joint acceleration [deg/s²]", 57.29577951308232, "joint accelerations", ()),
              ("tau_", "joint torque (RNE) [N·m]", 1.0, "joint torques by RNE" + load, ("effort_limits", "payload"))]
    for prefix, label, scale, title, keys in panels:
        fig, ax = plt.subplots(figsize=(8, 5.2 if keys else 4.5))
        for j in joints:
            ax.plot(t, series(prefix, j, scale), label=j)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(label)
        ax.set_title(f"{robot} trajectory study: {title}".strip(), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(ncol=6, fontsize="small")
        foot = 0
        if keys:
            note = effort_note(summary, joints, assumptions)
            foot = foot_note(fig, ([note] if note else []) + assumed_lines(assumptions, keys))
        fig.tight_layout(rect=(0, foot, 1, 1))
        save(plt, fig, os.path.join(out, prefix.rstrip("_") + ".png"))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.5))
    a1.plot([float(r["x"]) for r in rows], [float(r["z"]) for r in rows], label="tool path")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("z [m]")
    a1.set_aspect("equal", adjustable="datalim")
    a1.grid(True, alpha=0.3)
    a1.set_title("tool path (side view)")
    a2.semilogy(t, [max(1e-12, 1000 * float(r["control_error"])) for r in rows])
    a2.set_xlabel("t [s]")
    a2.set_ylabel("resolved-rate tracking error [mm]")
    a2.grid(True, alpha=0.3)
    fig.tight_layout()
    save(plt, fig, os.path.join(out, "path_and_control.png"))
    return 0


if __name__ == "__main__":
    run(main, __file__)
