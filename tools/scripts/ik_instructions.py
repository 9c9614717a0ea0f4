#!/usr/bin/env python3
"""Instructions per pose of the IK paths, counted by callgrind (the noise-free figure beside the timings of
docs/benchmarks.md).

Usage: ik_instructions.py BUILD_DIR

Each case runs one benchmark of BUILD_DIR/tests/bench_ik (one iteration over its 10,000 targets) under
valgrind --tool=callgrind, counting only inside the API call it measures (--toggle-collect), and prints the
instructions per pose. Valgrind 3.19 has no AVX-512: the batch runs at its AVX2 level there.
Where BUILD_DIR/python holds the Python package, the Python calls follow: the whole interpreter counted on a
script of 20,000 targets (bench_python.py's kind) with the call, minus the same script without it.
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

# The Python calls: argv[1] names the call the script makes after the same set-up (the result arrays for out=
# made and the worker pool started by a first call).
PY_TARGETS = 20000
PY_SCRIPT = f"""
import sys
import numpy as np
import kuka_kdl
chain = kuka_kdl.load_model("kr16ks").chain()
solver = kuka_kdl.IkSolver(chain, "opw")
rng = np.random.default_rng(20261215)
q = rng.uniform(0.9 * chain.lower, 0.9 * chain.upper, size=({PY_TARGETS}, 6))
targets = chain.fk(q)
seeds = q + rng.uniform(-0.1, 0.1, size=q.shape)
out = solver.solve_all(targets)
solver.solve(targets[:1], seed=seeds[:1])
if sys.argv[1] == "solve_all":
    r = solver.solve_all(targets, out=out)
    r.q, r.code
elif sys.argv[1] == "solve":
    q_out, codes = solver.solve(targets, seed=seeds)
"""
PY_CASES = [("Python solve_all(T, out=), reading .q, .code", "solve_all"), ("Python solve(T, seed=)", "solve")]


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


def build_python(build: str) -> str:
    """The interpreter the build's package is for (CMake's _Python3_EXECUTABLE), else this one."""
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                if line.startswith("_Python3_EXECUTABLE:"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return sys.executable


def run_python(build: str, call: str, tmp: str) -> int:
    script = os.path.join(tmp, "calls.py")
    with open(script, "w", encoding="utf-8") as f:
        f.write(PY_SCRIPT)
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + os.path.join(tmp, "py.out"), build_python(build),
           script, call]
    return collected(subprocess.run(cmd, capture_output=True, text=True, check=True, env=env).stderr)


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
        if os.path.isdir(os.path.join(argv[1], "python", "kuka_kdl")):
            base = run_python(argv[1], "none", tmp)
            for name, call in PY_CASES:
                per_pose = (run_python(argv[1], call, tmp) - base) / PY_TARGETS
                print(f"{name:44} {per_pose:22.0f}  the interpreter, minus the script without the call", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
