#include "paul_kernel.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/ik/chainiksolverpos_paul.hpp>
#include "fast_math.hpp"
#include "kernel.hpp"

#include <cmath>
#include <random>

namespace kuka_kdl::ik {

using core::kHalfPi;
using core::kPi;

namespace {

// The tool rotation between D-H frame 6 (z along A6) and the canonical flange (x along A6).
Eigen::Isometry3d frame6ToFlange() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(-kHalfPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

}  // namespace

bool dhArmFromOpw(const OpwModel& m, DhArm& out, std::string* why) {
  const OpwGeometry& g = m.g;
  if (std::abs(g.b) > 1e-12) {
    if (why) *why = "Paul's method is implemented for arms without lateral offset (b = 0)";
    return false;
  }
  const double d[6] = {g.c1, 0, 0, g.c3, 0, g.c4};
  const double a[6] = {g.a1, g.c2, g.a2, 0, 0, 0};
  const double alpha[6] = {-kHalfPi, 0, kHalfPi, -kHalfPi, kHalfPi, 0};
  for (int i = 0; i < 6; ++i) {
    out.rows[i].d = d[i];
    out.rows[i].a = a[i];
    out.rows[i].alpha = alpha[i];
    out.rows[i].sign = m.sign[static_cast<std::size_t>(i)];
    out.rows[i].offset = m.offset[static_cast<std::size_t>(i)] + (i == 2 ? kHalfPi : 0.0);
  }
  out.base = m.base;
  out.tool = frame6ToFlange() * m.tool;
  out.q3_stretched = m.q3Stretched();
  // Check against the OPW model (itself checked against the chain) on seeded random configurations.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> dist(-kPi, kPi);
  for (int k = 0; k < 64; ++k) {
    double q[6];
    for (double& v : q) v = dist(rng);
    const Eigen::Isometry3d a1 = kinematics::dhForward(out.rows, q, 6, out.base, out.tool), a2 = opwForward(m, q);
    if ((a1.matrix() - a2.matrix()).cwiseAbs().maxCoeff() > 1e-9) {
      if (why) *why = "the derived D-H table does not reproduce the chain's forward kinematics";
      return false;
    }
  }
  return true;
}

int paulSolve(const DhArm& arm, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
              const Tolerances& tol) noexcept {
  for (auto& b : out) b = Branch{};
  const kinematics::DhRow* r = arm.rows;
  const double d1 = r[0].d, a1 = r[0].a, a2 = r[1].a, a3 = r[2].a, d4 = r[3].d, d6 = r[5].d;
  const auto theta = [&](int i, double q) { return r[i].sign * q + r[i].offset; };
  const auto joint = [&](int i, double th) { return wrapAngle(r[i].sign * (th - r[i].offset)); };
  const double seed1 = theta(0, seed ? seed[0] : 0.0), seed4 = theta(3, seed ? seed[3] : 0.0);

  const Eigen::Isometry3d t06 = arm.base.inverse() * tip * arm.tool.inverse();
  const Eigen::Matrix3d& r06 = t06.linear();
  const Eigen::Vector3d pw = t06.translation() - d6 * r06.col(2);  // wrist centre: p − d6·a
  if (!pw.allFinite() || !r06.allFinite()) return 0;
  const double scale = a2 + std::hypot(a3, d4) + std::abs(a1);
  const double rho = std::hypot(pw.x(), pw.y());
  const unsigned shoulder_flag = rho < tol.singular * scale ? kShoulderSingular : 0u;
  const double rho3 = std::hypot(d4, a3), gamma = std::atan2(a3, d4);

  int count = 0;
  for (int sh = 0; sh < 2; ++sh) {
    // A1⁻¹·⁰T₆, element (3,4): −s1·px + c1·py = 0.
    double t1 = rho < 1e-12 * scale ? seed1 : std::atan2(pw.y(), pw.x());
    if (sh == 1) t1 += kPi;
    const double c1 = std::cos(t1), s1 = std::sin(t1);
    // Elements (1,4) and (2,4).
    const double kappa = c1 * pw.x() + s1 * pw.y() - a1;
    const double lambda = d1 - pw.z();
    const double k = (kappa * kappa + lambda * lambda - a2 * a2 - a3 * a3 - d4 * d4) / (2 * a2);
    if (!(std::abs(k) <= rho3 * (1 + tol.reach))) continue;
    const double root = std::sqrt(std::max(0.0, rho3 * rho3 - k * k));
    const unsigned elbow_flag = root < tol.singular * rho3 ? kElbowSingular : 0u;
    int first_elbow = -1;
    for (int e = 0; e < 2; ++e) {
      const double t3 = std::atan2(k, e == 0 ? root : -root) - gamma;
      const double s3 = std::sin(t3), c3 = std::cos(t3);
      const double aa = d4 * s3 + a3 * c3 + a2, bb = d4 * c3 - a3 * s3;
      const double t2 = std::atan2(bb * kappa + aa * lambda, aa * kappa - bb * lambda);
      // (A1·A2·A3)⁻¹·⁰T₆ = A4·A5·A6.
      const Eigen::Isometry3d t03 = kinematics::dhTransform(t1, r[0].d, r[0].a, r[0].alpha) *
                                    kinematics::dhTransform(t2, r[1].d, r[1].a, r[1].alpha) *
                                    kinematics::dhTransform(t3, r[2].d, r[2].a, r[2].alpha);
      const Eigen::Matrix3d r36 = t03.linear().transpose() * r06;
      const double s5 = std::hypot(r36(0, 2), r36(1, 2));
      const unsigned wrist_flag = s5 < tol.singular ? kWristSingular : 0u;
      double t4, t5, t6;
      if (s5 < 1e-12 && r36(2, 2) > 0) {  // A4 + A6 only: θ5 = 0, A4A5A6 = Rz(θ4 + θ6)
        t4 = seed4;
        t5 = 0;
        t6 = std::atan2(r36(1, 0), r36(0, 0)) - t4;
      } else if (s5 < 1e-12) {  // A4 − A6 only: θ5 = π, A4A5A6 = Rz(θ4 − θ6)·Ry(π)
        t4 = seed4;
        t5 = kPi;
        t6 = t4 - std::atan2(-r36(1, 0), -r36(0, 0));
      } else {
        t4 = std::atan2(r36(1, 2), r36(0, 2));
        t5 = std::atan2(s5, r36(2, 2));
        t6 = std::atan2(r36(2, 1), -r36(2, 0));
      }
      const double q3 = joint(2, t3);
      const int elbow = first_elbow < 0 ? (q3 >= arm.q3_stretched ? 1 : 0) : 1 - first_elbow;
      if (first_elbow < 0) first_elbow = elbow;
      const double th[6] = {t1, t2, t3, t4, t5, t6};
      emitWristPair(out, sh, elbow, th, joint, c1 * pw.x() + s1 * pw.y() < 0, shoulder_flag | elbow_flag | wrist_flag,
                    (rho < 1e-12 * scale ? kShoulderSingular : 0u) | (s5 < 1e-12 ? kWristSingular : 0u));
      count += 2;
    }
  }
  return count;
}

namespace {
class PaulKernel final : public detail::Kernel {
 public:
  const char* name() const noexcept override { return "paul"; }
  std::string rebuild(const OpwModel& m) override {
    std::string why;
    return dhArmFromOpw(m, arm_, &why) ? std::string() : why;
  }
  int solve(const Eigen::Isometry3d& tip, const double* seed, Branches& out,
            const Tolerances& tol) const noexcept override {
    return paulSolve(arm_, tip, seed, out, tol);
  }
  detail::Kernel* copyInto(void* storage) const override { return detail::emplace<PaulKernel>(storage, *this); }
  const DhArm& arm() const noexcept { return arm_; }

 private:
  DhArm arm_;
};
}  // namespace

detail::Kernel* detail::constructPaulKernel(void* storage) {
  return detail::emplace<PaulKernel>(storage);
}

const DhArm& ChainIkSolverPos_Paul::dhArm() const noexcept {
  return static_cast<const PaulKernel&>(kernel()).arm();
}

}  // namespace kuka_kdl::ik
