// kuka_kdl._kuka_kdl._dynamics: KDL's recursive Newton–Euler (KDL::ChainIdSolver_RNE), KDL's
// ChainDynParam and the project's Lagrange–Euler trace model on a chain with an optional payload, one
// state (dof,) or rows of states (N, dof), the rows computed with the GIL released. The Pythonic layer
// (argument defaults, Payload, the result object) is python/kuka_kdl/dynamics.py.
#include "bindings.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/dynamics/payload.hpp>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

KDL::Vector toVector3(py::handle obj, const std::string& what) {
  const DoubleArray a = toDoubleArray(obj, what);
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw py::value_error(what + ": expected 3 values (x, y, z), shape (3,), got shape " + shapeText(a));
  return KDL::Vector(a.data()[0], a.data()[1], a.data()[2]);
}

// The payload: mass (kg), com (m) and the rotational inertia about the com (3x3, kg m²), in the tip frame,
// checked to be physical (dynamics::checkPayload). \p what names it in messages ("rne: payload").
KDL::RigidBodyInertia toPayload(double mass, py::handle com, py::handle inertia, const std::string& what) {
  if (!std::isfinite(mass) || mass < 0)
    throw py::value_error(what + " mass must be finite and >= 0 (kg), got " + std::to_string(mass));
  const KDL::Vector c = toVector3(com, what + " com");
  const DoubleArray i = toDoubleArray(inertia, what + " inertia");
  if (i.ndim() != 2 || i.shape(0) != 3 || i.shape(1) != 3)
    throw py::value_error(what + " inertia: expected a 3x3 matrix, got shape " + shapeText(i));
  const double* d = i.data();
  const KDL::RigidBodyInertia body(mass, c, KDL::RotationalInertia(d[0], d[4], d[8], d[1], d[2], d[5]));
  if (const core::Result r = dynamics::checkPayload(body); !r) raiseText(what + ": " + r.message);
  return body;
}

// Joint states: q, qd, qdd of one shape, (dof,) or (N, dof); wrench none, (6,) or (N, 6).
struct States {
  DoubleArray q, qd, qdd, wrench;
  py::ssize_t n = 1;
  bool batch = false;
  bool has_wrench = false;
  bool wrench_per_row = false;
};

DoubleArray rowsLike(py::handle obj, const States& s, unsigned dof, const std::string& what) {
  bool batch = false;
  DoubleArray a = toJointRows(obj, dof, what, &batch);
  if (batch != s.batch || (batch && a.shape(0) != s.n))
    throw py::value_error(what + ": expected the shape of q " + shapeText(s.q) + ", got shape " + shapeText(a));
  return a;
}

States toStates(py::handle q, py::handle qd, py::handle qdd, py::handle wrench, unsigned dof, const std::string& fn) {
  States s;
  s.q = toJointRows(q, dof, fn + ": q", &s.batch);
  s.n = s.batch ? s.q.shape(0) : 1;
  s.qd = rowsLike(qd, s, dof, fn + ": qd");
  s.qdd = rowsLike(qdd, s, dof, fn + ": qdd");
  if (wrench.is_none()) return s;
  s.has_wrench = true;
  s.wrench = toDoubleArray(wrench, fn + ": wrench");
  const bool one = s.wrench.ndim() == 1 && s.wrench.shape(0) == 6;
  s.wrench_per_row = s.batch && s.wrench.ndim() == 2 && s.wrench.shape(0) == s.n && s.wrench.shape(1) == 6;
  if (!one && !s.wrench_per_row)
    throw py::value_error(fn + ": wrench: expected (fx, fy, fz, mx, my, mz), shape (6,)" +
                          std::string(s.batch ? " or one per row of q, shape (" + std::to_string(s.n) + ", 6)" : "") +
                          ", got shape " + shapeText(s.wrench));
  return s;
}

// Raw pointers of the states, read without the GIL.
struct Rows {
  const double *q, *qd, *qdd, *wrench;
  py::ssize_t n;
  unsigned dof;
  bool wrench_per_row;
};

Rows rowsOf(const States& s, unsigned dof) {
  return {s.q.data(), s.qd.data(), s.qdd.data(), s.has_wrench ? s.wrench.data() : nullptr, s.n, dof, s.wrench_per_row};
}

void load(const double* row, KDL::JntArray& a) {
  for (unsigned k = 0; k < a.rows(); ++k) a(k) = row[k];
}

KDL::Wrench wrenchAt(const Rows& r, py::ssize_t i) {
  if (!r.wrench) return KDL::Wrench::Zero();
  const double* w = r.wrench + (r.wrench_per_row ? 6 * i : 0);
  return KDL::Wrench(KDL::Vector(w[0], w[1], w[2]), KDL::Vector(w[3], w[4], w[5]));
}

