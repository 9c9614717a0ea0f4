"""kuka_kdl.weld against `kuka-kdl weld`: the JSON byte for byte with the same options and robot file, the
numpy arrays against the JSON and the CSV the CLI writes, programs as paths and as text, bad input as
ProgramError / ValueError / TypeError, the GIL released."""
import csv
import json
import os

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import weld

from helpers_rest import SOURCE_DIR, cli, runs_without_gil, source_model

PAPER = os.path.join(SOURCE_DIR, "programs", "kr16ks_welding_paper.weld")


@pytest.fixture(scope="module")
def default_job():
    return weld.run()


def cli_weld(*args, robot=None, stdin=None):
    code, out, err = cli("weld", "--json", "--robot", robot or kuka_kdl.model_path("kr16ks"), *args, stdin=stdin)
    return code, out, err


def test_default_job_is_byte_identical_to_cli(default_job):
    code, out, _ = cli_weld()
    assert code == 0 and default_job.ok and default_job.outcome == "ok"
    assert default_job.to_json() == out
    assert default_job.model == kuka_kdl.model_path("kr16ks")
    # the CLI's built-in name (the source tree's file): the same but for the model path
    code, out2, _ = cli("weld", "--json")
    d2 = json.loads(out2)
    d = default_job.to_dict()
    assert d2.pop("model") == source_model("kr16ks") and d.pop("model") == kuka_kdl.model_path("kr16ks")
    assert d == d2


def test_fields_equal_the_json(default_job):
    j = json.loads(cli_weld()[1])
    job = default_job
    assert job.status == j["status"] and job.feasible_statuses == j["feasible_statuses"]
    assert job.message is None and j["message"] is None
    assert job.points == j["points"] and job.joints == j["joints"] and job.margins == j["margins"]
    assert job.violations == j["violations"] and job.notes == j["notes"]
    assert job.duration == j["duration_s"] and job.payload == j["payload_kg"]
    assert job.program == weld.PAPER_PROGRAM_LABEL == j["program"]
    assert len(job.samples) == j["samples"]
    n = len(j["points"])
    assert job.frames.shape == (n, 4, 4) and job.task_frames.shape == (n, 4, 4) and job.q.shape == (n, 6)
    for a in (job.frames, job.task_frames, job.q):
        assert a.dtype == np.float64
    for k, p in enumerate(j["points"]):
        assert job.frames[k].tolist() == p["target"]
        assert job.task_frames[k].ravel().tolist() == p["frame"]
        assert job.q[k].tolist() == p["q"]
    # the paper check and errata are there
    assert all("errata" in p and "max_abs_diff" in p for p in job.points)


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_samples_equal_the_cli_csv(default_job, tmp_path):
    out = tmp_path / "weld"
    cli("weld", "--robot", kuka_kdl.model_path("kr16ks"), "--out", out, "--no-plot")
    header, rows = read_csv(out / "weld_path.csv")
    s = default_job.samples
    m = len(rows)
    assert len(s) == m and s.t.shape == (m,) and s.segment.shape == (m,) and s.segment.dtype == np.int32
    for name in ("q", "qd", "qdd", "tau"):
        assert getattr(s, name).shape == (m, 6) and getattr(s, name).dtype == np.float64
    assert s.tcp.shape == (m, 4, 4)
    data = np.array([[float(r[i]) for i in range(len(header)) if header[i] != "motion"] for r in rows])
    numeric = [h for h in header if h != "motion"]
    c = {h: data[:, i] for i, h in enumerate(numeric)}

    def close(a, b):
        assert np.allclose(a, b, rtol=1e-8, atol=1e-12), np.max(np.abs(a - b))

    close(s.t, c["t"])
    assert s.segment.tolist() == c["segment"].astype(int).tolist()
    names = [j["name"] for j in default_job.joints]
    for name in ("q", "qd", "qdd", "tau"):
        close(getattr(s, name), np.stack([c[f"{name}_{n}"] for n in names], axis=1))
    close(s.tcp[:, :3, 3], np.stack([c["x"], c["y"], c["z"]], axis=1))
    assert np.allclose(s.tcp[:, 3], [0, 0, 0, 1])
    # the summary the CLI writes is the same JSON
    assert (out / "summary.json").read_text(encoding="utf-8") == default_job.to_json()


