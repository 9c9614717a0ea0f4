/// \file
/// \brief The allowed-collision matrix (ACM): pairs of collision groups (links, attached tools, cell objects)
///        that are not checked, with the reason, computed as MoveIt's Setup Assistant does and read and written
///        as SRDF <disable_collisions> elements.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kuka_kdl::collision {

class CollisionModel;

/// \brief Why a pair is not checked. The SRDF names are "Adjacent", "Default", "Always", "Never" and "User".
enum class AcmReason {
  adjacent,       ///< joined by a joint (through links without collision geometry)
  default_state,  ///< in collision at the default state (every joint at 0, or its nearest limit)
  always,         ///< in collision in at least AcmOptions::always_fraction of the sampled states
  never,          ///< in collision in none of the sampled states
  user,           ///< disabled by hand (an SRDF reason other than the four above)
};

const char* toString(AcmReason reason) noexcept;
/// \brief The reason an SRDF reason attribute names (case-sensitive, as MoveIt writes it); "User" for any other.
AcmReason acmReasonFromString(const std::string& text) noexcept;

/// \brief One disabled pair; link1 < link2 (byte order).
struct DisabledPair {
  std::string link1, link2;
  AcmReason reason = AcmReason::user;
};

/// \brief The disabled pairs. A pair not in the matrix is checked.
class AllowedCollisionMatrix {
 public:
  /// Disables the pair (either order); a pair already disabled keeps its first reason.
  void disable(const std::string& a, const std::string& b, AcmReason reason);
  void enable(const std::string& a, const std::string& b);
  /// True if the pair is disabled (a collision between the two is allowed: not checked).
  bool allowed(const std::string& a, const std::string& b) const;
  std::optional<AcmReason> reason(const std::string& a, const std::string& b) const;
  /// Every disabled pair, sorted by (link1, link2).
  std::vector<DisabledPair> pairs() const;
  std::size_t size() const noexcept { return pairs_.size(); }
  std::size_t count(AcmReason reason) const;

 private:
  std::map<std::pair<std::string, std::string>, AcmReason> pairs_;
};

/// \brief How computeAcm samples.
struct AcmOptions {
  std::size_t samples = 10000;    ///< random states (MoveIt's default)
  std::uint64_t seed = 20261225;  ///< the states are a function of the seed only (not of the threads)
  double always_fraction = 0.95;  ///< in collision in at least this share of the states: "Always"
  unsigned threads = 0;           ///< 0: all cores
};

/// \brief The pairs joined by a joint: parent and child link, where a link without collision geometry joins
///        its neighbours to each other (as MoveIt's connection graph does), and a tool with the link it is on.
AllowedCollisionMatrix adjacentPairs(const CollisionModel& model);

/// \brief The matrix as MoveIt's Setup Assistant computes it: adjacentPairs, then the pairs in collision at the
///        default state, then, over options.samples random states (every joint uniform in its limits, [-π, π]
///        for a joint without limits), the pairs in collision in ≥ always_fraction of them ("Always") and the
///        pairs in collision in none ("Never"). Cell objects are left out (MoveIt's matrix is the robot's).
/// \throws std::invalid_argument if options.samples is 0 or always_fraction is not in (0, 1].
AllowedCollisionMatrix computeAcm(const CollisionModel& model, const AcmOptions& options = {});

/// \brief The matrix as an SRDF document: <robot name=…> with one <disable_collisions link1 link2 reason/> per
///        pair, in pairs() order.
std::string toSrdf(const AllowedCollisionMatrix& acm, const std::string& robot_name);

/// \brief The <disable_collisions> elements of SRDF text (other elements are ignored), every link checked
///        against \p model's collision groups. \p source names the text in messages.
/// \throws CollisionError: not well-formed XML, no <robot> root, an element without link1/link2, a link the
///         model does not have (naming the element's line).
AllowedCollisionMatrix parseSrdf(const std::string& text, const std::string& source, const CollisionModel& model);

/// \brief parseSrdf of the file at \p path (read with core::readFile's cap). \throws CollisionError.
AllowedCollisionMatrix readSrdf(const std::string& path, const CollisionModel& model);

}  // namespace kuka_kdl::collision
