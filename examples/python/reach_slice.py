#!/usr/bin/env python3
"""A reachability slice of the KR 16 KS: the plane y = 0 of base_link, the flange pointing down (tool0's
z axis along -z of the base), coloured by the number of IK branches inside the joint limits. One batch
call solves the whole grid.

  PYTHONPATH=build/python python3 examples/python/reach_slice.py --out DIR [--step 0.02]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kuka_kdl  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=".", help="folder for reach_slice.png and reach_slice.csv")
    ap.add_argument("--step", type=float, default=0.02, help="grid step (m)")
    args = ap.parse_args()

    chain = kuka_kdl.load_model("kr16ks").chain()
    solver = kuka_kdl.IkSolver(chain)
    xs = np.arange(-2.0, 2.0 + 1e-9, args.step)
    zs = np.arange(-1.0, 2.6 + 1e-9, args.step)
    gx, gz = np.meshgrid(xs, zs)
    frames = np.tile(np.eye(4), (gx.size, 1, 1))
    frames[:, :3, :3] = np.diag([-1.0, 1.0, -1.0])  # tool0 z pointing down (Rot(y, 180°))
    frames[:, 0, 3], frames[:, 2, 3] = gx.ravel(), gz.ravel()

    result = solver.solve_all(frames, threads=0)
    branches = result.in_limits.sum(axis=1).reshape(gx.shape)
    reachable = branches > 0
    print(f"{gx.size} targets on a {args.step * 1000:.0f} mm grid: {reachable.mean() * 100:.1f} % reachable "
          f"inside the limits, up to {branches.max()} branches")

    os.makedirs(args.out, exist_ok=True)
    np.savetxt(os.path.join(args.out, "reach_slice.csv"),
               np.column_stack([gx.ravel(), gz.ravel(), branches.ravel()]), delimiter=",",
               header="x_m,z_m,branches_in_limits", comments="", fmt=["%.4f", "%.4f", "%d"])
    fig, ax = plt.subplots(figsize=(7, 6))
    im = ax.pcolormesh(gx, gz, branches, cmap="viridis", shading="nearest", vmin=0, vmax=8)
    ax.plot(0, 0, "r^", label="base_link origin")
    ax.set(xlabel="x (m)", ylabel="z (m)", aspect="equal",
           title="KR 16 KS, plane y = 0, flange pointing down")
    ax.legend(loc="lower right")
    fig.colorbar(im, ax=ax, label="branches inside the joint limits")
    fig.savefig(os.path.join(args.out, "reach_slice.png"), dpi=100)
    print("written:", os.path.join(args.out, "reach_slice.png"))


if __name__ == "__main__":
    main()