def test_options_equal_cli():
    opts = dict(placement=(800, -1700, -800, 40, 0, 0), tool=(460, 0, -100, 0, 20, 0), payload=5.5, status=2,
                dt=0.02, ptp_override=0.777)
    job = weld.run(**opts)
    code, out, _ = cli_weld("--placement=800,-1700,-800,40,0,0", "--tool=460,0,-100,0,20,0", "--payload=5.5",
                            "--status=2", "--dt=0.02", "--ptp-override=0.777")
    assert job.to_json() == out
    assert (code == 0) == job.ok
    assert job.to_dict()["placement"] == {"x": 800.0, "y": -1700.0, "z": -800.0, "a": 40.0, "b": 0.0, "c": 0.0}
    # the same frames as 4x4 matrices give the same job
    from kuka_kdl import _kuka_kdl as native
    if hasattr(native, "from_kuka_xyzabc"):
        job2 = weld.run(**dict(opts, placement=native.from_kuka_xyzabc(opts["placement"])))
        assert job2.to_json() == out


def test_kr6_and_model_object_equal_cli():
    model = kuka_kdl.load_model(source_model("kr6"))
    job = weld.run(robot=model)
    code, out, _ = cli_weld(robot=source_model("kr6"))
    assert job.to_json() == out
    assert job.outcome == json.loads(out)["outcome"]
    assert weld.run(robot=source_model("kr6")).to_json() == out


def test_infeasible_status_is_an_outcome_not_an_exception():
    job = weld.run(status=0)
    code, out, _ = cli_weld("--status=0")
    assert job.to_json() == out
    assert not job.ok and not job.solved and job.outcome == "no_solution" and code == 1
    assert job.message and not bool(job)
    assert "no_solution" in repr(job)


def test_program_path_and_text_equal_cli(tmp_path):
    text = weld.paper_program_text()
    assert text == open(PAPER, encoding="utf-8").read()
    code, out, _ = cli_weld(PAPER)
    assert weld.run(PAPER).to_json() == out
    import pathlib
    assert weld.run(pathlib.Path(PAPER)).to_json() == out
    # a shorter program, from a file and as text (the CLI on stdin names it "-")
    lines = text.split("\n")
    cut = next(i for i, l in enumerate(lines) if l.startswith("point 5 "))
    short = "\n".join(lines[:cut]) + "\n"
    f = tmp_path / "short.weld"
    f.write_text(short, encoding="utf-8")
    code, out, _ = cli_weld(str(f))
    job = weld.run(str(f))
    assert job.to_json() == out and len(job.frames) == 4
    code, out, _ = cli_weld("-", stdin=short)
    assert weld.run(short, source="-").to_json() == out
    assert weld.run(short).program == "<string>"


def test_bad_programs_raise_program_error(tmp_path):
    bad = "program: x\npoint 1 ptp start x=0 y=1 z=1.3\npoint 3 lin cartesian x=0.1\n"
    with pytest.raises(kuka_kdl.ProgramError) as e:
        weld.run(bad, source="bad.weld")
    assert e.value.source == "bad.weld" and e.value.line == 3
    assert isinstance(e.value, kuka_kdl.InputError) and isinstance(e.value, ValueError)
    f = tmp_path / "bad.weld"
    f.write_text(bad, encoding="utf-8")
    _, _, err = cli("weld", str(f))
    with pytest.raises(kuka_kdl.ProgramError) as e2:
        weld.run(str(f))
    assert str(e2.value) in err
    with pytest.raises(kuka_kdl.ProgramError) as e3:
        weld.run(str(tmp_path / "missing.weld"))
    assert e3.value.source == str(tmp_path / "missing.weld")


@pytest.mark.parametrize("kw,field,option", [
    (dict(dt=5.0), "dt", "--dt=5"), (dict(ptp_override=0.0), "ptp_override", "--ptp-override=0"),
    (dict(payload=-1.0), "payload", "--payload=-1"),
    # the CLI's parser refuses these before the library sees them
    (dict(dt=float("nan")), "dt", None), (dict(status=9), "status", None)])
