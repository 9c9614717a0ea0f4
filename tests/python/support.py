"""What the pytest files share (the C++ tests' tests/support/ for Python): where the source tree and the
CLI are (KUKA_KDL_SOURCE_DIR, KUKA_KDL_CLI, else this checkout and its build/kuka-kdl), running the CLI,
and a thread that proves the GIL is released during a call."""
import json
import os
import subprocess
import threading
import time

import pytest

SOURCE_DIR = os.path.abspath(os.environ.get("KUKA_KDL_SOURCE_DIR")
                             or os.path.join(os.path.dirname(__file__), os.pardir, os.pardir))
CLI = os.environ.get("KUKA_KDL_CLI") or os.path.join(SOURCE_DIR, "build", "kuka-kdl")
URDF_DIR = os.path.join(SOURCE_DIR, "urdf")
BROKEN_DIR = os.path.join(SOURCE_DIR, "tests", "data", "urdf_broken")
THIRD_PARTY_DIR = os.path.join(SOURCE_DIR, "tests", "data", "third_party")
EXAMPLES_DIR = os.path.join(SOURCE_DIR, "examples", "python")


def source_model(name):
    """The shipped model's file in the source tree (what the CLI's built-in name resolves to)."""
    return os.path.join(URDF_DIR, name + ".urdf")


def cli(*args, stdin=None, check=None):
    """Runs kuka-kdl with args: (returncode, stdout, stderr) as text. check: the exit code required. The
    built-in model names resolve to the source tree's urdf/ (KUKA_KDL_URDF_DIR), not an installed copy."""
    if not os.access(CLI, os.X_OK):
        pytest.fail(f"the CLI {CLI} is not built (set KUKA_KDL_CLI)")
    env = dict(os.environ, KUKA_KDL_URDF_DIR=URDF_DIR)
    p = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, text=True, timeout=300, env=env)
    if check is not None:
        assert p.returncode == check, (args, p.returncode, p.stderr)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args, check=None, stdin=None):
    code, out, err = cli(*args, stdin=stdin, check=check)
    return code, json.loads(out), out


def runs_without_gil(call, min_seconds=0.15):
    """Runs call() while another Python thread records the time of each of its iterations; True when that
    thread ran in the middle part of the call (it cannot while the call holds the GIL). Also returns the
    call's duration and result."""
    stamps = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.0005)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.02)
    try:
        t0 = time.perf_counter()
        result = call()
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    lo, hi = t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)
    inside = sum(1 for s in stamps if lo < s < hi)
    return inside, t1 - t0, result


def stub_mismatches(module):
    """Where the module's .pyi (next to it in the package) and the module disagree: the public functions
    and classes the stub declares that are missing, and the functions whose parameter names and kinds
    differ."""
    import ast
    import inspect
    stub = os.path.splitext(module.__file__)[0] + ".pyi"
    tree = ast.parse(open(stub, encoding="utf-8").read())
    problems = []
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
            if not hasattr(module, node.name):
                problems.append(f"{node.name}: in the stub, not in the module")
                continue
        if isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
            a = node.args
            stub_params = [(p.arg, "positional") for p in a.posonlyargs + a.args] + \
                [(p.arg, "keyword") for p in a.kwonlyargs]
            sig = inspect.signature(getattr(module, node.name))
            real = [(n, "keyword" if p.kind == p.KEYWORD_ONLY else "positional") for n, p in sig.parameters.items()]
            if stub_params != real:
                problems.append(f"{node.name}: stub {stub_params} != module {real}")
    return problems
