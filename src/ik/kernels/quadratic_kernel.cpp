#include "quadratic_kernel.hpp"

#include <kuka_kdl/core/constants.hpp>
#include "fast_math.hpp"
#include "kernel.hpp"

#include <algorithm>
#include <cmath>

namespace kuka_kdl::ik {

using core::kPi;

namespace {

// The angles θ with x·cos θ + z·sin θ = k from the chapter's quadratic in sin θ (Eq. 3, 5):
// a·s² + b·s + c = 0. The cosine comes from the linear relation the quadratic was squared from, not
// from ±√(1 − s²) (sin⁻¹ loses the quadrant). When |z| > |x| that division would lose digits, so the
// same quadratic is solved for cos θ instead (x and z swap roles: b' = 4·x·L·D, c' = D² − 4z²L²) and the
// sine follows from the linear relation. Returns how many angles (0 or 2).
int anglesFromQuadratic(double x, double z, double k, double len, double reach_tol, double angles[2]) noexcept {
  const bool by_sine = std::abs(x) >= std::abs(z);
  const double u = by_sine ? z : x, v = by_sine ? x : z;  // solve for the component along u
  // With D' = −2·len·k (so that k = −D'/(2·len) as in Eq. 3–6):
  const double dd = -2 * len * k;
  const double a = 4 * x * x * len * len + 4 * z * z * len * len, b = 4 * u * len * dd,
               c = dd * dd - 4 * v * v * len * len;
  double disc = b * b - 4 * a * c;
  if (disc < -reach_tol * std::max(b * b, std::abs(4 * a * c))) return 0;
  disc = std::max(0.0, disc);
  const double sq = std::sqrt(disc);
  for (int i = 0; i < 2; ++i) {
    const double w = std::min(1.0, std::max(-1.0, (-b + (i == 0 ? sq : -sq)) / (2 * a)));
    const double other = (k - u * w) / v;  // the linear relation
    angles[i] = by_sine ? std::atan2(w, other) : std::atan2(other, w);
  }
  return 2;
}

}  // namespace

int quadraticArm(double x, double z, double l3, double l4, std::array<std::array<double, 2>, 2>& solutions,
                 double reach_tol) noexcept {
  const double r2 = x * x + z * z;
  if (!(std::sqrt(r2) <= (l3 + l4) * (1 + reach_tol)) || !(std::sqrt(r2) >= std::abs(l3 - l4) * (1 - reach_tol)) ||
      !(r2 > 0))
    return 0;
  // Eq. 3–4: x·cos θ1 + z·sin θ1 = −D/(2·L3), D = L4² − L3² − X² − Z²;
  // Eq. 5–6: x·cos(θ1+θ2) + z·sin(θ1+θ2) = −d/(2·L4), d = L3² − L4² − X² − Z² (b with the lower-case d).
  const double D = l4 * l4 - l3 * l3 - r2, d = l3 * l3 - l4 * l4 - r2;
  double t1[2], t12[2];
  if (anglesFromQuadratic(x, z, -D / (2 * l3), l3, reach_tol, t1) == 0 ||
      anglesFromQuadratic(x, z, -d / (2 * l4), l4, reach_tol, t12) == 0)
    return 0;
  for (int i = 0; i < 2; ++i) {
    // Pair each θ1 with the forearm angle that closes the loop L3·e^{iθ1} + L4·e^{i(θ1+θ2)} = (X, Z) ...
    double best = 1e300, a = t1[i], p = t12[0];
    for (int j = 0; j < 2; ++j) {
      const double ex = l3 * std::cos(a) + l4 * std::cos(t12[j]) - x, ez = l3 * std::sin(a) + l4 * std::sin(t12[j]) - z;
      if (ex * ex + ez * ez < best) {
        best = ex * ex + ez * ez;
        p = t12[j];
      }
    }
    // ... and polish the pair with two Newton steps on that loop: the quadratic formula loses digits
    // near a double root (arm nearly stretched), Newton restores them where the Jacobian is regular.
    for (int it = 0; it < 2; ++it) {
      const double ca = std::cos(a), sa = std::sin(a), cp = std::cos(p), sp = std::sin(p);
      const double fx = l3 * ca + l4 * cp - x, fz = l3 * sa + l4 * sp - z;
      const double det = l3 * l4 * (ca * sp - sa * cp);  // L3·L4·sin(p − a)
      if (std::abs(det) < 1e-9 * l3 * l4) break;
      // J = [[−L3·sa, −L4·sp], [L3·ca, L4·cp]]
      a -= (l4 * cp * fx + l4 * sp * fz) / det;
      p -= (-l3 * ca * fx - l3 * sa * fz) / det;
    }
    solutions[static_cast<std::size_t>(i)] = {a, p};
  }
  return 2;
}

int quadraticSolve(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
                   const Tolerances& tol) noexcept {
  for (auto& b : out) b = Branch{};
  const OpwGeometry& g = m.g;
  CanonicalTarget ct;
  if (!canonicalTarget(m, tip, seed, ct)) return 0;
  const Eigen::Matrix3d& fr = ct.r;
  const Eigen::Vector3d& w = ct.w;
  const double seed1 = ct.seed1, seed4 = ct.seed4;
  const double scale = g.c2 + m.len3 + std::abs(g.a1);
  const double rho = std::hypot(w.x(), w.y());
  const unsigned shoulder_flag = rho < tol.singular * scale ? kShoulderSingular : 0u;
  int count = 0;
  for (int sh = 0; sh < 2; ++sh) {
    // θ0 of the chapter's Eq. 10: the arm plane through the wrist centre.
    double t1 = rho < 1e-12 * scale ? seed1 : std::atan2(w.y(), w.x());
    double r = rho;
    if (sh == 1) {
      t1 += kPi;
      r = -rho;
    }
    // The chapter's plane: X along the arm from A2, Z up; its θ1 = −θ2 (canonical), θ1 + θ2 the
    // forearm's direction = −(θ2 + θ3 + ψ) (canonical; ψ = atan2(a2, c3)).
    std::array<std::array<double, 2>, 2> arm{};
    if (quadraticArm(r - g.a1, w.z() - g.c1, g.c2, m.len3, arm, tol.reach) == 0) continue;
    const double x = r - g.a1, z = w.z() - g.c1;
    const double cphi =
        std::min(1.0, std::max(-1.0, (x * x + z * z - g.c2 * g.c2 - m.len3 * m.len3) / (2 * g.c2 * m.len3)));
    const unsigned elbow_flag = std::sqrt(std::max(0.0, 1 - cphi * cphi)) < tol.singular ? kElbowSingular : 0u;
    int first_elbow = -1;
    for (int e = 0; e < 2; ++e) {
      const double t2 = -arm[static_cast<std::size_t>(e)][0];
      const double t23 = -arm[static_cast<std::size_t>(e)][1] - m.psi;
      const double t3 = t23 - t2;
      double t4, t5, t6;
      bool wrist_free = false;
      const unsigned wrist_flag = opwWrist(fr, std::cos(t1), std::sin(t1), std::cos(t23), std::sin(t23), seed4,
                                           tol.singular, &t4, &t5, &t6, &wrist_free);
      const double q3 = wrapAngle(m.sign[2] * (t3 - m.offset[2]));
      const int elbow = first_elbow < 0 ? (q3 >= m.q3_stretched ? 1 : 0) : 1 - first_elbow;
      if (first_elbow < 0) first_elbow = elbow;
      const double th[6] = {t1, t2, t3, t4, t5, t6};
      const auto joint = [&m](int i, double angle) {
        return wrapAngle(m.sign[static_cast<std::size_t>(i)] * (angle - m.offset[static_cast<std::size_t>(i)]));
      };
      emitWristPair(out, sh, elbow, th, joint, r < 0, shoulder_flag | elbow_flag | wrist_flag,
                    (rho < 1e-12 * scale ? kShoulderSingular : 0u) | (wrist_free ? kWristSingular : 0u));
      count += 2;
    }
  }
  return count;
}

namespace {
class QuadraticKernel final : public detail::Kernel {
 public:
  const char* name() const noexcept override { return "quadratic"; }
  std::string rebuild(const OpwModel& m) override {
    model_ = KernelModel(m);
    if (m.g.b == 0) return {};
    return "the chapter's planar method needs an arm without lateral offset (b = 0)";
  }
  int solve(const Eigen::Isometry3d& tip, const double* seed, Branches& out,
            const Tolerances& tol) const noexcept override {
    return quadraticSolve(model_, tip, seed, out, tol);
  }
  detail::Kernel* copyInto(void* storage) const override { return detail::emplace<QuadraticKernel>(storage, *this); }

 private:
  KernelModel model_;
};
}  // namespace

detail::Kernel* detail::constructQuadraticKernel(void* storage) {
  return detail::emplace<QuadraticKernel>(storage);
}

}  // namespace kuka_kdl::ik
