"""Unit mistakes caught (kuka_kdl.UnitWarning, from the library's model::UnitCheck) and one vocabulary
with the CLI: chain ends, stacks, metric names, error texts (issue 22 items 4 and 5)."""
import warnings

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import dynamics, weld

from conftest import random_q

HOME_DEG = np.array([0.0, -90.0, 90.0, 0.0, 0.0, 0.0])


@pytest.fixture
def solver(kr16ks):
    return kuka_kdl.IkSolver(kr16ks)


def no_unit_warning(call, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("error", kuka_kdl.UnitWarning)
        return call(*args, **kwargs)


def test_unit_warning_is_a_filterable_user_warning_exported_by_the_package():
    assert issubclass(kuka_kdl.UnitWarning, UserWarning)
    assert kuka_kdl.UnitWarning is kuka_kdl._kuka_kdl.UnitWarning
    assert kuka_kdl.UnitWarning.__module__ == "kuka_kdl"


@pytest.mark.parametrize("call", [
    lambda c, q: c.fk(q),
    lambda c, q: c.jacobian(q),
    lambda c, q: kuka_kdl.IkSolver(c).status_turn(q),
    lambda c, q: dynamics.rne(c, q),
    lambda c, q: dynamics.lagrange_euler(c, q),
    lambda c, q: dynamics.kdl_dynparam(c, q),
    lambda c, q: dynamics.gravity_torques(c, q),
], ids=["fk", "jacobian", "status_turn", "rne", "lagrange_euler", "kdl_dynparam", "gravity_torques"])
def test_degrees_given_as_radians_warn_once_per_call_and_valid_input_does_not(kr16ks, rng, call):
    with pytest.warns(kuka_kdl.UnitWarning, match=r"joint 'a2' = -90 rad .*degrees given as radians\?") as rec:
        call(kr16ks, HOME_DEG)
    assert len(rec) == 1
    assert rec[0].filename == __file__  # attributed to the caller, not to the package
    no_unit_warning(call, kr16ks, np.radians(HOME_DEG))
    no_unit_warning(call, kr16ks, random_q(kr16ks, rng, n=200, shrink=1.0))
    # A stack: one warning for the call, naming the first row and the count.
    q = random_q(kr16ks, rng, n=50)
    q[7], q[30] = HOME_DEG, HOME_DEG
    with pytest.warns(kuka_kdl.UnitWarning, match=r"row 7 of the stack; 2 rows have such values") as rec:
        call(kr16ks, q)
    assert len(rec) == 1


def test_the_warning_can_be_filtered_and_made_an_error(kr16ks):
    with warnings.catch_warnings():
        warnings.simplefilter("error", UserWarning)  # any other UserWarning would still raise
        warnings.simplefilter("ignore", kuka_kdl.UnitWarning)  # (the filter added last is matched first)
        kr16ks.fk(HOME_DEG)
    with warnings.catch_warnings():
        warnings.simplefilter("error", kuka_kdl.UnitWarning)
        with pytest.raises(kuka_kdl.UnitWarning, match="fk: q:"):
            kr16ks.fk(HOME_DEG)


def test_the_radian_and_degree_forms_give_the_same_answer(kr16ks):
    q_deg = np.array([10.0, -80.0, 100.0, 20.0, 45.0, 30.0])
    T = no_unit_warning(kr16ks.fk, np.radians(q_deg))
    np.testing.assert_array_equal(T, no_unit_warning(kr16ks.fk, np.deg2rad(q_deg)))
    with pytest.warns(kuka_kdl.UnitWarning):
        wrong = kr16ks.fk(q_deg)
    assert np.linalg.norm(wrong[:3, 3] - T[:3, 3]) > 1e-3  # a different pose: what the warning is about


def test_targets_in_millimetres_and_seeds_in_degrees_warn_in_solve_and_solve_all(kr16ks, solver, rng):
    T = kr16ks.fk(random_q(kr16ks, rng, n=20))
    no_unit_warning(solver.solve, T)
    no_unit_warning(solver.solve_all, T)
    no_unit_warning(solver.solve, T[0], seed=np.radians(HOME_DEG))
    mm = T.copy()
    mm[:, :3, 3] *= 1000
    for call in (solver.solve, solver.solve_all):
        name = call.__name__
        with pytest.warns(kuka_kdl.UnitWarning, match=name + r": T: the target is .* millimetres given as metres\?"):
            call(mm[3])
        with pytest.warns(kuka_kdl.UnitWarning, match=r"target 0 of the stack; 20 targets have such values") as rec:
            call(mm)
        assert len(rec) == 1
        with pytest.warns(kuka_kdl.UnitWarning, match=name + r": seed: joint 'a2' = -90 rad"):
            call(T[0], seed=HOME_DEG)
        with pytest.warns(kuka_kdl.UnitWarning, match=name + r": seed:"):
            call(T, seed=np.tile(HOME_DEG, (20, 1)))
    # A stack's targets are checked after the solve, by their codes (those in reach cannot be beyond twice the
    # reach): the same first target and count when only some are in millimetres, and with several threads.
    some = T.copy()
    some[[3, 7], :3, 3] *= 1000
    for call in (solver.solve, solver.solve_all):
        for threads in (1, 2):
            with pytest.warns(kuka_kdl.UnitWarning, match=r"target 3 of the stack; 2 targets have such values") as rec:
                call(some, threads=threads)
            assert len(rec) == 1
    with pytest.warns(kuka_kdl.UnitWarning, match=r"solve_status_turn: T: the target is"):
        solver.solve_status_turn(mm[0], 2, 0)


def test_the_weld_jobs_points_and_home_give_no_warning(kr16ks):
    job = weld.run()
    assert job.ok
    flange = kuka_kdl.load_model("kr16ks").chain(tip="flange")
    no_unit_warning(flange.fk, job.q)
    no_unit_warning(dynamics.rne, flange, job.q)
    no_unit_warning(kuka_kdl.IkSolver(flange).solve, job.frames, seed=job.q)
    no_unit_warning(kr16ks.fk, np.radians(HOME_DEG))


def test_status_turn_and_solve_status_turn_take_stacks(kr16ks, solver, rng):
    q = random_q(kr16ks, rng, n=40)
    status, turn = solver.status_turn(q)
    assert status.shape == turn.shape == (40,) and status.dtype == turn.dtype == np.uint8
    for k in range(40):
        assert solver.status_turn(q[k]) == (status[k], turn[k])
    T = kr16ks.fk(q)
    qs, codes = solver.solve_status_turn(T, 6, 0)
    assert qs.shape == (40, 6) and codes.shape == (40,)
    for k in range(40):
        q1, c1 = solver.solve_status_turn(T[k], 6, 0)
        assert c1 == codes[k]
        np.testing.assert_array_equal(q1, qs[k])
    # Each target back with its own Status and Turn: the original configuration.
    for k in range(5):
        qk, ck = solver.solve_status_turn(T[k], int(status[k]), int(turn[k]))
        assert ck >= 0
        np.testing.assert_allclose(qk, q[k], atol=1e-9)
    with pytest.raises(ValueError, match=r"status_turn: q: expected 6 joint values"):
        solver.status_turn(np.zeros((3, 5)))


def test_chain_ends_default_as_the_cli(cli, tmp_path):
    m = kuka_kdl.load_model("kr16ks")
    assert (m.chain().base, m.chain().tip) == ("base_link", "tool0")
    assert m.chain(tip="flange").tip == "flange"
    assert m.chain(None, None).tip == m.chain("", "").tip == "tool0"
    # A model without base_link and tool0: the root and the end of the serial chain, as kuka-kdl fk.
    serial = """<robot name="s"><link name="root"/><link name="l1"/><link name="l2"/>
      <joint name="j1" type="revolute"><parent link="root"/><child link="l1"/><origin xyz="0 0 0.5"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/>
      <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"""
    path = tmp_path / "serial.urdf"
    path.write_text(serial)
    c = kuka_kdl.RobotModel.from_file(path).chain()
    j = cli("fk", path, "--joints", "0,0", "--json")
    assert (c.base, c.tip) == (j["base"], j["tip"]) == ("root", "l2")
    # A branching tree: the same ModelError text as the CLI's message.
    branching = serial.replace("</robot>", '<link name="camera"/><joint name="jc" type="fixed"><parent link="l1"/>'
                               '<child link="camera"/></joint></robot>')
    bpath = tmp_path / "branching.urdf"
    bpath.write_text(branching)
    with pytest.raises(kuka_kdl.ModelError) as e:
        kuka_kdl.RobotModel.from_file(bpath).chain()
    assert e.value.code == "no_chain"
    assert "give the tip link (one of camera, l2)" in str(e.value)
    proc = cli("fk", bpath, "--joints", "0,0", check=False)
    assert proc.returncode == 2
    assert proc.stderr == f"kuka-kdl fk: {e.value}\n"


def test_metric_names_are_the_clis_and_the_old_spelling_is_deprecated(kr16ks, rng):
    T = kr16ks.fk(random_q(kr16ks, rng))
    seed = random_q(kr16ks, rng)
    q_new, _ = kuka_kdl.IkSolver(kr16ks, metric="max-abs").solve(T, seed)
    with pytest.warns(DeprecationWarning, match=r"'max_abs' is deprecated, use 'max-abs'"):
        old = kuka_kdl.IkSolver(kr16ks, metric="max_abs")
    np.testing.assert_array_equal(old.solve(T, seed)[0], q_new)
    with pytest.raises(ValueError, match=r"expected 'l2', 'max-abs' or 'time'"):
        kuka_kdl.IkSolver(kr16ks, metric="maxabs")


def test_from_kuka_xyzabc_names_the_quantity():
    with pytest.raises(ValueError, match=r"from_kuka_xyzabc: xyzabc: expected 6 numbers X, Y, Z, A, B, C") as e:
        kuka_kdl.from_kuka_xyzabc([1.0, 2.0, 3.0])
    assert "joint" not in str(e.value)
