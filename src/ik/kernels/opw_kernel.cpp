#include "opw_kernel.hpp"

#include <kuka_kdl/core/constants.hpp>
#include "fast_math.hpp"
#include "kernel.hpp"
#include "../simd/opw_batch.hpp"

#include <algorithm>
#include <cmath>

namespace kuka_kdl::ik {

using core::kPi;

namespace {

// A complex number x + iy; for a unit one, (cos θ, sin θ): products add angles without trigonometry.
struct Cplx {
  double c, s;
  Cplx operator*(const Cplx& o) const noexcept { return {c * o.c - s * o.s, s * o.c + c * o.s}; }
  Cplx operator*(double k) const noexcept { return {c * k, s * k}; }
  Cplx conj() const noexcept { return {c, -s}; }
  double norm2() const noexcept { return c * c + s * s; }
};

// The rows of N = Rz(θ1)ᵀ·R for the flange rotation R: shared by both elbows of a shoulder, since
// M = R03ᵀ·R = Ry(θ2+θ3)ᵀ·N with R03 = Rz(θ1)·Ry(θ2+θ3).
struct ShoulderRows {
  double n0[3], n1[3], r2[3];
};
inline ShoulderRows shoulderRows(const Eigen::Matrix3d& fr, Cplx u1) noexcept {
  ShoulderRows n;
  for (int j = 0; j < 3; ++j) {
    n.n0[j] = u1.c * fr(0, j) + u1.s * fr(1, j);
    n.n1[j] = u1.c * fr(1, j) - u1.s * fr(0, j);
    n.r2[j] = fr(2, j);
  }
  return n;
}

// The (y, x) arguments of atan2 for θ4, θ5, θ6 of the arm position with rows \p n and (cos, sin) of
// θ2 + θ3 \p u23, with θ5 >= 0 (the other wrist is θ4 + π, −θ5, θ6 + π), where M = Rx(θ4)·Ry(θ5)·Rx(θ6).
// The caller evaluates the three atan2, which lets opwSolve batch those of all four arm positions.
inline unsigned wristArgs(const ShoulderRows& n, Cplx u23, double seed4, double singular_tol, double* y, double* x,
                          bool* free) noexcept {
  const double c = u23.c, s = u23.s;  // Ry(θ)ᵀ: row 0 = (c, 0, −s), row 2 = (s, 0, c)
  const double m00 = c * n.n0[0] - s * n.r2[0];
  const double m10 = n.n1[0], m11 = n.n1[1], m12 = n.n1[2];
  const double m20 = s * n.n0[0] + c * n.r2[0], m21 = s * n.n0[1] + c * n.r2[1], m22 = s * n.n0[2] + c * n.r2[2];
  // Column 0 of M is (c5, s4·s5, −c4·s5), so θ4 = atan2(m10, −m20) and |sin θ5| = |(m10, m20)|.
  const double sb = std::sqrt(m10 * m10 + m20 * m20);
  *free = !(sb >= 1e-12);
  if (sb >= 1e-12) {
    // θ6 from row 1 of R' = Rx(−θ4)·M = Ry(θ5)·Rx(θ6) (robust at any θ5), scaled by sb > 0, which atan2
    // ignores: (c4, s4)·sb = (−m20, m10).
    y[0] = m10, x[0] = -m20;
    y[1] = sb, x[1] = m00;
    y[2] = m20 * m12 - m10 * m22, x[2] = m10 * m21 - m20 * m11;
  } else {  // A4 and A6 aligned: A4 is free, keep the seed's
    const double c4 = std::cos(seed4), s4 = std::sin(seed4);
    y[0] = s4, x[0] = c4;
    y[1] = s4 * m10 - c4 * m20, x[1] = m00;
    y[2] = -(c4 * m12 + s4 * m22), x[2] = c4 * m11 + s4 * m21;
  }
  return sb < singular_tol ? kWristSingular : 0u;
}

}  // namespace

KernelModel::KernelModel(const OpwModel& m)
    : g(m.g),
      sign(m.sign),
      offset(m.offset),
      base_inv(m.baseInverse()),
      tool_inv(m.toolInverse()),
      base_is_identity(m.base.isApprox(Eigen::Isometry3d::Identity(), 0.0)),
      psi(m.forearmAngle()),
      len3(m.forearmLength()),
      q3_stretched(m.q3Stretched()) {}

bool canonicalTarget(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed,
                     CanonicalTarget& out) noexcept {
  out.seed1 = seed ? m.sign[0] * seed[0] + m.offset[0] : m.offset[0];
  out.seed4 = seed ? m.sign[3] * seed[3] + m.offset[3] : m.offset[3];
  const Eigen::Isometry3d f = m.base_is_identity ? tip * m.tool_inv : m.base_inv * tip * m.tool_inv;
  out.r = f.linear();
  out.w = f.translation() - m.g.c4 * out.r.col(0);
  return out.w.allFinite() && out.r.allFinite();
}

unsigned opwWrist(const Eigen::Matrix3d& fr, double c1, double s1, double c23, double s23, double seed4,
                  double singular_tol, double* t4, double* t5, double* t6, bool* free) noexcept {
  double y[4] = {0, 0, 0, 0}, x[4] = {0, 0, 0, 0}, t[4];
  bool wrist_free = false;
  const unsigned flag = wristArgs(shoulderRows(fr, {c1, s1}), {c23, s23}, seed4, singular_tol, y, x, &wrist_free);
  if (free) *free = wrist_free;
  fastAtan2x2(y, x, t);
  fastAtan2x2(y + 2, x + 2, t + 2);
  *t4 = t[0];
  *t5 = t[1];
  *t6 = t[2];
  return flag;
}

namespace {

// What both shoulders of one target share: the model's scalars (as locals, read before the first store:
// a load from the solver, on the heap, that follows stores to the stack can alias them at a random 4 KiB
// offset (ASLR), which made about half of the processes 15 % slower), the canonical target, and A1.
struct Target {
  OpwGeometry g;
  double len3, psi;
  std::array<double, 6> sign, offset;
  CanonicalTarget ct;
  double r;      // the wrist centre's distance from A1 in the arm plane
  bool on_axis;  // A1 is free
  unsigned shoulder_flag;
  double inv1;  // 1 / |e^{iθ1}| of the unnormalised direction
  Cplx u_psi;   // e^{iψ}
  double inv_2c2l3;
};

// The twenty atan2 arguments of one target, evaluated in one batch, two at a time (every angle is an
// atan2 of values that need no other angle). Slots: [sh] θ1 of shoulder sh; [2 + 3·sh] |φ| (the elbow
// angle), [3 + 3·sh + el] θ2; [8 + 3·k …] θ4, θ5, θ6 of arm position k = 2·sh + el.
struct Atan2Batch {
  double ys[20], xs[20], angle[20];
  bool pos_ok[4] = {false, false, false, false};
  bool positive[4] = {false, false, false, false};
  unsigned singular[4] = {0, 0, 0, 0};
  bool wrist_free[4] = {false, false, false, false};
};

// Stage 1: the canonical target and A1. \return false when no branch can reach it.
[[gnu::always_inline]] inline bool prepare(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed,
                                           const Tolerances& tol, Target& t) noexcept {
  t.g = m.g;
  t.len3 = m.len3, t.psi = m.psi;
  t.sign = m.sign, t.offset = m.offset;
  if (!canonicalTarget(m, tip, seed, t.ct)) return false;
  const OpwGeometry& g = t.g;
  const Eigen::Vector3d& w = t.ct.w;
  const double scale = g.c2 + t.len3 + std::abs(g.a1) + std::abs(g.b);
  const double rho2 = w.x() * w.x() + w.y() * w.y();
  double r2 = rho2 - g.b * g.b;
  if (r2 < -2 * tol.reach * scale * scale) return false;  // inside the cylinder of radius |b| around A1
  r2 = std::max(0.0, r2);
  t.r = std::sqrt(r2);
  // Rz(θ1)·(rr, b) = (Wx, Wy): e^{iθ1} ∝ (Wx + i·Wy)·(rr − i·b), of modulus √(ρ²·(r² + b²)). A1 is free
  // when the wrist centre is on its axis (and b = 0, or within the reach tolerance of the cylinder).
  const double mod1 = std::sqrt(rho2 * (r2 + g.b * g.b));
  // (A wrist centre this close to the axis passed the cylinder test above only if |b| is within the reach
  // tolerance: every A1 is then equally good, whatever rounding puts into the direction.)
  t.on_axis = std::sqrt(rho2) < 1e-12 * scale || !(mod1 > 0);
  t.shoulder_flag = t.r < tol.singular * scale ? kShoulderSingular : 0u;
  t.inv1 = t.on_axis ? 0.0 : 1.0 / mod1;
  t.u_psi = Cplx{g.c3 / t.len3, g.a2 / t.len3};
  t.inv_2c2l3 = 1.0 / (2 * g.c2 * t.len3);
  return true;
}

// Stage 2, per shoulder \p sh: θ1, the elbow, θ2 and the wrist arguments of both elbows (their slots).
[[gnu::always_inline]] inline void shoulderArgs(const Target& t, int sh, const Tolerances& tol,
                                                Atan2Batch& b) noexcept {
  const OpwGeometry& g = t.g;
  const Eigen::Vector3d& w = t.ct.w;
  const double len3 = t.len3;
  double* ys = b.ys;
  double* xs = b.xs;
  const double rr = sh == 0 ? t.r : -t.r;
  Cplx u1;
  if (t.on_axis) {  // A1 is free: keep the seed's (θ1 = seed, seed + π)
    u1 = Cplx{std::cos(t.ct.seed1), std::sin(t.ct.seed1)} * (sh == 0 ? 1.0 : -1.0);
    ys[sh] = u1.s, xs[sh] = u1.c;
  } else {
    const Cplx z1 = Cplx{w.x(), w.y()} * Cplx{rr, -g.b};
    ys[sh] = z1.s, xs[sh] = z1.c;
    u1 = z1 * t.inv1;
  }
  const double x = rr - g.a1;
  const double y = -(w.z() - g.c1);  // "down" is positive: Ry(θ) turns x̂ towards −ẑ
  const double dd = (x * x + y * y - g.c2 * g.c2 - len3 * len3) * t.inv_2c2l3;
  if (!(std::abs(dd) <= 1 + tol.reach)) {  // also rejects NaN
    for (int i : {2 + 3 * sh, 3 + 3 * sh, 4 + 3 * sh}) ys[i] = xs[i] = 0;
    for (int i = 8 + 6 * sh; i < 14 + 6 * sh; ++i) ys[i] = xs[i] = 0;
    return;
  }
  const double cphi = std::min(1.0, std::max(-1.0, dd));
  const double sphi_abs = std::sqrt(std::max(0.0, 1 - cphi * cphi));
  ys[2 + 3 * sh] = sphi_abs, xs[2 + 3 * sh] = cphi;
  // Shoulder to wrist centre in the arm plane: z = |z|·e^{i(θ2 + β)}, with c2 + len3·e^{iφ} = |z|·e^{iβ}.
  Cplx z{x, y}, v{g.c2 + len3 * cphi, len3 * sphi_abs};
  double inv;  // 1 / (|z|·|v|)
  if (z.norm2() * v.norm2() > 1e-200) {
    inv = 1.0 / std::sqrt(z.norm2() * v.norm2());
  } else {  // the wrist centre at or near the A2 axis (c2 ≈ len3, folded): normalise each, nothing underflows
    const double nz = std::hypot(z.c, z.s), nv = std::hypot(v.c, v.s);
    z = nz > 0 ? z * (1 / nz) : Cplx{1, 0};  // on the axis θ2 is free
    v = nv > 0 ? v * (1 / nv) : Cplx{1, 0};
    inv = 1;
  }
  const ShoulderRows rows = shoulderRows(t.ct.r, u1);
  for (int el = 0; el < 2; ++el) {
    // Elbow index 1 = A3 at or above its stretched value (KUKA Status bit 1), whatever A3's sign.
    const int k = 2 * sh + el;
    b.positive[k] = (el == 1) == (t.sign[2] > 0);
    const Cplx e_phi{cphi, b.positive[k] ? sphi_abs : -sphi_abs};
    const Cplx w2 = z * (b.positive[k] ? v : v.conj()).conj();  // ∝ e^{iθ2}
    ys[3 + 3 * sh + el] = w2.s, xs[3 + 3 * sh + el] = w2.c;
    const Cplx u23 = w2 * e_phi * t.u_psi.conj() * inv;  // e^{i(θ2 + θ3)}, θ3 = φ − ψ
    b.singular[k] = t.shoulder_flag | (sphi_abs < tol.singular ? kElbowSingular : 0u) |
                    wristArgs(rows, u23, t.ct.seed4, tol.singular, ys + 8 + 3 * k, xs + 8 + 3 * k, &b.wrist_free[k]);
    b.pos_ok[k] = true;
  }
}

// Stage 3: the eight branches from the evaluated angles. \return the number of valid branches.
[[gnu::always_inline]] inline int assemble(const Target& t, const Atan2Batch& b, Branches& out) noexcept {
  const double* angle = b.angle;
  int count = 0;
  for (int k = 0; k < 4; ++k) {
    if (!b.pos_ok[k]) {
      out[static_cast<std::size_t>(2 * k)] = out[static_cast<std::size_t>(2 * k + 1)] = Branch{};
      continue;
    }
    const int sh = k / 2;
    const double* t456 = angle + 8 + 3 * k;
    const double th[6] = {
        angle[sh], angle[3 + k + sh], (b.positive[k] ? angle[2 + 3 * sh] : -angle[2 + 3 * sh]) - t.psi,
        t456[0],   t456[1],           t456[2]};
    Branch& br = out[static_cast<std::size_t>(2 * k)];
    Branch& f = out[static_cast<std::size_t>(2 * k + 1)];  // the other wrist: θ4 + π, −θ5, θ6 + π
    for (int i = 0; i < 6; ++i) br.q[static_cast<std::size_t>(i)] = wrapAngle(t.sign[i] * (th[i] - t.offset[i]));
    f.q = br.q;
    f.q[3] = wrapAngle(br.q[3] + kPi);  // ±π is the same turn whatever the joint's sign and offset
    f.q[4] = wrapAngle(t.sign[4] * (-th[4] - t.offset[4]));
    f.q[5] = wrapAngle(br.q[5] + kPi);
    br.valid = f.valid = true;
    br.overhead = f.overhead = sh == 1 && t.r > 0;
    br.singular = f.singular = b.singular[k];
    br.free = f.free = (t.on_axis ? kShoulderSingular : 0u) | (b.wrist_free[k] ? kWristSingular : 0u);
    count += 2;
  }
  return count;
}

}  // namespace

int opwSolve(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
             const Tolerances& tol) noexcept {
  // Every element of \p out is written exactly once (no blanket zero-fill: this is the hot path).
  Target t;
  if (!prepare(m, tip, seed, tol, t)) {
    for (auto& b : out) b = Branch{};
    return 0;
  }
  Atan2Batch b;
  for (int sh = 0; sh < 2; ++sh) shoulderArgs(t, sh, tol, b);
  for (int i = 0; i < 20; i += 2) fastAtan2x2(b.ys + i, b.xs + i, b.angle + i);
  return assemble(t, b, out);
}

namespace {
class OpwKernel final : public detail::Kernel {
 public:
  const char* name() const noexcept override { return "opw"; }
  std::string rebuild(const OpwModel& m) override {
    model_ = KernelModel(m);
    return {};
  }
  int solve(const Eigen::Isometry3d& tip, const double* seed, Branches& out,
            const Tolerances& tol) const noexcept override {
    return opwSolve(model_, tip, seed, out, tol);
  }
  void solveBatch(SimdLevel level, const KDL::Frame* tips, std::size_t n, const double* seeds, std::size_t seed_stride,
                  Branches* out, int* counts, const Tolerances& tol) const noexcept override {
    detail::opwSolveBatch(level, model_, tips, n, seeds, seed_stride, out, counts, tol);
  }
  const KernelModel* fusedModel() const noexcept override { return &model_; }
  detail::Kernel* copyInto(void* storage) const override { return detail::emplace<OpwKernel>(storage, *this); }

 private:
  KernelModel model_;
};
}  // namespace

detail::Kernel* detail::constructOpwKernel(void* storage) {
  return detail::emplace<OpwKernel>(storage);
}

}  // namespace kuka_kdl::ik
