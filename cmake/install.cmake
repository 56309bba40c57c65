# What `cmake --install` puts where (GNUInstallDirs paths under the prefix):
#
#   bin/                 rast, rast-diff; rast-osmesa and rast-bench when built
#   include/rast/        the public headers
#   lib/                 librast (static, or shared with BUILD_SHARED_LIBS=ON)
#   lib/cmake/rast/      rastConfig.cmake, rastConfigVersion.cmake, the
#                        exported targets rast::rast, rast::cli, rast::rast-diff
#                        (and rast::rast-osmesa), RastImageTest.cmake
#   lib/pkgconfig/       rast.pc
#   share/man/man1/      rast.1, rast-diff.1 (and rast-osmesa.1, rast-bench.1)
#   share/man/man5/      rast-scene.5
#   share/rast/scenes/   the scenes of scenes/ with their parts and models:
#                        examples for `rast render`, and bench/, the folder
#                        an installed rast-bench runs by default
#
# README, "Using rast from another project", shows both ways in.
include(CMakePackageConfigHelpers)

set(RAST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rast)

set_target_properties(rast_cli PROPERTIES EXPORT_NAME cli)
add_executable(rast::cli ALIAS rast_cli)
set(rast_programs rast_cli)
foreach(tool IN ITEMS rast-diff rast-osmesa rast-bench)
  if(TARGET ${tool})
    list(APPEND rast_programs ${tool})
    add_executable(rast::${tool} ALIAS ${tool})
  endif()
endforeach()

install(TARGETS rast ${rast_programs} EXPORT rastTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/rast
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT rastTargets NAMESPACE rast:: DESTINATION ${RAST_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rastConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rastConfig.cmake INSTALL_DESTINATION ${RAST_CMAKE_DIR})
# 0.x: every minor version may change the API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rastConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rastConfig.cmake
              ${PROJECT_BINARY_DIR}/rastConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/RastImageTest.cmake
              ${CMAKE_CURRENT_LIST_DIR}/RastImageTestRun.cmake
        DESTINATION ${RAST_CMAKE_DIR})

# rast.pc finds its prefix from its own folder, so the installed tree can be
# moved (or installed with --prefix elsewhere than configured). A static
# librast needs libpng, libm and the threads library at every link, so they
# are plain requirements then; a shared one carries them itself (.private).
file(RELATIVE_PATH RAST_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
if(BUILD_SHARED_LIBS)
  set(RAST_PC_REQUIRES "Requires.private: libpng")
  set(RAST_PC_LIBS "Libs: -L\${libdir} -lrast\nLibs.private: -lm -pthread")
else()
  set(RAST_PC_REQUIRES "Requires: libpng")
  set(RAST_PC_LIBS "Libs: -L\${libdir} -lrast -lm -pthread")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/rast.pc.in ${PROJECT_BINARY_DIR}/rast.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rast.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The manual pages (docs/man/), rast-osmesa's only with the program,
# compressed with gzip -9n where gzip is (as Debian's policy wants them; man
# reads them either way): the same page gives the same bytes.
set(rast_man_pages ${PROJECT_SOURCE_DIR}/docs/man/rast.1
                   ${PROJECT_SOURCE_DIR}/docs/man/rast-scene.5)
foreach(tool IN ITEMS rast-diff rast-osmesa rast-bench)
  if(TARGET ${tool})
    list(APPEND rast_man_pages ${PROJECT_SOURCE_DIR}/docs/man/${tool}.1)
  endif()
endforeach()
find_program(RAST_GZIP gzip)
if(RAST_GZIP)
  set(rast_man_built)
  foreach(page IN LISTS rast_man_pages)
    get_filename_component(name ${page} NAME)
    set(out ${PROJECT_BINARY_DIR}/man/${name})
    add_custom_command(OUTPUT ${out}.gz
      COMMAND ${CMAKE_COMMAND} -E copy ${page} ${out}
      COMMAND ${RAST_GZIP} -9nf ${out}
      DEPENDS ${page} COMMENT "Compressing the manual page ${name}" VERBATIM)
    list(APPEND rast_man_built ${out}.gz)
  endforeach()
  add_custom_target(rast_man_pages ALL DEPENDS ${rast_man_built})
  set(rast_man_pages ${rast_man_built})
endif()
# Each page goes to the section its name ends in (rast.1 to man1,
# rast-scene.5 to man5).
foreach(page IN LISTS rast_man_pages)
  string(REGEX REPLACE "^.*\\.([0-9])(\\.gz)?$" "\\1" section ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
endforeach()

# The scenes, with what they include and read (parts/, models/), keep their
# folder layout: bench/*.scene reach ../models/. tools/rast-bench finds
# bench/ here from its own folder.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rast/scenes
        FILES_MATCHING PATTERN "*.scene" PATTERN "*.obj" PATTERN "*.mtl")
