#include <kuka_kdl/ik/opw_model.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace kuka_kdl::ik {

using core::toEigen;

namespace {

Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

bool rotational(KDL::Joint::JointType t) {
  return t == KDL::Joint::RotAxis || t == KDL::Joint::RotX || t == KDL::Joint::RotY || t == KDL::Joint::RotZ;
}

std::string fmt(double v) {
  return core::general(v, 3);
}

// Exactly the identity (−0 counts as 0): the product with it can be skipped. All 16 elements, in pairs
// (a bottom row that is not 0, 0, 0, 1 only costs the product).
bool isIdentity(const Eigen::Isometry3d& t) noexcept {
  using V2d = double __attribute__((vector_size(16)));
  using V2m = long long __attribute__((vector_size(16)));
  const double* a = t.matrix().data();  // column-major: the diagonal is a[0], a[5], a[10], a[15]
  const auto pair = [a](int k) {
    V2d v;
    std::memcpy(&v, a + k, sizeof v);
    return v;
  };
  const V2d one_zero = {1.0, 0.0}, zero = {0.0, 0.0}, zero_one = {0.0, 1.0};
  const V2m same = ((pair(0) == one_zero) & (pair(2) == zero)) & ((pair(4) == zero_one) & (pair(6) == zero)) &
                   ((pair(8) == zero) & (pair(10) == one_zero)) & ((pair(12) == zero) & (pair(14) == zero_one));
  return (same[0] & same[1]) != 0;
}

// Distance between two lines and the midpoint of their closest points.
double lineDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& d1, const Eigen::Vector3d& p2,
                    const Eigen::Vector3d& d2, Eigen::Vector3d* mid) {
  const Eigen::Vector3d w = p1 - p2;
  const double b = d1.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double den = 1 - b * b;
  double s = 0, t = e;
  if (den > 1e-15) {
    s = (b * e - d) / den;
    t = (e - b * d) / den;
  }
  const Eigen::Vector3d c1 = p1 + s * d1, c2 = p2 + t * d2;
  if (mid) *mid = 0.5 * (c1 + c2);
  return (c1 - c2).norm();
}

OpwExtraction fail(const std::string& property, const std::string& message) {
  OpwExtraction e;
  e.property = property;
  e.message = message;
  return e;
}

}  // namespace

double OpwModel::forearmLength() const noexcept {
  return std::hypot(g.c3, g.a2);
}

double OpwModel::forearmAngle() const noexcept {
  return std::atan2(g.a2, g.c3);
}

double OpwModel::q3Stretched() const noexcept {
  return std::remainder(sign[2] * (-forearmAngle() - offset[2]), core::kTwoPi);
}

Eigen::Isometry3d opwForward(const OpwModel& m, const double* q) noexcept {
  double c[6], s[6];
  for (int i = 0; i < 6; ++i) {
    const double t = m.sign[i] * q[i] + m.offset[i];
    c[i] = std::cos(t);
    s[i] = std::sin(t);
  }
  const OpwGeometry& g = m.g;
  // θ2 + θ3 by the angle-sum rule; the forearm Ry(θ2+θ3)·(c3, 0, −a2).
  const double c23 = c[1] * c[2] - s[1] * s[2], s23 = s[1] * c[2] + c[1] * s[2];
  const double rx = g.a1 + g.c2 * c[1] + (g.c3 * c23 - g.a2 * s23);
  const double rz = g.c1 - g.c2 * s[1] - (g.c3 * s23 + g.a2 * c23);
  // R = Rz(θ1)·Ry(θ23)·Rx(θ4)·Ry(θ5)·Rx(θ6), written out.
  Eigen::Matrix3d wrist;                                                                 // Rx(θ4)·Ry(θ5)·Rx(θ6)
  wrist << c[4], s[4] * s[5], s[4] * c[5],                                               //
      s[3] * s[4], c[3] * c[5] - s[3] * c[4] * s[5], -c[3] * s[5] - s[3] * c[4] * c[5],  //
      -c[3] * s[4], s[3] * c[5] + c[3] * c[4] * s[5], -s[3] * s[5] + c[3] * c[4] * c[5];
  // R = Rz(θ1)·(Ry(θ23)·wrist), row by row (Rz and Ry each mix two rows).
  Eigen::Isometry3d f;
  for (int j = 0; j < 3; ++j) {
    const double m0 = c23 * wrist(0, j) + s23 * wrist(2, j), m1 = wrist(1, j);
    f.linear()(0, j) = c[0] * m0 - s[0] * m1;
    f.linear()(1, j) = s[0] * m0 + c[0] * m1;
    f.linear()(2, j) = c23 * wrist(2, j) - s23 * wrist(0, j);
  }
  f.translation() = Eigen::Vector3d(c[0] * rx - s[0] * g.b, s[0] * rx + c[0] * g.b, rz) + g.c4 * f.linear().col(0);
  f.makeAffine();
  return isIdentity(m.base) ? f * m.tool : m.base * f * m.tool;
}

