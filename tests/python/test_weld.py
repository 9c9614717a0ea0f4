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

from conftest import interrupt_delay, non_utf8_model, traced_growth
from support import SOURCE_DIR, cli, runs_without_gil, source_model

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
    assert job.violations == j["violations"] and job.notes == j["notes"] and job.collisions == j["collisions"]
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


def test_fields_come_from_the_result_in_the_json_order(default_job):
    # Bound from task::WeldResult, not parsed from the JSON: the same values, keys in the same order.
    j = default_job.to_dict()
    assert [list(p) for p in default_job.points] == [list(p) for p in j["points"]]
    assert [list(u) for u in default_job.joints] == [list(u) for u in j["joints"]]
    assert list(default_job.margins) == list(j["margins"])
    unsolved = weld.run(status=0)
    assert unsolved.message == unsolved.to_dict()["message"] and unsolved.message
    assert unsolved.points == unsolved.to_dict()["points"] and unsolved.joints == unsolved.to_dict()["joints"]


def test_summary_and_csv_are_the_cli_files(tmp_path, default_job):
    out = tmp_path / "w"
    code, stdout, err = cli("weld", "--robot", kuka_kdl.model_path("kr16ks"), "--out", out, "--no-plot")
    assert code == 0, err
    assert default_job.summary_text() == (out / "summary.txt").read_text(encoding="utf-8")
    assert default_job.to_csv() == (out / "weld_path.csv").read_text(encoding="utf-8")
    assert stdout.startswith(default_job.summary_text())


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
    text = ("motion", "collision_a", "collision_b")  # the columns that are not numbers
    data = np.array([[float(r[i]) for i in range(len(header)) if header[i] not in text] for r in rows])
    numeric = [h for h in header if h not in text]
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
    from support import EXAMPLES_DIR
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
    from support import stub_mismatches
    assert stub_mismatches(kuka_kdl.weld) == []


# ------------------------------------------------------------------ the KRL export (WeldJob.krl, write_krl)

def cli_krl(tmp_path, *args, name=None, robot=None):
    """The NAME.src and NAME.dat that `kuka-kdl weld --out DIR` writes, as text (None if not written)."""
    out = tmp_path / "krl"
    extra = [f"--krl-name={name}"] if name else []
    code, _, err = cli("weld", "--robot", robot or kuka_kdl.model_path("kr16ks"), "--out", out, "--no-plot",
                       *extra, *args)
    stem = name or weld.DEFAULT_KRL_NAME
    files = [out / (stem + ext) for ext in (".src", ".dat")]
    if not all(f.exists() for f in files):
        return code, None
    return code, tuple(f.read_bytes().decode("utf-8") for f in files)


def test_krl_is_byte_identical_to_the_cli_files(tmp_path, default_job):
    code, files = cli_krl(tmp_path)
    assert code == 0 and files is not None
    assert default_job.krl() == files
    assert default_job.krl(weld.DEFAULT_KRL_NAME) == files and weld.DEFAULT_KRL_NAME == "weld_paper"
    code, named = cli_krl(tmp_path, name="Cell_7")
    assert default_job.krl("Cell_7") == named and named != files
    assert "DEF CELL_7()" in named[0] and "DEFDAT CELL_7" in named[1]


def test_krl_points_are_the_jobs(default_job):
    src, dat = default_job.krl()
    decl = {}
    for line in dat.splitlines():
        if line.startswith("DECL E6"):
            name, body = line.split(" ", 2)[2].split("=", 1)
            decl[name] = {k: float(v) for k, v in (kv.split(" ") for kv in body.strip("{}").split(","))}
    for k, p in enumerate(default_job.points, start=1):
        axis = decl[f"XA{k}"]
        assert np.allclose([axis[f"A{i}"] for i in range(1, 7)], np.degrees(default_job.q[k - 1]), atol=1e-5)
        pos = decl[f"XP{k}"]
        assert int(pos["S"]) == p["status"] == default_job.status and int(pos["T"]) == p["turn"]
        assert f"XP{k}" in src


