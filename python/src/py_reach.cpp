// kuka_kdl._kuka_kdl._reach: the reachability map (task::computeReachMap) of a chain, computed with the GIL
// released (the progress callback and Ctrl-C handled with the GIL between batch chunks), kept as a C++
// object whose reports are the CLI's (task::reachCsv, reachSummaryText, reachJson) and whose voxels come
// out as numpy arrays; and Yoshikawa's manipulability of OPW arms (task::opwManipulability). The Pythonic
// layer is python/kuka_kdl/reach.py.
#include "bindings.hpp"

#include <kuka_kdl/ik/opw_model.hpp>
#include <kuka_kdl/task/reach_map.hpp>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

/// A computed map with the header of its reports.
struct PyReachMap {
  task::ReachMap map;
  task::ReportHeader header;
};

task::ReportHeader headerOf(const PyChain& c) {
  return {c.model ? c.model->source() : std::string(), c.model ? c.model->name() : std::string(), c.chain->base,
          c.chain->tip};
}

// A 3x3 rotation matrix or a 4x4 homogeneous frame (its rotation part).
KDL::Rotation toRotation(py::handle obj, const std::string& what) {
  const DoubleArray a = toDoubleArray(obj, what);
  const bool m3 = a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3;
  const bool m4 = a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4;
  if (!m3 && !m4) throw py::value_error(what + ": expected a 3x3 rotation or a 4x4 frame, got shape " + shapeText(a));
  const double* d = a.data();
  const int stride = m3 ? 3 : 4;
  return KDL::Rotation(d[0], d[1], d[2], d[stride], d[stride + 1], d[stride + 2], d[2 * stride], d[2 * stride + 1],
                       d[2 * stride + 2]);
}

// (xmin, ymin, zmin, xmax, ymax, zmax) or ((xmin, ymin, zmin), (xmax, ymax, zmax)), m.
task::ReachBox toBox(py::handle obj) {
  const DoubleArray a = toDoubleArray(obj, "reach.compute: region");
  if (!(a.ndim() == 1 && a.shape(0) == 6) && !(a.ndim() == 2 && a.shape(0) == 2 && a.shape(1) == 3))
    throw py::value_error(
        "reach.compute: region: expected (xmin, ymin, zmin, xmax, ymax, zmax), shape (6,) or (2, 3), "
        "got shape " +
        shapeText(a));
  const double* v = a.data();
  return {KDL::Vector(v[0], v[1], v[2]), KDL::Vector(v[3], v[4], v[5])};
}

// The library's option check as a ValueError naming the argument (the grid's size is the resolution's).
[[noreturn]] void throwResult(const core::Result& r) {
  const std::string arg = r.where == "grid" ? "resolution" : r.where;
  raiseText("reach.compute: " + arg + ": " + r.message);
}

std::unique_ptr<PyReachMap> compute(const PyChain& c, double resolution, py::handle directions, py::handle turns,
                                    py::handle orientation, const std::string& point, py::handle region,
                                    py::handle threads, py::handle progress, py::handle max_targets) {
  task::ReachOptions o;
  o.resolution = resolution;
  o.directions = intArgument<unsigned>(directions, "reach.compute: directions", 0, UINT_MAX);
  o.turns = intArgument<unsigned>(turns, "reach.compute: turns", 0, UINT_MAX);
  o.threads = intArgument<unsigned>(threads, "reach.compute: threads", 0, 1024);
  o.max_targets = intArgument<std::size_t>(max_targets, "reach.compute: max_targets", 1, SIZE_MAX);
  if (point == "wrist_centre")
    o.point = task::ReachPoint::wrist_centre;
  else if (point != "tip")
    throw py::value_error("reach.compute: point: expected 'tip' or 'wrist_centre', got '" + point + "'");
  if (!orientation.is_none()) o.orientation = toRotation(orientation, "reach.compute: orientation");
  if (!region.is_none()) o.region = toBox(region);
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("reach.compute: progress: expected a callable(done, total) or None");
  o.progress = pythonProgress(progress);  // between batch chunks, on this thread
  auto out = std::make_unique<PyReachMap>();
  out->header = headerOf(c);
  const model::KinematicChain chain = *c.chain;  // this call's own copy (KDL's joints cache their pose)
  {
    py::gil_scoped_release release;
    out->map = task::computeReachMap(chain, o);
  }
  if (!out->map.result) throwResult(out->map.result);
  return out;
}

py::dict voxelArrays(const PyReachMap& m) {
  const auto& v = m.map.voxels;
  const auto n = static_cast<py::ssize_t>(v.size());
  py::array_t<double> centres = newDoubles({n, 3}), fraction = newDoubles({n}), manip = newDoubles({n});
  py::array_t<std::uint32_t> reached({n});
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) centres.mutable_data()[3 * i + k] = v[i].centre(k);
    reached.mutable_data()[i] = v[i].reached;
    fraction.mutable_data()[i] = m.map.fraction(v[i]);
    manip.mutable_data()[i] = v[i].manipulability;
  }
  const auto k = static_cast<py::ssize_t>(m.map.orientations.size());
  py::array_t<double> rot = newDoubles({k, 3, 3});
  for (py::ssize_t i = 0; i < k; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rot.mutable_data()[9 * i + 3 * a + b] = m.map.orientations[i](a, b);
  return py::dict("centres"_a = centres, "reached"_a = reached, "fraction"_a = fraction, "manipulability"_a = manip,
                  "orientations"_a = rot);
}

