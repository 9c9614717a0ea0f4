"""kuka_kdl.collision against `kuka-kdl collisions`: one state's JSON and text byte for byte with the same robot
file and matrix (and its numbers), the matrix computed and written as SRDF equal to the CLI's, check_many
equal to check per state at 1 and 2 threads, the SRDF round trip, tools and cell objects, bad input
(CollisionError / ValueError / TypeError naming the element or the argument), the GIL released during
check_many and compute_acm, Ctrl-C during a stack."""
import json
import math

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import collision
from kuka_kdl.collision import AllowedCollisionMatrix, CollisionModel, Geometry

from conftest import interrupt_delay, traced_growth
from support import cli, runs_without_gil, stub_mismatches

KR16 = kuka_kdl.model_path("kr16ks")
HOME = np.radians([0, -90, 90, 0, 0, 0])
FOLDED = np.radians([0, 30, 120, 0, 0, 0])  # the wrist folded back into the base (the CLI's test)


@pytest.fixture(scope="module")
def cm():
    return CollisionModel.from_model("kr16ks")


def cli_collisions(*args, check=None):
    """(exit code, stdout) of kuka-kdl collisions KR16 ARGS."""
    code, out, err = cli("collisions", KR16, *args, check=check)
    assert code in (0, 1), err
    return code, out


def joints_arg(q):
    return "--joints=" + ",".join(repr(float(v)) for v in q)


def random_states(cm, n, seed=20261225):
    lim = cm.joint_limits
    return np.random.default_rng(seed).uniform(lim[:, 0], lim[:, 1], size=(n, len(lim)))


def assert_pair_equal(p, d):
    assert (p.group_a, p.group_b) == (d["group_a"], d["group_b"])
    assert p.distance == d["distance"]
    assert p.point_a.tolist() == d["point_a"] and p.point_b.tolist() == d["point_b"]


# ---------------------------------------------------------------- one state against the CLI

@pytest.mark.parametrize("q", [HOME, FOLDED, None, np.radians([40, -60, 30, 90, -45, 10])],
                         ids=["home", "folded", "default", "other"])
def test_check_equals_the_cli(cm, q):
    s = cm.check(q)
    args = [] if q is None else [joints_arg(q)]
    code, out = cli_collisions(*args, "--json")
    assert s.to_json() == out
    d = json.loads(out)
    assert code == (1 if s.in_collision else 0) and s.in_collision == d["in_collision"]
    assert s.min_distance == d["min_distance"]
    assert_pair_equal(s.closest, d["closest"])
    if d["first_collision"] is None:
        assert s.first_collision is None
    else:
        f = d["first_collision"]
        assert (s.first_collision.group_a, s.first_collision.group_b) == (f["group_a"], f["group_b"])
        assert s.first_collision.depth == f["depth"] and s.first_collision.point_a.tolist() == f["point"]
    assert s.q.tolist() == d["joints"]["values"] and cm.joint_names == d["joints"]["names"]
    assert s.to_dict() == d
    assert s.summary_text() == cli_collisions(*args)[1]


def test_the_folded_arm_is_in_collision_with_its_pair(cm):
    s = cm.check(FOLDED)
    assert s and s.in_collision and s.min_distance < 0
    assert (s.first_collision.group_a, s.first_collision.group_b) == ("base", "link_4")
    assert "in_collision: yes\nfirst collision: base - link_4" in s.summary_text()
    free = cm.check(HOME)
    assert not free and free.min_distance > 0 and free.first_collision is None
    assert free.to_dict()["pairs_checked"] == 15 and free.to_dict()["acm"]["source"] == "adjacent links"
    # without distances: the first pair only
    quick = cm.check(FOLDED, distance=False)
    assert quick.in_collision and quick.closest is None and math.isnan(quick.min_distance)
    assert (quick.first_collision.group_a, quick.first_collision.group_b) == ("base", "link_4")


