# The manual pages of docs/man/ (installed under man1): each renders with
# groff and no warning, and names every option its program's --help prints
# (check_page.sh). Labelled `docs`; made only where groff is (Debian:
# groff-base).
#
#   man_rast         rast.1 against rast --help, render --help, calc --help
#   man_rast-diff    rast-diff.1 against rast-diff --help
#   man_rast-osmesa  rast-osmesa.1 against rast-osmesa --help (with OSMesa)
#   man_rast-bench   rast-bench.1 against rast-bench --help (with OSMesa)
#   man_rast-scene   rast-scene.5 against docs/scene-format.md section 13, the
#                    statement reference test_scene_words holds to the
#                    parser's tables (check_scene_page.sh)
find_program(RAST_GROFF groff)
if(NOT RAST_GROFF)
  message(STATUS "groff not found (Debian: groff-base): the man_* tests are not made")
  return()
endif()

set(MAN_DIR ${PROJECT_SOURCE_DIR}/docs/man)
function(man_test page target)
  add_test(NAME man_${page}
    COMMAND bash ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/check_page.sh ${MAN_DIR}/${page}.1
      $<TARGET_FILE:${target}> ${ARGN})
  set_tests_properties(man_${page} PROPERTIES LABELS docs)
endfunction()

man_test(rast rast_cli render calc)
if(TARGET rast-diff)
  man_test(rast-diff rast-diff)
endif()
if(TARGET rast-osmesa)
  # rast-osmesa keeps some of Mesa's memory until exit (tests/osmesa).
  man_test(rast-osmesa rast-osmesa)
  set_tests_properties(man_rast-osmesa PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/osmesa/lsan.supp:print_suppressions=0")
endif()

if(TARGET rast-bench)
  man_test(rast-bench rast-bench)
  set_tests_properties(man_rast-bench PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/osmesa/lsan.supp:print_suppressions=0")
endif()
add_test(NAME man_rast-scene
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_scene_page.sh ${MAN_DIR}/rast-scene.5
    ${PROJECT_SOURCE_DIR}/docs/scene-format.md)
set_tests_properties(man_rast-scene PROPERTIES LABELS docs)
