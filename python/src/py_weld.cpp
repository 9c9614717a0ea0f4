// kuka_kdl._kuka_kdl._weld: the welding job (task::runWeldJob) on a model's chain (RobotModel::toolChainEnds),
// with the cell built as `kuka-kdl weld` builds it (tools/kuka-kdl/cmd_weld.cpp), run with the GIL
// released; the result's fields bound from task::WeldResult (Python objects as the CLI's JSON has them, and
// numpy arrays), the job kept for its reports (task::weldJson, weldSummaryText, weldSamplesCsv) and its KRL
// export (task::writeKrl, the NAME.src / NAME.dat of `kuka-kdl weld --out`). The Pythonic layer (the
// program rule, the WeldJob object) is python/kuka_kdl/weld.py.
#include "bindings.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/task/krl.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_program.hpp>
#include <kuka_kdl/task/weld_report.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

// A KUKA X, Y, Z, A, B, C (mm, deg) 6-sequence or a 4x4 homogeneous matrix (m).
KDL::Frame toCellFrame(py::handle obj, const std::string& what) {
  const DoubleArray a = toDoubleArray(obj, what);
  if (a.ndim() == 1 && a.shape(0) == 6) {
    const double* v = a.data();
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(v[i])) throw py::value_error(what + ": X, Y, Z, A, B, C must be finite");
    return conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    const KDL::Frame f = toFrame(obj, what);
    double off = 0;  // max |R^T R - I|
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (!std::isfinite(f.M(i, j)) || !std::isfinite(f.p(i))) throw py::value_error(what + ": must be finite");
        double dot = 0;
        for (int k = 0; k < 3; ++k) dot += f.M(k, i) * f.M(k, j);
        off = std::max(off, std::abs(dot - (i == j ? 1.0 : 0.0)));
      }
    if (off > 1e-6 || KDL::dot(f.M.UnitX() * f.M.UnitY(), f.M.UnitZ()) < 0)
      throw py::value_error(what +
                            ": the rotation part of the 4x4 matrix is not a rotation (orthonormal to 1e-6, det +1)");
    return f;
  }
  throw py::value_error(what + ": expected KUKA X, Y, Z, A, B, C (mm, deg), shape (6,), or a 4x4 matrix, got shape " +
                        shapeText(a));
}

// The cell of the options over the program's (or cell file's) robot lines over the defaults for the chain,
// checked by task::validateWeldCell (its message as the ValueError) and HOME against the chain's limits.
task::WeldCell weldCell(const std::string& who, const task::WeldProgram& program, const model::KinematicChain& chain,
                        py::handle home, py::handle placement, py::handle tool, py::handle payload, py::handle status,
                        double dt, double ptp_override) {
  task::WeldCell cell = task::defaultWeldCell(chain);
  if (const core::Result r = task::applyCellRobot(program.robot, chain, cell); !r)
    throw py::value_error(who + ": " + r.message);
  if (!home.is_none()) {
    const DoubleArray q = toDoubleArray(home, who + ": home");
    if (q.ndim() != 1 || q.shape(0) != static_cast<py::ssize_t>(chain.dof()))
      throw py::value_error(who + ": home: expected " + std::to_string(chain.dof()) +
                            " joint values (rad), got shape " + shapeText(q));
    cell.home.resize(chain.dof());
    for (unsigned i = 0; i < chain.dof(); ++i) cell.home(i) = q.data()[i];
  }
  if (!placement.is_none()) cell.placement = toCellFrame(placement, "weld.run: placement");
  if (!tool.is_none()) cell.tool = toCellFrame(tool, "weld.run: tool");
  if (!payload.is_none()) cell.payload = payload.cast<double>();
  cell.dt = dt;
  cell.ptp_override = ptp_override;
  cell.status = intArgument<int>(status, who + ": status", INT_MIN, INT_MAX);  // (its range: validateWeldCell)
  const core::Result r = task::validateWeldCell(cell);
  if (!r) raiseText(r.message);
  if (const core::Result j = task::validateWeldJob(chain, program, cell); !j && j.where == "cell.home")
    raiseText(who + ": " + j.message);
  cell.ptp_override = std::round(ptp_override * 100) / 100;  // whole percent, as the CLI ($VEL_AXIS)
  return cell;
}