def test_the_pair_distance_is_the_closest_pair(cm):
    s = cm.check(HOME)
    p = cm.pair_distance(HOME, s.closest.body_a, s.closest.body_b)
    assert (p.group_a, p.group_b) == (s.closest.group_a, s.closest.group_b)
    assert p.distance == pytest.approx(s.min_distance, abs=1e-12)


def test_the_model_says_what_it_holds(cm):
    assert cm.robot_name == "kr16ks" and cm.source == KR16
    assert cm.joint_names == ["a1", "a2", "a3", "a4", "a5", "a6"]
    assert cm.joint_limits.shape == (6, 2) and np.all(cm.joint_limits[:, 0] < cm.joint_limits[:, 1])
    assert sorted(cm.groups) == ["base"] + [f"link_{i}" for i in range(1, 7)] and len(cm.bodies) >= len(cm.groups)
    b = cm.bodies[0]
    assert b["group"] == cm.groups[0] and b["origin"].shape == (4, 4) and b["kind"] == "cylinder"
    assert b["element"] == f"{KR16}: link '{b['group']}' <collision> 1" and b["mesh_file"] == ""
    assert np.array_equal(cm.default_state(), np.clip(np.zeros(6), cm.joint_limits[:, 0], cm.joint_limits[:, 1]))
    assert "kr16ks" in repr(cm)


# ---------------------------------------------------------------- the matrix and SRDF against the CLI

def test_compute_acm_equals_the_clis_srdf(cm, tmp_path):
    out = tmp_path / "kr16ks.srdf"
    code, stdout = cli_collisions("--samples=300", "--seed=7", "--threads=2", "--srdf", out, "--json")
    acm = collision.compute_acm(cm, samples=300, seed=7, threads=1)
    assert collision.to_srdf(acm, cm.robot_name) == out.read_text(encoding="utf-8")
    assert acm.source == "computed from 300 states, seed 7"
    assert cm.check(None, acm).to_json() == stdout
    assert acm.count("Adjacent") == len(collision.adjacent_pairs(cm)) == 6
    assert acm.reason("link_6", "link_5") == "Adjacent"
    assert len(acm) == sum(acm.count(r) for r in collision.REASONS)
    # the threads do not change it
    assert collision.compute_acm(cm, samples=300, seed=7, threads=2) == acm


def test_read_srdf_equals_the_clis_acm(cm, tmp_path):
    path = tmp_path / "m.srdf"
    acm = collision.compute_acm(cm, samples=200)
    path.write_text(collision.to_srdf(acm, "kr16ks"), encoding="utf-8")
    read = collision.read_srdf(str(path), cm)
    assert read == acm and read.source == f"SRDF {path}"
    for q in (HOME, FOLDED):
        assert cm.check(q, read).to_json() == cli_collisions(joints_arg(q), "--acm", path, "--json")[1]
    assert collision.read_srdf(path, cm) == acm  # os.PathLike


def test_the_srdf_round_trip(cm):
    acm = collision.compute_acm(cm, samples=200)
    acm.disable("link_1", "link_6")  # (already disabled pairs keep their reason)
    acm.enable("base", "link_1")
    acm.disable("base", "link_1", "User")
    text = collision.to_srdf(acm, "kr16ks")
    back = collision.parse_srdf(text, cm, source="mem.srdf")
    assert back.pairs() == acm.pairs() and back == acm and back.source == "SRDF mem.srdf"
    assert back.reason("link_1", "base") == "User"
    assert '<disable_collisions link1="base" link2="link_1" reason="User" />' in text
    j = back.to_dict("kr16ks")
    assert j["robot"] == "kr16ks" and len(j["disabled"]) == len(back)
    # reasons MoveIt does not write are "User"
    other = collision.parse_srdf('<robot name="r"><disable_collisions link1="link_1" link2="link_3" '
                                 'reason="Because"/><group name="arm"/></robot>', cm)
    assert other.pairs() == [("link_1", "link_3", "User")]


