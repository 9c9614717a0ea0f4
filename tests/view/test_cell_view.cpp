// kuka_kdl::view: the scene data equals the KDL chain and tree, the page holds what it is given, the
// weld job's and trajectory study's files read back, bad inputs give clear errors.
#include "support/test_support.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/ik/opw_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/trajectory_report.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_report.hpp>
#include <kuka_kdl/view/cell_view.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace {

using kuka_kdl::RobotModel;
using nlohmann::json;
namespace view = kuka_kdl::view;

const RobotModel& kr16ks() {
  static const RobotModel m = RobotModel::fromFile(KUKA_KDL_URDF_DIR "/kr16ks.urdf");
  return m;
}

KDL::Frame frame(const json& a) {
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) f.M(r, c) = a[static_cast<std::size_t>(4 * r + c)].get<double>();
    f.p(r) = a[static_cast<std::size_t>(4 * r + 3)].get<double>();
  }
  return f;
}

KDL::Vector vec(const json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

// What the page does with a segment of the scene: Frame(Rot2(axis, scale·q + offset), origin) · f_tip.
KDL::Frame segmentPose(const json& s, double q) {
  const json& j = s["joint"];
  const double a = j["scale"].get<double>() * q + j["offset"].get<double>();
  KDL::Frame jp;
  if (j["type"] == "rot") jp = KDL::Frame(KDL::Rotation::Rot2(vec(j["axis"]), a), vec(j["origin"]));
  if (j["type"] == "trans") jp = KDL::Frame(vec(j["origin"]) + vec(j["axis"]) * a);
  return jp * frame(s["f_tip"]);
}

view::PageInputs inputs(const RobotModel& m, const kuka_kdl::KinematicChain& kc) {
  view::PageInputs in;
  in.model = &m;
  in.chain = &kc;
  in.three_js = "var THREE_TEXT = '</script>';";
  in.orbit_controls_js = "var ORBIT_TEXT = 1;";
  return in;
}

TEST(ViewScene, ChainDataComposesToKdlFk) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  const json s = json::parse(view::sceneJson(inputs(kr16ks(), kc)));
  ASSERT_EQ(s["chain"].size(), kc.chain.getNrOfSegments());
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  std::mt19937_64 rng(16);
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  for (int n = 0; n < 200; ++n) {
    KDL::JntArray q(6);
    for (unsigned i = 0; i < 6; ++i) q(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    KDL::Frame kdl, page = KDL::Frame::Identity();
    ASSERT_GE(fk.JntToCart(q, kdl), 0);
    unsigned j = 0;
    for (const json& seg : s["chain"]) page = page * segmentPose(seg, seg["joint"]["type"] == "none" ? 0.0 : q(j++));
    EXPECT_TRUE(KDL::Equal(page, kdl, 1e-12)) << n;
  }
}

TEST(ViewScene, JointsLimitsAndOpwConstants) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  in.joints = {0.1, -1.2, 1.3, 0, 0.5, 0};
  const json s = json::parse(view::sceneJson(in));
  ASSERT_EQ(s["joints"].size(), 6u);
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_EQ(s["joints"][i]["name"], kc.joints[i].name);
    EXPECT_EQ(s["joints"][i]["lower"].get<double>(), kc.joints[i].limits.lower);
    EXPECT_EQ(s["joints"][i]["upper"].get<double>(), kc.joints[i].limits.upper);
    EXPECT_EQ(s["joints"][i]["q0"].get<double>(), in.joints[i]);
  }
  for (const json& seg : s["chain"]) {
    EXPECT_NEAR(seg["joint"]["scale"].get<double>(), 1.0, 1e-15);
    EXPECT_NEAR(seg["joint"]["offset"].get<double>(), 0.0, 1e-15);
  }
  const auto x = kuka_kdl::ik::extractOpwModel(kc.chain);
  ASSERT_TRUE(x.ok);
  ASSERT_TRUE(s["opw"].is_object());
  EXPECT_EQ(s["opw"]["q3_stretched"].get<double>(), x.model.q3Stretched());
  EXPECT_EQ(s["opw"]["a2"].get<double>(), x.model.g.a2);
  EXPECT_TRUE(s["path"].is_null());
  EXPECT_TRUE(s["findings"].is_null());
}

