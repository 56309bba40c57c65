# Tests of rast_add_image_test (cmake/RastImageTest.cmake), the function other
# projects write their image tests with; each test here is made by it. All
# are labelled `imagetest`.
#
#   imagetest_reference_file    rast's default scene against the PNG kept in
#                               this folder (default.png)
#   imagetest_pass_leaves_none  a passing test leaves no difference picture
#                               and no report
#   imagetest_osmesa_reference  a shipped scene against rast-osmesa's picture
#                               of it, rendered at test time (REFERENCE_COMMAND)
#   imagetest_differs           another scene against default.png: must fail
#                               (WILL_FAIL) ...
#   imagetest_differs_leaves    ... and leave the difference picture and the
#                               JSON report next to its output
#   imagetest_masked            the same two pictures with the whole image
#                               masked: rast-diff got the masks (nothing is
#                               left to compare, a failure of its own) ...
#   imagetest_masked_leaves     ... and the difference picture is at DIFF_OUT
#   imagetest_no_reference      a missing reference fails and names
#                               RAST_UPDATE_REFERENCES
#   imagetest_update            RAST_UPDATE_REFERENCES=1 writes the reference
#                               (and says so) ...
#   imagetest_updated_passes    ... which then passes without it
#   imagetest_update_rendered   RAST_UPDATE_REFERENCES=1 with a
#                               REFERENCE_COMMAND: nothing to update, it says
#                               so and still compares (and fails here)
#   imagetest_diff_options      DIFF_OPTIONS reach rast-diff, after TOLERANCE
#                               (the later --tolerance wins)
#   imagetest_mask_file         MASK_FILE: masks the command writes (blank
#                               lines skipped) cover the whole image ...
#   imagetest_mask_file_missing ... and a mask file not written is an error
#   imagetest_mask_file_missing_left  that leaves its ERROR report
#   imagetest_no_output         a command that writes no picture is an error
#   imagetest_no_output_left    ... with its ERROR report
#   imagetest_keep_report       KEEP_REPORT and JSON_OUT: a pass leaves the
#                               report and the picture; NOTE is printed ...
#   imagetest_keep_report_left  ... and both files are there
#   imagetest_command_fails     a failing command: its log (COMMAND_LOG) is
#                               printed and an ERROR report left ...
#   imagetest_command_fails_left ... beside the log
if(NOT TARGET rast-diff)
  return()
endif()

set(IT_OUT ${CMAKE_BINARY_DIR}/tests/imagetest)
set(IT_CHECK ${CMAKE_CURRENT_LIST_DIR}/check_files.cmake)
set(IT_REF ${PROJECT_SOURCE_DIR}/tests/downstream/default.png) # the downstream project's reference
set(RAST $<TARGET_FILE:rast_cli>)
# The shipped scene without its labels (the comparison here masks nothing).
set(OTHER_SCENE ${CMAKE_CURRENT_LIST_DIR}/cube-perspective.scene)
file(MAKE_DIRECTORY ${IT_OUT})

# it_test(NAME ...): rast_add_image_test with the label; FIXTURE names the
# fixture it sets up for the checks that follow it.
function(it_test name)
  cmake_parse_arguments(PARSE_ARGV 1 I "" "FIXTURE" "")
  rast_add_image_test(NAME imagetest_${name} ${I_UNPARSED_ARGUMENTS})
  set_tests_properties(imagetest_${name} PROPERTIES LABELS imagetest)
  if(I_FIXTURE)
    set_tests_properties(imagetest_${name} PROPERTIES FIXTURES_SETUP ${I_FIXTURE})
  endif()
endfunction()

# it_check(NAME FIXTURE [PRESENT file...] [ABSENT file...])
function(it_check name fixture)
  cmake_parse_arguments(C "" "" "PRESENT;ABSENT" ${ARGN})
  string(REPLACE ";" "|" present "${C_PRESENT}")
  string(REPLACE ";" "|" absent "${C_ABSENT}")
  add_test(NAME imagetest_${name}
    COMMAND ${CMAKE_COMMAND} "-DPRESENT=${present}" "-DABSENT=${absent}" -P ${IT_CHECK})
  set_tests_properties(imagetest_${name} PROPERTIES LABELS imagetest FIXTURES_REQUIRED ${fixture})