// The chain of the job: base and tip as given, else the program's (or cell file's) base:/tip:, else
// RobotModel::toolChainEnds (flange when the model has it).
model::KinematicChain weldChain(const PyModel& robot, const task::WeldProgram& program, const std::string& base,
                                const std::string& tip) {
  const auto ends =
      robot.model->toolChainEnds(base.empty() ? program.robot.base : base, tip.empty() ? program.robot.tip : tip);
  return robot.model->chain(ends.base, ends.tip);  // this call's own copy
}

py::array_t<double> framesArray(const std::vector<KDL::Frame>& frames) {
  py::array_t<double> a = newDoubles({static_cast<py::ssize_t>(frames.size()), 4, 4});
  for (std::size_t i = 0; i < frames.size(); ++i) writeMatrix(frames[i], a.mutable_data() + 16 * i);
  return a;
}

// Rows of joint arrays (NaN where a row was not computed: a point the job did not solve).
template <class T, class Get>
py::array_t<double> jointRows(const std::vector<T>& items, unsigned dof, Get get) {
  py::array_t<double> a = newDoubles({static_cast<py::ssize_t>(items.size()), static_cast<py::ssize_t>(dof)});
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const KDL::JntArray& q = get(items[i]);
    for (unsigned k = 0; k < dof; ++k) d[i * dof + k] = k < q.rows() ? q(k) : std::numeric_limits<double>::quiet_NaN();
  }
  return a;
}

py::dict pointArrays(const task::WeldResult& r, unsigned dof) {
  std::vector<KDL::Frame> targets;
  py::array_t<double> task_frames = newDoubles({static_cast<py::ssize_t>(r.points.size()), 4, 4});
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    targets.push_back(r.points[i].target);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) task_frames.mutable_data()[16 * i + 4 * a + b] = r.points[i].task_frame(a, b);
  }
  return py::dict(
      "frames"_a = framesArray(targets), "task_frames"_a = task_frames,
      "q"_a = jointRows(r.points, dof, [](const task::WeldPoint& p) -> const KDL::JntArray& { return p.q; }));
}

py::dict sampleArrays(const task::WeldResult& r, unsigned dof) {
  const auto m = static_cast<py::ssize_t>(r.samples.size());
  py::array_t<double> t = newDoubles({m});
  py::array_t<int> segment({m});
  std::vector<KDL::Frame> tcp;
  for (py::ssize_t i = 0; i < m; ++i) {
    t.mutable_data()[i] = r.samples[i].t;
    segment.mutable_data()[i] = r.samples[i].segment;
    tcp.push_back(r.samples[i].tcp);
  }
  using S = task::WeldSample;
  return py::dict("t"_a = t, "segment"_a = segment,
                  "q"_a = jointRows(r.samples, dof, [](const S& s) -> const KDL::JntArray& { return s.q; }),
                  "qd"_a = jointRows(r.samples, dof, [](const S& s) -> const KDL::JntArray& { return s.qd; }),
                  "qdd"_a = jointRows(r.samples, dof, [](const S& s) -> const KDL::JntArray& { return s.qdd; }),
                  "tau"_a = jointRows(r.samples, dof, [](const S& s) -> const KDL::JntArray& { return s.tau; }),
                  "tcp"_a = framesArray(tcp));
}

// program: None (the built-in paper program), or a path (is_text false) or program text named source; with a
// cell file (a path, or None), its cell lines in place of the program's.
std::pair<task::WeldProgram, std::string> weldProgram(py::handle program, bool is_text, const std::string& source,
                                                      py::handle cell) {
  std::pair<task::WeldProgram, std::string> p;
  if (program.is_none()) {
    p = {task::paperProgram(), "built-in: programs/kr16ks_welding_paper.weld"};
  } else {
    const std::string value = program.cast<std::string>();
    p = is_text ? std::pair{task::parseProgram(value, source), source} : std::pair{task::loadProgram(value), value};
  }
  if (cell.is_none()) return p;
  const std::string path = cell.cast<std::string>();
  return {task::withCell(std::move(p.first), task::loadCellFile(path)), p.second + ", cell " + path};
}

