"""kuka_kdl.load_solver_plugin: the test plugin (tests/ik/plugin/lma_plugin.cpp, KDL's LMA as "plugin-lma")
through IkSolver, against the built-in kdl-lma and the CLI; the files it refuses, with SolverPluginError.

The plugins are built by CTest's build into $KUKA_KDL_TEST_PLUGIN_DIR (tests/CMakeLists.txt). A plugin stays
loaded for the rest of the process: every test loads what it needs (loading again is harmless).
"""
import os
import pathlib

import numpy as np
import pytest

import kuka_kdl
from conftest import SOURCE_DIR, random_q

PLUGIN_DIR = pathlib.Path(os.environ.get("KUKA_KDL_TEST_PLUGIN_DIR", SOURCE_DIR / "build" / "tests" / "plugins"))
BUILTINS = ["opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"]


def plugin(name):
    path = PLUGIN_DIR / f"libkuka_kdl_plugin_{name}.so"
    if not path.exists():
        pytest.fail(f"{path} does not exist: build the project first (the test plugins are part of it)")
    return path


def frame_text(t):
    return ",".join(repr(float(v)) for v in t.reshape(-1))


def test_the_plugins_solver_equals_the_builtin_lma_and_round_trips(robot, rng):
    _, _, chain = robot
    assert kuka_kdl.load_solver_plugin(str(plugin("lma"))) == ["plugin-lma"]
    names = kuka_kdl.ik_solver_names()
    assert names[:5] == BUILTINS and names.count("plugin-lma") == 1
    mine, builtin = kuka_kdl.IkSolver(chain, "plugin-lma"), kuka_kdl.IkSolver(chain, "kdl-lma")
    assert mine.method == "plugin-lma" and not mine.analytic
    for q in random_q(chain, rng, 20, shrink=0.8):
        t = chain.fk(q)
        seed = q + rng.uniform(-0.1, 0.1, size=q.shape)
        qa, ca = mine.solve(t, seed)
        qb, cb = builtin.solve(t, seed)
        assert ca == cb and ca >= 0, mine.str_error(ca)
        np.testing.assert_array_equal(qa, qb)  # the same KDL solver, the same settings: the same bits
        np.testing.assert_allclose(chain.fk(qa), t, rtol=0, atol=1e-6)
    with pytest.raises(TypeError, match="numeric solvers"):
        mine.solve_all(np.eye(4))


def test_the_plugins_solver_equals_the_cli_with_the_plugin(kr16ks, cli, rng):
    path = plugin("lma")
    kuka_kdl.load_solver_plugin(path)
    solver = kuka_kdl.IkSolver(kr16ks, "plugin-lma")
    for q in random_q(kr16ks, rng, 3, shrink=0.8):
        t = kr16ks.fk(q)
        seed = q + 0.05
        qs, code = solver.solve(t, seed)
        out = cli("ik", kuka_kdl.model_path("kr16ks"), "--plugin", path, "--solver", "plugin-lma", "--frame",
                  frame_text(t), "--seed", ",".join(repr(float(v)) for v in seed), "--json")
        assert out["solver"] == "plugin-lma" and out["error_code"] == code
        np.testing.assert_allclose(qs, out["solutions"][0]["q"], rtol=0, atol=1e-12)


def test_str_bytes_and_pathlike_name_the_same_plugin():
    path = plugin("lma")
    first = kuka_kdl.load_solver_plugin(path)
    assert first == ["plugin-lma"]
    assert kuka_kdl.load_solver_plugin(os.fsencode(str(path))) == first
    assert kuka_kdl.load_solver_plugin(str(path)) == first
    assert kuka_kdl.ik_solver_names().count("plugin-lma") == 1
    with pytest.raises(TypeError, match="expected str, bytes or os.PathLike, got int"):
        kuka_kdl.load_solver_plugin(3)


@pytest.mark.parametrize("name, reason, text", [
    ("no_entry", "no_entry_point", "not a kuka_kdl solver plugin"),
    ("other_version", "version_mismatch", f"this is kuka_kdl {kuka_kdl.__version__}"),
    ("duplicate", "registration_refused", "solver name 'plugin-lma' is already registered"),
    ("builtin", "registration_refused", "'opw' is a built-in"),
    ("throws", "registration_refused", "no licence for this solver"),
])
def test_plugins_that_are_refused(name, reason, text):
    kuka_kdl.load_solver_plugin(plugin("lma"))  # so that "duplicate" finds its name taken
    before = kuka_kdl.ik_solver_names()
    path = plugin(name)
    with pytest.raises(kuka_kdl.SolverPluginError) as e:
        kuka_kdl.load_solver_plugin(path)
    assert e.value.reason == reason
    assert e.value.path == str(path)
    assert f"'{path}'" in str(e.value) and text in str(e.value)
    assert isinstance(e.value, ValueError)
    assert kuka_kdl.ik_solver_names() == before  # nothing registered


def test_files_that_are_no_plugin(tmp_path):
    missing = tmp_path / "missing.so"
    with pytest.raises(kuka_kdl.SolverPluginError, match="no such file") as e:
        kuka_kdl.load_solver_plugin(missing)
    assert e.value.reason == "no_file" and str(missing) in str(e.value)
    text = tmp_path / "text.so"
    text.write_text("not a shared library\n")
    with pytest.raises(kuka_kdl.SolverPluginError, match="cannot be loaded") as e:
        kuka_kdl.load_solver_plugin(text)
    assert e.value.reason == "cannot_open" and str(text) in str(e.value)


def test_an_unknown_method_lists_the_plugins_names(kr16ks):
    kuka_kdl.load_solver_plugin(plugin("lma"))
    with pytest.raises(ValueError, match="'plugin-lma'"):
        kuka_kdl.IkSolver(kr16ks, "plugin-nothing")
