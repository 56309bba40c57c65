# rast in another project: the project of this folder (CMakeLists.txt,
# render_default.c, default.png) built three ways against rast, each running
# its image test (rast_add_image_test) on render_default's picture:
#
#   downstream_install    cmake --install of this build tree into a
#                         temporary prefix (fixture setup for the next two)
#   downstream_package    find_package(rast) against that prefix
#   downstream_pkgconfig  pkg-config --cflags --libs rast against it
#   downstream_bench      rast-bench with no SCENE: the installed one runs the
#                         scenes installed beside it, also when the prefix
#                         is copied elsewhere; the build tree's, the
#                         source tree's (with OSMesa only)
#   downstream_subdir     add_subdirectory of the source tree, without OSMesa
#                         and with a shared librast (BUILD_SHARED_LIBS=ON):
#                         also checks its SONAME and that it exports only
#                         rast_* symbols. A build of the library twice over:
#                         about a minute on two idle cores.
#
# Labelled `config` (and downstream_subdir `slow`), like tests/config.
set(DS_SH ${CMAKE_CURRENT_LIST_DIR}/run.sh)
set(DS_DIR ${CMAKE_BINARY_DIR}/tests/downstream-builds)
set(DS_ARGS -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
# A sanitized librast needs its runtime in every program that links it.
if(RAST_SANITIZE)
  list(APPEND DS_ARGS "-DCMAKE_C_FLAGS=-fsanitize=address,undefined")
elseif(RAST_SANITIZE_THREAD)
  list(APPEND DS_ARGS "-DCMAKE_C_FLAGS=-fsanitize=thread")
endif()

add_test(NAME downstream_install COMMAND bash ${DS_SH} install ${CMAKE_BINARY_DIR} ${DS_DIR}/prefix)
# cpack installs this build tree too (tests/package): one at a time.
set_tests_properties(downstream_install PROPERTIES LABELS config FIXTURES_SETUP rast_installed
  RESOURCE_LOCK rast_build_install)
foreach(way IN ITEMS package pkgconfig)
  add_test(NAME downstream_${way}
    COMMAND bash ${DS_SH} ${way} ${DS_DIR}/prefix ${DS_DIR}/${way} ${DS_ARGS})
  set_tests_properties(downstream_${way} PROPERTIES LABELS config TIMEOUT 300
    FIXTURES_REQUIRED rast_installed)
endforeach()
if(TARGET rast-bench)
  add_test(NAME downstream_bench
    COMMAND bash ${DS_SH} bench ${DS_DIR}/prefix ${DS_DIR}/bench ${CMAKE_BINARY_DIR}
            ${PROJECT_SOURCE_DIR})
  # rast-bench keeps some of Mesa's memory until exit (tests/bench).
  set_tests_properties(downstream_bench PROPERTIES LABELS config TIMEOUT 300
    FIXTURES_REQUIRED rast_installed ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/bench/lsan.supp:print_suppressions=0")
endif()
add_test(NAME downstream_subdir
  COMMAND bash ${DS_SH} subdir ${PROJECT_SOURCE_DIR} ${DS_DIR}/subdir ${DS_ARGS}
    -DRAST_WITH_OSMESA=OFF -DBUILD_SHARED_LIBS=ON -DRAST_WERROR=${RAST_WERROR})
set_tests_properties(downstream_subdir PROPERTIES LABELS "config;slow" TIMEOUT 900 COST 5000)
