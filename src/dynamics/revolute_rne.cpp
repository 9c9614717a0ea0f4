// KDL's recursive Newton–Euler algorithm (ChainIdSolver_RNE) for revolute chains on plain arrays
// (revolute_rne.hpp). Each body's frame is its joint's frame after the joint rotation: the origin on the
// axis, so the joint's unit twist there is (0, axis) and constant in the body; the fixed segments after a
// joint are part of its body. Velocities and accelerations are KDL's spatial twists (the linear part is
// that of the point at the body origin), forces KDL's wrenches at the body origin.
#include <kuka_kdl/dynamics/revolute_rne.hpp>

#include <kdl/rigidbodyinertia.hpp>

#include <cmath>

namespace kuka_kdl::dynamics {

namespace {

// True when KDL's pose and twist of \p joint are a rotation by q about its axis through \p origin (a
// revolute joint with scale 1 and offset 0, the only kind the URDF loader builds).
bool plainRotation(KDL::Joint joint, const KDL::Vector& axis, const KDL::Vector& origin) {
  constexpr double kTol = 1e-12;  // (a copy: KDL's pose() caches the rotation in the joint)
  for (double q : {0.0, 0.7, -2.1, 3.0}) {
    const KDL::Frame p = joint.pose(q);
    const KDL::Frame r(KDL::Rotation::Rot2(axis, q), origin);
    if (!KDL::Equal(p, r, kTol)) return false;
  }
  const KDL::Twist t = joint.twist(1.0);
  return KDL::Equal(t, KDL::Twist(KDL::Vector::Zero(), axis), kTol);
}

// a × b into out.
inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// The rotation R(θ) about the unit axis a (Rodrigues), then M·R: the parent -> body rotation (row major).
inline void bodyRotation(const double* m, const double* a, double s, double c, double* out) {
  const double v = 1 - c;
  const double r[9] = {a[0] * a[0] * v + c,        a[0] * a[1] * v - a[2] * s, a[0] * a[2] * v + a[1] * s,
                       a[1] * a[0] * v + a[2] * s, a[1] * a[1] * v + c,        a[1] * a[2] * v - a[0] * s,
                       a[2] * a[0] * v - a[1] * s, a[2] * a[1] * v + a[0] * s, a[2] * a[2] * v + c};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = m[3 * i] * r[k] + m[3 * i + 1] * r[3 + k] + m[3 * i + 2] * r[6 + k];
}

// Rᵀ·x (R row major).
inline void transposeTimes(const double* r, const double* x, double* out) {
  for (int k = 0; k < 3; ++k) out[k] = r[k] * x[0] + r[3 + k] * x[1] + r[6 + k] * x[2];
}

// R·x.
inline void times(const double* r, const double* x, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * x[0] + r[3 * i + 1] * x[1] + r[3 * i + 2] * x[2];
}

// The symmetric inertia (xx yy zz xy xz yz) times x.
inline void inertiaTimes(const double* in, const double* x, double* out) {
  out[0] = in[0] * x[0] + in[3] * x[1] + in[4] * x[2];
  out[1] = in[3] * x[0] + in[1] * x[1] + in[5] * x[2];
  out[2] = in[4] * x[0] + in[5] * x[1] + in[2] * x[2];
}

// One body's motion: angular and linear velocity, angular and linear acceleration (KDL's spatial twists).
struct Motion {
  double w[3], v[3], dw[3], dv[3];
};

}  // namespace

RevoluteRne::RevoluteRne(const KDL::Chain& chain, const KDL::Vector& gravity) {
  for (int i = 0; i < 3; ++i) gravity_[i] = gravity(i);
  KDL::Frame to_here = KDL::Frame::Identity();  // the last body's frame (or the base) -> the current segment's root
  KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();  // the last body's, in its frame
  const auto close = [&] {                                        // stores the last body's inertia
    if (bodies_.empty()) return;
    Body& b = bodies_.back();
    b.mass = inertia.getMass();
    const KDL::Vector h = inertia.getCOG() * inertia.getMass();
    const KDL::RotationalInertia rotational = inertia.getRotationalInertia();  // by value: keep it alive
    const double* d = rotational.data;
    for (int i = 0; i < 3; ++i) b.h[i] = h(i);
    const double in[6] = {d[0], d[4], d[8], d[1], d[2], d[5]};
    for (int i = 0; i < 6; ++i) b.inertia[i] = in[i];
  };
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment seg = chain.getSegment(s);  // a copy: KDL's Joint::pose caches in the joint
    const KDL::Joint& joint = seg.getJoint();
    if (joint.getType() == KDL::Joint::None) {
      to_here = to_here * seg.getFrameToTip();
      if (!bodies_.empty()) inertia = inertia + to_here * seg.getInertia();
      continue;
    }
    const KDL::Joint::JointType type = joint.getType();
    if (type != KDL::Joint::RotAxis && type != KDL::Joint::RotX && type != KDL::Joint::RotY && type != KDL::Joint::RotZ)
      return;
    const KDL::Vector axis = joint.JointAxis();
    const KDL::Vector origin = type == KDL::Joint::RotAxis ? joint.JointOrigin() : KDL::Vector::Zero();
    if (!plainRotation(joint, axis, origin) || bodies_.size() == kMaxJoints) return;
    close();
    const KDL::Frame to_body = to_here * KDL::Frame(origin);  // parent body -> this body before the rotation
    Body b{};
    for (int i = 0; i < 3; ++i) {
      b.axis[i] = axis(i);
      b.pos[i] = to_body.p(i);
      for (int k = 0; k < 3; ++k) b.rot[3 * i + k] = to_body.M(i, k);
    }
    b.rotor = joint.getInertia();
    bodies_.push_back(b);
    to_here = KDL::Frame(-origin) * seg.getFrameToTip();  // this body -> the segment's tip
    inertia = to_here * seg.getInertia();
  }
  close();
  ok_ = true;
}

