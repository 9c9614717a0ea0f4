/// \file
/// \brief What a job's report took as given without its being measured or set by the user, one rule each:
///        the effort limits of the shipped models, acceleration limits derived from a ramp time, a default
///        payload. The weld job and the trajectory study write them as the JSON object "assumed" (a key only
///        for a value that is assumed) and their plots mark those values as assumed.
#pragma once

#include <kdl/frames.hpp>

#include <string>
#include <utility>
#include <vector>

namespace kuka_kdl::task {

/// \brief The assumed values of one report, each a one-line explanation; empty when that value is not
///        assumed.
struct Assumptions {
  std::string effort_limits;        ///< JSON key "effort_limits"
  std::string acceleration_limits;  ///< JSON key "acceleration_limits"
  std::string payload;              ///< JSON key "payload"

  /// The non-empty ones as (JSON key, explanation), in the order above.
  std::vector<std::pair<std::string, std::string>> entries() const;
};

/// \brief Whether the effort limits of the robot named \p robot_name (URDF <robot name>) are assumed: the
///        shipped models kr16ks and kr6, whose limits urdf/README.md documents as ASSUMED (KUKA publishes no
///        axis torques). Any other robot's limits are its URDF author's.
bool effortLimitsAssumed(const std::string& robot_name);

/// \brief The explanation of the effort limits of \p robot_name, or "" when they are not assumed
///        (effortLimitsAssumed).
std::string effortLimitsAssumption(const std::string& robot_name);

/// \brief The explanation of acceleration limits derived as speed limit / \p ramp_time_s (seconds): the
///        URDF has no acceleration limits, so every such limit is assumed.
std::string accelerationLimitsAssumption(double ramp_time_s);

/// \brief The explanation of a default payload: \p mass_kg at \p cog (m) in the frame \p frame, with what it
///        stands for (\p what, e.g. "the torch, its neck and cable share"); "" when \p mass_kg is not > 0.
std::string payloadAssumption(double mass_kg, const KDL::Vector& cog, const std::string& frame,
                              const std::string& what);

}  // namespace kuka_kdl::task
