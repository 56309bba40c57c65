# Command-line tests of rast-diff: exit codes 0/1/2/3, the JSON report, the
# difference picture. The PNGs come from make_diff_data, run first as the
# fixture rast_diff_data so that ctest -j orders it before every user.
if(NOT TARGET rast-diff)
  return()
endif()

add_executable(make_diff_data ${CMAKE_CURRENT_LIST_DIR}/make_diff_data.c)
target_link_libraries(make_diff_data PRIVATE rast::rast)
rast_set_test_warnings(make_diff_data)

set(RAST_DIFF_DATA ${CMAKE_BINARY_DIR}/tests/diff-data)
find_program(RAST_PYTHON3 python3)
if(NOT RAST_PYTHON3)
  set(RAST_PYTHON3 "")
endif()

add_test(NAME diff_data_setup
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RAST_DIFF_DATA})
add_test(NAME diff_data_make COMMAND make_diff_data ${RAST_DIFF_DATA})
set_tests_properties(diff_data_setup PROPERTIES FIXTURES_SETUP rast_diff_dir LABELS diff)
set_tests_properties(diff_data_make PROPERTIES FIXTURES_SETUP rast_diff_data
  FIXTURES_REQUIRED rast_diff_dir LABELS diff)

# rast_diff_cli(NAME EXIT ARGS... [MATCH regex] [JSON] [PNG file SIZE WxH])
function(rast_diff_cli name expect)
  cmake_parse_arguments(T "JSON" "MATCH;PNG;SIZE" "" ${ARGN})
  set(cmd $<TARGET_FILE:rast-diff>)
  foreach(arg IN LISTS T_UNPARSED_ARGUMENTS)
    string(APPEND cmd "|${arg}")
  endforeach()
  set(defs -DCMD=${cmd} -DEXPECT=${expect} -DPYTHON=${RAST_PYTHON3})
  if(DEFINED T_MATCH)
    list(APPEND defs "-DMATCH=${T_MATCH}")
  endif()
  if(T_JSON)
    list(APPEND defs -DJSON=1)
  endif()
  if(DEFINED T_PNG)
    list(APPEND defs -DPNG=${T_PNG} -DPNG_SIZE=${T_SIZE})
  endif()
  add_test(NAME diff_cli_${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/expect_exit.cmake)
  set_tests_properties(diff_cli_${name} PROPERTIES FIXTURES_REQUIRED rast_diff_data LABELS diff)
endfunction()

set(D ${RAST_DIFF_DATA})
# 0: pass
rast_diff_cli(identical_files 0 ${D}/edge.png ${D}/edge.png MATCH ": PASS identical files\n$")
rast_diff_cli(same_pixels 0 ${D}/edge.png ${D}/edge_rgba.png MATCH "PASS 64x64: identical 4096")
rast_diff_cli(scattered_shifts 0 ${D}/edge.png ${D}/edge_shift3.png MATCH "shift_accepted 3")
rast_diff_cli(masked_dot 0 ${D}/flat.png ${D}/flat_dot.png --mask 40,10,1,1)
rast_diff_cli(masked_dot_eq 0 ${D}/flat.png ${D}/flat_dot.png --mask=38,8,5,5 --quiet MATCH "^$")
rast_diff_cli(tolerance_option 0 ${D}/edge.png ${D}/edge_moved.png --tolerance 255)
rast_diff_cli(budget_option 0 ${D}/edge.png ${D}/edge_moved.png --shift-budget 64
  --shift-window-max 8)
rast_diff_cli(help 0 --help MATCH "usage: rast-diff")
# 1: differ
rast_diff_cli(flat_dot 1 ${D}/flat.png ${D}/flat_dot.png MATCH "FAIL \\(failing_pixels, empty_image\\)")
rast_diff_cli(mask_from_bottom 1 ${D}/flat.png ${D}/flat_dot.png --mask 40,53,1,1)
rast_diff_cli(edge_moved 1 ${D}/edge.png ${D}/edge_moved.png
  MATCH "FAIL \\(shift_budget, shift_window\\)")
rast_diff_cli(budget_percent 1 ${D}/edge.png ${D}/edge_shift3.png --shift-budget 0.05%)
# 2: errors
rast_diff_cli(no_arguments 2)
rast_diff_cli(one_argument 2 ${D}/edge.png)
rast_diff_cli(bad_option 2 ${D}/edge.png ${D}/edge.png --frobnicate)
rast_diff_cli(bad_value 2 ${D}/edge.png ${D}/edge.png --tolerance 300)
rast_diff_cli(bad_percent 2 ${D}/edge.png ${D}/edge.png --shift-budget 101%)
rast_diff_cli(bad_mask 2 ${D}/edge.png ${D}/edge.png --mask 1,2,3)
rast_diff_cli(missing_value 2 ${D}/edge.png ${D}/edge.png --radius)
rast_diff_cli(missing_file 2 ${D}/edge.png ${D}/no-such.png)
rast_diff_cli(not_png 2 ${D}/edge.png ${D}/notpng.png)
rast_diff_cli(truncated 2 ${D}/edge.png ${D}/truncated.png)
rast_diff_cli(diff_to_missing_folder 2 ${D}/edge.png ${D}/edge_moved.png
  --diff ${D}/no-such-folder/out.png)
# 3: size mismatch
rast_diff_cli(size_mismatch 3 ${D}/edge.png ${D}/small.png MATCH "size_mismatch")
# the JSON report
rast_diff_cli(json_fail 1 ${D}/edge.png ${D}/flat_dot.png --json JSON
  MATCH "\"verdict\": \"FAIL\"")
rast_diff_cli(json_pass 0 ${D}/edge.png ${D}/edge_shift3.png --json --mask 0,0,2,2 JSON
  MATCH "\"verdict\": \"PASS\"")
rast_diff_cli(json_identical_files 0 ${D}/edge.png ${D}/edge.png --json JSON
  MATCH "\"identical_files\": true")
rast_diff_cli(json_size_mismatch 3 ${D}/edge.png ${D}/small.png --json JSON
  MATCH "\"exit_code\": 3")
# the picture: 3W x H
rast_diff_cli(diff_picture 1 ${D}/edge.png ${D}/edge_moved.png --diff ${D}/moved-diff.png
  PNG ${D}/moved-diff.png SIZE 192x64)
rast_diff_cli(diff_picture_identical 0 ${D}/flat.png ${D}/flat.png --diff ${D}/same-diff.png
  PNG ${D}/same-diff.png SIZE 192x64)
rast_diff_cli(diff_picture_mismatch 3 ${D}/edge.png ${D}/small.png --diff ${D}/size-diff.png
  PNG ${D}/size-diff.png SIZE 192x64)
