// Shared helpers of the test suite: seeded randomness, data-file reading, pose comparison.
#pragma once

#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kuka_kdl::test {

inline std::string urdfPath(const std::string& name) {
  return std::string(KUKA_KDL_URDF_DIR) + "/" + name;
}
/// The base_link -> tool0 chain of a shipped model ("kr16ks", "kr6").
inline KinematicChain chainOf(const std::string& model) {
  return RobotModel::fromFile(urdfPath(model + ".urdf")).chain("base_link", "tool0");
}

/// The tip frame of \p c at \p q (KDL's recursive FK).
inline KDL::Frame fk(const KDL::Chain& c, const KDL::JntArray& q) {
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(c).JntToCart(q, f);
  return f;
}

inline std::string dataPath(const std::string& name) {
  return std::string(KUKA_KDL_TEST_DATA_DIR) + "/" + name;
}

/// The seed of every property test: $KUKA_KDL_TEST_SEED, or a fixed default. Tests print it in a
/// SCOPED_TRACE so that a failure can be replayed.
inline std::uint64_t testSeed() {
  if (const char* s = std::getenv("KUKA_KDL_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return 20261212;
}

/// How many random samples a property test draws: $KUKA_KDL_TEST_SAMPLES, else \p fallback times
/// $KUKA_KDL_TEST_SCALE (default 1; `tools/dev.sh sanitize` sets 0.1) but never below min(\p fallback,
/// 100): a test of a few cases that must each occur keeps them all.
inline int testSamples(int fallback) {
  if (const char* s = std::getenv("KUKA_KDL_TEST_SAMPLES")) return std::atoi(s);
  const char* scale = std::getenv("KUKA_KDL_TEST_SCALE");
  const double f = scale ? std::strtod(scale, nullptr) : 1.0;
  if (!(f > 0 && f < 1) || fallback <= 100) return fallback;
  return std::max(100, static_cast<int>(fallback * f));
}

inline std::string seedTrace() {
  return "seed " + std::to_string(testSeed()) + " (set KUKA_KDL_TEST_SEED to replay)";
}

/// Rows of a whitespace- or comma-separated data file; '#' starts a comment (citations live there).
inline std::vector<std::vector<std::string>> readTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read test data " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',' || c == '\t') c = ' ';
    std::istringstream ss(line);
    std::vector<std::string> row;
    std::string cell;
    while (ss >> cell) row.push_back(cell);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

/// A data file of "key value value ..." rows as key -> numbers.
inline std::map<std::string, std::vector<double>> readKeyedNumbers(const std::string& path) {
  std::map<std::string, std::vector<double>> d;
  for (const auto& row : readTable(path)) {
    std::vector<double> v;
    for (std::size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    d[row[0]] = v;
  }
  return d;
}

/// An Eigen isometry (the kernels' frames) as a KDL frame: core::toKdl, the one home of the conversions.
using core::toKdl;

/// Translation distance (m) and rotation angle (rad) between two frames.
inline double translationError(const KDL::Frame& a, const KDL::Frame& b) {
  return core::norm(a.p - b.p);
}
/// The angle of a.M⁻¹·b.M as atan2(sin, cos), exact down to 1e-16 rad. (KDL's GetRotAngle returns 0
/// below about 1e-6 rad, which would hide the errors these tests bound.)
inline double rotationError(const KDL::Frame& a, const KDL::Frame& b) {
  const KDL::Rotation r = a.M.Inverse() * b.M;
  const double s =
      0.5 * std::sqrt(std::pow(r(2, 1) - r(1, 2), 2) + std::pow(r(0, 2) - r(2, 0), 2) + std::pow(r(1, 0) - r(0, 1), 2));
  const double c = 0.5 * (r(0, 0) + r(1, 1) + r(2, 2) - 1);
  return std::atan2(s, c);
}

/// KUKA Status from the geometry (docs/kuka_data.md §3), independently of the IK solvers: bit 0 when the
/// wrist centre (the origin of the chain \p to_wrist's tip, e.g. link_5) has negative x in the A1
/// coordinate system, bit 1 when A3 ≥ atan2(−a2, c3), bit 2 when A5 < 0. A1 turns about −z (KUKA).
inline int kukaStatusFromGeometry(const KDL::Chain& to_wrist, const KDL::JntArray& q, double a2 = 0.035,
                                  double c3 = 0.67) {
  KDL::ChainFkSolverPos_recursive fk(to_wrist);
  KDL::JntArray q5(to_wrist.getNrOfJoints());
  for (unsigned i = 0; i < q5.rows(); ++i) q5(i) = q(i);
  KDL::Frame w;
  fk.JntToCart(q5, w);
  const double x1 = std::cos(q(0)) * w.p.x() - std::sin(q(0)) * w.p.y();
  return (x1 < 0 ? 1 : 0) | (q(2) >= std::atan2(-a2, c3) ? 2 : 0) | (q(4) < 0 ? 4 : 0);
}

}  // namespace kuka_kdl::test
