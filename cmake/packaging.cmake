# Debian packages with CPack (`cpack -G DEB` in the build tree; docs/install.md): one package per install
# component, installed under /usr, their Depends from dpkg-shlibdeps plus the packages between them.
#   libkuka-kdlX.Y      runtime      the shared library (the package name follows its SONAME)
#   libkuka-kdl-dev     development  headers, CMake config, the .so link
#   kuka-kdl-data       data         the models, the paper's weld program, the documentation
#   kuka-kdl            cli          the command-line tool and its plot scripts
#   python3-kuka-kdl    python       the Python package in Debian's dist-packages
# The three component (a copy of three.js) is left out: the packages depend on Debian's libjs-three.
set(_soversion ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kuka-kdl)
set(CPACK_PACKAGE_VENDOR "kuka_kdl developers")
set(CPACK_PACKAGE_CONTACT "kuka_kdl developers <kuka_kdl@example.org>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "KUKA KR 16 KS and KR 6 kinematics and dynamics on orocos KDL")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://www.orocos.org/kdl")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Installed with DESTDIR: the install rules see the real prefix /usr (python/ asks the interpreter where
# its packages go under it).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps finds our own library in the build tree (it is not installed on the build machine).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR})
set(CPACK_COMPONENTS_ALL runtime development data cli)
if(KUKA_KDL_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()

# Descriptions: a summary line, then lines of at most 80 columns.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME libkuka-kdl${_soversion})
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
# ldconfig by trigger (what lintian asks for), not by maintainer scripts.
file(WRITE ${PROJECT_BINARY_DIR}/deb/runtime/triggers "activate-noawait ldconfig\n")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/deb/runtime/triggers)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "KUKA KR 16 KS and KR 6 on orocos KDL - shared library
 Closed-form inverse kinematics as KDL::ChainIkSolverPos solvers, a urdfdom to
 KDL loader that builds what kdl_parser builds without ROS, Lagrange-Euler
 dynamics checked against KDL's Newton-Euler, KUKA's XYZABC and Status/Turn
 conventions, and a URDF validator.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME libkuka-kdl-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "liborocos-kdl-dev, libeigen3-dev, liburdfdom-dev")
set(CPACK_COMPONENT_DEVELOPMENT_DEPENDS runtime data)
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "KUKA KR 16 KS and KR 6 on orocos KDL - development files
 The headers and the CMake package (find_package(kuka_kdl), the target
 kuka_kdl::kuka_kdl) of the kuka_kdl library: models, closed-form inverse
 kinematics, dynamics and validation for KDL chains.")

set(CPACK_DEBIAN_DATA_PACKAGE_NAME kuka-kdl-data)
set(CPACK_DEBIAN_DATA_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_DATA_DESCRIPTION "KUKA KR 16 KS and KR 6 on orocos KDL - models and documentation
 The URDF models of the KUKA KR 16 KS and KR 6 with inertias derived from
 declared solid models, the welding paper's 11-point program, and the
 kuka_kdl documentation.")

set(CPACK_DEBIAN_CLI_PACKAGE_NAME kuka-kdl)
set(CPACK_DEBIAN_CLI_PACKAGE_DEPENDS "libjs-three")
set(CPACK_DEBIAN_CLI_PACKAGE_RECOMMENDS "python3, python3-matplotlib")
set(CPACK_COMPONENT_CLI_DEPENDS runtime data)
set(CPACK_DEBIAN_CLI_DESCRIPTION "KUKA KR 16 KS and KR 6 on orocos KDL - command-line tool
 kuka-kdl: forward and inverse kinematics (all branches, KUKA Status and Turn,
 batches), dynamics, URDF validation, inertias from solid models, the welding
 job with KRL export, reachability maps and a self-contained 3-D view.")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-kuka-kdl)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
if(KUKA_KDL_PYTHON)
  math(EXPR _next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "python3-numpy, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_next_minor})")
endif()
set(CPACK_COMPONENT_PYTHON_DEPENDS runtime)
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "KUKA KR 16 KS and KR 6 on orocos KDL - Python 3 package
 The kuka_kdl library from Python and numpy: models, kinematics on stacks of
 joint values and targets, the closed-form IK in bulk, dynamics, validation,
 the weld job and reachability maps.")

# Each package's /usr/share/doc/<package>/copyright and changelog.gz: cmake/deb_prebuild.cmake, on the
# staged files. (The packages are native: their version is the project's, with no Debian revision.)
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/deb_prebuild.cmake)
set(CPACK_KUKA_KDL_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
include(CPack)