namespace {

// The joints at q = 0, in the chain's base frame: axes, points, and the frames they measure.
struct JointsAtZero {
  std::vector<Eigen::Vector3d> p, d;            // a point on each joint axis, its direction
  std::vector<unsigned> joint_segment;          // the segment of each joint
  Eigen::Isometry3d tip0;                       // the chain's tip frame
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // the wrist centre (checkClass)
};

// The canonical base B, measured: origin on axis 1 and its axes in the chain's base frame.
struct CanonicalBase {
  Eigen::Vector3d origin, x0, y0, z0;
  Eigen::Matrix3d rb;
  Eigen::Vector2d inPlane(const Eigen::Vector3d& v) const {  // (x, z) of a point relative to the origin
    return Eigen::Vector2d((v - origin).dot(x0), (v - origin).dot(z0));
  }
};

// Stage 1: six revolute joints, measured at q = 0. \return empty, or the failure.
OpwExtraction measureJoints(const KDL::Chain& chain, JointsAtZero& j0) {
  KDL::Frame t = KDL::Frame::Identity();
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const KDL::Joint& j = seg.getJoint();
    if (j.getType() != KDL::Joint::None) {
      if (!rotational(j.getType())) return fail("six_revolute_joints", "joint '" + j.getName() + "' is not revolute");
      j0.d.push_back(toEigen(t.M * j.JointAxis()).normalized());
      j0.p.push_back(toEigen(t * j.JointOrigin()));
      j0.joint_segment.push_back(s);
    }
    t = t * seg.pose(0.0);
  }
  if (j0.d.size() != 6)
    return fail("six_revolute_joints", "the chain has " + std::to_string(j0.d.size()) + " joints, not 6");
  j0.tip0 = toEigen(t);
  return {};
}

// Stage 2: the class properties, in their fixed order (the first that fails is reported); sets the
// wrist centre.
OpwExtraction checkClass(JointsAtZero& j0, double tol) {
  const std::vector<Eigen::Vector3d>&p = j0.p, &d = j0.d;
  const auto perpendicular = [&](int i, int k) { return std::abs(d[i].dot(d[k])) <= tol; };
  if (!perpendicular(0, 1))
    return fail("axes_1_2_perpendicular", "axes 1 and 2 are not perpendicular (cos = " + fmt(d[0].dot(d[1])) + ")");
  if (d[1].cross(d[2]).norm() > tol)
    return fail("axes_2_3_parallel", "axes 2 and 3 are not parallel (sin = " + fmt(d[1].cross(d[2]).norm()) + ")");
  if (!perpendicular(2, 3))
    return fail("axes_3_4_perpendicular", "axes 3 and 4 are not perpendicular (cos = " + fmt(d[2].dot(d[3])) + ")");
  if (!perpendicular(3, 4))
    return fail("axes_4_5_perpendicular", "axes 4 and 5 are not perpendicular (cos = " + fmt(d[3].dot(d[4])) + ")");
  if (!perpendicular(4, 5))
    return fail("axes_5_6_perpendicular", "axes 5 and 6 are not perpendicular (cos = " + fmt(d[4].dot(d[5])) + ")");
  const double d45 = lineDistance(p[3], d[3], p[4], d[4], &j0.w);
  if (d45 > tol) return fail("spherical_wrist", "axes 4 and 5 do not intersect (" + fmt(d45) + " m apart)");
  const double d6 = (j0.w - p[5]).cross(d[5]).norm();
  if (d6 > tol) return fail("spherical_wrist", "axis 6 misses the wrist centre by " + fmt(d6) + " m");
  return {};
}

