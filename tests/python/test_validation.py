"""kuka_kdl.validation against `kuka-kdl validate --json`: the shipped models, the broken-URDF corpus and
the third-party models give the same report (byte for byte), the path-or-text rule, strictness, the code
table, TypeError for a bad argument, no exception for a bad model, the GIL released."""
import glob
import json
import os
import pathlib

import pytest

import kuka_kdl
from kuka_kdl import validation

from conftest import interrupt_delay, non_utf8_model, traced_growth
from support import BROKEN_DIR, THIRD_PARTY_DIR, cli, runs_without_gil, source_model

STATES = 100


def cli_report(path, *extra):
    code, out, err = cli("validate", path, "--json", *extra)
    return code, out, err


@pytest.mark.parametrize("model", ["kr16ks", "kr6"])
def test_shipped_models_equal_cli(model):
    path = source_model(model)
    r = validation.validate(path, states=STATES)
    code, out, _ = cli_report(path, f"--states={STATES}")
    assert code == 0 and r.valid
    assert r.to_json() + "\n" == out
    assert r.to_dict() == json.loads(out)
    assert r.source == path and r.robot_name and r.loaded and not r.io_error
    d = json.loads(out)
    assert [f.to_dict() for f in r.findings] == d["findings"]
    assert set(r.metrics) == set(d["metrics"])
    for k, v in r.metrics.items():
        assert isinstance(v, float) and (v == d["metrics"][k] or d["metrics"][k] is None)
    assert r.counts == d["counts"]


def test_default_states_equal_cli():
    """One run with the validator's defaults (10000 states, the fixed seed)."""
    path = source_model("kr16ks")
    r = validation.validate(path)
    _, out, _ = cli_report(path)
    assert r.to_json() + "\n" == out


BROKEN = sorted(glob.glob(os.path.join(BROKEN_DIR, "*.urdf")))


@pytest.mark.parametrize("path", BROKEN, ids=os.path.basename)
def test_broken_urdfs_equal_cli(path):
    r = validation.validate(path, states=20)
    code, out, err = cli_report(path, "--states=20")
    assert not r.valid or code == 0
    if code == 2:  # the CLI's reader refused the file: no JSON; the library says so in the report
        assert r.io_error or not r.loaded, err
        return
    assert r.to_json() + "\n" == out
    assert r.valid == (code == 0)
    d = json.loads(out)
    assert d["valid"] == r.valid and d["loaded"] == r.loaded
    assert [f.to_dict() for f in r.findings] == d["findings"]


