#!/usr/bin/env python3
"""The Python package's speed against the C++ library, in one process on one solver (docs/python.md "Speed").

  1. per-call overhead of IkSolver.solve_all on one target: the Python call (alone, reading .q, and
     unpacked into its six fields) minus the C++ CartToJntAll it wraps, timed in C++ in the same run;
  2. a batch of N targets (default 1,000,000): solve_all on an (N, 4, 4) array, with new result arrays
     and with out= (the arrays of an earlier result reused), against ik::solveAllBatch on the same frames
     already in C++ into buffers already touched, and into fresh ones (whose pages the OS maps on first
     touch, as it must for new numpy arrays), on 1 and on 2 threads (the issue's targets are per thread count,
     so 2 whatever the machine's cores).

Every figure is the median of --repetitions runs (min and max beside it). Run with Debian's interpreter:
  PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_python.py [--targets N] [--repetitions R]
"""
import argparse
import os
import platform
import statistics
import time

import numpy as np

import kuka_kdl
from kuka_kdl import _kuka_kdl as native


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def aggregate(values):
    return statistics.median(values), min(values), max(values)


def per_call(fn, calls):
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - start) / calls


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--targets", type=int, default=1_000_000)
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--calls", type=int, default=200_000, help="calls per timing of the one-target case")
    args = ap.parse_args()

    chain = kuka_kdl.load_model("kr16ks").chain()
    solver = kuka_kdl.IkSolver(chain, "opw")
    rng = np.random.default_rng(20261215)
    q = rng.uniform(0.9 * chain.lower, 0.9 * chain.upper, size=(args.targets, 6))
    targets = chain.fk(q)
    one = targets[0].copy()
    print(f"CPU: {cpu_name()} ({os.cpu_count()} cores); kuka_kdl {kuka_kdl.__version__}; "
          f"SIMD {kuka_kdl.detected_simd_level()}; {args.repetitions} repetitions, median [min, max]")

    cases = {
        "C++ CartToJntAll": lambda: native._bench_cpp_solve_all(solver, one, args.calls),
        "Python solve_all(T)": lambda: per_call(lambda: solver.solve_all(one), args.calls),
        "Python solve_all(T).q": lambda: per_call(lambda: solver.solve_all(one).q, args.calls),
        "Python tuple(solve_all(T))": lambda: per_call(lambda: tuple(solver.solve_all(one)), args.calls),
    }
    runs = {name: [] for name in cases}
    for _ in range(args.repetitions):  # interleaved, so that a noisy moment hits every case alike
        for name, fn in cases.items():
            runs[name].append(fn())
    base = runs["C++ CartToJntAll"]
    print("\none target, per call (µs)      median    min     max    overhead over C++ (median of the pairs)")
    for name, values in runs.items():
        med, lo, hi = aggregate(values)
        over = "" if name.startswith("C++") else f"{statistics.median(v - b for v, b in zip(values, base)) * 1e6:8.3f}"
        print(f"  {name:28s} {med * 1e6:7.3f} {lo * 1e6:7.3f} {hi * 1e6:7.3f}   {over}")

    print(f"\n{args.targets} targets (s)                median    min     max    Python / C++ (median of the pairs)")
    for threads in (1, 2):
        cpp, cpp_alloc, py, py_out = [], [], [], []
        previous = solver.solve_all(targets, threads=threads)
        for _ in range(args.repetitions):
            cpp.append(native._bench_cpp_solve_all_batch(solver, targets, threads))
            cpp_alloc.append(native._bench_cpp_solve_all_batch(solver, targets, threads, allocate=True))
            start = time.perf_counter()
            result = solver.solve_all(targets, threads=threads)
            py.append(time.perf_counter() - start)
            del result  # (the next run allocates afresh, as a caller's loop would)
            start = time.perf_counter()
            solver.solve_all(targets, threads=threads, out=previous)
            py_out.append(time.perf_counter() - start)
        del previous
        result = solver.solve_all(targets[:1000], threads=threads)
        label = "1 thread" if threads == 1 else f"{result.threads} threads"
        rows = ((f"C++ solveAllBatch, {label}", cpp, None),
                (f"C++ with fresh outputs, {label}", cpp_alloc, None),
                (f"Python solve_all, {label}", py, cpp),
                (f"Python solve_all(out=...), {label}", py_out, cpp))
        for name, values, against in rows:
            med, lo, hi = aggregate(values)
            ratios = ""
            if against is not None:
                r1 = statistics.median(p / c for p, c in zip(values, cpp))
                r2 = statistics.median(p / c for p, c in zip(values, cpp_alloc))
                ratios = f"   {r1:5.2f}x (vs fresh outputs {r2:5.2f}x)"
            print(f"  {name:38s} {med:7.3f} {lo:7.3f} {hi:7.3f}{ratios}")
        print(f"    ({args.targets / statistics.median(py) / 1e6:.2f} M targets/s from Python, simd {result.simd})")

if __name__ == "__main__":
    main()
