# CPack pre-build script (cmake/packaging.cmake), run on the staged files of every package before they
# are packed: each package gets /usr/share/doc/<package>/copyright (the licence) and changelog.gz, a
# Debian changelog (the format dpkg-parsechangelog reads) whose entry points at CHANGELOG.md, compressed
# as Debian wants it (gzip -9n: no name or time stamp). The entry's date is $SOURCE_DATE_EPOCH's when set.
find_program(_gzip gzip REQUIRED)
string(TIMESTAMP _date "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(_changelog "${CPACK_TEMPORARY_DIRECTORY}/changelog.Debian")
file(WRITE "${_changelog}" "kuka-kdl (${CPACK_PACKAGE_VERSION}) unstable; urgency=medium

  * kuka_kdl ${CPACK_PACKAGE_VERSION}. What changed in this and every earlier version:
    /usr/share/doc/kuka_kdl/CHANGELOG.md (package kuka-kdl-data).

 -- ${CPACK_PACKAGE_CONTACT}  ${_date}
")
foreach(_component IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER "${_component}" _upper)
  set(_package "${CPACK_DEBIAN_${_upper}_PACKAGE_NAME}")
  set(_doc "${CPACK_TEMPORARY_DIRECTORY}/${_component}${CPACK_PACKAGING_INSTALL_PREFIX}/share/doc/${_package}")
  file(MAKE_DIRECTORY "${_doc}")
  configure_file("${CPACK_KUKA_KDL_LICENSE}" "${_doc}/copyright" COPYONLY)
  execute_process(COMMAND "${_gzip}" -9n -c "${_changelog}" OUTPUT_FILE "${_doc}/changelog.gz"
                  RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "deb_prebuild: gzip of ${_changelog} failed (${_rc})")
  endif()
  file(CHMOD "${_doc}/copyright" "${_doc}/changelog.gz" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endforeach()
