# Packaging test: install kuka_kdl into a scratch prefix, then configure, build and run a tiny
# consumer project against the installed tree only (find_package(kuka_kdl)).
# The README shows the consumer's main.cpp verbatim: keep the two in step.
include("${CMAKE_CURRENT_LIST_DIR}/script_steps.cmake")
expect_shown_verbatim("${SOURCE_DIR}/README.md" "${CONSUMER_DIR}/main.cpp" "tests/packaging/consumer/main.cpp")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

run_step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f lib/cmake/kuka_kdl/kuka_kdlConfig.cmake lib/cmake/kuka_kdl/kuka_kdlConfigVersion.cmake
          share/kuka_kdl/package.xml share/kuka_kdl/urdf/kr16ks.urdf share/kuka_kdl/urdf/kr6.urdf
          share/kuka_kdl/urdf/solids/kr6.json include/kuka_kdl/model/robot_model.hpp bin/kuka-kdl)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

set(flags "")
if(SANITIZE)  # the library was built with sanitizers: so must its consumer be
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run_step("configure consumer" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer"
         "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release ${flags})
run_step("build consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
set(ENV{LD_LIBRARY_PATH} "${prefix}/lib:$ENV{LD_LIBRARY_PATH}")
run_step("run consumer" "${WORK_DIR}/consumer/consumer")
if(NOT step_output MATCHES "kr16ks flange: 1.069 0.000 1.244" OR
   NOT step_output MATCHES "ik: No error, A2 -1.570796 A3 1.570796 A5 0.500000")
  message(FATAL_ERROR "unexpected consumer output:\n${step_output}")
endif()
message(STATUS "consumer: ${step_output}")