def test_a_matrix_made_by_hand(cm):
    acm = AllowedCollisionMatrix([("link_4", "base"), ("link_3", "base", "Never")])
    assert len(acm) == 2 and ("base", "link_4") in acm and acm.allowed("link_4", "base")
    assert acm.pairs() == [("base", "link_3", "Never"), ("base", "link_4", "User")]
    assert acm.source == "user" and acm.count("Never") == 1
    copy = acm.copy()
    copy.enable("base", "link_4")
    assert len(acm) == 2 and len(copy) == 1 and copy != acm
    # the folded pair no longer checked: the adjacent pairs plus the two
    full = collision.adjacent_pairs(cm)
    for a, b, _ in acm.pairs():
        full.disable(a, b)
    s = cm.check(FOLDED, full)
    assert not (s.first_collision and {s.first_collision.group_a, s.first_collision.group_b} == {"base", "link_4"})
    assert s.to_dict()["acm"]["source"] == "adjacent links" and s.to_dict()["acm"]["disabled"] == len(full)


# ---------------------------------------------------------------- stacks

@pytest.mark.parametrize("threads", [1, 2])
def test_check_many_equals_check_per_state(cm, threads):
    q = np.vstack([random_states(cm, 150), HOME, FOLDED])
    acm = collision.compute_acm(cm, samples=200)
    for distance in (True, False):
        r = cm.check_many(q, acm, distance=distance, threads=threads)
        assert len(r) == len(q) and r.in_collision.dtype == np.bool_ and r.closest.dtype == np.int64
        assert r.points.shape == (len(q), 2, 3) and r.groups == tuple(cm.groups)
        for i, row in enumerate(q):
            s = cm.check(row, acm, distance=distance)
            assert r.in_collision[i] == s.in_collision
            f = s.first_collision
            assert r.pair_names(i, "first_collision") == (None if f is None else (f.group_a, f.group_b))
            if not distance:
                assert math.isnan(r.min_distance[i]) and r.pair_names(i) is None
                continue
            assert r.min_distance[i] == s.min_distance
            assert r.pair_names(i) == (s.closest.group_a, s.closest.group_b)
            assert r.points[i, 0].tolist() == s.closest.point_a.tolist()
            assert r.points[i, 1].tolist() == s.closest.point_b.tolist()
        assert r.in_collision.any() and not r.in_collision.all()


def test_check_many_of_no_state_and_of_other_dtypes(cm):
    r = cm.check_many(np.zeros((0, 6)))
    assert len(r) == 0 and r.closest.shape == (0, 2)
    q = np.zeros((3, 6), dtype=np.int32)
    assert cm.check_many(q).min_distance.tolist() == [cm.check(np.zeros(6)).min_distance] * 3
    strided = np.repeat(random_states(cm, 5), 2, axis=1)[:, ::2]  # a non-contiguous view
    assert np.array_equal(cm.check_many(strided).min_distance, cm.check_many(strided.copy()).min_distance)


def test_check_many_releases_the_gil(cm):
    n = 2000
    while True:
        q = random_states(cm, n)
        inside, seconds, r = runs_without_gil(lambda: cm.check_many(q, threads=1))
        if seconds >= 0.2 or n >= 1_000_000:
            break
        n *= 2
    assert len(r) == n and seconds >= 0.2, seconds
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_compute_acm_releases_the_gil(cm):
    samples = 2000
    while True:
        inside, seconds, acm = runs_without_gil(lambda: collision.compute_acm(cm, samples=samples, threads=1))
        if seconds >= 0.2 or samples >= 10_000_000:
            break
        samples *= 2
    assert len(acm) > 0 and seconds >= 0.2, seconds
    assert inside >= 5, f"no other thread ran during {seconds:.2f} s"