// The model the program's (or cell file's) robot: line names (a built-in name or a resolved path), or None.
py::object programRobot(py::handle program, bool is_text, const std::string& source, py::handle cell) {
  const std::string model = weldProgram(program, is_text, source, cell).first.robot.model;
  return model.empty() ? py::object(py::none()) : py::object(py::str(model));
}

// A job's program, cell and result, kept for its reports and its KRL export (task::writeKrl).
struct PyWeldRun {
  task::WeldProgram program;
  task::WeldCell cell;
  task::WeldResult result;
  task::WeldReportInputs inputs;
  std::vector<std::string> joint_names;
  KDL::Chain chain;              ///< the job's chain (whether KRL can be written: task::krlProblem)
  std::string massless_warning;  ///< dynamics::masslessWarning of the chain ("" when its moving links have mass)
};

// A number as json.loads gives it back from the CLI's JSON: a float, or None where the JSON has null
// (nlohmann writes NaN and +-inf, an unlimited joint's bounds, as null).
py::object number(double v) {
  return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
}

py::list numbers(const double* v, std::size_t n) {
  py::list l;
  for (std::size_t i = 0; i < n; ++i) l.append(number(v[i]));
  return l;
}

// A 4x4 matrix by rows, flat (16) or nested (4 x 4), as weldJson writes frames.
py::list matrixRows(const Eigen::Matrix4d& m, bool nested) {
  py::list l;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix<double, 1, 4> row = m.row(i);
    py::list r = numbers(row.data(), 4);
    if (nested)
      l.append(r);
    else
      for (py::handle v : r) l.append(v);
  }
  return l;
}

Eigen::Matrix4d homogeneous(const KDL::Frame& f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) m(i, k) = f.M(i, k);
    m(i, 3) = f.p(i);
  }
  return m;
}

// One point as weldJson's "points" entry (task/weld/weld_report.cpp), field for field.
py::dict pointDict(const task::WeldPoint& p, const task::ProgramPoint& pp) {
  const bool printed = pp.paper_frame.has_value();
  py::dict d("index"_a = p.index, "motion"_a = task::toString(p.motion), "move"_a = task::toString(pp.move.kind),
             "description"_a = messageText(pp.description), "frame"_a = matrixRows(p.task_frame, false));
  d["paper_frame"] = printed ? py::object(matrixRows(pp.paper_frame->m, false)) : py::object(py::none());
  d["paper_reference"] = printed ? py::object(messageText(pp.paper_frame->reference)) : py::object(py::none());
  d["max_abs_diff"] = printed ? number(p.paper.max_abs_diff) : py::object(py::none());
  d["errata"] = p.paper.errata.empty() ? py::object(py::none()) : py::object(messageText(p.paper.errata));
  d["target"] = matrixRows(homogeneous(p.target), true);
  if (p.q.rows() != 6) {
    d["q"] = py::none();
    return d;
  }
  d["q"] = numbers(p.q.data.data(), 6);
  d["status"] = int(p.status);
  d["turn"] = int(p.turn);
  d["fk_error_m"] = number(p.fk_error_m);
  d["fk_error_rad"] = number(p.fk_error_rad);
  return d;
}

py::dict jointDict(const task::JointUsage& u) {
  return py::dict("name"_a = messageText(u.name), "min_q"_a = number(u.min_q), "max_q"_a = number(u.max_q),
                  "lower"_a = number(u.lower), "upper"_a = number(u.upper), "max_abs_qd"_a = number(u.max_abs_qd),
                  "velocity_limit"_a = number(u.velocity_limit), "max_abs_qdd"_a = number(u.max_abs_qdd),
                  "acceleration_limit"_a = number(u.acceleration_limit), "max_abs_tau"_a = number(u.max_abs_tau),
                  "effort_limit"_a = number(u.effort_limit));
}

py::object contactDict(const std::optional<task::PathContact>& c) {
  if (!c) return py::none();
  return py::dict("sample"_a = c->sample, "t"_a = number(c->t), "segment"_a = c->segment,
                  "group_a"_a = messageText(c->group_a), "group_b"_a = messageText(c->group_b),
                  "distance_m"_a = number(c->distance),
                  "point"_a = numbers(std::array<double, 3>{c->point.x(), c->point.y(), c->point.z()}.data(), 3));
}

