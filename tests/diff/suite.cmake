# Command-line tests of rast-diff: exit codes 0/1/2/3, the JSON report, the
# difference picture. The PNGs come from make_diff_data, run first as the
# fixture rast_diff_data so that ctest -j orders it before every user.
if(NOT TARGET rast-diff)
  return()
endif()

add_executable(make_diff_data ${CMAKE_CURRENT_LIST_DIR}/make_diff_data.c
                              ${PROJECT_SOURCE_DIR}/tests/support/png_raw.c)
target_include_directories(make_diff_data PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(make_diff_data PRIVATE rast_internal)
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

# rast_diff_cli(NAME EXIT ARGS... [MATCH regex] [ERROR regex] [STDIN file] [JSON]
#               [PNG file SIZE WxH])
# MATCH is for stdout, ERROR for stderr; STDIN is fed to the command.
function(rast_diff_cli name expect)
  cmake_parse_arguments(T "JSON" "MATCH;ERROR;STDIN;PNG;SIZE" "" ${ARGN})
  set(cmd $<TARGET_FILE:rast-diff>)
  foreach(arg IN LISTS T_UNPARSED_ARGUMENTS)
    string(APPEND cmd "|${arg}")
  endforeach()
  set(defs -DCMD=${cmd} -DEXPECT=${expect} -DPYTHON=${RAST_PYTHON3})
  if(DEFINED T_MATCH)
    list(APPEND defs "-DMATCH=${T_MATCH}")
  endif()
  if(DEFINED T_ERROR)
    list(APPEND defs "-DERROR_MATCH=${T_ERROR}")
  endif()
  if(DEFINED T_STDIN)
    list(APPEND defs "-DSTDIN=${T_STDIN}")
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
# --help says which coordinates each positional option uses.
rast_diff_cli(help_coordinates 0 --help
  MATCH "--mask X,Y,W,H +ignore a rectangle in IMAGE coordinates.*--mask-window X,Y,W,H +ignore a rectangle in WINDOW coordinates.*--json .*IMAGE coordinates")
# 1: differ
rast_diff_cli(flat_dot 1 ${D}/flat.png ${D}/flat_dot.png MATCH "FAIL \\(failing_pixels\\)")
rast_diff_cli(flat_dot_fail_empty 1 ${D}/flat.png ${D}/flat_dot.png --fail-empty
  MATCH "FAIL \\(failing_pixels, empty_image\\)")
rast_diff_cli(mask_from_bottom 1 ${D}/flat.png ${D}/flat_dot.png --mask 40,53,1,1)
rast_diff_cli(edge_moved 1 ${D}/edge.png ${D}/edge_moved.png
  MATCH "FAIL \\(shift_budget, shift_window\\)")
rast_diff_cli(budget_percent 1 ${D}/edge.png ${D}/edge_shift3.png --shift-budget 0.05%)
# The default policy as the README says it: scattered one-pixel shifts of an
# edge pass within the budget; an edge moved along its whole length fails
# on the window limit, however large the budget.
rast_diff_cli(scattered_shifts_horizontal 0 ${D}/edge_h.png ${D}/edge_h_shift3.png
  MATCH "PASS 64x64: .*shift_accepted 3 \\(budget 4, window max 1 of 4\\)")
rast_diff_cli(moved_edge_fails_on_window 1 ${D}/edge.png ${D}/edge_moved.png --shift-budget 100%
  MATCH "FAIL \\(shift_window\\) 64x64: .*shift_accepted 64 .*window max 8 of 4")
rast_diff_cli(moved_edge_horizontal 1 ${D}/edge_h.png ${D}/edge_h_moved.png
  MATCH "FAIL \\(shift_budget, shift_window\\)")
# The empty-image rule is an option: a flat grey picture against a copy with
# 16 pixels 1 LSB off passes by default, fails with --fail-empty.
rast_diff_cli(flat_against_lsb_off 0 ${D}/grey.png ${D}/grey_lsb.png --tolerance 5
  MATCH "PASS .*within_tolerance 16")
rast_diff_cli(flat_against_lsb_off_fail_empty 1 ${D}/grey.png ${D}/grey_lsb.png --fail-empty
  MATCH "FAIL \\(empty_image\\)")
# 16-bit PNGs are compared at 16 bits: 200/65535 is 200 LSB, not 1.
rast_diff_cli(depth16_strict 1 ${D}/depth16.png ${D}/depth16_200.png
  MATCH "FAIL \\(failing_pixels\\) .*failing 64 .*. 16-bit samples: max delta 200 of 65535")
rast_diff_cli(depth16_tolerance 0 ${D}/depth16.png ${D}/depth16_200.png --tolerance 200
  MATCH "PASS .*within_tolerance 64")
rast_diff_cli(depth16_tolerance_below 1 ${D}/depth16.png ${D}/depth16_200.png --tolerance 199)
# --tolerance-float: 0.004 * 65535 = 262.1, 0.003 * 65535 = 196.6
rast_diff_cli(depth16_tolerance_float 0 ${D}/depth16.png ${D}/depth16_200.png
  --tolerance-float 0.004 --json JSON MATCH "\"tolerance\": 262, \"tolerance_float\": 0.004,")
rast_diff_cli(depth16_tolerance_float_below 1 ${D}/depth16.png ${D}/depth16_200.png
  --tolerance-float=0.003)
rast_diff_cli(depth16_later_tolerance_wins 0 ${D}/depth16.png ${D}/depth16_200.png
  --tolerance-float 0.001 --tolerance 200)
rast_diff_cli(depth16_json 1 ${D}/depth16.png ${D}/depth16_200.png --json JSON
  MATCH "\"bit_depth\": 16,\n  \"max_value\": 65535,.*\"max_delta\": 200,.*\"delta\": 200, \"class\": \"failing\", \"expected\": \\[30000, 30000, 30000, 65535\\], \"actual\": \\[30200, 30200, 30200, 65535\\]")
rast_diff_cli(depth16_grey_vs_rgba 0 ${D}/depth16.png ${D}/depth16_rgba.png
  MATCH "PASS 64x64: identical 4096.*16-bit samples")
# 8-bit against 16-bit: an error, unless asked for (then at 8 bits).
rast_diff_cli(depth_mismatch 2 ${D}/depth16.png ${D}/depth8.png
  ERROR "depth16\\.png has 16 bits per sample and .*depth8\\.png 8.*--allow-depth-mismatch")
rast_diff_cli(depth_mismatch_allowed 0 ${D}/depth8.png ${D}/depth16.png --allow-depth-mismatch
  MATCH "PASS 64x64: identical 4096.*8-bit samples: max delta 0 of 255.*16-bit image rounded to 8 bits")
# Palette and 1-bit grey read through libpng's expansions.
rast_diff_cli(palette_1bit 0 ${D}/edge.png ${D}/edge_palette.png MATCH "PASS 64x64: identical 4096")
rast_diff_cli(grey_1bit 0 ${D}/edge_grey1.png ${D}/edge.png MATCH "PASS 64x64: identical 4096")
# --antialiasing: a ramp pixel between two flat areas is accepted, not failing.
rast_diff_cli(antialiased_edge_fails_by_default 1 ${D}/aa.png ${D}/aa_other.png
  MATCH "FAIL \\(failing_pixels\\) .*failing 64")
rast_diff_cli(antialiasing 0 ${D}/aa.png ${D}/aa_other.png --antialiasing
  MATCH "PASS .*antialiased 64, failing 0")
rast_diff_cli(antialiasing_json 0 ${D}/aa.png ${D}/aa_other.png --antialiasing --json JSON
  MATCH "\"antialiasing\": true.*\"antialiased\": 64")
# ... but not a stray pixel in a flat area.
rast_diff_cli(antialiasing_stray_pixel 1 ${D}/flat.png ${D}/flat_dot.png --antialiasing
  MATCH "FAIL \\(failing_pixels\\)")
# Masks in both coordinate systems: the dot is image (40, 10), window (40, 53).
rast_diff_cli(mask_window 0 ${D}/flat.png ${D}/flat_dot.png --mask-window 40,53,1,1)
rast_diff_cli(mask_window_eq 0 ${D}/flat.png ${D}/flat_dot.png --mask-window=38,51,5,5)
rast_diff_cli(mask_window_from_top 1 ${D}/flat.png ${D}/flat_dot.png --mask-window 40,10,1,1)
rast_diff_cli(mask_window_json 0 ${D}/flat.png ${D}/flat_dot.png --mask-window 40,53,1,1
  --mask 0,0,1,1 --json JSON
  MATCH "\"masks\": \\[{\"x\": 40, \"y\": 53, \"w\": 1, \"h\": 1, \"coords\": \"window\"}, {\"x\": 0, \"y\": 0, \"w\": 1, \"h\": 1, \"coords\": \"image\"}\\]")
# --mask-outside-ellipse (a circular 2D window's viewport circle): the dot's
# centre is window (40.5, 53.5); outside the circle it is masked, inside or
# exactly on it it is compared. 317 centres lie within 10 of a pixel centre
# (Gauss's circle count), the other 3779 are masked.
rast_diff_cli(mask_outside_ellipse 0 ${D}/flat.png ${D}/flat_dot.png
  --mask-outside-ellipse 20.5,20.5,10,10 MATCH "identical 317,.*masked 3779")
rast_diff_cli(mask_outside_ellipse_inside 1 ${D}/flat.png ${D}/flat_dot.png
  --mask-outside-ellipse 40.5,53.5,1,1)
rast_diff_cli(mask_outside_ellipse_on_it 1 ${D}/flat.png ${D}/flat_dot.png
  --mask-outside-ellipse=30.5,53.5,10,10)
rast_diff_cli(mask_outside_ellipse_just_off 0 ${D}/flat.png ${D}/flat_dot.png
  --mask-outside-ellipse=30.5,53.5,9.99,10)
rast_diff_cli(mask_outside_ellipse_json 0 ${D}/flat.png ${D}/flat_dot.png
  --mask-outside-ellipse 20.5,20.5,10,12.5 --json JSON
  MATCH "\"mask_outside_ellipse\": {\"x\": 20.5, \"y\": 20.5, \"rx\": 10, \"ry\": 12.5, \"coords\": \"window\"}")
rast_diff_cli(bad_mask_outside_ellipse 2 ${D}/edge.png ${D}/edge.png --mask-outside-ellipse 1,2,0,3
  ERROR "bad value '1,2,0,3' for --mask-outside-ellipse")
rast_diff_cli(bad_mask_outside_ellipse_nan 2 ${D}/edge.png ${D}/edge.png
  --mask-outside-ellipse 1,nan,2,3 ERROR "bad value")
rast_diff_cli(bad_mask_outside_ellipse_short 2 ${D}/edge.png ${D}/edge.png
  --mask-outside-ellipse 1,2,3 ERROR "bad value")
# '-' reads standard input (one of the two at most).
rast_diff_cli(stdin_actual 0 ${D}/edge.png - STDIN ${D}/edge_shift3.png
  MATCH "^[^\n]*edge\\.png vs <stdin>: PASS .*shift_accepted 3")
rast_diff_cli(stdin_expected 1 - ${D}/edge.png STDIN ${D}/edge_moved.png
  MATCH "^<stdin> vs ")
rast_diff_cli(stdin_same_bytes_decoded 0 - ${D}/edge.png STDIN ${D}/edge.png
  MATCH "PASS 64x64: identical 4096")
rast_diff_cli(stdin_json 0 - ${D}/edge.png STDIN ${D}/edge.png --json JSON
  MATCH "\"path\": \"<stdin>\"")
# 2: errors
rast_diff_cli(stdin_twice 2 - - STDIN ${D}/edge.png ERROR "only one of the two files can be '-'")
rast_diff_cli(stdin_not_png 2 ${D}/edge.png - STDIN ${D}/notpng.png
  ERROR "^rast-diff: <stdin>: error: not a PNG file\n$")
rast_diff_cli(stdin_truncated 2 ${D}/edge.png - STDIN ${D}/truncated.png
  ERROR "^rast-diff: <stdin>: error: bad or truncated PNG")
rast_diff_cli(tolerance_beyond_depth 2 ${D}/edge.png ${D}/edge_moved.png --tolerance 300
  ERROR "tolerance 300 is beyond 255, the largest 8-bit sample")
rast_diff_cli(edge_threshold_beyond_depth 2 ${D}/edge.png ${D}/edge_moved.png
  --edge-threshold 256 ERROR "edge threshold 256 is beyond 255")
rast_diff_cli(bad_tolerance_float 2 ${D}/edge.png ${D}/edge_moved.png --tolerance-float 1.5
  ERROR "bad value '1.5' for --tolerance-float")
rast_diff_cli(bad_tolerance_float_digits 2 ${D}/edge.png ${D}/edge_moved.png
  --tolerance-float 0.0000000001 ERROR "bad value")
rast_diff_cli(bad_mask_window 2 ${D}/edge.png ${D}/edge.png --mask-window 1,2,0,3
  ERROR "bad value '1,2,0,3' for --mask-window")
rast_diff_cli(no_arguments 2)
rast_diff_cli(one_argument 2 ${D}/edge.png)
rast_diff_cli(bad_option 2 ${D}/edge.png ${D}/edge.png --frobnicate)
rast_diff_cli(bad_value 2 ${D}/edge.png ${D}/edge.png --tolerance 65536
  ERROR "bad value '65536' for --tolerance")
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
