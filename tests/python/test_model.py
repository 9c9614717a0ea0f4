"""kuka_kdl.RobotModel and Chain against the C++ CLI (kuka-kdl fk) and KDL's conventions."""
import gc
import os
import pathlib
import sys

import numpy as np
import pytest

import kuka_kdl
from conftest import SOURCE_DIR, non_utf8_model, random_q, rss_bytes, rss_grew_less_than, traced_growth


def test_shipped_models_are_the_repository_models():
    for name in ("kr16ks", "kr6"):
        shipped = pathlib.Path(kuka_kdl.model_path(name)).read_text()
        assert shipped == (SOURCE_DIR / "urdf" / f"{name}.urdf").read_text()
    with pytest.raises(ValueError, match="unknown model 'kr99'"):
        kuka_kdl.model_path("kr99")


def test_model_attributes(robot):
    name, path, chain = robot
    m = kuka_kdl.RobotModel.from_file(pathlib.Path(path))  # os.PathLike too
    assert m.name == name and m.source == path and m.root_link == m.link_names[0]
    assert chain.dof == 6 and chain.base == "base_link" and chain.tip == "tool0"
    assert len(chain.joint_names) == 6 and [j["name"] for j in chain.joints] == chain.joint_names
    for arr in (chain.lower, chain.upper, chain.velocity, chain.effort):
        assert arr.dtype == np.float64 and arr.shape == (6,)
    assert np.all(chain.lower < chain.upper) and np.all(chain.velocity > 0)
    assert "RobotModel('%s'" % name in repr(m) and "'a1'" in repr(chain).lower()
    masses = [l["mass"] for l in m.links if l["mass"] is not None]
    assert masses and all(x > 0 for x in masses)


def test_fk_equals_cli(robot, cli, rng):
    name, path, chain = robot
    for q in random_q(chain, rng, 5):
        out = cli("fk", path, "--joints", ",".join(repr(float(v)) for v in q), "--json")
        np.testing.assert_allclose(chain.fk(q), np.array(out["frame"]), rtol=0, atol=1e-12)
        np.testing.assert_allclose(kuka_kdl.to_kuka_xyzabc(chain.fk(q)),
                                   [out["kuka_xyzabc"][k] for k in "xyzabc"], rtol=0, atol=1e-9)


def test_fk_stack_shapes_and_rows(kr16ks, rng):
    q = random_q(kr16ks, rng, 50)
    stack = kr16ks.fk(q)
    assert stack.shape == (50, 4, 4) and stack.dtype == np.float64
    for i in (0, 17, 49):
        np.testing.assert_array_equal(stack[i], kr16ks.fk(q[i]))
    np.testing.assert_array_equal(stack[:, 3], np.tile([0, 0, 0, 1.0], (50, 1)))
    # non-contiguous and integer input are converted, not refused
    wide = np.zeros((50, 12))
    wide[:, ::2] = q
    np.testing.assert_array_equal(kr16ks.fk(wide[:, ::2]), stack)
    np.testing.assert_array_equal(kr16ks.fk(np.zeros(6, dtype=np.int32)), kr16ks.fk(np.zeros(6)))
    assert kr16ks.fk(np.zeros((0, 6))).shape == (0, 4, 4)


def test_fk_segment_and_jacobian_by_finite_differences(kr16ks, rng):
    q = random_q(kr16ks, rng)
    np.testing.assert_array_equal(kr16ks.fk(q, segment=-1), kr16ks.fk(q))
    np.testing.assert_allclose(kr16ks.fk(q, segment=0), np.eye(4), atol=0)
    with pytest.raises(IndexError, match="segment 99"):
        kr16ks.fk(q, segment=99)
    j = kr16ks.jacobian(q)
    assert j.shape == (6, 6)
    h = 1e-7
    for k in range(6):
        dq = np.zeros(6)
        dq[k] = h
        d = (kr16ks.fk(q + dq) - kr16ks.fk(q - dq)) / (2 * h)
        np.testing.assert_allclose(j[:3, k], d[:3, 3], atol=1e-7)
        w = d[:3, :3] @ kr16ks.fk(q)[:3, :3].T  # skew(omega)
        np.testing.assert_allclose(j[3:, k], [w[2, 1], w[0, 2], w[1, 0]], atol=1e-7)
    assert kr16ks.jacobian(random_q(kr16ks, rng, 3)).shape == (3, 6, 6)


@pytest.mark.parametrize("bad, error, text", [
    (np.zeros(5), ValueError, r"fk: q: expected 6 joint values .* got shape \(5,\)"),
    (np.zeros((2, 3, 6)), ValueError, r"got shape \(2, 3, 6\)"),
    ("abc", TypeError, "expected an array of numbers, got str"),
    (None, TypeError, "got NoneType"),
    ([1, 2, "x", 4, 5, 6], TypeError, "expected an array of numbers"),
])
def test_fk_bad_input(kr16ks, bad, error, text):
    with pytest.raises(error, match=text):
        kr16ks.fk(bad)