def test_ctrl_c_stops_a_stack():
    setup = ("from kuka_kdl import collision\nimport numpy as np\n"
             "cm = collision.CollisionModel.from_model('kr16ks')\n"
             "q = np.tile(np.radians([0, -90, 90, 0, 0, 0]), (600_000, 1))")  # ~10 s on one core
    delay = interrupt_delay("cm.check_many(q, threads=1)", setup=setup, after=0.5)
    assert delay < 0.5, f"the KeyboardInterrupt came {delay:.2f} s after the signal"


# ---------------------------------------------------------------- tools and cell objects

def test_tools_and_objects(cm):
    robot = kuka_kdl.load_model("kr16ks")
    m = CollisionModel.from_model(robot)
    torch = np.eye(4)
    torch[2, 3] = 0.15  # a 0.3 m torch along tool0's z, from the flange out
    m.attach("tool0", "torch", Geometry.cylinder(0.02, 0.3), torch)
    floor = np.eye(4)
    floor[2, 3] = -0.01
    m.add_object("floor", Geometry.half_space(), floor)
    down = np.radians([0, -60, 100, 0, 50, 0])  # the torch pointing down
    tip = robot.chain().fk(down) @ torch @ [0, 0, 0.15, 1]
    table = np.eye(4)
    table[:3, 3] = tip[:3] - [0, 0, 0.2 - 0.03]  # its top 3 cm above the torch's tip
    m.add_object("table", Geometry.box(0.6, 0.6, 0.4), table)
    assert m.groups == cm.groups + ["torch", "floor", "table"] and len(m.bodies) == len(cm.bodies) + 3
    assert m.is_object("table") and not m.is_object("torch") and not cm.is_object("base")
    adj = collision.adjacent_pairs(m)  # (tool0 has no geometry: the torch is adjacent to link_6)
    assert adj.reason("link_6", "torch") == "Adjacent" and not adj.allowed("table", "torch")
    home = m.check(HOME)
    assert not home and home.min_distance == pytest.approx(0.01) and home.to_dict()["pairs_checked"] > 15
    assert (home.closest.group_a, home.closest.group_b) == ("base", "floor")
    s = m.check(down)
    assert s.in_collision and (s.first_collision.group_a, s.first_collision.group_b) == ("table", "torch")
    assert s.min_distance == pytest.approx(-0.03, abs=1e-9) and s.closest.depth == pytest.approx(0.03, abs=1e-9)
    r = m.check_many(np.vstack([HOME, down]), threads=2)
    assert r.in_collision.tolist() == [False, True] and r.pair_names(1, "first_collision") == ("table", "torch")
    # the objects are not checked against each other, nor in the computed matrix
    assert not any({"table", "floor"} & set(p[:2]) for p in collision.compute_acm(m, samples=100).pairs())
    assert "table" not in json.dumps(cm.check(down).to_dict())  # the model it was copied from is unchanged


def test_links_and_tools_are_where_the_fk_puts_them():
    """A small sphere on each moving link (and tool0) against one fixed at Chain.fk's position of that link."""
    robot = kuka_kdl.load_model("kr16ks")
    q = np.radians([10, -30, 60, 20, 60, 30])
    m = CollisionModel.from_model(robot)
    links = ["link_1", "link_2", "link_3", "link_4", "link_5", "link_6", "tool0"]
    for link in links:
        m.attach(link, "probe_" + link, Geometry.sphere(0.01))
    for link in links:
        chain = robot.chain("base_link", link)
        probe = CollisionModel.from_model(robot)
        probe.attach(link, "probe", Geometry.sphere(0.01))
        at = np.eye(4)
        at[:3, 3] = chain.fk(q[:chain.dof])[:3, 3]
        probe.add_object("at_fk", Geometry.sphere(0.01), at)
        n = len(probe.bodies)
        assert probe.pair_distance(q, n - 2, n - 1).distance == pytest.approx(-0.02, abs=1e-9), link
        b = [i for i, body in enumerate(m.bodies) if body["group"] == "probe_" + link][0]
        p = m.pair_distance(q, b, 0)  # seven tools attached one after the other: each on its link
        assert p.distance == pytest.approx(probe.pair_distance(q, n - 2, 0).distance, abs=1e-12), link


