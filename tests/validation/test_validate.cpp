// The validator: the shipped models are valid and their sampled checks agree to rounding; each defect
// is found, named and located; every code is in the code table and in docs/validator.md; one validation
// parses the text once with each parser.
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/validation/codes.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include "src/model/parse_count.hpp"
#include "src/validation/checks.hpp"

#include "read_file.hpp"
#include "support/test_support.hpp"
#include "task/progress_probe.hpp"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace kuka_kdl::validation {
namespace {

std::string model(const std::string& inertial, const std::string& limit, const std::string& extra = "") {
  return R"(<robot name="v"><link name="base_link"/><link name="arm">)" + inertial + R"(</link><link name="tool0"/>
    <joint name="j1" type="revolute"><parent link="base_link"/><child link="arm"/><axis xyz="0 0 1"/>)" +
         limit + R"(</joint><joint name="j2" type="fixed"><parent link="arm"/><child link="tool0"/></joint>)" + extra +
         "</robot>";
}
const std::string kGoodInertial =
    R"(<inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";
const std::string kGoodLimit = R"(<limit lower="-1" upper="1" velocity="1" effort="5"/>)";

bool has(const Report& r, const std::string& code, const std::string& element = "") {
  for (const auto& f : r.findings)
    if (f.code == code && (element.empty() || f.element == element)) return true;
  return false;
}

Options sampled(int states) {
  Options o;
  o.states = states;
  o.seed = test::testSeed();
  return o;
}

TEST(Validate, ShippedModelsAreValidWithoutWarnings) {
  SCOPED_TRACE(test::seedTrace());
  const auto dh = test::readTable(test::dataPath("dh_kr16_arm.csv"));  // d, a per joint, derived independently
  for (const char* m : {"kr16ks.urdf", "kr6.urdf"}) {
    const Report r = validateFile(test::urdfPath(m), sampled(test::testSamples(2000)));
    EXPECT_TRUE(r.valid(true)) << m << "\n" << r.toJson();
    EXPECT_EQ(r.count(Severity::warning), 0u) << m;
    for (const char* code : {"fidelity.fk", "ik.opw", "ik.round_trip", "dynamics.rne_vs_lagrange"})
      EXPECT_TRUE(r.has(code)) << m << ": " << code;
    // The sampled comparisons agree to rounding (each would fail with a wrong KDL chain, a wrong OPW
    // model or IK, or a wrong RNE or Lagrange-Euler).
    EXPECT_LT(r.metrics.at("fidelity.fk_max_position_error"), 1e-12);
    EXPECT_LT(r.metrics.at("fidelity.fk_max_rotation_error"), 1e-12);
    EXPECT_EQ(r.metrics.at("ik.round_trip_misses"), 0);
    EXPECT_EQ(r.metrics.at("ik.round_trips"), 10 * test::testSamples(2000));
    EXPECT_LT(r.metrics.at("ik.round_trip_max_residual"), 1e-10);
    EXPECT_LT(r.metrics.at("ik.fk_residual"), 1e-12);
    EXPECT_LT(r.metrics.at("dynamics.max_rel_diff"), 1e-10);
    // The OPW parameters against the D-H table: c1 = d1, a1, c2 = a2, a2(OPW) = a3, c3 = d4.
    EXPECT_NEAR(r.metrics.at("ik.c1"), std::stod(dh[0][1]), 1e-12) << m;
    EXPECT_NEAR(r.metrics.at("ik.a1"), std::stod(dh[0][2]), 1e-12) << m;
    EXPECT_NEAR(r.metrics.at("ik.c2"), std::stod(dh[1][2]), 1e-12) << m;
    EXPECT_NEAR(r.metrics.at("ik.a2"), std::stod(dh[2][2]), 1e-12) << m;
    EXPECT_NEAR(r.metrics.at("ik.c3"), std::stod(dh[3][1]), 1e-12) << m;
    EXPECT_NEAR(r.metrics.at("ik.b"), 0, 1e-12) << m;
  }
}

