# Tests of the build's own options (cmake/osmesa.cmake, README "Building by
# hand"): each configures the project again in a folder of its own under
# tests/config-builds/ and checks what configure said and which tests it
# made. All are labelled `config`.
#
#   config_osmesa_off           -DRAST_WITH_OSMESA=OFF: configures, says what is
#                               left out, makes no OSMesa test, keeps the rest
#   config_osmesa_auto_missing  AUTO on a machine without OSMesa (pkg-config
#                               shown every package but osmesa.pc): a warning
#                               and the same list
#   config_osmesa_on_missing    ON there: a configure error naming libosmesa6-dev
#   config_osmesa_bad_value     a value other than AUTO, ON, OFF is an error
#   config_tools_off            RAST_BUILD_TOOLS=OFF keeps rast-diff's tests
#   config_osmesa_off_build     (also labelled `slow`: a whole second build,
#                               about a minute on two idle cores, two to three
#                               beside the rest of the suite) builds the
#                               OSMesa-free configuration and runs its tests
set(CONFIG_SH ${CMAKE_CURRENT_LIST_DIR}/configure.sh)
set(CONFIG_DIR ${CMAKE_BINARY_DIR}/tests/config-builds)
set(CONFIG_ARGS -DCMAKE_BUILD_TYPE=Release -DRAST_WERROR=${RAST_WERROR}
                -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
set(OSMESA_TESTS "osmesa_|compare_|bench_(text|json|usage|scene|gl)")
set(LEFT_OUT "programs: rast-osmesa, rast-osmesa-probe, rast-bench")

function(config_test name)
  add_test(NAME config_${name} COMMAND bash ${CONFIG_SH} ${ARGN})
  set_tests_properties(config_${name} PROPERTIES LABELS config TIMEOUT 120)
endfunction()

config_test(osmesa_off
  --says "OSMesa: off \\(RAST_WITH_OSMESA=OFF\\). left out:" --says "${LEFT_OUT}"
  --says "tests/osmesa: osmesa_\\*" --says "tests/compare: compare_\\*"
  --tests-lack "${OSMESA_TESTS}"
  --tests-have "diff_cli_identical_files" --tests-have "render_default"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/osmesa-off ${CONFIG_ARGS} -DRAST_WITH_OSMESA=OFF)
config_test(osmesa_auto_missing --hide-osmesa
  --says "CMake Warning" --says "OSMesa not found .*libosmesa6-dev" --says "${LEFT_OUT}"
  --tests-lack "${OSMESA_TESTS}" --tests-have "diff_cli_identical_files"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/osmesa-auto ${CONFIG_ARGS} -DRAST_WITH_OSMESA=AUTO)
config_test(osmesa_on_missing --hide-osmesa --code 1
  --says "CMake Error" --says "RAST_WITH_OSMESA=ON, but pkg-config finds no 'osmesa'"
  --says "libosmesa6-dev"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/osmesa-on ${CONFIG_ARGS} -DRAST_WITH_OSMESA=ON)
config_test(osmesa_bad_value --code 1 --says "RAST_WITH_OSMESA is 'maybe': it must be AUTO, ON or OFF"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/osmesa-bad ${CONFIG_ARGS} -DRAST_WITH_OSMESA=maybe)
config_test(tools_off
  --says "RAST_BUILD_TOOLS=OFF: .*rast-diff is, for the image tests"
  --tests-have "diff_cli_identical_files" --tests-lack "${OSMESA_TESTS}"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/tools-off ${CONFIG_ARGS} -DRAST_BUILD_TOOLS=OFF)
config_test(osmesa_off_build --build --tests-lack "${OSMESA_TESTS}"
  -- ${PROJECT_SOURCE_DIR} ${CONFIG_DIR}/osmesa-off-build ${CONFIG_ARGS} -DRAST_WITH_OSMESA=OFF)
# The highest cost so that ctest -j starts it first, beside the others.
set_tests_properties(config_osmesa_off_build PROPERTIES LABELS "config;slow" TIMEOUT 900
                     COST 10000)
