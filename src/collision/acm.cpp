// The allowed-collision matrix and its computation as MoveIt's Setup Assistant does it (collision/acm.hpp).
#include <kuka_kdl/collision/acm.hpp>
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/constants.hpp>

#include "../core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

namespace kuka_kdl::collision {

const char* toString(AcmReason reason) noexcept {
  switch (reason) {
    case AcmReason::adjacent:
      return "Adjacent";
    case AcmReason::default_state:
      return "Default";
    case AcmReason::always:
      return "Always";
    case AcmReason::never:
      return "Never";
    case AcmReason::user:
      return "User";
  }
  return "User";
}

AcmReason acmReasonFromString(const std::string& text) noexcept {
  for (const AcmReason r : {AcmReason::adjacent, AcmReason::default_state, AcmReason::always, AcmReason::never})
    if (text == toString(r)) return r;
  return AcmReason::user;
}

namespace {

std::pair<std::string, std::string> key(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

}  // namespace

void AllowedCollisionMatrix::disable(const std::string& a, const std::string& b, AcmReason reason) {
  if (a != b) pairs_.emplace(key(a, b), reason);
}

void AllowedCollisionMatrix::enable(const std::string& a, const std::string& b) {
  pairs_.erase(key(a, b));
}

bool AllowedCollisionMatrix::allowed(const std::string& a, const std::string& b) const {
  return a == b || pairs_.count(key(a, b)) != 0;
}

std::optional<AcmReason> AllowedCollisionMatrix::reason(const std::string& a, const std::string& b) const {
  const auto it = pairs_.find(key(a, b));
  if (it == pairs_.end()) return std::nullopt;
  return it->second;
}

std::vector<DisabledPair> AllowedCollisionMatrix::pairs() const {
  std::vector<DisabledPair> out;
  for (const auto& [k, r] : pairs_) out.push_back({k.first, k.second, r});
  return out;
}

std::size_t AllowedCollisionMatrix::count(AcmReason reason) const {
  return static_cast<std::size_t>(
      std::count_if(pairs_.begin(), pairs_.end(), [&](const auto& p) { return p.second == reason; }));
}

AllowedCollisionMatrix adjacentPairs(const CollisionModel& model) {
  const std::vector<std::string> groups = model.groups();
  const std::set<std::string> solid(groups.begin(), groups.end());
  std::map<std::string, std::set<std::string>> next;  // the connection graph
  for (const auto& [parent, child] : model.linkEdges()) {
    next[parent].insert(child);
    next[child].insert(parent);
  }
  // A link without geometry joins its neighbours to each other (repeated until nothing changes, so chains of
  // such links are crossed too).
  for (bool changed = true; changed;) {
    changed = false;
    for (auto& [link, around] : next) {
      if (solid.count(link)) continue;
      for (const std::string& a : around)
        for (const std::string& b : around)
          if (a != b && next[a].insert(b).second) changed = true;
    }
  }
  AllowedCollisionMatrix acm;
  for (const auto& [link, around] : next)
    for (const std::string& other : around)
      if (solid.count(link) && solid.count(other)) acm.disable(link, other, AcmReason::adjacent);
  return acm;
}

namespace {

// The robot's groups only (tools included, cell objects left out), as a matrix disabling every object pair.
AllowedCollisionMatrix withoutObjects(const CollisionModel& model, AllowedCollisionMatrix acm) {
  for (const std::string& g : model.groups())
    if (model.isObject(g))
      for (const std::string& h : model.groups()) acm.disable(g, h, AcmReason::user);
  return acm;
}

// The body pairs of groups a and b alone: check() with them asks about that one pair.
CheckedPairs onlyPair(const CollisionModel& model, const std::string& a, const std::string& b) {
  CheckedPairs p;
  p.groups = model.groups().size();
  const std::vector<Body>& bodies = model.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    for (std::size_t j = 0; j < bodies.size(); ++j)
      if (bodies[i].group == a && bodies[j].group == b) p.bodies.emplace_back(i, j);
  return p;
}

std::vector<KDL::JntArray> randomStates(const CollisionModel& model, const AcmOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<KDL::JntArray> states(o.samples, KDL::JntArray(static_cast<unsigned>(model.jointNames().size())));
  for (KDL::JntArray& q : states)
    for (unsigned i = 0; i < q.rows(); ++i) {
      auto [lo, hi] = model.jointLimits()[i];
      if (!std::isfinite(lo) || !std::isfinite(hi)) std::tie(lo, hi) = std::make_pair(-core::kPi, core::kPi);
      q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  return states;
}

// How many of the states each still-enabled robot pair is in collision in (all pairs of every state).
std::map<std::pair<std::string, std::string>, std::size_t> collisionCounts(const CollisionModel& model,
                                                                           const AllowedCollisionMatrix& acm,
                                                                           const std::vector<KDL::JntArray>& states,
                                                                           unsigned threads) {
  std::vector<std::pair<std::string, std::string>> pairs;
  const std::vector<std::string> g = model.groups();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (!acm.allowed(g[i], g[j])) pairs.push_back(key(g[i], g[j]));
  std::vector<std::atomic<std::size_t>> counts(pairs.size());
  core::detail::parallelFor(pairs.size(), threads, 1, [&](std::size_t b, std::size_t e, unsigned) {
    for (std::size_t p = b; p < e; ++p) {
      const CheckedPairs only = onlyPair(model, pairs[p].first, pairs[p].second);
      std::size_t n = 0;
      for (const KDL::JntArray& q : states) n += model.check(q, only, Query::collision).in_collision ? 1 : 0;
      counts[p] = n;
    }
  });
  std::map<std::pair<std::string, std::string>, std::size_t> out;
  for (std::size_t p = 0; p < pairs.size(); ++p) out[pairs[p]] = counts[p];
  return out;
}

}  // namespace

AllowedCollisionMatrix computeAcm(const CollisionModel& model, const AcmOptions& options) {
  if (options.samples == 0) throw std::invalid_argument("the allowed-collision matrix needs at least one sample state");
  if (!(options.always_fraction > 0 && options.always_fraction <= 1))
    throw std::invalid_argument("always_fraction must be in (0, 1]");
  AllowedCollisionMatrix acm = withoutObjects(model, adjacentPairs(model));
  const std::vector<std::string> g = model.groups();
  const KDL::JntArray home = model.defaultState();
  for (std::size_t i = 0; i < g.size(); ++i)  // in collision at the default state: one pair at a time
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (!acm.allowed(g[i], g[j]) && model.check(home, onlyPair(model, g[i], g[j]), Query::collision).in_collision)
        acm.disable(g[i], g[j], AcmReason::default_state);
  const auto counts = collisionCounts(model, acm, randomStates(model, options), options.threads);
  const double always = options.always_fraction * static_cast<double>(options.samples);
  for (const auto& [pair, n] : counts) {
    if (static_cast<double>(n) >= always) acm.disable(pair.first, pair.second, AcmReason::always);
    if (n == 0) acm.disable(pair.first, pair.second, AcmReason::never);
  }
  AllowedCollisionMatrix out;  // the robot's pairs (the objects' user entries dropped)
  for (const DisabledPair& p : acm.pairs())
    if (!model.isObject(p.link1) && !model.isObject(p.link2)) out.disable(p.link1, p.link2, p.reason);
  return out;
}

}  // namespace kuka_kdl::collision