// weldJson's "collisions" as json.loads gives it back.
py::dict collisionsDict(const task::PathCollisions& c) {
  if (!c.checked) return py::dict("checked"_a = false);
  return py::dict("checked"_a = true, "samples"_a = c.samples, "pairs"_a = c.pairs, "colliding_samples"_a = c.colliding,
                  "tool_shapes"_a = messageTexts(c.tool), "objects"_a = messageTexts(c.objects),
                  "first_collision"_a = contactDict(c.first), "min_clearance"_a = contactDict(c.clearance));
}

// The fields of weld.WeldJob from the result itself (the values json.loads gives of weldJson's).
py::dict fieldsDict(const PyWeldRun& w) {
  const task::WeldResult& r = w.result;
  py::list points, joints;
  for (const task::WeldPoint& p : r.points) points.append(pointDict(p, w.program.points.at(p.index - 1)));
  for (const task::JointUsage& u : r.joints) joints.append(jointDict(u));
  py::dict margins("min_limit_margin_deg"_a = number(r.min_limit_margin_deg),
                   "min_abs_a5_deg"_a = number(r.min_abs_a5_deg),
                   "min_wrist_axis_distance_m"_a = number(r.min_wrist_axis_distance),
                   "max_reach_ratio"_a = number(r.max_reach_ratio));
  py::dict d("program"_a = messageText(w.inputs.program_label), "program_name"_a = messageText(w.program.name),
             "model"_a = messageText(w.inputs.header.model), "feasible_statuses"_a = r.feasible_statuses,
             "points"_a = points, "joints"_a = joints, "margins"_a = margins);
  d["message"] = r.solved() ? py::object(py::none()) : py::object(messageText(r.result.message));
  d["collisions"] = collisionsDict(r.collisions);
  d["violations"] = messageTexts(r.violations);
  d["notes"] = messageTexts(r.notes);
  d["duration_s"] = number(r.duration);
  d["payload_kg"] = number(w.cell.payload);
  return d;
}

py::tuple krl(const PyWeldRun& w, const std::string& name) {
  if (!task::isValidKrlName(name)) throw py::value_error("WeldJob.krl: name: " + task::krlNameProblem(name));
  if (!w.result.solved())
    raiseText("WeldJob.krl: the job is not solved (" + w.result.result.message + "): nothing to export");
  if (const std::string why = task::krlProblem(w.chain); !why.empty())
    raiseText("WeldJob.krl: " + why + "; WeldJob.joint_program() gives the joint-space program");
  const task::KrlModule k = task::writeKrl(name, w.program, w.cell, w.result);
  return py::make_tuple(messageText(k.src), messageText(k.dat));
}

// task::jointProgramCsv, jointProgramJson: the weld_program.csv / .json of `kuka-kdl weld --out` on any arm.
py::tuple jointProgram(const PyWeldRun& w) {
  if (!w.result.solved())
    raiseText("WeldJob.joint_program: the job is not solved (" + w.result.result.message + "): nothing to export");
  return py::make_tuple(messageText(task::jointProgramCsv(w.program, w.cell, w.result, w.joint_names)),
                        messageText(task::jointProgramJson(w.inputs, w.program, w.cell, w.result, w.joint_names)));
}

// The dict of a job for weld.WeldJob: its outcome, fields, arrays and the kept run (for its reports and KRL).
py::dict jobDict(std::unique_ptr<PyWeldRun> w, unsigned dof) {
  const task::WeldResult& r = w->result;
  py::dict out("outcome"_a = core::toString(r.result.outcome), "solved"_a = r.solved(),
               "where"_a = messageText(r.result.where), "status"_a = r.status, "samples"_a = sampleArrays(r, dof));
  out["points"] = pointArrays(r, dof);
  out["massless_warning"] = messageText(w->massless_warning);
  out["fields"] = fieldsDict(*w);
  out["native"] = py::cast(std::move(w));
  return out;
}

