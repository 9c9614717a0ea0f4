"""kuka_kdl.reach against `kuka-kdl reach`: the JSON, CSV and summary text byte for byte with the same
options and robot file, the numpy arrays against the CSV and the summary, the manipulability against
|det J| of the chain's Jacobian, bad options as ValueError / TypeError naming the argument (the library's
limits included), progress and cancel, the GIL released, no leak. Coarse grids keep it short."""
import gc
import json
import sys

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import reach

from conftest import interrupt_delay, non_utf8_model, random_q, traced_growth
from support import cli, runs_without_gil, stub_mismatches

COARSE = dict(resolution=0.25, directions=8, turns=2)
COARSE_ARGS = ("--resolution=0.25", "--orientations=8", "--turns=2")


def cli_reach(tmp_path, model, *args, check=0):
    out = tmp_path / "reach"
    code, stdout, err = cli("reach", model, "--json", "--no-plot", "--out", out, *args, check=check)
    return stdout, out


@pytest.fixture(scope="module")
def kr16_map():
    return reach.compute("kr16ks", **COARSE)


@pytest.mark.parametrize("name", ["kr16ks", "kr6"])
def test_reports_are_byte_identical_to_cli(tmp_path, name):
    m = reach.compute(name, **COARSE)
    stdout, out = cli_reach(tmp_path, kuka_kdl.model_path(name), *COARSE_ARGS)
    assert m.to_json() == stdout
    assert (out / "summary.json").read_text(encoding="utf-8") == stdout
    assert m.to_csv() == (out / "reach.csv").read_text(encoding="utf-8")
    assert m.summary_text() == (out / "summary.txt").read_text(encoding="utf-8")
    d = m.to_dict()
    assert d["model"] == kuka_kdl.model_path(name) and d["tip"] == "tool0"


@pytest.mark.parametrize("kw,args", [
    (dict(point="wrist_centre"), ("--wrist-centre",)),
    (dict(region=(0.2, -0.6, 0.0, 1.4, 0.6, 1.8)), ("--region=0.2,-0.6,0,1.4,0.6,1.8",)),
    (dict(region=((0.2, -0.6, 0.0), (1.4, 0.6, 1.8)), threads=1), ("--region=0.2,-0.6,0,1.4,0.6,1.8", "--threads=1")),
    (dict(directions=5, turns=3, threads=2), ("--orientations=5", "--turns=3", "--threads=2")),
])
def test_options_equal_cli(tmp_path, kw, args):
    opts = dict(COARSE, **kw)
    cli_args = [a for a in COARSE_ARGS if not any(a.split("=")[0] == b.split("=")[0] for b in args)] + list(args)
    m = reach.compute(kuka_kdl.model_path("kr16ks"), **opts)
    stdout, out = cli_reach(tmp_path, kuka_kdl.model_path("kr16ks"), *cli_args)
    assert m.to_json() == stdout
    assert m.to_csv() == (out / "reach.csv").read_text(encoding="utf-8")


def test_fixed_orientation_and_slice_equal_cli(tmp_path):
    abc = (30.0, 90.0, 0.0)
    frame = kuka_kdl.from_kuka_xyzabc([0, 0, 0, *abc])
    m = reach.compute("kr16ks", resolution=0.2, orientation=frame)
    stdout, out = cli_reach(tmp_path, kuka_kdl.model_path("kr16ks"), "--resolution=0.2", "--orientation=30,90,0",
                            "--slice-z=0.75")
    assert m.to_json(slice_z=0.75) == stdout and m.to_json(0.75) != m.to_json()
    assert m.to_csv() == (out / "reach.csv").read_text(encoding="utf-8")
    assert m.orientations.shape == (1, 3, 3) and np.array_equal(m.orientations[0], frame[:3, :3])
    # a 3x3 rotation is the same as the frame
    assert reach.compute("kr16ks", resolution=0.2, orientation=frame[:3, :3]).to_json(0.75) == stdout