py::tuple vec(const KDL::Vector& v) {
  return py::make_tuple(v.x(), v.y(), v.z());
}

py::dict geometryDict(const task::ReachGeometry& g) {
  return py::dict("envelope_radius"_a = g.envelope_radius, "inner_radius"_a = g.inner_radius,
                  "inner_radius_limits"_a = g.inner_radius_limits, "wrist_reach"_a = g.wrist_reach,
                  "hole_radius"_a = g.hole_radius, "shoulder_radius"_a = g.shoulder_radius,
                  "shoulder_height"_a = g.shoulder_height, "a1_point"_a = vec(g.a1_point),
                  "a1_direction"_a = vec(g.a1_direction), "wrist_at_zero"_a = vec(g.wrist_at_zero),
                  "tip_offset"_a = g.tip_offset, "max_manipulability"_a = g.max_manipulability);
}

py::dict summaryDict(const task::ReachSummary& s) {
  return py::dict("voxels"_a = s.voxels, "candidates"_a = s.candidates, "reachable"_a = s.reachable,
                  "dexterous"_a = s.dexterous, "targets"_a = s.targets, "reached_targets"_a = s.reached_targets,
                  "voxel_volume"_a = s.voxel_volume, "reachable_volume"_a = s.reachable_volume,
                  "dexterous_volume"_a = s.dexterous_volume, "max_wrist_radius"_a = s.max_wrist_radius,
                  "min_wrist_radius"_a = s.min_wrist_radius, "max_wrist_from_a2"_a = s.max_wrist_from_a2,
                  "min_wrist_from_a2"_a = s.min_wrist_from_a2, "max_point_radius"_a = s.max_point_radius,
                  "min_point_radius"_a = s.min_point_radius, "max_manipulability"_a = s.max_manipulability,
                  "best_voxel"_a = vec(s.best_voxel), "simd"_a = ik::simdLevelName(s.simd), "threads"_a = s.threads);
}

py::object manipulability(const PyChain& c, py::handle q) {
  const ik::OpwExtraction e = ik::extractOpwModel(c.chain->chain);
  if (!e.ok) raiseText("reach.manipulability: chain: the chain is not OPW-class: " + e.message);
  bool batch = false;
  const DoubleArray rows = toJointRows(q, 6, "reach.manipulability: q", &batch);
  const auto n = rows.ndim() == 1 ? py::ssize_t{1} : rows.shape(0);
  py::array_t<double> out = newDoubles({n});
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) out.mutable_data()[i] = task::opwManipulability(e.model, rows.data() + 6 * i);
  }
  if (!batch) return py::float_(out.data()[0]);
  return std::move(out);
}

}  // namespace

void bindReach(py::module_& m) {
  py::module_ r = m.def_submodule("_reach", "The C++ side of kuka_kdl.reach (use that module).");
  py::class_<PyReachMap> map(r, "Map", "A computed task::ReachMap with its report header.");
  map.def_property_readonly(
         "resolution", [](const PyReachMap& p) { return p.map.resolution; }, "voxel edge (m)")
      .def_property_readonly(
          "point", [](const PyReachMap& p) { return p.map.point == task::ReachPoint::tip ? "tip" : "wrist_centre"; },
          "what a voxel centre stands for")
      .def_property_readonly(
          "shape", [](const PyReachMap& p) { return py::make_tuple(p.map.nx, p.map.ny, p.map.nz); }, "(nx, ny, nz)")
      .def("arrays", &voxelArrays, "centres, reached, fraction, manipulability, orientations (new numpy arrays)")
      .def(
          "geometry", [](const PyReachMap& p) { return geometryDict(p.map.geometry); }, "task::ReachGeometry")
      .def(
          "summary", [](const PyReachMap& p) { return summaryDict(p.map.summary); }, "task::ReachSummary");
  // task::reachJson (slice_z None: the wrist centre's height at all axes 0), reachSummaryText, reachCsv.
  bindReport(
      map,
      +[](const PyReachMap& p, std::optional<double> slice_z) {
        return task::reachJson(p.header, p.map, slice_z ? *slice_z : p.map.geometry.wrist_at_zero.z());
      },
      +[](const PyReachMap& p) { return task::reachSummaryText(p.header, p.map); },
      +[](const PyReachMap& p) { return task::reachCsv(p.map); }, "slice_z"_a = py::none());
  r.def("compute", &compute, "chain"_a, "resolution"_a, "directions"_a, "turns"_a, "orientation"_a, "point"_a,
        "region"_a, "threads"_a, "progress"_a, "max_targets"_a,
        "task::computeReachMap with the GIL released; ValueError for bad options.");
  r.def("manipulability", &manipulability, "chain"_a, "q"_a, "task::opwManipulability of (6,) or (N, 6) joint values.");
  r.attr("MAX_VOXELS") = task::kMaxReachVoxels;
  r.attr("MAX_ORIENTATIONS") = task::kMaxReachOrientations;
  r.attr("DEFAULT_MAX_TARGETS") = task::ReachOptions{}.max_targets;
}

}  // namespace kuka_kdl::python