// The robot's collision model for the job's stage 6 (collisions=True: the CLI's default), its meshes read
// beside the URDF and in package_paths (then $ROS_PACKAGE_PATH).
void addCollisionModel(const PyModel& robot, bool collisions, const std::vector<std::string>& package_paths,
                       task::WeldCell& cell) {
  if (!collisions) return;
  collision::MeshOptions meshes;
  meshes.package_paths = package_paths;
  cell.collision =
      std::make_shared<collision::CollisionModel>(collision::CollisionModel::fromModel(*robot.model, meshes));
}

py::dict run(const PyModel& robot, py::handle program, bool is_text, const std::string& source, py::handle cell,
             const std::string& base, const std::string& tip, py::handle home, py::handle placement, py::handle tool,
             py::handle payload, py::handle status, double dt, double ptp_override, py::handle max_samples,
             bool collisions, const std::vector<std::string>& package_paths) {
  auto [prog, label] = weldProgram(program, is_text, source, cell);
  const model::KinematicChain chain = weldChain(robot, prog, base, tip);
  auto w = std::make_unique<PyWeldRun>();
  w->program = std::move(prog);
  w->chain = chain.chain;
  w->massless_warning = dynamics::masslessWarning(chain);
  w->cell = weldCell("weld.run", w->program, chain, home, placement, tool, payload, status, dt, ptp_override);
  w->cell.max_samples = intArgument<std::size_t>(max_samples, "weld.run: max_samples", 1, SIZE_MAX);
  addCollisionModel(robot, collisions, package_paths, w->cell);
  const auto progress = pythonProgress();  // Ctrl-C stops the job (KeyboardInterrupt)
  w->inputs = {{robot.model->source(), robot.model->name(), chain.base, chain.tip}, label};
  w->joint_names = chain.jointNames();
  {
    py::gil_scoped_release release;
    w->result = task::runWeldJob(chain, w->program, w->cell, progress);
  }
  return jobDict(std::move(w), chain.dof());
}

double gridValue(const py::dict& grid, const char* key, double value) {
  return grid.contains(key) ? grid[key].cast<double>() : value;
}

// The grid of the dict (keys as the PlacementGrid fields; the others keep their defaults).
task::PlacementGrid placementGrid(const py::dict& g, py::handle threads) {
  task::PlacementGrid grid;
  const std::pair<const char*, double*> fields[] = {{"x_min", &grid.x_min},
                                                    {"x_max", &grid.x_max},
                                                    {"y_min", &grid.y_min},
                                                    {"y_max", &grid.y_max},
                                                    {"z_min", &grid.z_min},
                                                    {"z_max", &grid.z_max},
                                                    {"step", &grid.step},
                                                    {"a_min", &grid.a_min},
                                                    {"a_max", &grid.a_max},
                                                    {"a_step", &grid.a_step},
                                                    {"max_reach_ratio", &grid.max_reach_ratio},
                                                    {"min_wrist_axis_distance", &grid.min_wrist_axis_distance},
                                                    {"dt", &grid.dt}};
  for (const auto& [name, field] : fields) *field = gridValue(g, name, *field);
  grid.threads = intArgument<unsigned>(threads, "weld.search_placement: threads", 0, 256);
  return grid;
}

