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
  src/py_weld.cpp
  src/py_reach.cpp
  src/py_trajectory.cpp
  src/py_collision.cpp
)
target_link_libraries(_kuka_kdl PRIVATE kuka_kdl)
target_compile_options(_kuka_kdl PRIVATE -Wall -Wextra)
set_target_properties(_kuka_kdl PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${KUKA_KDL_PYTHON_PACKAGE_DIR}
  # Build tree: the library next door; installed: the library directory, found relative to the package.
  BUILD_RPATH $<TARGET_FILE_DIR:kuka_kdl>)

# The pure-Python files and the two models, copied into the package folder at build time.
set(_py_sources __init__.py __init__.pyi _kuka_kdl.pyi py.typed
  dynamics.py dynamics.pyi validation.py validation.pyi weld.py weld.pyi
  reach.py reach.pyi trajectory.py trajectory.pyi collision.py collision.pyi _report.py)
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

# ---------------------------------------------------------------- installed
# The package is installed in component "python". Where it goes is decided when `cmake --install` runs, for
# the prefix used then (`cmake --install build --prefix P`, CPack's /usr): python/install_helper.py asks
# the interpreter (Python3_EXECUTABLE) where it looks for packages under that prefix (Debian: /usr ->
# lib/python3/dist-packages, /usr/local -> lib/python3.X/dist-packages; any other prefix: what a venv
# there would search, lib/python3.X/site-packages). The directory chosen (relative to the prefix) is
# written to <prefix>/${CMAKE_INSTALL_DATADIR}/kuka_kdl/python-site-dir. A kuka_kdl-<version>.dist-info
# (METADATA, INSTALLER, top_level.txt, RECORD) goes beside the package, for importlib.metadata and pip.
# KUKA_KDL_PYTHON_WHEEL (setup.py, the wheel): the package at the top of the prefix, with the library
# inside it, the module's RUNPATH $ORIGIN; no dist-info (setuptools writes the wheel's).
# (A build tree configured before 0.5 holds the directory its configure chose, under the old help text:
# that value goes, the choice moves to install time.)
get_property(_help CACHE KUKA_KDL_PYTHON_INSTALL_DIR PROPERTY HELPSTRING)
if(_help STREQUAL "Where the Python package kuka_kdl is installed (relative to CMAKE_INSTALL_PREFIX)")
  unset(KUKA_KDL_PYTHON_INSTALL_DIR CACHE)
endif()
set(KUKA_KDL_PYTHON_INSTALL_DIR "" CACHE STRING
  "Where the Python package kuka_kdl is installed, relative to the prefix or absolute (empty: ask Python3_EXECUTABLE when installing)")
option(KUKA_KDL_PYTHON_WHEEL "Install the Python package alone, as a wheel's contents (setup.py)" OFF)
set(_helper ${PROJECT_SOURCE_DIR}/python/install_helper.py)
set(KUKA_KDL_PYTHON_METADATA ${PROJECT_BINARY_DIR}/python/METADATA)
execute_process(COMMAND ${Python3_EXECUTABLE} ${_helper} metadata ${PROJECT_SOURCE_DIR} ${KUKA_KDL_PYTHON_METADATA}
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "python/install_helper.py could not write the package's METADATA from pyproject.toml")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/pyproject.toml ${_helper})

if(KUKA_KDL_PYTHON_WHEEL)
  set(_dest kuka_kdl)
  set_target_properties(_kuka_kdl PROPERTIES INSTALL_RPATH "$ORIGIN")
  # The library under its soname (one file, no symlinks: a wheel holds none).
  install(CODE "file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/kuka_kdl\" TYPE FILE
                     FILES \"$<TARGET_FILE:kuka_kdl>\" RENAME \"$<TARGET_SONAME_FILE_NAME:kuka_kdl>\"
                     PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)"
          COMPONENT python)
elseif(IS_ABSOLUTE "${KUKA_KDL_PYTHON_INSTALL_DIR}")
  set(_dest ${KUKA_KDL_PYTHON_INSTALL_DIR}/kuka_kdl)
  file(RELATIVE_PATH _to_libdir "${_dest}" "${CMAKE_INSTALL_FULL_LIBDIR}")
  set_target_properties(_kuka_kdl PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_libdir}")
  install(CODE "set(_kuka_kdl_site \"${KUKA_KDL_PYTHON_INSTALL_DIR}\")" COMPONENT python)
