/// \file
/// \brief The trajectory study's result as text, JSON and CSV (kuka_kdl::task), beside the study.
///        `kuka-kdl trajectory` prints and writes these (summary.txt, summary.json, trajectory.csv).
#pragma once

#include <kuka_kdl/task/assumptions.hpp>
#include <kuka_kdl/task/report_header.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>

#include <string>

namespace kuka_kdl::task {

/// \brief The values the study's report takes as assumed: the effort limits of the shipped models
///        (effortLimitsAssumption of \p header.robot) and the payload when it is StudyOptions' default
///        (16 kg at (0, 0, 0.1) m in the tip frame, mass and centre of mass both equal to the default's,
///        given or not); the study checks no acceleration limits, so none are assumed.
Assumptions trajectoryAssumptions(const ReportHeader& header, const StudyOptions& options);

/// \brief The summary of a study that succeeded (\p result.result ok, 6 joints): per joint the largest
///        torque and speed against its limit, the largest torque and joint 2's speed against the
///        chapter's (about 1250 N·m, 12.7 rpm), RNE vs Lagrange–Euler, manipulability and the control's end
///        error. Lines end in "\n".
std::string trajectorySummaryText(const ReportHeader& header, const StudyOptions& options, const StudyResult& result);

/// \brief The same as JSON (indent 2, invalid UTF-8 replaced, a final "\n"): the header's model, robot,
///        base, tip, then from, to, speed, payload_kg, samples, max_abs_tau, max_abs_qd, velocity_limit,
///        effort_limit (null where none), joints_over_speed_limit, max_rel_diff_rne_lagrange,
///        min_manipulability, final_control_error_m, chapter, ours, assumed (an object of
///        trajectoryAssumptions' entries, key -> one-line explanation; {} when nothing is assumed), and
///        csv = \p csv_path.
std::string trajectoryJson(const ReportHeader& header, const StudyOptions& options, const StudyResult& result,
                           const std::string& csv_path);

/// \brief Every sample as CSV: t, x, y, z, then q_, qd_, qdd_, tau_, tau_le_ of each joint, manipulability
///        and control_error ("%.10g").
std::string trajectoryCsv(const StudyResult& result);

}  // namespace kuka_kdl::task
