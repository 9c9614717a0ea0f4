#include <kuka_kdl/dynamics/lagrange_euler.hpp>

#include <kuka_kdl/core/conversions.hpp>

#include <Eigen/Geometry>

#include <algorithm>

namespace kuka_kdl::dynamics {

namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

// Tr(A·J·Bᵀ) = Σ (A·J) ∘ B.
double traceAJBt(const Eigen::Matrix4d& a, const Eigen::Matrix4d& j, const Eigen::Matrix4d& b) {
  return (a * j).cwiseProduct(b).sum();
}

}  // namespace

LagrangeEuler::LagrangeEuler(const KDL::Chain& chain, const KDL::Vector& gravity) : chain_(chain) {
  g_ << gravity.x(), gravity.y(), gravity.z(), 0;
  n_ = chain_.getNrOfJoints();
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    if (chain_.getSegment(s).getJoint().getType() != KDL::Joint::None) links_.emplace_back();
    if (!links_.empty()) links_.back().segments.push_back(s);
  }
  rebuildPseudoInertias();
}

void LagrangeEuler::setPayload(const KDL::RigidBodyInertia& in_tip_frame) {
  payload_ = in_tip_frame;
  rebuildPseudoInertias();
}

void LagrangeEuler::rebuildPseudoInertias() {
  // A pseudo-inertia moves between frames as J' = T·J·Tᵀ (it is ∫ r̄ r̄ᵀ dm).
  for (Link& l : links_) {
    l.pseudo.setZero();
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();  // link frame -> current segment's frame
    for (std::size_t k = 0; k < l.segments.size(); ++k) {
      const KDL::Segment& seg = chain_.getSegment(l.segments[k]);
      if (k > 0) t = t * core::toMatrix4(seg.pose(0.0));  // fixed segment: its pose does not depend on q
      l.pseudo += t * model::pseudoInertia(seg.getInertia()) * t.transpose();
    }
    if (&l == &links_.back() && payload_.getMass() != 0) l.pseudo += t * model::pseudoInertia(payload_) * t.transpose();
  }
}

void LagrangeEuler::kinematics(const KDL::JntArray& q, State& st) const {
  st.a.assign(n_, Eigen::Matrix4d::Identity());
  st.s.assign(n_, Eigen::Matrix4d::Zero());
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  unsigned j = 0;
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain_.getSegment(s);
    const KDL::Joint& joint = seg.getJoint();
    if (joint.getType() != KDL::Joint::None) {
      // The joint's axis and origin in base coordinates, from the frame before the segment.
      const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
      const Eigen::Vector3d p = t.topRightCorner<3, 1>();
      const KDL::Vector ax = joint.JointAxis(), org = joint.JointOrigin();
      const Eigen::Vector3d axis = r * core::toEigen(ax);
      const Eigen::Vector3d origin = p + r * core::toEigen(org);
      Eigen::Matrix4d& sk = st.s[j];
      const bool rotational = joint.getType() == KDL::Joint::RotAxis || joint.getType() == KDL::Joint::RotX ||
                              joint.getType() == KDL::Joint::RotY || joint.getType() == KDL::Joint::RotZ;
      if (rotational) {  // S = [[ω̂, −ω̂·p], [0, 0]]
        sk.topLeftCorner<3, 3>() = hat(axis);
        sk.topRightCorner<3, 1>() = -hat(axis) * origin;
      } else {  // S = [[0, v], [0, 0]]
        sk.topRightCorner<3, 1>() = axis;
      }
      t = t * core::toMatrix4(seg.pose(q(j)));
      st.a[j] = t;
      ++j;
    } else {
      t = t * core::toMatrix4(seg.pose(0.0));
    }
  }
  st.tip = t;
}

// ---- the terms from one evaluation of the kinematics ----------------------------------------------

void LagrangeEuler::tipJacobian(const State& st, Eigen::MatrixXd& jac) const {
  const Eigen::Vector3d p = st.tip.topRightCorner<3, 1>();
  jac.setZero(6, n_);
  for (unsigned k = 0; k < n_; ++k) {
    // S = [[ω̂, v0], [0, 0]]: the tip point moves with v = ω × p + v0.
    const Eigen::Matrix3d& w = st.s[k].topLeftCorner<3, 3>();
    const Eigen::Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
    jac.block<3, 1>(0, k) = omega.cross(p) + st.s[k].topRightCorner<3, 1>();
    jac.block<3, 1>(3, k) = omega;
  }
}

