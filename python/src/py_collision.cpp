// kuka_kdl._kuka_kdl._collision: the collision model of a robot (collision::CollisionModel, FCL on the KDL
// tree) with its shapes, tools and cell objects; one state checked into an object whose text and JSON are
// the CLI's (collision::stateText, stateJson: `kuka-kdl collisions`); stacks of states checked with the GIL
// released into numpy arrays (Ctrl-C between chunks); the allowed-collision matrix, computed with the GIL
// released, and SRDF in and out. The Pythonic layer is python/kuka_kdl/collision.py.
#include "bindings.hpp"
#include "path_argument.hpp"

#include <kuka_kdl/collision/collision_report.hpp>
#include <kuka_kdl/ik/ik_solution.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;
namespace kc = kuka_kdl::collision;

// States per release of the GIL, between which Ctrl-C is handled: ~25 ms of distance queries on one core.
constexpr std::size_t kChunk = 1024;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct PyGeometry {
  kc::Geometry geometry;
};

/// A matrix and how it was made (the JSON's acm.source: "adjacent links", "SRDF FILE", "computed from ...").
struct PyAcm {
  kc::AllowedCollisionMatrix acm;
  std::string source = "user";
};

struct PyCollisionModel {
  kc::CollisionModel model;  // attach() and addObject() copy on write: a copy taken for a call stays as it was
  std::string source;        // the URDF (the JSON's "model")
  mutable std::shared_ptr<const PyAcm> adjacent;  // adjacentPairs, made on first use; reset by attach, add_object

  std::shared_ptr<const PyAcm> adjacentPairs() const {
    if (!adjacent) adjacent = std::make_shared<const PyAcm>(PyAcm{kc::adjacentPairs(model), "adjacent links"});
    return adjacent;
  }
  unsigned dof() const { return static_cast<unsigned>(model.jointNames().size()); }
};

/// One checked state with what its reports need.
struct PyState {
  kc::CollisionModel model;
  std::shared_ptr<const PyAcm> acm;
  KDL::JntArray q;
  kc::StateCheck check;
  std::string source;
  kc::StateReportInputs inputs() const { return {source, acm->source, false}; }
};

std::string typeName(py::handle o) {
  return py::str(o.get_type().attr("__name__"));
}

// ---------------------------------------------------------------- arguments

kc::AcmReason reasonArgument(const std::string& text, const std::string& what) {
  for (const kc::AcmReason r : {kc::AcmReason::adjacent, kc::AcmReason::default_state, kc::AcmReason::always,
                                kc::AcmReason::never, kc::AcmReason::user})
    if (text == kc::toString(r)) return r;
  raiseText(what + ": expected 'Adjacent', 'Default', 'Always', 'Never' or 'User', got '" + text + "'");
}

// A pose of a tool or an object: a 4x4 matrix whose rotation is a rotation (finite values are left to the
// library, whose message names the tool or object).
KDL::Frame poseArgument(py::handle obj, const std::string& what) {
  const KDL::Frame f = toFrame(obj, what);
  bool finite = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(f.M(i, j)) && std::isfinite(f.p(i));
  const ik::RotationCheck r = ik::checkRotation(f.M);
  if (finite && (!(r.orthonormality_error <= 1e-6) || !(r.det > 0)))
    raiseText(what + ": the rotation part of the 4x4 matrix is not a rotation (orthonormal to 1e-6, det +1)");
  return f;
}

// The first value of \p n rows of dof values that is not finite, as a ValueError naming the row and joint.
void requireFinite(const kc::CollisionModel& m, const double* q, std::size_t n, bool batch, const std::string& what) {
  const std::size_t dof = m.jointNames().size();
  for (std::size_t i = 0; i < n * dof; ++i)
    if (!std::isfinite(q[i]))
      raiseText(what + ": " + (batch ? "row " + std::to_string(i / dof) + ", " : std::string()) + "joint '" +
                m.jointNames()[i % dof] + "' is not finite (" + std::string(py::repr(py::float_(q[i]))) + ")");
}

std::shared_ptr<const PyAcm> matrixOf(const PyCollisionModel& m, py::handle acm, const std::string& who) {
  if (acm.is_none()) return m.adjacentPairs();
  if (!py::isinstance<PyAcm>(acm))
    throw py::type_error(who + ": acm: expected an AllowedCollisionMatrix or None, got " + typeName(acm));
  return std::make_shared<const PyAcm>(acm.cast<const PyAcm&>());  // this call's own copy
}

