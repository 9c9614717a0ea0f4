#include <kuka_kdl/ik/opw_kernel.hpp>
#include <kuka_kdl/kinematics/fast_math.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::ik {

namespace {

using kinematics::fastAtan2;
constexpr double kPi = 3.14159265358979323846;

using kinematics::wrapAngle;

inline double clampUnit(double x) noexcept {
  return std::min(1.0, std::max(-1.0, x));
}

// A unit complex number e^{iθ} as (cos θ, sin θ); products add angles without trigonometry.
struct Unit {
  double c, s;
  Unit operator*(const Unit& o) const noexcept { return {c * o.c - s * o.s, s * o.c + c * o.s}; }
  Unit conj() const noexcept { return {c, -s}; }
};
inline Unit unitOf(double x, double y) noexcept {
  const double n = std::sqrt(x * x + y * y);
  return n > 0 ? Unit{x / n, y / n} : Unit{1, 0};
}

struct Position {
  double t1, t2, t3;
  Unit u1, u23;  // (cos, sin) of θ1 and θ2 + θ3
  bool overhead;
  unsigned singular;
};

}  // namespace

bool canonicalTarget(const OpwModel& m, const Eigen::Isometry3d& tip, const double* seed,
                     CanonicalTarget& out) noexcept {
  out.seed1 = seed ? m.sign[0] * seed[0] + m.offset[0] : m.offset[0];
  out.seed4 = seed ? m.sign[3] * seed[3] + m.offset[3] : m.offset[3];
  const Eigen::Isometry3d f = m.base_is_identity ? tip * m.tool_inv : m.base_inv * tip * m.tool_inv;
  out.r = f.linear();
  out.w = f.translation() - m.g.c4 * out.r.col(0);
  return out.w.allFinite() && out.r.allFinite();
}

unsigned opwWrist(const Eigen::Matrix3d& fr, double c1, double s1, double c23, double s23, double seed4,
                  double singular_tol, double* t4_out, double* t5_out, double* t6_out) noexcept {
  // R03 = Rz(θ1)·Ry(θ23); M = R03ᵀ·R = Rx(θ4)·Ry(θ5)·Rx(θ6). Row i of R03ᵀ is column i of R03.
  const Eigen::Vector3d col0(c1 * c23, s1 * c23, -s23), col1(-s1, c1, 0), col2(c1 * s23, s1 * s23, c23);
  const double m00 = col0.dot(fr.col(0));
  const double m10 = col1.dot(fr.col(0)), m11 = col1.dot(fr.col(1)), m12 = col1.dot(fr.col(2));
  const double m20 = col2.dot(fr.col(0)), m21 = col2.dot(fr.col(1)), m22 = col2.dot(fr.col(2));
  const double sb = std::sqrt(m10 * m10 + m20 * m20);  // |sin θ5|
  const unsigned wrist_flag = sb < singular_tol ? kWristSingular : 0u;
  double t4, c4, s4;
  if (sb < 1e-12) {  // A4 and A6 aligned: A4 is free, keep the seed's
    t4 = seed4;
    c4 = std::cos(t4);
    s4 = std::sin(t4);
  } else {
    t4 = fastAtan2(m10, -m20);
    c4 = -m20 / sb;
    s4 = m10 / sb;
  }
  // R' = Rx(−θ4)·M = Ry(θ5)·Rx(θ6): θ5 from column 0, θ6 from row 1 (robust at any θ5).
  const double r20 = -s4 * m10 + c4 * m20;
  const double r11 = c4 * m11 + s4 * m21;
  const double r12 = c4 * m12 + s4 * m22;
  *t4_out = t4;
  *t5_out = fastAtan2(-r20, m00);
  *t6_out = fastAtan2(-r12, r11);
  return wrist_flag;
}

