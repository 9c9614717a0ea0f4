"""`pip install .` as a Python user runs it, offline: a venv with the system's site packages (numpy,
setuptools, wheel from Debian), `pip install --no-build-isolation --no-index <source>`, then the package
used from outside both trees, listed, uninstalled without a trace; the source tree left as it was.

CTest python.pip_install (label packaging;slow; not registered under KUKA_KDL_SANITIZE). It builds the
library and the module once more (through ccache when it is installed): about half a minute with a warm
cache, ten with a cold one on two cores.
"""
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import kuka_kdl
from conftest import SOURCE_DIR

CMAKE_VERSION = re.search(r"^project\(kuka_kdl VERSION (\S+)", (SOURCE_DIR / "CMakeLists.txt").read_text(),
                          re.MULTILINE).group(1)
BUILD_DIR = pathlib.Path(os.environ.get("KUKA_KDL_BUILD_DIR", SOURCE_DIR / "build")).resolve()


def clean_env():
    return {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PYTHONHOME")}


def run(cmd, timeout=600, both=False, **kw):
    """stdout of cmd (with stderr when both), which must succeed."""
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout,
                          env=clean_env(), **kw)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))}: exit {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout + proc.stderr if both else proc.stdout


def source_snapshot():
    """Every path of the source tree with its size and mtime, build trees (a CMakeCache.txt) and .git
    aside; and what setuptools would leave in a build tree named build/."""
    files = {}
    for dirpath, dirnames, filenames in os.walk(SOURCE_DIR):
        here = pathlib.Path(dirpath)
        dirnames[:] = [d for d in dirnames if d != ".git" and not (here / d / "CMakeCache.txt").exists()
                       and (here / d).resolve() != BUILD_DIR]
        for n in filenames + dirnames:
            st = (here / n).lstat()
            files[str((here / n).relative_to(SOURCE_DIR))] = (st.st_size, st.st_mtime_ns)
    setuptools_dirs = sorted(str(p) for pattern in ("build/lib*", "build/bdist*", "build/temp*", "*.egg-info")
                             for p in SOURCE_DIR.glob(pattern))
    return files, setuptools_dirs


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    root = tmp_path_factory.mktemp("pip")
    v = root / "venv"
    run([sys.executable, "-m", "venv", "--system-site-packages", v])
    site = pathlib.Path(run([v / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"]).strip())
    before_site = sorted(p.name for p in site.iterdir())
    before_source = source_snapshot()
    out = run([v / "bin" / "python", "-m", "pip", "install", "-v", "--no-build-isolation", "--no-index",
               "--no-cache-dir", SOURCE_DIR], timeout=3000, cwd=root, both=True)
    assert source_snapshot() == before_source, "pip install changed the source tree"
    return {"root": root, "python": v / "bin" / "python", "site": site, "before": before_site, "log": out}


def test_the_installed_package_works_from_outside_both_trees(venv, tmp_path):
    # -I: no PYTHONPATH, no user site, not the current directory (tmp_path, outside both trees anyway)
    code = ("import importlib.metadata as md, json, sys, numpy, kuka_kdl\n"
            "c = kuka_kdl.load_model('kr16ks').chain()\n"
            "q = numpy.radians([-20, -70, 100, 10, 35, 60])\n"
            "T = c.fk(q)\n"
            "q2, code = kuka_kdl.IkSolver(c, 'opw').solve(T, seed=q)\n"
            "print(json.dumps({'file': kuka_kdl.__file__, 'version': kuka_kdl.__version__, 'path': sys.path,\n"
            "  'dist': md.version('kuka_kdl'), 'requires': md.requires('kuka_kdl'),\n"
            "  'license': md.metadata('kuka_kdl')['License'], 'summary': md.metadata('kuka_kdl')['Summary'],\n"
            "  'models': [kuka_kdl.model_path(m) for m in ('kr16ks', 'kr6')],\n"
            "  'T': T.tolist(), 'q2': q2.tolist(), 'code': code,\n"
            "  'libs': sorted({l.split()[-1] for l in open('/proc/self/maps') if 'kuka_kdl' in l})}))\n")
    got = json.loads(run([venv["python"], "-I", "-c", code], cwd=tmp_path))
    site = venv["site"]
    assert pathlib.Path(got["file"]).is_relative_to(site)
    for entry in got["path"]:
        assert not pathlib.Path(entry or ".").resolve().is_relative_to(SOURCE_DIR), entry
    assert got["version"] == got["dist"] == CMAKE_VERSION
    assert got["requires"] == ["numpy"] and got["license"] and got["summary"]
    assert all(pathlib.Path(m).is_relative_to(site) and pathlib.Path(m).is_file() for m in got["models"])
    # self-contained: the module and the library it loaded are the package's
    assert len(got["libs"]) == 2 and all(pathlib.Path(p).is_relative_to(site / "kuka_kdl") for p in got["libs"])
    c = kuka_kdl.load_model("kr16ks").chain()
    q = np.radians([-20, -70, 100, 10, 35, 60])
    np.testing.assert_allclose(np.array(got["T"]), c.fk(q), rtol=0, atol=1e-12)
    assert got["code"] >= 0
    np.testing.assert_allclose(np.array(got["q2"]), q, atol=1e-9)


def test_the_wheel_build_was_lean(venv):
    # The commands setup.py ran (pip -v shows the backend's output): tests off, at most 2 jobs, ccache
    # when it is installed, CMake's build tree in a temporary directory.
    log = venv["log"]
    configure = [line for line in log.splitlines() if " -DKUKA_KDL_PYTHON_WHEEL=ON" in line]
    assert len(configure) == 1, log[-3000:]
    assert "-DKUKA_KDL_BUILD_TESTS=OFF" in configure[0]
    assert ("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache" in configure[0]) == bool(shutil.which("ccache"))
    build_dir = configure[0].split(" -B ")[1].split()[0]
    assert not pathlib.Path(build_dir).resolve().is_relative_to(SOURCE_DIR)
    jobs = re.findall(r"cmake --build \S+ --target \S+ -j (\d+)", log)
    assert jobs and all(1 <= int(j) <= 2 for j in jobs), jobs
    assert not pathlib.Path(build_dir).exists(), "the temporary build directory was left behind"


def test_pip_lists_it_and_uninstalls_every_file(venv):
    listed = json.loads(run([venv["python"], "-m", "pip", "list", "--format=json"]))
    names = {re.sub(r"[-_.]+", "-", p["name"]).lower(): p["version"] for p in listed}
    assert names.get("kuka-kdl") == CMAKE_VERSION
    run([venv["python"], "-m", "pip", "uninstall", "-y", "kuka_kdl"])
    assert sorted(p.name for p in venv["site"].iterdir()) == venv["before"]
    run([venv["python"], "-I", "-c", "import importlib.util, sys; sys.exit(importlib.util.find_spec('kuka_kdl') is not None)"],
        cwd=venv["root"])
