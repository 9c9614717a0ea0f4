#!/usr/bin/env python3
"""Run the welding paper's job with kuka_kdl and plot the six joint angles along the path.

    python3 weld_joint_plot.py [--out OUTDIR] [--robot kr16ks] [--program FILE]

Writes OUTDIR/weld_joints_python.png (default OUTDIR: the environment variable KUKA_KDL_EXAMPLE_OUT, else
the current directory) with matplotlib's Agg backend (no display needed), and prints the job's outcome.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from kuka_kdl import weld  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.environ.get("KUKA_KDL_EXAMPLE_OUT", "."))
    ap.add_argument("--robot", default="kr16ks")
    ap.add_argument("--program", default=None, help="a weld program file (default: the built-in one)")
    a = ap.parse_args(argv)

    job = weld.run(a.program, robot=a.robot)
    print(f"{job.program_name}: {job.outcome}, Status {job.status}, {len(job.frames)} points, "
          f"{len(job.samples)} samples, {job.duration:.2f} s")
    if not job.solved:
        print(f"not solved: {job.message}", file=sys.stderr)
        return 1

    s = job.samples
    names = [j["name"] for j in job.joints]
    fig, ax = plt.subplots(figsize=(10, 5))
    for k in range(s.q.shape[1]):
        ax.plot(s.t, np.degrees(s.q[:, k]), label=names[k])
    # the program points: where a segment ends
    ends = s.t[np.flatnonzero(np.diff(s.segment)) + 1]
    for t in ends:
        ax.axvline(t, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("joint angle [deg]")
    ax.set_title(f"{job.program_name} ({job.outcome})")
    ax.legend(ncol=6, fontsize="small")
    ax.grid(True, alpha=0.3)
    os.makedirs(a.out, exist_ok=True)
    png = os.path.join(a.out, "weld_joints_python.png")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(f"written: {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