// What a URDF's comments call ASSUMED: per joint (the word before it: the quantity) or of the model, each
// comment's sentence; a self-closing joint holds no comment, lower-case "assumed" is not the mark.
TEST(ViewScene, AssumedValuesAreReadFromTheComments) {
  const std::string text = R"(<?xml version="1.0"?>
<!-- A model. The base column is ASSUMED equal to the floor one; the rest is measured. -->
<robot name="r"><joint name='j1' type="revolute"><parent link="a"/>
  <!-- J1: 156 deg/s; effort ASSUMED (README) --><limit effort="1"/></joint>
  <joint name="j2" type="fixed"/><!-- velocity ASSUMED after j2 -->
  <joint name="j3"><!-- assumed in lower case; nothing here --></joint>
  <joint name="j4"><!-- lower INFERRED from a drawing --></joint>
</robot>)";
  const std::vector<kuka_kdl::model::AssumedValue> a = kuka_kdl::model::assumedValues(text);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[3].joint, "j4");
  EXPECT_EQ(a[3].quantity, "lower");
  EXPECT_EQ(a[3].text, "lower INFERRED from a drawing");
  EXPECT_EQ(a[0].joint, "");
  EXPECT_EQ(a[0].quantity, "");
  EXPECT_EQ(a[0].text, "The base column is ASSUMED equal to the floor one;");
  EXPECT_EQ(a[1].joint, "j1");
  EXPECT_EQ(a[1].quantity, "effort");
  EXPECT_EQ(a[1].text, "effort ASSUMED (README)");
  EXPECT_EQ(a[2].joint, "");  // after a self-closing joint: the model's
  EXPECT_EQ(a[2].text, "velocity ASSUMED after j2");
  EXPECT_TRUE(kuka_kdl::model::assumedValues("").empty());
  EXPECT_TRUE(kuka_kdl::model::assumedValues("<robot><!-- unterminated ASSUMED").empty());  // not XML: nothing
  // The shipped models: every axis' effort, and the KR 16 KS base column.
  std::ifstream file(KUKA_KDL_URDF_DIR "/kr16ks.urdf");
  std::stringstream urdf;
  urdf << file.rdbuf();
  const std::vector<kuka_kdl::model::AssumedValue> k = kuka_kdl::model::assumedValues(urdf.str());
  std::vector<std::string> effort;
  for (const kuka_kdl::model::AssumedValue& v : k)
    if (v.quantity == "effort") effort.push_back(v.joint);
  EXPECT_EQ(effort, (std::vector<std::string>{"a1", "a2", "a3", "a4", "a5", "a6"}));
  EXPECT_TRUE(std::any_of(k.begin(), k.end(), [](const kuka_kdl::model::AssumedValue& v) {
    return v.joint.empty() && v.text.find("base column (c1, a1) is ASSUMED") != std::string::npos;
  }));
  // In the scene: the page's "assumed" list, and each joint's effort limit.
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  in.assumed = k;
  const json s = json::parse(view::sceneJson(in));
  ASSERT_EQ(s["assumed"].size(), k.size());
  EXPECT_EQ(s["assumed"][1]["joint"], k[1].joint);
  EXPECT_EQ(s["joints"][0]["effort"].get<double>(), kc.joints[0].limits.effort);
}

TEST(ViewScene, TreeAndLinksAreTheWholeModel) {
  const auto kc = kr16ks().chain("base_link", "flange");
  const json s = json::parse(view::sceneJson(inputs(kr16ks(), kc)));
  EXPECT_EQ(s["tree"].size(), kr16ks().links().size() - 1);
  EXPECT_EQ(s["links"].size(), kr16ks().links().size());
  std::size_t visuals = 0;
  bool coloured = false;
  for (const json& l : s["links"]) {
    visuals += l["visuals"].size();
    for (const json& v : l["visuals"]) coloured = coloured || v["rgba"].is_array();
  }
  EXPECT_EQ(visuals, 31u);  // the <visual> elements of urdf/kr16ks.urdf
  EXPECT_TRUE(coloured);
  // Every tree segment's parent is a link, and composing the tree reaches the chain's tip where KDL does.
  KDL::Frame base, tip;
  std::map<std::string, KDL::Frame> world{{s["root"].get<std::string>(), KDL::Frame::Identity()}};
  for (const json& seg : s["tree"]) {
    ASSERT_TRUE(world.count(seg["parent"].get<std::string>())) << seg["name"];
    world[seg["name"].get<std::string>()] = world[seg["parent"].get<std::string>()] * segmentPose(seg, 0.0);
  }
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  KDL::Frame f;
  fk.JntToCart(KDL::JntArray(6), f);
  EXPECT_TRUE(KDL::Equal(world["base_link"].Inverse() * world["flange"], f, 1e-12));
}

TEST(ViewScene, NonOpwChainHasNoStatus) {
  const auto kc = kr16ks().chain("base_link", "link_3");
  const json s = json::parse(view::sceneJson(inputs(kr16ks(), kc)));
  EXPECT_TRUE(s["opw"].is_null());
  EXPECT_EQ(s["joints"].size(), 3u);
}

TEST(ViewPage, HoldsThreeTheSceneAndTheViewer) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  const std::string page = view::buildPage(inputs(kr16ks(), kc));
  EXPECT_NE(page.find("var THREE_TEXT = '<\\/script>';"), std::string::npos);  // cannot close the element
  EXPECT_NE(page.find("var ORBIT_TEXT = 1;"), std::string::npos);
  EXPECT_NE(page.find("window.KUKA_SCENE = {"), std::string::npos);
  EXPECT_NE(page.find("window.kukaView"), std::string::npos);
  EXPECT_NE(page.find("<title>kuka-kdl view: " + kr16ks().name() + "</title>"), std::string::npos);
  EXPECT_EQ(page.find("KUKA_KDL:"), std::string::npos);  // every slot filled
  EXPECT_EQ(page.find("http://"), std::string::npos);    // nothing fetched at view time
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(ViewPage, BadInputsAreRefused) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  in.three_js.clear();
  EXPECT_THROW(view::buildPage(in), std::invalid_argument);
  in = inputs(kr16ks(), kc);
  in.joints = {1, 2};
  try {
    view::buildPage(in);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "view: 2 initial joint values for a chain of 6 joints");
  }
  in = inputs(kr16ks(), kc);
  in.model = nullptr;
  EXPECT_THROW(view::sceneJson(in), std::invalid_argument);
}