// Stage 3: the canonical base: origin on axis 1 below the chain base origin, z along ±axis 1 with A2
// above it, y along ±axis 2, x towards the A2 axis (towards the wrist when a1 = 0).
CanonicalBase canonicalBase(const JointsAtZero& j0, double tol) {
  const std::vector<Eigen::Vector3d>&p = j0.p, &d = j0.d;
  CanonicalBase cb;
  cb.origin = p[0] + (-p[0]).dot(d[0]) * d[0];
  cb.z0 = d[0];
  if ((p[1] - cb.origin).dot(cb.z0) < -tol) cb.z0 = -cb.z0;
  cb.x0 = d[1].cross(cb.z0).normalized();
  const double a1_raw = (p[1] - cb.origin).dot(cb.x0);
  if (a1_raw < -tol || (std::abs(a1_raw) <= tol && (j0.w - cb.origin).dot(cb.x0) < 0)) cb.x0 = -cb.x0;
  cb.y0 = cb.z0.cross(cb.x0);
  cb.rb << cb.x0, cb.y0, cb.z0;
  return cb;
}

// Stage 4: the arm (A1 to the wrist centre): a1, b, c1, c2, c3, a2 and the joints 1–4's signs, the
// offsets of joints 1–3. \return θ2 + θ3 at q = 0 (the forearm's direction).
double deriveArm(const JointsAtZero& j0, const CanonicalBase& cb, double tol, OpwModel& m, Eigen::Vector3d& x_fore) {
  const std::vector<Eigen::Vector3d>&p = j0.p, &d = j0.d;
  OpwGeometry& g = m.g;
  const Eigen::Vector2d a2pt = cb.inPlane(p[1]), a3pt = cb.inPlane(p[2]), wpt = cb.inPlane(j0.w);
  g.a1 = a2pt.x();
  g.c1 = a2pt.y();
  g.b = (j0.w - cb.origin).dot(cb.y0);
  if (std::abs(g.b) <= tol) g.b = 0;  // a measured zero: keep the b = 0 special cases exact
  m.sign[0] = d[0].dot(cb.z0) > 0 ? 1 : -1;
  m.offset[0] = 0;
  // Upper arm: A2 -> A3 in the arm plane; Ry(θ)·x̂ = (cos θ, 0, −sin θ).
  const Eigen::Vector2d upper = a3pt - a2pt;
  g.c2 = upper.norm();
  const double theta2 = std::atan2(-upper.y(), upper.x());
  m.sign[1] = d[1].dot(cb.y0) > 0 ? 1 : -1;
  m.offset[1] = theta2;
  // Forearm: axis 4 from A3 outwards to the wrist centre.
  Eigen::Vector2d f(d[3].dot(cb.x0), d[3].dot(cb.z0));
  f.normalize();
  const Eigen::Vector2d fore = wpt - a3pt;
  if (fore.dot(f) < 0) f = -f;
  const double theta23 = std::atan2(-f.y(), f.x());
  const Eigen::Vector2d n(std::sin(theta23), std::cos(theta23));  // Ry(θ23)·ẑ in (x, z)
  g.c3 = fore.dot(f);
  g.a2 = -fore.dot(n);
  m.sign[2] = d[2].dot(cb.y0) > 0 ? 1 : -1;
  m.offset[2] = theta23 - theta2;
  x_fore = f.x() * cb.x0 + f.y() * cb.z0;
  m.sign[3] = d[3].dot(x_fore) > 0 ? 1 : -1;
  return theta23;
}

// The frame that ends the first fixed segment after joint 6 (the flange), or the tip without one.
Eigen::Vector3d flangePoint(const KDL::Chain& chain, const JointsAtZero& j0) {
  KDL::Frame tf = KDL::Frame::Identity();
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    tf = tf * chain.getSegment(s).pose(0.0);
    if (s == j0.joint_segment[5] + 1) return toEigen(tf.p);
  }
  return j0.tip0.translation();
}

// Stage 5: the wrist: θ4 aligns the canonical A5 direction (Rx(θ4)·ŷ) with axis 5, θ5 the canonical A6
// direction (Ry(θ5)·x̂) with axis 6 pointing away from the wrist centre; c4 to the flange.
void deriveWrist(const KDL::Chain& chain, const JointsAtZero& j0, const CanonicalBase& cb, double theta23,
                 const Eigen::Vector3d& x_fore, double tol, OpwModel& m) {
  const std::vector<Eigen::Vector3d>& d = j0.d;
  const Eigen::Matrix3d r03 = cb.rb * rotY(theta23);
  const Eigen::Vector3d d5l = r03.transpose() * d[4];
  m.offset[3] = std::atan2(d5l.z(), d5l.y());
  m.sign[4] = 1;
  const Eigen::Vector3d flange = flangePoint(chain, j0);
  Eigen::Vector3d d6_out = d[5];
  const double along = (flange - j0.w).dot(d[5]);
  if (along < -tol || (std::abs(along) <= tol && d[5].dot(x_fore) < 0)) d6_out = -d6_out;
  const Eigen::Matrix3d r04 = r03 * rotX(m.offset[3]);
  const Eigen::Vector3d d6l = r04.transpose() * d6_out;
  m.offset[4] = std::atan2(-d6l.z(), d6l.x());
  m.sign[5] = d[5].dot(d6_out) > 0 ? 1 : -1;
  m.offset[5] = 0;
  m.g.c4 = (flange - j0.w).dot(d6_out);
}

