# ik.plugin_installed: docs/ik.md's plugin (tests/ik/plugin/lma_plugin.cpp and consumer/CMakeLists.txt,
# shown there verbatim) built against kuka_kdl installed into a scratch prefix, with find_package(kuka_kdl)
# only, then loaded by the installed kuka-kdl: `--solver list` names its solver and `ik --solver plugin-lma`
# solves. Variables: SOURCE_DIR, BUILD_DIR, WORK_DIR, PLUGIN_DIR (tests/ik/plugin), SANITIZE.
include("${SOURCE_DIR}/tests/packaging/script_steps.cmake")
foreach(f lma_plugin.cpp consumer/CMakeLists.txt)
  expect_shown_verbatim("${SOURCE_DIR}/docs/ik.md" "${PLUGIN_DIR}/${f}" "tests/ik/plugin/${f}")
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/src")
set(prefix "${WORK_DIR}/prefix")

run_step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
file(COPY "${PLUGIN_DIR}/lma_plugin.cpp" "${PLUGIN_DIR}/consumer/CMakeLists.txt" DESTINATION "${WORK_DIR}/src")
set(flags "")
if(SANITIZE)  # the library was built with sanitizers: so must the plugin be
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
            "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run_step("configure the plugin" ${CMAKE_COMMAND} -S "${WORK_DIR}/src" -B "${WORK_DIR}/build"
         "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release ${flags})
run_step("build the plugin" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
set(plugin "${WORK_DIR}/build/libmy_solvers.so")
if(NOT EXISTS "${plugin}")
  message(FATAL_ERROR "the plugin's build made no ${plugin}")
endif()

set(ENV{LD_LIBRARY_PATH} "${prefix}/lib:$ENV{LD_LIBRARY_PATH}")
run_step("kuka-kdl ik --solver list" "${prefix}/bin/kuka-kdl" ik --plugin "${plugin}" --solver list)
if(NOT step_output STREQUAL "opw\npaul\nquadratic\nkdl-nr-jl\nkdl-lma\nplugin-lma\n")
  message(FATAL_ERROR "unexpected --solver list:\n${step_output}")
endif()
run_step("kuka-kdl ik --solver plugin-lma" "${prefix}/bin/kuka-kdl" ik kr16ks --pose 1088,0,1320,0,30,0
         --plugin "${plugin}" --solver plugin-lma --seed 0,-1.5,1.5,0,0.5,0)
set(mine "${step_output}")
run_step("kuka-kdl ik --solver kdl-lma" "${prefix}/bin/kuka-kdl" ik kr16ks --pose 1088,0,1320,0,30,0
         --solver kdl-lma --seed 0,-1.5,1.5,0,0.5,0)
string(REPLACE "solver kdl-lma:" "solver plugin-lma:" builtin "${step_output}")
if(NOT mine MATCHES "^solver plugin-lma: No error \\(code 0\\)\n" OR NOT mine STREQUAL builtin)
  message(FATAL_ERROR "the installed plugin's solver differs from kdl-lma:\n${mine}\nkdl-lma:\n${step_output}")
endif()
message(STATUS "installed plugin: ${mine}")
