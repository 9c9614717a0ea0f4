// kuka-kdl view on the command line: exit codes, messages, no partial file; kuka-kdl weld --out's
// weld_cell.html with and without three.js. The pages themselves: test_view_browser.py.
#include "cli/cli_runner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using kuka_kdl::test::CliResult;
using kuka_kdl::test::CliRun;
using kuka_kdl::test::runCli;
using kuka_kdl::test::slurp;

class CliView : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kuka_kdl_cli_view_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliResult run(std::vector<std::string> args, std::vector<std::string> env = {}) const {
    CliRun r;
    r.args = std::move(args);
    r.env = std::move(env);
    r.out_dir = dir_.string();
    r.timeout = 120;
    return runCli(r);
  }
  fs::path dir_;
};

// Numbers within \p rel of their size (at least 1), everything else equal.
void expectNear(const nlohmann::json& a, const nlohmann::json& b, double rel, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), rel * std::max(1.0, std::abs(x))) << where;
  } else if (a.is_structured() && a.type() == b.type() && a.size() == b.size()) {
    if (a.is_array())
      for (std::size_t i = 0; i < a.size(); ++i) expectNear(a[i], b[i], rel, where + "[" + std::to_string(i) + "]");
    else
      for (auto it = a.begin(); it != a.end(); ++it)
        if (b.contains(it.key()))
          expectNear(*it, b[it.key()], rel, where + "." + it.key());
        else
          ADD_FAILURE() << where << "." << it.key() << " missing";
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// The page of a job just run (its path from the result, in full precision) is kuka-kdl view's page of the
// job's folder (the path read back from the files) but for the precision of the scene's numbers.
void expectSamePageToTheFilesPrecision(const std::string& job_page, const std::string& view_page) {
  const std::string start = "window.KUKA_SCENE = ", end = ";</script>";
  const std::size_t a = job_page.find(start), b = view_page.find(start);
  ASSERT_NE(a, std::string::npos);
  ASSERT_EQ(a, b) << "the pages differ before the scene";
  const std::size_t a_end = job_page.find(end, a), b_end = view_page.find(end, b);
  ASSERT_NE(a_end, std::string::npos);
  EXPECT_EQ(job_page.substr(a_end), view_page.substr(b_end)) << "the pages differ after the scene";
  expectNear(nlohmann::json::parse(job_page.substr(a + start.size(), a_end - a - start.size())),
             nlohmann::json::parse(view_page.substr(b + start.size(), b_end - b - start.size())), 1e-8, "scene");
}

TEST_F(CliView, WritesOnePageWithEverythingInlined) {
  const std::string out = (dir_ / "kr6.html").string();
  const CliResult r = run({"view", "kr6", "--joints", "0,-90,90,0,45,0", "--deg", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("written: " + out, 0), 0u) << r.out;
  const std::string page = slurp(out);
  EXPECT_EQ(page.substr(0, 15), "<!DOCTYPE html>");
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("REVISION"), std::string::npos);  // three.js itself
  EXPECT_EQ(page.find("<script src"), std::string::npos);
}

// The scene data of the page \p path.
nlohmann::json sceneOfFile(const std::string& path) {
  const std::string page = slurp(path), start = "window.KUKA_SCENE = ";
  const std::size_t a = page.find(start) + start.size();
  return nlohmann::json::parse(page.substr(a, page.find(";</script>", a) - a));
}

// --joints is checked for collisions in C++ (FCL): the page shows the pairs while the sliders are there.
TEST_F(CliView, TheJointsStateIsCheckedForCollisions) {
  const std::string out = (dir_ / "q.html").string();
  CliResult r = run({"view", "kr16ks", "--joints", "0,-90,154,0,0,0", "--deg", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json s = sceneOfFile(out)["state_collisions"];
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["pairs"][0], nlohmann::json({"link_2", "link_4"}));
  EXPECT_LT(s["least"]["distance"].get<double>(), 0);
  EXPECT_NEAR(s["q"][2].get<double>(), 154 * M_PI / 180, 1e-12);
  r = run({"view", "kr16ks", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(sceneOfFile(out)["state_collisions"].is_null());
  // A collision mesh that cannot be read: the page is still written, without the check, and stderr says why.
  std::string urdf = slurp(KUKA_KDL_URDF_DIR "/kr16ks.urdf");
  const std::size_t at = urdf.find("<collision>");
  ASSERT_NE(at, std::string::npos);
  urdf.insert(at, "<collision><geometry><mesh filename=\"missing.stl\"/></geometry></collision>");
  std::ofstream(dir_ / "m.urdf") << urdf;
  r = run({"view", (dir_ / "m.urdf").string(), "--joints", "0,0,0,0,0,0", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("kuka-kdl view: collisions at --joints not checked: "), std::string::npos) << r.err;
  EXPECT_TRUE(sceneOfFile(out)["state_collisions"].is_null());
}

TEST_F(CliView, UsageAndInputErrorsExit2AndWriteNothing) {
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", "kr16ks", "--out", out}, {"KUKA_KDL_THREE_DIR=/nonexistent/three"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/three/three.min.js"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("libjs-three"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--out", (dir_ / "p.txt").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("ending in .html"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--weld", (dir_ / "nothing").string(), "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--joints", "1,2", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "kr16ks", "--weld", "a", "--trajectory", "b", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "nosuchrobot", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "-", "--validate", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not '-'"), std::string::npos) << r.err;
  // A weld folder with a broken CSV: the file and line named.
  fs::create_directories(dir_ / "w");
  std::ofstream(dir_ / "w" / "summary.json") << R"({"placement": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0},
    "tool": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0}, "points": []})";
  std::ofstream(dir_ / "w" / "weld_path.csv") << "t,x,y,z,q_a1\n0,1,2\n";
  r = run({"view", "kr16ks", "--weld", (dir_ / "w").string(), "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("weld_path.csv: line 2: 3 fields, the header has 5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliView, ValidatorErrorsExit1WithThePageWritten) {
  const std::string out = (dir_ / "v.html").string();
  CliResult r =
      run({"view", KUKA_KDL_TEST_DATA_DIR "/kr16ks_view_defects.urdf", "--validate", "--states", "100", "--out", out});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("validator: INVALID"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out).find("inertia.triangle"), std::string::npos);
  r = run({"view", "kr16ks", "--validate", "--states", "100", "--out", out});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("validator: valid"), std::string::npos) << r.out;
}

TEST_F(CliView, WeldWritesTheCellPageOrSaysWhyNot) {
  CliResult r = run({"weld", "--no-plot", "--dt", "0.05", "--out", (dir_ / "w").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir_ / "w" / "weld_cell.html");
  EXPECT_NE(page.find("\"kind\":\"weld\""), std::string::npos);
  // The same page as kuka-kdl view --weld of that folder, to the files' 9 digits.
  r = run({"view", "kr16ks", "--weld", (dir_ / "w").string(), "--out", (dir_ / "v.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  expectSamePageToTheFilesPrecision(page, slurp(dir_ / "v.html"));
  // Without three.js the job still succeeds, without the page, and says so.
  r = run({"weld", "--no-plot", "--dt", "0.05", "--out", (dir_ / "w2").string()}, {"KUKA_KDL_THREE_DIR=/nonexistent"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("weld_cell.html not written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "w2" / "weld_cell.html"));
  EXPECT_TRUE(fs::exists(dir_ / "w2" / "weld_path.csv"));
}

TEST_F(CliView, TrajectoryWritesItsPageAsViewDoes) {
  CliResult r = run({"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--out", (dir_ / "t").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir_ / "t" / "trajectory.html");
  EXPECT_NE(page.find("\"kind\":\"trajectory\""), std::string::npos);
  r = run({"view", "kr6", "--trajectory", (dir_ / "t").string(), "--out", (dir_ / "v.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  expectSamePageToTheFilesPrecision(page, slurp(dir_ / "v.html"));
}

// ---------------------------------------------------------------- meshes: what may be embedded

std::string binaryStl(const std::string& header, std::uint32_t triangles) {
  std::string s = header.substr(0, 80);
  s.resize(80, ' ');
  for (int k = 0; k < 4; ++k) s += static_cast<char>(triangles >> (8 * k) & 0xFF);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    std::string tri(50, '\0');
    tri[12] = static_cast<char>(t & 0xFF);  // vertices differ: the content is not all zeros
    s += tri;
  }
  return s;
}

std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += digits[v >> k & 63];
  }
  return out;  // whole groups only: a prefix of the full encoding
}

// A one-joint robot whose base_link has a visual per mesh name.
std::string meshUrdf(const std::vector<std::string>& names) {
  std::string visuals;
  for (const std::string& n : names) visuals += "<visual><geometry><mesh filename=\"" + n + "\"/></geometry></visual>";
  return "<robot name=\"m\"><link name=\"base_link\">" + visuals +
         "</link><joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"tool0\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
         "<link name=\"tool0\"/></robot>";
}

// The page's scene data (window.KUKA_SCENE).
nlohmann::json sceneOf(const std::string& page) {
  const std::string marker = "window.KUKA_SCENE = ";
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) return nullptr;
  const std::size_t end = page.find(";</script>", at);
  return nlohmann::json::parse(page.substr(at + marker.size(), end - at - marker.size()));
}

class CliViewMeshes : public CliView {
 protected:
  void SetUp() override {
    CliView::SetUp();
    fs::create_directories(dir_ / "robot" / "meshes");
    fs::create_directories(dir_ / "private");
    secret_ = binaryStl("SECRET-KEY-0123456789-do-not-share", 3);
    std::ofstream(dir_ / "private" / "id.stl", std::ios::binary) << secret_;
  }
  void writeUrdf(const std::vector<std::string>& names, const std::string& file = "robot/m.urdf") {
    std::ofstream(dir_ / file) << meshUrdf(names);
  }
  void expectNoSecret(const std::string& page) {
    EXPECT_EQ(page.find("SECRET-KEY"), std::string::npos);
    EXPECT_EQ(page.find(base64(secret_.substr(0, 60))), std::string::npos);
  }
  std::string secret_;
};

TEST_F(CliViewMeshes, NothingOutsideTheModelsFolderIsEmbeddedWithoutTheFlag) {
  fs::create_symlink(dir_ / "private" / "id.stl", dir_ / "robot" / "meshes" / "x.stl");
  const std::string abs = (dir_ / "private" / "id.stl").string();
  const std::vector<std::string> names = {"meshes/x.stl", abs, "file://" + abs, "../private/id.stl",
                                          "meshes/../../private/id.stl"};
  writeUrdf(names);
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  std::string page = slurp(out);
  expectNoSecret(page);
  const nlohmann::json scene = sceneOf(page);
  for (const std::string& n : names) {
    EXPECT_NE(scene["meshes"][n]["note"].get<std::string>().find("is outside the model's folder"), std::string::npos)
        << n;
    EXPECT_EQ(scene["meshes"][n]["size"], 0) << n;
  }
  // With --allow-outside-mesh: embedded, once, and named in the panel's data.
  r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--allow-outside-mesh", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  page = slurp(out);
  const std::string blob = base64(secret_.substr(0, 60));
  ASSERT_NE(page.find(blob), std::string::npos);
  EXPECT_EQ(page.find(blob), page.rfind(blob));
  const std::string real = fs::canonical(abs).string();
  for (const std::string& n : names) EXPECT_EQ(sceneOf(page)["meshes"][n]["outside"], real) << n;
}

TEST_F(CliViewMeshes, AUrdfFromStdinHasTheCurrentFolderAsItsRoot) {
  std::ofstream(dir_ / "robot" / "meshes" / "ok.stl", std::ios::binary) << binaryStl("stdin mesh", 2);
  writeUrdf({"meshes/ok.stl", "../private/id.stl"});
  CliRun c;
  c.args = {"view", "-", "--out", (dir_ / "p.html").string()};
  c.stdin_path = (dir_ / "robot" / "m.urdf").string();
  c.cwd = (dir_ / "robot").string();
  c.out_dir = dir_.string();
  const CliResult r = runCli(c);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir_ / "p.html");
  expectNoSecret(page);
  EXPECT_EQ(sceneOf(page)["meshes"]["meshes/ok.stl"]["size"], 84 + 2 * 50);
  EXPECT_NE(sceneOf(page)["meshes"]["../private/id.stl"]["note"].get<std::string>().find("outside"), std::string::npos);
}

TEST_F(CliViewMeshes, OnlyMeshesAreEmbeddedAndEachSaysWhyNot) {
  std::ofstream(dir_ / "robot" / "meshes" / "text.stl") << "root:x:0:0:root:/root:/bin/bash\n";
  std::ofstream(dir_ / "robot" / "meshes" / "page.dae") << "<html><body>not a mesh</body></html>\n";
  std::ofstream(dir_ / "robot" / "meshes" / "cut.stl", std::ios::binary) << binaryStl("cut", 4).substr(0, 150);
  std::ofstream(dir_ / "robot" / "meshes" / "huge.stl").close();
  fs::resize_file(dir_ / "robot" / "meshes" / "huge.stl", 65 * 1024 * 1024);  // sparse: 65 MiB
  const std::vector<std::string> names = {"meshes/text.stl", "meshes/page.dae", "meshes/cut.stl", "meshes/huge.stl",
                                          "../etc/passwd",   "meshes/none.stl", "meshes/m.obj"};
  writeUrdf(names);
  const std::string out = (dir_ / "p.html").string();
  const CliResult r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json meshes = sceneOf(slurp(out))["meshes"];
  const auto note = [&](const std::string& n) { return meshes[n]["note"].get<std::string>(); };
  EXPECT_EQ(note("meshes/text.stl").rfind("is not an STL file", 0), 0u) << note("meshes/text.stl");
  EXPECT_EQ(note("meshes/page.dae").rfind("is not a COLLADA file", 0), 0u) << note("meshes/page.dae");
  EXPECT_EQ(note("meshes/cut.stl").rfind("is not an STL file", 0), 0u) << note("meshes/cut.stl");
  EXPECT_EQ(note("meshes/huge.stl"), "is 65 MiB, over the 64 MiB mesh cap");
  EXPECT_EQ(note("../etc/passwd"), "has no file extension: only STL and DAE are drawn");
  EXPECT_EQ(note("meshes/none.stl"), "is not found beside the URDF");
  EXPECT_EQ(note("meshes/m.obj"), "is a .obj file: only STL and DAE are drawn");
  EXPECT_NE(slurp(out).find("window.KUKA_MESH_DATA = [];"), std::string::npos);
}

TEST_F(CliViewMeshes, OneFileUnderTenSpellingsIsEmbeddedOnce) {
  fs::rename(dir_ / "robot", dir_ / "kr_pkg");
  const fs::path meshes = dir_ / "kr_pkg" / "meshes";
  const std::string mesh = binaryStl("one mesh", 20000);  // 1 MB
  std::ofstream(meshes / "m.stl", std::ios::binary) << mesh;
  fs::create_directories(meshes / "sub");
  fs::create_symlink("m.stl", meshes / "link.stl");
  const std::string abs = fs::canonical(meshes / "m.stl").string();
  const std::vector<std::string> names = {"meshes/m.stl",
                                          "./meshes/m.stl",
                                          "meshes//m.stl",
                                          "meshes/sub/../m.stl",
                                          "meshes/./m.stl",
                                          "meshes/link.stl",
                                          abs,
                                          "file://" + abs,
                                          "package://kr_pkg/meshes/m.stl",
                                          "./meshes/sub/../link.stl"};
  writeUrdf(names, "kr_pkg/m.urdf");
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", (dir_ / "kr_pkg" / "m.urdf").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(out);
  const std::string blob = base64(mesh.substr(0, 60));
  ASSERT_NE(page.find(blob), std::string::npos);
  EXPECT_EQ(page.find(blob), page.rfind(blob));
  writeUrdf({}, "kr_pkg/none.urdf");
  r = run({"view", (dir_ / "kr_pkg" / "none.urdf").string(), "--out", (dir_ / "e.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_LT(page.size(), fs::file_size(dir_ / "e.html") + mesh.size() * 4 / 3 + 4096);  // one copy
  for (const std::string& n : names) EXPECT_EQ(sceneOf(page)["meshes"][n]["size"], mesh.size()) << n;
}

TEST_F(CliViewMeshes, PackagePathsAreRoots) {
  fs::create_directories(dir_ / "ws" / "other_pkg" / "meshes");
  std::ofstream(dir_ / "ws" / "other_pkg" / "meshes" / "p.stl", std::ios::binary) << binaryStl("package mesh", 2);
  writeUrdf({"package://other_pkg/meshes/p.stl"});
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(sceneOf(slurp(out))["meshes"]["package://other_pkg/meshes/p.stl"]["note"].get<std::string>().find(
                "no folder for package 'other_pkg'"),
            std::string::npos);
  for (const fs::path& root : {dir_ / "ws", dir_ / "ws" / "other_pkg"}) {
    r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--package-path", root.string(), "--out", out});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json m = sceneOf(slurp(out))["meshes"]["package://other_pkg/meshes/p.stl"];
    EXPECT_EQ(m["size"], 84 + 2 * 50) << root << m;
    EXPECT_EQ(m["outside"], "") << root;
  }
  r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--package-path", (dir_ / "nowhere").string(), "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--package-path"), std::string::npos) << r.err;
}

// $ROS_PACKAGE_PATH is searched after the --package-path folders, its entries in order, those that are not
// folders left out; a name found in neither says where it was looked for.
TEST_F(CliViewMeshes, RosPackagePathIsSearchedAfterThePackagePaths) {
  for (const char* ws : {"ws1", "ws2"}) fs::create_directories(dir_ / ws / "other_pkg" / "meshes");
  std::ofstream(dir_ / "ws1" / "other_pkg" / "meshes" / "p.stl", std::ios::binary) << binaryStl("ws1", 1);
  std::ofstream(dir_ / "ws2" / "other_pkg" / "meshes" / "p.stl", std::ios::binary) << binaryStl("ws2", 3);
  writeUrdf({"package://other_pkg/meshes/p.stl", "package://other_pkg/meshes/none.stl"});
  const std::string out = (dir_ / "p.html").string(), urdf = (dir_ / "robot" / "m.urdf").string();
  const std::string ros = "ROS_PACKAGE_PATH=" + (dir_ / "nowhere").string() + ":" + (dir_ / "ws2").string() + ":";
  const auto size = [&]() { return sceneOf(slurp(out))["meshes"]["package://other_pkg/meshes/p.stl"]["size"]; };
  CliResult r = run({"view", urdf, "--out", out}, {ros});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(size(), 84 + 3 * 50);
  const std::string none = sceneOf(slurp(out))["meshes"]["package://other_pkg/meshes/none.stl"]["note"];
  EXPECT_EQ(none.rfind("is not found in package 'other_pkg' (looked for: ", 0), 0u) << none;
  EXPECT_NE(none.find((fs::canonical(dir_ / "ws2") / "other_pkg" / "meshes" / "none.stl").string()), std::string::npos)
      << none;
  r = run({"view", urdf, "--package-path", (dir_ / "ws1").string(), "--out", out}, {ros});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(size(), 84 + 1 * 50);  // --package-path first
  r = run({"view", urdf, "--out", out}, {"ROS_PACKAGE_PATH=" + (dir_ / "nowhere").string()});
  ASSERT_EQ(r.code, 0) << r.err;  // an entry that is not a folder is no error (as in ROS)
  const std::string note = sceneOf(slurp(out))["meshes"]["package://other_pkg/meshes/p.stl"]["note"];
  EXPECT_NE(note.find("no folder for package 'other_pkg'"), std::string::npos) << note;
  EXPECT_NE(note.find("$ROS_PACKAGE_PATH"), std::string::npos) << note;
}

// A ROS-Industrial support package's own visual meshes (tests/data/third_party/view): the URDF lies beside
// the package, so its package:// names resolve through --package-path or $ROS_PACKAGE_PATH only.
TEST_F(CliView, ASupportPackagesMeshesAreEmbeddedThroughItsPackagePath) {
  const std::string root = KUKA_KDL_TEST_DATA_DIR "/third_party/view", urdf = root + "/fanuc_m10ia.urdf";
  const std::string out = (dir_ / "f.html").string();
  const std::vector<std::string> links = {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"};
  const auto meshes = [&]() { return sceneOf(slurp(out))["meshes"]; };
  const auto name = [](const std::string& link) {
    return "package://fanuc_m10ia_support/meshes/m10ia/visual/" + link + ".stl";
  };
  CliResult r = run({"view", urdf, "--out", out}, {"ROS_PACKAGE_PATH="});
  ASSERT_EQ(r.code, 0) << r.err;  // written, each mesh noted
  for (const std::string& l : links)
    EXPECT_EQ(meshes()[name(l)]["note"].get<std::string>().rfind(
                  "is not found: no folder for package 'fanuc_m10ia_support'", 0),
              0u)
        << l;
  for (const std::vector<std::string>& how :
       {std::vector<std::string>{"--package-path", root}, std::vector<std::string>{}}) {
    std::vector<std::string> args = {"view", urdf, "--out", out};
    args.insert(args.end(), how.begin(), how.end());
    r = run(args, {how.empty() ? "ROS_PACKAGE_PATH=" + root : "ROS_PACKAGE_PATH="});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json m = meshes();
    ASSERT_EQ(m.size(), links.size());
    for (const std::string& l : links) {
      EXPECT_EQ(m[name(l)]["note"], "") << l;
      EXPECT_EQ(m[name(l)]["size"], fs::file_size(root + "/fanuc_m10ia_support/meshes/m10ia/visual/" + l + ".stl"))
          << l;
    }
  }
}

// The shipped models' ASSUMED values reach the page: every axis' effort limit, the KR 16 KS base column, and
// the weld job's default torch (its TOOL and payload), which --tool and --payload replace.
TEST_F(CliView, AssumedValuesAreInThePage) {
  const std::string out = (dir_ / "a.html").string();
  CliResult r = run({"view", "kr16ks", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json a = sceneOfFile(out)["assumed"];
  int effort = 0;
  for (const nlohmann::json& v : a) effort += v["quantity"] == "effort";
  EXPECT_EQ(effort, 6) << a;
  r = run({"view", "kr6", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json kr6 = sceneOfFile(out)["assumed"];
  bool inferred = false;
  for (const nlohmann::json& v : kr6)
    inferred = inferred || v["text"] == "c4 = 0.115 m and the A4..A6 speeds are INFERRED from ARTE KR6_2 only.";
  EXPECT_TRUE(inferred) << kr6;
  r = run({"weld", "--no-plot", "--dt", "0.05", "--out", (dir_ / "w").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json path = sceneOfFile((dir_ / "w" / "weld_cell.html").string())["path"];
  EXPECT_EQ(path["tool_assumed"], true);
  EXPECT_EQ(path["payload_assumed"], true);
  EXPECT_EQ(path["payload"], 4.0);
  r = run({"weld", "--no-plot", "--dt", "0.05", "--payload", "5", "--out", (dir_ / "w5").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run({"view", "kr16ks", "--weld", (dir_ / "w5").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  path = sceneOfFile(out)["path"];
  EXPECT_EQ(path["tool_assumed"], true);
  EXPECT_EQ(path["payload_assumed"], false);
  EXPECT_EQ(path["payload"], 5.0);
}

TEST_F(CliViewMeshes, ThePageSizeCapRefusesBeforeWriting) {
  std::ofstream(dir_ / "robot" / "meshes" / "big.stl", std::ios::binary) << binaryStl("big", 30000);  // 1.5 MB
  writeUrdf({"meshes/big.stl"});
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--max-page-size", "1", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("over the 1 MiB cap on a page (--max-page-size MIB raises it)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find("p.html"), std::string::npos) << e.path();  // no temporary file
  r = run({"view", (dir_ / "robot" / "m.urdf").string(), "--max-page-size", "8", "--out", out});
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
