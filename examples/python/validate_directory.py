#!/usr/bin/env python3
"""Validate every URDF file of a directory with kuka_kdl and print one line per model.

    python3 validate_directory.py DIR [--out OUTDIR] [--states N] [--strict]

With --out (or the environment variable KUKA_KDL_EXAMPLE_OUT), writes OUTDIR/validation.json: one entry
per file with its report (Report.to_dict(), the structure of `kuka-kdl validate --json`).
Exit status: 0 when every model is valid, 1 otherwise.
"""
import argparse
import json
import os
import sys

import kuka_kdl
from kuka_kdl import validation


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("directory")
    ap.add_argument("--out", default=os.environ.get("KUKA_KDL_EXAMPLE_OUT"), help="write validation.json here")
    ap.add_argument("--states", type=int, default=200, help="random states of the sampled checks")
    ap.add_argument("--strict", action="store_true", help="warnings make a model invalid")
    a = ap.parse_args(argv)

    files = sorted(f for f in os.listdir(a.directory) if f.endswith(".urdf"))
    reports = {}
    width = max((len(f) for f in files), default=10)
    for name in files:
        r = validation.validate(os.path.join(a.directory, name), states=a.states, strict=a.strict)
        reports[name] = r
        c = r.counts
        first = next((f for f in r.findings if f.severity == "error"), None)
        print(f"{name:<{width}}  {'valid' if r.valid else 'INVALID':<7}  {c['error']:2d} errors "
              f"{c['warning']:2d} warnings" + (f"  [{first.code}] {first.message}" if first else ""))
    bad = sum(not r.valid for r in reports.values())
    print(f"{len(files)} models, {len(files) - bad} valid, {bad} invalid (kuka_kdl {kuka_kdl.__version__})")
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, "validation.json"), "w", encoding="utf-8") as f:
            json.dump({n: r.to_dict() for n, r in reports.items()}, f, indent=2)
            f.write("\n")
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