TEST(Validate, ReversedChainIsFaithfulToo) {
  Options o = sampled(200);
  o.base = "tool0";
  o.tip = "base_link";
  const Report r = validateFile(test::urdfPath("kr16ks.urdf"), o);
  EXPECT_TRUE(r.valid(true)) << r.toJson();
  EXPECT_TRUE(r.has("fidelity.fk"));
  EXPECT_LT(r.metrics.at("fidelity.fk_max_position_error"), 1e-12);
  EXPECT_TRUE(r.has("dynamics.rne_vs_lagrange"));
}

TEST(Validate, FidelityCheckFindsAChainThatIsNotTheUrdf) {
  // The check compares KDL's FK with urdfdom's pose algebra: a chain with one joint origin moved by 1 mm
  // (what a loader bug would give) must be reported.
  const std::string xml = test::readFile(test::urdfPath("kr6.urdf"));
  const RobotModel model = RobotModel::fromString(xml, "kr6");
  KinematicChain kc = model.chain("base_link", "tool0");
  KDL::Chain bent;
  for (unsigned s = 0; s < kc.chain.getNrOfSegments(); ++s) {
    KDL::Segment seg = kc.chain.getSegment(s);
    if (s == 3)
      seg = KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip() * KDL::Frame(KDL::Vector(0.001, 0, 0)),
                         seg.getInertia());
    bent.addSegment(seg);
  }
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  ASSERT_TRUE(u);
  Report good, bad;
  detail::Progress progress({}, 0);
  detail::checkFidelity(*u, kc, sampled(50), good, progress);
  kc.chain = bent;
  detail::checkFidelity(*u, kc, sampled(50), bad, progress);
  EXPECT_TRUE(good.has("fidelity.fk")) << good.toJson();
  EXPECT_TRUE(bad.has("fidelity.fk_mismatch")) << bad.toJson();
  EXPECT_GT(bad.metrics.at("fidelity.fk_max_position_error"), 1e-4);
}

TEST(Validate, NonOpwChainNamesTheProperty) {
  const Report r = validateString(model(kGoodInertial, kGoodLimit), "mini", sampled(50));
  bool named = false;
  for (const auto& f : r.findings)
    if (f.code == "ik.not_opw") named = f.message.find("property '") != std::string::npos;
  EXPECT_TRUE(named) << r.toJson();
  EXPECT_FALSE(r.has("ik.round_trip"));
  EXPECT_TRUE(r.has("dynamics.rne_vs_lagrange")) << r.toJson();
  EXPECT_TRUE(r.valid(true)) << r.toJson();
}

TEST(Validate, ProgressIsToldAlongTheSampledChecksAndAnExceptionStopsThem) {
  // 1200 states: the fidelity states, 12,000 IK round trips (the batch's calls within each block) and the
  // dynamics states; the calls stop in each when the callback throws (Python's Ctrl-C).
  const std::string path = test::urdfPath("kr16ks.urdf");
  test::expectProgressAndStop(
      [&](const std::function<void(std::size_t, std::size_t)>& callback) {
        Options o = sampled(1200);
        o.progress = callback;
        EXPECT_TRUE(validateFile(path, o).valid(true));
      },
      1200 / 1024 + 12000 / 8192 + 1200 / 16);
  // A model without the sampled checks (no states) still ends with done == total.
  test::ProgressProbe none;
  Options o = sampled(0);
  o.progress = none.callback();
  validateFile(path, o);
  EXPECT_EQ(none.calls(), 1u);
  EXPECT_EQ(none.done(), none.total());
}

