"""kuka_kdl.trajectory against `kuka-kdl trajectory`: the JSON, CSV and summary text byte for byte with the
same options and robot file, the numpy samples against the CSV and against FK, the Jacobian and the
dynamics of the package, a path out of reach as an outcome (the CLI's message), bad options as ValueError /
TypeError naming the argument, the GIL released, no leak."""
import gc
import os
import sys
import warnings

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import dynamics, trajectory

from conftest import interrupt_delay, non_utf8_model, traced_growth
from support import THIRD_PARTY_DIR, cli, runs_without_gil, stub_mismatches

FAST = dict(dt=0.01)


def cli_trajectory(tmp_path, model, *args, check=0):
    out = tmp_path / "traj"
    code, stdout, err = cli("trajectory", model, "--json", "--out", out, *args, check=check)
    return stdout, out, err


@pytest.fixture(scope="module")
def kr6_study():
    return trajectory.run("kr6")


def test_default_study_is_byte_identical_to_cli(tmp_path, kr6_study):
    stdout, out, _ = cli_trajectory(tmp_path, kuka_kdl.model_path("kr6"))
    s = kr6_study
    assert s.ok and s.outcome == "ok" and s.message is None and bool(s)
    csv_path = str(out) + "/trajectory.csv"
    assert s.to_json(csv=csv_path) == stdout
    assert (out / "summary.json").read_text(encoding="utf-8") == stdout
    assert s.to_csv() == (out / "trajectory.csv").read_text(encoding="utf-8")
    assert s.summary_text() == (out / "summary.txt").read_text(encoding="utf-8")
    assert s.to_dict(csv_path)["model"] == kuka_kdl.model_path("kr6")
    assert s.to_dict()["csv"] == "trajectory.csv"


def test_options_equal_cli(tmp_path):
    kw = dict(start=(0.9, -0.5, 1.2), end=(0.7, 0.6, 1.0), orientation=(0.1, 0.2, -0.3), speed=0.4, dt=0.005,
              payload=6.5, gain=12.0)
    s = trajectory.run("kr16ks", **kw)
    stdout, out, _ = cli_trajectory(tmp_path, kuka_kdl.model_path("kr16ks"), "--from=0.9,-0.5,1.2",
                                    "--to=0.7,0.6,1.0", "--rpy=0.1,0.2,-0.3", "--speed=0.4", "--dt=0.005",
                                    "--payload=6.5", "--gain=12")
    assert s.ok and s.to_json(csv=str(out) + "/trajectory.csv") == stdout
    assert s.to_csv() == (out / "trajectory.csv").read_text(encoding="utf-8")
    assert s.summary_text() == (out / "summary.txt").read_text(encoding="utf-8")
    # the orientation as a matrix: the same study
    r = trajectory.run("kr16ks", **dict(kw, orientation=_rpy_matrix(0.1, 0.2, -0.3)))
    assert np.allclose(r.samples.q, s.samples.q, atol=1e-9)


def _rpy_matrix(r, p, y):
    def rx(a):
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    def ry(a):
        return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])

    def rz(a):
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    return rz(y) @ ry(p) @ rx(r)


def test_chain_model_and_base_tip(tmp_path):
    model = kuka_kdl.load_model("kr6")
    a = trajectory.run(model, **FAST).to_json()
    assert trajectory.run(model.chain("base_link", "flange"), **FAST).to_json() == a
    assert trajectory.run(kuka_kdl.model_path("kr6"), **FAST).to_json() == a
    b = trajectory.run(model, tip="tool0", **FAST)
    stdout, out, _ = cli_trajectory(tmp_path, kuka_kdl.model_path("kr6"), "--tip=tool0", "--dt=0.01")
    assert b.to_json(str(out) + "/trajectory.csv") == stdout and b.to_dict()["tip"] == "tool0"


def test_samples_equal_the_csv(kr6_study):
    s = kr6_study
    m = len(s.samples)
    lines = s.to_csv().splitlines()
    header = lines[0].split(",")
    data = np.array([[float(x) for x in r.split(",")] for r in lines[1:]])
    assert data.shape == (m, len(header)) and m == s.to_dict()["samples"]
    col = {h: data[:, i] for i, h in enumerate(header)}
    sm = s.samples
    for name in ("t", "manipulability", "control_error"):
        a = getattr(sm, name)
        assert a.shape == (m,) and a.dtype == np.float64
        assert np.allclose(a, col[name], rtol=1e-9, atol=1e-12)
    assert sm.desired.shape == (m, 4, 4)
    for k, axis in enumerate("xyz"):
        assert np.allclose(sm.desired[:, k, 3], col[axis], rtol=1e-9, atol=1e-12)
    for name in ("q", "qd", "qdd", "tau", "tau_le"):
        a = getattr(sm, name)
        assert a.shape == (m, 6) and a.dtype == np.float64
        want = np.stack([col[f"{name}_{j}"] for j in s.joint_names], axis=1)
        assert np.allclose(a, want, rtol=1e-9, atol=1e-9), name


