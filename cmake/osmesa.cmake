# Which OSMesa-based programs and tests this build has (RAST_WITH_OSMESA).
#
#   AUTO  (default) use OSMesa when pkg-config finds it; without it, warn and
#         build everything else
#   ON    OSMesa is required: configuring without it is an error
#   OFF   never look for it
#
# Sets RAST_HAVE_OSMESA (TRUE or FALSE) and, when TRUE, the imported target
# PkgConfig::OSMESA. The core library never links OSMesa: only rast-osmesa,
# rast-osmesa-probe, rast-bench and their tests do.
#
# Also says what RAST_BUILD_TOOLS=OFF leaves out: rast-diff stays whenever
# the tests are built, because the image tests judge with it.

set(RAST_WITH_OSMESA AUTO CACHE STRING
    "Build the OSMesa reference tools and their tests: AUTO (when found), ON (required), OFF")
set_property(CACHE RAST_WITH_OSMESA PROPERTY STRINGS AUTO ON OFF)

string(TOUPPER "${RAST_WITH_OSMESA}" rast_osmesa_mode)
if(NOT rast_osmesa_mode MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR
    "RAST_WITH_OSMESA is '${RAST_WITH_OSMESA}': it must be AUTO, ON or OFF")
endif()

# What depends on OSMesa, for the messages below.
set(RAST_OSMESA_LEFT_OUT
  "  programs: rast-osmesa, rast-osmesa-probe, rast-bench\n"
  "  tests:    tests/osmesa: osmesa_* (the reference renderer, GL's matrices, the llvmpipe probes)\n"
  "            tests/compare: compare_* (every scene drawn by rast and by OSMesa)\n"
  "            tests/bench: rast-bench's bench_* tests (bench_parse_* stay: they are rast's)")
string(JOIN "" RAST_OSMESA_LEFT_OUT ${RAST_OSMESA_LEFT_OUT})

set(RAST_HAVE_OSMESA FALSE)
if(rast_osmesa_mode STREQUAL "OFF")
  message(STATUS "OSMesa: off (RAST_WITH_OSMESA=OFF); left out:\n${RAST_OSMESA_LEFT_OUT}")
else()
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(RAST_HAVE_OSMESA TRUE)
    message(STATUS "OSMesa: ${OSMESA_VERSION} (rast-osmesa, rast-bench and their tests are built)")
  elseif(rast_osmesa_mode STREQUAL "ON")
    message(FATAL_ERROR
      "RAST_WITH_OSMESA=ON, but pkg-config finds no 'osmesa' package. Install OSMesa's "
      "development files (on Debian and Ubuntu: apt-get install libosmesa6-dev), or "
      "configure with -DRAST_WITH_OSMESA=OFF to build without the OSMesa tools and tests.")
  else()
    message(WARNING
      "OSMesa not found (pkg-config osmesa; on Debian: libosmesa6-dev), so "
      "RAST_WITH_OSMESA=AUTO builds without it; left out:\n${RAST_OSMESA_LEFT_OUT}")
  endif()
endif()

if(NOT RAST_BUILD_TOOLS)
  if(RAST_BUILD_TESTS)
    message(STATUS "RAST_BUILD_TOOLS=OFF: rast-osmesa, rast-bench and meshgen are not built, "
                   "nor their tests; rast-diff is, for the image tests")
  else()
    message(STATUS "RAST_BUILD_TOOLS=OFF and RAST_BUILD_TESTS=OFF: no tool is built, not "
                   "even rast-diff")
  endif()
endif()
