/// \file
/// \brief The Lagrange–Euler "trace" dynamics of Fu, Gonzalez & Lee (1987), as the KR 6 chapter uses it
///        (Eq. 11–18), for any KDL chain of revolute and prismatic joints. Independent of KDL's dynamics
///        code: it uses only the chain's geometry and segment inertias.
///
/// With ⁰A_j the pose of link j (the frame after joint j; fixed segments belong to the link before them),
/// S_k the 4×4 twist of joint k in base coordinates (so ∂⁰A_j/∂q_k = S_k·⁰A_j for k ≤ j: Eq. 16's
/// U_jk = ⁰A_{k−1}·Q_k·ᵏ⁻¹A_j), and J_j the 4×4 pseudo-inertia of link j in its frame (Eq. 15):
///   U_jk   = S_k·⁰A_j                      (k ≤ j, else 0)
///   U_jkm  = S_min(k,m)·S_max(k,m)·⁰A_j      (k, m ≤ j, else 0)
///   D_ik   = Σ_{j ≥ max(i,k)} Tr(U_jk·J_j·U_jiᵀ)
///   h_ikm  = Σ_{j ≥ max(i,k,m)} Tr(U_jkm·J_j·U_jiᵀ),   h_i = Σ_k Σ_m h_ikm·q̇_k·q̇_m
///   c_i    = Σ_{j ≥ i} −m_j·gᵀ·U_ji·r̄_j              (g = (gx, gy, gz, 0), r̄_j = (c_j, 1))
///   τ      = D(q)·q̈ + h(q, q̇) + c(q)                  (Eq. 14)
#pragma once

#include <kuka_kdl/model/inertia.hpp>

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>

#include <vector>

namespace kuka_kdl::dynamics {

/// \brief Lagrange–Euler dynamics of a KDL chain. Not real-time: O(n⁴) for h, allocates per call.
class LagrangeEuler {
 public:
  /// \param gravity in the chain's base frame (m/s²), e.g. core::uprightGravity() = (0, 0, −9.81).
  LagrangeEuler(const KDL::Chain& chain, const KDL::Vector& gravity);

  /// \brief A rigid body fixed to the tip frame (e.g. a payload), merged into the last link.
  void setPayload(const KDL::RigidBodyInertia& in_tip_frame);

  unsigned dof() const noexcept { return n_; }

  /// \brief D(q) (n×n), h(q, q̇), c(q) and τ = D·q̈ + h + c. All return 0, or −1 on a size mismatch.
  int massMatrix(const KDL::JntArray& q, Eigen::MatrixXd& d) const;
  int coriolisCentrifugal(const KDL::JntArray& q, const KDL::JntArray& qd, Eigen::VectorXd& h) const;
  int gravity(const KDL::JntArray& q, Eigen::VectorXd& c) const;
  int inverseDynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                      Eigen::VectorXd& tau) const;
  /// \brief τ with an external wrench \p tip_wrench acting on the tip frame (force in N and moment in
  ///        N·m about the tip origin, both in tip-frame coordinates, as KDL's RNE takes f_ext):
  ///        τ = D·q̈ + h + c − Jᵀ·F, with the geometric Jacobian J built from the joint twists.
  int inverseDynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                      const KDL::Wrench& tip_wrench, Eigen::VectorXd& tau) const;
  /// \brief The geometric Jacobian of the tip (reference point: tip origin, base-frame coordinates).
  int tipJacobian(const KDL::JntArray& q, Eigen::MatrixXd& jac) const;
  /// \brief The chapter's H_{i,v} matrices (Eq. 18): h[i](k, m) = h_ikm, so h_i = q̇ᵀ·H_i·q̇.
  int coriolisTensor(const KDL::JntArray& q, std::vector<Eigen::MatrixXd>& h) const;

  /// \brief Pseudo-inertia J_j of link j (in its frame, 4×4) as used.
  const Eigen::Matrix4d& pseudoInertia(unsigned j) const { return links_[j].pseudo; }
  /// \brief The potential energy −Σ m_j·gᵀ·⁰A_j·r̄_j (for checks: c = ∂P/∂q).
  double potentialEnergy(const KDL::JntArray& q) const;

 private:
  struct Link {
    std::vector<unsigned> segments;  // the joint's segment, then the fixed segments after it
    Eigen::Matrix4d pseudo = Eigen::Matrix4d::Zero();
  };
  struct State {
    std::vector<Eigen::Matrix4d> a;                     // ⁰A_j
    std::vector<Eigen::Matrix4d> s;                     // S_k
    Eigen::Matrix4d tip = Eigen::Matrix4d::Identity();  // the chain's tip frame
  };
  void kinematics(const KDL::JntArray& q, State& st) const;
  // The terms from one evaluation of the kinematics (the public calls check sizes and evaluate it once).
  void tipJacobian(const State& st, Eigen::MatrixXd& jac) const;
  void massMatrix(const State& st, Eigen::MatrixXd& d) const;
  void coriolisTensor(const State& st, std::vector<Eigen::MatrixXd>& h) const;
  void coriolisCentrifugal(const State& st, const KDL::JntArray& qd, Eigen::VectorXd& h) const;
  void gravity(const State& st, Eigen::VectorXd& c) const;
  void inverseDynamics(const State& st, const KDL::JntArray& qd, const KDL::JntArray& qdd, Eigen::VectorXd& tau) const;
  void rebuildPseudoInertias();

  KDL::Chain chain_;
  Eigen::Vector4d g_;
  unsigned n_ = 0;
  std::vector<Link> links_;
  KDL::RigidBodyInertia payload_ = KDL::RigidBodyInertia::Zero();
};

/// \brief The pseudo-inertia of a KDL rigid body and its inverse: the inertia algebra's
///        (model/inertia.hpp), named here too because the trace model is written in them.
using model::fromPseudoInertia;
using model::pseudoInertia;

}  // namespace kuka_kdl::dynamics
