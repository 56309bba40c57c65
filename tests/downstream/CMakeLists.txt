# A tiny project that uses rast the ways README ("Using rast from another
# project") describes; tests/downstream/suite.cmake builds it each way:
#
#   -DRAST_USE=package    find_package(rast) against an installed copy
#                         (CMAKE_PREFIX_PATH names its prefix)
#   -DRAST_USE=pkgconfig  compile and link flags from
#                         `pkg-config --cflags --libs rast`; the image-test
#                         module from the folder rast.pc names (cmakedir)
#   -DRAST_USE=subdir     add_subdirectory of rast's source tree (RAST_SOURCE)
#
# Each way builds render_default (rast's default scene through the library)
# and the image test downstream_default, which compares its picture with
# default.png through rast_add_image_test.
cmake_minimum_required(VERSION 3.25)
project(rast_downstream LANGUAGES C)
enable_testing()

set(RAST_USE package CACHE STRING "How to find rast: package, pkgconfig or subdir")
add_executable(render_default render_default.c)

if(RAST_USE STREQUAL "package")
  find_package(rast 0.1 REQUIRED CONFIG)
  target_link_libraries(render_default PRIVATE rast::rast)
elseif(RAST_USE STREQUAL "pkgconfig")
  find_package(PkgConfig REQUIRED)
  foreach(what IN ITEMS cflags libs)
    execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --${what} rast
                    OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    separate_arguments(rast_${what} UNIX_COMMAND "${flags}")
  endforeach()
  target_compile_options(render_default PRIVATE ${rast_cflags})
  target_link_libraries(render_default PRIVATE ${rast_libs})
  execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --variable=cmakedir rast
                  OUTPUT_VARIABLE rast_cmakedir OUTPUT_STRIP_TRAILING_WHITESPACE
                  COMMAND_ERROR_IS_FATAL ANY)
  include(${rast_cmakedir}/RastImageTest.cmake)
elseif(RAST_USE STREQUAL "subdir")
  set(RAST_WITH_OSMESA OFF CACHE STRING "")
  add_subdirectory(${RAST_SOURCE} rast)
  target_link_libraries(render_default PRIVATE rast::rast)
else()
  message(FATAL_ERROR "RAST_USE is '${RAST_USE}': package, pkgconfig or subdir")
endif()

rast_add_image_test(NAME downstream_default
  COMMAND render_default ${CMAKE_CURRENT_BINARY_DIR}/default.png
  OUTPUT default.png REFERENCE default.png TOLERANCE 0 RADIUS 0)