TEST(Validate, DegenerateArmsAreRefusedByTheOpwExtractionByName) {
  // Issue 23: an OPW-shaped arm whose upper arm or forearm has zero length was accepted as OPW-class
  // and then failed its own round trips (the wrist centre does not fix A2/A3). The extraction refuses
  // it, naming the property; the solver made on it says E_NOT_OPW_CHAIN, and a numeric solver serves it.
  for (const auto& [file, property] : {std::pair<const char*, const char*>{"zero_length_arm.urdf", "upper_arm_length"},
                                       {"zero_forearm.urdf", "forearm_length"}}) {
    SCOPED_TRACE(file);
    const std::string path = test::dataPath(std::string("urdf_broken/") + file);
    const KinematicChain kc = RobotModel::fromFile(path).chain("base_link", "tool0");
    const ChainIkSolverPos_OPW solver(kc.chain, kc.lowerLimits(), kc.upperLimits());
    EXPECT_FALSE(solver.extraction().ok);
    EXPECT_EQ(solver.extraction().property, property) << solver.extraction().message;
    EXPECT_NE(solver.extraction().message.find("zero length"), std::string::npos) << solver.extraction().message;
    ChainIkSolverPos_OPW copy = solver;
    KDL::JntArray q(6), out(6);
    q(1) = -1.0, q(2) = 0.5, q(4) = 0.7;
    const KDL::Frame reachable = test::fk(kc.chain, q);  // a pose of the arm itself
    EXPECT_EQ(copy.CartToJnt(q, reachable, out), ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN);
    const IkSolverHandle h = makeIkSolver("opw", kc);
    EXPECT_FALSE(h);
    EXPECT_EQ(h.property, property);
    const Report r = validateFile(path, sampled(50));
    EXPECT_TRUE(r.valid(true)) << r.toJson();
    EXPECT_FALSE(r.has("ik.round_trip_failed")) << r.toJson();
    bool named = false;
    for (const Finding& f : r.findings)
      named = named || (f.code == "ik.not_opw" && f.message.find(property) != std::string::npos);
    EXPECT_TRUE(named) << r.toJson();
  }
}

TEST(Validate, HugeAxisVectorsAndOriginsDoNotOverflowTheFidelityCheck) {
  // Issue 23: an axis of length 1e155 or more overflowed the validator's own pose algebra (|axis|² and
  // the squared position differences): a correct model was INVALID (fidelity.fk_mismatch).
  const std::string path = test::dataPath("urdf_broken/huge_axis.urdf");
  const Report r = validateFile(path, sampled(200));
  EXPECT_TRUE(r.valid(true)) << r.toJson();
  EXPECT_TRUE(r.has("fidelity.fk")) << r.toJson();
  EXPECT_LT(r.metrics.at("fidelity.fk_max_position_error"), 1e-12);
  EXPECT_TRUE(r.has("ik.round_trip")) << r.toJson();
  // The same arm with axes of ordinary length measures the same.
  std::string xml = test::readFile(path);
  for (std::size_t at; (at = xml.find("1e300")) != std::string::npos;) xml.replace(at, 5, "1");
  const Report plain = validateString(xml, "plain", sampled(200));
  EXPECT_TRUE(plain.has("fidelity.fk")) << plain.toJson();
  EXPECT_EQ(plain.metrics.at("ik.a1"), r.metrics.at("ik.a1"));
  EXPECT_EQ(plain.metrics.at("ik.c3"), r.metrics.at("ik.c3"));
}

TEST(Validate, FindingsCarryTheLineOfTheirElement) {
  const std::string xml = model(kGoodInertial, R"(<limit lower="1" upper="-1" velocity="1" effort="5"/>)");
  const Report r = validateString(xml, "t", sampled(0));
  int expected = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + xml.find("<joint name=\"j1\""), '\n'));
  bool seen = false;
  for (const auto& f : r.findings)
    if (f.code == "limits.order") {
      seen = true;
      EXPECT_EQ(f.line, expected);
    }
  EXPECT_TRUE(seen);
  const nlohmann::json j = nlohmann::json::parse(r.toJson());  // (a range-for over a temporary's member dangles)
  for (const auto& f : j["findings"])
    if (f["code"] == "limits.order") EXPECT_EQ(f["line"], expected);
}