// Stage 6: measured zeros are zeros, as b in deriveArm (a2 = −1.9e-17 m or c4 = 5e-48 m are rounding
// residues); then base and tool (the chain's tip = base · F(θ(0)) · tool), computed with the snapped values.
void snapAndFrame(const JointsAtZero& j0, const CanonicalBase& cb, double tol, OpwModel& m) {
  OpwGeometry& g = m.g;
  for (double* v : {&g.a1, &g.a2, &g.c1, &g.c2, &g.c3, &g.c4})
    if (std::abs(*v) <= tol) *v = 0;
  for (double& o : m.offset)
    if (std::abs(o) <= tol) o = 0;
  m.base = Eigen::Isometry3d::Identity();
  m.base.linear() = cb.rb;
  m.base.translation() = cb.origin;
  m.tool = Eigen::Isometry3d::Identity();
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  m.tool = opwForward(m, zero).inverse() * j0.tip0;
}

// Stage 7, the last word: max |canonical FK − KDL FK| over seeded random configurations.
double fkResidual(const KDL::Chain& chain, const OpwModel& m) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(-core::kPi, core::kPi);
  double residual = 0;
  for (int k = 0; k < 64; ++k) {
    KDL::JntArray q(6);
    double qv[6];
    for (unsigned i = 0; i < 6; ++i) q(i) = qv[i] = dist(rng);
    KDL::Frame kf;
    fk.JntToCart(q, kf);
    const Eigen::Isometry3d a = toEigen(kf), b = opwForward(m, qv);
    residual = std::max(
        {residual, (a.translation() - b.translation()).norm(), (a.linear() - b.linear()).cwiseAbs().maxCoeff()});
  }
  return residual;
}

// The arm lengths the closed form divides by (opw_kernel.cpp: 1 / (2·c2·√(c3² + a2²))): with A3 on the
// A2 axis (c2 = 0) or the wrist centre on the A3 axis (c3 = a2 = 0) the wrist centre does not fix A2
// and A3 (a joint is free on every pose), which the closed form cannot serve.
OpwExtraction checkArmLengths(const OpwModel& m) {
  if (!(m.g.c2 > 0))
    return fail("upper_arm_length",
                "the upper arm has zero length (c2 = 0: axis 3 on axis 2), so the wrist "
                "centre does not fix A2 and A3 apart");
  if (!(m.forearmLength() > 0))
    return fail("forearm_length",
                "the forearm has zero length (c3 = a2 = 0: the wrist centre on axis 3), so "
                "the wrist centre does not fix A3");
  return {};
}

}  // namespace

OpwExtraction extractOpwModel(const KDL::Chain& shared_chain, double tol) {
  // Work on a private copy: KDL::Joint::pose() writes a cache inside the joint, so evaluating the
  // caller's chain would race with other threads reading it (e.g. building solvers in parallel).
  const KDL::Chain chain(shared_chain);
  JointsAtZero j0;
  if (OpwExtraction e = measureJoints(chain, j0); !e.property.empty()) return e;
  if (OpwExtraction e = checkClass(j0, tol); !e.property.empty()) return e;
  const CanonicalBase cb = canonicalBase(j0, tol);
  OpwModel m;
  Eigen::Vector3d x_fore;
  const double theta23 = deriveArm(j0, cb, tol, m, x_fore);
  deriveWrist(chain, j0, cb, theta23, x_fore, tol, m);
  snapAndFrame(j0, cb, tol, m);
  if (OpwExtraction e = checkArmLengths(m); !e.property.empty()) return e;
  OpwExtraction e;
  e.fk_residual = fkResidual(chain, m);
  e.model = m;
  if (!(e.fk_residual <= std::max(1e-9, 10 * tol))) {
    e.property = "fk_residual";
    e.message = "the OPW model does not reproduce the chain's forward kinematics (residual " + fmt(e.fk_residual) + ")";
    return e;
  }
  e.ok = true;
  return e;
}

}  // namespace kuka_kdl::ik
