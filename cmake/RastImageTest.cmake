# RastImageTest.cmake - image tests judged by rast-diff (docs/rast-diff.md).
#
#   rast_add_image_test(NAME name COMMAND cmd... OUTPUT out.png
#                       REFERENCE ref.png | REFERENCE_COMMAND cmd...
#                       [TOLERANCE t] [RADIUS r] [MASK x,y,w,h ...]
#                       [MASK_FILE boxes.txt] [ELLIPSE_MASK_FILE file]
#                       [DIFF_OPTIONS opt...]
#                       [DIFF_OUT path] [JSON_OUT path] [KEEP_REPORT]
#                       [COMMAND_LOG path] [REFERENCE_LOG path]
#                       [NOTE text])
#
# adds the ctest NAME: it runs COMMAND, which must write OUTPUT, then
# `rast-diff REFERENCE OUTPUT`. TOLERANCE and RADIUS are rast-diff's
# --tolerance and --radius; each MASK is a --mask rectangle (IMAGE
# coordinates: x,y its top-left pixel). DIFF_OPTIONS are passed to rast-diff
# as written, after those (any option of docs/rast-diff.md: --edge-threshold,
# --shift-budget, --shift-window, --shift-window-max, --fail-empty,
# --antialiasing, --mask-window ...; of an option given twice the later
# wins). MASK_FILE names a file COMMAND writes (as `rast render
# --label-boxes` does): each of its non-empty lines, x,y,w,h in image
# coordinates, becomes one more --mask, so the masks may be found at test
# time. ELLIPSE_MASK_FILE names another such file, as `rast render
# --circle-mask` writes it: empty, or one line X,Y,RX,RY in window
# coordinates, which becomes --mask-outside-ellipse (only the pixels inside
# the ellipse are compared). The test always prints one line with the verdict, rast-diff's
# reasons, the count of each class of pixel and the metrics.
#
# When the images differ, the test fails and leaves the difference picture
# (DIFF_OUT, by default OUTPUT's name with -diff.png) and rast-diff's JSON
# report (JSON_OUT, by default OUTPUT's name with -diff.json) next to the
# output; when they match, neither is left, unless KEEP_REPORT asks for both
# after a pass too (for a page that shows every result). When a command
# fails or leaves a file it should write unwritten (its picture, the mask
# file), or rast-diff cannot compare, the test fails and JSON_OUT holds a
# short report instead: "verdict": "ERROR", "exit_code", "reasons"
# (["command_failed"], ["reference_command_failed"] or ["diff_failed"]),
# "failed_stage" (command, reference_command or diff), "program" (the
# failed program's file name) and "log" (its log file, or null). Every file
# the test writes is removed before it starts, so none is left from an
# earlier run.
#
# COMMAND_LOG and REFERENCE_LOG take what each command prints (standard
# output and error); the test prints a log when its command fails. NOTE is
# printed first in the test's output: say there why the test's options
# differ from its neighbours'.
#
# REFERENCE_COMMAND renders the reference at test time instead: it writes
# REFERENCE when that is given too, else OUTPUT's name with -reference.png;
# the argument @REFERENCE@ in it stands for that path. As in add_test, a
# command that starts with an executable target's name runs that target.
#
# With RAST_UPDATE_REFERENCES=1 in the environment, a test with a REFERENCE
# file runs COMMAND and copies OUTPUT over REFERENCE (and says so) instead of
# comparing. A test with a REFERENCE_COMMAND has no reference file to update:
# the variable changes nothing in it; it says so, renders its reference and
# compares as always. Relative OUTPUT, DIFF_OUT, JSON_OUT, the mask files and log
# paths are in the current binary folder, a relative REFERENCE in the current
# source folder. No argument of the commands or options, nor the note, may
# contain '|'.
#
# The test is an ordinary ctest: set_tests_properties(NAME PROPERTIES ...)
# gives it labels, fixtures, a timeout or an ENVIRONMENT, which reaches both
# commands and rast-diff (they run as its children).
#
# rast-diff is the target rast::rast-diff: built in the same tree
# (add_subdirectory of rast) or imported by find_package(rast). A project that
# includes this file by itself (its folder is pkg-config's
# `--variable=cmakedir rast`) gets the rast-diff installed beside it, or the
# one RAST_DIFF_EXECUTABLE names.

