# The Debian package (cmake/Packaging.cmake): package_deb runs `cpack -G DEB`
# in this build tree, as docs/install.md tells users to, and checks the
# package's contents with dpkg-deb -c and the package with lintian
# (check_deb.sh). Labelled `package`, and `config` as downstream_install
# is: it installs this build tree again (and cpack may configure it again),
# so the builds of tests/config, which leave out `config`, do not repeat
# it. Made only for a Release build without sanitizers (the package of a
# sanitized build means nothing), with a static librast (the package's
# layout), and where dpkg-deb, dpkg-shlibdeps and lintian are (Debian:
# dpkg-dev, lintian).
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR RAST_SANITIZE OR RAST_SANITIZE_THREAD
   OR BUILD_SHARED_LIBS)
  return()
endif()
find_program(RAST_DPKG_DEB dpkg-deb)
find_program(RAST_DPKG_SHLIBDEPS dpkg-shlibdeps)
find_program(RAST_LINTIAN lintian)
foreach(tool IN ITEMS RAST_DPKG_DEB RAST_DPKG_SHLIBDEPS RAST_LINTIAN)
  if(NOT ${tool})
    message(STATUS "${tool} not found (Debian: dpkg-dev, lintian): the test package_deb is not made")
    return()
  endif()
endforeach()

# The files of the programs built only with OSMesa.
set(PACKAGE_EXTRA)
foreach(tool IN ITEMS rast-osmesa rast-bench)
  if(TARGET ${tool})
    list(APPEND PACKAGE_EXTRA usr/bin/${tool})
  endif()
endforeach()
if(TARGET rast-osmesa)
  list(APPEND PACKAGE_EXTRA usr/share/man/man1/rast-osmesa.1.gz)
endif()
if(TARGET rast-bench)
  list(APPEND PACKAGE_EXTRA usr/share/man/man1/rast-bench.1.gz)
endif()

add_test(NAME package_deb
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${PACKAGE_EXTRA})
# cpack installs this build tree as downstream_install does: one at a time.
set_tests_properties(package_deb PROPERTIES LABELS "package;config" TIMEOUT 600
  RESOURCE_LOCK rast_build_install)