def test_krl_of_other_jobs_equals_cli(tmp_path):
    opts = ("--placement=800,-1700,-800,40,0,0", "--tool=460,0,-100,0,20,0", "--status=2", "--dt=0.02")
    job = weld.run(placement=(800, -1700, -800, 40, 0, 0), tool=(460, 0, -100, 0, 20, 0), status=2, dt=0.02)
    code, files = cli_krl(tmp_path, *opts, name="other")
    if job.solved:
        assert job.krl("other") == files
    else:
        assert files is None
    # solved with limits exceeded: the CLI writes the module too
    heavy = weld.run(payload=50.0)
    code, files = cli_krl(tmp_path, "--payload=50", name="heavy")
    assert heavy.outcome == "limits_exceeded" and code == 1 and heavy.krl("heavy") == files
    kr6 = weld.run(robot=source_model("kr6"))
    code, files = cli_krl(tmp_path, name="kr6_job", robot=source_model("kr6"))
    assert (kr6.krl("kr6_job") == files) if kr6.solved else files is None


def test_write_krl(tmp_path, default_job):
    paths = default_job.write_krl(tmp_path, "w1")
    assert paths == (str(tmp_path / "w1.src"), str(tmp_path / "w1.dat"))
    assert tuple(open(p, "rb").read().decode("utf-8") for p in paths) == default_job.krl("w1")


def test_krl_of_an_unsolved_job_and_bad_names(tmp_path, default_job):
    job = weld.run(status=0)
    with pytest.raises(ValueError, match="not solved"):
        job.krl()
    code, files = cli_krl(tmp_path, "--status=0")
    assert code == 1 and files is None
    for bad in ("1abc", "a-b", "x" * 25, "", "weld paper"):
        with pytest.raises(ValueError, match="name") as e:
            default_job.krl(bad)
        code, _, err = cli("weld", f"--krl-name={bad}")
        assert code == 2 and "--krl-name" in err
        # one check and one text (task::krlNameProblem) after what names the argument
        problem = f"'{bad}': use letters, digits and '_', start with a letter, at most 24 characters"
        assert str(e.value) == "WeldJob.krl: name: " + problem
        assert bad == "" or "--krl-name " + problem in err  # (CLI11 itself refuses an empty value)
    assert default_job.krl("x" * 24)
    with pytest.raises(TypeError, match="name"):
        default_job.krl(3)


# ------------------------------------------------------------------ the placement search

# A part of the default grid around its best placement: the search's choice there is the full grid's.
SMALL = dict(x=(700, 800), y=(-1800, -1700), z=(-900, -800), a=(30, 60))


def _loop_search(**grid):
    """The sequential definition: weld.run at every placement of the grid in the order A, X, Y, Z (B = C = 0),
    accepted when ok within the reach and wrist limits; the first of the largest min(limit margin, |A5|)."""
    g = dict(weld.DEFAULT_GRID, **grid)
    best, accepted, evaluated = None, 0, 0
    for a in np.arange(g["a"][0], g["a"][1] + 1e-9, g["a_step"]):
        for x in np.arange(g["x"][0], g["x"][1] + 1e-9, g["step"]):
            for y in np.arange(g["y"][0], g["y"][1] + 1e-9, g["step"]):
                for z in np.arange(g["z"][0], g["z"][1] + 1e-9, g["step"]):
                    evaluated += 1
                    job = weld.run(placement=(x, y, z, a, 0, 0), dt=g["dt"])
                    m = job.margins
                    if not (job.ok and m["max_reach_ratio"] <= g["max_reach_ratio"]
                            and m["min_wrist_axis_distance_m"] >= g["min_wrist_axis_distance"]):
                        continue
                    accepted += 1
                    score = min(m["min_limit_margin_deg"], m["min_abs_a5_deg"])
                    if best is None or score > best[0]:
                        best = (score, (x, y, z, a), job)
    return best, accepted, evaluated


