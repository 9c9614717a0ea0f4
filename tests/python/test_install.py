"""`cmake --install` of the build into a scratch prefix: the package goes where the interpreter looks for
that prefix, with a dist-info that importlib.metadata and pip read, and imports from there alone.

CTest python.install (label python;packaging). The prefix is chosen at install time: the build tree here
was configured for another one.
"""
import base64
import hashlib
import json
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import kuka_kdl
from conftest import SOURCE_DIR

BUILD_DIR = pathlib.Path(os.environ.get("KUKA_KDL_BUILD_DIR", SOURCE_DIR / "build"))
HELPER = SOURCE_DIR / "python" / "install_helper.py"
CMAKE_VERSION = re.search(r"^project\(kuka_kdl VERSION (\S+)", (SOURCE_DIR / "CMakeLists.txt").read_text(),
                          re.MULTILINE).group(1)


def clean_env(**extra):
    """The environment without the build tree's package on the path (LD_PRELOAD stays: under ASan it
    brings the sanitizer's runtime, which the module needs)."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PYTHONHOME")}
    env.update(extra)
    return env


def run(cmd, **kw):
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))}: exit {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def site_dir(prefix):
    return run([sys.executable, HELPER, "site-dir", prefix]).strip()


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    if not (BUILD_DIR / "CMakeCache.txt").exists():
        pytest.fail(f"no build tree at {BUILD_DIR}")
    p = tmp_path_factory.mktemp("prefix") / "usr"
    run(["cmake", "--install", BUILD_DIR, "--prefix", p])
    return p


def test_the_site_directory_is_the_one_a_venv_there_searches(prefix, tmp_path):
    rel = (prefix / "share" / "kuka_kdl" / "python-site-dir").read_text().strip()
    assert rel == site_dir(prefix)
    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", "--without-pip", venv])
    searched = run([venv / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"]).strip()
    assert pathlib.Path(searched) == venv / rel
    assert (prefix / rel / "kuka_kdl" / "__init__.py").is_file()
    assert (prefix / rel / "kuka_kdl" / "urdf" / "kr6.urdf").is_file()


@pytest.mark.parametrize("system_prefix", ["/usr", "/usr/local"])
def test_system_prefixes_go_where_the_interpreter_looks(system_prefix, tmp_path):
    # CPack and `cmake --install --prefix /usr`: the directory must be on the interpreter's own path.
    if not os.path.isdir("/usr/lib/python3/dist-packages"):
        pytest.skip("not a Debian interpreter")
    rel = site_dir(system_prefix)
    search_path = run([sys.executable, "-c", "import site; print('\\n'.join(site.getsitepackages()))"]).split()
    assert os.path.join(system_prefix, rel) in search_path
    out = run(["cmake", "--install", BUILD_DIR, "--prefix", system_prefix, "--component", "python"],
              env=dict(os.environ, DESTDIR=str(tmp_path)))
    assert f"goes to {system_prefix}/{rel}" in out
    assert (tmp_path / system_prefix.lstrip("/") / rel / "kuka_kdl" / "__init__.py").is_file()


def test_the_record_lists_every_file_with_its_hash(prefix):
    site = prefix / site_dir(prefix)
    info = site / f"kuka_kdl-{CMAKE_VERSION}.dist-info"
    assert (info / "top_level.txt").read_text().split() == ["kuka_kdl"]
    assert (info / "INSTALLER").read_text().strip() == "cmake"
    rows = [line.split(",") for line in (info / "RECORD").read_text().splitlines()]
    recorded = {path for path, _, _ in rows}
    on_disk = {str(p.relative_to(site)) for top in (site / "kuka_kdl", info) for p in top.rglob("*")
               if p.is_file() and "__pycache__" not in p.parts}
    assert recorded == on_disk
    for path, digest, size in rows:
        if path.endswith("/RECORD"):
            assert digest == size == ""
            continue
        data = (site / path).read_bytes()
        assert size == str(len(data))
        assert digest == "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def test_imports_from_the_prefix_alone_with_its_metadata(prefix, tmp_path):
    site = prefix / site_dir(prefix)
    code = ("import importlib.metadata as md, json, numpy, kuka_kdl\n"
            "c = kuka_kdl.load_model('kr6').chain()\n"
            "q = numpy.radians([10, -80, 95, 5, 40, -15])\n"
            "T = c.fk(q)\n"
            "q2, code = kuka_kdl.IkSolver(c, 'opw').solve(T, seed=q)\n"
            "print(json.dumps({'file': kuka_kdl.__file__, 'version': kuka_kdl.__version__,\n"
            "  'dist': md.version('kuka_kdl'), 'requires': md.requires('kuka_kdl'),\n"
            "  'summary': md.metadata('kuka_kdl')['Summary'], 'T': T.tolist(), 'q2': q2.tolist(), 'code': code,\n"
            "  'libs': sorted({l.split()[-1] for l in open('/proc/self/maps') if 'libkuka_kdl' in l})}))\n")
    got = json.loads(run([sys.executable, "-c", code], cwd=tmp_path, env=clean_env(PYTHONPATH=str(site))))
    assert pathlib.Path(got["file"]).is_relative_to(site)
    assert got["version"] == got["dist"] == CMAKE_VERSION
    assert got["requires"] == ["numpy"] and got["summary"]
    assert got["libs"] and all(pathlib.Path(p).is_relative_to(prefix) for p in got["libs"]), got["libs"]
    # the same numbers as the build tree's package
    c = kuka_kdl.load_model("kr6").chain()
    q = np.radians([10, -80, 95, 5, 40, -15])
    np.testing.assert_array_equal(np.array(got["T"]), c.fk(q))
    assert got["code"] >= 0
    np.testing.assert_allclose(np.array(got["q2"]), q, atol=1e-9)


def test_pip_sees_it_and_uninstalls_every_file(prefix, tmp_path):
    # A venv made at the prefix searches exactly the directory the package went to.
    work = tmp_path / "prefix"
    run(["cp", "-a", prefix, work])
    site = work / site_dir(prefix)
    run([sys.executable, "-m", "venv", "--system-site-packages", work])
    py = work / "bin" / "python"
    listed = json.loads(run([py, "-m", "pip", "list", "--format=json"], cwd=tmp_path, env=clean_env()))
    assert {"name": "kuka_kdl", "version": CMAKE_VERSION} in listed
    run([py, "-c", "import kuka_kdl"], cwd=tmp_path, env=clean_env())  # leaves a __pycache__ behind
    run([py, "-m", "pip", "uninstall", "-y", "kuka_kdl"], cwd=tmp_path, env=clean_env())
    left = [p.name for p in site.iterdir() if p.name.lower().startswith("kuka_kdl")]
    assert left == []


def test_an_install_replaces_the_metadata_of_an_earlier_one(tmp_path):
    p = tmp_path / "prefix"
    site = p / site_dir(p)
    stale = site / "kuka_kdl-0.0.1.dist-info"
    stale.mkdir(parents=True)
    (stale / "METADATA").write_text("Metadata-Version: 2.1\nName: kuka_kdl\nVersion: 0.0.1\n")
    run(["cmake", "--install", BUILD_DIR, "--prefix", p, "--component", "python"])
    assert sorted(d.name for d in site.glob("kuka_kdl-*")) == [f"kuka_kdl-{CMAKE_VERSION}.dist-info"]
