#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/task/placement_search.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace kuka_kdl::task {

PlacementSearchResult searchPlacement(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell,
                                      const PlacementGrid& g) {
  PlacementSearchResult best;
  for (const auto& [step, name] : {std::pair{g.step, "step"}, std::pair{g.a_step, "a_step"}})
    if (!(step > 0) || !std::isfinite(step)) {
      best.result = core::Result::failure(core::Outcome::invalid_input,
                                          std::string("the grid's ") + name + " must be finite and > 0",
                                          std::string("grid.") + name);
      return best;
    }
  // Counts instead of accumulated floating-point steps, so that the end points are on the grid.
  const auto count = [](double lo, double hi, double step) {
    return hi < lo ? 0L : static_cast<long>(std::floor((hi - lo) / step + 1e-9)) + 1;
  };
  const long na = count(g.a_min, g.a_max, g.a_step), nx = count(g.x_min, g.x_max, g.step),
             ny = count(g.y_min, g.y_max, g.step), nz = count(g.z_min, g.z_max, g.step);
  WeldCell c = cell;
  c.dt = g.dt;
  for (long ia = 0; ia < na; ++ia)
    for (long ix = 0; ix < nx; ++ix)
      for (long iy = 0; iy < ny; ++iy)
        for (long iz = 0; iz < nz; ++iz) {
          c.placement = conventions::fromKukaXyzAbc(
              {g.x_min + ix * g.step, g.y_min + iy * g.step, g.z_min + iz * g.step, g.a_min + ia * g.a_step, 0, 0});
          WeldResult r = runWeldJob(kc, program, c);
          ++best.evaluated;
          if (!r.result.ok() || r.max_reach_ratio > g.max_reach_ratio || r.min_wrist_axis_distance < g.min_wrist_axis_distance)
            continue;
          ++best.accepted;
          const double score = std::min(r.min_limit_margin_deg, r.min_abs_a5_deg);
          if (best.found() && !(score > best.score)) continue;
          best.result = core::Result::success();
          best.score = score;
          best.placement = c.placement;
          best.job = std::move(r);
        }
  return best;
}

}  // namespace kuka_kdl::task
