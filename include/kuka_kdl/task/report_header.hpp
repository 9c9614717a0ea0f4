/// \file
/// \brief What the serialisers of job results (weld_report.hpp, trajectory_report.hpp) write first: the
///        robot the job ran on, the same four fields as the CLI's JSON header.
#pragma once

#include <string>

namespace kuka_kdl::task {

struct ReportHeader {
  std::string model;  ///< the URDF path (or the built-in model's file)
  std::string robot;  ///< the robot's name (URDF <robot name>)
  std::string base;   ///< the chain's base link
  std::string tip;    ///< the chain's tip link
};

}  // namespace kuka_kdl::task
