#!/usr/bin/env python3
"""Slices of a `kuka-kdl reach --out DIR` map: the XZ plane (the voxel layer nearest y = 0) and the XY
plane (the layer nearest the summary's xy_slice_z_m), each as two panels, the fraction of orientations
reached and the best manipulability relative to the geometry's largest.

    python3 plot_reach.py DIR [--describe]  # reads DIR/reach.csv, summary.json; writes DIR/reach_xz.png, reach_xy.png

Needs python3-matplotlib (Debian). Exits 2 with a message if an input or matplotlib is missing. Where the
A1 axis is the z axis of the chain's base frame, the wrist centre's outer bound (the envelope radius
around the A2 axis) is drawn dashed in the XZ slice. Each colour bar says what its colour is and its unit;
--describe prints what each figure says (plot_common.describe).
"""
import csv
import json
import math
import os

from plot_common import PlotError, output_dir, pyplot, run, save


def read_map(path):
    try:
        with open(path, newline="") as f:
            rows = [(float(r["x"]), float(r["y"]), float(r["z"]), float(r["fraction"]), float(r["manipulability"]))
                    for r in csv.DictReader(f)]
    except OSError as e:
        raise PlotError(f"{path}: {e.strerror}")
    except (KeyError, ValueError, TypeError) as e:
        raise PlotError(f"{path}: not a reach map CSV ({e})")
    if not rows:
        raise PlotError(f"{path}: no voxels")
    return rows


def layer(rows, axis, value, res):
    """The rows of the voxel layer nearest value on axis (1 = y, 2 = z)."""
    nearest = min((r[axis] for r in rows), key=lambda v: abs(v - value))
    return [r for r in rows if abs(r[axis] - nearest) < 0.25 * res], nearest


def grid(rows, i, j, k, res, scale):
    """A 2-D array over the columns i (horizontal) and j (vertical) of column k, NaN where no voxel."""
    us = sorted({round(r[i] / res) for r in rows})
    vs = sorted({round(r[j] / res) for r in rows})
    u0, v0 = us[0], vs[0]
    a = [[math.nan] * (us[-1] - u0 + 1) for _ in range(vs[-1] - v0 + 1)]
    for r in rows:
        a[round(r[j] / res) - v0][round(r[i] / res) - u0] = r[k] * scale
    extent = ((u0 - 0.5) * res, (us[-1] + 0.5) * res, (v0 - 0.5) * res, (vs[-1] + 0.5) * res)
    return a, extent


def panels(summary):
    """The two panels: (CSV column, scale, title, colour bar label with its unit in brackets)."""
    wmax = summary["geometry"]["max_manipulability_m3"] or 1.0
    n = summary.get("orientations")
    of = f"the {n} orientations" if isinstance(n, int) else "the orientations"
    return ((3, 1.0, "fraction of orientations reached", f"fraction of {of} reached [dimensionless]"),
            (4, 1.0 / wmax, "best manipulability / geometry's max",
             f"best |det J| / {wmax:.4g} m³ (the geometry's max) [dimensionless]"))


def slice_figure(plt, rows, i, j, res, title, labels, summary, overlay):
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5))
    for ax, (k, scale, name, bar) in zip(axes, panels(summary)):
        a, extent = grid(rows, i, j, k, res, scale)
        im = ax.imshow(a, origin="lower", extent=extent, vmin=0, vmax=1, cmap="viridis", interpolation="nearest")
        fig.colorbar(im, ax=ax, shrink=0.85).set_label(bar, fontsize=8)
        if overlay:
            overlay(ax)
        ax.set_aspect("equal")
        ax.set_xlabel(labels[0])
        ax.set_ylabel(labels[1])
        ax.set_title(name, fontsize=10)
        ax.grid(alpha=0.2)
    fig.suptitle(title)
    note = summary.get("collisions", {}).get("note")
    if note:  # what was and was not checked, on the figure itself
        fig.text(0.5, 0.01, "collisions: " + note, ha="center", fontsize=8, wrap=True)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return fig


def envelope_overlay(summary):
    """The wrist centre's outer bound in the XZ plane, when the A1 axis is the base frame's z axis."""
    g = summary["geometry"]
    p, d = g["a1_point"], g["a1_direction"]
    if abs(abs(d[2]) - 1) > 1e-9 or abs(p[0]) > 1e-9 or abs(p[1]) > 1e-9:
        return None
    up = 1 if d[2] > 0 else -1
    r, h, R = g["shoulder_radius_m"], p[2] + up * g["shoulder_height_m"], g["envelope_radius_m"]

    def draw(ax):  # each shoulder's circle on its own side of the A1 axis
        xlim, ylim = ax.get_xlim(), ax.get_ylim()
        t = [math.pi * (s / 180 - 0.5) for s in range(181)]
        for side in (1, -1):
            ax.plot([side * (r + R * math.cos(a)) for a in t], [h + R * math.sin(a) for a in t], "w--", lw=0.8)
        ax.axvline(0, color="w", lw=0.6, ls=":")
        ax.set_xlim(xlim)
        ax.set_ylim(ylim)
    return draw


def main(argv):
    out = output_dir(argv, "plot_reach.py")
    plt = pyplot()
    rows = read_map(os.path.join(out, "reach.csv"))
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        res = float(summary["resolution_m"])
        zs = float(summary["xy_slice_z_m"])
    except (OSError, ValueError, KeyError) as e:
        raise PlotError(f"{out}/summary.json: {e}")
    robot = summary.get("robot", "")
    what = "wrist centre" if summary.get("point") == "wrist_centre" else f"tip ({summary.get('tip', '')})"
    xz, y = layer(rows, 1, 0.0, res)
    fig = slice_figure(plt, xz, 0, 2, res, f"{robot} reachability, XZ slice at y = {y:.3f} m, voxel = {what}",
                       ("x (m)", "z (m)"), summary, envelope_overlay(summary) if summary.get("point") == "wrist_centre"
                       else None)
    save(plt, fig, os.path.join(out, "reach_xz.png"))
    xy, z = layer(rows, 2, zs, res)
    fig = slice_figure(plt, xy, 0, 1, res, f"{robot} reachability, XY slice at z = {z:.3f} m, voxel = {what}",
                       ("x (m)", "y (m)"), summary, None)
    save(plt, fig, os.path.join(out, "reach_xy.png"))
    return 0


if __name__ == "__main__":
    run(main, __file__)