// The smallest meshes that pass view::meshProblem: a binary STL of no triangles, a COLLADA root.
const std::string kEmptyStl = std::string(80, ' ') + std::string(4, '\0');
const std::string kDae = "<?xml version=\"1.0\"?>\n<!-- x -->\n<COLLADA version=\"1.4.1\"></COLLADA>\n";

TEST(ViewPage, MeshesAreEmbeddedOrNoted) {
  const std::string urdf = R"(<robot name="m"><link name="base_link"><visual><geometry>
    <mesh filename="package://p/meshes/a.stl" scale="2 2 2"/></geometry></visual><visual><geometry>
    <mesh filename="b.dae"/></geometry></visual><visual><geometry><mesh filename="c.obj"/></geometry></visual></link><joint name="j" type="revolute"><parent link="base_link"/>
    <child link="tool0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <link name="tool0"><visual><geometry><mesh filename="package://p/meshes/a.stl"/></geometry></visual></link></robot>)";
  const RobotModel m = RobotModel::fromString(urdf);
  EXPECT_EQ(view::meshFilenames(m), (std::vector<std::string>{"package://p/meshes/a.stl", "b.dae", "c.obj"}));
  EXPECT_EQ(m.links()[0].visuals[0].geometry.mesh_scale, KDL::Vector(2, 2, 2));
  const auto kc = m.chain("base_link", "tool0");
  view::PageInputs in = inputs(m, kc);
  in.meshes["package://p/meshes/a.stl"] = {"stl", kEmptyStl, "", "", ""};
  in.meshes["b.dae"] = {"dae", kDae, "", "", ""};
  in.meshes["c.obj"] = {"obj", "", view::meshProblem("obj", ""), "", ""};
  in.collada_loader_js = "var COLLADA_TEXT = 1;";
  const std::string page = view::buildPage(in);
  EXPECT_NE(page.find("window.KUKA_MESHES = {\"b.dae\":0,\"package://p/meshes/a.stl\":1};"), std::string::npos);
  EXPECT_NE(page.find("\"PD94bWwg"), std::string::npos);  // base64 of "<?xml "
  EXPECT_NE(page.find("\"ICAg"), std::string::npos);      // of the STL's blank header
  EXPECT_NE(page.find("is a .obj file: only STL and DAE are drawn"), std::string::npos);
  EXPECT_NE(page.find("var COLLADA_TEXT = 1;"), std::string::npos);
}

TEST(ViewPage, OnlyWhatLooksLikeAMeshIsEmbedded) {
  EXPECT_EQ(view::meshProblem("stl", kEmptyStl), "");
  std::string one = std::string(80, 'h') + std::string("\x01\0\0\0", 4) + std::string(50, '\0');
  EXPECT_EQ(view::meshProblem("stl", one), "");
  EXPECT_NE(view::meshProblem("stl", one.substr(0, one.size() - 1)), "");  // truncated
  EXPECT_EQ(view::meshProblem("stl", "  solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"), "");
  EXPECT_NE(view::meshProblem("stl", "-----BEGIN OPENSSH PRIVATE KEY-----\nb3BlbnNzaC1rZXk\n"), "");
  EXPECT_NE(view::meshProblem("stl", "solid but no facets"), "");
  EXPECT_EQ(view::meshProblem("dae", kDae), "");
  EXPECT_EQ(view::meshProblem("dae", "\xEF\xBB\xBF<COLLADA>\n<asset/></COLLADA>"), "");
  EXPECT_NE(view::meshProblem("dae", "<html><COLLADA></COLLADA></html>"), "");
  EXPECT_NE(view::meshProblem("dae", "<COLLADAX></COLLADAX>"), "");
  EXPECT_NE(view::meshProblem("dae", "<COLLADA>"), "");  // no end
  EXPECT_NE(view::meshProblem("dae", "root:x:0:0:root:/root:/bin/bash\n"), "");
  // The page embeds neither a non-mesh nor anything of a name whose file is one.
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  in.meshes["key.stl"] = {"stl", "SECRET-KEY-BYTES", "", "", ""};
  in.meshes["alias.stl"] = {"stl", "", "", "key.stl", ""};
  const std::string page = view::buildPage(in);
  EXPECT_NE(page.find("window.KUKA_MESH_DATA = [];\nwindow.KUKA_MESHES = {};"), std::string::npos);
  EXPECT_EQ(page.find("SECRET"), std::string::npos);
  EXPECT_EQ(page.find("U0VDUkVU"), std::string::npos);  // base64 of "SECRET"
  const json s = json::parse(view::sceneJson(in));
  EXPECT_EQ(s["meshes"]["key.stl"]["note"], view::meshProblem("stl", "SECRET-KEY-BYTES"));
  EXPECT_EQ(s["meshes"]["alias.stl"]["size"], 0);
}

