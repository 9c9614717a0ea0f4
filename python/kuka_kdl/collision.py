"""Collision checking of a robot (collision::CollisionModel: FCL on the KDL tree), as ``kuka-kdl collisions``:
every link's URDF <collision> shapes posed by the forward kinematics, tools attached to links and objects
fixed in the cell; in collision or not, the least signed distance with its pair and points; stacks of states
on all cores; the allowed-collision matrix (the pairs not checked) computed as MoveIt's Setup Assistant does,
and read and written as SRDF (docs/python.md, "Collisions").

``CollisionModel.check()`` returns a StateCheck whose ``to_json()`` is byte for byte what ``kuka-kdl
collisions MODEL -q ... --json`` prints for the same robot file and matrix (the JSON's "model" field is the
path); ``summary_text()`` is the CLI's text. Distances are in metres, signed: negative is a penetration depth.
"""
import os as _os

import numpy as _np

from . import _kuka_kdl, _report

_c = _kuka_kdl._collision

#: Bad collision input (kuka_kdl.CollisionError, a kuka_kdl.InputError): a mesh, a URDF <collision> or an SRDF.
CollisionError = _kuka_kdl.CollisionError

__all__ = ["CollisionModel", "Geometry", "AllowedCollisionMatrix", "StateCheck", "StateChecks", "Pair",
           "CollisionError", "adjacent_pairs", "compute_acm", "to_srdf", "parse_srdf", "read_srdf", "REASONS",
           "DEFAULT_SAMPLES", "DEFAULT_SEED", "DEFAULT_ALWAYS_FRACTION"]

#: Why a pair is not checked, as SRDF names it (collision::AcmReason).
REASONS = ("Adjacent", "Default", "Always", "Never", "User")
#: compute_acm's defaults (collision::AcmOptions, the CLI's --samples and --seed).
DEFAULT_SAMPLES = int(_c.DEFAULT_SAMPLES)
DEFAULT_SEED = int(_c.DEFAULT_SEED)
DEFAULT_ALWAYS_FRACTION = float(_c.DEFAULT_ALWAYS_FRACTION)

_IDENTITY = _np.eye(4)


def _number(value, what, fn):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise TypeError(f"{fn}: {what}: expected a number, got {type(value).__name__}")
    return float(value)


def _str(value, what, fn):
    if not isinstance(value, str):
        raise TypeError(f"{fn}: {what}: expected a str, got {type(value).__name__}")
    return value


def _bool(value, what, fn):
    if not isinstance(value, (bool, _np.bool_)):
        raise TypeError(f"{fn}: {what}: expected a bool, got {type(value).__name__}")
    return bool(value)


def _instance(value, cls, what, fn, none=False):
    if (none and value is None) or isinstance(value, cls):
        return value
    raise TypeError(f"{fn}: {what}: expected a{'n' if cls.__name__[0] in 'AEIOU' else ''} {cls.__name__}"
                    f"{' or None' if none else ''}, got {type(value).__name__}")


def _acm(acm, fn):
    return None if _instance(acm, AllowedCollisionMatrix, "acm", fn, none=True) is None else acm._native