endfunction()

it_test(reference_file FIXTURE it_pass
  COMMAND ${RAST} render -o ${IT_OUT}/default.png -q
  OUTPUT ${IT_OUT}/default.png REFERENCE ${IT_REF} TOLERANCE 0 RADIUS 0)
it_check(pass_leaves_none it_pass ABSENT ${IT_OUT}/default-diff.png ${IT_OUT}/default-diff.json)

if(TARGET rast-osmesa)
  it_test(osmesa_reference
    COMMAND ${RAST} render ${OTHER_SCENE} -o ${IT_OUT}/cube-perspective.png -q
    OUTPUT ${IT_OUT}/cube-perspective.png
    REFERENCE_COMMAND $<TARGET_FILE:rast-osmesa> ${OTHER_SCENE} -o @REFERENCE@
    TOLERANCE 1 RADIUS 1)
  set_tests_properties(imagetest_osmesa_reference PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/osmesa/lsan.supp:print_suppressions=0")
endif()

it_test(differs FIXTURE it_differs
  COMMAND ${RAST} render ${OTHER_SCENE} -o ${IT_OUT}/differs.png -q
  OUTPUT ${IT_OUT}/differs.png REFERENCE ${IT_REF})
set_tests_properties(imagetest_differs PROPERTIES WILL_FAIL TRUE)
it_check(differs_leaves it_differs PRESENT ${IT_OUT}/differs-diff.png ${IT_OUT}/differs-diff.json)

it_test(masked FIXTURE it_masked
  COMMAND ${RAST} render ${OTHER_SCENE} -o ${IT_OUT}/masked.png -q
  OUTPUT ${IT_OUT}/masked.png REFERENCE ${IT_REF} MASK 0,0,512,256 0,256,512,256
  DIFF_OUT ${IT_OUT}/masked-picture.png)
set_tests_properties(imagetest_masked PROPERTIES
  PASS_REGULAR_EXPRESSION "\"reasons\": \\[\"nothing_compared\"\\].*\"masked\": 262144")
it_check(masked_leaves it_masked PRESENT ${IT_OUT}/masked-picture.png ${IT_OUT}/masked-diff.json
         ABSENT ${IT_OUT}/masked-diff.png)

it_test(no_reference
  COMMAND ${RAST} render -o ${IT_OUT}/missing.png -q
  OUTPUT ${IT_OUT}/missing.png REFERENCE ${IT_OUT}/no-such-reference.png)
set_tests_properties(imagetest_no_reference PROPERTIES
  PASS_REGULAR_EXPRESSION "no reference .*no-such-reference.png: run the test with RAST_UPDATE_REFERENCES=1")

# The reference the update writes is removed first, so the update is what
# makes it.
add_test(NAME imagetest_update_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${IT_OUT}/updated/ref.png)
set_tests_properties(imagetest_update_clean PROPERTIES LABELS imagetest FIXTURES_SETUP it_update_clean)
foreach(step IN ITEMS update updated_passes)
  it_test(${step}
    COMMAND ${RAST} render -o ${IT_OUT}/${step}.png -q
    OUTPUT ${IT_OUT}/${step}.png REFERENCE ${IT_OUT}/updated/ref.png TOLERANCE 0 RADIUS 0)
endforeach()
set_tests_properties(imagetest_update PROPERTIES ENVIRONMENT RAST_UPDATE_REFERENCES=1
  FIXTURES_REQUIRED it_update_clean FIXTURES_SETUP it_updated
  PASS_REGULAR_EXPRESSION "RAST_UPDATE_REFERENCES=1: wrote the new reference .*updated/ref.png")
set_tests_properties(imagetest_updated_passes PROPERTIES FIXTURES_REQUIRED it_updated
  PASS_REGULAR_EXPRESSION "PASS: .*updated_passes.png matches .*updated/ref.png")

# A reference rendered at test time has no file to update.
it_test(update_rendered
  COMMAND ${RAST} render -o ${IT_OUT}/rendered.png -q
  OUTPUT ${IT_OUT}/rendered.png
  REFERENCE_COMMAND ${RAST} render ${OTHER_SCENE} -o @REFERENCE@ -q)
set_tests_properties(imagetest_update_rendered PROPERTIES ENVIRONMENT RAST_UPDATE_REFERENCES=1
  PASS_REGULAR_EXPRESSION "RAST_UPDATE_REFERENCES=1: nothing to update, .*differs from .*rendered-reference.png")

it_test(diff_options
  COMMAND ${RAST} render ${OTHER_SCENE} -o ${IT_OUT}/options.png -q
  OUTPUT ${IT_OUT}/options.png REFERENCE ${IT_REF} TOLERANCE 0
  DIFF_OPTIONS --tolerance 3 --edge-threshold 7 --shift-window 4 --fail-empty)
set_tests_properties(imagetest_diff_options PROPERTIES PASS_REGULAR_EXPRESSION
  "\"tolerance\": 3,.*\"edge_threshold\": 7,.*\"shift_window\": 4,.*\"fail_empty\": true")

# The command writes two boxes that cover the image, with a blank line between.
set(boxes ${IT_OUT}/boxes.txt)
it_test(mask_file
  COMMAND bash -c "\"$0\" render \"$1\" -o \"$2\" -q && printf '0,0,512,256\\n\\n0,256,512,256\\n' >\"$3\""
    ${RAST} ${OTHER_SCENE} ${IT_OUT}/mask-file.png ${boxes}
  OUTPUT ${IT_OUT}/mask-file.png REFERENCE ${IT_REF} MASK_FILE ${boxes})
set_tests_properties(imagetest_mask_file PROPERTIES
  PASS_REGULAR_EXPRESSION "\"reasons\": \\[\"nothing_compared\"\\].*\"masked\": 262144")
it_test(mask_file_missing FIXTURE it_no_masks
  COMMAND ${RAST} render -o ${IT_OUT}/no-masks.png -q
  OUTPUT ${IT_OUT}/no-masks.png REFERENCE ${IT_REF} MASK_FILE ${IT_OUT}/no-such-boxes.txt)
set_tests_properties(imagetest_mask_file_missing PROPERTIES
  PASS_REGULAR_EXPRESSION "the command did not write the mask file .*no-such-boxes.txt; report ")
it_check(mask_file_missing_left it_no_masks PRESENT ${IT_OUT}/no-masks-diff.json)
it_test(no_output FIXTURE it_no_output
  COMMAND ${CMAKE_COMMAND} -E true
  OUTPUT ${IT_OUT}/nothing.png REFERENCE ${IT_REF})
set_tests_properties(imagetest_no_output PROPERTIES
  PASS_REGULAR_EXPRESSION "the command did not write .*nothing.png; report .*nothing-diff.json")
it_check(no_output_left it_no_output PRESENT ${IT_OUT}/nothing-diff.json)

it_test(keep_report FIXTURE it_keep
  COMMAND ${RAST} render -o ${IT_OUT}/kept.png -q
  OUTPUT ${IT_OUT}/kept.png REFERENCE ${IT_REF} KEEP_REPORT
  JSON_OUT ${IT_OUT}/kept/report.json NOTE "kept; for a gallery")
set_tests_properties(imagetest_keep_report PROPERTIES PASS_REGULAR_EXPRESSION
  "imagetest_keep_report: note: kept; for a gallery.*imagetest_keep_report: PASS: identical.*PASS: ")
it_check(keep_report_left it_keep PRESENT ${IT_OUT}/kept/report.json ${IT_OUT}/kept-diff.png)

it_test(command_fails FIXTURE it_command_fails
  COMMAND ${RAST} render ${IT_OUT}/no-such.scene -o ${IT_OUT}/never.png
  COMMAND_LOG ${IT_OUT}/never.log
  OUTPUT ${IT_OUT}/never.png REFERENCE ${IT_REF})
set_tests_properties(imagetest_command_fails PROPERTIES PASS_REGULAR_EXPRESSION
  "what .*rast printed .*never.log.*no-such.scene.*the command failed \\(1\\).*report .*never-diff.json")
it_check(command_fails_left it_command_fails PRESENT ${IT_OUT}/never-diff.json ${IT_OUT}/never.log
         ABSENT ${IT_OUT}/never.png)