def test_invalid_cell_is_a_value_error_with_the_library_message(kw, field, option):
    with pytest.raises(ValueError) as e:
        weld.run(**kw)
    msg = str(e.value)
    prefix = f"invalid cell: {field} "
    assert msg.startswith(prefix)
    if option:
        code, _, err = cli("weld", option)
        # the CLI's message is the library's with the option named instead of the field
        assert code == 2 and err.strip() == "kuka-kdl weld: " + option.split("=")[0] + " " + msg[len(prefix):]


def test_bad_arguments():
    with pytest.raises(ValueError, match="placement"):
        weld.run(placement=(1, 2, 3))
    with pytest.raises(ValueError, match="tool"):
        weld.run(tool=np.zeros((3, 4)))
    with pytest.raises(ValueError, match="placement"):
        weld.run(placement=(0, 0, float("nan"), 0, 0, 0))
    with pytest.raises(TypeError, match="placement"):
        weld.run(placement="0,0,0,0,0,0")
    skewed = np.eye(4)
    skewed[0, 1] = 0.1
    with pytest.raises(ValueError, match="not a rotation"):
        weld.run(placement=skewed)
    mirrored = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match="not a rotation"):
        weld.run(tool=mirrored)
    with pytest.raises(TypeError, match="payload"):
        weld.run(payload="4")
    with pytest.raises(TypeError, match="status"):
        weld.run(status=2.0)
    with pytest.raises(TypeError, match="program"):
        weld.run(program=42)
    with pytest.raises(TypeError, match="robot"):
        weld.run(robot=3)
    with pytest.raises(kuka_kdl.ModelError):
        weld.run(robot="/nonexistent/robot.urdf")


def test_repr_and_reuse(default_job):
    r = repr(default_job)
    assert r.startswith("WeldJob(outcome='ok'") and f"status={default_job.status}," in r
    d = default_job.to_dict()
    d["points"].clear()
    assert default_job.to_dict()["points"]  # a fresh copy each time


def test_run_releases_the_gil():
    dt = 0.002
    while True:
        inside, seconds, job = runs_without_gil(lambda: weld.run(dt=dt))
        if seconds >= 0.2 or dt <= 0.00025:
            break
        dt /= 2
    assert job.ok and seconds >= 0.2, (job, seconds)
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_example_weld_joint_plot(tmp_path, default_job):
    import subprocess
    import sys
    from helpers_rest import EXAMPLES_DIR
    script = os.path.join(EXAMPLES_DIR, "weld_joint_plot.py")
    env = dict(os.environ, KUKA_KDL_EXAMPLE_OUT=str(tmp_path), MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    p = subprocess.run([sys.executable, script], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    png = tmp_path / "weld_joints_python.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000
    assert f"ok, Status {default_job.status}, {len(default_job.frames)} points, {len(default_job.samples)} samples" \
        in p.stdout
    # an unsolvable job: exit 1, no plot
    bad = tmp_path / "far.weld"
    bad.write_text("program: far\npoint 1 ptp start x=0 y=9 z=9\n", encoding="utf-8")
    p = subprocess.run([sys.executable, script, "--program", str(bad), "--out", str(tmp_path / "far")],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 1 and "not solved" in p.stderr
    assert not (tmp_path / "far" / "weld_joints_python.png").exists()


def test_limits_exceeded_equals_cli():
    """A heavy torch: solved, but torques beyond the effort limits along the path."""
    job = weld.run(payload=50.0)
    code, out, _ = cli_weld("--payload=50")
    assert job.to_json() == out and code == 1
    assert job.outcome == "limits_exceeded" and job.solved and not job.ok
    assert job.violations == json.loads(out)["violations"] and len(job.violations) > 0
    names = [j["name"] for j in job.joints]
    effort = np.array([j["effort_limit"] for j in job.joints])
    over = np.max(np.abs(job.samples.tau), axis=0) > effort
    for k in np.flatnonzero(over):
        assert any(v.startswith(f"axis {names[k]} torque") for v in job.violations)


def test_stub_matches_the_module():
    from helpers_rest import stub_mismatches
    assert stub_mismatches(kuka_kdl.weld) == []