py::dict searchPlacement(const PyModel& robot, py::handle program, bool is_text, const std::string& source,
                         py::handle cell, const std::string& base, const std::string& tip, py::handle home,
                         py::handle tool, py::handle payload, py::handle status, double ptp_override, const py::dict& g,
                         py::handle threads, py::handle progress, bool collisions,
                         const std::vector<std::string>& package_paths) {
  auto [prog, label] = weldProgram(program, is_text, source, cell);
  const model::KinematicChain chain = weldChain(robot, prog, base, tip);
  task::PlacementGrid grid = placementGrid(g, threads);
  auto w = std::make_unique<PyWeldRun>();
  w->program = std::move(prog);
  w->chain = chain.chain;
  w->massless_warning = dynamics::masslessWarning(chain);
  w->cell = weldCell("weld.search_placement", w->program, chain, home, py::none(), tool, payload, status, grid.dt,
                     ptp_override);
  addCollisionModel(robot, collisions, package_paths, w->cell);
  const auto hook = pythonProgress(progress);
  grid.progress = [hook](long done, long total) {
    hook(static_cast<std::size_t>(done), static_cast<std::size_t>(total));
  };
  w->inputs = {{robot.model->source(), robot.model->name(), chain.base, chain.tip}, label};
  w->joint_names = chain.jointNames();
  task::PlacementSearchResult s;
  {
    py::gil_scoped_release release;
    s = task::searchPlacement(chain, w->program, w->cell, grid);
    if (s.found()) {
      w->cell.placement = s.placement;
      w->result = std::move(s.job);
    }
  }
  if (s.result.outcome == core::Outcome::invalid_input)
    raiseText("weld.search_placement: " + s.result.where + ": " + s.result.message);
  py::dict out("found"_a = s.found(), "outcome"_a = core::toString(s.result.outcome),
               "message"_a = messageText(s.result.message), "score"_a = s.score, "evaluated"_a = s.evaluated,
               "accepted"_a = s.accepted, "placement"_a = matrixArray(s.placement));
  py::dict rejected;
  for (const auto& [why, n] : s.rejected) rejected[py::str(why)] = n;
  out["rejected"] = rejected;
  out["massless_warning"] = messageText(w->massless_warning);
  if (s.best_rejected)
    out["best_rejected"] =
        py::dict("placement"_a = matrixArray(s.best_rejected->placement), "reason"_a = s.best_rejected->reason,
                 "detail"_a = messageText(s.best_rejected->detail));
  else
    out["best_rejected"] = py::none();
  out["job"] = s.found() ? py::object(jobDict(std::move(w), chain.dof())) : py::object(py::none());
  return out;
}

}  // namespace

void bindTask(py::module_& m) {
  py::module_ w = m.def_submodule("_weld", "The C++ side of kuka_kdl.weld (use that module).");
  py::class_<PyWeldRun> run_class(w, "Run", "A weld job's program, cell and result (for its reports and KRL export).");
  run_class.def("krl", &krl, "name"_a, "task::writeKrl: (src, dat) text of the KRL module name (NAME.src, NAME.dat).");
  run_class.def("joint_program", &jointProgram,
                "task::jointProgramCsv, jointProgramJson: (csv, json) text of the joint-space program.");
  // task::weldJson, weldSummaryText, weldSamplesCsv (summary.json, summary.txt, weld_path.csv of --out).
  bindReport(
      run_class, +[](const PyWeldRun& r) { return task::weldJson(r.inputs, r.program, r.cell, r.result); },
      +[](const PyWeldRun& r) { return task::weldSummaryText(r.inputs, r.program, r.cell, r.result); },
      +[](const PyWeldRun& r) { return task::weldSamplesCsv(r.result, r.joint_names); });
  w.def("program_robot", &programRobot, "program"_a, "is_text"_a, "source"_a, "cell"_a,
        "The model the program's (or the cell file's) robot: line names, or None.");
  w.def("run", &run, "robot"_a, "program"_a, "is_text"_a, "source"_a, "cell"_a, "base"_a, "tip"_a, "home"_a,
        "placement"_a, "tool"_a, "payload"_a, "status"_a, "dt"_a, "ptp_override"_a, "max_samples"_a, "collisions"_a,
        "package_paths"_a,
        "task::runWeldJob on robot's chain (RobotModel::toolChainEnds) (Ctrl-C stops it): a dict of outcome, solved, "
        "where, status, fields (as json.loads of task::weldJson has them), samples and points arrays, native.");
  w.def("search_placement", &searchPlacement, "robot"_a, "program"_a, "is_text"_a, "source"_a, "cell"_a, "base"_a,
        "tip"_a, "home"_a, "tool"_a, "payload"_a, "status"_a, "ptp_override"_a, "grid"_a, "threads"_a, "progress"_a,
        "collisions"_a, "package_paths"_a,
        "task::searchPlacement on robot's chain with the GIL released: a dict of found, outcome, message, score, "
        "evaluated, accepted, rejected (per reason), best_rejected, placement (4x4) and job (run's dict, or None).");
  w.attr("MAX_PLACEMENTS") = task::kMaxPlacements;
  w.attr("DEFAULT_MAX_SAMPLES") = task::WeldCell{}.max_samples;
  w.def(
      "paper_program_text", [] { return task::paperProgramText(); }, "The built-in paper program's text.");
}

}  // namespace kuka_kdl::python