@pytest.fixture(scope="module")
def small_search():
    return weld.search_placement(**SMALL)


def test_search_equals_the_sequential_loop(small_search):
    s = small_search
    (score, xyza, job), accepted, evaluated = _loop_search(**SMALL)
    assert s.found and bool(s) and s.outcome == "ok" and s.message is None
    assert (s.evaluated, s.accepted) == (evaluated, accepted) == (81, accepted)
    assert np.allclose(s.placement, (*xyza, 0, 0), atol=1e-9)
    assert s.score == score
    assert s.job.to_json() == job.to_json()
    assert s.placement_frame.shape == (4, 4)
    assert np.allclose(s.placement_frame, kuka_kdl.from_kuka_xyzabc(s.placement), atol=1e-12)
    assert "PlacementSearch(placement=(" in repr(s)


def test_search_job_equals_cli_at_the_placement(tmp_path, small_search):
    s = small_search
    p = ",".join(f"{v:.12g}" for v in s.placement)
    code, out, _ = cli_weld(f"--placement={p}", "--dt=0.05")
    assert code == 0 and s.job.to_json() == out
    code, files = cli_krl(tmp_path, f"--placement={p}", "--dt=0.05")
    assert s.job.krl() == files
    # the score is the CLI's margins
    m = s.job.margins
    assert s.score == min(m["min_limit_margin_deg"], m["min_abs_a5_deg"])


def test_search_does_not_depend_on_threads(small_search):
    one = weld.search_placement(threads=1, **SMALL)
    two = weld.search_placement(threads=2, **SMALL)
    for r in (one, two):
        assert (r.placement, r.score, r.evaluated, r.accepted) == \
            (small_search.placement, small_search.score, small_search.evaluated, small_search.accepted)
        assert r.job.to_json() == small_search.job.to_json()


def test_search_without_an_accepted_placement():
    s = weld.search_placement(x=(4000, 4000), y=(4000, 4100), z=(0, 0), a=(0, 0))
    assert not s.found and not bool(s) and s.outcome == "no_solution" and s.message
    assert s.job is None and s.placement is None and s.score is None
    assert s.evaluated == 3 and s.accepted == 0 and "found=False" in repr(s)
    # the acceptance limits count: none accepted with a reach ratio of 10 %
    assert not weld.search_placement(max_reach_ratio=0.1, **SMALL).found


@pytest.mark.parametrize("kw,exc,word", [
    (dict(step=0.0), ValueError, "grid.step"),
    (dict(a_step=float("nan")), ValueError, "grid.a_step"),
    (dict(step=0.001), ValueError, str(weld.MAX_PLACEMENTS)),
    (dict(x=(0, float("inf"))), ValueError, "grid"),
    (dict(x=(700,)), TypeError, "x"),
    (dict(x="700,800"), TypeError, "x"),
    (dict(step="50"), TypeError, "search_placement: step"),
    (dict(dt=5.0), ValueError, "dt"),
    (dict(threads=-1), ValueError, "threads"),
    (dict(threads=1000), ValueError, "threads"),
    (dict(threads=1.0), TypeError, "threads"),
    (dict(progress=5), TypeError, "progress"),
    (dict(status=9), ValueError, "status"),
    (dict(program=42), TypeError, "program"),
    (dict(robot=3), TypeError, "robot"),
])
def test_search_bad_arguments(kw, exc, word):
    with pytest.raises(exc, match=word):
        weld.search_placement(**dict(SMALL, **kw))


def test_search_progress_and_cancel():
    seen = []
    s = weld.search_placement(progress=lambda d, t: seen.append((d, t)), **SMALL)
    assert seen and seen[-1] == (s.evaluated, s.evaluated)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        weld.search_placement(progress=stop, **SMALL)


