/// \file
/// \brief The weld job's result as text, JSON and CSV (kuka_kdl::task), beside the job, as
///        validation::Report::toJson is beside the validator. `kuka-kdl weld` prints and writes these
///        (summary.txt, summary.json, weld_path.csv).
#pragma once

#include <kuka_kdl/task/report_header.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief How a weld report names its inputs: the robot (\c header) and the program ("built-in: ..." or
///        its path).
struct WeldReportInputs {
  ReportHeader header;
  std::string program_label;
};

/// \brief The human summary: program, robot, cell, every frame beside the paper's, the errata, then the
///        configuration and the joint values of every point, the path's use of every axis, the margins,
///        notes and violations; "NOT SOLVED: <message>" where the job stopped. Lines end in "\n".
std::string weldSummaryText(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                            const WeldResult& result);

/// \brief The result as JSON (indent 2, invalid UTF-8 replaced by U+FFFD, a final "\n"): the header's
///        model, robot, base and tip first, then program, program_name, ok, outcome (core::toString),
///        message (null unless not solved), placement, tool, payload_kg, status, feasible_statuses,
///        points, joints, duration_s, samples, margins, violations, notes.
std::string weldJson(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                     const WeldResult& result);

/// \brief Every path sample as CSV: t, segment, from, to, motion, x, y, z, then q_, qd_, qdd_ and tau_ of
///        each joint of \p joint_names ("%.9g").
std::string weldSamplesCsv(const WeldResult& result, const std::vector<std::string>& joint_names);

/// \brief The job as a joint-space program, for a controller that takes no KRL (any arm): one row per stop —
///        HOME, the points, HOME — with its motion (ptp or lin; HOME's first row "home"), the LIN speed (m/s;
///        empty for PTP), the joint values of \p joint_names (deg, "%.9g") and the points' configuration (Status,
///        Turn; empty for HOME). \throws std::invalid_argument when \p result is not solved.
///        Header: stop,point,motion,speed,<joint names>_deg…,status,turn. Every stop of a solved \p result.
std::string jointProgramCsv(const WeldProgram& program, const WeldCell& cell, const WeldResult& result,
                            const std::vector<std::string>& joint_names);

/// \brief The same program as JSON (indent 2, final "\n"): the header's model, robot, base and tip, then
///        program_name, joint_names, units {"q": "deg", "speed": "m/s"}, ptp_override, tool and placement (KUKA
///        X, Y, Z, A, B, C in mm and deg) and stops: [{stop, point (0 for HOME), motion, speed, q, status, turn}].
std::string jointProgramJson(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                             const WeldResult& result, const std::vector<std::string>& joint_names);

}  // namespace kuka_kdl::task