class Geometry:
    """A collision shape in its own frame (collision::Geometry), checked when made (ValueError naming the
    constructor: a size that is not finite and > 0). A box is centred with its edges along the axes, a cylinder
    centred with its axis along z, a half-space the solid z <= 0 of its frame (a floor; cell objects only).
    Attributes: kind ('box', 'sphere', 'cylinder', 'mesh', 'half_space'), size (box edges), radius, length,
    mesh_file, triangle_count (m)."""

    __slots__ = ("_native",)

    def __init__(self, native):
        self._native = native  # (made by the constructors below, not by callers)

    @classmethod
    def box(cls, x, y, z):
        """A box of edges x, y, z (m)."""
        fn = "Geometry.box"
        return cls(_c.Geometry.box(_number(x, "x", fn), _number(y, "y", fn), _number(z, "z", fn)))

    @classmethod
    def sphere(cls, radius):
        """A sphere (m)."""
        return cls(_c.Geometry.sphere(_number(radius, "radius", "Geometry.sphere")))

    @classmethod
    def cylinder(cls, radius, length):
        """A cylinder along z (m)."""
        fn = "Geometry.cylinder"
        return cls(_c.Geometry.cylinder(_number(radius, "radius", fn), _number(length, "length", fn)))

    @classmethod
    def half_space(cls):
        """The half-space z <= 0 of its frame (a floor whose top is the frame's xy plane)."""
        return cls(_c.Geometry.half_space())

    @classmethod
    def mesh(cls, path):
        """The triangles of an STL or COLLADA (.dae) file (collision::readMesh; in metres, Z up). Raises
        kuka_kdl.CollisionError naming the file (not found, unreadable, another format, no triangle)."""
        return cls(_c.Geometry.mesh(path))

    @classmethod
    def triangles(cls, vertices, triangles):
        """A mesh from vertices (V, 3) m and triangles (T, 3) integer vertex indices."""
        return cls(_c.Geometry.triangles(vertices, triangles))

    kind = property(lambda self: self._native.kind)
    size = property(lambda self: self._native.size, doc="a box's edges (m)")
    radius = property(lambda self: self._native.radius, doc="a sphere's or cylinder's radius (m)")
    length = property(lambda self: self._native.length, doc="a cylinder's length (m)")
    mesh_file = property(lambda self: self._native.mesh_file, doc="the file a mesh was read from ('' if none)")
    triangle_count = property(lambda self: self._native.triangle_count, doc="a mesh's triangles")

    def __repr__(self):
        k = self.kind
        if k == "box":
            return f"Geometry.box{self.size!r}"
        if k == "sphere":
            return f"Geometry.sphere({self.radius!r})"
        if k == "cylinder":
            return f"Geometry.cylinder({self.radius!r}, {self.length!r})"
        if k == "mesh":
            return f"Geometry.mesh({self.mesh_file!r}, {self.triangle_count} triangles)"
        return "Geometry.half_space()"


class Pair:
    """A pair of groups in one state (collision::PairDistance): group_a < group_b (byte order), body_a and
    body_b their bodies (indices into CollisionModel.bodies), distance (m; < 0: the penetration depth),
    point_a and point_b (3,) the closest points in the root frame (in collision: a contact point)."""

    __slots__ = ("group_a", "group_b", "body_a", "body_b", "distance", "point_a", "point_b")

    def __init__(self, d):
        for k in self.__slots__:
            setattr(self, k, d[k])

    depth = property(lambda self: -self.distance, doc="the penetration depth (m; -distance)")

    def __repr__(self):
        return f"Pair({self.group_a!r}, {self.group_b!r}, distance={self.distance!r})"


def _pair(d):
    return None if d is None else Pair(d)


class StateCheck(_report._TextReport):
    """One state checked (collision::StateCheck): in_collision; first_collision (the first pair in collision
    in group order, a Pair, or None); closest (with distances: the pair of least signed distance, or None if
    no pair is checked); min_distance (m: closest.distance, +inf if no pair is checked, NaN without
    distances); q (dof,) the state. to_json(), to_dict(), summary_text(): the CLI's reports."""

    __slots__ = ("in_collision", "min_distance", "first_collision", "closest", "q")

    def __init__(self, native):
        self._native = native
        self.in_collision = bool(native.in_collision)
        self.min_distance = float(native.min_distance)
        self.first_collision = _pair(native.first_collision)
        self.closest = _pair(native.closest)
        self.q = native.q

    def to_json(self):
        """The JSON text of ``kuka-kdl collisions --json`` (collision::stateJson)."""
        return self._native.json()

    def to_dict(self):
        """json.loads(self.to_json()) (a fresh copy)."""
        return super().to_dict()

    def summary_text(self):
        """The text of ``kuka-kdl collisions`` without --json (collision::stateText)."""
        return self._native.text()

    def __bool__(self):
        return self.in_collision

    def __repr__(self):
        c = self.closest
        near = f", closest=({c.group_a!r}, {c.group_b!r})" if c else ""
        return f"StateCheck(in_collision={self.in_collision}, min_distance={self.min_distance!r}{near})"


