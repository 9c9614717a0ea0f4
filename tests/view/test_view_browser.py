"""kuka-kdl view in a real browser: every generated page loaded by headless Chromium (chromedriver,
W3C WebDriver), its state read from window.kukaView and compared with the C++ side (kuka-kdl fk, ik,
validate, the weld job's files). docs/view.md describes the interface.

Environment: KUKA_KDL_CLI (the kuka-kdl binary), KUKA_KDL_SOURCE_DIR (the source tree); optional
KUKA_KDL_SCREENSHOT_DIR (the screenshots are also written there, for docs/images). Skips (never
fails) only when Chromium or chromedriver cannot start."""

import csv
import json
import math
import os
import random
import re
import struct
import subprocess
import xml.etree.ElementTree as ET

import pytest

import webdriver

CLI = os.environ.get("KUKA_KDL_CLI", "build/kuka-kdl")
SRC = os.environ.get("KUKA_KDL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHOTS = os.environ.get("KUKA_KDL_SCREENSHOT_DIR")
DEFECTS = os.path.join(SRC, "tests", "data", "kr16ks_view_defects.urdf")


def run(*args, ok=(0,)):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    assert p.returncode in ok, "%s -> %d\n%s%s" % (" ".join(args), p.returncode, p.stdout, p.stderr)
    return p


@pytest.fixture(scope="module")
def browser():
    try:
        b = webdriver.Browser(1200, 760)
    except webdriver.DriverUnavailable as e:
        pytest.skip("headless Chromium cannot run here: %s" % e)
    yield b
    b.close()


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    d = tmp_path_factory.mktemp("view")
    p = {}
    p["kr16ks"] = str(d / "kr16ks.html")
    run("view", "kr16ks", "--out", p["kr16ks"])
    p["kr6"] = str(d / "kr6.html")
    run("view", "kr6", "--out", p["kr6"])
    weld = d / "weld"
    run("weld", "--out", str(weld), "--no-plot")
    p["weld_dir"] = str(weld)
    p["weld"] = str(weld / "weld_cell.html")
    p["defects"] = str(d / "defects.html")
    run("view", DEFECTS, "--validate", "--states", "200", "--joints", "20,-70,100,0,40,0", "--deg",
        "--out", p["defects"], ok=(1,))
    traj = d / "traj"
    run("trajectory", "kr6", "--out", str(traj))
    p["traj_dir"] = str(traj)
    p["traj"] = str(d / "traj.html")
    run("view", "kr6", "--trajectory", str(traj), "--out", p["traj"])
    p["mesh"] = mesh_model(d)
    p["fanuc"] = str(d / "fanuc.html")
    run("view", FANUC, "--package-path", SUPPORT, "--out", p["fanuc"])  # its support package's meshes
    return p


DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimetre" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 10 0 0 0 10 0 0 0 10</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


def mesh_model(d):
    """The KR 6 with three of link_1's visuals replaced by a binary STL box (package://), a DAE
    tetrahedron (10 cm edges in centimetres) and a missing OBJ."""
    pkg = d / "kr6_test"  # the package folder: package://kr6_test/ resolves to it (docs/view.md)
    (pkg / "urdf").mkdir(parents=True)
    (pkg / "meshes").mkdir()
    tris = []
    for axis in range(3):
        for s in (-0.1, 0.1):
            c = [[0, 0], [1, 0], [1, 1], [0, 1]]
            quad = []
            for u, v in c:
                p = [0.0, 0.0, 0.0]
                p[axis] = s
                p[(axis + 1) % 3] = -0.1 + 0.2 * u
                p[(axis + 2) % 3] = -0.1 + 0.2 * v
                quad.append(p)
            tris += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
    data = b"kuka-kdl test box".ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        data += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0"
    (pkg / "meshes" / "box.stl").write_bytes(data)
    (pkg / "urdf" / "tetra.dae").write_text(DAE)
    text = open(os.path.join(SRC, "urdf", "kr6.urdf")).read()
    root = ET.fromstring(text)
    link = next(l for l in root.iter("link") if l.get("name") == "link_1")
    visuals = link.findall("visual")
    names = ["package://kr6_test/meshes/box.stl", "tetra.dae", "meshes/missing.obj"]
    for name, v in zip(names, visuals):
        g = v.find("geometry")
        for child in list(g):
            g.remove(child)
        ET.SubElement(g, "mesh", filename=name)
    path = pkg / "urdf" / "kr6_mesh.urdf"
    path.write_text(ET.tostring(root, encoding="unicode"))
    out = str(d / "mesh.html")
    run("view", str(path), "--out", out)
    return out


def visual_count(urdf):
    return sum(len(l.findall("visual")) for l in ET.parse(urdf).getroot().iter("link"))


def load(browser, path, timeout=30):
    browser.open(path)
    assert browser.wait_for("window.kukaView && (window.kukaView.ready || window.kukaView.errors.length)", timeout), \
        "the page never became ready"
    state = browser.js("var k = window.kukaView; return {ready: k.ready, errors: k.errors, links: k.links, "
                       "linkMeshes: k.linkMeshes, frames: k.frames, jointAxes: k.jointAxes, pathPoints: k.pathPoints, "
                       "points: k.points, findings: k.findings, findingLinks: k.findingLinks, comSpheres: k.comSpheres, "
                       "nearLimitSamples: k.nearLimitSamples, nearLimitMarkers: k.nearLimitMarkers, notes: k.notes};")
    severe = [e for e in browser.logs() if e.get("level") == "SEVERE"]
    assert state["errors"] == [] and severe == [], (state["errors"], severe)
    assert state["ready"]
    return state


def not_blank(browser, name):
    png = browser.screenshot()
    if SHOTS and name:
        os.makedirs(SHOTS, exist_ok=True)
        with open(os.path.join(SHOTS, name), "wb") as f:
            f.write(png)
    w, h, rows, bpp = webdriver.decode_png(png)
    colours, differing = set(), 0
    background = rows[5][(w // 2) * bpp:(w // 2) * bpp + 3]  # the canvas, top middle
    for y in range(0, h, 4):
        row = rows[y]
        for x in range(0, w - 340, 4):  # the 3-D view, left of the panel
            px = row[x * bpp:x * bpp + 3]
            colours.add(px)
            differing += px != background
    samples = ((h + 3) // 4) * ((w - 340 + 3) // 4)
    assert len(colours) > 50, "%d distinct colours: a blank view" % len(colours)
    assert differing > 0.03 * samples, "only %d of %d pixels differ from the background" % (differing, samples)


# The 3-D view's own pixels (the WebGL canvas, drawn with preserveDrawingBuffer), sampled as not_blank
# samples a screenshot: much faster than a PNG decoded in Python, for the many arms of the corpus.
CANVAS_PIXELS_JS = """
var src = document.querySelector('#view canvas'), c = document.createElement('canvas');
c.width = src.width; c.height = src.height;
var g = c.getContext('2d'); g.drawImage(src, 0, 0);
var d = g.getImageData(0, 0, c.width, c.height).data, w = c.width, colours = {}, n = 0, differ = 0;
var bg = 4 * (5 * w + (w >> 1)), step = 4 * Math.max(1, Math.round(window.devicePixelRatio || 1));
for (var y = 0; y < c.height; y += step)
  for (var x = 0; x < w; x += step) {
    var k = 4 * (y * w + x);
    colours[d[k] + ',' + d[k + 1] + ',' + d[k + 2]] = 1;
    n++;
    if (d[k] !== d[bg] || d[k + 1] !== d[bg + 1] || d[k + 2] !== d[bg + 2]) differ++;
  }
return [Object.keys(colours).length, differ, n];
"""


def canvas_not_blank(browser, what):
    colours, differing, samples = browser.js(CANVAS_PIXELS_JS)
    assert colours > 50, "%s: %d distinct colours: a blank view" % (what, colours)
    assert differing > 0.03 * samples, "%s: only %d of %d pixels differ from the background" % (what, differing, samples)


def near_limit_samples(rows, limits):
    """The CSV rows where an axis (column -> (lower, upper)) is within 10 % of its range from a limit."""
    return sum(1 for row in rows if any(
        float(row[k]) - lo < 0.1 * (hi - lo) or hi - float(row[k]) < 0.1 * (hi - lo) for k, (lo, hi) in limits.items()))


def random_q(joints, rng):
    return [rng.uniform(j["lower"], j["upper"]) for j in joints]


def page_joints(browser):
    return browser.js("return window.KUKA_SCENE.joints;")


def cli_fk(model, q, base=None, tip=None):
    args = ["fk", model, "--joints", ",".join(repr(v) for v in q), "--json"]
    if base:
        args += ["--base", base, "--tip", tip]
    return json.loads(run(*args, ok=(0,)).stdout)


def compare_fk(browser, model, n, seed):
    rng = random.Random(seed)
    scene = browser.js("var S = window.KUKA_SCENE; return {base: S.base, tip: S.tip, joints: S.joints};")
    worst = 0.0
    for _ in range(n):
        q = random_q(scene["joints"], rng)
        # Through the sliders, as a user moves them.
        browser.js("var q = arguments[0]; document.querySelectorAll('#joints input').forEach(function (s, i) {"
                   " s.value = q[i]; s.dispatchEvent(new Event('input')); });", q)
        got = browser.js("var k = window.kukaView; return {q: k.q, fk: k.fk(k.q), tip: document.getElementById('tip').textContent};")
        q_page = got["q"]
        assert max(abs(a - b) for a, b in zip(q_page, q)) < 1e-12
        ref = cli_fk(model, q_page, scene["base"], scene["tip"])
        f = got["fk"]["frame"]
        for r in range(3):
            for c in range(4):
                d = abs(f[4 * r + c] - ref["frame"][r][c])
                worst = max(worst, d)
                assert d < 1e-9, (q_page, r, c, f[4 * r + c], ref["frame"][r][c])
        k, kr = got["fk"]["xyzabc"], ref["kuka_xyzabc"]
        for key in "xyz":
            assert abs(k[key] - kr[key]) < 1e-6
        for key in "abc":
            d = abs(k[key] - kr[key])
            assert min(d, 360 - d) < 1e-7, (key, k[key], kr[key])
        shown = float(re.search(r"X (-?[0-9.]+)", got["tip"]).group(1))
        assert abs(shown - kr["x"]) <= 0.051, (got["tip"], kr["x"])
    return worst


def cli_status(model, q):
    """Status and Turn of q from kuka-kdl ik --all on fk(q): the branch that is q (mod 2π), its Turn only
    when that branch's q is q itself (ik gives one 2π variant of an axis whose range is wider than 2π)."""
    f = cli_fk(model, q)["frame"]
    target = ",".join(repr(v) for row in f for v in row)
    out = json.loads(run("ik", model, "--frame", target, "--all", "--json", ok=(0, 1)).stdout)
    for s in out.get("solutions", []):
        if all(abs(math.remainder(a - b, 2 * math.pi)) < 1e-6 for a, b in zip(s["q"], q)):
            same = all(abs(a - b) < 1e-6 for a, b in zip(s["q"], q))
            return s["status"], s["turn"] if same else None
    return None


def test_kr16ks_page(browser, pages):
    s = load(browser, pages["kr16ks"])
    urdf = os.path.join(SRC, "urdf", "kr16ks.urdf")
    links = len(ET.parse(urdf).getroot().findall("link"))
    assert s["links"] == links and s["frames"] == links
    assert s["linkMeshes"] == visual_count(urdf)
    assert s["jointAxes"] == 6
    not_blank(browser, "view_kr16ks.png")


def test_fk_equals_kdl_kr16ks(browser, pages):
    load(browser, pages["kr16ks"])
    assert compare_fk(browser, "kr16ks", 15, 16) < 1e-9


def test_fk_equals_kdl_kr6(browser, pages):
    load(browser, pages["kr6"])
    assert compare_fk(browser, "kr6", 15, 6) < 1e-9


def test_status_turn_equal_ik(browser, pages):
    load(browser, pages["kr16ks"])
    rng = random.Random(1616)
    joints = page_joints(browser)
    checked = turns = 0
    for _ in range(30):
        q = random_q(joints, rng)
        ref = cli_status("kr16ks", q)
        if ref is None:
            continue
        got = browser.js("return window.kukaView.fk(arguments[0]);", q)
        assert got["status"] == ref[0], (q, got, ref)
        if ref[1] is not None:
            assert got["turn"] == ref[1], (q, got, ref)
            turns += 1
        checked += 1
    assert checked >= 25 and turns >= 6, (checked, turns)


def test_slider_turns_amber_near_a_limit(browser, pages):
    load(browser, pages["kr16ks"])
    joints = page_joints(browser)
    q = [0.0] * 6
    q[1] = joints[1]["lower"] + 0.02 * (joints[1]["upper"] - joints[1]["lower"])
    browser.js("window.kukaView.setJoints(arguments[0]);", q)
    rows = browser.js("return Array.from(document.querySelectorAll('#joints .joint')).map(function (r) {"
                      " return [r.classList.contains('near'), getComputedStyle(r).backgroundColor]; });")
    assert [r[0] for r in rows] == [False, True, False, False, False, False]
    assert rows[1][1] == "rgb(255, 191, 0)"


def test_weld_cell(browser, pages):
    s = load(browser, pages["weld"])
    with open(os.path.join(pages["weld_dir"], "weld_path.csv")) as f:
        samples = list(csv.DictReader(f))
    summary = json.load(open(os.path.join(pages["weld_dir"], "summary.json")))
    assert s["pathPoints"] == len(samples) == summary["samples"]
    assert s["points"] == len(summary["points"]) == 11
    flagged = browser.js("return window.KUKA_SCENE.path.points.filter(function (p) { return p.errata !== ''; }).length;")
    assert flagged == sum(1 for p in summary["points"] if p["errata"])
    # The markers: samples with an axis within 10 % of its range from a limit, counted here from the CSV.
    names = [k for k in samples[0] if k.startswith("q_")]
    near = near_limit_samples(samples, {n: (j["lower"], j["upper"]) for n, j in zip(names, summary["joints"])})
    assert s["nearLimitSamples"] == near
    assert (s["nearLimitMarkers"] > 0) == (near > 0)
    # Scrubbing puts the arm at the sample's joint values; the page's FK there is the sample's TCP path
    # point's flange (the torch is beyond it), so compare q.
    last = len(samples) - 1
    q = browser.js("return window.kukaView.showSample(arguments[0]);", last)
    assert max(abs(a - float(samples[last][n])) for a, n in zip(q, names)) < 1e-8
    # ... and the torch's TCP there, fk(q)·tool, is the CSV's TCP (9 significant digits).
    for i in (0, len(samples) // 2, last):
        browser.js("window.kukaView.showSample(arguments[0]);", i)
        tcp = browser.js("var k = window.kukaView, T = window.KUKA_SCENE.path.tool, f = k.fk(k.q).frame;"
                         " return [0, 1, 2].map(function (r) {"
                         " return f[4 * r] * T[3] + f[4 * r + 1] * T[7] + f[4 * r + 2] * T[11] + f[4 * r + 3]; });")
        assert max(abs(a - float(samples[i][k])) for a, k in zip(tcp, "xyz")) < 1e-6, (i, tcp)
    assert "TCP (assumed torch) in base_link" in browser.js("return document.getElementById('tip').textContent;")
    browser.js("window.kukaView.showSample(arguments[0]);", last)
    assert "t = %.2f s" % float(samples[last]["t"]) in browser.js("return document.getElementById('time').textContent;")
    browser.js("window.kukaView.showSample(0);")
    browser.click("#play")
    assert browser.wait_for("window.kukaView.sample > 5", 10), "the animation does not advance"
    browser.click("#play")
    browser.js("window.kukaView.showSample(%d); window.kukaView.resetView();" % (len(samples) // 3))
    not_blank(browser, "view_weld_cell.png")


def scene_split(page):
    """The page without its scene data, and the scene (window.KUKA_SCENE) parsed."""
    m = re.search(r"window\.KUKA_SCENE = (.*?);</script>", page, re.S)
    return page[:m.start(1)] + page[m.end(1):], json.loads(m.group(1))


def near_json(a, b, rel=1e-8):
    """a and b equal but for numbers within rel of their size (at least 1)."""
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) <= rel * max(1.0, abs(a))
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(near_json(x, y, rel) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(near_json(a[k], b[k], rel) for k in a)
    return a == b


def test_view_of_weld_dir_equals_weld_cell(browser, pages, tmp_path):
    # weld_cell.html is made from the job's result (full precision), view --weld from its files (9 digits).
    out = str(tmp_path / "w.html")
    run("view", "kr16ks", "--weld", pages["weld_dir"], "--out", out)
    (a, scene_a), (b, scene_b) = scene_split(open(out).read()), scene_split(open(pages["weld"]).read())
    assert a == b
    assert near_json(scene_a, scene_b)


def test_validator_findings(browser, pages):
    s = load(browser, pages["defects"])
    report = json.loads(run("validate", DEFECTS, "--states", "200", "--json", ok=(1,)).stdout)
    assert s["findings"] == len(report["findings"]) > 0
    codes = {f["code"] for f in report["findings"]}
    assert {"inertia.com_outside_collision", "inertia.triangle"} <= codes
    assert "link_3" in s["findingLinks"] and "link_5" in s["findingLinks"]
    items = browser.js("return document.querySelectorAll('#findings li').length;")
    assert items == len(report["findings"])
    massive = [l for l in ET.parse(DEFECTS).getroot().iter("link")
               if l.find("inertial") is not None and float(l.find("inertial/mass").get("value")) > 0]
    assert s["comSpheres"] == len(massive)
    index = next(i for i, f in enumerate(report["findings"]) if f["code"] == "inertia.com_outside_collision")
    browser.js("document.querySelectorAll('#findings li')[arguments[0]].click();", index)
    assert browser.js("return document.getElementById('selected').textContent;") == "selected: link_3"
    assert browser.js("return document.querySelectorAll('#findings li.sel').length;") >= 1
    not_blank(browser, "view_validator.png")


def test_trajectory_study(browser, pages):
    s = load(browser, pages["traj"])
    with open(os.path.join(pages["traj_dir"], "trajectory.csv")) as f:
        rows = sum(1 for _ in f) - 1
    assert s["pathPoints"] == rows > 10
    assert s["points"] == 0
    # The markers near the limits, recounted from the CSV and the URDF's limits (the KR 6 study has some).
    with open(os.path.join(pages["traj_dir"], "trajectory.csv")) as f:
        samples = list(csv.DictReader(f))
    limits = {"q_" + j.get("name"): (float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
              for j in ET.parse(os.path.join(SRC, "urdf", "kr6.urdf")).getroot().iter("joint")
              if j.get("type") == "revolute"}
    near = near_limit_samples(samples, limits)
    assert s["nearLimitSamples"] == near > 0
    assert s["nearLimitMarkers"] > 0
    not_blank(browser, "view_trajectory.png")


def test_meshes(browser, pages):
    s = load(browser, pages["mesh"])
    assert s["linkMeshes"] == visual_count(os.path.join(SRC, "urdf", "kr6.urdf"))
    assert len(s["notes"]) == 1 and "missing.obj" in s["notes"][0], s["notes"]
    stl = browser.js("var n = 0; window.kukaView.scene.traverse(function (o) {"
                     " if (o.isMesh && o.userData.link === 'link_1' && !o.geometry.index)"
                     " n = Math.max(n, o.geometry.attributes.position.count); }); return n;")
    assert stl == 36  # the STL's 12 triangles, 3 vertices each
    # The DAE: its tetrahedron in metres (unit 0.01 applied), z up as written (no up-axis turn).
    box = browser.js(
        "var found = null; window.kukaView.scene.updateMatrixWorld(true);"
        " window.kukaView.scene.traverse(function (o) {"
        " if (!o.isMesh || o.geometry.attributes.position.count !== 12 || found) return;"
        " var holder = o; while (holder.parent.name !== 'link_1') holder = holder.parent;"
        " var m = new THREE.Matrix4().getInverse(holder.matrixWorld).multiply(o.matrixWorld);"
        " var b = new THREE.Box3().setFromBufferAttribute(o.geometry.attributes.position).applyMatrix4(m);"
        " found = [b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z]; }); return found;")
    assert box is not None and all(abs(e - w) < 1e-6 for e, w in zip(box, [0, 0, 0, 0.1, 0.1, 0.1])), box


# ---------------------------------------------------------------- hostile input (issue 23)

HOSTILE = {
    "robot": "<!--<script>",
    "link": "l</script><script>window.KUKA_PWNED = 1</script>",
    "joint": "<!--<SCRIPT x>\u2028\u2029'\"\\",
    "tip": "</ScRiPt --><!--<script>window.KUKA_PWNED = 2;//",
}


def hostile_model(d):
    """The KR 6 with its robot, link_3, joint a2 and tool0 renamed to names that switch HTML's script
    states (the escaped and double-escaped states), with line terminators, quotes and backslashes."""
    root = ET.parse(os.path.join(SRC, "urdf", "kr6.urdf")).getroot()
    root.set("name", HOSTILE["robot"])
    rename = {"link_3": HOSTILE["link"], "a2": HOSTILE["joint"], "tool0": HOSTILE["tip"]}
    for e in root.iter():
        for key in ("name", "link"):
            if e.tag in ("link", "joint", "parent", "child") and e.get(key) in rename:
                e.set(key, rename[e.get(key)])
    path = d / "hostile.urdf"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    return str(path)


def test_hostile_names_round_trip_and_run_nothing(browser, tmp_path):
    urdf = hostile_model(tmp_path)
    out = str(tmp_path / "hostile.html")
    run("view", urdf, "--tip", HOSTILE["tip"], "--out", out)
    load(browser, out)
    template = open(os.path.join(SRC, "src", "view", "viewer.html")).read().count("<script>")
    got = browser.js("var S = window.KUKA_SCENE; return {scripts: document.scripts.length, robot: S.robot,"
                     " links: S.links.map(function (l) { return l.name; }),"
                     " joints: S.joints.map(function (j) { return j.name; }), tip: S.tip,"
                     " pwned: typeof window.KUKA_PWNED, title: document.getElementById('title').textContent};")
    assert got["scripts"] == template == 7
    assert got["pwned"] == "undefined"
    assert got["robot"] == HOSTILE["robot"] and got["tip"] == HOSTILE["tip"]
    assert HOSTILE["link"] in got["links"] and HOSTILE["tip"] in got["links"]
    assert HOSTILE["joint"] in got["joints"]
    assert got["title"].startswith(HOSTILE["robot"] + ": ")


def test_a_path_of_210k_samples_is_drawn(browser, tmp_path):
    """Math.max.apply over the speeds overflowed the stack above ~120k samples: the page never became ready."""
    small = tmp_path / "small"
    run("trajectory", "kr6", "--out", str(small))
    with open(small / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    big = tmp_path / "big"
    big.mkdir()
    (big / "summary.json").write_text((small / "summary.json").read_text())
    n = 210000
    t = header.index("t")
    with open(big / "trajectory.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for i in range(n):
            row = list(body[i * len(body) // n])
            row[t] = repr(i * 1e-5)
            w.writerow(row)
    out = str(tmp_path / "big.html")
    run("view", "kr6", "--trajectory", str(big), "--out", out)
    s = load(browser, out, timeout=120)
    assert s["pathPoints"] == n


def test_broken_meshes_are_noted_not_logged(browser, tmp_path):
    """A truncated STL (refused by the structural check), an ASCII STL and a DAE that pass it but that the
    viewer and ColladaLoader cannot read: each is noted in the panel; the console has no errors."""
    pkg = tmp_path / "kr6_test"
    (pkg / "meshes").mkdir(parents=True)
    whole = b"broken".ljust(80, b" ") + struct.pack("<I", 2) + b"\0" * 100
    (pkg / "meshes" / "cut.stl").write_bytes(whole[:-7])
    (pkg / "meshes" / "nan.stl").write_text("solid x\nfacet normal 0 0 1\nouter loop\nvertex a b c\nendloop\nendfacet\nendsolid\n")
    (pkg / "meshes" / "bad.dae").write_text('<?xml version="1.0"?>\n<COLLADA version="1.4.1"><library_geometries>'
                                            '<geometry id="g"><mesh><source id="p"></mesh></COLLADA>\n')
    root = ET.parse(os.path.join(SRC, "urdf", "kr6.urdf")).getroot()
    link = next(l for l in root.iter("link") if l.get("name") == "link_1")
    names = ["package://kr6_test/meshes/cut.stl", "meshes/nan.stl", "meshes/bad.dae"]
    for name, v in zip(names, link.findall("visual")):
        g = v.find("geometry")
        for child in list(g):
            g.remove(child)
        ET.SubElement(g, "mesh", filename=name)
    (pkg / "m.urdf").write_text(ET.tostring(root, encoding="unicode"))
    out = str(tmp_path / "broken.html")
    run("view", str(pkg / "m.urdf"), "--out", out)
    s = load(browser, out)  # asserts no page errors and no SEVERE console entries
    notes = "\n".join(s["notes"])
    assert len(s["notes"]) == 3, s["notes"]
    assert "mesh 'package://kr6_test/meshes/cut.stl' is not an STL file" in notes, notes
    assert "mesh 'meshes/nan.stl' is not an STL file the viewer can read" in notes, notes
    assert "mesh 'meshes/bad.dae' is not a COLLADA file three.js can read" in notes, notes


# ---------------------------------------------------------------- collisions (issue 26)

def red_meshes(browser):
    """The meshes drawn in the collision red (a material colour 0xff0000), by their collision group."""
    return browser.js("var n = 0; window.kukaView.scene.traverse(function (o) {"
                      " if (o.isMesh && o.material && o.material.color && o.material.color.getHex() === 0xff0000) n++; });"
                      " return n;")


def dash(a, b):
    return "%s \u2013 %s" % (a, b)


def test_collision_toggle_hides_and_shows(browser, pages):
    load(browser, pages["kr16ks"])
    urdf = os.path.join(SRC, "urdf", "kr16ks.urdf")
    shapes = sum(len(l.findall("collision")) for l in ET.parse(urdf).getroot().iter("link"))
    k = browser.js("var k = window.kukaView; return [k.collisionShapes, k.visibleCollisionShapes(), k.collisionState,"
                   " k.collisionText];")
    assert k[0] == shapes == 31 and k[1] == 0
    assert k[2] == "none" and "not checked" in k[3]
    browser.click("#collision")
    assert browser.js("return window.kukaView.visibleCollisionShapes();") == shapes
    not_blank(browser, "view_collision_shapes.png")
    browser.click("#collision")
    assert browser.js("return window.kukaView.visibleCollisionShapes();") == 0


def blocked_weld(tmp_path):
    """The paper program with a 0.1 m block in the torch's way (before the fixture), run with --out."""
    text = open(os.path.join(SRC, "programs", "kr16ks_welding_paper.weld")).read()
    at = text.index("object: fixture")
    program = tmp_path / "blocked.weld"
    program.write_text(text[:at] + "object: block box 0.1 0.1 0.1 frame=workpiece x=-0.109 y=0.87 z=0.8\n" + text[at:])
    out = tmp_path / "blocked"
    run("weld", str(program), "--out", str(out), "--no-plot", ok=(1,))  # exit 1: a collision is a violation
    return out


def test_weld_path_in_collision_shows_red_at_the_first_colliding_sample(browser, tmp_path):
    out = blocked_weld(tmp_path)
    summary = json.load(open(out / "summary.json"))
    first = summary["collisions"]["first_collision"]
    with open(out / "weld_path.csv") as f:
        rows = list(csv.DictReader(f))
    s = load(browser, str(out / "weld_cell.html"))
    k = browser.js("var k = window.kukaView; return {text: k.pathClearance, sample: k.clearanceSample,"
                   " objects: k.cellObjects, tools: k.toolShapes, state: k.collisionState, red: k.collidingGroups};")
    assert k["text"] == "first collision at t = %.2f s: %s, depth %.1f mm" % (
        first["t"], dash(first["group_a"], first["group_b"]), -1000 * first["distance_m"]), k["text"]
    assert k["sample"] == first["sample"]
    assert k["objects"] == len(summary["cell_shapes"]["objects"]) == 4 and k["tools"] == 2
    assert k["state"] == "sample" and k["red"] == [] and red_meshes(browser) == 0  # sample 0 is free
    assert browser.js("return document.getElementById('pathclearance').textContent;") == k["text"]
    browser.click("#clearancejump")
    got = browser.js("var k = window.kukaView; return {sample: k.sample, red: k.collidingGroups, text: k.collisionText};")
    assert got["sample"] == first["sample"]
    assert got["red"] == sorted([first["group_a"], first["group_b"]]) == ["block", "torch_neck"]
    assert red_meshes(browser) == 2  # the block and the torch's neck (the links' collision shapes are hidden)
    assert "in collision: " + dash(first["group_a"], first["group_b"]) in got["text"]
    # Every sample's pair is the CSV's.
    pairs = browser.js("var C = window.KUKA_SCENE.path.collisions; return C.pair.map(function (k) {"
                       " return k < 0 ? '' : C.pairs[k].join(' '); });")
    assert pairs == [(r["collision_a"] + " " + r["collision_b"]).strip() for r in rows]
    assert sum(1 for p in pairs if p) == summary["collisions"]["colliding_samples"] > 0
    # Colour by clearance: the path red at the colliding samples.
    assert set_colouring(browser, "clearance")["colouring"] == "clearance"
    colours = path_colour(browser, first["sample"])
    assert abs(colours[0] - 0.9) < 1e-6 and colours[1] == 0
    not_blank(browser, "view_weld_collision.png")
    # The sliders moved off the sample: nothing is known there, nothing is red.
    browser.js("var s = document.querySelectorAll('#joints input')[0]; s.value = +s.value + 0.1;"
               " s.dispatchEvent(new Event('input'));")
    got = browser.js("var k = window.kukaView; return [k.collisionState, k.collidingGroups, k.collisionText];")
    assert got[0] == "unknown" and got[1] == []
    assert "known only at the --joints state and along the path" in got[2]
    assert red_meshes(browser) == 0
    # view --weld of the folder reads the same collisions from the files.
    page = str(tmp_path / "w.html")
    run("view", "kr16ks", "--weld", str(out), "--out", page)
    (a, scene_a), (b, scene_b) = scene_split(open(page).read()), scene_split(open(out / "weld_cell.html").read())
    assert a == b and near_json(scene_a, scene_b)


def test_default_weld_shows_its_clearance_and_no_red(browser, pages):
    load(browser, pages["weld"])
    summary = json.load(open(os.path.join(pages["weld_dir"], "summary.json")))
    m = summary["collisions"]["min_clearance"]
    assert summary["collisions"]["first_collision"] is None
    want = "least clearance %.1f mm: %s at t = %.2f s" % (1000 * m["distance_m"], dash(m["group_a"], m["group_b"]), m["t"])
    k = browser.js("var k = window.kukaView; return [k.pathClearance, k.cellObjects, k.toolShapes,"
                   " window.KUKA_SCENE.path.collisions.pair.filter(function (p) { return p >= 0; }).length];")
    assert k[0] == want, (k[0], want)
    assert k[1] == 3 and k[2] == 2 and k[3] == 0
    browser.click("#clearancejump")
    got = browser.js("var k = window.kukaView; return [k.sample, k.collidingGroups, k.collisionText];")
    assert got[0] == m["sample"] and got[1] == []
    assert "clearance %.1f mm" % (1000 * m["distance_m"]) in got[2]
    assert red_meshes(browser) == 0
    browser.click("#cell")
    assert browser.js("return window.kukaView.visibleCellShapes();") == 0
    browser.click("#cell")
    assert browser.js("return window.kukaView.visibleCellShapes();") == 5


def test_joints_state_in_collision_is_red_only_there(browser, tmp_path):
    q = "0,-90,154,0,0,0"
    out = str(tmp_path / "q.html")
    run("view", "kr16ks", "--joints", q, "--deg", "--out", out)
    ref = json.loads(run("collisions", "kr16ks", "--joints", q, "--deg", "--json", ok=(1,)).stdout)
    load(browser, out)
    first = ref["first_collision"]
    k = browser.js("var k = window.kukaView; return [k.collisionState, k.collidingGroups, k.collisionText, k.q];")
    assert k[0] == "joints"
    assert sorted([first["group_a"], first["group_b"]]) == ["link_2", "link_4"]
    assert set(["link_2", "link_4"]) <= set(k[1])
    assert "at --joints: in collision: " in k[2] and dash("link_2", "link_4") in k[2]
    red = browser.js("var n = {}; window.kukaView.scene.traverse(function (o) { if (o.isMesh && o.userData.link &&"
                     " o.material.color.getHex() === 0xff0000) n[o.userData.link] = (n[o.userData.link] || 0) + 1; });"
                     " return n;")
    urdf = ET.parse(os.path.join(SRC, "urdf", "kr16ks.urdf")).getroot()
    visuals = {l.get("name"): len(l.findall("visual")) for l in urdf.iter("link")}
    assert {g: red.get(g, 0) for g in k[1]} == {g: visuals[g] for g in k[1]}  # every visual of each group red
    assert set(red) == set(k[1])
    state_q = k[3]
    browser.js("window.kukaView.setJoints([0, -1.2, 1.3, 0, 0.5, 0]);")
    k = browser.js("var k = window.kukaView; return [k.collisionState, k.collidingGroups, k.collisionText];")
    assert k[0] == "unknown" and k[1] == [] and "known only at the --joints state" in k[2]
    browser.js("window.kukaView.setJoints(arguments[0]);", state_q)
    assert browser.js("return window.kukaView.collisionState;") == "joints"
    not_blank(browser, "view_joints_collision.png")


# ---------------------------------------------------------------- any arm (issue 27)

THIRD_PARTY = os.path.join(SRC, "tests", "data", "third_party")
SUPPORT = os.path.join(THIRD_PARTY, "view")  # the root holding fanuc_m10ia_support/ (a package folder)
FANUC = os.path.join(SUPPORT, "fanuc_m10ia.urdf")


def mesh_links(urdf):
    return [l.get("name") for l in ET.parse(urdf).getroot().iter("link") if l.find("visual/geometry/mesh") is not None]


def stl_triangles(path):
    with open(path, "rb") as f:
        data = f.read()
    return struct.unpack("<I", data[80:84])[0]


# What the home view must show (the corners of each visible link mesh's box, every path sample) projected
# to page pixels, and the canvas's and panel's rectangles.
FRAMING_JS = """
var k = window.kukaView, cam = k.camera, pts = [];
if (arguments[0]) k.resetView();
k.scene.updateMatrixWorld(true);
function shown(o) { for (; o; o = o.parent) if (!o.visible) return false; return true; }
k.scene.traverse(function (o) {
  if (o.isMesh && o.userData.link && shown(o)) {
    var b = new THREE.Box3().setFromObject(o);
    for (var i = 0; i < 8; i++)
      pts.push(new THREE.Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z));
  }
  if (o.isLine && o.geometry.attributes.color && o.geometry.attributes.position.count === k.pathPoints) {
    var a = o.geometry.attributes.position;
    for (var j = 0; j < a.count; j++) pts.push(new THREE.Vector3(a.getX(j), a.getY(j), a.getZ(j)));
  }
});
var c = document.querySelector('#view canvas').getBoundingClientRect();
var panel = document.getElementById('panel').getBoundingClientRect();
return {points: pts.map(function (v) { var p = v.clone().project(cam);
                                       return [c.left + (p.x + 1) / 2 * c.width, c.top + (1 - p.y) / 2 * c.height, p.z]; }),
        canvas: [c.left, c.top, c.right, c.bottom], panel: [panel.left, panel.top, panel.right, panel.bottom]};
"""


def assert_framed(browser, what, reset=True):
    f = browser.js(FRAMING_JS, reset)
    assert len(f["points"]) > 8, what
    left, top, right, bottom = f["canvas"]
    assert right <= f["panel"][0] + 0.5, (what, f)  # the canvas is beside the panel, not under it
    for x, y, z in f["points"]:
        assert left <= x <= right and top <= y <= bottom and -1 < z < 1, (what, x, y, f)
    # ... and uses the view: the box spans at least a third of the canvas' width or height.
    xs, ys = [p[0] for p in f["points"]], [p[1] for p in f["points"]]
    assert max(xs) - min(xs) > (right - left) / 3 or max(ys) - min(ys) > (bottom - top) / 3, (what, f)


def test_support_package_meshes_are_drawn(browser, pages):
    """FANUC M-10iA with its ROS-Industrial package's visual meshes (package://, through --package-path)."""
    s = load(browser, pages["fanuc"])
    links = mesh_links(FANUC)
    assert len(links) == 7
    assert s["linkMeshes"] == len(links) == visual_count(FANUC)
    assert s["notes"] == [], s["notes"]
    k = browser.js("var k = window.kukaView; return [k.stickLinks, k.placeholderSticks];")
    assert k == [[], 0]
    # Each link's mesh is its STL: 3 vertices a triangle.
    got = browser.js("var n = {}; window.kukaView.scene.traverse(function (o) {"
                     " if (o.isMesh && o.userData.link && !o.geometry.index) n[o.userData.link] = o.geometry.attributes.position.count; });"
                     " return n;")
    for link in links:
        path = os.path.join(SUPPORT, "fanuc_m10ia_support", "meshes", "m10ia", "visual", link + ".stl")
        assert got.get(link) == 3 * stl_triangles(path), (link, got)
    assert_framed(browser, "fanuc")
    not_blank(browser, "view_fanuc_m10ia_meshes.png")


def ascii_stl(binary, name):
    """The binary STL's triangles as an ASCII STL."""
    n = struct.unpack("<I", binary[80:84])[0]
    lines = ["solid " + name]
    for t in range(n):
        v = struct.unpack("<12f", binary[84 + 50 * t:84 + 50 * t + 48])
        lines += ["facet normal %r %r %r" % v[0:3], "outer loop"]
        lines += ["vertex %r %r %r" % v[3 + 3 * k:6 + 3 * k] for k in range(3)]
        lines += ["endloop", "endfacet"]
    return "\n".join(lines + ["endsolid " + name]) + "\n"


def test_a_missing_mesh_is_its_links_stick(browser, tmp_path):
    """link_3's mesh missing: its stick and a note naming the file; link_6's as an ASCII STL by file://."""
    six = os.path.join(SUPPORT, "fanuc_m10ia_support", "meshes", "m10ia", "visual", "link_6.stl")
    (tmp_path / "link_6_ascii.stl").write_text(ascii_stl(open(six, "rb").read(), "link_6"))
    text = open(FANUC).read().replace("visual/link_3.stl", "visual/link_3_gone.stl").replace(
        "package://fanuc_m10ia_support/meshes/m10ia/visual/link_6.stl", "file://%s" % (tmp_path / "link_6_ascii.stl"))
    urdf = tmp_path / "fanuc_missing.urdf"
    urdf.write_text(text)
    out = str(tmp_path / "missing.html")
    run("view", str(urdf), "--package-path", SUPPORT, "--out", out)
    s = load(browser, out)
    assert s["linkMeshes"] == 7
    got = browser.js("var n = 0; window.kukaView.scene.traverse(function (o) {"
                     " if (o.isMesh && o.userData.link === 'link_6' && !o.geometry.index) n = o.geometry.attributes.position.count; });"
                     " return n;")
    assert got == 3 * stl_triangles(six)
    name = "package://fanuc_m10ia_support/meshes/m10ia/visual/link_3_gone.stl"
    assert len(s["notes"]) == 1, s["notes"]
    assert s["notes"][0].startswith("mesh '%s' is not found in package 'fanuc_m10ia_support'" % name), s["notes"]
    assert s["notes"][0].endswith("(drawn as the stick of link 'link_3')"), s["notes"]
    k = browser.js("var k = window.kukaView, n = 0; k.scene.traverse(function (o) {"
                   " if (o.userData.placeholder && o.userData.link === 'link_3') n++; }); return [k.placeholderSticks, n];")
    assert k == [1, 1]
    # The stick reaches from link_3's origin to its child joint's (joint_4, 0.2 m up).
    length = browser.js("var len = 0; window.kukaView.scene.traverse(function (o) {"
                        " if (o.isMesh && o.userData.link === 'link_3' && o.geometry.parameters && o.geometry.parameters.height)"
                        " len = Math.max(len, o.geometry.parameters.height); }); return len;")
    assert abs(length - 0.2) < 1e-9


def third_party_arms():
    return sorted(f for f in os.listdir(THIRD_PARTY) if f.endswith(".urdf"))


def movable_children(urdf):
    return {j.find("child").get("link") for j in ET.parse(urdf).getroot().iter("joint") if j.get("type") != "fixed"}


def test_every_third_party_arm_is_drawn_as_sticks(browser, tmp_path):
    """The kinematics-only arms of the corpus: every link that a joint moves or that reaches to a child
    drawn as its stick, the note in the panel, a framed, non-blank view."""
    arms = third_party_arms()
    assert len(arms) == 26, arms
    for arm in arms:
        urdf = os.path.join(THIRD_PARTY, arm)
        out = str(tmp_path / (arm + ".html"))
        # The UR5 in a working pose (its zero lies flat), also for docs/images/view_ur5_sticks.png.
        pose = ["--joints", "30,-110,100,-80,-90,0", "--deg"] if arm == "ur_ur5.urdf" else []
        run("view", urdf, *pose, "--out", out)
        s = load(browser, out)
        sticks = browser.js("return window.kukaView.stickLinks;")
        assert s["linkMeshes"] == len(sticks) > 0, arm
        assert movable_children(urdf) <= set(sticks), (arm, sticks)
        stick_note = [n for n in s["notes"] if n.startswith("kinematics only")]
        assert len(stick_note) == 1 and (" %d of " % len(sticks)) in stick_note[0], (arm, s["notes"])
        assert_framed(browser, arm)
        if arm == "ur_ur5.urdf":
            not_blank(browser, "view_ur5_sticks.png")  # a screenshot, also for docs/view.md
        else:
            canvas_not_blank(browser, arm)


def test_home_view_frames_the_arm_and_its_path(browser, pages):
    """The home view of the shipped models, a weld job (the arm, torch, path and cell) and a study: all of
    it inside the canvas, which lies beside the panel; and again after Reset view from elsewhere."""
    for name in ("kr16ks", "kr6", "weld", "traj", "mesh"):
        load(browser, pages[name])
        assert_framed(browser, name)
    browser.js("window.kukaView.zoom(0.2); window.kukaView.setJoints([1, -1, 1, 0.5, 0.5, 0.5]);")
    browser.click("#reset")
    assert_framed(browser, "mesh after Reset view", reset=False)


def test_point_labels_never_overlap(browser, pages):
    load(browser, pages["weld"])
    for zoom in (1.0, 0.4, 2.5):  # the home view, zoomed in, and far out (the labels crowd)
        browser.js("window.kukaView.resetView(); window.kukaView.zoom(arguments[0]);", zoom)
        rects = browser.js("return Array.from(document.querySelectorAll('.plabel')).filter(function (e) {"
                           " return getComputedStyle(e).display !== 'none'; }).map(function (e) {"
                           " var r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom, e.textContent]; });")
        k = browser.js("var k = window.kukaView; return [k.labelsShown, k.labelsHidden];")
        assert k[0] == len(rects) and k[0] + k[1] == 11, (zoom, k)
        assert len(rects) >= 1
        for i in range(len(rects)):
            for j in range(i):
                a, b = rects[i], rects[j]
                assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], (zoom, a, b)
    # Hovering a point shows its label and description, shown or hidden.
    browser.js("window.kukaView.resetView();")
    hover = browser.js("var k = window.kukaView, c = document.querySelector('#view canvas'), r = c.getBoundingClientRect();"
                       " var s = k.pointScreen(arguments[0]);"
                       " c.dispatchEvent(new MouseEvent('mousemove', {clientX: r.left + s[0], clientY: r.top + s[1], bubbles: true}));"
                       " var h = document.getElementById('hover'); return [getComputedStyle(h).display, h.textContent];", 4)
    summary = json.load(open(os.path.join(pages["weld_dir"], "summary.json")))
    p5 = summary["points"][4]
    assert hover[0] == "block" and hover[1].startswith("P5 "), hover
    if p5["errata"]:
        assert "errata: " in hover[1], hover


def set_colouring(browser, value):
    browser.js("var s = document.getElementById('colour'); s.value = arguments[0]; s.dispatchEvent(new Event('change'));",
               value)
    return browser.js("var L = window.kukaView.legend; return {colouring: L.colouring, text: L.text,"
                      " scale: L.scale, shown: document.getElementById('legend').innerText};")


def path_colour(browser, i):
    return browser.js("var n = window.kukaView.pathPoints, i = arguments[0];"
                      " var a = window.kukaView.scene.children.filter(function (o) { return o.isLine &&"
                      " o.geometry.attributes.color && o.geometry.attributes.position.count === n; })[0]"
                      ".geometry.attributes.color.array; return [a[3 * i], a[3 * i + 1], a[3 * i + 2]];", i)


def test_legend_matches_the_colouring_with_units(browser, pages):
    load(browser, pages["weld"])
    L = set_colouring(browser, "motion")
    assert L["colouring"] == "motion" and "PTP" in L["shown"] and "LIN" in L["shown"] and L["scale"] is None
    assert "(m/s)" not in L["shown"] and "(mm)" not in L["shown"] and L["shown"] == L["text"]
    L = set_colouring(browser, "speed")
    vmax, at = browser.js("var k = window.kukaView; return [k.maxSpeed, k.maxSpeedSample];")
    assert "TCP speed (m/s)" in L["shown"] and "PTP" not in L["shown"] and "LIN" not in L["shown"], L["shown"]
    assert L["scale"]["unit"] == "m/s" and L["scale"]["ticks"][-1] == "%.3f" % vmax
    assert "%.3f m/s" % vmax in L["shown"]
    assert max(abs(a - b) for a, b in zip(path_colour(browser, at), L["scale"]["high"])) < 1e-6  # the scale's end
    L = set_colouring(browser, "clearance")
    assert "least clearance (mm)" in L["shown"] and "in collision" in L["shown"] and "PTP" not in L["shown"]
    assert L["scale"]["unit"] == "mm" and L["scale"]["ticks"][-1] == "\u2265 100"
    # A study has no motion types: colour by speed at first, no "motion type" choice, no PTP/LIN anywhere.
    load(browser, pages["traj"])
    menu = browser.js("return Array.from(document.querySelectorAll('#colour option')).map(function (o) { return o.value; });")
    assert menu == ["speed"]
    L = browser.js("var L = window.kukaView.legend; return {colouring: L.colouring, shown: document.getElementById('legend').innerText};")
    assert L["colouring"] == "speed" and "path speed (m/s)" in L["shown"] and "PTP" not in L["shown"]


def test_slider_labels_never_overlap(browser, tmp_path):
    out = str(tmp_path / "ur5.html")
    urdf = os.path.join(THIRD_PARTY, "ur_ur5.urdf")
    run("view", urdf, "--out", out)
    load(browser, out)
    rows = browser.js("return Array.from(document.querySelectorAll('#joints .joint')).map(function (r) {"
                      " var l = r.querySelector('label'), i = r.querySelector('input'), v = r.querySelector('.value');"
                      " var a = l.getBoundingClientRect(), b = i.getBoundingClientRect(), c = v.getBoundingClientRect();"
                      " return {name: l.textContent, title: l.title, label: [a.left, a.right], input: [b.left, b.right],"
                      " value: [c.left, c.right], row: [r.getBoundingClientRect().top, r.getBoundingClientRect().bottom],"
                      " cut: l.scrollWidth > l.clientWidth}; });")
    names = [j.get("name") for j in ET.parse(urdf).getroot().iter("joint") if j.get("type") != "fixed"]
    assert [r["name"] for r in rows] == names
    assert any(r["cut"] for r in rows)  # the UR5's long names are cut with an ellipsis ...
    for i, r in enumerate(rows):
        assert r["title"].startswith(r["name"] + ","), r  # ... and whole in the title, with the limits
        assert r["label"][1] <= r["input"][0] + 0.5 and r["input"][1] <= r["value"][0] + 0.5, r
        if i:
            assert rows[i - 1]["row"][1] <= r["row"][0] + 0.5, (rows[i - 1], r)


def test_assumed_values_are_marked(browser, pages):
    load(browser, pages["kr16ks"])
    k = browser.js("return [window.kukaView.assumed, document.getElementById('assumed').textContent,"
                   " getComputedStyle(document.getElementById('assumedbox')).display,"
                   " document.querySelector('#joints .joint label').title];")
    assert k[2] == "block"
    assert "effort limit of a1, a2, a3, a4, a5, a6: effort ASSUMED (urdf/README.md)" in k[0], k[0]
    assert any(line.startswith("model: ") and "base column (c1, a1) is ASSUMED" in line for line in k[0]), k[0]
    assert "2010 N\u00b7m (effort ASSUMED (urdf/README.md))" in k[3], k[3]
    load(browser, pages["weld"])
    lines = browser.js("return window.kukaView.assumed;")
    assert any(l.startswith("torch TOOL X 470.0") and "payload 4.0 kg: ASSUMED" in l for l in lines), lines
    # A model whose comments call nothing assumed: no such box.
    load(browser, pages["fanuc"])
    assert browser.js("return [window.kukaView.assumed.length,"
                      " getComputedStyle(document.getElementById('assumedbox')).display];") == [0, "none"]