def test_a_chain_and_a_model_equal_the_path():
    model = kuka_kdl.load_model("kr6")
    a = reach.compute(model.chain(), **COARSE).to_json()
    assert reach.compute(model, **COARSE).to_json() == a
    assert reach.compute(kuka_kdl.model_path("kr6"), **COARSE).to_json() == a
    # another tip: the CLI's --tip
    b = reach.compute(model, tip="flange", **COARSE)
    assert b.to_dict()["tip"] == "flange" and b.to_json() != a


def test_arrays_equal_the_csv_and_the_summary(kr16_map):
    m = kr16_map
    nx, ny, nz = m.shape
    v = nx * ny * nz
    k = len(m.orientations)
    assert k == COARSE["directions"] * COARSE["turns"] and m.orientations.shape == (k, 3, 3)
    assert len(m) == v and m.centres.shape == (v, 3) and m.centres.dtype == np.float64
    assert m.reached.shape == (v,) and m.reached.dtype == np.uint32
    assert m.fraction.shape == (v,) and m.fraction.dtype == np.float64
    assert m.manipulability.shape == (v,) and m.manipulability.dtype == np.float64
    rows = m.to_csv().splitlines()
    assert rows[0] == "x,y,z,reached,fraction,manipulability" and len(rows) == v + 1
    csv = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    assert np.allclose(csv[:, :3], m.centres, rtol=1e-9, atol=1e-12)
    assert np.array_equal(csv[:, 3], m.reached)
    assert np.allclose(csv[:, 4], m.fraction, rtol=1e-5, atol=1e-6)
    assert np.allclose(csv[:, 5], m.manipulability, rtol=1e-5, atol=1e-9)
    assert np.array_equal(m.fraction, m.reached / k)
    d, s = m.to_dict(), m.summary
    assert d["grid"] == {"nx": nx, "ny": ny, "nz": nz} and d["orientations"] == k
    assert s["voxels"] == d["voxels"] == v
    assert s["reachable"] == d["reachable"] == int(np.count_nonzero(m.reached))
    assert s["dexterous"] == d["dexterous"] == int(np.count_nonzero(m.reached == k))
    assert s["reached_targets"] == d["reached_targets"] == int(m.reached.sum())
    assert s["targets"] == d["targets"] and s["candidates"] == d["candidates"]
    assert s["reachable_volume"] == d["reachable_volume_m3"]
    assert s["max_manipulability"] == d["max_manipulability_m3"] == m.manipulability.max()
    assert np.allclose(s["best_voxel"], m.centres[np.argmax(m.manipulability)])
    assert list(s["best_voxel"]) == d["best_voxel"]
    assert s["simd"] == d["simd"] and s["threads"] == d["threads"]
    g = d["geometry"]
    for key in ("envelope_radius", "inner_radius", "wrist_reach", "hole_radius", "shoulder_radius", "tip_offset"):
        assert m.geometry[key] == g[key + "_m"]
    assert list(m.geometry["wrist_at_zero"]) == g["wrist_at_zero"]
    # grid order: x fastest, then y, then z
    c = m.centres.reshape(nz, ny, nx, 3)
    assert np.all(np.diff(c[..., 0], axis=2) > 0) and np.all(np.diff(c[..., 1], axis=1) > 0)
    assert np.all(np.diff(c[..., 2], axis=0) > 0)
    assert np.array_equal(m.grid("reached")[1, 2, 3], m.reached[(1 * ny + 2) * nx + 3])
    assert m.grid().shape == (nz, ny, nx)
    with pytest.raises(ValueError, match="name"):
        m.grid("volume")
    assert repr(m).startswith(f"ReachMap({v} voxels")


def test_orientations_are_rotations_with_the_fibonacci_axes(kr16_map):
    r = kr16_map.orientations
    assert np.allclose(np.einsum("kij,kil->kjl", r, r), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(r), 1)
    n = COARSE["directions"]
    z = r[::COARSE["turns"], :, 2]  # the tip z axis of each direction
    assert np.allclose(z[:, 2], 1 - (2 * np.arange(n) + 1) / n)