TEST(ViewPage, EachFileIsEmbeddedOnceForAllItsNames) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  const std::string big = std::string(80, 'B') + std::string("\x10\x27\0\0", 4) + std::string(50 * 10000, 'x');
  ASSERT_EQ(view::meshProblem("stl", big), "");
  in.meshes["m.stl"] = {"stl", big, "", "", "/elsewhere/m.stl"};
  for (int i = 0; i < 9; ++i) in.meshes["alias" + std::to_string(i) + ".stl"] = {"stl", "", "", "m.stl", ""};
  const std::string page = view::buildPage(in);
  const std::string blob = "QkJC";  // base64 of "BBB": the header's start
  EXPECT_EQ(page.find("\"" + blob), page.rfind("\"" + blob));
  EXPECT_LT(page.size(), view::buildPage(inputs(kr16ks(), kc)).size() + big.size() * 4 / 3 + 4096);
  const json s = json::parse(view::sceneJson(in));
  EXPECT_EQ(s["meshes"]["alias3.stl"]["size"], big.size());
  EXPECT_EQ(s["meshes"]["alias3.stl"]["outside"], "/elsewhere/m.stl");
  EXPECT_NE(page.find("\"alias8.stl\":0"), std::string::npos);
}

void PathPointWithDescription(view::PathView& path, const std::string& description) {
  view::PathPoint p;
  p.description = description;
  path.points.push_back(p);
}

// The page's text between "<marker>" and the end of its script element.
std::string scriptText(const std::string& page, const std::string& marker) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t end = page.find(";</script>", at);
  return page.substr(at + marker.size(), end - at - marker.size());
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

// A random name from the pieces that switch HTML's script states, line terminators, quotes,
// backslashes and random bytes (invalid UTF-8 too).
std::string hostileName(std::mt19937_64& rng) {
  static const char* const pieces[] = {
      "<!--",         "-->", "<script", "</script", "<SCRIPT ", "</",        ">", "\xE2\x80\xA8",
      "\xE2\x80\xA9", "\"",  "'",       "\\",       "<ScRiPt>", "</SCRIPT>", "a", "\\u003c"};
  std::string s;
  const int n = std::uniform_int_distribution<int>(0, 12)(rng);
  for (int i = 0; i < n; ++i) {
    const int k = std::uniform_int_distribution<int>(0, 17)(rng);
    if (k < 16)
      s += pieces[k];
    else
      s += static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
  }
  return s;
}

TEST(ViewPage, NoNameCanEndOrCommentOutAScript) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  const std::string empty = lowerCase(view::buildPage(inputs(kr16ks(), kc)));
  const char* const words[] = {"<!--", "<script", "</script"};
  std::mt19937_64 rng(2023);
  for (int n = 0; n < kuka_kdl::test::testSamples(3000); ++n) {
    const std::string name = hostileName(rng);
    view::PageInputs in = inputs(kr16ks(), kc);
    view::PathView path;
    path.label = name;
    path.samples.push_back({});
    path.samples.back().q.assign(6, 0.0);
    PathPointWithDescription(path, name);
    in.path = path;
    in.meshes[name + ".stl"] = {"stl", kEmptyStl, "", "", ""};
    in.title = name;
    const std::string page = view::buildPage(in), low = lowerCase(page);
    for (const char* w : words) ASSERT_EQ(count(low, w), count(empty, w)) << n << " " << w << " " << name;
    // What was written reads back: as given, or with invalid UTF-8 replaced as the scene's JSON does.
    const std::string expected =
        json::parse(json(name).dump(-1, ' ', false, json::error_handler_t::replace)).get<std::string>();
    const json scene = json::parse(scriptText(page, "window.KUKA_SCENE = "), nullptr, false);
    ASSERT_FALSE(scene.is_discarded()) << n;
    EXPECT_EQ(scene["path"]["label"], expected) << n;
    EXPECT_EQ(scene["path"]["points"][0]["description"], expected) << n;
    EXPECT_TRUE(scene["meshes"].contains(expected + ".stl")) << n;
    const json meshes = json::parse(scriptText(page, "window.KUKA_MESHES = "), nullptr, false);
    EXPECT_EQ(meshes, json({{expected + ".stl", 0}})) << n;
  }
}

TEST(ViewPage, ScriptCodeThatWouldOpenAnEscapedStateIsRefused) {
  const auto kc = kr16ks().chain("base_link", "tool0");
  view::PageInputs in = inputs(kr16ks(), kc);
  in.three_js = "var a = '<!--';";
  EXPECT_THROW(view::buildPage(in), std::invalid_argument);
  in.three_js = "var a = '<SCRIPT>';";
  EXPECT_THROW(view::buildPage(in), std::invalid_argument);
  in.three_js = "var a = /<\\/b>/;";
  EXPECT_NO_THROW(view::buildPage(in));
}

class ViewWeldFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto kc = kr16ks().chain("base_link", "flange");
    const auto program = kuka_kdl::task::paperProgram();
    const auto cell = kuka_kdl::task::defaultWeldCell();
    result_ = new kuka_kdl::task::WeldResult(kuka_kdl::task::runWeldJob(kc, program, cell));
    json_ = kuka_kdl::task::weldJson({{"kr16ks", kr16ks().name(), "base_link", "flange"}, "built-in"}, program, cell,
                                     *result_);
    csv_ = kuka_kdl::task::weldSamplesCsv(*result_, kc.jointNames());
  }
  static void TearDownTestSuite() { delete result_; }
  static kuka_kdl::task::WeldResult* result_;
  static std::string json_, csv_;
};
kuka_kdl::task::WeldResult* ViewWeldFiles::result_ = nullptr;
std::string ViewWeldFiles::json_, ViewWeldFiles::csv_;