TEST(Validate, LoadValidatedGivesTheModelAndTheReport) {
  const ValidatedModel good = loadValidated(test::urdfPath("kr6.urdf"), sampled(10));
  ASSERT_TRUE(good.model.has_value());
  EXPECT_TRUE(good.usable(true));
  EXPECT_EQ(good.model->chain().dof(), 6u);
  const ValidatedModel bad =
      loadValidatedString(model(kGoodInertial, R"(<limit lower="-1" upper="1" velocity="-1" effort="5"/>)"), "t");
  EXPECT_TRUE(bad.model.has_value());  // loadable, but refused
  EXPECT_FALSE(bad.usable());
  EXPECT_TRUE(bad.report.has("limits.velocity"));
  const ValidatedModel missing = loadValidated("/nonexistent.urdf");
  EXPECT_FALSE(missing.model.has_value());
  EXPECT_TRUE(missing.report.io_error);
  EXPECT_FALSE(loadValidated("/").report.loaded);  // a directory is an I/O error too
  EXPECT_TRUE(loadValidated("/").report.io_error);
}

// One validation parses the text once with each parser: the structure pass (tinyxml2) and urdfdom,
// whose model the fidelity check uses; a structure the loader refuses never reaches urdfdom.
TEST(Validate, OneValidationParsesOnceWithEachParser) {
  const std::string xml = test::readFile(test::urdfPath("kr6.urdf"));
  for (int states : {0, 5}) {
    const model::detail::ParseCount before = model::detail::parseCount();
    const Report r = validateString(xml, "kr6", sampled(states));
    const model::detail::ParseCount after = model::detail::parseCount();
    EXPECT_TRUE(r.valid(true)) << r.toJson();
    EXPECT_EQ(r.has("fidelity.fk"), states > 0);
    EXPECT_EQ(after.xml - before.xml, 1) << states;
    EXPECT_EQ(after.urdfdom - before.urdfdom, 1) << states;
  }
  const model::detail::ParseCount before = model::detail::parseCount();
  EXPECT_TRUE(loadValidated(test::urdfPath("kr6.urdf"), sampled(5)).usable(true));
  const model::detail::ParseCount after = model::detail::parseCount();
  EXPECT_EQ(after.xml - before.xml, 1);
  EXPECT_EQ(after.urdfdom - before.urdfdom, 1);
  const Report cycle = validateFile(test::dataPath("urdf_broken/cycle.urdf"), sampled(5));
  EXPECT_TRUE(has(cycle, "structure.cycle", "link 'ring_a'"));
  EXPECT_TRUE(has(cycle, "load.urdf", "link 'ring_a'"));
  EXPECT_EQ(model::detail::parseCount().xml - after.xml, 1);
  EXPECT_EQ(model::detail::parseCount().urdfdom - after.urdfdom, 0);
}

// The file is read with core::readFile: a FIFO is an I/O error at once (never a hang), with the reason.
TEST(Validate, AFifoIsAnIoErrorWithoutBlocking) {
  const std::string fifo =
      (std::filesystem::temp_directory_path() / ("kuka_kdl_validate_fifo_" + std::to_string(::getpid()))).string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Report r = validateFile(fifo);
  ::unlink(fifo.c_str());
  EXPECT_TRUE(r.io_error);
  EXPECT_FALSE(r.loaded);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].code, "load.io");
  EXPECT_EQ(r.findings[0].message, "is a FIFO (named pipe); give a regular file");
  EXPECT_EQ(validateFile("/nonexistent.urdf").findings.at(0).message, "no such file");
}

TEST(Validate, TheReportIsDeterministic) {
  const Report a = validateFile(test::urdfPath("kr16ks.urdf"), sampled(100));
  const Report b = validateFile(test::urdfPath("kr16ks.urdf"), sampled(100));
  EXPECT_EQ(a.toJson(), b.toJson());
}

