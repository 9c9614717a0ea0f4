"""The examples of examples/python run as a user runs them (a subprocess, the package on PYTHONPATH), and
print and write what they say."""
import csv
import os
import pathlib
import re
import subprocess
import sys


from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run(name, *args):
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                          timeout=600, env=dict(os.environ, MPLBACKEND="Agg"))
    assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{proc.stderr}"
    return proc.stdout


def png_ok(path):
    data = pathlib.Path(path).read_bytes()
    return data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_every_example_is_tested():
    # validate_directory.py and weld_joint_plot.py are run and checked by test_validation.py and test_weld.py
    tested = {"fk_ik_round_trip.py", "reach_slice.py", "validate_directory.py", "weld_joint_plot.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested
    for name in tested - {"fk_ik_round_trip.py", "reach_slice.py"}:
        assert any(name in p.read_text() for p in (SOURCE_DIR / "tests" / "python").glob("test_*.py")), name


def test_fk_ik_round_trip():
    out = run("fk_ik_round_trip.py", "--samples", "2000")
    assert "2000 targets: 2000 solved" in out
    matched = int(re.search(r"(\d+) of 2000 targets have one branch", out).group(1))
    worst = float(re.search(r"over them: ([0-9.e+-]+) rad", out).group(1))
    pick = re.search(r"Status/Turn pick of the first target: code (-?\d+), max \|q - q_ik\| = ([0-9.e+-]+) rad", out)
    nearest = re.search(r"round trip: (\d+) solved, max \|q - q_ik\| = ([0-9.e+-]+) rad", out)
    assert matched > 1900 and worst < 1e-9
    assert int(pick.group(1)) >= 0 and float(pick.group(2)) < 1e-9
    assert int(nearest.group(1)) == 2000 and float(nearest.group(2)) < 1e-9


def test_reach_slice(tmp_path):
    out = run("reach_slice.py", "--out", tmp_path, "--step", "0.05")
    share = float(re.search(r"([0-9.]+) % reachable", out).group(1))
    assert 20 < share < 60
    assert png_ok(tmp_path / "reach_slice.png")
    with open(tmp_path / "reach_slice.csv") as f:
        rows = list(csv.DictReader(f))
    reachable = [r for r in rows if int(r["branches_in_limits"]) > 0]
    assert abs(len(reachable) / len(rows) * 100 - share) < 0.11
    # nothing beyond the arm's reach: a2-to-wrist stretched plus the shoulder offset
    assert max(float(r["x_m"]) ** 2 + (float(r["z_m"]) - 0.675) ** 2 for r in reachable) < (0.26 + 0.68 + 0.671 + 0.16) ** 2