def manifest():
    rows = []
    with open(os.path.join(BROKEN_DIR, "manifest.csv"), encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append(line.split())
    return rows


def test_broken_manifest_codes_found():
    rows = [r for r in manifest() if len(r) >= 3 and r[0].endswith(".urdf") and r[1] in ("0", "1")]
    assert len(rows) >= 20
    for name, exit_code, code, *_ in rows:
        path = os.path.join(BROKEN_DIR, name)
        if not os.path.exists(path):
            continue
        r = validation.validate(path, states=10 if code.startswith("fidelity.") else 0)  # (FK states: fidelity)
        assert r.has(code), (name, code, r)
        assert r.valid == (exit_code == "0"), name


THIRD_PARTY = sorted(glob.glob(os.path.join(THIRD_PARTY_DIR, "*.urdf")))


@pytest.mark.parametrize("path", THIRD_PARTY, ids=os.path.basename)
def test_third_party_equal_cli(path):
    r = validation.validate(path, states=20)
    code, out, _ = cli_report(path, "--states=20")
    assert r.to_json() + "\n" == out
    assert r.valid == (code == 0)


def test_strict_and_chain_options_equal_cli():
    # a model with warnings: strict makes it invalid
    for path in BROKEN + THIRD_PARTY:
        r = validation.validate(path, states=0, strict=True)
        if r.loaded and r.counts["error"] == 0 and r.counts["warning"] > 0:
            break
    else:
        pytest.fail("no model with warnings only in the corpus")
    assert not r.valid and validation.validate(path, states=0).valid
    code, out, _ = cli_report(path, "--states=0", "--strict")
    assert code == 1 and r.to_json() + "\n" == out and json.loads(out)["strict"] is True
    # --tip '' (no chain checks) and explicit base/tip
    path = source_model("kr6")
    r = validation.validate(path, tip="", states=10)
    assert r.to_json() + "\n" == cli_report(path, "--states=10", "--tip", "")[1]
    assert r.to_dict() == validation.validate(path, chain_checks=False, states=10).to_dict()
    r = validation.validate(path, base="base_link", tip="flange", states=10)
    assert r.to_json() + "\n" == cli_report(path, "--states=10", "--base=base_link", "--tip=flange")[1]


def test_path_or_text_rule(tmp_path):
    path = source_model("kr6")
    text = pathlib.Path(path).read_text(encoding="utf-8")
    by_path = validation.validate(pathlib.Path(path), states=10)
    assert by_path.source == path
    by_text = validation.validate(" \t " + text, states=10)
    assert by_text.source == "<string>"
    named = validation.validate(text, states=10, source="kr6 text")
    assert named.source == "kr6 text"
    assert validation.validate(text.encode(), states=10).source == "<string>"
    for r in (by_text, named):
        assert [f.to_dict() for f in r.findings] == [f.to_dict() for f in by_path.findings]
        assert r.metrics.keys() == by_path.metrics.keys()
    assert validation.validate_string(text, "x", states=10).to_dict()["source"] == "x"
    # the CLI on stdin names it "-"
    code, out, _ = cli("validate", "-", "--json", "--states=10", stdin=text)
    assert validation.validate(text, source="-", states=10).to_json() + "\n" == out


def test_bad_model_is_a_report_not_an_exception(tmp_path):
    missing = tmp_path / "missing.urdf"
    r = validation.validate(missing, states=0)
    assert r.io_error and not r.valid and not r.loaded and r.has("load.io")
    assert r.source == str(missing)
    r = validation.validate("<robot name='x'><link name='a'/><joint", states=0)
    assert not r.valid and r.counts["error"] >= 1 and r.findings[0].line >= 1
    r = validation.validate("<notrobot/>", states=0)
    assert not r.valid
    assert not validation.validate(str(tmp_path), states=0).valid  # a directory


def test_type_errors():
    for bad in (None, 42, 1.5, ["a.urdf"], object()):
        with pytest.raises(TypeError, match="validate"):
            validation.validate(bad)
    with pytest.raises(TypeError, match="base"):
        validation.validate(source_model("kr6"), base=1)
    with pytest.raises(TypeError, match="states"):
        validation.validate(source_model("kr6"), states=1.5)
    with pytest.raises(ValueError, match="states"):
        validation.validate(source_model("kr6"), states=-1)
    with pytest.raises(TypeError):
        validation.validate_string(None)


def test_findings_and_codes():
    table = validation.codes()
    assert len(table) > 20 and all(len(t) == 3 for t in table)
    severities = {code: sev for code, sev, _ in table}
    assert set(severities.values()) <= {"info", "warning", "error"}
    seen = 0
    for path in BROKEN[:15]:
        r = validation.validate(path, states=0)
        for f in r.findings:
            assert f.code in severities and f.severity == severities[f.code], f
            assert isinstance(f.line, int) and f.line >= 0
            assert f.code in repr(f)
            seen += 1
        assert r.counts["error"] == len(r.by_severity("error"))
        assert repr(r).startswith("Report(source=")
    assert seen > 10


def test_validation_releases_the_gil():
    path = source_model("kr16ks")
    states = 3000
    while True:
        inside, seconds, r = runs_without_gil(lambda: validation.validate(path, states=states))
        if seconds >= 0.2 or states >= 100_000:
            break
        states *= 2
    assert r.valid and seconds >= 0.2
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_package_level_validate_if_exported():
    if not hasattr(kuka_kdl, "validate"):
        pytest.skip("kuka_kdl.validate is not re-exported by __init__.py yet")
    assert kuka_kdl.validate is validation.validate


def test_example_validate_directory(tmp_path):
    import subprocess
    import sys
    from support import EXAMPLES_DIR
    script = os.path.join(EXAMPLES_DIR, "validate_directory.py")
    env = dict(os.environ, KUKA_KDL_EXAMPLE_OUT=str(tmp_path))
    p = subprocess.run([sys.executable, script, BROKEN_DIR, "--states", "0"], capture_output=True, text=True,
                       env=env, timeout=300)
    assert p.returncode == 1, p.stderr  # the corpus has invalid models
    written = json.loads((tmp_path / "validation.json").read_text(encoding="utf-8"))
    assert sorted(written) == [os.path.basename(b) for b in BROKEN]
    lines = p.stdout.splitlines()
    for name in written:
        r = validation.validate(os.path.join(BROKEN_DIR, name), states=0)
        assert written[name] == r.to_dict()
        line = next(l for l in lines if l.startswith(name + " "))
        assert ("INVALID" in line) == (not r.valid)
    bad = sum(not validation.validate(b, states=0).valid for b in BROKEN)
    assert lines[-1].startswith(f"{len(BROKEN)} models, {len(BROKEN) - bad} valid, {bad} invalid")
    # the shipped models are all valid: exit 0, here with --out
    out = tmp_path / "urdf"
    p = subprocess.run([sys.executable, script, os.path.dirname(source_model("kr6")), "--states", "20", "--out",
                        str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    assert set(json.loads((out / "validation.json").read_text())) >= {"kr16ks.urdf", "kr6.urdf"}


def test_no_leak_over_many_calls():
    import sys
    text = pathlib.Path(BROKEN_DIR, "lower_above_upper.urdf").read_text(encoding="utf-8")
    refs = sys.getrefcount(text)
    for _ in range(200):
        validation.validate(text, states=0).to_dict()

    def calls(k):
        for _ in range(k):
            r = validation.validate(text, states=0)
            r.to_dict(), r.findings, r.metrics

    grown = traced_growth(calls, 2000)
    assert grown < 100_000, f"{grown} bytes more after 2000 validations"
    assert sys.getrefcount(text) == refs


def test_stub_matches_the_module():
    from support import stub_mismatches
    assert stub_mismatches(kuka_kdl.validation) == []


def test_ctrl_c_stops_a_long_validation():
    """validation::Options::progress bound: SIGINT 1 s into a validation of 10**6 states (~40 s of work)
    reaches Python as KeyboardInterrupt within 0.5 s."""
    delay = interrupt_delay("kuka_kdl.validate(kuka_kdl.model_path('kr16ks'), states=10 ** 6)")
    assert delay < 0.5, f"KeyboardInterrupt {delay:.2f} s after the signal"


def test_int_options_name_their_range():
    path = kuka_kdl.model_path("kr16ks")
    with pytest.raises(ValueError, match=r"validate: states: must be in 0\.\.2147483647, got 1099511627776"):
        kuka_kdl.validate(path, states=2 ** 40)
    with pytest.raises(ValueError, match=r"validate: seed: must be in 0\.\.18446744073709551615, got -1"):
        kuka_kdl.validate(path, seed=-1)
    with pytest.raises(ValueError, match=r"Report.to_json: indent: must be in -1\.\.64"):
        kuka_kdl.validate(path, states=0).to_json(indent=2 ** 31)


def test_non_utf8_names_in_the_report(tmp_path):
    r = kuka_kdl.validate(non_utf8_model(tmp_path), states=10)
    assert r.robot_name == "kr16ks-\ufffdt\ufffd"
    assert json.loads(r.to_json())["robot"] == r.robot_name
    assert all(isinstance(f.element, str) and isinstance(f.message, str) for f in r.findings)
