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
