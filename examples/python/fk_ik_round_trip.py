#!/usr/bin/env python3
"""FK -> IK round trip on the KR 16 KS: random joint values inside the limits, their tip frames, every IK
branch of each, and the branch that matches the original Status and Turn.

  PYTHONPATH=build/python python3 examples/python/fk_ik_round_trip.py [--samples N]
"""
import argparse

import numpy as np

import kuka_kdl


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=10000)
    ap.add_argument("--out", help="(unused: this example writes no files)")
    args = ap.parse_args()

    chain = kuka_kdl.load_model("kr16ks").chain()  # base_link -> tool0
    solver = kuka_kdl.IkSolver(chain, "opw")
    rng = np.random.default_rng(7)
    q = rng.uniform(chain.lower, chain.upper, size=(args.samples, chain.dof))

    frames = chain.fk(q)                          # (N, 4, 4)
    result = solver.solve_all(frames, threads=0)  # every branch of every target, all cores
    print(f"{args.samples} targets: {int((result.code >= 0).sum())} solved, "
          f"{result.valid.sum(axis=1).mean():.2f} valid branches per target on average (simd {result.simd})")

    # The branch with the original configuration's Status is the original joint values up to 2π on A4 and
    # A6 (Turn picks that variant; solve_status_turn below does what a controller does with both).
    worst, matched = 0.0, 0
    for i in range(args.samples):
        status, turn = solver.status_turn(q[i])
        match = np.flatnonzero(result.valid[i] & (result.status[i] == status))
        if len(match) != 1:  # (two only at a singularity, where the branches meet)
            continue
        d = result.q[i, match[0]] - q[i]
        worst = max(worst, float(np.abs(np.remainder(d + np.pi, 2 * np.pi) - np.pi).max()))
        matched += 1
    print(f"{matched} of {args.samples} targets have one branch of the original Status; "
          f"largest |q_ik - q| (mod 2π) over them: {worst:.3g} rad")
    q_st, code = solver.solve_status_turn(frames[0], *solver.status_turn(q[0]))
    print(f"Status/Turn pick of the first target: code {code}, max |q - q_ik| = {np.abs(q_st - q[0]).max():.3g} rad")

    nearest, codes = solver.solve(frames, seed=q)  # the solution nearest to the seed: the original itself
    print(f"nearest-to-seed round trip: {int((codes >= 0).sum())} solved, max |q - q_ik| = "
          f"{np.abs(nearest - q).max():.3g} rad, FK error {np.abs(chain.fk(nearest) - frames).max():.3g}")
    x = kuka_kdl.to_kuka_xyzabc(frames[0])
    print("first target as KUKA X, Y, Z, A, B, C:", np.array2string(x, precision=3),
          kuka_kdl.status_turn_text(*solver.status_turn(q[0])))


if __name__ == "__main__":
    main()