else()
  # The site directory, relative to the prefix: the RUNPATH from the package to the library directory is
  # computed now from the one of the configured prefix, and checked at install time against the one of
  # the prefix used then (on Debian all are three levels below the prefix, so one RUNPATH fits all).
  if(KUKA_KDL_PYTHON_INSTALL_DIR STREQUAL "")
    execute_process(COMMAND ${Python3_EXECUTABLE} ${_helper} site-dir ${CMAKE_INSTALL_PREFIX}
      OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR _site STREQUAL "")
      message(FATAL_ERROR "${Python3_EXECUTABLE} could not say where it looks for packages under ${CMAKE_INSTALL_PREFIX}")
    endif()
  else()
    set(_site ${KUKA_KDL_PYTHON_INSTALL_DIR})
  endif()
  file(RELATIVE_PATH _to_libdir "/_/${_site}/kuka_kdl" "/_/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(_kuka_kdl PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_libdir}")
  set(_dest "\${_kuka_kdl_site}/kuka_kdl")  # expanded when installing
  if(KUKA_KDL_PYTHON_INSTALL_DIR STREQUAL "")
    set(_ask "execute_process(COMMAND \"${Python3_EXECUTABLE}\" \"${_helper}\" site-dir \"\${CMAKE_INSTALL_PREFIX}\"
                OUTPUT_VARIABLE _kuka_kdl_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
              if(NOT _rc EQUAL 0 OR _kuka_kdl_site STREQUAL \"\")
                message(FATAL_ERROR \"${Python3_EXECUTABLE} could not say where it looks for packages under \${CMAKE_INSTALL_PREFIX}\")
              endif()")
  else()
    set(_ask "set(_kuka_kdl_site \"${KUKA_KDL_PYTHON_INSTALL_DIR}\")")
  endif()
  install(CODE "${_ask}
    file(RELATIVE_PATH _rel \"/_/\${_kuka_kdl_site}/kuka_kdl\" \"/_/${CMAKE_INSTALL_LIBDIR}\")
    if(NOT _rel STREQUAL \"${_to_libdir}\")
      message(FATAL_ERROR \"kuka_kdl: the Python package would go to \${CMAKE_INSTALL_PREFIX}/\${_kuka_kdl_site}, where \"
        \"the module's RUNPATH ($ORIGIN/${_to_libdir}, made for ${_site}) does not reach ${CMAKE_INSTALL_LIBDIR}: \"
        \"configure with -DCMAKE_INSTALL_PREFIX=\${CMAKE_INSTALL_PREFIX} or -DKUKA_KDL_PYTHON_INSTALL_DIR=...\")
    endif()
    message(STATUS \"kuka_kdl: the Python package goes to \${CMAKE_INSTALL_PREFIX}/\${_kuka_kdl_site}\")
    file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/kuka_kdl/python-site-dir\" \"\${_kuka_kdl_site}\\n\")
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/kuka_kdl/python-site-dir\")"
    COMPONENT python)
endif()

install(TARGETS _kuka_kdl LIBRARY DESTINATION ${_dest} COMPONENT python)
foreach(_f ${_py_sources})
  install(FILES kuka_kdl/${_f} DESTINATION ${_dest} COMPONENT python)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/urdf/kr16ks.urdf ${PROJECT_SOURCE_DIR}/urdf/kr6.urdf
  DESTINATION ${_dest}/urdf COMPONENT python)
if(NOT KUKA_KDL_PYTHON_WHEEL)
  # Last: the dist-info, its RECORD over what was installed above.
  install(CODE "if(IS_ABSOLUTE \"\${_kuka_kdl_site}\")
      set(_site_full \"\$ENV{DESTDIR}\${_kuka_kdl_site}\")
    else()
      set(_site_full \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${_kuka_kdl_site}\")
    endif()
    execute_process(COMMAND \"${Python3_EXECUTABLE}\" \"${_helper}\" dist-info \"\${_site_full}\" \"${KUKA_KDL_PYTHON_METADATA}\" cmake
      OUTPUT_VARIABLE _written OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR \"kuka_kdl: could not write the dist-info in \${_site_full}\")
    endif()
    string(REPLACE \"\\n\" \";\" _written \"\${_written}\")
    foreach(_w IN LISTS _written)
      message(STATUS \"Installing: \${_w}\")
      string(LENGTH \"\$ENV{DESTDIR}\" _n)
      string(SUBSTRING \"\${_w}\" \${_n} -1 _w)
      list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${_w}\")
    endforeach()"
    COMPONENT python)
endif()