TEST_F(ViewWeldFiles, ReadBackAsWritten) {
  ASSERT_TRUE(result_->solved());
  const view::PathView p = view::weldPathFromFiles(json_, csv_, "out");
  EXPECT_EQ(p.kind, "weld");
  ASSERT_EQ(p.samples.size(), result_->samples.size());
  ASSERT_EQ(p.points.size(), 11u);
  for (std::size_t i = 0; i < p.samples.size(); i += 97) {
    // weld_path.csv has 9 significant digits.
    EXPECT_NEAR(p.samples[i].t, result_->samples[i].t, 1e-8 * std::max(1.0, result_->samples[i].t));
    for (unsigned k = 0; k < 6; ++k) EXPECT_NEAR(p.samples[i].q[k], result_->samples[i].q(k), 1e-8);
    EXPECT_TRUE(p.samples[i].motion == "PTP" || p.samples[i].motion == "LIN");
  }
  for (std::size_t i = 0; i < 11; ++i)
    EXPECT_TRUE(KDL::Equal(p.points[i].target, result_->points[i].target, 1e-12)) << i;
  EXPECT_TRUE(KDL::Equal(*p.workpiece, kuka_kdl::task::defaultWeldCell().placement, 1e-9));
  EXPECT_TRUE(p.tool.has_value());
  const json s = json::parse(view::sceneJson([&] {
    static const auto kc = kr16ks().chain("base_link", "flange");
    view::PageInputs in = inputs(kr16ks(), kc);
    in.path = p;
    return in;
  }()));
  EXPECT_EQ(s["path"]["t"].size(), result_->samples.size());
  EXPECT_EQ(s["path"]["points"].size(), 11u);
}

// Every number within \p rel of its size (at least 1), every text and index the same.
void expectSamePath(const view::PathView& a, const view::PathView& b, double rel) {
  const auto near = [rel](double x, double y) { return std::abs(x - y) <= rel * std::max(1.0, std::abs(x)); };
  const auto nearQ = [&](const std::vector<double>& x, const std::vector<double>& y) {
    bool same = x.size() == y.size();
    for (std::size_t k = 0; same && k < x.size(); ++k) same = near(x[k], y[k]);
    return same;
  };
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.label, b.label);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const view::PathSample &s = a.samples[i], &t = b.samples[i];
    EXPECT_TRUE(near(s.t, t.t) && near(s.tcp.x(), t.tcp.x()) && near(s.tcp.y(), t.tcp.y()) &&
                near(s.tcp.z(), t.tcp.z()) && nearQ(s.q, t.q))
        << "sample " << i;
    EXPECT_EQ(s.motion, t.motion) << i;
    EXPECT_EQ(s.segment, t.segment) << i;
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const view::PathPoint &p = a.points[i], &r = b.points[i];
    EXPECT_EQ(std::tie(p.index, p.motion, p.description, p.errata, p.status, p.turn),
              std::tie(r.index, r.motion, r.description, r.errata, r.status, r.turn));
    EXPECT_TRUE(KDL::Equal(p.target, r.target, rel) && nearQ(p.q, r.q)) << "point " << i;
  }
  ASSERT_EQ(a.workpiece.has_value(), b.workpiece.has_value());
  ASSERT_EQ(a.tool.has_value(), b.tool.has_value());
  if (a.workpiece) EXPECT_TRUE(KDL::Equal(*a.workpiece, *b.workpiece, rel));
  if (a.tool) EXPECT_TRUE(KDL::Equal(*a.tool, *b.tool, rel));
}

// The page of `weld --out` is made from the result: the same path as the files give, to their 9 digits.
TEST_F(ViewWeldFiles, PathOfTheResultIsTheFilesReadBack) {
  const view::PathView of =
      view::pathOf(*result_, kuka_kdl::task::paperProgram(), kuka_kdl::task::defaultWeldCell(), "built-in");
  ASSERT_EQ(of.points.size(), 11u);
  EXPECT_FALSE(of.points[0].q.empty());
  expectSamePath(of, view::weldPathFromFiles(json_, csv_, "out"), 1e-8);
}

