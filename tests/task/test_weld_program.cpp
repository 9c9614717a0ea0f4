// The welding program as data: parsing (errors name the line), the composition of the frames against
// an independent KDL recomputation, the paper's printed matrices where they are right, and each
// erratum where they are not.
#include "support/test_support.hpp"

#include <kuka_kdl/task/weld_program.hpp>

#include <gtest/gtest.h>
#include <kdl/frames.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

namespace kuka_kdl {
namespace {

constexpr double kDeg = M_PI / 180;

// The paper's relative moves, rebuilt with KDL's own rotations (no code shared with task::moveMatrix).
KDL::Frame kdlMove(const task::Move& m) {
  switch (m.kind) {
    case task::MoveKind::start:
    case task::MoveKind::cartesian:
      return KDL::Frame(KDL::Vector(m.x, m.y, m.z));
    case task::MoveKind::cylindrical:
      return KDL::Frame(KDL::Vector(0, 0, m.l)) * KDL::Frame(KDL::Rotation::RotZ(m.alpha * kDeg)) *
             KDL::Frame(KDL::Vector(m.r, 0, 0));
    case task::MoveKind::spherical:
      return KDL::Frame(KDL::Rotation::RotZ(m.gamma * kDeg)) * KDL::Frame(KDL::Rotation::RotY(m.beta * kDeg)) *
             KDL::Frame(KDL::Vector(0, 0, m.r));
  }
  return KDL::Frame::Identity();
}

double element(const KDL::Frame& f, int i, int j) {
  return j == 3 ? f.p(i) : f.M(i, j);
}

std::vector<KDL::Frame> kdlFrames(const task::WeldProgram& p) {
  std::vector<KDL::Frame> f;
  for (const auto& pt : p.points) f.push_back(f.empty() ? kdlMove(pt.move) : f.back() * kdlMove(pt.move));
  return f;
}

TEST(WeldProgram, BuiltInPaperProgramHasTheElevenPoints) {
  const task::WeldProgram p = task::paperProgram();
  ASSERT_EQ(p.points.size(), 11u);
  const task::MoveKind kinds[11] = {task::MoveKind::start,     task::MoveKind::cylindrical, task::MoveKind::cartesian,
                                    task::MoveKind::spherical, task::MoveKind::cartesian,   task::MoveKind::spherical,
                                    task::MoveKind::cartesian, task::MoveKind::spherical,   task::MoveKind::cartesian,
                                    task::MoveKind::spherical, task::MoveKind::cartesian};
  for (int k = 0; k < 11; ++k) {
    EXPECT_EQ(p.points[k].index, k + 1);
    EXPECT_EQ(p.points[k].move.kind, kinds[k]) << "point " << k + 1;
    EXPECT_FALSE(p.points[k].description.empty());
    EXPECT_TRUE(p.points[k].paper_frame.has_value()) << "point " << k + 1;
    // Cartesian moves are the seams (LIN), the others PTP.
    EXPECT_EQ(p.points[k].motion, kinds[k] == task::MoveKind::cartesian ? task::Motion::lin : task::Motion::ptp);
  }
  EXPECT_DOUBLE_EQ(p.points[1].move.alpha, 50);
  EXPECT_DOUBLE_EQ(p.points[9].move.beta, -43);
  EXPECT_DOUBLE_EQ(p.lin_speed, 0.02);
  // The built-in text is the file in programs/.
  std::ifstream in(std::string(KUKA_KDL_SOURCE_DIR) + "/programs/kr16ks_welding_paper.weld", std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, task::paperProgramText());
}

TEST(WeldProgram, ComposedFramesMatchAnIndependentKdlRecomputation) {
  const task::WeldProgram p = task::paperProgram();
  const auto ours = task::composeFrames(p);
  const auto ref = kdlFrames(p);
  ASSERT_EQ(ours.size(), ref.size());
  for (std::size_t k = 0; k < ours.size(); ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(ours[k](i, j), element(ref[k], i, j), 1e-14) << "point " << k + 1;
  // Spot values recomputed by hand from the paper's Eq. 8-9: 0T2 = P·Tcyl(0.17, 50°, −0.5).
  EXPECT_NEAR(ours[1](0, 3), 0.17 * std::cos(50 * kDeg), 1e-15);
  EXPECT_NEAR(ours[1](1, 3), 1 + 0.17 * std::sin(50 * kDeg), 1e-15);
  EXPECT_NEAR(ours[1](2, 3), 0.8, 1e-15);
}

TEST(WeldProgram, MoveMatricesFollowThePapersClosedForms) {
  // Eq. 8 and Eq. 12 written out symbolically in the paper.
  task::Move cyl{task::MoveKind::cylindrical};
  cyl.l = -0.5, cyl.alpha = 50, cyl.r = 0.17;
  const Eigen::Matrix4d c = task::moveMatrix(cyl);
  const double ca = std::cos(50 * kDeg), sa = std::sin(50 * kDeg);
  Eigen::Matrix4d c_ref;
  c_ref << ca, -sa, 0, 0.17 * ca, sa, ca, 0, 0.17 * sa, 0, 0, 1, -0.5, 0, 0, 0, 1;
  EXPECT_LT((c - c_ref).cwiseAbs().maxCoeff(), 1e-15);
  task::Move sph{task::MoveKind::spherical};
  sph.gamma = 27, sph.beta = 23, sph.r = 0.2;
  const Eigen::Matrix4d s = task::moveMatrix(sph);
  const double cb = std::cos(23 * kDeg), sb = std::sin(23 * kDeg), cg = std::cos(27 * kDeg), sg = std::sin(27 * kDeg);
  Eigen::Matrix4d s_ref;
  s_ref << cb * cg, -sg, sb * cg, 0.2 * sb * cg, cb * sg, cg, sb * sg, 0.2 * sb * sg, -sb, 0, cb, 0.2 * cb, 0, 0, 0, 1;
  EXPECT_LT((s - s_ref).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(WeldProgram, PrintedMatricesAreReproducedToFourDecimalsWhereTheyAreRight) {
  const task::WeldProgram p = task::paperProgram();
  const auto frames = kdlFrames(p);
  int right = 0;
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const auto& pt = p.points[k];
    if (pt.paper_move) {
      const KDL::Frame m = kdlMove(pt.move);
      bool ok = true;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
          ok = ok && std::abs(std::round(element(m, i, j) * 1e4) / 1e4 - pt.paper_move->m(i, j)) <= 1.01e-4;
      // Eq. 8, 12 and 15 are right; Eq. 19 and 23 are errata (below).
      EXPECT_EQ(ok, pt.index != 8 && pt.index != 10) << "move of point " << pt.index;
    }
    // Points 1-5 are right to the printed 4 decimals, up to one unit in the last place (the paper
    // multiplies rounded intermediates: Eq. 14 has -0.9743 for -0.97437).
    if (pt.index > 5) continue;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        EXPECT_LE(std::abs(std::round(element(frames[k], i, j) * 1e4) / 1e4 - pt.paper_frame->m(i, j)), 1.01e-4)
            << "point " << pt.index << " (" << pt.paper_frame->reference << ") row " << i + 1 << " col " << j + 1;
    ++right;
  }
  EXPECT_EQ(right, 5);
  for (const task::PaperCheck& c : task::checkAgainstPaper(p)) {
    EXPECT_EQ(c.agrees, c.index <= 5) << "point " << c.index << ": max diff " << c.max_abs_diff;
    EXPECT_EQ(c.errata.empty(), c.agrees) << "point " << c.index;
  }
}

TEST(WeldProgram, EachErratumIsFoundAndExplained) {
  const task::WeldProgram p = task::paperProgram();
  const auto frames = kdlFrames(p);
  const auto checks = task::checkAgainstPaper(p);
  // The program file claims an erratum exactly where the printed frame is wrong.
  for (const auto& pt : p.points) EXPECT_EQ(pt.erratum.empty(), checks[pt.index - 1].agrees) << "point " << pt.index;
  // Each slip of the data file: the printed element is far from the KDL recomputation, and the check
  // says whether the error is new at that point (its own product or move is wrong) or inherited.
  const auto rows = test::readTable(test::dataPath("welding_paper_errata.csv"));
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) {
    const int index = std::stoi(row[0]), i = std::stoi(row[2]) - 1, j = std::stoi(row[3]) - 1;
    const double printed = std::stod(row[4]);
    const auto& pt = p.points[index - 1];
    const bool move = row[1] == "move";
    const double correct = move ? element(kdlMove(pt.move), i, j) : element(frames[index - 1], i, j);
    const double in_file = move ? pt.paper_move->m(i, j) : pt.paper_frame->m(i, j);
    SCOPED_TRACE("point " + row[0] + " " + row[1] + " (" + row[2] + "," + row[3] + ")");
    EXPECT_EQ(in_file, printed);
    EXPECT_GT(std::abs(printed - correct), 1e-3);
    const task::PaperCheck& c = checks[index - 1];
    EXPECT_FALSE(c.agrees);
    if (move) EXPECT_GE(c.move_diff, std::abs(printed - correct) - 1e-4);
  }
  // Point 6: the factors are right, the product is not (a new slip); n_y printed 0.4268.
  EXPECT_LE(checks[5].move_diff, task::kPaperTolerance);
  EXPECT_GT(checks[5].own_product_diff, 2e-3);
  EXPECT_NEAR(frames[5].M(1, 0), 0.4293, 5e-5);
  EXPECT_EQ(checks[5].inherited_from, 0);
  // Point 7, 9 and 11: the paper's own products are right, the error comes from point 6.
  for (int k : {7, 9, 11}) {
    EXPECT_LE(checks[k - 1].own_product_diff, task::kPaperTolerance + 1e-4) << "point " << k;
    EXPECT_EQ(checks[k - 1].inherited_from, 6) << "point " << k;
  }
  // Point 8: -sin(-35°) = +0.5736; the printed rotations from here on are not rotations at all.
  EXPECT_NEAR(kdlMove(p.points[7].move).M(0, 1), std::sin(35 * kDeg), 1e-15);
  EXPECT_NEAR(std::sin(35 * kDeg), 0.5736, 5e-5);
  for (int k : {8, 9, 10, 11}) EXPECT_GT(checks[k - 1].orthonormality, 0.5) << "point " << k;
  // Point 10: cos(23°) = 0.9205 was used for cos(-43°) = 0.7314; the product has an element above 1.
  EXPECT_NEAR(std::cos(23 * kDeg), 0.9205, 5e-5);
  EXPECT_NEAR(kdlMove(p.points[9].move).M(2, 2), 0.7314, 5e-5);
  EXPECT_GT(p.points[9].paper_frame->m(1, 2), 1.0);
  EXPECT_NE(checks[9].errata.find("Eq. 23 is wrong"), std::string::npos) << checks[9].errata;
  EXPECT_NE(checks[10].errata.find("10T11"), std::string::npos) << checks[10].errata;
}

struct BadProgram {
  const char* text;
  int line;
  const char* message;
};

TEST(WeldProgram, ParseErrorsNameTheLine) {
  const std::string ok_start = "point 1 ptp start x=0 y=1 z=1.3\n";
  const BadProgram cases[] = {
      {"", 0, "no points"},
      {"# only a comment\n", 0, "no points"},
      {"point 1 ptp cartesian x=1\n", 1, "point 1 must be a 'start' move"},
      {"point 1 lin start x=1\n", 1, "point 1 is reached from HOME by a ptp move"},
      {"point 2 ptp start x=1\n", 1, "out of sequence"},
      {"point 1 ptp start x=0\npoint 3 lin cartesian x=1\n", 2, "out of sequence: expected 2"},
      {"point 1 ptp start x=0\npoint 2 lin start x=1\n", 2, "only point 1 may be a 'start' move"},
      {"point 1 jog start x=0\n", 1, "unknown motion 'jog'"},
      {"point 1 ptp start x=0\npoint 2 lin cartesan x=1\n", 2, "unknown move 'cartesan'"},
      {"point 1 ptp start x=0\npoint 2 ptp cylindrical l=1 gamma=3\n", 2, "no parameter 'gamma'"},
      {"point 1 ptp start x=abc\n", 1, "'abc' is not a number"},
      {"point 1 ptp start x=nan\n", 1, "not finite"},
      {"point 1 ptp start x=1 x=2\n", 1, "given twice"},
      {"point 1 ptp start x=0 y\n", 1, "expected name=value"},
      {"  description: before\n", 1, "indented line before the first 'point'"},
      {"program KR\n", 1, "expected 'point N ...'"},
      {"colour: red\n", 1, "unknown program key 'colour'"},
      {"lin_speed: -1\n", 1, "lin_speed must be positive"},
      {"point 1 ptp start\n  paper_frame (Eq. 7): 1 0 0 / 0 1 0 1 / 0 0 1 1\n", 2, "row 1 has 3 numbers"},
      {"point 1 ptp start\n  paper_frame: 1 0 0 0 / 0 1 0 1\n", 2, "2 rows, not 3 or 4"},
      {"point 1 ptp start\n  paper_frame: 1 0 0 0 / 0 1 0 1 / 0 0 1 1 / 0 0 1 1\n", 2, "row 4 must be 0 0 0 1"},
      {"point 1 ptp start\n  paper_move: 1 0 0 0 / 0 1 0 1 / 0 0 1 1\n", 2, "point 1 has no move matrix"},
      {"point 1 ptp start\n\n\n  speed: 0.1\n", 4, "speed applies to lin moves only"},
      {"point 1 ptp start\npoint 2 lin cartesian\n  speed: 0\n", 3, "speed must be positive"},
      {"point 1 ptp start\n  description: a\n  description: b\n", 3, "'description' given twice"},
      {"point 1 ptp start\n  colour: red\n", 2, "unknown point attribute 'colour'"},
      {"point 1 ptp start\n  erratum:\n", 2, "empty erratum"},
      {"point 1 ptp start\n  no colon here\n", 2, "expected 'key: value'"},
  };
  for (const BadProgram& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      task::parseProgram(c.text, "prog.weld");
      ADD_FAILURE() << "parsed";
    } catch (const task::ProgramError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.source(), "prog.weld");
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      const std::string where = c.line > 0 ? "prog.weld:" + std::to_string(c.line) + ": " : "prog.weld: ";
      EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << e.what();
    }
  }
  EXPECT_NO_THROW(task::parseProgram(ok_start, "ok"));
  EXPECT_THROW(task::loadProgram("/nonexistent/x.weld"), task::ProgramError);
}

// A NUL byte in a name (possible from Python and the C++ API, never from argv): what() is a C string, so
// the message shows it as \0 instead of ending at it; a path holding one is refused, not opened up to it.
TEST(WeldProgram, NulBytesAreShownAndNulPathsRefused) {
  const std::string nul(1, '\0');
  try {
    task::loadProgram(nul);
    ADD_FAILURE() << "loaded";
  } catch (const task::ProgramError& e) {
    EXPECT_EQ(e.source(), nul);
    EXPECT_EQ(std::string(e.what()), "\\0: cannot open the program file: its name holds a NUL byte");
    EXPECT_EQ(e.where(), "\\0");
  }
  const std::string file = test::urdfPath("kr16ks.urdf");  // a file that exists (not a program)
  try {
    task::loadProgram(file + nul + "x");
    ADD_FAILURE() << "loaded";
  } catch (const task::ProgramError& e) {  // not the URDF's parse error
    EXPECT_NE(std::string(e.what()).find("its name holds a NUL byte"), std::string::npos) << e.what();
  }
  try {
    task::parseProgram("point 1 ptp start x=" + nul + "\n", "a" + nul + "b");
    ADD_FAILURE() << "parsed";
  } catch (const task::ProgramError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("a\\0b:1: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find(nul), std::string::npos);
  }
}

TEST(WeldProgram, CommentsSpeedsAndThreeRowMatrices) {
  const task::WeldProgram p = task::parseProgram(
      "program: test   # title\nlin_speed: 0.05\npoint 1 ptp start x=0.5\n"
      "  paper_frame (Eq. 1): 1 0 0 0.5 / 0 1 0 0 / 0 0 1 0\n"
      "point 2 lin cartesian z=-0.1\n  speed: 0.01\n",
      "t");
  EXPECT_EQ(p.name, "test");
  EXPECT_DOUBLE_EQ(p.lin_speed, 0.05);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[0].paper_frame->reference, "Eq. 1");
  EXPECT_EQ(p.points[0].paper_frame->line, 4);
  EXPECT_DOUBLE_EQ(*p.points[1].speed, 0.01);
  const auto checks = task::checkAgainstPaper(p);
  EXPECT_TRUE(checks[0].agrees);
  EXPECT_FALSE(checks[1].has_paper_frame);
}

}  // namespace
}  // namespace kuka_kdl