def test_a_mesh_from_triangles_and_from_a_file(cm, tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float) * 0.2
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    tet = Geometry.triangles(v, t)
    assert tet.kind == "mesh" and tet.triangle_count == 4
    stl = tmp_path / "tet.stl"
    lines = ["solid tet"]
    for tri in t:
        lines += ["facet normal 0 0 0", "outer loop", *(f"vertex {x} {y} {z}" for x, y, z in v[tri]), "endloop",
                  "endfacet"]
    stl.write_text("\n".join(lines + ["endsolid tet"]) + "\n")
    g = Geometry.mesh(stl)
    assert g.triangle_count == 4 and g.mesh_file == str(stl) and "4 triangles" in repr(g)
    m = CollisionModel.from_model("kr16ks")
    pose = np.eye(4)
    pose[:3, 3] = (0.6, 0, 0.8)
    m.add_object("tet", g, pose)
    assert "tet" in m.groups and m.check(HOME).to_dict()["pairs_checked"] > 15


# ---------------------------------------------------------------- bad input

def write_urdf(tmp_path, collision_xml, name="m.urdf"):
    path = tmp_path / name
    path.write_text(f'<robot name="m"><link name="a"><collision>{collision_xml}</collision></link></robot>')
    return path


def test_bad_urdf_collisions_are_collision_errors_naming_the_element(tmp_path):
    missing = write_urdf(tmp_path, '<geometry><mesh filename="gone.stl"/></geometry>')
    with pytest.raises(kuka_kdl.CollisionError, match=r"link 'a' <collision> 1: mesh 'gone.stl' is not found "
                                                      r"beside the URDF") as e:
        CollisionModel.from_model(str(missing))
    assert isinstance(e.value, kuka_kdl.InputError) and isinstance(e.value, ValueError)
    assert e.value.where.endswith("link 'a' <collision> 1")
    assert collision.CollisionError is kuka_kdl.CollisionError
    zero = write_urdf(tmp_path, '<geometry><box size="0 0.1 0.1"/></geometry>', "zero.urdf")
    with pytest.raises(kuka_kdl.CollisionError, match=r"link 'a' <collision> 1: box size 0 0.1 0.1"):
        CollisionModel.from_model(str(zero))
    bad_mesh = tmp_path / "bad.stl"
    bad_mesh.write_text("solid x\nendsolid x\n")
    with pytest.raises(kuka_kdl.CollisionError, match=r"link 'a' <collision> 1: mesh 'bad.stl'"):
        CollisionModel.from_model(str(write_urdf(tmp_path, '<geometry><mesh filename="bad.stl"/></geometry>', "b.urdf")))
    with pytest.raises(kuka_kdl.CollisionError, match="gone.stl"):
        Geometry.mesh(tmp_path / "gone.stl")
    with pytest.raises(kuka_kdl.CollisionError, match="only STL and DAE"):
        Geometry.mesh(missing)