class StateChecks:
    """Many states checked (CollisionModel.check_many), one row per state: in_collision (N,) bool,
    min_distance (N,) float64 (m; +inf if no pair is checked, NaN without distances), closest (N, 2) int64
    the closest pair as indices into groups (group_a's, group_b's; -1 without distances), first_collision
    (N, 2) int64 the first pair in collision (-1 if none), points (N, 2, 3) float64 the closest points
    (NaN where none); groups: the model's groups."""

    __slots__ = ("groups", "in_collision", "min_distance", "closest", "first_collision", "points")

    def __init__(self, groups, d):
        self.groups = tuple(groups)
        for k in self.__slots__[1:]:
            setattr(self, k, d[k])

    def __len__(self):
        return len(self.in_collision)

    def pair_names(self, i, which="closest"):
        """(group_a, group_b) of row i's closest pair ('closest') or first pair in collision
        ('first_collision'), or None."""
        if which not in ("closest", "first_collision"):
            raise ValueError(f"StateChecks.pair_names: which: expected 'closest' or 'first_collision', got {which!r}")
        a, b = getattr(self, which)[i]
        return None if a < 0 else (self.groups[a], self.groups[b])

    def __repr__(self):
        return f"StateChecks({len(self)} states, {int(self.in_collision.sum())} in collision)"


class AllowedCollisionMatrix:
    """The pairs of groups not checked (collision::AllowedCollisionMatrix), each with its reason (REASONS).
    A pair not in the matrix is checked. len(): the disabled pairs; source: how it was made (the JSON's
    acm.source: 'adjacent links', 'SRDF FILE', 'computed from N states, seed S', 'user' for one made here)."""

    __slots__ = ("_native",)

    def __init__(self, pairs=()):
        """An empty matrix, or one with pairs: (a, b) or (a, b, reason) each."""
        self._native = _c.Acm()
        for p in pairs:
            self.disable(*p)

    @classmethod
    def _wrap(cls, native):
        m = cls.__new__(cls)
        m._native = native
        return m

    source = property(lambda self: self._native.source, doc="how it was made (the JSON's acm.source)")

    def disable(self, a, b, reason="User"):
        """Disables the pair (either order; a pair already disabled keeps its first reason)."""
        fn = "AllowedCollisionMatrix.disable"
        self._native.disable(_str(a, "a", fn), _str(b, "b", fn), _str(reason, "reason", fn))

    def enable(self, a, b):
        """Checks the pair again."""
        fn = "AllowedCollisionMatrix.enable"
        self._native.enable(_str(a, "a", fn), _str(b, "b", fn))

    def allowed(self, a, b):
        """True if the pair is disabled (a collision between the two is allowed: not checked)."""
        fn = "AllowedCollisionMatrix.allowed"
        return self._native.allowed(_str(a, "a", fn), _str(b, "b", fn))

    def reason(self, a, b):
        """The reason the pair is disabled, or None."""
        fn = "AllowedCollisionMatrix.reason"
        return self._native.reason(_str(a, "a", fn), _str(b, "b", fn))

    def pairs(self):
        """Every disabled pair as (link1, link2, reason), link1 < link2, sorted."""
        return self._native.pairs()

    def count(self, reason):
        """The pairs disabled for reason (one of REASONS)."""
        return self._native.count(_str(reason, "reason", "AllowedCollisionMatrix.count"))

    def copy(self):
        """An independent copy (with its source)."""
        return AllowedCollisionMatrix._wrap(self._native.copy())

    def to_json(self, robot_name):
        """The matrix as JSON (collision::acmJson): robot, by_reason, disabled pairs."""
        return self._native.json(_str(robot_name, "robot_name", "AllowedCollisionMatrix.to_json"))

    def to_dict(self, robot_name):
        """json.loads(self.to_json(robot_name))."""
        import json
        return json.loads(self.to_json(robot_name))

    def __len__(self):
        return self._native.size()

    def __contains__(self, pair):
        a, b = pair
        return self.allowed(a, b) and a != b

    def __eq__(self, other):
        return isinstance(other, AllowedCollisionMatrix) and self.pairs() == other.pairs()

    __hash__ = None

    def __repr__(self):
        counts = ", ".join(f"{r} {self.count(r)}" for r in REASONS if self.count(r))
        return f"AllowedCollisionMatrix({len(self)} pairs disabled{': ' + counts if counts else ''})"