def test_search_releases_the_gil():
    grid = dict(SMALL)
    span = 100
    while True:
        inside, seconds, s = runs_without_gil(lambda: weld.search_placement(threads=1, **grid))
        if seconds >= 0.2 or span >= 6400:
            break
        span *= 2
        grid.update(x=(700, 700 + span), y=(-1750 - span, -1750))
    assert s.found and seconds >= 0.2, (s, seconds)
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_krl_and_search_keep_no_memory(default_job):
    def calls(k):
        for _ in range(k):
            default_job.krl("leak_check")
            weld.search_placement(x=(750, 750), y=(-1750, -1750), z=(-850, -850), a=(45, 45), threads=1)

    calls(5)
    grown = traced_growth(calls, 100)
    assert grown < 100_000, f"{grown} bytes more after 100 calls"


def test_ctrl_c_stops_a_long_job():
    """runWeldJob's progress bound: SIGINT 1 s into a job of ~1.6e6 samples (~10 s of work) reaches
    Python as KeyboardInterrupt within 0.5 s."""
    delay = interrupt_delay("weld.run(dt=0.00004, max_samples=2 * 10 ** 6)")
    assert delay < 0.5, f"KeyboardInterrupt {delay:.2f} s after the signal"


def test_max_samples_caps_the_job():
    assert weld.run.__kwdefaults__["max_samples"] == weld.DEFAULT_MAX_SAMPLES > 0  # the library's
    j = weld.run(dt=0.01, max_samples=50)
    assert not j.ok and not j.solved and "samples" in j.message  # (with the estimate)
    assert weld.run(dt=0.01, max_samples=10 ** 7).ok
    with pytest.raises(ValueError, match=r"weld.run: max_samples: must be in 1\.\."):
        weld.run(max_samples=-1)


def test_a_nul_byte_path_is_a_program_error_with_a_message():
    """b'\\x00' (os.fsencode keeps it) was opened as "" and the message, which starts with the name, ended
    at the NUL of what(): an empty ProgramError. The name is refused (the system would open it up to the
    NUL) and shown as \\0."""
    for program in (b"\x00", os.fsencode(PAPER) + b"\x00.txt"):
        with pytest.raises(kuka_kdl.ProgramError, match="its name holds a NUL byte") as e:
            weld.run(program)
        assert str(e.value).startswith(os.fsdecode(program).replace("\x00", "\\0") + ": cannot open")
        assert e.value.source == os.fsdecode(program) and e.value.line == 0


def test_non_utf8_names_in_the_job_and_its_krl(tmp_path):
    """A program file whose name line is Latin-1 and a model with Latin-1 names: the KRL (which carries the
    program's name) raised UnicodeDecodeError; the names come out with U+FFFD, and the KRL (a text
    report) writes the bytes as \\xHH."""
    program = tmp_path / "latin1.weld"
    text = open(PAPER, "rb").read()
    program.write_bytes(text.replace(b"program: KR-16KS welding paper", b"program: Schwei\xdfnaht \xe9t\xe9", 1))
    j = weld.run(program, robot=str(non_utf8_model(tmp_path)))
    assert j.solved and j.to_dict()["robot"] == "kr16ks-\ufffdt\ufffd"
    assert j.program_name.startswith("Schwei\ufffdnaht \ufffdt\ufffd")
    src, dat = j.krl()
    assert "Schwei\\xDFnaht \\xE9t\\xE9" in src and isinstance(dat, str)


