// kuka_kdl.RobotModel and kuka_kdl.Chain: a URDF loaded into a KDL tree, a chain of it, FK and the Jacobian.
#include "bindings.hpp"
#include "path_argument.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <pybind11/stl.h>

#include <climits>
#include <sstream>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

py::dict jointDict(const model::JointInfo& j) {
  return py::dict("name"_a = messageText(j.name), "type"_a = model::toString(j.type),
                  "parent"_a = messageText(j.parent_link), "child"_a = messageText(j.child_link),
                  "origin"_a = matrixArray(j.origin),
                  "axis"_a = std::vector<double>{j.axis.x(), j.axis.y(), j.axis.z()}, "lower"_a = j.limits.lower,
                  "upper"_a = j.limits.upper, "velocity"_a = j.limits.velocity, "effort"_a = j.limits.effort);
}

py::dict linkDict(const model::LinkInfo& l) {
  py::dict d("name"_a = messageText(l.name), "parent_joint"_a = messageText(l.parent_joint));
  if (l.inertial) {
    const auto& in = *l.inertial;
    d["mass"] = in.mass;
    d["com"] = std::vector<double>{in.origin.p.x(), in.origin.p.y(), in.origin.p.z()};
    d["inertial_origin"] = matrixArray(in.origin);
    d["inertia"] = std::vector<double>{in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  } else {
    d["mass"] = py::none();
  }
  return d;
}

// FK of one row of joint values into out (16 doubles); KDL's own recursive solver.
void fkRow(const KDL::Chain& chain, const double* q, int segment, double* out) {
  KDL::JntArray jq(chain.getNrOfJoints());
  for (unsigned i = 0; i < jq.rows(); ++i) jq(i) = q[i];
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame f;
  fk.JntToCart(jq, f, segment);
  writeMatrix(f, out);
}

py::array_t<double> fk(const PyChain& c, py::handle q, py::handle segment_arg) {
  const int segment = intArgument<int>(segment_arg, "fk: segment", INT_MIN, INT_MAX);
  const KDL::Chain& chain = c.chain->chain;
  const int segments = static_cast<int>(chain.getNrOfSegments());
  if (segment < -1 || segment > segments)
    throw py::index_error("fk: segment " + std::to_string(segment) + " out of range [-1, " + std::to_string(segments) +
                          "] (-1: the tip)");
  bool batch = false;
  const DoubleArray rows = toJointRows(q, c.chain->dof(), "fk: q", &batch);
  warnJointUnits(c, rows, "fk: q");
  const py::ssize_t n = batch ? rows.shape(0) : 1;
  py::array_t<double> out = batch ? newDoubles({n, 4, 4}) : newDoubles({4, 4});
  for (py::ssize_t i = 0; i < n; ++i)
    fkRow(chain, rows.data() + i * c.chain->dof(), segment, out.mutable_data() + 16 * i);
  return out;
}

py::array_t<double> jacobian(const PyChain& c, py::handle q) {
  const KDL::Chain& chain = c.chain->chain;
  const unsigned dof = c.chain->dof();
  bool batch = false;
  const DoubleArray rows = toJointRows(q, dof, "jacobian: q", &batch);
  warnJointUnits(c, rows, "jacobian: q");
  const py::ssize_t n = batch ? rows.shape(0) : 1;
  py::array_t<double> out =
      batch ? newDoubles({n, 6, static_cast<py::ssize_t>(dof)}) : newDoubles({6, static_cast<py::ssize_t>(dof)});
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray jq(dof);
  KDL::Jacobian jac(dof);
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (unsigned k = 0; k < dof; ++k) jq(k) = rows.data()[i * dof + k];
    solver.JntToJac(jq, jac);
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned k = 0; k < dof; ++k) o[(i * 6 + r) * dof + k] = jac(r, k);
  }
  return out;
}

py::str chainRepr(const PyChain& c) {
  std::ostringstream s;
  s << "Chain('" << c.chain->base << "' -> '" << c.chain->tip << "', " << c.chain->dof() << " joints [";
  const auto names = c.chain->jointNames();
  for (std::size_t i = 0; i < names.size(); ++i) s << (i ? ", " : "") << "'" << names[i] << "'";
  s << "])";
  return messageText(s.str());
}

