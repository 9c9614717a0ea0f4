#!/usr/bin/env python3
"""Instructions per pose of the IK paths, counted by callgrind (the noise-free figure beside the timings of
docs/benchmarks.md).

Usage: ik_instructions.py BUILD_DIR

Each case runs one benchmark of BUILD_DIR/tests/bench_ik (one iteration over its 10,000 targets) under
valgrind --tool=callgrind, counting only inside the API call it measures (--toggle-collect), and prints the
instructions per pose. Valgrind 3.19 has no AVX-512: the batch runs at its AVX2 level there.
Exit 0, or 2 when valgrind or the build is missing.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# (case, benchmark filter, the function counted, what the count covers)
CASES = [
    ("scalar CartToJntAll loop", "^scalar/all_solutions/mix", "*ChainIkSolverPos_Analytic::CartToJntAll*",
     "one call per target"),
    ("scalar CartToJnt loop", "^scalar/nearest/mix", "*ChainIkSolverPos_Analytic::CartToJnt(*", "one call per target"),
    ("batch all solutions, plain arrays", "^batch/all_solutions/mix/automatic", "kuka_kdl::ik::solveAllBatch*",
     "the whole call"),
    ("batch all solutions, solution sets", "^sets/all_solutions/mix/automatic", "kuka_kdl::ik::solveAllBatch*",
     "the whole call"),
    ("batch nearest", "^batch/nearest/mix/automatic", "kuka_kdl::ik::solveNearestBatch*", "the whole call"),
    ("batch nearest with Status (plain data)", "^classified/nearest/mix/one_solve", "kuka_kdl::ik::solveNearestBatch*",
     "the whole call"),
]
TARGETS = 10000


def collected(stderr: str) -> int:
    m = re.search(r"Collected : (\d+)", stderr)
    if not m:
        raise RuntimeError("callgrind printed no count:\n" + stderr[-2000:])
    return int(m.group(1))


def run_case(bench: str, filt: str, func: str, tmp: str) -> float:
    out_json = os.path.join(tmp, "bench.json")
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + os.path.join(tmp, "cg.out"),
           "--toggle-collect=" + func, bench, "--benchmark_filter=" + filt, "--benchmark_min_time=0.001",
           "--benchmark_out=" + out_json, "--benchmark_out_format=json"]
    r = subprocess.run(cmd, capture_output=True, text=True, check=True)
    with open(out_json, encoding="utf-8") as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type") == "iteration"]
    if len(runs) != 1:
        raise RuntimeError(f"{filt}: {len(runs)} benchmarks matched, expected 1")
    return collected(r.stderr) / (TARGETS * runs[0]["iterations"])


def main(argv: list) -> int:
    if len(argv) < 2 or argv[1].startswith("-"):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    bench = os.path.join(argv[1], "tests", "bench_ik")
    if not shutil.which("valgrind") or not os.access(bench, os.X_OK):
        print(f"ik_instructions: needs valgrind and {bench}", file=sys.stderr)
        return 2
    print(f"{'case':44} {'instructions per pose':>22}  counted")
    with tempfile.TemporaryDirectory() as tmp:
        for name, filt, func, what in CASES:
            print(f"{name:44} {run_case(bench, filt, func, tmp):22.0f}  {what}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