// What weldPathFromFiles says of \p j and \p c ("no error" if it reads them).
std::string weldFilesMessage(const std::string& j, const std::string& c) {
  try {
    view::weldPathFromFiles(j, c, "out");
  } catch (const view::ViewInputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST_F(ViewWeldFiles, BadFilesSayWhereAndWhat) {
  const auto message = weldFilesMessage;
  EXPECT_EQ(message("[1]", csv_), "out/summary.json: not a JSON object");
  EXPECT_EQ(message("{\"placement\": {}}", csv_), "out/summary.json: placement: no field 'x'");
  std::string bad = csv_;
  bad.insert(bad.find('\n', bad.find('\n') + 1) + 1, "1,2,3\n");
  EXPECT_NE(message(json_, bad).find("out/weld_path.csv: line 3: 3 fields, the header has"), std::string::npos);
  std::string nan = csv_;
  nan.replace(nan.find('\n') + 1, 1, "x");
  EXPECT_NE(message(json_, nan).find("out/weld_path.csv: line 2: '"), std::string::npos);
  EXPECT_EQ(message(json_, csv_.substr(0, csv_.find('\n') + 1)), "out/weld_path.csv: no samples");
  EXPECT_EQ(message(json_, "a,b\n1,2\n"), "out/weld_path.csv: line 1: header lacks t, x, y, z or q_ columns");
}

// Whole-number fields out of int's range (or not finite) are refused with the file, line or point and
// field named, never converted (a float -> int conversion out of range is undefined behaviour).
TEST_F(ViewWeldFiles, WholeNumberFieldsOutOfRangeAreRefused) {
  const auto message = weldFilesMessage;
  const char* const values[] = {"1e300", "-1e300", "1e999", "-1e999", "2147483648", "-2147483649", "nan", "inf"};
  for (const char* field : {"index", "status", "turn"})
    for (const char* v : values) {
      json j = json::parse(json_);
      j["points"][2][field] = 0.125;  // a marker, replaced in the text
      std::string text = j.dump();
      text.replace(text.find("0.125"), 5, v);
      const std::string m = message(text, csv_);
      // JSON has no nan or inf, and nlohmann refuses 1e999: those never reach the conversion.
      const bool json_number =
          std::string(v).find("e999") == std::string::npos && std::string(v) != "nan" && std::string(v) != "inf";
      EXPECT_NE(m.find(json_number ? std::string("out/summary.json: points[2]: field '") + field + "' is "
                                   : std::string("out/summary.json: not a JSON object")),
                std::string::npos)
          << field << " " << v << ": " << m;
    }
  for (const char* v : values) {
    std::string csv = csv_;
    const std::size_t row = csv.find('\n') + 1, cell = csv.find(',', row) + 1;
    csv.replace(cell, csv.find(',', cell) - cell, v);  // the first sample's segment
    const std::string m = message(json_, csv);
    EXPECT_NE(m.find("out/weld_path.csv: line 2: "), std::string::npos) << v << ": " << m;
    EXPECT_TRUE(m.find("field 'segment' is ") != std::string::npos ||
                m.find("is not a finite number") != std::string::npos)
        << v << ": " << m;
  }
  json j = json::parse(json_);
  j["points"][2]["turn"] = 2147483647.0;
  EXPECT_EQ(view::weldPathFromFiles(j.dump(), csv_, "out").points[2].turn, 2147483647);
}

// The page of `trajectory --out` is made from the KR 6 study's result: the files' path, to their 10 digits.
TEST(ViewTrajectoryFiles, PathOfTheResultIsTheFilesReadBack) {
  const RobotModel kr6 = RobotModel::fromFile(KUKA_KDL_URDF_DIR "/kr6.urdf");
  const kuka_kdl::task::StudyOptions options;
  const kuka_kdl::task::StudyResult r = kuka_kdl::task::runTrajectoryStudy(kr6.chain("base_link", "flange"), options);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const std::string json =
      kuka_kdl::task::trajectoryJson({"kr6", kr6.name(), "base_link", "flange"}, options, r, "t.csv");
  const view::PathView of = view::pathOf(r, options);
  EXPECT_EQ(of.samples.size(), r.samples.size());
  expectSamePath(of, view::trajectoryPathFromFiles(json, kuka_kdl::task::trajectoryCsv(r), "t"), 1e-9);
}

TEST(ViewTrajectoryFiles, ReadBack) {
  const std::string csv = "t,x,y,z,q_a1,q_a2,manipulability\n0,1,2,3,0.1,0.2,0.5\n0.01,1,2,3.1,0.1,0.25,0.5\n";
  const view::PathView p = view::trajectoryPathFromFiles(R"({"from": [1, 2, 3], "to": [1, 2, 3.1]})", csv, "t");
  EXPECT_EQ(p.kind, "trajectory");
  ASSERT_EQ(p.samples.size(), 2u);
  EXPECT_EQ(p.samples[1].q, (std::vector<double>{0.1, 0.25}));
  EXPECT_EQ(p.samples[1].tcp, KDL::Vector(1, 2, 3.1));
  EXPECT_EQ(p.label, "trajectory study [1,2,3] -> [1,2,3.1]");
  EXPECT_THROW(view::trajectoryPathFromFiles("{", csv, "t"), view::ViewInputError);
}

// ---------------------------------------------------------------- collisions (issue 26)

// The paper program with a block in the path (before the fixture): the job's first collision is the block's.
std::string blockedProgramText() {
  std::string text = kuka_kdl::task::paperProgramText();
  const std::size_t at = text.find("object: fixture");
  return text.insert(at, "object: block box 0.1 0.1 0.1 frame=workpiece x=-0.109 y=0.87 z=0.8\n");
}

class ViewCollisions : public ::testing::Test {
 protected:
  struct Job {
    kuka_kdl::task::WeldProgram program;
    kuka_kdl::task::WeldResult result;
    std::string json, csv;
  };
  static Job run(const kuka_kdl::task::WeldProgram& program) {
    Job j{program, kuka_kdl::task::runWeldJob(chain(), program, cell()), "", ""};
    j.json = kuka_kdl::task::weldJson({{"kr16ks", kr16ks().name(), "base_link", "flange"}, "p.weld"}, program, cell(),
                                      j.result);
    j.csv = kuka_kdl::task::weldSamplesCsv(j.result, chain().jointNames());
    return j;
  }
  static const kuka_kdl::KinematicChain& chain() {
    static const auto kc = kr16ks().chain("base_link", "flange");
    return kc;
  }
  static const kuka_kdl::collision::CollisionModel& robot() {
    static const auto m = kuka_kdl::collision::CollisionModel::fromModel(kr16ks());
    return m;
  }
  static const kuka_kdl::task::WeldCell& cell() {
    static const kuka_kdl::task::WeldCell c = [] {
      kuka_kdl::task::WeldCell cell = kuka_kdl::task::defaultWeldCell();
      cell.collision = std::make_shared<kuka_kdl::collision::CollisionModel>(robot());
      return cell;
    }();
    return c;
  }
  static void SetUpTestSuite() {
    free_ = new Job(run(kuka_kdl::task::paperProgram()));
    blocked_ = new Job(run(kuka_kdl::task::parseProgram(blockedProgramText(), "blocked.weld")));
  }
  static void TearDownTestSuite() {
    delete free_;
    delete blocked_;
  }
  static Job *free_, *blocked_;
};
ViewCollisions::Job* ViewCollisions::free_ = nullptr;
ViewCollisions::Job* ViewCollisions::blocked_ = nullptr;

void expectSameContact(const std::optional<view::ContactView>& a, const std::optional<view::ContactView>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(std::tie(a->sample, a->group_a, a->group_b), std::tie(b->sample, b->group_a, b->group_b));
  EXPECT_NEAR(a->t, b->t, 1e-12);
  EXPECT_NEAR(a->distance, b->distance, 1e-12);
}

void expectSameShapes(const std::vector<view::ShapeView>& a, const std::vector<view::ShapeView>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::tie(a[i].name, a[i].shape, a[i].size, a[i].mesh_file),
              std::tie(b[i].name, b[i].shape, b[i].size, b[i].mesh_file));
    EXPECT_TRUE(KDL::Equal(a[i].pose, b[i].pose, 1e-9)) << a[i].name;
  }
}