def test_summary_equals_the_samples_and_the_json(kr6_study):
    s, d = kr6_study, kr6_study.to_dict()
    sm = s.samples
    assert s.max_abs_tau.tolist() == d["max_abs_tau"] == np.max(np.abs(sm.tau), axis=0).tolist()
    assert s.max_abs_qd.tolist() == d["max_abs_qd"] == np.max(np.abs(sm.qd), axis=0).tolist()
    assert s.velocity_limit.tolist() == d["velocity_limit"]
    assert s.joints_over_speed_limit == d["joints_over_speed_limit"]
    assert s.max_rel_diff_le == d["max_rel_diff_rne_lagrange"]
    assert s.min_manipulability == d["min_manipulability"] == sm.manipulability.min()
    assert s.final_control_error == d["final_control_error_m"] == sm.control_error[-1]
    assert len(s.joint_names) == 6 and "Study(outcome='ok'" in repr(s)


def test_samples_against_fk_jacobian_and_dynamics(kr6_study):
    """The study's numbers from the package's own FK, Jacobian and dynamics."""
    s = kr6_study
    chain = kuka_kdl.load_model("kr6").chain("base_link", "flange")
    sm = s.samples
    idx = np.linspace(1, len(sm) - 2, 40).astype(int)
    t = chain.fk(sm.q[idx])
    assert np.allclose(t, sm.desired[idx], atol=1e-9)  # IK: FK of q is the path frame
    assert np.allclose(sm.desired[[0, -1], :3, 3], [trajectory.DEFAULT_START, trajectory.DEFAULT_END], atol=1e-12)
    # constant tool speed along the path, fixed orientation: J qd = (v, 0)
    v = (np.array(trajectory.DEFAULT_END) - trajectory.DEFAULT_START)
    v = 0.25 * v / np.linalg.norm(v)
    for k in idx:
        tw = chain.jacobian(sm.q[k]) @ sm.qd[k]
        assert np.allclose(tw, np.r_[v, 0, 0, 0], atol=1e-8)
    # torques: RNE with the 16 kg payload 0.1 m along the tip z; Lagrange-Euler close to it
    pay = dynamics.Payload(16.0, com=(0.0, 0.0, 0.1))
    tau = dynamics.rne(chain, sm.q[idx], sm.qd[idx], sm.qdd[idx], payload=pay)
    assert np.allclose(tau, sm.tau[idx], rtol=1e-9, atol=1e-8)
    rel = np.max(np.abs(sm.tau - sm.tau_le)) / np.max(np.abs(sm.tau))
    assert rel <= s.max_rel_diff_le * 1.0000001 + 1e-15 and s.max_rel_diff_le < 1e-6


def test_out_of_reach_is_an_outcome_with_the_cli_message(tmp_path):
    s = trajectory.run("kr6", start=(0.5, 0.0, 1.2), end=(3.0, 0.0, 1.2), **FAST)
    assert not s.ok and not bool(s) and s.outcome == "no_solution"
    assert s.message and s.where.startswith("sample ")
    assert s.joints_over_speed_limit == [] and "no_solution" in repr(s)
    for call in (s.to_json, s.to_csv, s.summary_text):
        with pytest.raises(ValueError, match="did not succeed"):
            call()
    _, out, err = cli_trajectory(tmp_path, kuka_kdl.model_path("kr6"), "--from=0.5,0,1.2", "--to=3,0,1.2",
                                 "--dt=0.01", check=1)
    assert s.message in err


@pytest.mark.parametrize("kw,exc,word", [
    (dict(speed=0.0), ValueError, "options.path"),
    (dict(speed=-1.0), ValueError, "options.path"),
    (dict(dt=float("nan")), ValueError, "options.path"),
    (dict(start=(0.5, 0.1, 1.2), end=(0.5, 0.1, 1.2)), ValueError, "options.path"),
    (dict(payload=-1.0), ValueError, "options.payload"),
    (dict(payload_cog=(0, float("inf"), 0)), ValueError, "options.payload"),
    (dict(gain=float("nan")), ValueError, "options.payload"),
    (dict(dt=100.0), ValueError, "options.dt: the path would have 2 samples"),
    (dict(dt=1e-7), ValueError, "the path would have 5.9.*e\\+07 samples"),  # (the cap: max_samples)
    (dict(start=(1.0, 2.0)), ValueError, "start"),
    (dict(end=np.zeros((2, 3))), ValueError, "end"),
    (dict(payload_cog="0,0,0"), TypeError, "payload_cog"),
    (dict(orientation=np.eye(2)), ValueError, "orientation"),
    (dict(orientation=np.diag([1.0, 1.0, -1.0])), ValueError, "not a rotation"),
    (dict(orientation=2 * np.eye(4)), ValueError, "not a rotation"),
    (dict(orientation=(0, float("nan"), 0)), ValueError, "orientation"),
    (dict(speed="fast"), TypeError, "speed"),
    (dict(dt=None), TypeError, "dt"),
    (dict(payload=True), TypeError, "payload"),
])
def test_bad_options(kw, exc, word):
    with pytest.raises(exc, match=word):
        trajectory.run("kr6", **kw)


