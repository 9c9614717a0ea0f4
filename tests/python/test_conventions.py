"""KUKA's XYZABC, Status and Turn from Python against the CLI and against their definitions."""
import numpy as np
import pytest

import kuka_kdl
from conftest import random_q


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def test_xyzabc_is_rz_ry_rx_in_mm_and_degrees(rng):
    for _ in range(50):
        x = np.concatenate([rng.uniform(-2000, 2000, 3), rng.uniform(-179, 179, 1), rng.uniform(-89, 89, 1),
                            rng.uniform(-179, 179, 1)])
        t = kuka_kdl.from_kuka_xyzabc(x)
        a, b, c = np.radians(x[3:])
        np.testing.assert_allclose(t[:3, :3], rz(a) @ ry(b) @ rx(c), atol=1e-15)
        np.testing.assert_allclose(t[:3, 3], x[:3] / 1000, atol=1e-15)
        np.testing.assert_allclose(kuka_kdl.to_kuka_xyzabc(t), x, atol=1e-9)


def test_xyzabc_stacks_and_gimbal_lock(kr16ks, rng, cli):
    q = random_q(kr16ks, rng, 20)
    t = kr16ks.fk(q)
    x = kuka_kdl.to_kuka_xyzabc(t)
    assert x.shape == (20, 6)
    np.testing.assert_allclose(kuka_kdl.from_kuka_xyzabc(x), t, atol=1e-12)
    out = cli("fk", "kr16ks", "--joints", ",".join(map(repr, q[3].tolist())), "--json")
    np.testing.assert_allclose(x[3], [out["kuka_xyzabc"][k] for k in "xyzabc"], atol=1e-9)
    lock = kuka_kdl.to_kuka_xyzabc(kuka_kdl.from_kuka_xyzabc([0, 0, 0, 30, 90, 10]))
    assert lock[3] == 0 and lock[4] == pytest.approx(90) and lock[5] == pytest.approx(-20)
    with pytest.raises(ValueError, match="xyzabc"):
        kuka_kdl.from_kuka_xyzabc([1, 2, 3])


def test_turn_and_status_bits():
    q = np.array([-0.1, 0.2, -0.3, 0.0, -1.0, 2.0])
    assert kuka_kdl.kuka_turn(q) == 0b010101
    # -q has A2 and A6 negative; A4 = -0.0 is not negative (KUKA: Turn bit set for a value < 0)
    assert kuka_kdl.kuka_turn(np.stack([q, -q])).tolist() == [0b010101, 0b100010]
    assert kuka_kdl.kuka_status(True, False, True) == 5
    assert kuka_kdl.status_turn_text(2, 35) == "S 'B010' T 'B100011'"
    with pytest.raises(ValueError):
        kuka_kdl.status_turn_text(8, 0)


def test_non_finite_rotation_gives_nan_angles():
    """A NaN or infinite rotation entry gave finite A, B, C (hypot/atan2 of inf, or the gimbal-lock branch
    for NaN); now all three are NaN, the position kept (conventions::toKukaXyzAbc)."""
    for bad in (np.nan, np.inf, -np.inf):
        for i in range(3):
            for j in range(3):
                t = np.eye(4)
                t[:3, 3] = (0.5, -0.25, 1.0)
                t[i, j] = bad
                p = kuka_kdl.to_kuka_xyzabc(t)
                assert np.isnan(p[3:]).all(), (bad, i, j, p)
                np.testing.assert_array_equal(p[:3], (500.0, -250.0, 1000.0))
    stack = np.tile(np.eye(4), (3, 1, 1))
    stack[1, 0, 0] = np.nan
    p = kuka_kdl.to_kuka_xyzabc(stack)
    assert np.isnan(p[1, 3:]).all() and np.isfinite(p[[0, 2]]).all()


def test_int_arguments_name_their_range():
    with pytest.raises(ValueError, match=r"status_turn_text: status: must be in 0\.\.7, got 8"):
        kuka_kdl.status_turn_text(8, 0)
    with pytest.raises(ValueError, match=r"status_turn_text: turn: must be in 0\.\.63, got " + str(2 ** 64)):
        kuka_kdl.status_turn_text(0, 2 ** 64)
