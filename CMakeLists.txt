cmake_minimum_required(VERSION 3.16)
project(kuka_kdl VERSION 0.11.2 LANGUAGES CXX
        DESCRIPTION "KUKA KR 16 KS and KR 6 models, analytic kinematics and dynamics on orocos KDL")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build kuka_kdl as a shared library" ON)
option(KUKA_KDL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KUKA_KDL_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(KUKA_KDL_WERROR "Warnings are errors in the library and the CLI (tools/dev.sh builds with it)" OFF)
option(KUKA_KDL_FUZZ "Build the libFuzzer targets fuzz_validate and fuzz_view_path (clang++), everything with ASan and UBSan" OFF)

if(KUKA_KDL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(KUKA_KDL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KUKA_KDL_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  # Coverage instrumentation everywhere; the fuzzer's main() only in the fuzz target (below).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# Dependencies: Debian packages only (see README "Dependencies").
find_package(orocos_kdl 1.5 REQUIRED)        # liborocos-kdl-dev; target name is the plain library "orocos-kdl"
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # libeigen3-dev
find_package(urdfdom REQUIRED)               # liburdfdom-dev
find_package(nlohmann_json 3 REQUIRED)       # nlohmann-json3-dev (private, header-only)
find_package(CLI11 REQUIRED)                 # libcli11-dev (command-line tool only)
find_package(tinyxml2 REQUIRED)              # libtinyxml2-dev (private: well-formedness and line numbers)
find_package(fcl 0.6 REQUIRED)               # libfcl-dev (private: the collision area)

# ---------------------------------------------------------------- library
add_library(kuka_kdl
  src/core/format.cpp
  src/core/read_file.cpp
  src/core/result.cpp
  src/core/version.cpp
  src/core/parallel_for.cpp
  src/model/robot_model.cpp
  src/model/urdf_to_kdl.cpp
  src/model/urdf_structure.cpp
  src/model/urdf_comments.cpp
  src/model/urdf_parse.cpp
  src/model/parse_count.cpp
  src/model/inertia.cpp
  src/model/unit_check.cpp
  src/model/mesh_path.cpp
  src/mass/solids.cpp
  src/mass/solid_model.cpp
  src/mass/urdf_links.cpp
  src/kinematics/dh.cpp
  src/dynamics/lagrange_euler.cpp
  src/dynamics/payload.cpp
  src/dynamics/revolute_rne.cpp
  src/dynamics/massless.cpp
  src/conventions/kuka_pose.cpp
  src/conventions/kuka_axes.cpp
  src/ik/opw_model.cpp                       # ik: the solvers' facade, the factory, plugins, the batch
  src/ik/chainiksolverpos_analytic.cpp
  src/ik/factory.cpp
  src/ik/solver_registry.cpp
  src/ik/solver_plugin.cpp
  src/ik/batch.cpp
  src/ik/batch_io.cpp
  src/ik/kernels/opw_kernel.cpp              # ik/kernels: the three closed forms, one pose at a time
  src/ik/kernels/paul_kernel.cpp
  src/ik/kernels/quadratic_kernel.cpp
  src/ik/simd/opw_batch_dispatch.cpp         # ik/simd: the OPW kernel on SIMD lanes (+ AVX2 files below)
  src/ik/simd/opw_batch_sse2.cpp
  src/collision/geometry.cpp                 # collision: FCL on the KDL tree, the ACM, SRDF
  src/collision/mesh_file.cpp
  src/collision/fcl_shapes.cpp
  src/collision/collision_model.cpp
  src/collision/acm.cpp
  src/collision/srdf.cpp
  src/collision/collision_report.cpp
  src/validation/codes.cpp
  src/validation/report.cpp
  src/validation/validate.cpp
  src/validation/xml_checks.cpp
  src/validation/model_checks.cpp
  src/validation/chain_checks.cpp
  src/validation/collision_checks.cpp
  src/task/weld/weld_program.cpp             # task/weld: the welding job, its placement search, KRL
  src/task/weld/cell_shapes.cpp
  src/task/weld/weld_collisions.cpp
  src/task/weld/motion_profile.cpp
  src/task/weld/weld_job.cpp
  src/task/weld/weld_path.cpp
  src/task/weld/weld_evaluate.cpp
  src/task/weld/weld_report.cpp
  src/task/weld/krl.cpp
  src/task/weld/placement_search.cpp
  src/task/reach/reach_map.cpp               # task/reach: the reachability map
  src/task/trajectory/trajectory_study.cpp   # task/trajectory: the chapter's torque study
  src/task/trajectory/trajectory_report.cpp
  src/task/assumptions.cpp                   # task: the reports' assumed values (weld and trajectory)
  src/report/fk_report.cpp                   # report: the CLI's and Python's text and JSON of fk, ik,
  src/report/ik_report.cpp                   # dynamics and inertia
  src/report/dynamics_report.cpp
  src/report/inertia_report.cpp
  src/view/scene_json.cpp
  src/view/result_paths.cpp
  src/view/path_files.cpp
  src/view/state_collisions.cpp
  src/view/page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_program.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp
)
add_library(kuka_kdl::kuka_kdl ALIAS kuka_kdl)
# The welding paper's program is built into the library (task::paperProgramText()); CMake
# re-configures when the file changes.
file(READ programs/kr16ks_welding_paper.weld KUKA_KDL_PAPER_PROGRAM)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS programs/kr16ks_welding_paper.weld)
configure_file(src/task/weld/paper_program.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_program.cpp @ONLY)
# The page template and viewer script of kuka-kdl view (view::buildPage), built in the same way.
file(READ src/view/viewer.html KUKA_KDL_VIEWER_HTML)
file(READ src/view/viewer.js KUKA_KDL_VIEWER_JS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/view/viewer.html src/view/viewer.js)
configure_file(src/view/viewer_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp @ONLY)
target_include_directories(kuka_kdl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kuka_kdl
  PUBLIC ${orocos_kdl_LIBRARIES} Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 nlohmann_json::nlohmann_json fcl)
# The alignment Eigen gives its fixed-size types in this build (16 on the x86-64 baseline, 32 with AVX):
# a program must compile with the same to read the public structs that hold them; core/eigen_abi.hpp
# checks it against KUKA_KDL_EIGEN_ALIGN, which every consumer of the target receives.
include(CheckCXXSourceCompiles)
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(CMAKE_REQUIRED_INCLUDES ${_eigen_includes})
set(KUKA_KDL_EIGEN_ALIGN "")
foreach(_align 16 32 64 0)
  check_cxx_source_compiles("#include <Eigen/Core>
static_assert(EIGEN_MAX_STATIC_ALIGN_BYTES == ${_align}, \"\");
int main() { return 0; }" KUKA_KDL_EIGEN_ALIGN_IS_${_align})
  if(KUKA_KDL_EIGEN_ALIGN_IS_${_align})
    set(KUKA_KDL_EIGEN_ALIGN ${_align})
    break()
  endif()
endforeach()
unset(CMAKE_REQUIRED_INCLUDES)
if(KUKA_KDL_EIGEN_ALIGN STREQUAL "")
  message(FATAL_ERROR "could not determine EIGEN_MAX_STATIC_ALIGN_BYTES of this build")
endif()
target_compile_definitions(kuka_kdl PUBLIC KUKA_KDL_EIGEN_ALIGN=${KUKA_KDL_EIGEN_ALIGN})
target_compile_options(kuka_kdl PRIVATE -Wall -Wextra -Wpedantic
  # No contraction into FMA even where the flags allow it: the scalar and the AVX2 batch code (built
  # with -mno-fma) must round alike.
  -ffp-contract=off
  # Calls inside the library need not go through the PLT (nothing interposes our symbols), and no
  # code reads errno after a math call (lets sqrt stay one instruction).
  -fno-semantic-interposition -fno-math-errno)
# The version, for the headers and every target (kuka_kdl/core/version_number.hpp), from project() above only.
configure_file(cmake/version_number.hpp.in ${PROJECT_BINARY_DIR}/generated/include/kuka_kdl/core/version_number.hpp @ONLY)
target_include_directories(kuka_kdl PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
# The 4-lane batch IK kernel and the batch's describe step: the two files built for AVX2 (without FMA, so that they round as the scalar
# kernel does), run only on CPUs that have it (src/ik/simd/opw_batch.hpp); the rest stays x86-64 baseline.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(kuka_kdl PRIVATE src/ik/simd/opw_batch_avx2.cpp src/ik/simd/branches_avx2.cpp)
  set_source_files_properties(src/ik/simd/opw_batch_avx2.cpp src/ik/simd/branches_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mno-fma")
  target_compile_definitions(kuka_kdl PRIVATE KUKA_KDL_HAVE_AVX2_KERNEL=1)
  # The 8-lane fused batch (AVX-512 F and DQ), run only on CPUs that have it. Clang's -mno-fma also turns
  # AVX-512 off: there -ffp-contract=off alone keeps FMA out. (GCC 12 warns of its own intrinsics' deliberately
  # undefined operand, _mm512_undefined_pd: a false positive.)
  target_sources(kuka_kdl PRIVATE src/ik/simd/opw_batch_avx512.cpp)
  set_source_files_properties(src/ik/simd/opw_batch_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512dq;$<$<CXX_COMPILER_ID:GNU>:-mno-fma;-Wno-maybe-uninitialized>")
  target_compile_definitions(kuka_kdl PRIVATE KUKA_KDL_HAVE_AVX512_KERNEL=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(kuka_kdl PRIVATE Threads::Threads ${CMAKE_DL_LIBS})  # dlopen: ik::loadSolverPlugin
set_target_properties(kuka_kdl PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME kuka_kdl)

# ---------------------------------------------------------------- command-line tool
add_executable(kuka-kdl
  tools/kuka-kdl/main.cpp
  tools/kuka-kdl/cli_common.cpp
  tools/kuka-kdl/data_dirs.cpp
  tools/kuka-kdl/safe_io.cpp
  tools/kuka-kdl/cmd_fk.cpp
  tools/kuka-kdl/cmd_ik.cpp
  tools/kuka-kdl/cmd_dynamics.cpp
  tools/kuka-kdl/cmd_trajectory.cpp
  tools/kuka-kdl/cmd_validate.cpp
  tools/kuka-kdl/cmd_inertia.cpp
  tools/kuka-kdl/cmd_weld.cpp
  tools/kuka-kdl/cmd_reach.cpp
  tools/kuka-kdl/cmd_view.cpp
  tools/kuka-kdl/cmd_collisions.cpp
  tools/kuka-kdl/view_page.cpp
)
target_link_libraries(kuka-kdl PRIVATE kuka_kdl CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(kuka-kdl PRIVATE -Wall -Wextra -Wpedantic)
if(KUKA_KDL_WERROR)
  target_compile_options(kuka_kdl PRIVATE -Werror)
  target_compile_options(kuka-kdl PRIVATE -Werror)
endif()
# The tool finds its data (models, plot scripts, a copy of three.js) relative to its own executable:
# <bindir>/<KUKA_KDL_BIN_TO_DATA>/kuka_kdl when installed, <build>/share/kuka_kdl in the build tree
# (tools/kuka-kdl/data_dirs.hpp). Only relative paths are compiled in, so the installed tree can move.
file(RELATIVE_PATH KUKA_KDL_BIN_TO_DATA "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}")
file(RELATIVE_PATH _bin_to_lib "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
target_compile_definitions(kuka-kdl PRIVATE KUKA_KDL_BIN_TO_DATA="${KUKA_KDL_BIN_TO_DATA}")
set_target_properties(kuka-kdl PROPERTIES INSTALL_RPATH "$ORIGIN/${_bin_to_lib}")

# The build tree's copy of the tool's data, laid out as installed (share/kuka_kdl/urdf, scripts).
set(KUKA_KDL_STAGED_DATA_DIR ${PROJECT_BINARY_DIR}/share/kuka_kdl)
set(_plot_scripts plot_common.py plot_reach.py plot_trajectory.py plot_weld.py)
set(_staged "")
set(_staged_pairs "")
foreach(_f urdf/kr16ks.urdf urdf/kr6.urdf urdf/solids/kr16ks.json urdf/solids/kr6.json)
  list(APPEND _staged_pairs "${_f}|${_f}")
endforeach()
foreach(_f ${_plot_scripts})
  list(APPEND _staged_pairs "tools/scripts/${_f}|scripts/${_f}")
endforeach()
foreach(_pair ${_staged_pairs})
  string(REPLACE "|" ";" _pair "${_pair}")
  list(GET _pair 0 _from)
  list(GET _pair 1 _to)
  add_custom_command(OUTPUT ${KUKA_KDL_STAGED_DATA_DIR}/${_to}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/${_from} ${KUKA_KDL_STAGED_DATA_DIR}/${_to}
    DEPENDS ${PROJECT_SOURCE_DIR}/${_from})
  list(APPEND _staged ${KUKA_KDL_STAGED_DATA_DIR}/${_to})
endforeach()
add_custom_target(kuka_kdl_data ALL DEPENDS ${_staged})
add_dependencies(kuka-kdl kuka_kdl_data)

# The manual page kuka-kdl.1, from the built tool's --help texts (Debian's help2man).
find_program(KUKA_KDL_HELP2MAN help2man)
find_program(KUKA_KDL_GZIP gzip)
if(KUKA_KDL_HELP2MAN AND KUKA_KDL_GZIP)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/man)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/man/kuka-kdl.1.gz
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/scripts/make_manpage.sh $<TARGET_FILE:kuka-kdl> ${PROJECT_BINARY_DIR}/man/kuka-kdl.1
    COMMAND ${KUKA_KDL_GZIP} -9nf ${PROJECT_BINARY_DIR}/man/kuka-kdl.1
    DEPENDS kuka-kdl ${PROJECT_SOURCE_DIR}/tools/scripts/make_manpage.sh
    COMMENT "kuka-kdl.1 (help2man)")
  add_custom_target(kuka_kdl_manpage ALL DEPENDS ${PROJECT_BINARY_DIR}/man/kuka-kdl.1.gz)
  install(FILES ${PROJECT_BINARY_DIR}/man/kuka-kdl.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT cli)
else()
  message(STATUS "help2man or gzip not found: no manual page kuka-kdl.1 (Debian package help2man)")
endif()

# ---------------------------------------------------------------- Python package (python/, issue 15)
# Debian's interpreter, which has numpy and pybind11, before whatever python3 is first on PATH (a pyenv
# one may have neither); -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# (Python3 first, so that pybind11 uses CMake's FindPython3 and not its own older search.)
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy QUIET)  # python3-dev, python3-numpy
find_package(pybind11 2.6 CONFIG QUIET)  # pybind11-dev
set(_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND AND BUILD_SHARED_LIBS AND NOT KUKA_KDL_FUZZ)
  set(_python_default ON)
endif()
option(KUKA_KDL_PYTHON "Build the Python package kuka_kdl (pybind11; ON when pybind11 is found)" ${_python_default})
if(KUKA_KDL_PYTHON)
  set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME python)  # every install rule of python/ (packaging.cmake)
  add_subdirectory(python)
  unset(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME)
endif()

# ---------------------------------------------------------------- fuzzing (bash tools/dev.sh fuzz)
if(KUKA_KDL_FUZZ)
  foreach(_fuzz fuzz_validate fuzz_view_path)  # validation::validateString; view's path file readers
    add_executable(${_fuzz} tests/fuzz/${_fuzz}.cpp)
    target_link_libraries(${_fuzz} PRIVATE kuka_kdl)
    target_link_options(${_fuzz} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---------------------------------------------------------------- install and export
# Components (one Debian package each, cmake/packaging.cmake): runtime (the shared library), development
# (headers, CMake config), data (the models, the paper's program, the documentation), cli (kuka-kdl and
# its plot scripts), python (python/CMakeLists.txt), three (a copy of
# Debian's three.js for kuka-kdl view, so that an installed tree works where libjs-three is not; the .deb
# depends on libjs-three instead). Every path is relative to the prefix: the tree can be moved.
include(CMakePackageConfigHelpers)
install(TARGETS kuka_kdl EXPORT kuka_kdlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS kuka-kdl EXPORT kuka_kdlTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(DIRECTORY include/kuka_kdl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(FILES ${PROJECT_BINARY_DIR}/generated/include/kuka_kdl/core/version_number.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kuka_kdl/core COMPONENT development)
install(EXPORT kuka_kdlTargets NAMESPACE kuka_kdl::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kuka_kdl COMPONENT development)
configure_package_config_file(cmake/kuka_kdlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kuka_kdlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kuka_kdl
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kuka_kdlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kuka_kdlConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/kuka_kdlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kuka_kdl COMPONENT development)
# The models serve the CLI and consumers alike (kuka_kdl_URDF_DIR).
install(DIRECTORY urdf programs DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl COMPONENT data)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl COMPONENT data)
install(PROGRAMS tools/scripts/plot_reach.py tools/scripts/plot_trajectory.py tools/scripts/plot_weld.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/scripts COMPONENT cli)
install(FILES tools/scripts/plot_common.py DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/scripts COMPONENT cli)
# The documentation the installed headers cite (docs/kuka_data.md, docs/architecture.md, ...).
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT data)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT data)

# three.js for the installed tool: the files kuka-kdl view reads, copied from Debian's libjs-three when
# it is installed on the build machine (KUKA_KDL_THREE_SOURCE_DIR), with its copyright file.
set(KUKA_KDL_THREE_SOURCE_DIR /usr/share/javascript/three CACHE PATH
  "three.js to copy into the installed tree (share/kuka_kdl/three); empty: none")
if(KUKA_KDL_THREE_SOURCE_DIR AND EXISTS "${KUKA_KDL_THREE_SOURCE_DIR}/three.min.js")
  install(FILES ${KUKA_KDL_THREE_SOURCE_DIR}/three.min.js
    DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/three COMPONENT three)
  install(FILES ${KUKA_KDL_THREE_SOURCE_DIR}/examples/js/controls/OrbitControls.js
    DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/three/examples/js/controls COMPONENT three)
  install(FILES ${KUKA_KDL_THREE_SOURCE_DIR}/examples/js/loaders/ColladaLoader.js
    DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/three/examples/js/loaders COMPONENT three)
  if(EXISTS /usr/share/doc/libjs-three/copyright)
    install(FILES /usr/share/doc/libjs-three/copyright
      DESTINATION ${CMAKE_INSTALL_DATADIR}/kuka_kdl/three COMPONENT three)
  endif()
endif()

include(cmake/packaging.cmake)

# ---------------------------------------------------------------- tests
if(KUKA_KDL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