def test_fk_nan_gives_nan(kr16ks):
    q = np.zeros(6)
    q[1] = np.nan
    assert np.isnan(kr16ks.fk(q)[:3]).any()


def test_model_errors_carry_the_cpp_codes(tmp_path):
    with pytest.raises(kuka_kdl.ModelError) as e:
        kuka_kdl.RobotModel.from_file(tmp_path / "missing.urdf")
    assert e.value.code == "io" and "no such file" in str(e.value) and isinstance(e.value, ValueError)
    with pytest.raises(kuka_kdl.ModelError) as e:
        kuka_kdl.RobotModel.from_string("<robot name='x'><link name='a'/>", source="mine.urdf")
    assert e.value.code == "xml" and str(e.value).startswith("mine.urdf")
    with pytest.raises(kuka_kdl.ModelError) as e:
        kuka_kdl.load_model("kr6").chain("base_link", "nowhere")
    assert e.value.code == "no_such_link" and e.value.element == "link 'nowhere'"
    assert str(e.value) == f"{e.value.where}: {e.value.detail}"


def test_no_leak_over_many_calls(kr16ks):
    q = np.zeros(6)
    for _ in range(1000):
        kr16ks.fk(q)
    gc.collect()
    refs, rss = sys.getrefcount(q), rss_bytes()

    def calls(k):
        for _ in range(k):
            kr16ks.fk(q)
            kr16ks.jacobian(q)

    grown = traced_growth(calls, 100_000)
    assert sys.getrefcount(q) == refs
    assert grown < 64 * 1024, f"{grown} bytes kept after 1e5 calls"
    assert rss_grew_less_than(rss, 8 << 20), "resident memory grew by more than 8 MiB over 1e5 calls"


def test_paths_bytes_and_undecodable_names(tmp_path):
    src = pathlib.Path(kuka_kdl.model_path("kr6")).read_bytes()
    odd = pathlib.Path(os.fsdecode(bytes(tmp_path) + b"/caf\xe9"))
    odd.mkdir()
    (odd / "r.urdf").write_bytes(src)
    for path in (odd / "r.urdf", str(odd / "r.urdf"), os.fsencode(odd / "r.urdf")):
        m = kuka_kdl.RobotModel.from_file(path)
        assert m.name == "kr6" and m.source == str(odd / "r.urdf")
    with pytest.raises(kuka_kdl.ModelError) as e:
        kuka_kdl.RobotModel.from_file(odd / "missing.urdf")
    assert e.value.source == str(odd / "missing.urdf") and "\ufffd" in str(e.value)
    with pytest.raises(TypeError, match="path"):
        kuka_kdl.RobotModel.from_file(3)



def test_non_utf8_names_are_replacement_characters(tmp_path):
    """Names the library returns that are not UTF-8 come out with U+FFFD (as the CLI writes them), through
    one conversion, instead of raising UnicodeDecodeError."""
    m = kuka_kdl.RobotModel.from_file(non_utf8_model(tmp_path))
    assert m.name == "kr16ks-\ufffdt\ufffd" and "kr16ks-\ufffdt\ufffd" in repr(m)
    assert "link_\ufffd1" in m.link_names and "a\ufffd1" in m.joint_names
    assert "link_\ufffd1" in [link["name"] for link in m.links]
    assert "a\ufffd1" in [link["parent_joint"] for link in m.links]
    joint = next(j for j in m.joints if j["name"] == "a\ufffd1")
    assert joint["child"] == "link_\ufffd1"
    c = m.chain()
    assert "link_\ufffd1" in c.segment_names and c.joint_names[0] == "a\ufffd1" and c.joints[0]["name"] == "a\ufffd1"
    assert "'a\ufffd1'" in repr(c)
    assert "'base_link' -> 'tool0'" in repr(kuka_kdl.IkSolver(c))


def test_a_nul_byte_path_is_a_model_error_with_a_message():
    """A name holding a NUL byte would be opened up to the NUL (another file); what() is a C string, so
    the message lost everything after it (an empty ModelError for b'\\x00'). Refused, the NUL shown as \\0."""
    with pytest.raises(kuka_kdl.ModelError, match=r"\\0: its name holds a NUL byte"):
        kuka_kdl.RobotModel.from_file(b"\x00")
    with pytest.raises(kuka_kdl.ModelError, match=r"kr6\.urdf\\0\.bak: its name holds a NUL byte"):
        kuka_kdl.RobotModel.from_file(kuka_kdl.model_path("kr6").encode() + b"\x00.bak")