# The rast-diff to judge with, as add_test takes it.
function(rast_image_test_diff out)
  if(TARGET rast::rast-diff)
    set(${out} $<TARGET_FILE:rast::rast-diff> PARENT_SCOPE)
    return()
  endif()
  # This file is in lib/cmake/rast or lib/<multiarch>/cmake/rast of the prefix.
  set(here ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  find_program(RAST_DIFF_EXECUTABLE rast-diff NO_DEFAULT_PATH
               HINTS ${here}/../../../bin ${here}/../../../../bin)
  if(NOT RAST_DIFF_EXECUTABLE)
    message(FATAL_ERROR "rast_add_image_test: no rast-diff (no target rast::rast-diff from "
                        "find_package(rast) or add_subdirectory, none installed beside "
                        "${here}; set RAST_DIFF_EXECUTABLE)")
  endif()
  set(${out} ${RAST_DIFF_EXECUTABLE} PARENT_SCOPE)
endfunction()

# Replace the first word of the command in variable var by the program's
# path when it names an executable target (add_test does the same).
function(rast_image_test_program var)
  if(NOT ${var})
    return()
  endif()
  list(GET ${var} 0 first)
  if(TARGET ${first})
    get_target_property(type ${first} TYPE)
    if(type STREQUAL "EXECUTABLE")
      list(REMOVE_AT ${var} 0)
      list(PREPEND ${var} $<TARGET_FILE:${first}>)
      set(${var} ${${var}} PARENT_SCOPE)
    endif()
  endif()
endfunction()

# Make each named variable, when set, an absolute path under base.
macro(rast_image_test_absolute base)
  foreach(var ${ARGN})
    if(${var})
      cmake_path(ABSOLUTE_PATH ${var} BASE_DIRECTORY ${base})
    endif()
  endforeach()
endmacro()

function(rast_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 T "KEEP_REPORT"
    "NAME;OUTPUT;REFERENCE;TOLERANCE;RADIUS;DIFF_OUT;JSON_OUT;MASK_FILE;ELLIPSE_MASK_FILE;COMMAND_LOG;REFERENCE_LOG;NOTE"
    "COMMAND;REFERENCE_COMMAND;MASK;DIFF_OPTIONS")
  foreach(required IN ITEMS NAME COMMAND OUTPUT)
    if(NOT T_${required})
      message(FATAL_ERROR "rast_add_image_test: ${required} is missing")
    endif()
  endforeach()
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rast_add_image_test(${T_NAME}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT T_REFERENCE AND NOT T_REFERENCE_COMMAND)
    message(FATAL_ERROR "rast_add_image_test(${T_NAME}): needs REFERENCE or REFERENCE_COMMAND")
  endif()
  rast_image_test_diff(rast_diff)

  rast_image_test_absolute(${CMAKE_CURRENT_BINARY_DIR} T_OUTPUT T_DIFF_OUT T_JSON_OUT T_MASK_FILE
                           T_ELLIPSE_MASK_FILE T_COMMAND_LOG T_REFERENCE_LOG)
  rast_image_test_absolute(${CMAKE_CURRENT_SOURCE_DIR} T_REFERENCE)
  cmake_path(REMOVE_EXTENSION T_OUTPUT LAST_ONLY OUTPUT_VARIABLE stem)
  if(NOT T_REFERENCE)
    set(T_REFERENCE ${stem}-reference.png)
  endif()
  if(NOT T_DIFF_OUT)
    set(T_DIFF_OUT ${stem}-diff.png)
  endif()
  if(NOT T_JSON_OUT)
    set(T_JSON_OUT ${stem}-diff.json)
  endif()

  set(diff_args)
  if(DEFINED T_TOLERANCE)
    list(APPEND diff_args --tolerance ${T_TOLERANCE})
  endif()
  if(DEFINED T_RADIUS)
    list(APPEND diff_args --radius ${T_RADIUS})
  endif()
  foreach(mask IN LISTS T_MASK)
    list(APPEND diff_args --mask ${mask})
  endforeach()
  list(APPEND diff_args ${T_DIFF_OPTIONS})
  foreach(var IN ITEMS T_COMMAND T_REFERENCE_COMMAND)
    rast_image_test_program(${var})
  endforeach()
  # Lists travel to the script joined by '|' (a ';' would split the
  # argument); so does a ';' of the note.
  foreach(var IN ITEMS T_COMMAND T_REFERENCE_COMMAND diff_args)
    list(JOIN ${var} "|" ${var})
  endforeach()
  string(REPLACE ";" "|" T_NOTE "${T_NOTE}")

  add_test(NAME ${T_NAME}
    COMMAND ${CMAKE_COMMAND}
      "-DNAME=${T_NAME}" "-DNOTE=${T_NOTE}" "-DRAST_DIFF=${rast_diff}"
      "-DCOMMAND=${T_COMMAND}" "-DREFERENCE_COMMAND=${T_REFERENCE_COMMAND}"
      "-DCOMMAND_LOG=${T_COMMAND_LOG}" "-DREFERENCE_LOG=${T_REFERENCE_LOG}"
      "-DOUTPUT=${T_OUTPUT}" "-DREFERENCE=${T_REFERENCE}" "-DDIFF_OUT=${T_DIFF_OUT}"
      "-DJSON_OUT=${T_JSON_OUT}" "-DMASK_FILE=${T_MASK_FILE}" "-DKEEP_REPORT=${T_KEEP_REPORT}"
      "-DELLIPSE_MASK_FILE=${T_ELLIPSE_MASK_FILE}"
      "-DDIFF_ARGS=${diff_args}"
      -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RastImageTestRun.cmake)
endfunction()