// ---------------------------------------------------------------- results

py::array_t<double> vector3(const KDL::Vector& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v(i);
  return a;
}

py::object pairObject(const std::optional<kc::PairDistance>& p) {
  if (!p) return py::none();
  return py::dict("group_a"_a = messageText(p->group_a), "group_b"_a = messageText(p->group_b), "body_a"_a = p->body_a,
                  "body_b"_a = p->body_b, "distance"_a = p->distance, "point_a"_a = vector3(p->point_a),
                  "point_b"_a = vector3(p->point_b));
}

/// The arrays of check_many, written without the GIL (new arrays no other code sees yet).
struct StackArrays {
  py::array_t<bool> in_collision;
  py::array_t<double> min_distance, points;
  py::array_t<std::int64_t> closest, first;
  bool* in_collision_data;
  double *min_distance_data, *points_data;
  std::int64_t *closest_data, *first_data;

  explicit StackArrays(std::size_t n)
      : in_collision(static_cast<py::ssize_t>(n)),
        min_distance(static_cast<py::ssize_t>(n)),
        points({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{3}}),
        closest({static_cast<py::ssize_t>(n), py::ssize_t{2}}),
        first({static_cast<py::ssize_t>(n), py::ssize_t{2}}),
        in_collision_data(in_collision.mutable_data()),
        min_distance_data(min_distance.mutable_data()),
        points_data(points.mutable_data()),
        closest_data(closest.mutable_data()),
        first_data(first.mutable_data()) {}

  // (group index of group_a, of group_b), -1 for none.
  static void indices(const std::optional<kc::PairDistance>& p, const std::vector<std::int64_t>& group_of,
                      std::int64_t* out) noexcept {
    out[0] = p ? group_of[p->body_a] : -1;
    out[1] = p ? group_of[p->body_b] : -1;
  }
  void write(std::size_t i, const kc::StateCheck& c, const std::vector<std::int64_t>& group_of) noexcept {
    in_collision_data[i] = c.in_collision;
    min_distance_data[i] = c.min_distance;
    indices(c.closest, group_of, closest_data + 2 * i);
    indices(c.first_collision, group_of, first_data + 2 * i);
    for (int k = 0; k < 3; ++k) {
      points_data[6 * i + k] = c.closest ? c.closest->point_a(k) : kNan;
      points_data[6 * i + 3 + k] = c.closest ? c.closest->point_b(k) : kNan;
    }
  }
  py::dict dict() const {
    return py::dict("in_collision"_a = in_collision, "min_distance"_a = min_distance, "closest"_a = closest,
                    "first_collision"_a = first, "points"_a = points);
  }
};

// Per body, the index of its group in groups().
std::vector<std::int64_t> bodyGroups(const kc::CollisionModel& m) {
  const std::vector<std::string> groups = m.groups();
  std::vector<std::int64_t> out;
  for (const kc::Body& b : m.bodies()) out.push_back(std::find(groups.begin(), groups.end(), b.group) - groups.begin());
  return out;
}

// ---------------------------------------------------------------- the model

PyCollisionModel fromModel(const PyModel& p, py::handle urdf_path, const py::list& package_paths,
                           bool ros_package_path) {
  const char* who = "CollisionModel.from_model";
  kc::MeshOptions o;
  if (!urdf_path.is_none()) o.urdf_path = pathArgument(urdf_path, who);
  for (const py::handle path : package_paths) o.package_paths.push_back(pathArgument(path, who));
  o.ros_package_path = ros_package_path;
  const std::shared_ptr<const model::RobotModel> model = p.model;
  PyCollisionModel out;
  out.source = model->source();
  {
    py::gil_scoped_release nogil;  // (meshes are read)
    out.model = kc::CollisionModel::fromModel(*model, o);
  }
  return out;
}

// attach / add_object: the library's std::invalid_argument as a ValueError naming the method.
template <class F>
void changeModel(PyCollisionModel& m, const std::string& who, F&& change) {
  try {
    change(m.model);
  } catch (const std::invalid_argument& e) {
    raiseText(who + ": " + e.what());
  }
  m.adjacent.reset();
}

py::dict bodyDict(const kc::Body& b) {
  return py::dict("group"_a = messageText(b.group), "link"_a = messageText(b.link), "origin"_a = matrixArray(b.origin),
                  "kind"_a = kc::toString(b.geometry.kind), "element"_a = messageText(b.element),
                  "mesh_file"_a = pathObject(b.geometry.mesh_file));
}