int opwSolve(const OpwModel& m, const Eigen::Isometry3d& tip, const double* seed, OpwBranches& out,
             const OpwTolerances& tol) noexcept {
  for (auto& b : out) b = OpwBranch{};
  const OpwGeometry& g = m.g;
  CanonicalTarget ct;
  if (!canonicalTarget(m, tip, seed, ct)) return 0;
  const Eigen::Matrix3d& fr = ct.r;
  const Eigen::Vector3d& w = ct.w;
  const double seed1 = ct.seed1, seed4 = ct.seed4;

  const double scale = g.c2 + m.len3 + std::abs(g.a1) + std::abs(g.b);
  const double rho2 = w.x() * w.x() + w.y() * w.y();
  double r2 = rho2 - g.b * g.b;
  if (r2 < -2 * tol.reach * scale * scale) return 0;  // inside the cylinder of radius |b| around A1
  r2 = std::max(0.0, r2);
  const double r = std::sqrt(r2);
  const bool on_axis = std::sqrt(rho2) < 1e-12 * scale && g.b == 0;
  const unsigned shoulder_flag = r < tol.singular * scale ? kShoulderSingular : 0u;
  const double phi_xy = fastAtan2(w.y(), w.x());
  const Unit u_xy = on_axis ? Unit{std::cos(seed1), std::sin(seed1)} : unitOf(w.x(), w.y());
  const Unit u_psi{g.c3 / m.len3, g.a2 / m.len3};

  Position pos[4];
  bool pos_ok[4] = {false, false, false, false};
  for (int sh = 0; sh < 2; ++sh) {
    const double rr = sh == 0 ? r : -r;
    double t1;
    Unit u1;
    if (g.b == 0) {  // θ1 = atan2(Wy, Wx) in front, + π behind
      t1 = on_axis ? seed1 : phi_xy;
      u1 = u_xy;
      if (sh == 1) {
        t1 += kPi;
        u1 = {-u1.c, -u1.s};
      }
    } else {  // Rz(θ1)·(rr, b) = (Wx, Wy)
      t1 = phi_xy - fastAtan2(g.b, rr);
      u1 = u_xy * unitOf(rr, g.b).conj();
    }
    const double x = rr - g.a1;
    const double y = -(w.z() - g.c1);  // "down" is positive: Ry(θ) turns x̂ towards −ẑ
    const double dd = (x * x + y * y - g.c2 * g.c2 - m.len3 * m.len3) / (2 * g.c2 * m.len3);
    if (!(std::abs(dd) <= 1 + tol.reach)) continue;  // also rejects NaN
    const double cphi = clampUnit(dd);
    const double sphi_abs = std::sqrt(std::max(0.0, 1 - cphi * cphi));
    const unsigned elbow_flag = sphi_abs < tol.singular ? kElbowSingular : 0u;
    const double base = fastAtan2(y, x);
    const double phi_abs = fastAtan2(sphi_abs, cphi);
    const double beta_abs = fastAtan2(m.len3 * sphi_abs, g.c2 + m.len3 * cphi);
    const Unit u_base = unitOf(x, y);
    const Unit u_beta = unitOf(g.c2 + m.len3 * cphi, m.len3 * sphi_abs);
    for (int el = 0; el < 2; ++el) {
      // Elbow index 1 = A3 at or above its stretched value (KUKA Status bit 1), whatever A3's sign.
      const bool positive = (el == 1) == (m.sign[2] > 0);
      const double phi = positive ? phi_abs : -phi_abs;
      const double beta = positive ? beta_abs : -beta_abs;
      const Unit u_phi{cphi, positive ? sphi_abs : -sphi_abs};
      const Unit u_b = positive ? u_beta : u_beta.conj();
      Position& p = pos[2 * sh + el];
      p.t1 = t1;
      p.t2 = base - beta;
      p.t3 = phi - m.psi;
      p.u1 = u1;
      p.u23 = u_base * u_b.conj() * u_phi * u_psi.conj();  // θ2 + θ3 = base − β + φ − ψ
      p.singular = shoulder_flag | elbow_flag;
      p.overhead = rr < 0;
      pos_ok[2 * sh + el] = true;
    }
  }

  int count = 0;
  for (int k = 0; k < 4; ++k) {
    if (!pos_ok[k]) continue;
    const Position& p = pos[k];
    double t4, t5, t6;
    const unsigned wrist_flag = opwWrist(fr, p.u1.c, p.u1.s, p.u23.c, p.u23.s, seed4, tol.singular, &t4, &t5, &t6);
    for (int wr = 0; wr < 2; ++wr) {
      // The other wrist: θ4 + π, −θ5, θ6 + π.
      const double th[6] = {p.t1, p.t2, p.t3, wr ? t4 + kPi : t4, wr ? -t5 : t5, wr ? t6 + kPi : t6};
      OpwBranch& b = out[static_cast<std::size_t>(2 * k + wr)];
      for (int i = 0; i < 6; ++i) b.q[static_cast<std::size_t>(i)] = wrapAngle(m.sign[i] * (th[i] - m.offset[i]));
      b.valid = true;
      b.overhead = p.overhead;
      b.singular = p.singular | wrist_flag;
      ++count;
    }
  }
  return count;
}

}  // namespace kuka_kdl::ik