// Every code the validator emits is in the table, and docs/validator.md documents exactly the table.
TEST(Codes, EveryEmittedCodeIsInTheTableAndTheValidatorPage) {
  std::set<std::string> table;
  for (const CodeInfo& c : codeTable()) EXPECT_TRUE(table.insert(c.code).second) << "duplicate " << c.code;
  // Codes written as literals in src/validation/*.cpp.
  const std::regex literal("\"((load|xml|structure|limits|inertia|fidelity|ik|dynamics)\\.[a-z_]+)\"");
  int literals = 0;
  for (const auto& e : std::filesystem::directory_iterator(KUKA_KDL_SOURCE_DIR "/src/validation")) {
    if (e.path().extension() != ".cpp" || e.path().filename() == "codes.cpp") continue;
    const std::string src = test::readFile(e.path().string());
    for (auto it = std::sregex_iterator(src.begin(), src.end(), literal); it != std::sregex_iterator(); ++it) {
      const auto pos = static_cast<std::size_t>(it->position());
      if (pos >= 8 && src.compare(pos - 8, 8, "metrics[") == 0) continue;  // a metric's name, not a code
      ++literals;
      EXPECT_TRUE(table.count((*it)[1])) << e.path().filename() << ": " << (*it)[1] << " is not in codeTable()";
    }
  }
  EXPECT_GT(literals, 30);
  // Codes made from the loader's error codes ("load." + toString(ModelError::Code)).
  for (auto c : {ModelError::Code::io, ModelError::Code::xml, ModelError::Code::urdf,
                 ModelError::Code::unsupported_joint, ModelError::Code::invalid_value})
    EXPECT_TRUE(table.count(std::string("load.") + toString(c))) << toString(c);
  // Codes given to the model's structure problems (model/urdf_parse.hpp).
  using Kind = model::StructureProblem::Kind;
  for (Kind k : {Kind::duplicate_name, Kind::missing_link, Kind::multiple_parents, Kind::multiple_roots, Kind::cycle})
    EXPECT_TRUE(detail::findingCode(k) && table.count(detail::findingCode(k))) << model::toString(k);
  EXPECT_EQ(detail::findingCode(Kind::too_deep), nullptr);  // reported as the loader's load.invalid_value
  // The validator page's table (docs/validator.md): `code` | severity | meaning rows.
  const std::string readme = test::readFile(KUKA_KDL_SOURCE_DIR "/docs/validator.md");
  const std::regex row("\n\\| `([a-z]+\\.[a-z_]+)` \\| (error|warning|info) \\|");
  std::set<std::string> documented;
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), row); it != std::sregex_iterator(); ++it) {
    documented.insert((*it)[1]);
    const CodeInfo* c = findCode((*it)[1]);
    ASSERT_NE(c, nullptr) << "docs/validator.md documents " << (*it)[1] << ", which the validator does not have";
    EXPECT_EQ(toString(c->severity), (*it)[2].str()) << (*it)[1];
  }
  for (const auto& c : table) EXPECT_TRUE(documented.count(c)) << c << " is not in docs/validator.md's table";
}

TEST(Validate, GoodMiniModel) {
  const Report r = validateString(model(kGoodInertial, kGoodLimit), "mini", sampled(100));
  EXPECT_TRUE(r.valid(true)) << r.toJson();
}

TEST(Validate, LimitDefects) {
  EXPECT_TRUE(has(validateString(model(kGoodInertial, R"(<limit lower="1" upper="-1" velocity="1" effort="5"/>)"), "t"),
                  "limits.order", "joint 'j1'"));
  EXPECT_TRUE(
      has(validateString(model(kGoodInertial, R"(<limit lower="-1" upper="1" velocity="-2" effort="5"/>)"), "t"),
          "limits.velocity", "joint 'j1'"));
  EXPECT_TRUE(
      has(validateString(model(kGoodInertial, R"(<limit lower="-1" upper="1" velocity="1" effort="-5"/>)"), "t"),
          "limits.effort", "joint 'j1'"));
}

TEST(Validate, InertiaDefects) {
  const auto inertial = [](const std::string& mass, const std::string& i) {
    return "<inertial><mass value=\"" + mass + "\"/><inertia " + i + "/></inertial>";
  };
  EXPECT_TRUE(
      has(validateString(model(inertial("-2", R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1")"), kGoodLimit),
                         "t"),
          "inertia.mass_negative", "link 'arm'"));
  EXPECT_TRUE(has(
      validateString(model(inertial("2", R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5")"), kGoodLimit), "t"),
      "inertia.triangle", "link 'arm'"));
  const Report indefinite = validateString(
      model(inertial("2", R"(ixx="0.1" ixy="0.3" ixz="0" iyy="0.1" iyz="0" izz="0.1")"), kGoodLimit), "t");
  EXPECT_TRUE(has(indefinite, "inertia.not_positive_definite", "link 'arm'"));
  EXPECT_TRUE(has(indefinite, "inertia.pseudo_inertia", "link 'arm'"));
  EXPECT_FALSE(indefinite.valid());
  // A moving link without mass beside one with mass: the dynamics are undefined, an error.
  const Report mixed = validateString(
      model("", kGoodLimit,
            R"(<link name="arm2">)" + kGoodInertial + R"(</link><joint name="j3" type="revolute"><parent link="tool0"/>
               <child link="arm2"/><axis xyz="0 1 0"/>)" +
                kGoodLimit + "</joint>"),
      "t");
  EXPECT_TRUE(has(mixed, "inertia.massless_moving_link", "link 'arm'"));
  EXPECT_FALSE(mixed.valid());
}

