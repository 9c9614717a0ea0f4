// kuka_kdl._kuka_kdl._trajectory: the KR 6 chapter's trajectory study (task::runTrajectoryStudy) on a chain,
// run with the GIL released on the call's own copy of the chain, kept as a C++ object whose reports are the
// CLI's (task::trajectoryJson, trajectorySummaryText, trajectoryCsv) and whose samples come out as numpy
// arrays. The Pythonic layer is python/kuka_kdl/trajectory.py.
#include "bindings.hpp"

#include <kuka_kdl/task/trajectory_report.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

struct PyStudy {
  task::StudyOptions options;
  task::StudyResult result;
  task::ReportHeader header;
};

KDL::Vector toVector(py::handle obj, const std::string& what) {
  const DoubleArray a = toDoubleArray(obj, "trajectory.run: " + what);
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw py::value_error("trajectory.run: " + what + ": expected 3 numbers (x, y, z), got shape " + shapeText(a));
  return KDL::Vector(a.data()[0], a.data()[1], a.data()[2]);
}

// The matrix of a 3x3 rotation or a 4x4 frame (its rotation part), else nullopt.
std::optional<KDL::Rotation> matrixRotation(const DoubleArray& a) {
  const bool m3 = a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3;
  const bool m4 = a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4;
  if (!m3 && !m4) return std::nullopt;
  const double* d = a.data();
  const int s = m3 ? 3 : 4;
  return KDL::Rotation(d[0], d[1], d[2], d[s], d[s + 1], d[s + 2], d[2 * s], d[2 * s + 1], d[2 * s + 2]);
}

// rpy (3,) roll, pitch, yaw (rad) as KDL::Rotation::RPY (the CLI's --rpy), or a 3x3 / 4x4 matrix; checked
// to be a rotation (finite, orthonormal to 1e-6, det +1).
KDL::Rotation toOrientation(py::handle obj) {
  const DoubleArray a = toDoubleArray(obj, "trajectory.run: orientation");
  const double* d = a.data();
  std::optional<KDL::Rotation> m = matrixRotation(a);
  if (a.ndim() == 1 && a.shape(0) == 3) m = KDL::Rotation::RPY(d[0], d[1], d[2]);
  if (!m)
    throw py::value_error(
        "trajectory.run: orientation: expected roll, pitch, yaw (3,), a 3x3 rotation or a 4x4 frame, "
        "got shape " +
        shapeText(a));
  const KDL::Rotation& r = *m;
  bool finite = true;
  double off = 0;  // max |R^T R - I|
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      finite = finite && std::isfinite(r(i, j));
      double dot = 0;
      for (int k = 0; k < 3; ++k) dot += r(k, i) * r(k, j);
      off = std::max(off, std::abs(dot - (i == j ? 1.0 : 0.0)));
    }
  if (!finite || !(off <= 1e-6) || !(KDL::dot(r.UnitX() * r.UnitY(), r.UnitZ()) > 0))
    throw py::value_error("trajectory.run: orientation: not a rotation (finite, orthonormal to 1e-6, det +1)");
  return r;
}

std::unique_ptr<PyStudy> run(const PyChain& c, py::handle start, py::handle end, py::handle orientation, double speed,
                             double dt, double payload, py::handle payload_cog, double gain, double initial_error,
                             py::handle max_samples) {
  auto out = std::make_unique<PyStudy>();
  task::StudyOptions& o = out->options;
  o.from = toVector(start, "start");
  o.to = toVector(end, "end");
  o.orientation = toOrientation(orientation);
  o.speed = speed;
  o.dt = dt;
  o.payload = payload;
  o.payload_cog = toVector(payload_cog, "payload_cog");
  o.gain = gain;
  o.initial_error = initial_error;
  o.max_samples = intArgument<std::size_t>(max_samples, "trajectory.run: max_samples", 1, SIZE_MAX);
  const core::Result check = task::validateStudyOptions(o);
  if (!check) raiseText("trajectory.run: " + check.where + ": " + check.message);
  o.progress = pythonProgress();  // Ctrl-C stops the study (KeyboardInterrupt)
  out->header = {c.model ? c.model->source() : std::string(), c.model ? c.model->name() : std::string(), c.chain->base,
                 c.chain->tip};
  const model::KinematicChain chain = *c.chain;  // this call's own copy (KDL's joints cache their pose)
  {
    py::gil_scoped_release release;
    out->result = task::runTrajectoryStudy(chain, o);
  }
  if (out->result.result.outcome == core::Outcome::invalid_input)
    raiseText("trajectory.run: " + out->result.result.where + ": " + out->result.result.message);
  return out;
}

