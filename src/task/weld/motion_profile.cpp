#include <kuka_kdl/task/motion_profile.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

// With cruise-plus-one-ramp time u = duration − ramp: peak ṡ = 1/u and peak s̈ = 1/(ramp·u).

double TrapezoidProfile::peakVelocity() const noexcept {
  return duration > 0 ? 1 / (duration - ramp) : 0;
}

double TrapezoidProfile::peakAcceleration() const noexcept {
  return duration > 0 ? 1 / (ramp * (duration - ramp)) : 0;
}

double TrapezoidProfile::position(double t) const noexcept {
  if (duration <= 0 || t >= duration) return 1;  // a zero-length motion is already there
  if (t <= 0) return 0;
  const double a = peakAcceleration();
  if (t < ramp) return 0.5 * a * t * t;
  if (t <= duration - ramp) return 0.5 * a * ramp * ramp + peakVelocity() * (t - ramp);
  const double r = duration - t;
  return 1 - 0.5 * a * r * r;
}

double TrapezoidProfile::velocity(double t) const noexcept {
  if (t <= 0 || t >= duration) return 0;
  const double a = peakAcceleration();
  if (t < ramp) return a * t;
  if (t <= duration - ramp) return peakVelocity();
  return a * (duration - t);
}

double TrapezoidProfile::acceleration(double t) const noexcept {
  if (t < 0 || t > duration || duration <= 0) return 0;
  if (t < ramp) return peakAcceleration();
  if (t <= duration - ramp) return 0;
  return -peakAcceleration();
}

TrapezoidProfile synchronizedProfile(const std::vector<double>& distance, const std::vector<double>& v_max,
                                     const std::vector<double>& a_max) {
  // Axis i needs u ≥ |d_i|/v_i and ramp·u ≥ |d_i|/a_i; the fastest law takes u = max(U, √W) with
  // U, W the largest of these, and ramp = W/u (≤ u, so the profile is valid).
  double u_min = 0, w = 0;
  for (std::size_t i = 0; i < distance.size(); ++i) {
    const double d = std::abs(distance[i]);
    if (d == 0) continue;
    u_min = std::max(u_min, d / v_max[i]);
    w = std::max(w, d / a_max[i]);
  }
  if (w == 0) return {};
  const double u = std::max(u_min, std::sqrt(w));
  const double ramp = w / u;
  return {u + ramp, ramp};
}

}  // namespace kuka_kdl::task