// A name that is not UTF-8 is named (bytes escaped), besides the text check's line; also when the model
// comes without its text (checkModel).
TEST(Validate, NonUtf8NamesAreNamed) {
  std::string xml = model(kGoodInertial, kGoodLimit);
  for (std::size_t at; (at = xml.find("\"arm\"")) != std::string::npos;) xml.replace(at, 5, "\"a\xE9m\"");
  const Report r = validateString(xml, "t", sampled(0));
  EXPECT_TRUE(has(r, "xml.encoding", "line 1"));
  EXPECT_TRUE(has(r, "xml.encoding", "link 'a\\xE9m'"));
  EXPECT_NO_THROW(nlohmann::json::parse(r.toJson()));
  Report only_model;
  checkModel(RobotModel::fromString(xml, "t"), sampled(0), only_model);
  EXPECT_TRUE(has(only_model, "xml.encoding", "link 'a\\xE9m'"));
}

// No inertial data at all: a kinematics-only model (most published URDFs), valid with one warning.
TEST(Validate, AModelWithoutInertialDataIsKinematicsOnly) {
  const Report r = validateString(model("", kGoodLimit), "t", sampled(20));
  EXPECT_TRUE(has(r, "inertia.kinematics_only"));
  EXPECT_FALSE(has(r, "inertia.massless_moving_link"));
  EXPECT_FALSE(has(r, "dynamics.rne_vs_lagrange"));  // skipped, as the warning says
  EXPECT_TRUE(has(r, "fidelity.fk"));                // the kinematic checks still run
  EXPECT_EQ(r.count(Severity::warning), 1);
  EXPECT_TRUE(r.valid(false));
  EXPECT_FALSE(r.valid(true));  // --strict keeps its meaning
  // A massive fixed base under a world link moves with nothing: still kinematics-only.
  std::string based = model("", kGoodLimit);
  based.replace(based.find("<link name=\"base_link\"/>"), 24,
                R"(<link name="world"/><link name="base_link">)" + kGoodInertial +
                    R"(</link><joint name="jw" type="fixed"><parent link="world"/><child link="base_link"/></joint>)");
  Options o = sampled(20);
  o.base = "base_link";
  const Report on_base = validateString(based, "t", o);
  EXPECT_TRUE(has(on_base, "inertia.kinematics_only")) << on_base.toJson();
  EXPECT_TRUE(on_base.valid(false)) << on_base.toJson();
  // A moving link with mass 0 but a tensor has inertial data: not kinematics-only, and an error.
  const Report zero_mass = validateString(
      model(R"(<inertial><mass value="0"/><inertia ixx="-5" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)",
            kGoodLimit),
      "t", sampled(20));
  EXPECT_FALSE(has(zero_mass, "inertia.kinematics_only"));
  EXPECT_TRUE(has(zero_mass, "inertia.massless_moving_link", "link 'arm'"));
  EXPECT_FALSE(zero_mass.valid());
}