py::array_t<double> jointLimits(const PyCollisionModel& m) {
  const auto& l = m.model.jointLimits();
  py::array_t<double> a = newDoubles({static_cast<py::ssize_t>(l.size()), 2});
  for (std::size_t i = 0; i < l.size(); ++i) {
    a.mutable_data()[2 * i] = l[i].first;
    a.mutable_data()[2 * i + 1] = l[i].second;
  }
  return a;
}

std::unique_ptr<PyState> checkOne(const PyCollisionModel& m, py::handle q, py::handle acm, bool distance) {
  const std::string who = "CollisionModel.check";
  auto s = std::make_unique<PyState>();
  s->q = toJoints(q, m.dof(), who + ": q");
  requireFinite(m.model, s->q.data.data(), 1, false, who + ": q");
  s->acm = matrixOf(m, acm, who);
  s->model = m.model;
  s->source = m.source;
  s->check = s->model.check(s->q, s->acm->acm, distance ? kc::Query::distance : kc::Query::collision);
  return s;
}

py::dict checkMany(const PyCollisionModel& m, py::handle q, py::handle acm, bool distance, py::handle threads_arg) {
  const std::string who = "CollisionModel.check_many";
  const unsigned threads = intArgument<unsigned>(threads_arg, who + ": threads", 0, 1024);
  const unsigned dof = m.dof();
  const DoubleArray rows = toDoubleArray(q, who + ": q");
  if (rows.ndim() != 2 || rows.shape(1) != static_cast<py::ssize_t>(dof))
    raiseText(who + ": q: expected rows of " + std::to_string(dof) + " joint values (N, " + std::to_string(dof) +
              "), got shape " + shapeText(rows));
  const auto n = static_cast<std::size_t>(rows.shape(0));
  requireFinite(m.model, rows.data(), n, true, who + ": q");
  const std::shared_ptr<const PyAcm> matrix = matrixOf(m, acm, who);
  const kc::CollisionModel model = m.model;  // this call's own (attach() copies on write)
  const std::vector<std::int64_t> group_of = bodyGroups(model);
  const kc::Query query = distance ? kc::Query::distance : kc::Query::collision;
  StackArrays out(n);
  std::vector<KDL::JntArray> states;
  for (std::size_t done = 0; done < n;) {
    const std::size_t end = std::min(done + kChunk, n);
    states.assign(end - done, KDL::JntArray(dof));  // (copied with the GIL: the caller's array may change)
    for (std::size_t i = done; i < end; ++i)
      for (unsigned j = 0; j < dof; ++j) states[i - done](j) = rows.data()[dof * i + j];
    {
      py::gil_scoped_release nogil;
      const std::vector<kc::StateCheck> r = model.checkMany(states, matrix->acm, query, threads);
      for (std::size_t k = 0; k < r.size(); ++k) out.write(done + k, r[k], group_of);
    }
    done = end;
    checkSignals();
  }
  return out.dict();
}

py::object pairDistance(const PyCollisionModel& m, py::handle q_arg, py::handle a, py::handle b) {
  const std::string who = "CollisionModel.pair_distance";
  const KDL::JntArray q = toJoints(q_arg, m.dof(), who + ": q");
  requireFinite(m.model, q.data.data(), 1, false, who + ": q");
  const std::size_t bodies = m.model.bodies().size();
  const auto ia = intArgument<std::size_t>(a, who + ": body_a", 0, bodies ? bodies - 1 : 0);
  const auto ib = intArgument<std::size_t>(b, who + ": body_b", 0, bodies ? bodies - 1 : 0);
  if (bodies == 0 || ia == ib) raiseText(who + ": body_a and body_b must be two different bodies");
  return pairObject(m.model.pairDistance(q, ia, ib));
}

