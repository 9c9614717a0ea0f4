# The version is written in CMakeLists.txt's project() only; every other place that must show it is
# checked here against it: package.xml (ROS's format wants the number in the file), the newest section
# of CHANGELOG.md, and the `find_package(kuka_kdl X.Y ...)` the README shows.
#   cmake -DSOURCE_DIR=... -DVERSION=x.y.z -P check_versions.cmake
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _minor "${VERSION}")
file(READ "${SOURCE_DIR}/package.xml" _xml)
if(NOT _xml MATCHES "<version>([^<]*)</version>" OR NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "package.xml has version '${CMAKE_MATCH_1}', CMakeLists.txt ${VERSION}")
endif()
file(READ "${SOURCE_DIR}/CHANGELOG.md" _changelog)
if(NOT _changelog MATCHES "\n## \\[([^]]*)\\]" OR NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "the newest section of CHANGELOG.md is '${CMAKE_MATCH_1}', CMakeLists.txt has ${VERSION}")
endif()
file(READ "${SOURCE_DIR}/README.md" _readme)
if(NOT _readme MATCHES "find_package\\(kuka_kdl ([0-9.]+) REQUIRED\\)" OR NOT CMAKE_MATCH_1 STREQUAL _minor)
  message(FATAL_ERROR "README.md shows find_package(kuka_kdl ${CMAKE_MATCH_1}), the version is ${VERSION}")
endif()
message(STATUS "version ${VERSION}: package.xml, CHANGELOG.md and README.md agree")
