# RastImageTest.cmake - image tests judged by rast-diff (docs/rast-diff.md).
#
#   rast_add_image_test(NAME name COMMAND cmd... OUTPUT out.png
#                       REFERENCE ref.png | REFERENCE_COMMAND cmd...
#                       [TOLERANCE t] [RADIUS r] [MASK x,y,w,h ...]
#                       [DIFF_OUT path])
#
# adds the ctest NAME: it runs COMMAND, which must write OUTPUT, then
# `rast-diff REFERENCE OUTPUT`. TOLERANCE and RADIUS are rast-diff's
# --tolerance and --radius; each MASK is a --mask rectangle (IMAGE
# coordinates: x,y its top-left pixel). When the images differ, the test fails
# and leaves the difference picture (DIFF_OUT, by default OUTPUT's name with
# -diff.png) and rast-diff's JSON report (OUTPUT's name with -diff.json) next
# to the output; when they match, neither is left.
#
# REFERENCE_COMMAND renders the reference at test time instead: it writes
# REFERENCE when that is given too, else OUTPUT's name with -reference.png;
# the argument @REFERENCE@ in it stands for that path. As in add_test, a
# command that starts with an executable target's name runs that target.
#
# With RAST_UPDATE_REFERENCES=1 in the environment, a test with a REFERENCE
# file runs COMMAND and copies OUTPUT over REFERENCE (and says so) instead of
# comparing. Relative OUTPUT and DIFF_OUT paths are in the current binary
# folder, a relative REFERENCE in the current source folder. No argument of
# the commands may contain '|'.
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

function(rast_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 T "" "NAME;OUTPUT;REFERENCE;TOLERANCE;RADIUS;DIFF_OUT"
                        "COMMAND;REFERENCE_COMMAND;MASK")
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

  cmake_path(ABSOLUTE_PATH T_OUTPUT BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  cmake_path(REMOVE_EXTENSION T_OUTPUT LAST_ONLY OUTPUT_VARIABLE stem)
  if(T_REFERENCE)
    cmake_path(ABSOLUTE_PATH T_REFERENCE BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  else()
    set(T_REFERENCE ${stem}-reference.png)
  endif()
  if(T_DIFF_OUT)
    cmake_path(ABSOLUTE_PATH T_DIFF_OUT BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    set(T_DIFF_OUT ${stem}-diff.png)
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
  foreach(var IN ITEMS T_COMMAND T_REFERENCE_COMMAND)
    rast_image_test_program(${var})
  endforeach()
  # Lists travel to the script joined by '|' (a ';' would split the argument).
  foreach(var IN ITEMS T_COMMAND T_REFERENCE_COMMAND diff_args)
    list(JOIN ${var} "|" ${var})
  endforeach()

  add_test(NAME ${T_NAME}
    COMMAND ${CMAKE_COMMAND}
      "-DRAST_DIFF=${rast_diff}"
      "-DCOMMAND=${T_COMMAND}" "-DREFERENCE_COMMAND=${T_REFERENCE_COMMAND}"
      "-DOUTPUT=${T_OUTPUT}" "-DREFERENCE=${T_REFERENCE}" "-DDIFF_OUT=${T_DIFF_OUT}"
      "-DJSON_OUT=${stem}-diff.json" "-DDIFF_ARGS=${diff_args}"
      -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/RastImageTestRun.cmake)
endfunction()