def _robot(model, fn):
    if isinstance(model, _kuka_kdl.RobotModel):
        return model
    if isinstance(model, (str, _os.PathLike)):
        from . import load_model
        return load_model(model if model in ("kr16ks", "kr6") else _os.fspath(model))
    raise TypeError(f"{fn}: model: expected a kuka_kdl.RobotModel, 'kr16ks', 'kr6' or a URDF path, "
                    f"got {type(model).__name__}")


class CollisionModel:
    """A robot's collision model (collision::CollisionModel): groups are the links with collision geometry
    (tree order), the attached tools and the cell objects. Made by from_model; attach and add_object add
    groups (a copy taken by a running check is not changed). A state is one value per joint_names (rad, m)."""

    __slots__ = ("_native",)

    def __init__(self, native):
        self._native = native  # (made by from_model, not by callers)

    @classmethod
    def from_model(cls, model, package_paths=(), ros_package_path=True, *, urdf_path=None):
        """Every <collision> of every link of model (a kuka_kdl.RobotModel, 'kr16ks', 'kr6' or a URDF path).
        Meshes: relative names beside urdf_path (default: the model's file), package:// names in
        package_paths (folders, searched first) then, if ros_package_path, $ROS_PACKAGE_PATH.

        Raises kuka_kdl.CollisionError naming the link and the <collision>: a mesh that cannot be found or
        read, a shape of zero size, an origin or size that is not finite."""
        fn = "CollisionModel.from_model"
        robot = _robot(model, fn)
        if isinstance(package_paths, (str, bytes, _os.PathLike)):
            raise TypeError(f"{fn}: package_paths: expected a list of paths, got {type(package_paths).__name__}")
        return cls(_c.Model.from_model(robot, urdf_path, list(package_paths),
                                       _bool(ros_package_path, "ros_package_path", fn)))

    def attach(self, link, name, geometry, origin=None):
        """Attaches tool name to link: geometry at origin (4x4, the link's frame; None: identity). It moves
        with the link and is adjacent to it. ValueError: no such link, a name already used, a half-space, an
        origin that is not finite or not a rotation."""
        fn = "CollisionModel.attach"
        self._native.attach(_str(link, "link", fn), _str(name, "name", fn),
                            _instance(geometry, Geometry, "geometry", fn)._native,
                            _IDENTITY if origin is None else origin)

    def add_object(self, name, geometry, pose=None):
        """Adds cell object name: geometry at pose (4x4, the root link's frame; None: identity). Cell objects
        are not checked against each other. ValueError: a name already used, a pose not finite or not a
        rotation."""
        fn = "CollisionModel.add_object"
        self._native.add_object(_str(name, "name", fn), _instance(geometry, Geometry, "geometry", fn)._native,
                                _IDENTITY if pose is None else pose)

    robot_name = property(lambda self: self._native.robot_name, doc="the <robot name>")
    source = property(lambda self: self._native.source, doc="the model's URDF file")
    groups = property(lambda self: self._native.groups, doc="links with geometry (tree order), tools, objects")
    joint_names = property(lambda self: self._native.joint_names, doc="the moving joints, in a state's order")
    joint_limits = property(lambda self: self._native.joint_limits, doc="(dof, 2) lower, upper (+-inf if none)")
    links_without_collision = property(lambda self: self._native.links_without_collision,
                                       doc="moving links that have visuals but no collision geometry")
    bodies = property(lambda self: self._native.bodies(),
                      doc="every shape (dicts: group, link, origin (4x4), kind, element, mesh_file)")

    def is_object(self, group):
        """Whether group is a cell object."""
        return self._native.is_object(_str(group, "group", "CollisionModel.is_object"))

    def default_state(self):
        """The CLI's default state: every joint at 0, or its nearest limit (dof,)."""
        lim = self.joint_limits
        return _np.clip(_np.zeros(len(lim)), lim[:, 0], lim[:, 1])

    def check(self, q=None, acm=None, distance=True):
        """Checks state q ((dof,); None: default_state()) with acm (an AllowedCollisionMatrix; None: the
        adjacent pairs, as the CLI without --acm): a StateCheck. distance=False stops at the first pair in
        collision (no closest pair; min_distance NaN). ValueError for q of another shape or not finite."""
        fn = "CollisionModel.check"
        q = self.default_state() if q is None else q
        return StateCheck(self._native.check(q, _acm(acm, fn), _bool(distance, "distance", fn)))

    def check_many(self, q, acm=None, distance=True, threads=0):
        """check() of every row of q (N, dof) on threads workers (0: all cores), with the GIL released:
        a StateChecks of numpy arrays; the results do not depend on threads. ValueError for another shape
        or a value that is not finite (naming the row and joint), TypeError for q not numbers."""
        fn = "CollisionModel.check_many"
        return StateChecks(self.groups, self._native.check_many(q, _acm(acm, fn), _bool(distance, "distance", fn),
                                                                threads))

    def pair_distance(self, q, body_a, body_b):
        """The signed distance of two bodies (indices into bodies) in state q, with the points: a Pair."""
        return Pair(self._native.pair_distance(q, body_a, body_b))

    def __repr__(self):
        return (f"CollisionModel({self.robot_name!r}, {len(self.groups)} groups, {len(self.bodies)} bodies, "
                f"{len(self.joint_names)} joints)")