def test_bad_shapes_and_poses_are_value_errors_naming_them(cm):
    m = CollisionModel.from_model("kr16ks")
    with pytest.raises(ValueError, match=r"Geometry.box: box size 0 0.1 0.1: every edge must be"):
        Geometry.box(0, 0.1, 0.1)
    with pytest.raises(ValueError, match=r"Geometry.sphere: sphere radius nan"):
        Geometry.sphere(float("nan"))
    with pytest.raises(ValueError, match=r"Geometry.cylinder: cylinder radius -1"):
        Geometry.cylinder(-1, 1)
    with pytest.raises(TypeError, match=r"Geometry.box: y: expected a number, got str"):
        Geometry.box(1, "1", 1)
    with pytest.raises(ValueError, match=r"triangles: row 0 has vertex index 7"):
        Geometry.triangles(np.zeros((3, 3)), [[0, 1, 7]])
    with pytest.raises(TypeError, match=r"triangles: expected an array of integers"):
        Geometry.triangles(np.zeros((3, 3)), [[0.0, 1.0, 2.0]])
    nan = np.eye(4)
    nan[0, 3] = np.nan
    with pytest.raises(ValueError, match=r"CollisionModel.attach: tool 'torch': the origin is not finite"):
        m.attach("link_6", "torch", Geometry.sphere(0.05), nan)
    with pytest.raises(ValueError, match=r"CollisionModel.add_object: object 'o': the pose is not finite"):
        m.add_object("o", Geometry.sphere(0.05), nan)
    with pytest.raises(ValueError, match=r"attach: origin: the rotation part of the 4x4 matrix is not a rotation"):
        m.attach("link_6", "torch", Geometry.sphere(0.05), np.diag([2.0, 1, 1, 1]))
    with pytest.raises(ValueError, match=r"attach: origin: expected a 4x4"):
        m.attach("link_6", "torch", Geometry.sphere(0.05), np.eye(3))
    with pytest.raises(ValueError, match=r"tool 'torch': no link 'link_9'"):
        m.attach("link_9", "torch", Geometry.sphere(0.05))
    with pytest.raises(ValueError, match=r"tool 'link_2': the name is already a link"):
        m.attach("link_6", "link_2", Geometry.sphere(0.05))
    with pytest.raises(ValueError, match=r"a half-space can only be a cell object"):
        m.attach("link_6", "floor", Geometry.half_space())
    with pytest.raises(TypeError, match=r"attach: geometry: expected a Geometry, got float"):
        m.attach("link_6", "torch", 0.05)
    assert m.groups == cm.groups  # nothing was added


def test_bad_states_are_value_and_type_errors_naming_the_argument(cm):
    with pytest.raises(ValueError, match=r"CollisionModel.check: q: expected 6 joint values, shape \(6,\), got "
                                         r"shape \(5,\)"):
        cm.check(np.zeros(5))
    q = np.zeros(6)
    q[2] = np.nan
    with pytest.raises(ValueError, match=r"CollisionModel.check: q: joint 'a3' is not finite \(nan\)"):
        cm.check(q)
    with pytest.raises(TypeError, match=r"CollisionModel.check: q: expected an array of numbers"):
        cm.check(["a"] * 6)
    stack = np.zeros((4, 6))
    stack[3, 1] = np.inf
    with pytest.raises(ValueError, match=r"check_many: q: row 3, joint 'a2' is not finite \(inf\)"):
        cm.check_many(stack)
    with pytest.raises(ValueError, match=r"check_many: q: expected rows of 6 joint values \(N, 6\), got shape \(6,\)"):
        cm.check_many(np.zeros(6))
    with pytest.raises(ValueError, match=r"got shape \(2, 5\)"):
        cm.check_many(np.zeros((2, 5)))
    with pytest.raises(TypeError, match=r"check_many: q: expected an array of numbers, got an array of dtype complex"):
        cm.check_many(np.zeros((2, 6), dtype=complex))
    with pytest.raises(TypeError, match=r"check_many: q: expected an array of numbers, got NoneType"):
        cm.check_many(None)
    with pytest.raises(ValueError, match=r"check_many: threads: must be in 0..1024, got -1"):
        cm.check_many(np.zeros((1, 6)), threads=-1)
    with pytest.raises(TypeError, match=r"check_many: threads: expected an int, got str"):
        cm.check_many(np.zeros((1, 6)), threads="2")
    with pytest.raises(TypeError, match=r"check: acm: expected an AllowedCollisionMatrix or None, got dict"):
        cm.check(HOME, {})
    with pytest.raises(TypeError, match=r"check: distance: expected a bool, got int"):
        cm.check(HOME, distance=1)
    with pytest.raises(ValueError, match=r"pair_distance: body_a and body_b must be two different bodies"):
        cm.pair_distance(HOME, 0, 0)
    with pytest.raises(ValueError, match=r"pair_distance: body_b: must be in 0\.\."):
        cm.pair_distance(HOME, 0, 10_000)


