# The Python package kuka_kdl (pybind11 from Debian): the extension module _kuka_kdl and the pure-Python
# package around it, assembled in the build tree at build/python/kuka_kdl/ (importable with
# PYTHONPATH=build/python) and installed where Debian's /usr/bin/python3 finds it.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(KUKA_KDL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/kuka_kdl)

pybind11_add_module(_kuka_kdl MODULE
  src/module.cpp
  src/arrays.cpp
  src/py_model.cpp
  src/py_conventions.cpp
  src/py_ik.cpp
  src/py_ik_batch.cpp
  src/py_ik_plugins.cpp
  src/py_dynamics.cpp
  src/py_validation.cpp
  src/py_task.cpp
  src/py_reach.cpp
  src/py_trajectory.cpp
)
target_link_libraries(_kuka_kdl PRIVATE kuka_kdl)
target_compile_options(_kuka_kdl PRIVATE -Wall -Wextra)
target_compile_definitions(_kuka_kdl PRIVATE KUKA_KDL_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(_kuka_kdl PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${KUKA_KDL_PYTHON_PACKAGE_DIR}
  # Build tree: the library next door; installed: the library directory, found relative to the package.
  BUILD_RPATH $<TARGET_FILE_DIR:kuka_kdl>)

# The pure-Python files and the two models, copied into the package folder at build time.
set(_py_sources __init__.py __init__.pyi _kuka_kdl.pyi py.typed
  dynamics.py dynamics.pyi validation.py validation.pyi weld.py weld.pyi
  reach.py reach.pyi trajectory.py trajectory.pyi)
set(_py_outputs "")
foreach(_f ${_py_sources})
  add_custom_command(OUTPUT ${KUKA_KDL_PYTHON_PACKAGE_DIR}/${_f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/kuka_kdl/${_f} ${KUKA_KDL_PYTHON_PACKAGE_DIR}/${_f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kuka_kdl/${_f})
  list(APPEND _py_outputs ${KUKA_KDL_PYTHON_PACKAGE_DIR}/${_f})
endforeach()
foreach(_m kr16ks kr6)
  add_custom_command(OUTPUT ${KUKA_KDL_PYTHON_PACKAGE_DIR}/urdf/${_m}.urdf
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/urdf/${_m}.urdf ${KUKA_KDL_PYTHON_PACKAGE_DIR}/urdf/${_m}.urdf
    DEPENDS ${PROJECT_SOURCE_DIR}/urdf/${_m}.urdf)
  list(APPEND _py_outputs ${KUKA_KDL_PYTHON_PACKAGE_DIR}/urdf/${_m}.urdf)
endforeach()
add_custom_target(kuka_kdl_python ALL DEPENDS ${_py_outputs} _kuka_kdl)

# Installed: <prefix>/lib/python3/dist-packages for prefix /usr (Debian's packages), else
# <prefix>/lib/python3.X/dist-packages (Debian's python3 has /usr/local/lib/python3.X/dist-packages on sys.path).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_site lib/python3/dist-packages)
else()
  set(_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(KUKA_KDL_PYTHON_INSTALL_DIR ${_site} CACHE STRING
  "Where the Python package kuka_kdl is installed (relative to CMAKE_INSTALL_PREFIX)")
# (The directory is chosen when CMake configures: `cmake --install --prefix P` later keeps it relative.)
if(IS_ABSOLUTE "${KUKA_KDL_PYTHON_INSTALL_DIR}")
  set(_py_dir "${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl")
else()
  set(_py_dir "${CMAKE_INSTALL_PREFIX}/${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl")
endif()
file(RELATIVE_PATH _to_libdir "${_py_dir}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(_kuka_kdl PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_libdir}")
install(TARGETS _kuka_kdl LIBRARY DESTINATION ${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl)
foreach(_f ${_py_sources})
  install(FILES kuka_kdl/${_f} DESTINATION ${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/urdf/kr16ks.urdf ${PROJECT_SOURCE_DIR}/urdf/kr6.urdf
  DESTINATION ${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl/urdf)