// Without --tip the chain ends at tool0, else at the serial chain's leaf; a branching tree without
// tool0 skips the chain checks with an info naming the candidates; a named end that is not a link is
// an error, as is a base that is not one.
TEST(Validate, DefaultChainEnds) {
  std::string no_tool0 = model(kGoodInertial, kGoodLimit);
  for (std::size_t at; (at = no_tool0.find("tool0")) != std::string::npos;) no_tool0.replace(at, 5, "flange");
  const Report serial = validateString(no_tool0, "t", sampled(20));
  EXPECT_TRUE(serial.valid(false));
  bool chain = false;
  for (const auto& f : serial.findings)
    chain |= f.code == "structure.chain" && f.message.find("'base_link' -> 'flange'") != std::string::npos;
  EXPECT_TRUE(chain);
  const Report branching = validateString(
      no_tool0.substr(0, no_tool0.size() - 8) +
          R"(<link name="camera"/><joint name="jc" type="fixed"><parent link="arm"/><child link="camera"/></joint></robot>)",
      "t", sampled(20));
  EXPECT_TRUE(branching.valid(false));
  bool skipped = false;
  for (const auto& f : branching.findings)
    skipped |= f.code == "structure.checks_skipped" && f.message.find("'camera', 'flange'") != std::string::npos;
  EXPECT_TRUE(skipped);
  EXPECT_FALSE(has(branching, "structure.chain"));
  Options o = sampled(20);
  o.tip = "tool0";
  EXPECT_TRUE(has(validateString(no_tool0, "t", o), "structure.no_such_link", "link 'tool0'"));
  o.tip.clear();
  o.base = "nowhere";
  EXPECT_TRUE(has(validateString(no_tool0, "t", o), "structure.no_such_link", "link 'nowhere'"));
  o.base.clear();
  o.chain_checks = false;
  const Report off = validateString(no_tool0, "t", o);
  EXPECT_FALSE(has(off, "structure.chain"));
  EXPECT_FALSE(has(off, "fidelity.fk"));
}

TEST(Validate, RootInertiaIsAWarning) {
  std::string xml = model(kGoodInertial, kGoodLimit);
  xml.replace(xml.find("<link name=\"base_link\"/>"), 24, "<link name=\"base_link\">" + kGoodInertial + "</link>");
  const Report r = validateString(xml, "t");
  EXPECT_TRUE(has(r, "inertia.root_ignored", "link 'base_link'"));
  EXPECT_TRUE(r.valid(false));
  EXPECT_FALSE(r.valid(true));
}

TEST(Validate, LoadFailuresAndChainProblemsAreFindings) {
  EXPECT_TRUE(has(validateString("<robot", "t"), "load.xml"));
  EXPECT_TRUE(has(
      validateString(
          model(kGoodInertial, kGoodLimit,
                R"(<link name="x"/><joint name="f" type="floating"><parent link="tool0"/><child link="x"/></joint>)"),
          "t"),
      "load.unsupported_joint", "joint 'f'"));
  Options o;
  o.tip = "flange";
  EXPECT_TRUE(has(validateString(model(kGoodInertial, kGoodLimit), "t", o), "structure.no_such_link", "link 'flange'"));
  const Report missing = validateFile("/nonexistent.urdf");
  EXPECT_TRUE(missing.io_error);
  EXPECT_TRUE(has(missing, "load.io"));
}

TEST(Validate, DoubleHyphenInACommentIsAWarning) {
  std::string xml = model(kGoodInertial, kGoodLimit);
  xml.insert(xml.find("<link name=\"arm\">"), "\n\n<!-- run tool --write first -->");
  const Report r = validateString(xml, "t");
  EXPECT_TRUE(has(r, "xml.comment_double_hyphen", "line 3"));
  EXPECT_TRUE(r.valid(false));
  EXPECT_FALSE(r.valid(true));
}

TEST(Validate, JsonReportHasTheDocumentedFields) {
  const Report r =
      validateString(model(kGoodInertial, R"(<limit lower="1" upper="-1" velocity="1" effort="5"/>)"), "t");
  const nlohmann::json j = nlohmann::json::parse(r.toJson());
  EXPECT_EQ(j["source"], "t");
  EXPECT_EQ(j["robot"], "v");
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["counts"]["error"], 1);
  bool found = false;
  for (const auto& f : j["findings"])
    if (f["code"] == "limits.order") {
      found = true;
      EXPECT_EQ(f["severity"], "error");
      EXPECT_EQ(f["element"], "joint 'j1'");
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace kuka_kdl::validation