def test_bad_chains():
    with pytest.raises(TypeError, match="robot"):
        trajectory.run(42)
    with pytest.raises(kuka_kdl.ModelError):
        trajectory.run("/nonexistent/robot.urdf")
    with pytest.raises(TypeError, match="base and tip"):
        trajectory.run(kuka_kdl.load_model("kr6").chain(), tip="tool0")
    with pytest.raises(ValueError, match="chain"):
        trajectory.run("kr6", tip="link_3", **FAST)
    with pytest.raises(TypeError, match="csv"):
        trajectory.run("kr6", **FAST).to_json(csv=3)


def test_run_releases_the_gil():
    chain = kuka_kdl.load_model("kr6").chain("base_link", "flange")
    dt = 0.002
    while True:
        inside, seconds, s = runs_without_gil(lambda: trajectory.run(chain, dt=dt))
        if seconds >= 0.2 or dt <= 0.0001:
            break
        dt /= 2
    assert s.ok and seconds >= 0.2, (s, seconds)
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_no_leak_over_many_calls():
    chain = kuka_kdl.load_model("kr6").chain("base_link", "flange")

    def calls(k):
        for _ in range(k):
            s = trajectory.run(chain, dt=0.05)
            s.to_json(), s.to_csv()

    calls(10)
    gc.collect()
    count = sys.getrefcount(chain)
    grown = traced_growth(calls, 200)
    assert grown < 100_000, f"{grown} bytes more after 200 studies"
    assert sys.getrefcount(chain) == count


def test_stub_matches_the_module():
    assert stub_mismatches(kuka_kdl.trajectory) == []
    assert all(getattr(trajectory, n).__doc__ for n in ("run", "Study"))


def test_ctrl_c_stops_a_long_study():
    """StudyOptions::progress bound: SIGINT 1 s into a study of ~6e5 samples (~20 s of work)
    reaches Python as KeyboardInterrupt within 0.5 s."""
    delay = interrupt_delay("trajectory.run(dt=0.00001)")
    assert delay < 0.5, f"KeyboardInterrupt {delay:.2f} s after the signal"


def test_max_samples_caps_the_study():
    assert trajectory.run.__kwdefaults__["max_samples"] == trajectory.DEFAULT_MAX_SAMPLES > 0  # the library's
    with pytest.raises(ValueError, match="samples"):
        trajectory.run(dt=0.002, max_samples=100)  # ~3000 samples
    assert len(trajectory.run(dt=0.02, max_samples=1000).samples) <= 1000
    with pytest.raises(ValueError, match=r"trajectory.run: max_samples: must be in 1\.\."):
        trajectory.run(max_samples=0)


def test_non_utf8_names_in_the_reports(tmp_path):
    s = trajectory.run(str(non_utf8_model(tmp_path)))
    assert s.ok and s.joint_names[0] == "a\ufffd1"
    assert "kr16ks-\ufffdt\ufffd" in s.to_json() and "kr16ks-\\xE9t\\xE9" in s.summary_text()


# ---------------------------------------------------------------- assumed values and a massless model (issue 27)

def test_assumed_values_and_effort_limits_as_the_json_says(kr6_study):
    s, d = kr6_study, kr6_study.to_dict()
    assert s.assumed == d["assumed"] and set(s.assumed) == {"effort_limits", "payload"}
    assert "kr6" in s.assumed["effort_limits"] and "16 kg" in s.assumed["payload"]
    assert s.effort_limit.tolist() == d["effort_limit"] == [1270, 1300, 290, 30, 30, 10]  # urdf/README.md
    own = trajectory.run("kr6", payload=5.0, **FAST)
    assert set(own.assumed) == {"effort_limits"} and own.to_dict()["assumed"] == own.assumed


def test_a_massless_chain_warns_as_the_cli_does(tmp_path):
    model = os.path.join(THIRD_PARTY_DIR, "kuka_kr6r900_2.urdf")
    line = dict(start=(0.5, -0.1, 0.5), end=(0.5, 0.1, 0.5), dt=0.01)
    with pytest.warns(dynamics.MasslessWarning, match="no link that a joint moves has mass") as caught:
        s = trajectory.run(model, **line)
    assert s.ok and len(caught) == 1 and caught[0].filename == __file__
    assert set(s.assumed) == {"payload"}  # a third-party model's effort limits are its author's
    stdout, out, err = cli_trajectory(tmp_path, model, "--from=0.5,-0.1,0.5", "--to=0.5,0.1,0.5", "--dt=0.01")
    assert f"kuka-kdl trajectory: warning: {caught[0].message}\n" in err
    assert s.to_json(csv=str(out) + "/trajectory.csv") == stdout
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynamics.MasslessWarning)
        trajectory.run("kr6", **FAST)  # the shipped models: none