// pathOf and weldPathFromFiles give the same collisions: per sample to the CSV's 9 digits, the rest exactly.
void expectSameCollisions(const view::PathView& of, const view::PathView& files) {
  const view::PathCollisionsView &a = of.collisions, &b = files.collisions;
  ASSERT_TRUE(a.checked && b.checked);
  ASSERT_EQ(a.clearance.size(), of.samples.size());
  ASSERT_EQ(b.clearance.size(), a.clearance.size());
  for (std::size_t i = 0; i < a.clearance.size(); ++i)
    ASSERT_NEAR(a.clearance[i], b.clearance[i], 1e-8 * std::max(1.0, std::abs(a.clearance[i]))) << i;
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.pairs, b.pairs);
  expectSameContact(a.first, b.first);
  expectSameContact(a.least, b.least);
  expectSameShapes(of.objects, files.objects);
  expectSameShapes(of.tool_shapes, files.tool_shapes);
  EXPECT_EQ(of.allowed, files.allowed);
}

TEST_F(ViewCollisions, TheFreePathHasItsClearanceAndNoCollision) {
  ASSERT_TRUE(free_->result.solved()) << free_->result.result.message;
  const view::PathView of = view::pathOf(free_->result, free_->program, cell(), "p.weld");
  ASSERT_TRUE(of.collisions.checked);
  EXPECT_FALSE(of.collisions.first);
  ASSERT_TRUE(of.collisions.least);
  EXPECT_GT(of.collisions.least->distance, 0);
  EXPECT_EQ(of.collisions.least->distance, free_->result.collisions.clearance->distance);
  EXPECT_TRUE(std::all_of(of.collisions.collision.begin(), of.collisions.collision.end(), [](int k) { return k < 0; }));
  // The objects in the base: frame=workpiece ones composed with the placement; the tool shapes on the flange.
  ASSERT_EQ(of.objects.size(), 3u);
  EXPECT_EQ(of.objects[1].name, "table");
  EXPECT_TRUE(KDL::Equal(of.objects[1].pose, cell().placement * KDL::Frame(KDL::Vector(-0.15, 1.0, 0.3)), 1e-12));
  ASSERT_EQ(of.tool_shapes.size(), 2u);
  EXPECT_EQ(of.tool_shapes[0].pose, free_->program.tool_shapes[0].pose);
  expectSameCollisions(of, view::weldPathFromFiles(free_->json, free_->csv, "out"));
}

TEST_F(ViewCollisions, TheBlockedPathCollidesWithTheBlock) {
  ASSERT_TRUE(blocked_->result.solved()) << blocked_->result.result.message;
  const view::PathView of = view::pathOf(blocked_->result, blocked_->program, cell(), "p.weld");
  ASSERT_TRUE(of.collisions.first);
  const view::ContactView& first = *of.collisions.first;
  EXPECT_TRUE(first.group_a == "block" || first.group_b == "block") << first.group_a << " " << first.group_b;
  EXPECT_LT(first.distance, 0);
  const int k = of.collisions.collision.at(first.sample);
  ASSERT_GE(k, 0);
  EXPECT_EQ(of.collisions.pairs[static_cast<std::size_t>(k)], std::make_pair(first.group_a, first.group_b));
  for (std::size_t i = 0; i < first.sample; ++i) EXPECT_LT(of.collisions.collision[i], 0) << i;
  const view::PathView files = view::weldPathFromFiles(blocked_->json, blocked_->csv, "out");
  expectSameCollisions(of, files);
  // The scene has them for the page.
  view::PageInputs in = inputs(kr16ks(), chain());
  in.path = files;
  const json s = json::parse(view::sceneJson(in));
  EXPECT_EQ(s["path"]["collisions"]["first"]["sample"], first.sample);
  EXPECT_EQ(s["path"]["collisions"]["pair"][first.sample], k);
  EXPECT_EQ(s["path"]["collisions"]["clearance"].size(), of.samples.size());
  EXPECT_EQ(s["path"]["objects"].size(), 4u);
  EXPECT_EQ(s["path"]["tool_shapes"].size(), 2u);
  EXPECT_TRUE(s["state_collisions"].is_null());
}