def test_bad_srdf_is_a_collision_error_naming_the_element(cm, tmp_path):
    bad = '<robot name="kr16ks">\n  <disable_collisions link1="link_1" link2="arm"/>\n</robot>\n'
    with pytest.raises(kuka_kdl.CollisionError,
                       match=r"bad.srdf: <disable_collisions> \(line 2\): 'arm' is not a link of robot 'kr16ks'") as e:
        collision.parse_srdf(bad, cm, source="bad.srdf")
    assert e.value.where == "bad.srdf: <disable_collisions> (line 2)"
    path = tmp_path / "bad.srdf"
    path.write_text(bad)
    with pytest.raises(kuka_kdl.CollisionError, match=r"'arm' is not a link"):
        collision.read_srdf(path, cm)
    with pytest.raises(kuka_kdl.CollisionError, match=r"<string>: not well-formed XML"):
        collision.parse_srdf("<robot", cm)
    with pytest.raises(kuka_kdl.CollisionError, match=r"the root element is not <robot>"):
        collision.parse_srdf("<srdf/>", cm)
    with pytest.raises(kuka_kdl.CollisionError, match=r"link1 and link2 are required"):
        collision.parse_srdf('<robot><disable_collisions link1="base"/></robot>', cm)
    with pytest.raises(kuka_kdl.CollisionError):
        collision.read_srdf(tmp_path / "none.srdf", cm)
    with pytest.raises(TypeError, match=r"parse_srdf: model: expected a CollisionModel, got str"):
        collision.parse_srdf(bad, "kr16ks")


def test_bad_matrix_arguments(cm):
    acm = AllowedCollisionMatrix()
    with pytest.raises(ValueError, match=r"disable: reason: expected 'Adjacent', 'Default', 'Always', 'Never' or "
                                         r"'User', got 'Bogus'"):
        acm.disable("a", "b", "Bogus")
    with pytest.raises(TypeError, match=r"AllowedCollisionMatrix.disable: b: expected a str, got int"):
        acm.disable("a", 2)
    with pytest.raises(ValueError, match=r"compute_acm: samples: must be in 1..100000000, got 0"):
        collision.compute_acm(cm, samples=0)
    with pytest.raises(ValueError, match=r"compute_acm: always_fraction: must be in \(0, 1\], got 0.0"):
        collision.compute_acm(cm, samples=10, always_fraction=0)
    with pytest.raises(ValueError, match=r"compute_acm: seed: must be in 0\.\."):
        collision.compute_acm(cm, samples=10, seed=-1)
    with pytest.raises(TypeError, match=r"to_srdf: robot_name: expected a str, got NoneType"):
        collision.to_srdf(acm, None)
    with pytest.raises(TypeError, match=r"from_model: model: expected a kuka_kdl.RobotModel"):
        CollisionModel.from_model(3)
    with pytest.raises(TypeError, match=r"from_model: package_paths: expected a list of paths"):
        CollisionModel.from_model("kr16ks", "/opt/ros")


def test_no_leak_over_many_calls(cm):
    q = random_states(cm, 8)
    acm = collision.compute_acm(cm, samples=50)
    text = collision.to_srdf(acm, "kr16ks")

    def calls(k):
        for i in range(k):
            s = cm.check(q[i % 8], acm)
            s.to_json(), s.summary_text()
            cm.check_many(q, acm, threads=1)
            collision.parse_srdf(text, cm)

    calls(20)
    grown = traced_growth(calls, 300)
    assert grown < 100_000, f"{grown} bytes more after 300 rounds"


def test_the_stubs_match():
    assert stub_mismatches(collision) == []
