/// \file
/// \brief The interactive 3-D view of a cell as one self-contained HTML page (kuka_kdl::view): the arm
///        in its URDF geometry, its frames and joint axes, joint sliders with the page's own forward
///        kinematics (the KDL chain's segment data, composed as KDL::ChainFkSolverPos_recursive does),
///        KUKA X, Y, Z, A, B, C and Status/Turn, and optionally a weld job's or trajectory study's path
///        and the validator's findings. docs/view.md describes the page and its test interface
///        (window.kukaView).
///
/// The library builds the page as text; the caller reads the files (three.js, meshes, and for `kuka-kdl view
/// --weld DIR` the job's output) and writes the page. A job just run gives its path by pathOf. Nothing here
/// prints.
#pragma once

#include <kuka_kdl/core/error.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/validation/report.hpp>

#include <kdl/frames.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::view {

/// \brief An output file of `kuka-kdl weld --out` or `kuka-kdl trajectory` that cannot be read as such:
///        where() names the file and the line or field ("weld_path.csv: line 12").
class ViewInputError : public core::InputError {
 public:
  using core::InputError::InputError;
};

/// \brief One programmed point of a weld job.
struct PathPoint {
  int index = 0;
  std::string motion;       ///< "PTP", "LIN"
  std::string description;  ///< as in the program
  std::string errata;       ///< the paper's errata flag of this point, empty if none
  KDL::Frame target;        ///< the TCP in the chain's base
  std::vector<double> q;    ///< the solved joint values (empty if the point was not solved)
  int status = -1, turn = -1;
};

/// \brief One sample of a path: the time, the TCP and the joint values.
struct PathSample {
  double t = 0;
  std::string motion;  ///< "PTP", "LIN"; empty for a trajectory study
  int segment = 0;
  KDL::Vector tcp;  ///< in the chain's base (m)
  std::vector<double> q;
};

/// \brief A path to show: a weld job (kind "weld") or a trajectory study (kind "trajectory").
struct PathView {
  std::string kind = "weld";
  std::string label;  ///< the program or the study, for the page's panel
  std::vector<PathSample> samples;
  std::vector<PathPoint> points;
  std::optional<KDL::Frame> workpiece;  ///< the workpiece (task) frame in the base, if known
  std::optional<KDL::Frame> tool;       ///< the flange -> TCP frame (the torch), if known
};

/// \brief The path of a solved weld job (task::WeldResult::solved) from the result itself, in full
///        precision: the same as weldPathFromFiles reads back from the job's summary.json and
///        weld_path.csv (which hold 9 significant digits). \p program and \p cell are the job's;
///        \p program_label names the program in the page's panel (task::WeldReportInputs::program_label).
/// \throws std::out_of_range for a result that is not \p program's (a point or segment index outside it).
PathView pathOf(const task::WeldResult& result, const task::WeldProgram& program, const task::WeldCell& cell,
                const std::string& program_label);

/// \brief The path of a trajectory study from its result and its options, in full precision: the same as
///        trajectoryPathFromFiles reads back from the study's summary.json and trajectory.csv.
PathView pathOf(const task::StudyResult& result, const task::StudyOptions& options);

/// \brief The weld job of `kuka-kdl weld --out DIR` from its summary.json and weld_path.csv texts.
/// \p source names the folder in messages. \throws ViewInputError (not JSON, a field missing or of the
///        wrong type, a CSV row with the wrong number of fields or a non-number, no samples).
PathView weldPathFromFiles(const std::string& summary_json, const std::string& weld_path_csv,
                           const std::string& source);

/// \brief The study of `kuka-kdl trajectory --out DIR` from its summary.json and trajectory.csv texts.
/// \throws ViewInputError as weldPathFromFiles.
PathView trajectoryPathFromFiles(const std::string& summary_json, const std::string& trajectory_csv,
                                 const std::string& source);

/// \brief A mesh file a visual refers to, as the caller found it. The page embeds \p bytes only when they
///        pass meshProblem (a structural STL or COLLADA check), each file once.
struct MeshFile {
  std::string format;   ///< "stl" or "dae" (embedded and drawn); anything else is drawn as a placeholder box
  std::string bytes;    ///< the file's content (empty: not found, or not to be embedded)
  std::string note;     ///< why it is not drawn as itself ("not found beside the URDF", ...), or empty
  std::string same_as;  ///< another name in PageInputs::meshes for the same file: drawn from that one's bytes
  std::string outside;  ///< the file's real path when it lies outside the model's folders (allowed by the
                        ///< caller; the panel names it), else empty
};

/// \brief Why \p bytes cannot be drawn as a mesh of \p format ("stl", "dae"; anything else is never drawn),
///        as a phrase after the mesh's name ("is not an STL file (...)"), or empty when they look like one:
///        a binary STL (80-byte header, a triangle count, 50 bytes a triangle, the size exact), an ASCII
///        STL ("solid" first, with facet and vertex lines) or XML whose root element is COLLADA.
std::string meshProblem(const std::string& format, const std::string& bytes);

/// \brief What the page shows.
struct PageInputs {
  const model::RobotModel* model = nullptr;      ///< required
  const model::KinematicChain* chain = nullptr;  ///< required: the chain of the sliders and of fk(q)
  std::vector<double> joints;                    ///< initial joint values (rad); empty: zeros
  std::optional<PathView> path;
  const validation::Report* report = nullptr;  ///< the validator's findings, if any
  std::map<std::string, MeshFile> meshes;      ///< by the filename as written in the URDF
  std::string three_js;                        ///< three.min.js (Debian libjs-three), required
  std::string orbit_controls_js;               ///< examples/js/controls/OrbitControls.js, required
  std::string collada_loader_js;               ///< examples/js/loaders/ColladaLoader.js: only to draw DAE meshes
  std::string title;                           ///< the page's title; empty: "kuka-kdl view: <robot>"
};

/// \brief The mesh filenames the model's visuals refer to, each once, in order of appearance.
std::vector<std::string> meshFilenames(const model::RobotModel& model);

/// \brief The scene data the page embeds, as JSON text: robot, base, tip, tree (every segment of the
///        KDL tree with its parent, joint and f_tip), chain (the chain's segments as KDL stores them:
///        joint type, origin, axis, scale, offset, f_tip), joints (names, limits), links (visuals,
///        collisions, centre of mass), opw (the constants of Status, or null), path, findings.
/// \throws std::invalid_argument for a missing model or chain, or a wrong number of initial joints.
std::string sceneJson(const PageInputs& inputs);

/// \brief The whole page: HTML with three.js, OrbitControls, the scene data and the viewer inlined (no
///        network access, no server). The data (the scene, mesh names) is inlined as JSON with every '<'
///        written \u003c and U+2028/U+2029 escaped, and the script code with "</" as "<\\/", so that no
///        text given can end a script element early or open an HTML comment in it.
/// \throws std::invalid_argument as sceneJson, for an empty three.js or OrbitControls text, and for script
///         code holding "<!--" or "<script" (which could not be inlined safely).
std::string buildPage(const PageInputs& inputs);

}  // namespace kuka_kdl::view
