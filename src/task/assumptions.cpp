// The assumed values of the job reports (assumptions.hpp): one rule each, shared by the weld job and the
// trajectory study.
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/task/assumptions.hpp>

namespace kuka_kdl::task {

std::vector<std::pair<std::string, std::string>> Assumptions::entries() const {
  std::vector<std::pair<std::string, std::string>> out;
  if (!effort_limits.empty()) out.emplace_back("effort_limits", effort_limits);
  if (!acceleration_limits.empty()) out.emplace_back("acceleration_limits", acceleration_limits);
  if (!payload.empty()) out.emplace_back("payload", payload);
  return out;
}

bool effortLimitsAssumed(const std::string& robot_name) {
  return robot_name == "kr16ks" || robot_name == "kr6";  // the shipped models (urdf/README.md, "Limits")
}

std::string effortLimitsAssumption(const std::string& robot_name) {
  if (!effortLimitsAssumed(robot_name)) return "";
  return "effort limits of the shipped " + robot_name +
         " model: KUKA publishes no axis torques; twice the larger of the static gravity torque with the rated "
         "payload and the torque to reach full speed in 0.5 s (urdf/README.md)";
}

std::string accelerationLimitsAssumption(double ramp_time_s) {
  return "acceleration limits: speed limit / " + core::general(ramp_time_s) +
         " s ramp time (a URDF has none; the controller's machine data define the real ramps)";
}

std::string payloadAssumption(double mass_kg, const KDL::Vector& cog, const std::string& frame,
                              const std::string& what) {
  if (!(mass_kg > 0)) return "";
  return "payload: the default, " + core::general(mass_kg) + " kg at (" + core::general(cog.x()) + ", " +
         core::general(cog.y()) + ", " + core::general(cog.z()) + ") m in " + frame + " (" + what + ")";
}

}  // namespace kuka_kdl::task
