#!/usr/bin/env python3
"""Plots of a `kuka-kdl weld --out DIR` run: joint angles, speeds and torques over time (with the
axis limits), and the tool path in 3-D with the program points.

    python3 plot_weld.py DIR [--describe]   # reads DIR/weld_path.csv and DIR/summary.json, writes DIR/weld_*.png

Needs python3-matplotlib (Debian). Exits 2 with a message if an input or matplotlib is missing. Curves
are decimated to a few thousand points (each move keeps its ends), each move is one polyline, and each
PNG is written to a temporary name and renamed. The values summary.json's "assumed" names (effort limits,
acceleration limits, payload) are marked "(assumed)" where drawn, and explained at the foot of each time
plot that depends on them; a summary without the key (an older folder) marks nothing. --describe prints
what each figure says (plot_common.describe).
"""
import itertools
import math
import re
import os

from plot_common import assumed, assumed_suffix, note_assumed, output_dir, pyplot, read_json, read_samples, run, save

# What each time plot depends on, of the values a summary may call assumed ("assumed" of summary.json): the
# path's timing on the acceleration limits, the torques also on the payload and their limits.
DEPENDS = {"weld_joints.png": ("acceleration_limits",), "weld_speeds.png": ("acceleration_limits",),
           "weld_torques.png": ("effort_limits", "payload", "acceleration_limits")}


def tool_path(plt, rows, summary, robot, path):
    """The TCP path in 3-D with the program points: grey PTP moves, red LIN seams (no assumed value)."""
    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_subplot(projection="3d")
    x = [float(r["x"]) for r in rows]
    y = [float(r["y"]) for r in rows]
    z = [float(r["z"]) for r in rows]
    # One polyline per move: grey for PTP, red for the LIN seams.
    previous_end = None
    for _, group in itertools.groupby(range(len(rows)), key=lambda k: rows[k]["segment"]):
        idx = ([previous_end] if previous_end is not None else []) + list(group)  # joined to the move before
        seam = rows[idx[-1]]["motion"] == "lin"
        ax.plot([x[k] for k in idx], [y[k] for k in idx], [z[k] for k in idx], color="C3" if seam else "0.6",
                lw=2.5 if seam else 0.8)
        previous_end = idx[-1]
    ax.plot([], [], color="0.6", lw=0.8, label="PTP (TCP)")
    ax.plot([], [], color="C3", lw=2.5, label="LIN (seams)")
    for p in summary["points"]:
        tx, ty, tz = (p["target"][i][3] for i in range(3))
        ax.scatter([tx], [ty], [tz], color="k", s=12)
        ax.text(tx, ty, tz, f" {p['index']}", fontsize=8)
    ax.scatter([0], [0], [0], color="C0", marker="^", s=60, label="robot base")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    spans = [max(v) - min(v) for v in (x + [0], y + [0], z + [0])]
    ax.set_box_aspect([max(s, 1e-3) for s in spans])  # equal scale on the three axes
    ax.set_title(f"{robot} weld job: tool path in base_link")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    save(plt, fig, path)


def main(argv):
    out = output_dir(argv, "plot_weld.py")
    plt = pyplot()
    rows = read_samples(os.path.join(out, "weld_path.csv"), group="segment")
    summary = read_json(os.path.join(out, "summary.json"))
    assumptions = assumed(summary)  # {} for a folder written before the key existed
    t = [float(r["t"]) for r in rows]
    joints = summary["joints"]
    deg = 180 / math.pi

    # Where each move ends (the program points), for the time plots.
    stops = []
    for k in range(1, len(rows)):
        if rows[k]["segment"] != rows[k - 1]["segment"]:
            stops.append((t[k - 1], rows[k - 1]["to"]))
    stops.append((t[-1], rows[-1]["to"]))

    def panel(prefix, scale, unit, limit_key, limit_label, name, title):
        fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
        for ax, j in zip(axes.flat, joints):
            ax.plot(t, [scale * float(r[prefix + j["name"]]) for r in rows], lw=1)
            label = limit_label
            for key in limit_key:
                value = j.get(key)
                if value is None or not math.isfinite(value) or (key not in ("lower", "upper") and value <= 0):
                    continue  # a speed or effort limit of 0 is a URDF that gives none
                for s in ((1,) if key in ("lower", "upper") else (1, -1)):
                    ax.axhline(s * scale * value, color="r", lw=0.7, ls="--", label=label)
                    label = None  # one legend entry per panel
            if label is None:
                ax.legend(loc="upper right", fontsize=6)
            for ts, label in stops:
                ax.axvline(ts, color="0.8", lw=0.5)
            ax.set_title(j["name"].upper() if re.fullmatch(r"a\d", j["name"]) else j["name"], fontsize=9)  # A1..A6
            ax.set_ylabel(unit)
            ax.grid(alpha=0.3)
        top = axes[0][0]
        for ts, label in stops:
            top.text(ts, 1.0, "H" if label == "0" else label, transform=top.get_xaxis_transform(), fontsize=6,
                     ha="center", va="bottom", color="0.4")
        for ax in axes[-1]:
            ax.set_xlabel("t (s); grey lines: arrival at the program points (H = HOME)")
        fig.suptitle(title)
        foot = note_assumed(fig, assumptions, DEPENDS[name])
        fig.tight_layout(rect=(0, foot, 1, 1))
        save(plt, fig, os.path.join(out, name))

    robot = summary.get("robot", "")
    panel("q_", deg, "deg", ("lower", "upper"), "axis limit", "weld_joints.png",
          f"{robot} weld job: joint angles (limits dashed)")
    panel("qd_", deg, "deg/s", ("velocity_limit",), "speed limit", "weld_speeds.png",
          f"{robot} weld job: joint speeds (limits dashed)")
    effort = assumed_suffix("effort limit", "effort_limits", assumptions)
    torch = assumed_suffix(f"{summary.get('payload_kg', 0)} kg torch", "payload", assumptions)
    limits = ("no effort limits in the URDF" if not any((j.get("effort_limit") or 0) > 0 for j in joints)
              else "effort limits dashed, assumed" if "effort_limits" in assumptions else "effort limits dashed")
    panel("tau_", 1, "N·m", ("effort_limit",), effort, "weld_torques.png",
          f"{robot} weld job: joint torques by RNE with {torch} ({limits})")

    tool_path(plt, rows, summary, robot, os.path.join(out, "weld_tool_path.png"))
    return 0


if __name__ == "__main__":
    run(main, __file__)