void bindModelClass(py::module_& c) {
  py::class_<PyCollisionModel> cm(c, "Model", "A collision::CollisionModel with the URDF it was made from.");
  cm.def_static("from_model", &fromModel, "model"_a, "urdf_path"_a, "package_paths"_a, "ros_package_path"_a,
                "CollisionModel::fromModel (meshes read with the GIL released); raises kuka_kdl.CollisionError.")
      .def(
          "attach",
          [](PyCollisionModel& m, const std::string& link, const std::string& name, const PyGeometry& g,
             py::handle origin) {
            const KDL::Frame f = poseArgument(origin, "CollisionModel.attach: origin");
            changeModel(m, "CollisionModel.attach",
                        [&](kc::CollisionModel& x) { x.attach(link, name, g.geometry, f); });
          },
          "link"_a, "name"_a, "geometry"_a, "origin"_a, "CollisionModel::attach; ValueError for bad arguments.")
      .def(
          "add_object",
          [](PyCollisionModel& m, const std::string& name, const PyGeometry& g, py::handle pose) {
            const KDL::Frame f = poseArgument(pose, "CollisionModel.add_object: pose");
            changeModel(m, "CollisionModel.add_object",
                        [&](kc::CollisionModel& x) { x.addObject(name, g.geometry, f); });
          },
          "name"_a, "geometry"_a, "pose"_a, "CollisionModel::addObject; ValueError for bad arguments.")
      .def_property_readonly(
          "robot_name", [](const PyCollisionModel& m) { return messageText(m.model.robotName()); }, "the <robot name>")
      .def_property_readonly(
          "source", [](const PyCollisionModel& m) { return pathObject(m.source); }, "the model's URDF")
      .def_property_readonly(
          "groups", [](const PyCollisionModel& m) { return messageTexts(m.model.groups()); }, "links, tools, objects")
      .def_property_readonly(
          "joint_names", [](const PyCollisionModel& m) { return messageTexts(m.model.jointNames()); },
          "the moving joints, in the order of a state's values")
      .def_property_readonly("joint_limits", &jointLimits, "(dof, 2): lower, upper (rad or m; +-inf where none)")
      .def_property_readonly(
          "links_without_collision",
          [](const PyCollisionModel& m) { return messageTexts(m.model.linksWithoutCollision()); },
          "moving links with visuals and no collision geometry")
      .def(
          "bodies",
          [](const PyCollisionModel& m) {
            py::list l;
            for (const kc::Body& b : m.model.bodies()) l.append(bodyDict(b));
            return l;
          },
          "every body (dicts: group, link, origin, kind, element, mesh_file)")
      .def(
          "is_object", [](const PyCollisionModel& m, const std::string& g) { return m.model.isObject(g); }, "group"_a,
          "whether the group is a cell object")
      .def("check", &checkOne, "q"_a, "acm"_a, "distance"_a, "CollisionModel::check of one state.")
      .def("check_many", &checkMany, "q"_a, "acm"_a, "distance"_a, "threads"_a,
           "CollisionModel::checkMany of (N, dof) states with the GIL released: a dict of arrays.")
      .def("pair_distance", &pairDistance, "q"_a, "body_a"_a, "body_b"_a, "CollisionModel::pairDistance.");
}

// ---------------------------------------------------------------- shapes

PyGeometry checkedGeometry(kc::Geometry g, const std::string& who) {
  if (const std::string p = g.problem(); !p.empty()) raiseText(who + ": " + p);
  return PyGeometry{std::move(g)};
}

// A mesh from numpy: vertices (V, 3) m, triangles (T, 3) vertex indices.
PyGeometry triangles(py::handle vertices, py::handle faces) {
  const std::string who = "Geometry.triangles";
  const DoubleArray v = toDoubleArray(vertices, who + ": vertices");
  if (v.ndim() != 2 || v.shape(1) != 3)
    raiseText(who + ": vertices: expected (V, 3) points, got shape " + shapeText(v));
  const py::array given = py::array::ensure(faces);
  if (!given || (given.dtype().kind() != 'i' && given.dtype().kind() != 'u')) {
    PyErr_Clear();
    throw py::type_error(who + ": triangles: expected an array of integers, got " + typeName(faces));
  }
  const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(given);
  if (f.ndim() != 2 || f.shape(1) != 3)
    raiseText(who + ": triangles: expected (T, 3) vertex indices, got shape " + shapeText(f));
  kc::TriangleMesh mesh;
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    mesh.vertices.emplace_back(v.data()[3 * i], v.data()[3 * i + 1], v.data()[3 * i + 2]);
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    std::array<std::size_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const std::int64_t index = f.data()[3 * i + k];
      if (index < 0 || index >= v.shape(0))
        raiseText(who + ": triangles: row " + std::to_string(i) + " has vertex index " + std::to_string(index) +
                  " (there are " + std::to_string(v.shape(0)) + " vertices)");
      t[static_cast<std::size_t>(k)] = static_cast<std::size_t>(index);
    }
    mesh.triangles.push_back(t);
  }
  return checkedGeometry(kc::Geometry::fromMesh(std::move(mesh)), who);
}