void RevoluteRne::torques(const double* q, const double* qd, const double* qdd, double* tau) const noexcept {
  const std::size_t n = bodies_.size();
  if (!ok_) return;
  double rot[kMaxJoints][9];
  double force[kMaxJoints][3], torque[kMaxJoints][3];
  // Root to tip: each body's motion from its parent's; the base accelerates against gravity.
  Motion parent{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {-gravity_[0], -gravity_[1], -gravity_[2]}};
  for (std::size_t k = 0; k < n; ++k) {
    const Body& b = bodies_[k];
    bodyRotation(b.rot, b.axis, std::sin(q[k]), std::cos(q[k]), rot[k]);
    Motion c;
    double t[3], u[3], wj[3], x[3];
    for (int i = 0; i < 3; ++i) wj[i] = b.axis[i] * qd[k];
    transposeTimes(rot[k], parent.w, c.w);
    for (int i = 0; i < 3; ++i) c.w[i] += wj[i];
    cross(parent.w, b.pos, t);
    for (int i = 0; i < 3; ++i) u[i] = parent.v[i] + t[i];
    transposeTimes(rot[k], u, c.v);
    transposeTimes(rot[k], parent.dw, c.dw);
    cross(c.w, wj, x);
    for (int i = 0; i < 3; ++i) c.dw[i] += b.axis[i] * qdd[k] + x[i];
    cross(parent.dw, b.pos, t);
    for (int i = 0; i < 3; ++i) u[i] = parent.dv[i] + t[i];
    transposeTimes(rot[k], u, c.dv);
    cross(c.v, wj, x);
    for (int i = 0; i < 3; ++i) c.dv[i] += x[i];
    // The body's wrench: I·a + v ×* (I·v), I = (m, h, I about the origin).
    double hw[3], hv[3], p[3], l[3], ia[3], ha[3], hdw[3], wp[3], wl[3], vp[3];
    cross(b.h, c.w, hw);
    cross(b.h, c.v, hv);
    inertiaTimes(b.inertia, c.w, l);
    for (int i = 0; i < 3; ++i) {
      p[i] = b.mass * c.v[i] - hw[i];
      l[i] += hv[i];
    }
    inertiaTimes(b.inertia, c.dw, ia);
    cross(b.h, c.dv, ha);
    cross(b.h, c.dw, hdw);
    cross(c.w, p, wp);
    cross(c.w, l, wl);
    cross(c.v, p, vp);
    for (int i = 0; i < 3; ++i) {
      force[k][i] = b.mass * c.dv[i] - hdw[i] + wp[i];
      torque[k][i] = ia[i] + ha[i] + wl[i] + vp[i];
    }
    parent = c;
  }
  // Tip to root: each joint's torque, and the body's wrench carried to its parent.
  for (std::size_t k = n; k-- > 0;) {
    const Body& b = bodies_[k];
    tau[k] = b.axis[0] * torque[k][0] + b.axis[1] * torque[k][1] + b.axis[2] * torque[k][2] + b.rotor * qdd[k];
    if (k == 0) break;
    double f[3], t[3], pf[3];
    times(rot[k], force[k], f);
    times(rot[k], torque[k], t);
    cross(b.pos, f, pf);
    for (int i = 0; i < 3; ++i) {
      force[k - 1][i] += f[i];
      torque[k - 1][i] += t[i] + pf[i];
    }
  }
}

}  // namespace kuka_kdl::dynamics