def test_the_path_is_checked_for_collisions_as_the_cli_does():
    job = weld.run()
    c = job.collisions
    assert c["checked"] and c["first_collision"] is None and c["min_clearance"]["distance_m"] > 0.01
    assert c["objects"] == ["floor", "table", "fixture"] and c["tool_shapes"] == ["torch_body", "torch_neck"]
    assert weld.run(collisions=False).collisions == {"checked": False}
    # a block around point 3: the torch runs into it on the seam P2 -> P3 (move 3), exit 1 like the CLI's
    text = weld.paper_program_text().replace(
        "object: fixture", "object: block box 0.1 0.1 0.1 frame=workpiece x=-0.109 y=0.87 z=0.8\nobject: fixture", 1)
    blocked = weld.run(text, source="block.weld")
    first = blocked.collisions["first_collision"]
    assert blocked.outcome == "limits_exceeded" and first["group_a"] == "block" and first["segment"] == 2
    assert blocked.violations[-1].startswith("collision: block - torch_")
    with pytest.raises(TypeError, match="package_paths"):
        weld.run(package_paths="/tmp")


# -------------------------------------------------------------------------------- your own arm (issue 27)

CELLS = os.path.join(SOURCE_DIR, "tests", "data", "third_party", "weld")


@pytest.mark.parametrize("cell", ["abb_irb2400.cell", "staubli_tx2_90xl.cell"])
def test_a_cell_file_names_the_robot_and_matches_the_cli(cell):
    path = os.path.join(CELLS, cell)
    job = weld.run(cell=path, dt=0.05)
    assert job.ok and not job.violations, job.message
    code, out, err = cli("weld", "--json", "--cell", path, "--dt", "0.05")
    assert code == 0, err
    assert job.to_json() == out
    with pytest.raises(ValueError, match="KRL is written for KUKA arms only .*joint 'joint_1' turns about"):
        job.krl()
    csv_text, json_text = job.joint_program()
    rows = list(csv.reader(csv_text.splitlines()))
    assert rows[0][:4] == ["stop", "point", "motion", "speed"] and len(rows) == 1 + 13
    stops = json.loads(json_text)["stops"]
    assert [s["point"] for s in stops] == [0] + list(range(1, 12)) + [0]
    for s, q in zip(stops[1:-1], job.q):
        np.testing.assert_allclose(np.radians(s["q"]), q, atol=1e-12)


def test_base_tip_and_home_override_the_cell():
    fanuc = os.path.join(SOURCE_DIR, "tests", "data", "third_party", "fanuc_m10ia.urdf")
    job = weld.run(robot=fanuc, tip="flange", home=[0, 0, 0, 0, -np.pi / 2, 0], collisions=False, dt=0.05)
    assert job.to_dict()["home_deg"] == pytest.approx([0, 0, 0, 0, -90, 0])
    assert job.to_dict()["tip"] == "flange"
    with pytest.raises(ValueError, match=r"HOME puts joint 'joint_2' at -100\.0 deg, 10 deg below its range"):
        weld.run(robot=fanuc, home=np.radians([0, -100, 0, 0, 0, 0]), collisions=False)
    with pytest.raises(ValueError, match=r"home: expected 6 joint values \(rad\)"):
        weld.run(robot=fanuc, home=[0, 0, 0], collisions=False)
    with pytest.raises(kuka_kdl.ModelError, match="nosuch"):
        weld.run(robot=fanuc, tip="nosuch", collisions=False)
    with pytest.raises(TypeError, match="tip: expected a link name"):
        weld.run(robot=fanuc, tip=3)


def test_search_placement_reports_the_nearest_rejection():
    s = weld.search_placement(x=(4000.0, 4100.0), step=100.0, y=(-1750.0, -1750.0), z=(-850.0, -850.0),
                              a=(45.0, 45.0), threads=1)
    assert not s.found and s.rejected["out of reach"] == 2
    assert s.best_rejected["reason"] == "out of reach"
    assert s.best_rejected["placement"][:3] == pytest.approx((4000.0, -1750.0, -850.0))
    assert "point 1 (line" in s.best_rejected["detail"]
    assert weld.search_placement(x=(750.0, 750.0), y=(-1750.0, -1750.0), z=(-850.0, -850.0), a=(45.0, 45.0),
                                 threads=1, collisions=False).best_rejected is None