// Files from before the collision check (no columns, no keys) still load, with nothing checked.
TEST_F(ViewCollisions, OldFilesWithoutTheColumnsLoad) {
  std::istringstream in(free_->csv);
  std::string line, old_csv;
  while (std::getline(in, line)) {
    for (int n = 0; n < 3; ++n) line.erase(line.rfind(','));
    old_csv += line + "\n";
  }
  json j = json::parse(free_->json);
  j.erase("collisions");
  j.erase("cell_shapes");
  const view::PathView p = view::weldPathFromFiles(j.dump(), old_csv, "out");
  EXPECT_EQ(p.samples.size(), free_->result.samples.size());
  EXPECT_FALSE(p.collisions.checked);
  EXPECT_TRUE(p.collisions.clearance.empty() && p.objects.empty() && p.tool_shapes.empty());
  view::PageInputs pi = inputs(kr16ks(), chain());
  pi.path = p;
  EXPECT_TRUE(json::parse(view::sceneJson(pi))["path"]["collisions"].is_null());
  // A job run with --no-collisions writes no columns either: nothing checked.
  kuka_kdl::task::WeldResult unchecked = free_->result;
  unchecked.collisions = {};
  EXPECT_FALSE(view::pathOf(unchecked, free_->program, cell(), "p").collisions.checked);
}

// Group names with commas and quotes are quoted in the CSV (RFC 4180) and read back; inf is no pair checked.
TEST(ViewCollisionFiles, QuotedPairNamesAndInfiniteClearance) {
  const std::string summary =
      R"({"placement": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0}, "tool": {"x": 0, "y": 0, "z": 0, "a": 0,)"
      R"( "b": 0, "c": 0}, "points": [], "collisions": {"checked": true, "first_collision": {"sample": 1, "t": 0.01,)"
      R"( "group_a": "a,\"b\"", "group_b": "c", "distance_m": -0.002}, "min_clearance": null}})";
  const std::string csv =
      "t,x,y,z,q_a1,clearance,collision_a,collision_b\n0,0,0,0,0,inf,,\n"
      "0.01,0,0,0,0,-0.002,\"a,\"\"b\"\"\",c\n";
  const view::PathView p = view::weldPathFromFiles(summary, csv, "w");
  ASSERT_TRUE(p.collisions.checked);
  EXPECT_TRUE(std::isinf(p.collisions.clearance[0]));
  EXPECT_EQ(p.collisions.collision, (std::vector<int>{-1, 0}));
  ASSERT_EQ(p.collisions.pairs.size(), 1u);
  EXPECT_EQ(p.collisions.pairs[0].first, "a,\"b\"");
  ASSERT_TRUE(p.collisions.first);
  EXPECT_EQ(p.collisions.first->group_a, "a,\"b\"");
  EXPECT_FALSE(p.collisions.least);
  EXPECT_THROW(
      view::weldPathFromFiles(summary, "t,x,y,z,q_a1,clearance,collision_a,collision_b\n0,0,0,0,0,1,a,\n", "w"),
      view::ViewInputError);
}

// The --joints state's check: FCL through the collision model, every pair in collision, the least distance.
TEST_F(ViewCollisions, TheJointsStateIsCheckedWithTheCellShapes) {
  const view::StateCollisionsView zero = view::stateCollisions(robot(), chain(), std::vector<double>(6, 0.0));
  EXPECT_TRUE(zero.pairs.empty());
  ASSERT_TRUE(zero.least);
  EXPECT_GT(zero.least->distance, 0);
  // The blocked job's first colliding sample, with the program's shapes: the job's pair is among those found.
  const view::PathView path = view::pathOf(blocked_->result, blocked_->program, cell(), "p.weld");
  const view::ContactView& first = *path.collisions.first;
  const std::vector<double> q = path.samples[first.sample].q;
  const view::StateCollisionsView s = view::stateCollisions(robot(), chain(), q, &path);
  EXPECT_EQ(s.q, q);
  EXPECT_NE(std::find(s.pairs.begin(), s.pairs.end(), std::make_pair(first.group_a, first.group_b)), s.pairs.end());
  ASSERT_TRUE(s.least);
  EXPECT_LT(s.least->distance, 0);
  EXPECT_NE(s.checked.find("objects: floor, table, block, fixture"), std::string::npos) << s.checked;
  view::PageInputs in = inputs(kr16ks(), chain());
  in.joints = q;
  in.state_collisions = s;
  const json scene = json::parse(view::sceneJson(in));
  EXPECT_EQ(scene["state_collisions"]["pairs"].size(), s.pairs.size());
  EXPECT_EQ(scene["state_collisions"]["q"].get<std::vector<double>>(), q);
  EXPECT_THROW(view::stateCollisions(robot(), chain(), {0, 0}), std::invalid_argument);
}

}  // namespace
