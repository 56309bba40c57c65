# A Debian package of what `cmake --install` installs, made by CPack:
#
#   cmake --preset release && cmake --build --preset release
#   cd build/release && cpack -G DEB      # -> rast_VERSION-REVISION_ARCH.deb
#   (or cpack --preset release from the source tree: CMakePresets.json)
#
# One package, rast, holds everything: the programs, the library, headers,
# CMake package, rast.pc, the manual pages, the image-test module and the
# scenes. When OSMesa is built, rast-osmesa and rast-bench are in it too and
# the package depends on libOSMesa; the exported CMake targets name every
# installed program in one set (rastTargets), so splitting the programs off
# would leave a CMake package that points at files another package may lack.
# A build configured with -DRAST_WITH_OSMESA=OFF packages without them.
# docs/install.md says the same for users.
#
# Its data files are in packaging/deb/ (see docs/install.md):
#   changelog           the Debian changelog; its newest entry must carry the
#                       package's version (checked here), installed as
#                       /usr/share/doc/rast/changelog.Debian.gz (gzip -9n)
#   lintian-overrides   tags lintian is told to accept, each explained,
#                       installed as /usr/share/lintian/overrides/rast
# The copyright file (machine-readable Debian format) is made from LICENSE.
# The test package_deb (tests/package/check_deb.sh) makes the package and
# checks its contents (dpkg-deb -c), dependencies and lintian's verdict.
#
# Dependencies come from the programs' shared libraries (dpkg-shlibdeps).
# The files only the package has are laid out at configure time in
# build/PRESET/packaging/root/usr and copied in by CPack beside what the
# install rules install (CPACK_INSTALLED_DIRECTORIES); plain `cmake
# --install` never sees them.
if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()

set(RAST_DEB_DIR ${PROJECT_SOURCE_DIR}/packaging/deb)
set(RAST_DEB_REVISION 1)
set(RAST_DEB_VERSION ${PROJECT_VERSION}-${RAST_DEB_REVISION})
set(RAST_DEB_MAINTAINER "The rast authors <maintainers@users.noreply.rast.example>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(RAST_DEB_BUILD ${PROJECT_BINARY_DIR}/packaging)
set(RAST_DEB_ROOT ${RAST_DEB_BUILD}/root${CPACK_PACKAGING_INSTALL_PREFIX})
set(RAST_DEB_DOC ${RAST_DEB_ROOT}/share/doc/rast)
file(REMOVE_RECURSE ${RAST_DEB_BUILD}/root)
file(MAKE_DIRECTORY ${RAST_DEB_DOC} ${RAST_DEB_ROOT}/share/lintian/overrides)

# The changelog's newest entry, "rast (VERSION) ...", must be this one.
file(STRINGS ${RAST_DEB_DIR}/changelog rast_deb_top LIMIT_COUNT 1)
if(NOT rast_deb_top MATCHES "^rast \\(${RAST_DEB_VERSION}\\) ")
  message(FATAL_ERROR "packaging/deb/changelog: the newest entry is '${rast_deb_top}'; "
                      "it must be for rast (${RAST_DEB_VERSION})")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${RAST_DEB_DIR}/changelog ${PROJECT_SOURCE_DIR}/LICENSE)

# changelog.Debian.gz: gzip -9n, so the same changelog gives the same bytes.
find_program(RAST_GZIP gzip)
if(RAST_GZIP)
  execute_process(COMMAND ${RAST_GZIP} -9n -c ${RAST_DEB_DIR}/changelog
                  OUTPUT_FILE ${RAST_DEB_DOC}/changelog.Debian.gz COMMAND_ERROR_IS_FATAL ANY)
else()
  message(STATUS "gzip not found: a Debian package made here has no changelog")
endif()

# copyright: LICENSE's copyright line and text in the machine-readable
# format (a license text's lines indented by one space, "." for blank lines).
file(READ ${PROJECT_SOURCE_DIR}/LICENSE rast_license)
string(REGEX MATCH "Copyright \\(c\\) ([^\n]+)" _ "${rast_license}")
set(rast_deb_copyright "${CMAKE_MATCH_1}")
if(NOT rast_deb_copyright OR NOT rast_license MATCHES "\n\nPermission is hereby")
  message(FATAL_ERROR "LICENSE: no 'Copyright (c) ...' line or license text for the package")
endif()
string(REGEX REPLACE "^.*\n\n(Permission is hereby)" "\\1" rast_license_text "${rast_license}")
string(STRIP "${rast_license_text}" rast_license_text)
string(REPLACE "\n\n" "\n.\n" rast_license_text "${rast_license_text}")
string(REPLACE "\n" "\n " rast_license_text " ${rast_license_text}")
file(WRITE ${RAST_DEB_DOC}/copyright
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: rast

Files: *
Copyright: ${rast_deb_copyright}
License: Expat
${rast_license_text}
")
configure_file(${RAST_DEB_DIR}/lintian-overrides ${RAST_DEB_ROOT}/share/lintian/overrides/rast
               COPYONLY)

set(CPACK_PACKAGE_NAME rast)
set(CPACK_PACKAGE_VENDOR "The rast authors")
set(CPACK_PACKAGE_CONTACT "${RAST_DEB_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "software rasteriser that follows the CMP502 notes")
set(CPACK_PACKAGE_DESCRIPTION
"rast draws 3D scenes, written in a small text format or read from
Wavefront OBJ files, into PNG images on the CPU, following the mathematics
of the CMP502 notes stage by stage: model transforms, viewing and
projection, clipping against the unit cube, the viewport, a z-buffer and
lighting. Every stage can be printed in the notes' own notation.
.
This package holds the rast program, rast-diff (a PNG comparison that
tolerates small edge shifts), the rast library with its headers, CMake
package, pkg-config file and a CMake function for image tests, the manual
pages and the example scenes. When built with OSMesa it also holds
rast-osmesa, which draws the same scenes through OpenGL, and the benchmark
rast-bench.")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${RAST_DEB_REVISION})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${RAST_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_INSTALLED_DIRECTORIES "${RAST_DEB_BUILD}/root;.")
set(CPACK_GENERATOR DEB)
include(CPack)