void bindGeometry(py::module_& c) {
  py::class_<PyGeometry>(c, "Geometry", "A collision::Geometry (checked by Geometry::problem when made).")
      .def_static(
          "box",
          [](double x, double y, double z) { return checkedGeometry(kc::Geometry::box(x, y, z), "Geometry.box"); },
          "x"_a, "y"_a, "z"_a, "edge lengths (m)")
      .def_static(
          "sphere", [](double r) { return checkedGeometry(kc::Geometry::sphere(r), "Geometry.sphere"); }, "radius"_a)
      .def_static(
          "cylinder",
          [](double r, double l) { return checkedGeometry(kc::Geometry::cylinder(r, l), "Geometry.cylinder"); },
          "radius"_a, "length"_a)
      .def_static(
          "half_space", [] { return PyGeometry{kc::Geometry::halfSpace()}; }, "z <= 0 of its frame")
      .def_static(
          "mesh",
          [](py::handle path) {
            const std::string p = pathArgument(path, "Geometry.mesh");
            kc::TriangleMesh mesh;
            {
              py::gil_scoped_release nogil;
              mesh = kc::readMesh(p);
            }
            return checkedGeometry(kc::Geometry::fromMesh(std::move(mesh), p), "Geometry.mesh");
          },
          "path"_a, "collision::readMesh (STL, DAE); raises kuka_kdl.CollisionError naming the file")
      .def_static("triangles", &triangles, "vertices"_a, "triangles"_a, "a mesh from (V, 3) points, (T, 3) indices")
      .def_property_readonly(
          "kind", [](const PyGeometry& g) { return kc::toString(g.geometry.kind); }, "box, sphere, ...")
      .def_property_readonly(
          "size",
          [](const PyGeometry& g) {
            return py::make_tuple(g.geometry.size.x(), g.geometry.size.y(), g.geometry.size.z());
          },
          "box edges (m)")
      .def_property_readonly(
          "radius", [](const PyGeometry& g) { return g.geometry.radius; }, "m")
      .def_property_readonly(
          "length", [](const PyGeometry& g) { return g.geometry.length; }, "m")
      .def_property_readonly(
          "mesh_file", [](const PyGeometry& g) { return pathObject(g.geometry.mesh_file); }, "the mesh's file")
      .def_property_readonly(
          "triangle_count",
          [](const PyGeometry& g) { return g.geometry.mesh ? g.geometry.mesh->triangles.size() : std::size_t{0}; },
          "a mesh's triangles");
}

// ---------------------------------------------------------------- the matrix

py::list pairList(const PyAcm& a) {
  py::list l;
  for (const kc::DisabledPair& p : a.acm.pairs())
    l.append(py::make_tuple(messageText(p.link1), messageText(p.link2), kc::toString(p.reason)));
  return l;
}

void bindAcmClass(py::module_& c) {
  py::class_<PyAcm>(c, "Acm", "A collision::AllowedCollisionMatrix with how it was made.")
      .def(py::init([] { return PyAcm{}; }))
      .def(
          "copy", [](const PyAcm& a) { return PyAcm(a); }, "a copy")
      .def_readwrite("source", &PyAcm::source, "how it was made (the JSON's acm.source)")
      .def(
          "disable",
          [](PyAcm& a, const std::string& x, const std::string& y, const std::string& reason) {
            a.acm.disable(x, y, reasonArgument(reason, "AllowedCollisionMatrix.disable: reason"));
          },
          "a"_a, "b"_a, "reason"_a, "disables the pair (a pair already disabled keeps its reason)")
      .def(
          "enable", [](PyAcm& a, const std::string& x, const std::string& y) { a.acm.enable(x, y); }, "a"_a, "b"_a)
      .def(
          "allowed", [](const PyAcm& a, const std::string& x, const std::string& y) { return a.acm.allowed(x, y); },
          "a"_a, "b"_a)
      .def(
          "reason",
          [](const PyAcm& a, const std::string& x, const std::string& y) -> py::object {
            const auto r = a.acm.reason(x, y);
            return r ? py::object(py::str(kc::toString(*r))) : py::object(py::none());
          },
          "a"_a, "b"_a)
      .def("pairs", &pairList, "(link1, link2, reason) sorted")
      .def(
          "size", [](const PyAcm& a) { return a.acm.size(); }, "disabled pairs")
      .def(
          "count",
          [](const PyAcm& a, const std::string& reason) {
            return a.acm.count(reasonArgument(reason, "AllowedCollisionMatrix.count: reason"));
          },
          "reason"_a)
      .def(
          "json", [](const PyAcm& a, const std::string& robot) { return messageText(kc::acmJson(a.acm, robot)); },
          "robot_name"_a, "collision::acmJson")
      .def(
          "srdf", [](const PyAcm& a, const std::string& robot) { return messageText(kc::toSrdf(a.acm, robot)); },
          "robot_name"_a, "collision::toSrdf");
}