def test_manipulability_is_det_j(robot, rng):
    _, _, chain = robot
    q = random_q(chain, rng, 50)
    want = np.array([abs(np.linalg.det(chain.jacobian(x))) for x in q])
    got = reach.manipulability(chain, q)
    assert got.shape == (50,) and got.dtype == np.float64
    assert np.allclose(got, want, rtol=1e-9, atol=1e-12)
    one = reach.manipulability(chain, q[0])
    assert isinstance(one, float) and one == got[0]
    assert reach.manipulability(chain, list(q[1])) == got[1]
    # a wrist singularity: A5 = 0
    assert reach.manipulability(chain, np.array([0.3, -1.2, 1.0, 0.4, 0.0, 0.2])) < 1e-12


def test_manipulability_bad_inputs(kr16ks):
    with pytest.raises(ValueError, match="q"):
        reach.manipulability(kr16ks, np.zeros(5))
    with pytest.raises(ValueError, match="q"):
        reach.manipulability(kr16ks, np.zeros((2, 7)))
    with pytest.raises(TypeError, match="q"):
        reach.manipulability(kr16ks, "abc")
    with pytest.raises(TypeError, match="chain"):
        reach.manipulability("kr16ks", np.zeros(6))
    short = kuka_kdl.load_model("kr16ks").chain("base_link", "link_3")
    with pytest.raises(ValueError, match="OPW"):
        reach.manipulability(short, np.zeros(6))


def test_too_many_voxels_is_the_library_error(tmp_path):
    with pytest.raises(ValueError, match="resolution") as e:
        reach.compute("kr16ks", resolution=0.004)
    msg = str(e.value)
    assert str(reach.MAX_VOXELS) in msg and msg.startswith("reach.compute: resolution: ")
    code, _, err = cli("reach", kuka_kdl.model_path("kr16ks"), "--resolution=0.004", "--no-plot", "--out",
                       tmp_path / "r")
    assert code == 2 and msg[len("reach.compute: resolution: "):] in err


def test_too_many_orientations_is_the_library_error():
    assert reach.MAX_ORIENTATIONS == 32768
    with pytest.raises(ValueError, match="directions") as e:
        reach.compute("kr16ks", directions=20000, turns=2)
    assert str(reach.MAX_ORIENTATIONS) in str(e.value)


@pytest.mark.parametrize("kw,exc,word", [
    (dict(resolution=0.0), ValueError, "resolution"),
    (dict(resolution=float("nan")), ValueError, "resolution"),
    (dict(resolution="0.1"), TypeError, "resolution"),
    (dict(directions=0), ValueError, "directions"),
    (dict(directions=-1), ValueError, "directions"),
    (dict(directions=2.5), TypeError, "directions"),
    (dict(turns=0), ValueError, "turns"),
    (dict(threads=-2), ValueError, "threads"),
    (dict(threads=5000), ValueError, "threads"),
    (dict(point="elbow"), ValueError, "point"),
    (dict(point=1), TypeError, "point"),
    (dict(region=(0, 0, 0, 1, 1)), ValueError, "region"),
    (dict(region=(1, 0, 0, 0, 1, 1)), ValueError, "region"),
    (dict(region=(5, 5, 5, 6, 6, 6)), ValueError, "region"),
    (dict(region="box"), TypeError, "region"),
    (dict(orientation=np.eye(2)), ValueError, "orientation"),
    (dict(orientation=np.diag([1.0, 1.0, -1.0])), ValueError, "orientation"),
    (dict(orientation=2 * np.eye(3)), ValueError, "orientation"),
    (dict(progress=5), TypeError, "progress"),
])
def test_bad_options(kw, exc, word):
    with pytest.raises(exc, match=word):
        reach.compute("kr16ks", **dict(COARSE, **kw))


def test_bad_chains():
    with pytest.raises(TypeError, match="chain"):
        reach.compute(3)
    with pytest.raises(kuka_kdl.ModelError):
        reach.compute("/nonexistent/robot.urdf")
    with pytest.raises(kuka_kdl.ModelError):
        reach.compute("kr16ks", tip="no_such_link")
    with pytest.raises(TypeError, match="base and tip"):
        reach.compute(kuka_kdl.load_model("kr6").chain(), tip="flange")
    short = kuka_kdl.load_model("kr16ks").chain("base_link", "link_3")
    with pytest.raises(ValueError, match="OPW"):
        reach.compute(short, **COARSE)