void bindChain(py::module_& m) {
  py::class_<PyChain>(m, "Chain",
                      "A KDL chain between two links of a model, with the URDF limits of its joints (chain order). "
                      "Units: m, rad.")
      .def_property_readonly(
          "base", [](const PyChain& c) { return messageText(c.chain->base); },
          "The link the chain starts at (its frame is the base frame of fk).")
      .def_property_readonly(
          "tip", [](const PyChain& c) { return messageText(c.chain->tip); },
          "The link the chain ends at (fk gives its frame).")
      .def_property_readonly(
          "dof", [](const PyChain& c) { return c.chain->dof(); }, "The number of movable joints.")
      .def_property_readonly(
          "joint_names", [](const PyChain& c) { return messageTexts(c.chain->jointNames()); },
          "The movable joints, in chain order (the order of q).")
      .def_property_readonly(
          "segment_names",
          [](const PyChain& c) {
            std::vector<std::string> names;
            for (const auto& s : c.chain->chain.segments) names.push_back(s.getName());
            return messageTexts(names);
          },
          "The KDL segments (fixed ones too), named after their child links.")
      .def_property_readonly(
          "lower", [](const PyChain& c) { return jointsArray(c.chain->lowerLimits()); },
          "Lower position limits (rad or m); -inf where a joint has none.")
      .def_property_readonly(
          "upper", [](const PyChain& c) { return jointsArray(c.chain->upperLimits()); },
          "Upper position limits; +inf where a joint has none.")
      .def_property_readonly(
          "velocity", [](const PyChain& c) { return jointsArray(c.chain->velocityLimits()); },
          "Speed limits (rad/s or m/s); +inf where none is given.")
      .def_property_readonly(
          "effort",
          [](const PyChain& c) {
            KDL::JntArray e(c.chain->dof());
            for (unsigned i = 0; i < e.rows(); ++i) e(i) = c.chain->joints[i].limits.effort;
            return jointsArray(e);
          },
          "Effort limits (N m or N); +inf where none is given.")
      .def_property_readonly(
          "joints",
          [](const PyChain& c) {
            py::list l;
            for (const auto& j : c.chain->joints) l.append(jointDict(j));
            return l;
          },
          "The URDF data of each movable joint (dicts), in chain order.")
      .def("fk", &fk, "q"_a, "segment"_a = -1,
           "Forward kinematics (KDL::ChainFkSolverPos_recursive): q of shape (dof,) -> the tip frame in the base "
           "frame as a 4x4 homogeneous matrix; q of shape (N, dof) -> (N, 4, 4). segment: the frame after that "
           "many segments (-1: the tip).")
      .def("jacobian", &jacobian, "q"_a,
           "The geometric Jacobian (KDL::ChainJntToJacSolver): rows vx, vy, vz, wx, wy, wz of the tip origin in "
           "base-frame coordinates; (6, dof), or (N, 6, dof) for q of shape (N, dof).")
      .def("__repr__", &chainRepr);
}

py::str modelRepr(const PyModel& p) {
  return messageText("RobotModel('" + p.model->name() + "', source='" + p.model->source() + "', " +
                     std::to_string(p.model->links().size()) + " links, " + std::to_string(p.model->joints().size()) +
                     " joints)");
}

}  // namespace

void bindModel(py::module_& m) {
  bindChain(m);
  py::class_<PyModel>(m, "RobotModel",
                      "A URDF robot model loaded into the KDL tree that kdl_parser would build, with the URDF data KDL "
                      "does not keep (limits, inertials as written, warnings). Immutable.")
      .def_static(
          "from_file",
          [](py::handle path) {
            const std::string p = pathArgument(path, "from_file");
            return PyModel{std::make_shared<const model::RobotModel>(model::RobotModel::fromFile(p))};
          },
          "path"_a, "Loads a URDF file (str or os.PathLike). Raises kuka_kdl.ModelError.")
      .def_static(
          "from_string",
          [](const std::string& text, const std::string& source) {
            return PyModel{std::make_shared<const model::RobotModel>(model::RobotModel::fromString(text, source))};
          },
          "text"_a, "source"_a = "<string>",
          "Loads URDF text; source names it in messages. Raises kuka_kdl.ModelError.")
      .def_property_readonly(
          "name", [](const PyModel& p) { return messageText(p.model->name()); }, "The <robot name>.")
      .def_property_readonly(
          "source", [](const PyModel& p) { return pathObject(p.model->source()); },
          "The file it was loaded from, or the source given to from_string.")
      .def_property_readonly(
          "root_link", [](const PyModel& p) { return messageText(p.model->rootLink()); }, "The root link of the tree.")
      .def_property_readonly(
          "warnings", [](const PyModel& p) { return messageTexts(p.model->warnings()); },
          "Non-fatal remarks of the loader (e.g. the root link's inertia, which KDL ignores).")
      .def_property_readonly(
          "link_names",
          [](const PyModel& p) {
            std::vector<std::string> n;
            for (const auto& l : p.model->links()) n.push_back(l.name);
            return messageTexts(n);
          },
          "Every link's name, in tree order.")
      .def_property_readonly(
          "joint_names",
          [](const PyModel& p) {
            std::vector<std::string> n;
            for (const auto& j : p.model->joints()) n.push_back(j.name);
            return messageTexts(n);
          },
          "Every joint's name (fixed ones too), in tree order.")
      .def_property_readonly(
          "links",
          [](const PyModel& p) {
            py::list l;
            for (const auto& k : p.model->links()) l.append(linkDict(k));
            return l;
          },
          "Every link (dicts: name, parent_joint, mass, com, inertial_origin, inertia "
          "[ixx, ixy, ixz, iyy, iyz, izz] as written), in tree order.")
      .def_property_readonly(
          "joints",
          [](const PyModel& p) {
            py::list l;
            for (const auto& j : p.model->joints()) l.append(jointDict(j));
            return l;
          },
          "Every joint (dicts), in tree order.")
      .def(
          "chain",
          [](const PyModel& p, const std::optional<std::string>& base, const std::optional<std::string>& tip) {
            return PyChain{std::make_shared<const model::KinematicChain>(
                               p.model->defaultChain(base.value_or(""), tip.value_or(""))),
                           p.model};
          },
          "base"_a = py::none(), "tip"_a = py::none(),
          "The KDL chain from base to tip (either may be above the other). An end left out (None or '') is the "
          "CLI's default (RobotModel::defaultChain): base 'base_link', else the root link; tip 'tool0', else the "
          "end of the serial chain below the base. Raises kuka_kdl.ModelError (no_such_link, no_chain; no_chain "
          "also when the tree branches below the base and no tip is given: the message lists the candidates).")
      .def("__repr__", &modelRepr);
}

}  // namespace kuka_kdl::python
