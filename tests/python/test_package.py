"""The package as users get it: installed where Debian's python3 finds it, stubs for every public name,
docstrings, and what the module says about itself."""
import ast
import os
import pathlib
import subprocess
import sys

import pytest

import kuka_kdl
from conftest import SOURCE_DIR

BUILD_DIR = pathlib.Path(os.environ.get("KUKA_KDL_BUILD_DIR", SOURCE_DIR / "build"))
PACKAGE_SOURCE = SOURCE_DIR / "python" / "kuka_kdl"


def public_names(module):
    return {n for n in dir(module) if not n.startswith("_") and not isinstance(getattr(module, n), type(os))}


def stub_names(path):
    tree = ast.parse(path.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
        elif isinstance(node, ast.ImportFrom):
            names.update(a.asname or a.name for a in node.names)
    return names


def test_version_matches_the_project():
    cmake = (SOURCE_DIR / "CMakeLists.txt").read_text()
    assert f"project(kuka_kdl VERSION {kuka_kdl.__version__} " in cmake


def test_every_public_name_has_a_stub_and_a_docstring():
    declared = stub_names(PACKAGE_SOURCE / "__init__.pyi") | stub_names(PACKAGE_SOURCE / "_kuka_kdl.pyi")
    missing = public_names(kuka_kdl) - declared
    assert not missing, f"not in the stubs: {sorted(missing)}"
    for name in public_names(kuka_kdl):
        assert getattr(kuka_kdl, name).__doc__, f"kuka_kdl.{name} has no docstring"
    for cls in (kuka_kdl.RobotModel, kuka_kdl.Chain, kuka_kdl.IkSolver, kuka_kdl.IkSolutions):
        for attr, value in vars(cls).items():
            if not attr.startswith("_"):
                assert getattr(value, "__doc__", None), f"{cls.__name__}.{attr} has no docstring"


def test_stubs_match_the_runtime_methods():
    tree = ast.parse((PACKAGE_SOURCE / "_kuka_kdl.pyi").read_text())
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and hasattr(kuka_kdl, node.name):
            runtime = {n for n in vars(getattr(kuka_kdl, node.name)) if not n.startswith("_")}
            stubbed = {b.name for b in node.body if isinstance(b, ast.FunctionDef)} | {
                t.id for b in node.body if isinstance(b, ast.AnnAssign) for t in [b.target] if isinstance(t, ast.Name)}
            assert runtime <= stubbed, f"{node.name}: not in the stubs: {sorted(runtime - stubbed)}"


def test_install_lands_where_debians_python_finds_it(tmp_path):
    if not (BUILD_DIR / "CMakeCache.txt").exists():
        pytest.skip(f"no build tree at {BUILD_DIR}")
    env = dict(os.environ, DESTDIR=str(tmp_path))
    subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", "/usr/local"], check=True, env=env,
                   capture_output=True)
    site = f"/usr/local/lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
    assert (tmp_path / site.lstrip("/") / "kuka_kdl" / "urdf" / "kr16ks.urdf").exists()
    probe = "import site; print('\\n'.join(site.getsitepackages()))"
    if os.path.exists("/usr/bin/python3"):
        on_path = subprocess.run(["/usr/bin/python3", "-c", probe], capture_output=True, text=True).stdout.split()
        assert site in on_path, f"{site} is not on Debian python3's path {on_path}"
    # the installed package imports from there alone (the library found through the module's RUNPATH)
    code = ("import kuka_kdl, numpy; m = kuka_kdl.load_model('kr6'); print(kuka_kdl.__file__); "
            "print(m.chain().fk(numpy.zeros(6))[0, 3])")
    # (LD_PRELOAD stays: under ASan it brings the sanitizer's runtime, which the module needs)
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    clean["PYTHONPATH"] = str(tmp_path / site.lstrip("/"))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=clean)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(str(tmp_path))


def test_the_readme_example_runs_as_printed():
    readme = (SOURCE_DIR / "README.md").read_text()
    start = readme.index("## From Python")
    block = readme[readme.index("```python\n", start) + len("```python\n"):]
    block = block[:block.index("```")]
    scope = {}
    exec(compile(block, "README.md (From Python)", "exec"), scope)
    assert scope["code"] == 0 and scope["batch"].q.shape == (1_000_000, 8, 6)
    assert scope["report"].valid and scope["job"].ok and scope["tau"].shape == (10, 6)