// KDL's RNE on every row (the chain is the caller's own copy: KDL::Joint::pose caches inside the joint).
int rneRows(const KDL::Chain& chain, const KDL::Vector& gravity, const Rows& r, double* tau) {
  KDL::ChainIdSolver_RNE solver(chain, gravity);
  KDL::JntArray q(r.dof), qd(r.dof), qdd(r.dof), t(r.dof);
  KDL::Wrenches f(chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (py::ssize_t i = 0; i < r.n; ++i) {
    load(r.q + i * r.dof, q);
    load(r.qd + i * r.dof, qd);
    load(r.qdd + i * r.dof, qdd);
    if (!f.empty()) f.back() = wrenchAt(r, i);
    const int e = solver.CartToJnt(q, qd, qdd, f, t);
    if (e < 0) return e;
    for (unsigned k = 0; k < r.dof; ++k) tau[i * r.dof + k] = t(k);
  }
  return 0;
}

std::vector<py::ssize_t> rowShape(const States& s, std::vector<py::ssize_t> per_row) {
  if (s.batch) per_row.insert(per_row.begin(), s.n);
  return per_row;
}

py::array_t<double> rne(const PyChain& c, py::handle q, py::handle qd, py::handle qdd, double mass, py::handle com,
                        py::handle inertia, py::handle gravity, py::handle wrench) {
  const unsigned dof = c.chain->dof();
  const States s = toStates(q, qd, qdd, wrench, dof, "rne");
  warnJointUnits(c, s.q, "rne: q");
  const KDL::Vector g = toVector3(gravity, "rne: gravity");
  const KDL::Chain chain = dynamics::withPayload(c.chain->chain, toPayload(mass, com, inertia, "rne: payload"));
  py::array_t<double> out = newDoubles(rowShape(s, {static_cast<py::ssize_t>(dof)}));
  const Rows rows = rowsOf(s, dof);
  double* tau = out.mutable_data();
  int e = 0;
  {
    py::gil_scoped_release release;
    e = rneRows(chain, g, rows, tau);
  }
  if (e < 0) throw std::runtime_error("rne: KDL::ChainIdSolver_RNE failed (error " + std::to_string(e) + ")");
  return out;
}

// The Lagrange–Euler terms of every row into the output buffers (tensor may be null).
struct LeOut {
  double *d, *h, *c, *tau, *tensor, *energy;
};

void leRows(const dynamics::LagrangeEuler& le, const Rows& r, const LeOut& o) {
  const unsigned n = r.dof;
  KDL::JntArray q(n), qd(n), qdd(n);
  Eigen::MatrixXd d;
  Eigen::VectorXd h, c, tau;
  std::vector<Eigen::MatrixXd> tensor;
  for (py::ssize_t i = 0; i < r.n; ++i) {
    load(r.q + i * n, q);
    load(r.qd + i * n, qd);
    load(r.qdd + i * n, qdd);
    le.massMatrix(q, d);
    le.coriolisCentrifugal(q, qd, h);
    le.gravity(q, c);
    if (r.wrench)
      le.inverseDynamics(q, qd, qdd, wrenchAt(r, i), tau);
    else
      le.inverseDynamics(q, qd, qdd, tau);
    for (unsigned a = 0; a < n; ++a) {
      for (unsigned b = 0; b < n; ++b) o.d[(i * n + a) * n + b] = d(a, b);
      o.h[i * n + a] = h(a);
      o.c[i * n + a] = c(a);
      o.tau[i * n + a] = tau(a);
    }
    o.energy[i] = le.potentialEnergy(q);
    if (!o.tensor) continue;
    le.coriolisTensor(q, tensor);
    for (unsigned a = 0; a < n; ++a)
      for (unsigned k = 0; k < n; ++k)
        for (unsigned m = 0; m < n; ++m) o.tensor[((i * n + a) * n + k) * n + m] = tensor[a](k, m);
  }
}

py::dict lagrangeEuler(const PyChain& c, py::handle q, py::handle qd, py::handle qdd, double mass, py::handle com,
                       py::handle inertia, py::handle gravity, py::handle wrench, bool with_tensor) {
  const unsigned dof = c.chain->dof();
  const auto n = static_cast<py::ssize_t>(dof);
  const States s = toStates(q, qd, qdd, wrench, dof, "lagrange_euler");
  warnJointUnits(c, s.q, "lagrange_euler: q");
  const KDL::Vector g = toVector3(gravity, "lagrange_euler: gravity");
  const KDL::RigidBodyInertia payload = toPayload(mass, com, inertia, "lagrange_euler: payload");
  dynamics::LagrangeEuler le(c.chain->chain, g);  // its own copy of the chain
  if (payload.getMass() > 0) le.setPayload(payload);
  py::dict out("mass_matrix"_a = newDoubles(rowShape(s, {n, n})), "coriolis"_a = newDoubles(rowShape(s, {n})),
               "gravity"_a = newDoubles(rowShape(s, {n})), "tau"_a = newDoubles(rowShape(s, {n})),
               "potential_energy"_a = newDoubles(rowShape(s, {})));
  auto buffer = [&out](const char* key) { return out[key].cast<py::array_t<double>>().mutable_data(); };
  LeOut o{buffer("mass_matrix"),     buffer("coriolis"), buffer("gravity"), buffer("tau"), nullptr,
          buffer("potential_energy")};
  if (with_tensor) {
    out["coriolis_tensor"] = newDoubles(rowShape(s, {n, n, n}));
    o.tensor = buffer("coriolis_tensor");
  }
  const Rows rows = rowsOf(s, dof);
  {
    py::gil_scoped_release release;
    leRows(le, rows, o);
  }
  return out;
}

// KDL::ChainDynParam (mass matrix, Coriolis/centrifugal and gravity torques) on every row.
int dynParamRows(const KDL::Chain& chain, const KDL::Vector& gravity, const Rows& r, double* m, double* h, double* c) {
  KDL::ChainDynParam dyn(chain, gravity);
  const unsigned n = r.dof;
  KDL::JntArray q(n), qd(n), hc(n), gc(n);
  KDL::JntSpaceInertiaMatrix mass(n);
  for (py::ssize_t i = 0; i < r.n; ++i) {
    load(r.q + i * n, q);
    load(r.qd + i * n, qd);
    if (dyn.JntToMass(q, mass) < 0 || dyn.JntToCoriolis(q, qd, hc) < 0 || dyn.JntToGravity(q, gc) < 0) return -1;
    for (unsigned a = 0; a < n; ++a) {
      for (unsigned b = 0; b < n; ++b) m[(i * n + a) * n + b] = mass(a, b);
      h[i * n + a] = hc(a);
      c[i * n + a] = gc(a);
    }
  }
  return 0;
}

py::dict kdlDynParam(const PyChain& c, py::handle q, py::handle qd, double mass, py::handle com, py::handle inertia,
                     py::handle gravity) {
  const unsigned dof = c.chain->dof();
  const auto n = static_cast<py::ssize_t>(dof);
  const States s = toStates(q, qd, qd, py::none(), dof, "kdl_dynparam");
  warnJointUnits(c, s.q, "kdl_dynparam: q");
  const KDL::Vector g = toVector3(gravity, "kdl_dynparam: gravity");
  const KDL::Chain chain =
      dynamics::withPayload(c.chain->chain, toPayload(mass, com, inertia, "kdl_dynparam: payload"));
  py::array_t<double> m = newDoubles(rowShape(s, {n, n})), h = newDoubles(rowShape(s, {n})),
                      gc = newDoubles(rowShape(s, {n}));
  const Rows rows = rowsOf(s, dof);
  double *pm = m.mutable_data(), *ph = h.mutable_data(), *pc = gc.mutable_data();
  int e = 0;
  {
    py::gil_scoped_release release;
    e = dynParamRows(chain, g, rows, pm, ph, pc);
  }
  if (e < 0) throw std::runtime_error("kdl_dynparam: KDL::ChainDynParam failed");
  return py::dict("mass_matrix"_a = m, "coriolis"_a = h, "gravity"_a = gc);
}

}  // namespace

