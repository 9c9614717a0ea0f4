find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Labels (docs/testing.md): `unit` (a GoogleTest of fixed inputs), `property` (one that draws seeded random
# samples, whose count $KUKA_KDL_TEST_SCALE scales: `tools/dev.sh sanitize` runs them at a tenth),
# `static` (checks of the files, not of a build), `slow` (a minute or more: packaging, pip), `browser`
# (headless Chromium), `python`, `packaging`, `threads`. tools/scripts/property_tests.py finds the property
# tests in the sources: each executable's tests are discovered twice, once with that filter, once without
# (a label given to kuka_kdl_discover_tests instead labels all of them: test_solver_threads's `threads`).
function(kuka_kdl_discover_tests name)
  if(ARGN)  # one label for every test (a list would not survive gtest_discover_tests' PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARGN})
    return()
  endif()
  get_target_property(_sources ${name} SOURCES)
  list(TRANSFORM _sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_sources})
  execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/scripts/property_tests.py ${_sources}
                  OUTPUT_VARIABLE _property RESULT_VARIABLE _failed)
  if(_failed)
    message(FATAL_ERROR "tools/scripts/property_tests.py failed on the sources of ${name}")
  endif()
  if(_property STREQUAL "")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${_property}" PROPERTIES LABELS property)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${_property}" PROPERTIES LABELS unit)
  endif()
endfunction()

# One test executable per area, mirroring include/kuka_kdl/<area> and src/<area>.
function(kuka_kdl_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE kuka_kdl GTest::gtest_main urdfdom::urdfdom_model nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf"
    KUKA_KDL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    KUKA_KDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KUKA_KDL_CLI="$<TARGET_FILE:kuka-kdl>")
  kuka_kdl_discover_tests(${name})
endfunction()

kuka_kdl_test(test_core core/test_format.cpp core/test_parallel_for.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR})  # the private src/core/parallel_for.hpp
kuka_kdl_test(test_model
  model/test_loader.cpp
  model/test_kdl_parser_equivalence.cpp
  model/test_inertia_conversion.cpp
  model/test_unit_check.cpp)
target_include_directories(test_model PRIVATE ${PROJECT_SOURCE_DIR})  # the private src/model/parse_count.hpp
kuka_kdl_test(test_mass
  mass/test_solids.cpp
  mass/test_solid_models.cpp
  mass/test_kr6_link2.cpp)
kuka_kdl_test(test_kinematics
  kinematics/test_fk_reference.cpp
  kinematics/test_fk_dh.cpp
  kinematics/test_paper_dh_table.cpp)
kuka_kdl_test(test_conventions conventions/test_kuka_pose.cpp conventions/test_kuka_axes.cpp)
kuka_kdl_test(test_ik ik/test_opw.cpp ik/test_ik_edges.cpp ik/test_factory.cpp ik/test_paper_methods.cpp
  ik/test_fast_math.cpp ik/test_ik_api.cpp ik/test_batch.cpp ik/test_batch_kernel.cpp ik/test_batch_io.cpp)
