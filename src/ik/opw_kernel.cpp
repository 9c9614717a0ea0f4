#include <kuka_kdl/ik/opw_kernel.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::ik {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

// (−π, π]
inline double wrap(double a) noexcept {
  double r = std::remainder(a, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

inline double clampUnit(double x) noexcept { return std::min(1.0, std::max(-1.0, x)); }

struct Position {
  double t1, t2, t3;
  bool overhead;
  double c1, s1, c23, s23;  // cos/sin of θ1 and θ2+θ3
  unsigned singular;
};

}  // namespace

int opwSolve(const OpwModel& m, const Eigen::Isometry3d& tip, const double* seed, OpwBranches& out,
             const OpwTolerances& tol) noexcept {
  for (auto& b : out) b = OpwBranch{};
  const OpwGeometry& g = m.g;
  double ts[6] = {m.offset[0], m.offset[1], m.offset[2], m.offset[3], m.offset[4], m.offset[5]};
  if (seed)
    for (int i = 0; i < 6; ++i) ts[i] = m.sign[i] * seed[i] + m.offset[i];

  // Canonical flange and wrist centre.
  const Eigen::Isometry3d f = m.base_inv * tip * m.tool_inv;
  const Eigen::Matrix3d& fr = f.linear();
  const Eigen::Vector3d w = f.translation() - g.c4 * fr.col(0);
  if (!w.allFinite() || !fr.allFinite()) return 0;

  const double scale = g.c2 + m.len3 + std::abs(g.a1) + std::abs(g.b);
  const double rho2 = w.x() * w.x() + w.y() * w.y();
  double r2 = rho2 - g.b * g.b;
  if (r2 < -2 * tol.reach * scale * scale) return 0;  // inside the cylinder |b| around A1: unreachable
  r2 = std::max(0.0, r2);
  const double r = std::sqrt(r2);
  const double phi_xy = std::atan2(w.y(), w.x());
  const bool on_axis = std::sqrt(rho2) < 1e-12 * scale && g.b == 0;
  const unsigned shoulder_flag = r < tol.singular * scale ? kShoulderSingular : 0u;

  Position pos[4];
  bool pos_ok[4] = {false, false, false, false};
  for (int sh = 0; sh < 2; ++sh) {
    const double rr = sh == 0 ? r : -r;
    double t1;
    if (on_axis)
      t1 = sh == 0 ? ts[0] : ts[0] + kPi;  // A1 is free: keep the seed's
    else
      t1 = phi_xy - std::atan2(g.b, rr);
    const double x = rr - g.a1;
    const double y = -(w.z() - g.c1);  // "down" is positive: Ry(θ) turns x̂ towards −ẑ
    const double dd = (x * x + y * y - g.c2 * g.c2 - m.len3 * m.len3) / (2 * g.c2 * m.len3);
    if (!(std::abs(dd) <= 1 + tol.reach)) continue;  // also rejects NaN
    const double cphi = clampUnit(dd);
    const double sphi_abs = std::sqrt(std::max(0.0, 1 - cphi * cphi));
    const unsigned elbow_flag = sphi_abs < tol.singular ? kElbowSingular : 0u;
    for (int el = 0; el < 2; ++el) {
      // Elbow index 1 = A3 at or above its stretched value (KUKA Status bit 1), whatever A3's sign.
      const double sphi = ((el == 1) == (m.sign[2] > 0)) ? sphi_abs : -sphi_abs;
      const double phi = std::atan2(sphi, cphi);
      const double t2 = std::atan2(y, x) - std::atan2(m.len3 * sphi, g.c2 + m.len3 * cphi);
      const double t3 = phi - m.psi;
      Position& p = pos[2 * sh + el];
      p.t1 = t1;
      p.t2 = t2;
      p.t3 = t3;
      p.c1 = std::cos(t1);
      p.s1 = std::sin(t1);
      p.c23 = std::cos(t2 + t3);
      p.s23 = std::sin(t2 + t3);
      p.singular = shoulder_flag | elbow_flag;
      p.overhead = rr < 0;
      pos_ok[2 * sh + el] = true;
    }
  }

  int count = 0;
  for (int k = 0; k < 4; ++k) {
    if (!pos_ok[k]) continue;
    const Position& p = pos[k];
    // R03 = Rz(θ1)·Ry(θ23); M = R03ᵀ·R = Rx(θ4)·Ry(θ5)·Rx(θ6).
    Eigen::Matrix3d r03;
    r03 << p.c1 * p.c23, -p.s1, p.c1 * p.s23,  //
        p.s1 * p.c23, p.c1, p.s1 * p.s23,      //
        -p.s23, 0, p.c23;
    const Eigen::Matrix3d mm = r03.transpose() * fr;
    const double sb = std::hypot(mm(1, 0), mm(2, 0));  // |sin θ5|
    const unsigned wrist_flag = sb < tol.singular ? kWristSingular : 0u;
    const double t4_base = sb < 1e-12 ? ts[3] : std::atan2(mm(1, 0), -mm(2, 0));
    for (int wr = 0; wr < 2; ++wr) {
      const double t4 = wr == 0 ? t4_base : t4_base + kPi;
      // R' = Rx(−θ4)·M = Ry(θ5)·Rx(θ6): θ5 from column 0, θ6 from row 1 (robust at any θ5).
      const double c4 = std::cos(t4), s4 = std::sin(t4);
      const double r00 = mm(0, 0);
      const double r20 = -s4 * mm(1, 0) + c4 * mm(2, 0);
      const double r11 = c4 * mm(1, 1) + s4 * mm(2, 1);
      const double r12 = c4 * mm(1, 2) + s4 * mm(2, 2);
      const double t5 = std::atan2(-r20, r00);
      const double t6 = std::atan2(-r12, r11);
      OpwBranch& b = out[static_cast<std::size_t>(2 * k + wr)];
      const double th[6] = {p.t1, p.t2, p.t3, t4, t5, t6};
      for (int i = 0; i < 6; ++i) b.q[static_cast<std::size_t>(i)] = wrap(m.sign[i] * (th[i] - m.offset[i]));
      b.valid = true;
      b.overhead = p.overhead;
      b.singular = p.singular | wrist_flag;
      ++count;
    }
  }
  return count;
}

}  // namespace kuka_kdl::ik