void bindDynamics(py::module_& m) {
  py::module_ d = m.def_submodule("_dynamics", "The C++ side of kuka_kdl.dynamics (use that module).");
  const KDL::Vector g = core::uprightGravity();
  d.attr("UPRIGHT_GRAVITY") = py::make_tuple(g.x(), g.y(), g.z());
  d.def(
      "check_payload",
      [](double mass, py::handle com, py::handle inertia) { toPayload(mass, com, inertia, "Payload"); },
      "payload_mass"_a, "payload_com"_a, "payload_inertia"_a,
      "dynamics::checkPayload: ValueError unless the payload is a physical rigid body (mass >= 0, inertia about "
      "the centre of mass positive semi-definite, principal moments satisfying I1 + I2 >= I3).");
  d.def(
      "massless_warning", [](const PyChain& c) { return messageText(dynamics::masslessWarning(*c.chain)); }, "chain"_a,
      "dynamics::masslessWarning: '' when every link a joint moves has mass, else the warning (kuka_kdl.dynamics "
      "warns with it, MasslessWarning).");
  d.def("rne", &rne, "chain"_a, "q"_a, "qd"_a, "qdd"_a, "payload_mass"_a, "payload_com"_a, "payload_inertia"_a,
        "gravity"_a, "wrench"_a,
        "KDL::ChainIdSolver_RNE on the chain with the payload as one more fixed segment; rows without the GIL.");
  d.def("lagrange_euler", &lagrangeEuler, "chain"_a, "q"_a, "qd"_a, "qdd"_a, "payload_mass"_a, "payload_com"_a,
        "payload_inertia"_a, "gravity"_a, "wrench"_a, "coriolis_tensor"_a,
        "dynamics::LagrangeEuler: a dict of mass_matrix, coriolis, gravity, tau, potential_energy "
        "(and coriolis_tensor); rows without the GIL.");
  d.def("kdl_dynparam", &kdlDynParam, "chain"_a, "q"_a, "qd"_a, "payload_mass"_a, "payload_com"_a, "payload_inertia"_a,
        "gravity"_a, "KDL::ChainDynParam: a dict of mass_matrix, coriolis, gravity; rows without the GIL.");
}

}  // namespace kuka_kdl::python
