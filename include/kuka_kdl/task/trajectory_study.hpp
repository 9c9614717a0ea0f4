/// \file
/// \brief The KR 6 chapter's trajectory study (§4.3) and kinematic control (§3.1, Eq. 19–21), for any
///        OPW-class chain: a straight ("oblique") Cartesian path at constant tool speed and fixed
///        orientation; joint positions by closed-form IK (one branch, seeded by the previous sample),
///        velocities by the Jacobian inverse, accelerations by central differences, torques by KDL's
///        RNE with a payload, checked against the Lagrange–Euler model; and a simulated resolved-rate
///        tracking u = ẋ_d + K·(x_d − x) along the same path. An application of the IK solver and the
///        dynamics, hence in task/ (it was dynamics/trajectory_study.hpp before 0.3).
#pragma once

#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace kuka_kdl::task {

struct StudyOptions {
  /// Path start and end, tip position in the base frame (m). The default oblique line takes the tip 0.17 m
  /// and the wrist centre 0.09–0.12 m from the A1 axis, close to the shoulder singularity: A1 turns at up
  /// to 79 % (KR 6) and 96 % (KR 16 KS) of its speed limit there.
  KDL::Vector from{1.1, -0.4, 1.5};
  KDL::Vector to{-0.2, 0.3, 1.7};
  KDL::Rotation orientation = KDL::Rotation::Identity();  ///< tip orientation, fixed along the path
  double speed = 0.25;                                    ///< tool speed along the path (m/s)
  double dt = 0.002;                                      ///< sample period (s)
  double payload = 16;                                    ///< kg at the tip frame (the chapter's 16 kg)
  KDL::Vector payload_cog{0, 0, 0.1};                     ///< in the tip frame (m)
  double gain = 20;                                       ///< K of the resolved-rate control (1/s)
  double initial_error = 0.005;                           ///< the control run starts this far (m) off the path, along x
  /// The most samples the study may take (its length / speed / dt, checked before any work): more is
  /// refused (invalid_input, where "options.max_samples") with the estimate (samples, memory, time) and
  /// how to raise this cap. The default, 800,000, is about 1.8 GB and half a minute with the CLI's files
  /// (~2.3 KB and ~42 µs a sample); the default path has 2,980 samples.
  std::size_t max_samples = 800000;
  /// Called on the calling thread with the samples done and their total, at least every ~50 ms of work;
  /// may be empty. An exception from it stops the study: runTrajectoryStudy rethrows it.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct StudySample {
  double t = 0;
  KDL::Frame desired;
  KDL::JntArray q, qd, qdd, tau, tau_le;
  double manipulability = 0;  ///< √det(J·Jᵀ): small near singularities
  double control_error = 0;   ///< position error of the simulated closed loop (m)
};

/// \brief The study's outcome and samples. \c result.outcome: ok; invalid_input (the chain: not 6 joints or
///        not OPW-class, where "chain"; an option, where "options.<field>"); no_solution (a sample out of
///        reach, the branch lost, or a torque that is not finite; where "sample <k>"). Joints over their
///        speed limit do not fail the study (see max_abs_qd, velocity_limit).
struct StudyResult {
  core::Result result;  ///< outcome, message (empty when ok) and where
  std::vector<StudySample> samples;
  std::vector<std::string> joint_names;
  std::vector<double> max_abs_tau;     ///< per joint (N·m)
  std::vector<double> max_abs_qd;      ///< per joint (rad/s)
  std::vector<double> velocity_limit;  ///< per joint (rad/s)
  std::vector<double> effort_limit;    ///< per joint (N·m; +inf where the URDF gives none), not checked
  double max_rel_diff_le = 0;          ///< RNE vs Lagrange–Euler over the path
  double min_manipulability = 0;
  double final_control_error = 0;
};

/// \brief The options alone: distinct finite end points, finite speed > 0 and dt > 0 (where
///        "options.path"), a finite payload mass >= 0 and centre of mass, a finite gain and initial error
///        (where "options.payload"), at least 3 samples (where "options.dt") and at most max_samples (where
///        "options.max_samples", the message with the estimate). ok or invalid_input.
core::Result validateStudyOptions(const StudyOptions& options);

/// \brief Runs the study on \p chain (6 joints, OPW-class). Never throws for a bad path: \c result says
///        why (unreachable sample, branch lost, not OPW-class, a non-finite option or a torque that is
///        not finite, with the joint named).
StudyResult runTrajectoryStudy(const KinematicChain& chain, const StudyOptions& options = {});

}  // namespace kuka_kdl::task