PyAcm computeAcm(const PyCollisionModel& m, py::handle samples, py::handle seed, double always_fraction,
                 py::handle threads) {
  const std::string who = "compute_acm";
  kc::AcmOptions o;
  o.samples = intArgument<std::size_t>(samples, who + ": samples", 1, 100000000);
  o.seed = intArgument<std::uint64_t>(seed, who + ": seed", 0, UINT64_MAX);
  o.threads = intArgument<unsigned>(threads, who + ": threads", 0, 1024);
  if (!(always_fraction > 0 && always_fraction <= 1))
    raiseText(who + ": always_fraction: must be in (0, 1], got " + std::string(py::repr(py::float_(always_fraction))));
  o.always_fraction = always_fraction;
  const kc::CollisionModel model = m.model;  // this call's own
  PyAcm out;
  {
    py::gil_scoped_release nogil;
    out.acm = kc::computeAcm(model, o);
  }
  out.source = "computed from " + std::to_string(o.samples) + " states, seed " + std::to_string(o.seed);
  return out;
}

}  // namespace

void bindCollision(py::module_& m) {
  py::module_ c = m.def_submodule("_collision", "The C++ side of kuka_kdl.collision (use that module).");
  bindGeometry(c);
  bindAcmClass(c);
  bindModelClass(c);
  py::class_<PyState> state(c, "State", "One checked state (collision::StateCheck) with what its reports need.");
  state
      .def_property_readonly(
          "in_collision", [](const PyState& s) { return s.check.in_collision; }, "a checked pair is in collision")
      .def_property_readonly(
          "min_distance", [](const PyState& s) { return s.check.min_distance; }, "m; NaN without distances")
      .def_property_readonly(
          "first_collision", [](const PyState& s) { return pairObject(s.check.first_collision); }, "a dict or None")
      .def_property_readonly(
          "closest", [](const PyState& s) { return pairObject(s.check.closest); }, "a dict or None")
      .def_property_readonly(
          "q", [](const PyState& s) { return jointsArray(s.q); }, "the state");
  // collision::stateJson and stateText: `kuka-kdl collisions --json` and without --json.
  bindReport(
      state, +[](const PyState& s) { return kc::stateJson(s.model, s.q, s.acm->acm, s.check, s.inputs()); },
      +[](const PyState& s) { return kc::stateText(s.model, s.q, s.acm->acm, s.check, s.inputs()); }, nullptr);
  c.def(
      "adjacent_pairs", [](const PyCollisionModel& cm) { return PyAcm(*cm.adjacentPairs()); }, "model"_a,
      "collision::adjacentPairs");
  c.def("compute_acm", &computeAcm, "model"_a, "samples"_a, "seed"_a, "always_fraction"_a, "threads"_a,
        "collision::computeAcm with the GIL released");
  c.def(
      "parse_srdf",
      [](const std::string& text, const PyCollisionModel& cm, const std::string& source) {
        return PyAcm{kc::parseSrdf(text, source, cm.model), "SRDF " + source};
      },
      "text"_a, "model"_a, "source"_a, "collision::parseSrdf; raises kuka_kdl.CollisionError");
  c.def(
      "read_srdf",
      [](py::handle path, const PyCollisionModel& cm) {
        const std::string p = pathArgument(path, "read_srdf");
        return PyAcm{kc::readSrdf(p, cm.model), "SRDF " + p};
      },
      "path"_a, "model"_a, "collision::readSrdf; raises kuka_kdl.CollisionError");
  c.attr("DEFAULT_SEED") = kc::AcmOptions{}.seed;
  c.attr("DEFAULT_SAMPLES") = kc::AcmOptions{}.samples;
  c.attr("DEFAULT_ALWAYS_FRACTION") = kc::AcmOptions{}.always_fraction;
}

}  // namespace kuka_kdl::python
