/// \file
/// \brief A welding program as data: a start frame and, per point, a move relative to the previous
///        frame (Cartesian, cylindrical or spherical, as in the KR-16KS welding paper, §III.B), with the
///        paper's printed matrices beside it; the composition of the frames and their check against
///        the printed ones (errata). Pure Eigen: no robot, no KDL.
#pragma once

#include <kuka_kdl/core/error.hpp>

#include <kuka_kdl/core/eigen_abi.hpp>
#include <kdl/frames.hpp>
#include <Eigen/Geometry>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief A program that cannot be read: names the source and the line ("file:12: ..."). what() and
///        where() show a NUL byte as \0 (source() keeps the name as given).
class ProgramError : public core::InputError {
 public:
  ProgramError(std::string source, int line, const std::string& detail);
  const std::string& source() const noexcept { return source_; }
  int line() const noexcept { return line_; }  ///< 1-based; 0 for the whole file

 private:
  std::string source_;
  int line_;
};

enum class MoveKind {
  start,        ///< the absolute start frame Trans(x, y, z)
  cartesian,    ///< Trans(x, y, z)
  cylindrical,  ///< Trans(0, 0, l)·Rot(z, α)·Trans(r, 0, 0)
  spherical,    ///< Rot(z, γ)·Rot(y, β)·Trans(0, 0, r)
};
enum class Motion { ptp, lin };

const char* toString(MoveKind kind) noexcept;
const char* toString(Motion motion) noexcept;

/// \brief One move; only the parameters of its kind are used. Lengths m, angles deg (as written).
struct Move {
  MoveKind kind = MoveKind::cartesian;
  double x = 0, y = 0, z = 0;  ///< start, cartesian
  double l = 0, alpha = 0;     ///< cylindrical (with r)
  double gamma = 0, beta = 0;  ///< spherical (with r)
  double r = 0;
};

/// \brief The relative transform of \p move (for MoveKind::start, the absolute frame).
Eigen::Matrix4d moveMatrix(const Move& move);

/// \brief A 4×4 matrix as printed in a paper, with the equation it comes from.
struct PrintedMatrix {
  std::string reference;  ///< e.g. "Eq. 9"
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  int line = 0;  ///< where it is in the program file
};

struct ProgramPoint {
  int index = 0;  ///< 1-based, as in the paper
  int line = 0;   ///< of the "point" line
  Motion motion = Motion::ptp;
  Move move;
  std::string description;
  std::optional<double> speed;  ///< LIN tool speed (m/s); program default when empty
  std::optional<PrintedMatrix> paper_move;
  std::optional<PrintedMatrix> paper_frame;
  std::string erratum;  ///< the program author's explanation; empty: none claimed
};

/// \brief A shape of the cell, declared in the program file: an object ("object: NAME SHAPE …") or a part of the
///        torch ("tool_shape: NAME SHAPE …", in the flange frame). SHAPE is "box X Y Z", "cylinder R L",
///        "sphere R", "half_space" (the solid below its frame's xy plane) or "mesh FILE" (relative to the program
///        file); then "frame=robot|workpiece" (objects; default robot: base_link) and x= y= z= (m) a= b= c=
///        (deg, KUKA's A about z, B about y, C about x) for its pose in that frame.
struct CellShape {
  enum class Frame { robot, workpiece, flange };
  std::string name;
  std::string shape;         ///< box, cylinder, sphere, half_space, mesh
  std::vector<double> size;  ///< box: x y z; cylinder: radius length; sphere: radius (m)
  std::string mesh_file;     ///< mesh: the path (relative ones resolved against the program's folder)
  Frame frame = Frame::robot;
  KDL::Frame pose;  ///< in \c frame
  int line = 0;     ///< of the declaration
};

/// \brief The robot and its tool as a program or cell file names them (robot:, base:, tip:, home:, tool:,
///        placement: and payload: lines). Each one left out is the caller's: the CLI's options, else the defaults
///        (defaultWeldCell(chain): KR 16 KS's torch, placement and payload, KUKA's HOME on a KUKA arm).
struct CellRobot {
  /// "robot: MODEL": a bare name (no '/' or '.') is a built-in model (kr16ks, kr6); anything else a URDF file,
  /// a relative one resolved against the file's folder.
  std::string model;
  std::string base, tip;                   ///< "base: LINK", "tip: LINK": the chain's ends (the tool is on the tip)
  std::vector<double> home_deg;            ///< "home: A1 A2 … An" (deg): the job's start and end
  std::optional<KDL::Frame> tool;          ///< "tool: x= y= z= a= b= c=": the TCP in the tip frame (m, deg)
  std::optional<KDL::Frame> placement;     ///< "placement: x= … c=": the workpiece frame in the base frame (m, deg)
  std::optional<double> payload;           ///< "payload: KG [x= y= z=]": the tool's mass (kg)
  std::optional<KDL::Vector> payload_cog;  ///< its centre of mass in the tip frame (m)
  std::string source;                      ///< the file these lines are in (the program's or the cell file's)
  int line(const std::string& key) const;  ///< the line that set \p key ("home", "tool", …); 0: none
  std::vector<std::pair<std::string, int>> lines;  ///< key -> line, in file order
};

