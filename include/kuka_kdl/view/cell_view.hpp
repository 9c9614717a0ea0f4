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

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/error.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/urdf_comments.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/validation/report.hpp>

#include <kdl/frames.hpp>

#include <map>
#include <optional>
#include <string>
#include <utility>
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

/// \brief A pair of collision groups (links, tool shapes, cell objects) at one sample of a path.
struct ContactView {
  std::size_t sample = 0;  ///< index into PathView::samples
  double t = 0;            ///< s
  std::string group_a, group_b;
  double distance = 0;  ///< m; < 0: the penetration depth
};

/// \brief A weld program's cell object or tool shape (task::CellShape) as the page draws it.
struct ShapeView {
  std::string name;
  std::string shape;         ///< box, cylinder, sphere, half_space, mesh (a mesh is drawn as its name only)
  std::vector<double> size;  ///< box: x y z; cylinder: radius length; sphere: radius (m)
  std::string mesh_file;     ///< mesh: the file
  KDL::Frame pose;           ///< an object: in the chain's base (frame=workpiece composed with the placement);
                             ///< a tool shape: in the flange frame
};

/// \brief The weld job's collision check along its path (task::PathCollisions), per sample.
struct PathCollisionsView {
  bool checked = false;           ///< the job checked collisions (and the files have the columns)
  std::vector<double> clearance;  ///< per sample when checked: least signed distance (m; +inf: no pair)
  std::vector<int> collision;     ///< per sample when checked: index into pairs of its first pair in collision, -1
  std::vector<std::pair<std::string, std::string>> pairs;  ///< the pairs \c collision names
  std::optional<ContactView> first;                        ///< the first sample in collision, with its pair
  std::optional<ContactView> least;                        ///< the least clearance of the path, where it is
};

/// \brief A path to show: a weld job (kind "weld") or a trajectory study (kind "trajectory").
struct PathView {
  std::string kind = "weld";
  std::string label;  ///< the program or the study, for the page's panel
  std::vector<PathSample> samples;
  std::vector<PathPoint> points;
  std::optional<KDL::Frame> workpiece;  ///< the workpiece (task) frame in the base, if known
  std::optional<KDL::Frame> tool;       ///< the flange -> TCP frame (the torch), if known
  std::optional<double> payload;        ///< the torch's mass at the flange (kg), if known
  PathCollisionsView collisions;        ///< a weld job's collision check (not checked: empty)
  std::vector<ShapeView> objects;       ///< a weld program's cell objects, in the base
  std::vector<ShapeView> tool_shapes;   ///< a weld program's torch shapes, in the flange frame
  /// A weld program's allow_collision pairs (for the --joints state's check, stateCollisions).
  std::vector<std::pair<std::string, std::string>> allowed;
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

/// \brief The weld job of `kuka-kdl weld --out DIR` from its summary.json and weld_path.csv texts: with the
///        collision check when the CSV has the columns clearance, collision_a, collision_b (RFC 4180 quoting)
///        and summary.json the key collisions, and the cell's shapes from its key cell_shapes (folders from
///        before the check, without them, load with nothing checked and no shapes).
/// \p source names the folder in messages. \throws ViewInputError (not JSON, a field missing or of the
///        wrong type, a CSV row with the wrong number of fields or a non-number, no samples).
PathView weldPathFromFiles(const std::string& summary_json, const std::string& weld_path_csv,
                           const std::string& source);

/// \brief The study of `kuka-kdl trajectory --out DIR` from its summary.json and trajectory.csv texts.
/// \throws ViewInputError as weldPathFromFiles.
PathView trajectoryPathFromFiles(const std::string& summary_json, const std::string& trajectory_csv,
                                 const std::string& source);

/// \brief The collision check of the sliders' initial state (`kuka-kdl view --joints`): the page has no
///        collision code, so it shows these only while the sliders are at \c q.
struct StateCollisionsView {
  std::vector<double> q;                                   ///< the chain's joint values checked (rad)
  std::vector<std::pair<std::string, std::string>> pairs;  ///< every pair of groups in collision
  std::optional<ContactView> least;                        ///< the pair of least signed distance (sample 0, t 0)
  std::string checked;  ///< what was checked ("self-collision without adjacent links; ...")
};

/// \brief State \p q of \p chain in \p model (FCL, collision::CollisionModel::check): the links'
///        self-collision without adjacent pairs (collision::adjacentPairs) and, given \p path, its tool shapes
///        (on the chain's tip) and cell objects, its allowed pairs not checked. Every pair in collision (the
///        check repeated with each pair found disabled) and the least distance.
/// \throws std::invalid_argument (a chain joint the model does not have, a wrong number of values),
///         collision::CollisionError (a path's mesh that cannot be read).
StateCollisionsView stateCollisions(const collision::CollisionModel& model, const model::KinematicChain& chain,
                                    const std::vector<double>& q, const PathView* path = nullptr);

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
  std::optional<StateCollisionsView> state_collisions;  ///< the check of \c joints (stateCollisions), if made
  const validation::Report* report = nullptr;           ///< the validator's findings, if any
  std::vector<model::AssumedValue> assumed;             ///< the model's ASSUMED values (model::assumedValues), if known
  std::map<std::string, MeshFile> meshes;               ///< by the filename as written in the URDF
  std::string three_js;                                 ///< three.min.js (Debian libjs-three), required
  std::string orbit_controls_js;                        ///< examples/js/controls/OrbitControls.js, required
  std::string collada_loader_js;  ///< examples/js/loaders/ColladaLoader.js: only to draw DAE meshes
  std::string title;              ///< the page's title; empty: "kuka-kdl view: <robot>"
};

/// \brief The mesh filenames the model's visuals refer to, each once, in order of appearance.
std::vector<std::string> meshFilenames(const model::RobotModel& model);

/// \brief The scene data the page embeds, as JSON text: robot, base, tip, tree (every segment of the
///        KDL tree with its parent, joint and f_tip), chain (the chain's segments as KDL stores them:
///        joint type, origin, axis, scale, offset, f_tip), joints (names, limits), links (visuals,
///        collisions, centre of mass), opw (the constants of Status, or null), path (with its collisions,
///        objects and tool_shapes, the torch's payload, and whether its tool and payload are the assumed
///        defaults of task::defaultWeldCell), state_collisions, findings, assumed (PageInputs::assumed).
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