def test_progress_and_cancel():
    seen = []
    m = reach.compute("kr16ks", resolution=0.1, directions=32, turns=4, progress=lambda d, t: seen.append((d, t)))
    total = m.summary["targets"]
    assert seen and seen[-1] == (total, total)
    assert all(t == total for _, t in seen) and [d for d, _ in seen] == sorted(d for d, _ in seen)

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        reach.compute("kr16ks", resolution=0.1, progress=stop)

    class Boom(Exception):
        pass

    def boom(done, total):
        raise Boom("stop here")

    with pytest.raises(Boom, match="stop here"):
        reach.compute("kr16ks", resolution=0.1, progress=boom)


def test_compute_releases_the_gil():
    chain = kuka_kdl.load_model("kr16ks").chain()
    res = 0.1
    while True:
        inside, seconds, m = runs_without_gil(lambda: reach.compute(chain, resolution=res, threads=1))
        if seconds >= 0.2 or res <= 0.02:
            break
        res /= 1.5
    assert m.summary["reachable"] > 0 and seconds >= 0.2, seconds
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_no_leak_over_many_calls():
    chain = kuka_kdl.load_model("kr6").chain()
    opts = dict(resolution=0.4, directions=2, turns=1, threads=1)

    def calls(k):
        for _ in range(k):
            m = reach.compute(chain, **opts)
            m.to_json(), m.to_csv()

    calls(20)
    gc.collect()
    count = sys.getrefcount(chain)
    grown = traced_growth(calls, 300)
    assert grown < 100_000, f"{grown} bytes more after 300 maps"
    assert sys.getrefcount(chain) == count


def test_stub_matches_the_module():
    assert stub_mismatches(kuka_kdl.reach) == []
    assert all(getattr(reach, n).__doc__ for n in ("compute", "manipulability", "ReachMap"))


def test_int_arguments_beyond_their_type_name_the_range():
    """directions=2**40 said "must be >= 0" (the value did not fit the C++ unsigned): each int argument says
    its name and range."""
    for kw, message in ((dict(directions=2 ** 40), r"directions: must be in 0\.\.4294967295, got 1099511627776"),
                        (dict(turns=-1), r"turns: must be in 0\.\.4294967295, got -1"),
                        (dict(threads=2 ** 70), r"threads: must be in 0\.\.1024, got " + str(2 ** 70)),
                        (dict(max_targets=0), r"max_targets: must be in 1\.\.")):
        with pytest.raises(ValueError, match="^reach.compute: " + message):
            reach.compute("kr16ks", **dict(COARSE, **kw))


def test_max_targets_caps_the_map():
    assert reach.compute.__kwdefaults__["max_targets"] == reach.DEFAULT_MAX_TARGETS > 0  # the library's
    m = reach.compute("kr16ks", **COARSE)
    targets = m.summary["targets"]
    with pytest.raises(ValueError, match="targets"):
        reach.compute("kr16ks", **COARSE, max_targets=targets // 2)
    assert reach.compute("kr16ks", **COARSE, max_targets=targets).summary == m.summary


def test_non_utf8_names_in_the_reports(tmp_path):
    m = reach.compute(str(non_utf8_model(tmp_path)), **COARSE)
    # JSON replaces the bytes by U+FFFD; the text reports write them as \xHH (core::printableText)
    assert json.loads(m.to_json())["robot"] == "kr16ks-\ufffdt\ufffd" and "kr16ks-\\xE9t\\xE9" in m.summary_text()


def test_ctrl_c_stops_a_long_map():
    """SIGINT 1 s into a map of ~4e7 targets on one thread (~8 s of work) reaches Python within 0.5 s."""
    delay = interrupt_delay("kuka_kdl.reach.compute('kr16ks', resolution=0.04, threads=1)")
    assert delay < 0.5, f"KeyboardInterrupt {delay:.2f} s after the signal"