void LagrangeEuler::massMatrix(const State& st, Eigen::MatrixXd& d) const {
  d.setZero(n_, n_);
  for (unsigned j = 0; j < n_; ++j) {
    for (unsigned i = 0; i <= j; ++i) {
      const Eigen::Matrix4d uji = st.s[i] * st.a[j];
      for (unsigned k = 0; k <= j; ++k) d(i, k) += traceAJBt(st.s[k] * st.a[j], links_[j].pseudo, uji);
    }
  }
}

void LagrangeEuler::coriolisTensor(const State& st, std::vector<Eigen::MatrixXd>& h) const {
  h.assign(n_, Eigen::MatrixXd::Zero(n_, n_));
  for (unsigned j = 0; j < n_; ++j)
    for (unsigned i = 0; i <= j; ++i) {
      const Eigen::Matrix4d uji = st.s[i] * st.a[j];
      for (unsigned k = 0; k <= j; ++k)
        for (unsigned m = 0; m <= j; ++m) {
          const Eigen::Matrix4d ujkm = st.s[std::min(k, m)] * st.s[std::max(k, m)] * st.a[j];
          h[i](k, m) += traceAJBt(ujkm, links_[j].pseudo, uji);
        }
    }
}

void LagrangeEuler::coriolisCentrifugal(const State& st, const KDL::JntArray& qd, Eigen::VectorXd& h) const {
  std::vector<Eigen::MatrixXd> tensor;
  coriolisTensor(st, tensor);
  h.resize(n_);
  for (unsigned i = 0; i < n_; ++i) h(i) = qd.data.dot(tensor[i] * qd.data);
}

void LagrangeEuler::gravity(const State& st, Eigen::VectorXd& c) const {
  c.setZero(n_);
  for (unsigned j = 0; j < n_; ++j) {
    // m_j·r̄_j = J_j·e4
    const Eigen::Vector4d mr = links_[j].pseudo.col(3);
    for (unsigned i = 0; i <= j; ++i) c(i) -= g_.dot(st.s[i] * st.a[j] * mr);
  }
}

void LagrangeEuler::inverseDynamics(const State& st, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                                    Eigen::VectorXd& tau) const {
  Eigen::MatrixXd d;
  Eigen::VectorXd h, c;
  massMatrix(st, d);
  coriolisCentrifugal(st, qd, h);
  gravity(st, c);
  tau = d * qdd.data + h + c;
}

// ---- the public calls: check sizes, evaluate the kinematics once ------------------------------------

int LagrangeEuler::tipJacobian(const KDL::JntArray& q, Eigen::MatrixXd& jac) const {
  if (q.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  tipJacobian(st, jac);
  return 0;
}

int LagrangeEuler::massMatrix(const KDL::JntArray& q, Eigen::MatrixXd& d) const {
  if (q.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  massMatrix(st, d);
  return 0;
}

int LagrangeEuler::coriolisTensor(const KDL::JntArray& q, std::vector<Eigen::MatrixXd>& h) const {
  if (q.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  coriolisTensor(st, h);
  return 0;
}

int LagrangeEuler::coriolisCentrifugal(const KDL::JntArray& q, const KDL::JntArray& qd, Eigen::VectorXd& h) const {
  if (q.rows() != n_ || qd.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  coriolisCentrifugal(st, qd, h);
  return 0;
}

int LagrangeEuler::gravity(const KDL::JntArray& q, Eigen::VectorXd& c) const {
  if (q.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  gravity(st, c);
  return 0;
}

int LagrangeEuler::inverseDynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                                   Eigen::VectorXd& tau) const {
  if (q.rows() != n_ || qd.rows() != n_ || qdd.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  inverseDynamics(st, qd, qdd, tau);
  return 0;
}

int LagrangeEuler::inverseDynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                                   const KDL::Wrench& tip_wrench, Eigen::VectorXd& tau) const {
  if (q.rows() != n_ || qd.rows() != n_ || qdd.rows() != n_) return -1;
  State st;
  kinematics(q, st);
  inverseDynamics(st, qd, qdd, tau);
  Eigen::MatrixXd jac;
  tipJacobian(st, jac);
  const Eigen::Matrix3d r = st.tip.topLeftCorner<3, 3>();
  Eigen::Matrix<double, 6, 1> f;
  f << r * core::toEigen(tip_wrench.force), r * core::toEigen(tip_wrench.torque);
  tau -= jac.transpose() * f;
  return 0;
}

double LagrangeEuler::potentialEnergy(const KDL::JntArray& q) const {
  State st;
  kinematics(q, st);
  double p = 0;
  for (unsigned j = 0; j < n_; ++j) p -= g_.dot(st.a[j] * links_[j].pseudo.col(3));
  return p;
}

}  // namespace kuka_kdl::dynamics
