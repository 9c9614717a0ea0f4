"""Shared fixtures of the Python package's tests: the models, the CLI to compare with, seeded randomness.

CTest runs each file as `python3 -m pytest tests/python/<file>` with PYTHONPATH=build/python,
KUKA_KDL_CLI (build/kuka-kdl) and KUKA_KDL_SOURCE_DIR set (tests/CMakeLists.txt).
"""
import gc
import json
import os
import pathlib
import subprocess
import tracemalloc

import numpy as np
import pytest

import kuka_kdl

SOURCE_DIR = pathlib.Path(os.environ.get("KUKA_KDL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("KUKA_KDL_CLI", SOURCE_DIR / "build" / "kuka-kdl"))


def run_cli(*args, check=True):
    """The CLI's stdout for args (a list of str); its JSON when --json is among them."""
    proc = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and proc.returncode != 0:
        raise AssertionError(f"kuka-kdl {' '.join(map(str, args))}: exit {proc.returncode}\n{proc.stderr}")
    return json.loads(proc.stdout) if "--json" in args else proc


@pytest.fixture(scope="session")
def cli():
    if not CLI.exists():
        pytest.fail(f"{CLI} does not exist: build the project first (bash tools/dev.sh test)")
    return run_cli


@pytest.fixture(scope="session", params=["kr16ks", "kr6"])
def robot(request):
    """(name, model path, chain base_link -> tool0) of each shipped model."""
    path = kuka_kdl.model_path(request.param)
    return request.param, path, kuka_kdl.RobotModel.from_file(path).chain()


@pytest.fixture(scope="session")
def kr16ks():
    return kuka_kdl.load_model("kr16ks").chain()


@pytest.fixture
def rng():
    return np.random.default_rng(20261215)


def random_q(chain, rng, n=None, shrink=0.95):
    """Joint values inside the limits (shrunk toward the middle), shape (dof,) or (n, dof)."""
    lo, hi = chain.lower, chain.upper
    mid, half = (lo + hi) / 2, (hi - lo) / 2 * shrink
    size = (chain.dof,) if n is None else (n, chain.dof)
    return rng.uniform(mid - half, mid + half, size=size)


# Under AddressSanitizer (its runtime preloaded: tools/dev.sh sanitize) freed memory stays in ASan's
# quarantine, so resident memory grows without a leak; the tests' RSS bounds hold only without it.
SANITIZED = "libasan" in os.environ.get("LD_PRELOAD", "")


def rss_grew_less_than(since, limit):
    """Resident memory grew by less than limit bytes since `since` (rss_bytes()); always true under ASan."""
    return SANITIZED or rss_bytes() - since < limit


def rss_bytes():
    """The process's resident memory now (Linux /proc/self/statm)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def traced_growth(calls, n):
    """Bytes of Python-tracked memory (tracemalloc: objects and numpy buffers) still held after calls(n),
    garbage collected before and after."""
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    calls(n)
    gc.collect()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    return after - before


def run_child(code, timeout=300, **kw):
    """Runs Python code in a fresh interpreter (this one, the package on the same PYTHONPATH): a crash
    (abort, segfault) there fails the test that asked instead of killing pytest. The CompletedProcess."""
    import sys
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, **kw)


def child_ok(proc):
    """Asserts that run_child's process exited 0 (with its output in the message otherwise)."""
    assert proc.returncode == 0, f"exit {proc.returncode}\nstdout:\n{proc.stdout}\nstderr:\n{proc.stderr}"
    return proc.stdout


def non_utf8_model(tmp_path):
    """The KR 16 KS with invalid UTF-8 (Latin-1 bytes, a stray continuation byte) in its robot name, in the
    link link_1 and in the joint a1: its path."""
    text = (SOURCE_DIR / "urdf" / "kr16ks.urdf").read_bytes()
    text = text.replace(b'<robot name="kr16ks">', b'<robot name="kr16ks-\xe9t\xe9">')
    text = text.replace(b'"link_1"', b'"link_\x801"').replace(b'joint name="a1"', b'joint name="a\xff1"')
    path = tmp_path / "latin1.urdf"
    path.write_bytes(text)
    return path


INTERRUPT_CHILD = """
import os, signal, threading, time
import kuka_kdl
from kuka_kdl import trajectory, weld
{setup}
sent = []
handled = []

def handler(signum, frame):
    handled.append(time.monotonic())
    raise KeyboardInterrupt

def send():
    sent.append(time.monotonic())
    os.kill(os.getpid(), signal.SIGINT)

signal.signal(signal.SIGINT, handler)
threading.Timer({after}, send).start()
start = time.monotonic()
try:
    {call}
    print("finished", time.monotonic() - start)
except KeyboardInterrupt:
    caught = time.monotonic()
    print("interrupted", caught - sent[0], caught - start)
"""


def interrupt_delay(call, setup="", after=1.0, timeout=300):
    """Runs `call` (one Python statement) in a child that sends itself SIGINT `after` s into it: the
    seconds from the signal to the KeyboardInterrupt reaching Python code, measured inside the child (a
    timer thread notes the time it signals, the handler raises). Fails when the call finished first."""
    proc = run_child(INTERRUPT_CHILD.format(setup=setup, after=after, call=call), timeout=timeout)
    words = child_ok(proc).split()
    assert words[0] == "interrupted", f"the call finished after {words[1]} s without being interrupted"
    return float(words[1])
