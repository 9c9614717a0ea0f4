#include "parse_count.hpp"

#include <atomic>

namespace kuka_kdl::model::detail {

namespace {
std::atomic<long> xml_parses{0};
std::atomic<long> urdfdom_parses{0};
}  // namespace

ParseCount parseCount() noexcept {
  return {xml_parses.load(std::memory_order_relaxed), urdfdom_parses.load(std::memory_order_relaxed)};
}
void countXmlParse() noexcept {
  xml_parses.fetch_add(1, std::memory_order_relaxed);
}
void countUrdfdomParse() noexcept {
  urdfdom_parses.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace kuka_kdl::model::detail