# The kernels' own tests include the private src/ik/kernels/*.hpp (opw_kernel, quadratic_kernel, fast_math): the
# source root is an include path for test_ik only, never for the library's users or the CLI.
target_include_directories(test_ik PRIVATE ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(test_ik PRIVATE Threads::Threads)
# A CPU without AVX2, simulated: the batch kernel's and the batch API's tests with the level lowered to SSE2.
add_test(NAME ik.batch_without_avx2 COMMAND test_ik --gtest_filter=BatchKernel.*:*BatchApi*)
set_tests_properties(ik.batch_without_avx2 PROPERTIES ENVIRONMENT KUKA_KDL_SIMD=sse2 LABELS property)
# And one without AVX-512 (an AVX2 CPU: what automatic then runs everywhere, not only where a level is asked for).
add_test(NAME ik.batch_without_avx512 COMMAND test_ik --gtest_filter=BatchKernel.*:*BatchApi*)
set_tests_properties(ik.batch_without_avx512 PROPERTIES ENVIRONMENT KUKA_KDL_SIMD=avx2 LABELS property)
# The files built with -mavx2 define nothing the baseline code could bind to (tools/scripts/check_avx2_object.sh).
# Not with sanitizers or the fuzzer: their instrumentation adds a module constructor to every object.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT KUKA_KDL_SANITIZE AND NOT KUKA_KDL_FUZZ)
  add_test(NAME ik.avx2_object_symbols
    COMMAND sh ${PROJECT_SOURCE_DIR}/tools/scripts/check_avx2_object.sh $<TARGET_OBJECTS:kuka_kdl>)
  set_tests_properties(ik.avx2_object_symbols PROPERTIES LABELS unit)
endif()
# Separate solver instances on separate threads; `bash tools/dev.sh tsan` runs the tests labelled "threads"
# under ThreadSanitizer.
add_executable(test_solver_threads ik/test_solver_threads.cpp)
target_link_libraries(test_solver_threads PRIVATE kuka_kdl GTest::gtest_main Threads::Threads)
target_include_directories(test_solver_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_solver_threads PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf"
  KUKA_KDL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
kuka_kdl_discover_tests(test_solver_threads threads)
# Your own solver by name (ik/solver_registry.hpp, ik/solver_plugin.hpp): the registry, the plugin loader
# and `kuka-kdl ik --plugin`, with the test plugins in tests/ik/plugin (MODULE libraries in
# build/tests/plugins): lma_plugin.cpp is docs/ik.md's example; the others are refused, each for one reason.
set(KUKA_KDL_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
function(kuka_kdl_test_plugin name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE kuka_kdl)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KUKA_KDL_TEST_PLUGIN_DIR})
endfunction()
kuka_kdl_test_plugin(kuka_kdl_plugin_lma ik/plugin/lma_plugin.cpp)
math(EXPR _next_minor "${PROJECT_VERSION_MINOR} + 1")  # built against a version this library is not
kuka_kdl_test_plugin(kuka_kdl_plugin_other_version ik/plugin/lma_plugin.cpp
  KUKA_KDL_PLUGIN_VERSION="${PROJECT_VERSION_MAJOR}.${_next_minor}.0")
foreach(_kind duplicate builtin partial throws empty)
  kuka_kdl_test_plugin(kuka_kdl_plugin_${_kind} ik/plugin/broken_plugin.cpp
    KUKA_KDL_TEST_PLUGIN_${_kind})
endforeach()
kuka_kdl_test_plugin(kuka_kdl_plugin_no_entry ik/plugin/no_entry_point.cpp)
set(KUKA_KDL_TEST_PLUGINS kuka_kdl_plugin_lma kuka_kdl_plugin_other_version kuka_kdl_plugin_duplicate
  kuka_kdl_plugin_builtin kuka_kdl_plugin_partial kuka_kdl_plugin_throws kuka_kdl_plugin_empty kuka_kdl_plugin_no_entry)
kuka_kdl_test(test_ik_plugins ik/test_solver_registry.cpp ik/test_solver_plugin.cpp cli/test_cli_plugin.cpp)
target_link_libraries(test_ik_plugins PRIVATE Threads::Threads)
target_compile_definitions(test_ik_plugins PRIVATE KUKA_KDL_TEST_PLUGIN_DIR="${KUKA_KDL_TEST_PLUGIN_DIR}")
add_dependencies(test_ik_plugins kuka-kdl ${KUKA_KDL_TEST_PLUGINS})

# docs/ik.md's plugin and CMake lines, built against an installed tree and run by the installed CLI.
add_test(NAME ik.plugin_installed
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plugin_installed -DPLUGIN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/ik/plugin
    -DSANITIZE=${KUKA_KDL_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ik/plugin/run_installed_plugin.cmake)
set_tests_properties(ik.plugin_installed PROPERTIES TIMEOUT 600 LABELS "packaging;slow")

kuka_kdl_test(test_validation validation/test_validate.cpp validation/test_fixtures.cpp
  validation/test_readme_snippet.cpp validation/test_collision_checks.cpp)
target_include_directories(test_validation PRIVATE ${PROJECT_SOURCE_DIR})  # the private checks.hpp
target_compile_definitions(test_validation PRIVATE
  KUKA_KDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KUKA_KDL_TEST_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_validation kuka-kdl)
kuka_kdl_test(test_dynamics dynamics/test_lagrange_euler.cpp dynamics/test_kr6_chapter_model.cpp
  dynamics/test_revolute_rne.cpp dynamics/test_massless.cpp)
kuka_kdl_test(test_task task/test_weld_program.cpp task/test_motion_profile.cpp task/test_weld_job.cpp
  task/test_krl.cpp task/test_trajectory_study.cpp task/test_weld_stages.cpp task/test_weld_report.cpp
  task/test_reach_map.cpp task/test_placement_search.cpp task/test_weld_collisions.cpp task/test_weld_any_arm.cpp)
kuka_kdl_test(test_report report/test_ik_report.cpp report/test_reports.cpp)
kuka_kdl_test(test_cli cli/test_cli.cpp cli/test_cli_edges.cpp cli/test_cli_robust.cpp cli/test_cli_kill.cpp
  cli/test_cli_batch.cpp cli/test_cli_reach.cpp cli/test_cli_units.cpp cli/test_cli_collisions.cpp
  cli/test_cli_weld_any_arm.cpp cli/test_cli_massless.cpp)
add_dependencies(test_cli kuka-kdl)
# Published third-party arms (tests/data/third_party, written by tools/scripts/write_third_party_corpus.py).
kuka_kdl_test(test_third_party third_party/test_third_party_arms.cpp)
add_test(NAME third_party.corpus_up_to_date  # the committed files are exactly what the script writes
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/write_third_party_corpus.py --check)
# A third-party arm's collision meshes and shipped SRDF pairs (tests/data/third_party/collision, written and
# sha256-checked by tools/scripts/write_collision_corpus.py; compared in collision/test_acm_third_party.cpp).
add_test(NAME collision.corpus_up_to_date
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/write_collision_corpus.py --check)

# The architecture rules of docs/architecture.md (area dependencies, private headers, namespaces,
# function length), and the checker's own self-test.
add_test(NAME architecture.rules
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/check_architecture.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links  # every relative link and anchor of README.md and docs/*.md resolves
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/check_doc_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.cli_options  # the table "Every option" of docs/cli.md is what each subcommand's --help lists
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/check_cli_options.py $<TARGET_FILE:kuka-kdl>
          ${PROJECT_SOURCE_DIR}/docs/cli.md)
add_test(NAME docs.cli_options_self_test
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/check_cli_options.py --self-test)
add_test(NAME architecture.checker_self_test
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/check_architecture.py --self-test)
# Label `static`: checks of the files, not of a build; `tools/dev.sh sanitize` leaves them out (the
# `test` step runs them once).
add_test(NAME tests.property_list_self_test
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/property_tests.py --self-test)
set_tests_properties(third_party.corpus_up_to_date collision.corpus_up_to_date architecture.rules docs.links
  architecture.checker_self_test docs.cli_options_self_test tests.property_list_self_test PROPERTIES LABELS static)
set_tests_properties(docs.cli_options PROPERTIES LABELS unit)  # runs the built CLI's --help

# The C++ of the tree is as .clang-format formats it (Debian's clang-format; `clang-format -i FILE` mends a
# file). Not registered where clang-format is missing (tools/dev.sh installs it).
find_program(KUKA_KDL_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(KUKA_KDL_CLANG_FORMAT)
  file(GLOB_RECURSE _formatted CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp
    ${PROJECT_SOURCE_DIR}/tools/*.cpp ${PROJECT_SOURCE_DIR}/tools/*.hpp ${PROJECT_SOURCE_DIR}/python/src/*.cpp
    ${PROJECT_SOURCE_DIR}/python/src/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp)
  add_test(NAME format.clang_format COMMAND ${KUKA_KDL_CLANG_FORMAT} --dry-run --Werror --style=file ${_formatted})
  set_tests_properties(format.clang_format PROPERTIES LABELS static)
else()
  message(STATUS "format.clang_format not registered: no clang-format (Debian package clang-format)")
endif()

# A consumer compiled with AVX (Eigen's fixed-size types aligned to 32) is refused at compile time, and
# accepted with the library's alignment (core/eigen_abi.hpp; docs/ik.md "Building with AVX").
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_abi_flags -std=c++17 -fsyntax-only -mavx2 -I${PROJECT_SOURCE_DIR}/include -I${EIGEN3_INCLUDE_DIR})
  add_test(NAME packaging.eigen_abi_refused
    COMMAND ${CMAKE_CXX_COMPILER} ${_abi_flags} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/eigen_abi_avx.cpp)
  # (passes on the guard's own message, not on any compile failure)
  set_tests_properties(packaging.eigen_abi_refused PROPERTIES
    PASS_REGULAR_EXPRESSION "kuka_kdl's Eigen alignment differs")
  add_test(NAME packaging.eigen_abi_accepted
    COMMAND ${CMAKE_CXX_COMPILER} ${_abi_flags} -DEIGEN_MAX_STATIC_ALIGN_BYTES=16
            ${CMAKE_CURRENT_SOURCE_DIR}/packaging/eigen_abi_avx.cpp)
  set_tests_properties(packaging.eigen_abi_refused packaging.eigen_abi_accepted PROPERTIES LABELS static)
endif()

# Packaging: install into a scratch prefix, then configure and build a consumer against it.
add_test(NAME packaging.consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer
    -DSANITIZE=${KUKA_KDL_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_consumer.cmake)
set_tests_properties(packaging.consumer PROPERTIES TIMEOUT 600 LABELS "packaging;slow")
add_test(NAME packaging.versions
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_versions.cmake)
set_tests_properties(packaging.versions PROPERTIES LABELS static)

# The installed tree moved and run without the source and build trees (every subcommand, the consumer,
# Python), and the Debian packages (cpack, lintian, extracted and run): tests/packaging/*.sh. Not under
# the sanitizers (what they run is the same code the other tests run instrumented).
if(NOT KUKA_KDL_SANITIZE)
  set(_with_python 0)
  if(KUKA_KDL_PYTHON)
    set(_with_python 1)
  endif()
  set(_check_paths 1)
  if(CMAKE_BUILD_TYPE MATCHES "Deb")  # Debug, RelWithDebInfo: debug sections name the sources
    set(_check_paths 0)
  endif()
  add_test(NAME packaging.relocated
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/relocated_install.sh ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer ${_with_python} ${_check_paths})
  set_tests_properties(packaging.relocated PROPERTIES TIMEOUT 900 LABELS "packaging;slow")
  add_test(NAME packaging.deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_package.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer ${PROJECT_VERSION} ${_with_python})
  set_tests_properties(packaging.deb PROPERTIES TIMEOUT 900 LABELS "packaging;slow")
endif()

# ---------------------------------------------------------------- the Python package (python/, pytest)
# One CTest per test file of tests/python (pytest from Debian's python3-pytest), on the package in
# build/python, compared with the CLI of this build. Under ASan (KUKA_KDL_SANITIZE) the interpreter, which
# is not instrumented, gets the sanitizer runtime preloaded, with libstdc++ (ASan's __cxa_throw
# interceptor needs it loaded at start: the interpreter does not link it); leaks of the interpreter itself
# are not ours.
if(KUKA_KDL_PYTHON)
  set(_py_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "KUKA_KDL_CLI=$<TARGET_FILE:kuka-kdl>"
      "KUKA_KDL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "KUKA_KDL_BUILD_DIR=${PROJECT_BINARY_DIR}" "MPLBACKEND=Agg"
      "KUKA_KDL_TEST_PLUGIN_DIR=${KUKA_KDL_TEST_PLUGIN_DIR}")
  if(KUKA_KDL_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _libasan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE _libstdcxx
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _py_env "LD_PRELOAD=${_libasan}:${_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  foreach(_t model conventions ik ik_plugins dynamics validation weld reach trajectory collision examples package
             units plots)
    add_test(NAME python.${_t}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${_t}.py)
    set_tests_properties(python.${_t} PROPERTIES ENVIRONMENT "${_py_env}" LABELS python TIMEOUT 900)
  endforeach()
  # The package as installed: `cmake --install` into a scratch prefix (site directory, dist-info, import
  # from there, pip list/uninstall), and `pip install .` into a venv. Both install from this build tree
  # (its install_manifest.txt), as does python.package: one at a time.
  add_test(NAME python.install
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_install.py)
  set_tests_properties(python.install PROPERTIES ENVIRONMENT "${_py_env}" LABELS "python;packaging" TIMEOUT 900
    RESOURCE_LOCK kuka_kdl_install)
  set_tests_properties(python.package PROPERTIES RESOURCE_LOCK kuka_kdl_install)
  if(NOT KUKA_KDL_SANITIZE)
    # A second build of the library and the module, without the sanitizers (pip builds what users get).
    add_test(NAME python.pip_install
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pip_install.py)
    # Its build compiles with 2 jobs: it takes both of CTest's slots (-j 2), so that the timing tests
    # (Ctrl-C within a bound, the kill tests) never run beside it on an overloaded machine.
    set_tests_properties(python.pip_install PROPERTIES ENVIRONMENT "${_py_env}" LABELS "packaging;slow" TIMEOUT 3600
      PROCESSORS 2)
    # The stubs (python/kuka_kdl/*.pyi) against the module, by mypy's stubtest (Debian's python3-mypy);
    # python/stubtest-allowlist.txt says what it may report and why. It writes .mypy_cache where it runs.
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import mypy.stubtest" RESULT_VARIABLE _no_stubtest
                    OUTPUT_QUIET ERROR_QUIET)
    if(_no_stubtest EQUAL 0)
      file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stubtest)
      add_test(NAME python.stubtest
        COMMAND ${Python3_EXECUTABLE} -m mypy.stubtest kuka_kdl
                --allowlist ${PROJECT_SOURCE_DIR}/python/stubtest-allowlist.txt
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stubtest)
      set_tests_properties(python.stubtest PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
        LABELS static TIMEOUT 600)
    else()
      message(STATUS "python.stubtest not registered: ${Python3_EXECUTABLE} has no mypy.stubtest (python3-mypy)")
    endif()
  endif()
endif()

# Benchmarks (Google Benchmark): run by hand, see docs/benchmarks.md; CTest only checks that they run.
find_package(benchmark REQUIRED)
add_executable(bench_ik bench/bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE kuka_kdl benchmark::benchmark)
target_compile_definitions(bench_ik PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf")
add_test(NAME bench_ik.smoke COMMAND bench_ik --benchmark_filter=Fk/opw_closed_form)
add_executable(bench_dynamics bench/bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE kuka_kdl benchmark::benchmark)
target_compile_definitions(bench_dynamics PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf")
add_test(NAME bench_dynamics.smoke COMMAND bench_dynamics --benchmark_filter=kr6 --benchmark_min_time=0.01)
add_executable(bench_validate bench/bench_validate.cpp)
target_link_libraries(bench_validate PRIVATE kuka_kdl benchmark::benchmark)
target_compile_definitions(bench_validate PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf")
add_test(NAME bench_validate.smoke COMMAND bench_validate --benchmark_filter=kr6/1000 --benchmark_min_time=0.01)
add_executable(bench_tasks bench/bench_tasks.cpp)
target_link_libraries(bench_tasks PRIVATE kuka_kdl benchmark::benchmark)
target_include_directories(bench_tasks PRIVATE ${PROJECT_SOURCE_DIR})  # the private src/core/parallel_for.hpp
target_compile_definitions(bench_tasks PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf")
add_test(NAME bench_tasks.smoke COMMAND bench_tasks --benchmark_filter=smoke --benchmark_min_time=0.01)
add_executable(bench_collision bench/bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE kuka_kdl benchmark::benchmark)
target_compile_definitions(bench_collision PRIVATE KUKA_KDL_URDF_DIR="${PROJECT_SOURCE_DIR}/urdf")
add_test(NAME bench_collision.smoke COMMAND bench_collision --benchmark_filter=smoke --benchmark_min_time=0.01)
set_tests_properties(bench_ik.smoke bench_dynamics.smoke bench_validate.smoke bench_tasks.smoke bench_collision.smoke
  PROPERTIES LABELS "unit;bench")

# ---------------------------------------------------------------- kuka-kdl view (headless Chromium)
# The library's part (the scene data, the page, the path files) as GoogleTests; the pages themselves in
# headless Chromium through chromedriver (pytest, Debian's python3: label `browser`; SKIP, exit 77,
# when Chromium cannot run). docs/view.md.
kuka_kdl_test(test_view view/test_cell_view.cpp view/test_cli_view.cpp)
# A third-party arm with its real visual meshes (tests/data/third_party/view, written and sha256-checked by
# tools/scripts/write_view_corpus.py): the committed files are exactly what the script writes.
add_test(NAME view.corpus_up_to_date
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/scripts/write_view_corpus.py --check)
set_tests_properties(view.corpus_up_to_date PROPERTIES LABELS static)
find_program(KUKA_KDL_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT KUKA_KDL_DEBIAN_PYTHON3)
  find_program(KUKA_KDL_DEBIAN_PYTHON3 python3)
endif()
add_test(NAME view.browser
  COMMAND ${KUKA_KDL_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view/run_browser_tests.py
    ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_browser.py)
set_tests_properties(view.browser PROPERTIES
  LABELS browser
  SKIP_RETURN_CODE 77
  TIMEOUT 600
  ENVIRONMENT "KUKA_KDL_CLI=$<TARGET_FILE:kuka-kdl>;KUKA_KDL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")

kuka_kdl_test(test_collision collision/test_collision_model.cpp collision/test_mesh_brute_force.cpp
  collision/test_acm.cpp collision/test_acm_third_party.cpp)