def _model(model, fn):
    return _instance(model, CollisionModel, "model", fn)._native


def adjacent_pairs(model):
    """The pairs joined by a joint (collision::adjacentPairs): parent and child link (through links without
    collision geometry), a tool and its link; the matrix check() uses when given none."""
    return AllowedCollisionMatrix._wrap(_c.adjacent_pairs(_model(model, "adjacent_pairs")))


def compute_acm(model, samples=DEFAULT_SAMPLES, seed=DEFAULT_SEED, threads=0, *,
                always_fraction=DEFAULT_ALWAYS_FRACTION):
    """The matrix as MoveIt's Setup Assistant computes it (collision::computeAcm; the CLI's --srdf): the
    adjacent pairs, the pairs in collision at the default state ('Default'), and over samples random states
    (a function of seed only, not of threads) the pairs in collision in at least always_fraction of them
    ('Always') and in none ('Never'). Cell objects are left out. Runs with the GIL released (threads: 0 = all
    cores); Ctrl-C is seen when it returns. ValueError for samples outside 1..1e8 or always_fraction outside
    (0, 1]."""
    fn = "compute_acm"
    return AllowedCollisionMatrix._wrap(
        _c.compute_acm(_model(model, fn), samples, seed, _number(always_fraction, "always_fraction", fn), threads))


def to_srdf(acm, robot_name):
    """The matrix as an SRDF document (collision::toSrdf): <robot name=robot_name> with one
    <disable_collisions link1 link2 reason/> per pair; what ``kuka-kdl collisions --srdf OUT`` writes."""
    fn = "to_srdf"
    return _instance(acm, AllowedCollisionMatrix, "acm", fn)._native.srdf(_str(robot_name, "robot_name", fn))


def parse_srdf(text, model, source="<string>"):
    """The <disable_collisions> of SRDF text (collision::parseSrdf; other elements are ignored), every link
    checked against model's groups and links. Raises kuka_kdl.CollisionError naming source and the element's
    line: not well-formed XML, no <robot> root, no link1/link2, a link the model does not have."""
    fn = "parse_srdf"
    return AllowedCollisionMatrix._wrap(
        _c.parse_srdf(_str(text, "text", fn), _model(model, fn), _str(source, "source", fn)))


def read_srdf(path, model):
    """parse_srdf of the file at path (str, bytes or os.PathLike; the CLI's --acm FILE). Raises
    kuka_kdl.CollisionError (also for a file that cannot be read)."""
    return AllowedCollisionMatrix._wrap(_c.read_srdf(path, _model(model, "read_srdf")))