struct WeldProgram {
  std::string source;  ///< file path, or a name for text
  std::string name;
  double lin_speed = 0.02;  ///< default LIN tool speed (m/s)
  std::vector<ProgramPoint> points;
  std::vector<CellShape> objects;      ///< "object:" lines: the cell's floor, table, fixtures
  std::vector<CellShape> tool_shapes;  ///< "tool_shape:" lines: the torch's parts, on the flange
  /// "allow_collision: A B" lines: pairs of groups (links, tool shapes, objects) never checked, e.g. the
  /// robot's base on the floor it stands on
  std::vector<std::pair<std::string, std::string>> allowed_collisions;
  CellRobot robot;  ///< robot:, base:, tip:, home:, tool:, placement:, payload: lines
};

/// \brief One cell shape from the text after "object:" or "tool_shape:" (\p tool: no frame= option, the
///        flange frame). \p program_dir resolves a relative mesh file. \return the problem, empty if none.
std::string parseCellShape(const std::string& text, bool tool, const std::string& program_dir, CellShape& out);

/// \brief Parses program text (format in programs/kr16ks_welding_paper.weld). Points must be numbered
///        1, 2, 3, ... and only point 1 may (and must) be a start move.
/// \throws ProgramError naming \p source and the line.
WeldProgram parseProgram(const std::string& text, const std::string& source);
/// \brief Parses a cell file: a program file's cell lines only (robot:, base:, tip:, home:, tool:, placement:,
///        payload:, object:, tool_shape:, allow_collision:, program:); a point line is refused.
/// \throws ProgramError naming \p source and the line.
WeldProgram parseCellFile(const std::string& text, const std::string& source);
/// \brief Reads and parses a cell file (as loadProgram). \throws ProgramError.
WeldProgram loadCellFile(const std::string& path);
/// \brief The cell lines of a cell file or of a program file (its points, if any, read too: not required, not
///        refused), for a tool that needs only the cell (kuka-kdl reach --cell). \throws ProgramError.
WeldProgram loadCellLines(const std::string& path);
/// \brief \p program with its cell replaced by \p cell's: the robot lines, objects, tool shapes and allowed
///        pairs are those of \p cell (parseCellFile); the points, name and LIN speed stay \p program's.
WeldProgram withCell(WeldProgram program, const WeldProgram& cell);

/// \brief Reads and parses a program file. \throws ProgramError (also when the file cannot be read, or
///        when \p path holds a NUL byte: the system would open the name up to it).
WeldProgram loadProgram(const std::string& path);
/// \brief The text of programs/kr16ks_welding_paper.weld, built into the library.
const std::string& paperProgramText();
/// \brief The built-in paper program, parsed.
WeldProgram paperProgram();

/// \brief Every point's frame in the task frame: 0T(1) = start, 0T(k) = 0T(k−1)·move(k).
std::vector<Eigen::Matrix4d> composeFrames(const WeldProgram& program);

/// \brief How one point's frame compares with the paper's printed frame.
struct PaperCheck {
  int index = 0;
  bool has_paper_frame = false;
  double max_abs_diff = 0;  ///< max |composed − printed| over the 12 printed elements
  int worst_row = 0, worst_col = 0;
  double worst_printed = 0, worst_correct = 0;
  bool agrees = true;  ///< max_abs_diff ≤ tolerance
  /// The paper's frame against the paper's own previous frame times its move (the printed move
  /// matrix where there is one, else the exact move): large means a new slip at this point, small
  /// while !agrees means the error was inherited.
  double own_product_diff = 0;
  double move_diff = 0;  ///< printed move matrix vs the exact one (0 when none printed)
  int move_worst_row = 0, move_worst_col = 0;
  double orthonormality = 0;  ///< max |RᵀR − I| of the printed rotation
  int inherited_from = 0;     ///< the earliest point whose error this one carries (0: none)
  /// Null (empty) when the printed frame agrees; otherwise what was measured and, from the program
  /// file, why.
  std::string errata;
};

/// \brief Half a unit of the printed 4th decimal plus one unit for the paper's rounded intermediates.
constexpr double kPaperTolerance = 1.5e-4;

/// \brief Compares every composed frame with the printed one. A point has errata exactly when its
///        printed frame is off by more than \p tolerance.
std::vector<PaperCheck> checkAgainstPaper(const WeldProgram& program, double tolerance = kPaperTolerance);

}  // namespace kuka_kdl::task