template <class Get>
py::array_t<double> rows(const std::vector<task::StudySample>& s, Get get) {
  py::array_t<double> a = newDoubles({static_cast<py::ssize_t>(s.size()), 6});
  for (std::size_t i = 0; i < s.size(); ++i) {
    const KDL::JntArray& q = get(s[i]);
    for (unsigned k = 0; k < 6; ++k) a.mutable_data()[6 * i + k] = k < q.rows() ? q(k) : std::nan("");
  }
  return a;
}

py::dict sampleArrays(const PyStudy& p) {
  const auto& s = p.result.samples;
  const auto m = static_cast<py::ssize_t>(s.size());
  py::array_t<double> t = newDoubles({m}), manip = newDoubles({m}), err = newDoubles({m});
  py::array_t<double> desired = newDoubles({m, 4, 4});
  for (py::ssize_t i = 0; i < m; ++i) {
    t.mutable_data()[i] = s[i].t;
    manip.mutable_data()[i] = s[i].manipulability;
    err.mutable_data()[i] = s[i].control_error;
    writeMatrix(s[i].desired, desired.mutable_data() + 16 * i);
  }
  using S = task::StudySample;
  return py::dict("t"_a = t, "desired"_a = desired,
                  "q"_a = rows(s, [](const S& x) -> const KDL::JntArray& { return x.q; }),
                  "qd"_a = rows(s, [](const S& x) -> const KDL::JntArray& { return x.qd; }),
                  "qdd"_a = rows(s, [](const S& x) -> const KDL::JntArray& { return x.qdd; }),
                  "tau"_a = rows(s, [](const S& x) -> const KDL::JntArray& { return x.tau; }),
                  "tau_le"_a = rows(s, [](const S& x) -> const KDL::JntArray& { return x.tau_le; }),
                  "manipulability"_a = manip, "control_error"_a = err);
}

void requireOk(const PyStudy& p) {
  if (!p.result.result.ok())
    raiseText("trajectory: the study did not succeed (" + p.result.result.message + "): it has no report");
}

py::dict summaryDict(const PyStudy& p) {
  const task::StudyResult& r = p.result;
  py::dict assumed;  // the report's "assumed" (task::trajectoryAssumptions)
  for (const auto& [key, why] : task::trajectoryAssumptions(p.header, p.options).entries())
    assumed[messageText(key)] = messageText(why);
  return py::dict("joint_names"_a = messageTexts(r.joint_names), "max_abs_tau"_a = r.max_abs_tau,
                  "max_abs_qd"_a = r.max_abs_qd, "velocity_limit"_a = r.velocity_limit,
                  "effort_limit"_a = r.effort_limit, "max_rel_diff_le"_a = r.max_rel_diff_le,
                  "min_manipulability"_a = r.min_manipulability, "final_control_error"_a = r.final_control_error,
                  "assumed"_a = assumed);
}

}  // namespace

void bindTrajectory(py::module_& m) {
  py::module_ t = m.def_submodule("_trajectory", "The C++ side of kuka_kdl.trajectory (use that module).");
  py::class_<PyStudy> study(t, "Study", "A task::StudyResult with its options and report header.");
  study
      .def_property_readonly(
          "outcome", [](const PyStudy& p) { return core::toString(p.result.result.outcome); }, "'ok' or 'no_solution'")
      .def_property_readonly(
          "message", [](const PyStudy& p) { return messageText(p.result.result.message); }, "why not ok")
      .def_property_readonly(
          "where", [](const PyStudy& p) { return messageText(p.result.result.where); }, "the sample concerned")
      .def("arrays", &sampleArrays, "the samples as new numpy arrays")
      .def("summary", &summaryDict, "the per-joint extremes and the checks");
  // task::trajectoryJson, trajectorySummaryText, trajectoryCsv: of a study that succeeded only.
  bindReport(
      study,
      +[](const PyStudy& p, const std::string& csv) {
        requireOk(p);
        return task::trajectoryJson(p.header, p.options, p.result, csv);
      },
      +[](const PyStudy& p) {
        requireOk(p);
        return task::trajectorySummaryText(p.header, p.options, p.result);
      },
      +[](const PyStudy& p) {
        requireOk(p);
        return task::trajectoryCsv(p.result);
      },
      "csv"_a);
  t.def("run", &run, "chain"_a, "start"_a, "end"_a, "orientation"_a, "speed"_a, "dt"_a, "payload"_a, "payload_cog"_a,
        "gain"_a, "initial_error"_a, "max_samples"_a,
        "task::runTrajectoryStudy with the GIL released (Ctrl-C stops it); ValueError for bad options.");
  t.attr("DEFAULT_MAX_SAMPLES") = task::StudyOptions{}.max_samples;
}

}  // namespace kuka_kdl::python
