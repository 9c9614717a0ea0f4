// Private to src/model (and read by the tests): how many times this process has parsed URDF text with
// each parser, so that a test can check that one load or one validation parses each representation once.
#pragma once

namespace kuka_kdl::model::detail {

struct ParseCount {
  long xml = 0;      ///< tinyxml2 parses (checkStructure)
  long urdfdom = 0;  ///< urdfdom parses (parseUrdf)
};

/// The counts so far (all threads).
ParseCount parseCount() noexcept;
void countXmlParse() noexcept;
void countUrdfdomParse() noexcept;

}  // namespace kuka_kdl::model::detail
