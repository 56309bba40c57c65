cmake_minimum_required(VERSION 3.25)
project(rast VERSION 0.1.0 DESCRIPTION "A software rasteriser that follows the CMP502 notes" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program lands in build/PRESET/bin: rast, the tools, the examples, the tests.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Inside another project (add_subdirectory) the build type is that project's.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAST_WERROR "Treat compiler warnings as errors" ON)
option(RAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAST_SANITIZE_THREAD "Build with ThreadSanitizer (not with RAST_SANITIZE)" OFF)
# Inside another project only the library and the tools are built by default.
option(RAST_BUILD_TESTS "Build the cmocka test suite" ${PROJECT_IS_TOP_LEVEL})
option(BUILD_SHARED_LIBS "Build librast as a shared library (only its public API exported)" OFF)
# rast-diff is built whenever the tests are, even with RAST_BUILD_TOOLS=OFF.
option(RAST_BUILD_TOOLS "Build tools/ (rast-osmesa, rast-bench, meshgen; rast-diff)" ON)

include(GNUInstallDirs)
include(cmake/warnings.cmake)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_library(MATH_LIBRARY m REQUIRED)
find_package(Threads REQUIRED) # the renderer's workers; pthread_sigmask for the PNG writer
# RAST_WITH_OSMESA=AUTO|ON|OFF -> RAST_HAVE_OSMESA (cmake/osmesa.cmake).
include(cmake/osmesa.cmake)

# The library: every module the command line, the tools and the tests share.
# Each folder of src/ is one layer of the pipeline (see docs/architecture.md).
file(GLOB RAST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/math/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pipeline/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/notation/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/image/*.c)
# librast is built from these sources once for installing (rast, static or
# shared by BUILD_SHARED_LIBS) and, when that is shared, once more as a static
# library for the programs and tests of this tree, which use private modules
# of src/ too. The public library exports only what include/rast/ declares:
# the sources are compiled with hidden visibility and the public headers mark
# their declarations visible (rast/api.h).
function(rast_library_target target type)
  add_library(${target} ${type} ${RAST_SOURCES})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(${target} PRIVATE
    RAST_VERSION_STRING="${PROJECT_VERSION}"
    _POSIX_C_SOURCE=200809L)
  target_link_libraries(${target} PRIVATE PkgConfig::PNG m Threads::Threads)
  set_target_properties(${target} PROPERTIES C_VISIBILITY_PRESET hidden)
  rast_set_warnings(${target})
  # The block kernels must give the same bytes on every path: no fused
  # multiply-adds, and AVX2 only in its own file, chosen at run time.
  target_compile_options(${target} PRIVATE -ffp-contract=off)
endfunction()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(src/pipeline/block_avx2.c src/pipeline/line_avx2.c
                              PROPERTIES COMPILE_OPTIONS -mavx2)
endif()

rast_library_target(rast "")
add_library(rast::rast ALIAS rast)
set_target_properties(rast PROPERTIES VERSION ${PROJECT_VERSION}
                                      SOVERSION ${PROJECT_VERSION_MAJOR})
if(BUILD_SHARED_LIBS)
  rast_library_target(rast_static STATIC)
  set(rast_in_tree rast_static)
else()
  set(rast_in_tree rast)
endif()
include(cmake/lto.cmake)
rast_lto_library(${rast_in_tree})

# What this tree's programs and tests link: the whole library, its
# dependencies, and the definitions the sources of src/ expect.
add_library(rast_internal INTERFACE)
target_link_libraries(rast_internal INTERFACE ${rast_in_tree} PkgConfig::PNG
                      ${MATH_LIBRARY} Threads::Threads)
target_compile_definitions(rast_internal INTERFACE
  RAST_VERSION_STRING="${PROJECT_VERSION}"
  _POSIX_C_SOURCE=200809L)

# Command-line pieces the programs share (rast, rast-osmesa, rast-bench,
# rast-diff).
add_library(rast_args STATIC src/args/args.c src/args/outputs.c src/args/picture.c
  src/args/picture_scene.c)
target_include_directories(rast_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rast_args PUBLIC rast_internal)
rast_set_warnings(rast_args)

add_executable(rast_cli src/cli/main.c)
file(GLOB RAST_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.c)
target_sources(rast_cli PRIVATE ${RAST_CLI_SOURCES})
set_target_properties(rast_cli PROPERTIES OUTPUT_NAME rast)
rast_lto_program(rast_cli)
target_link_libraries(rast_cli PRIVATE rast_internal rast_args)
rast_set_warnings(rast_cli)

add_subdirectory(examples)
# rast_add_image_test (cmake/RastImageTest.cmake), for this tree and, installed,
# for other projects.
include(cmake/RastImageTest.cmake)

if(RAST_BUILD_TOOLS OR RAST_BUILD_TESTS)
  add_subdirectory(tools)
endif()

include(cmake/install.cmake)
# cpack -G DEB: a Debian package of what that installs (cmake/Packaging.cmake).
include(cmake/Packaging.cmake)

if(RAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
