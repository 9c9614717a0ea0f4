"""The plot scripts of tools/scripts (plot_reach.py, plot_weld.py, plot_trajectory.py) on folders the CLI
wrote, through their --describe mode (what each saved figure says: titles, texts, axis labels, legends,
colour bar labels): every colour bar of the reach map is labelled with its unit, and "assumed" appears on
a figure exactly when the folder's summary.json says a value it draws is assumed (its "assumed" object),
nowhere for a summary without the key (a folder written before it existed)."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from support import SOURCE_DIR, cli

SCRIPTS = os.path.join(SOURCE_DIR, "tools", "scripts")
UNIT = re.compile(r"\[[^\]]+\]$")  # a colour bar label ends with its unit in brackets

pytest.importorskip("matplotlib")


def describe(script, folder):
    """{file name: description} of what `script folder --describe` drew; the PNGs exist."""
    p = subprocess.run([sys.executable, os.path.join(SCRIPTS, script), str(folder), "--describe"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    figures = {d["file"]: d for d in map(json.loads, p.stdout.splitlines())}
    for name in figures:
        assert (folder / name).stat().st_size > 0, name
    return figures


def words(figure):
    """Every text of one described figure, as one string."""
    parts = [figure["title"], *figure["texts"], *figure["colorbars"]]
    for ax in figure["axes"]:
        parts += [ax["title"], ax["xlabel"], ax["ylabel"], ax.get("zlabel", ""), *ax["legend"]]
    return "\n".join(parts)


def rewrite_summary(folder, change):
    path = folder / "summary.json"
    summary = json.loads(path.read_text(encoding="utf-8"))
    change(summary)
    path.write_text(json.dumps(summary), encoding="utf-8")


@pytest.fixture(scope="module")
def weld_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("weld") / "w"
    cli("weld", "--out", out, "--no-plot", "--no-collisions", check=0)
    return out


def test_reach_slices_label_every_colour_bar_with_its_unit(tmp_path):
    out = tmp_path / "r"
    cli("reach", "kr16ks", "--resolution", "0.2", "--orientations", "8", "--no-plot", "--out", out, check=0)
    figures = describe("plot_reach.py", out)
    assert set(figures) == {"reach_xz.png", "reach_xy.png"}
    for name, f in figures.items():
        assert len(f["colorbars"]) == 2, name  # one per panel
        for label in f["colorbars"]:
            assert UNIT.search(label), (name, label)
        assert "fraction of the 32 orientations reached" in f["colorbars"][0]
        assert "m³" in f["colorbars"][1]  # the maximum it is divided by, with its unit
        assert "assumed" not in words(f).lower()  # the map takes no assumed value


def test_weld_marks_assumed_values_exactly_as_the_summary_says(weld_dir, tmp_path):
    keys = {"effort_limits": "effort limits of the shipped kr16ks model: test",
            "acceleration_limits": "acceleration limits: speed limit / 0.5 s ramp time",
            "payload": "payload: the default, 4 kg"}
    cases = {"none_key": None, "empty": {}, "effort": {"effort_limits": keys["effort_limits"]}, "all": keys}
    for case, assumed in cases.items():
        folder = tmp_path / case
        shutil.copytree(weld_dir, folder)

        def change(s, assumed=assumed):
            s.pop("assumed", None)
            if assumed is not None:
                s["assumed"] = assumed
        rewrite_summary(folder, change)
        figures = describe("plot_weld.py", folder)
        torques = figures["weld_torques.png"]
        legends = {e for ax in torques["axes"] for e in ax["legend"]}
        effort = bool(assumed) and "effort_limits" in assumed
        assert legends == {"effort limit (assumed)" if effort else "effort limit"}, case
        assert ("4.0 kg torch (assumed)" in torques["title"]) == bool(assumed and "payload" in assumed), case
        for name, f in figures.items():
            text = words(f).lower()
            if not assumed or name == "weld_tool_path.png":  # the tool path takes no assumed value
                assert "assumed" not in text, (case, name)
            elif case == "effort":  # the angles and speeds do not draw the effort limits
                assert ("assumed" in text) == (name == "weld_torques.png"), (case, name)
        if assumed == keys:
            for name in ("weld_joints.png", "weld_speeds.png", "weld_torques.png"):
                assert any(keys["acceleration_limits"] in t for t in figures[name]["texts"]), name
            assert any(keys["payload"] in t for t in torques["texts"])


def test_trajectory_marks_the_assumed_effort_limits_and_payload(tmp_path):
    runs = {"default": (), "own_payload": ("--payload", "5")}
    for case, extra in runs.items():
        out = tmp_path / case
        cli("trajectory", "kr6", "--dt", "0.02", "--out", out, *extra, check=0)
        summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
        figures = describe("plot_trajectory.py", out)
        tau = figures["tau.png"]
        assert ("effort_limits" in summary["assumed"]) and any("effort limit (assumed) [N·m]" in t for t in tau["texts"])
        payload = "payload 16 kg (assumed)" in tau["axes"][0]["title"]
        assert payload == ("payload" in summary["assumed"]) == (case == "default"), case
        for name in ("q.png", "qd.png", "qdd.png", "path_and_control.png"):
            assert "assumed" not in words(figures[name]).lower(), name
    # An older folder (no "assumed", no "effort_limit"): nothing marked, the plots still drawn.
    rewrite_summary(tmp_path / "default", lambda s: [s.pop("assumed"), s.pop("effort_limit")])
    for name, f in describe("plot_trajectory.py", tmp_path / "default").items():
        assert "assumed" not in words(f).lower(), name


def test_describe_is_only_an_option_after_the_folder(tmp_path):
    p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot_reach.py"), "--describe"], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 2 and "usage: plot_reach.py DIR [--describe]" in p.stderr


def test_an_arm_without_effort_limits_gets_no_limit_line_at_zero(tmp_path):
    # The ABB IRB 2400's URDF gives effort="0" (none): no dashed line at 0 N·m, the title says why; its joint
    # names as the URDF spells them.
    out = tmp_path / "abb"
    cell = os.path.join(SOURCE_DIR, "tests", "data", "third_party", "weld", "abb_irb2400.cell")
    cli("weld", "--cell", cell, "--dt", "0.05", "--out", out, "--no-plot", "--no-collisions", check=0)
    torques = describe("plot_weld.py", out)["weld_torques.png"]
    assert "no effort limits in the URDF" in torques["title"]
    assert all(not ax["legend"] for ax in torques["axes"]), torques["axes"]
    assert [ax["title"] for ax in torques["axes"]] == [f"joint_{i}" for i in range(1, 7)]
    speeds = describe("plot_weld.py", out)["weld_speeds.png"]
    assert all(ax["legend"] == ["speed limit"] for ax in speeds["axes"])  # its speed limits are given
