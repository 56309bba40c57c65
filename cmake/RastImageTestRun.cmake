# RastImageTestRun.cmake - one test of rast_add_image_test (RastImageTest.cmake),
# run as `cmake -D... -P`: render, render the reference or update it, judge
# with rast-diff. Lists arrive joined by '|'.
cmake_minimum_required(VERSION 3.25)

# Stop the test: the reason on one unwrapped line (FATAL_ERROR's own text is
# wrapped, which a PASS_REGULAR_EXPRESSION could not match).
function(fail)
  string(JOIN "" reason ${ARGN})
  message("rast_add_image_test: error: ${reason}")
  message(FATAL_ERROR "image test failed")
endfunction()
foreach(var IN ITEMS COMMAND REFERENCE_COMMAND DIFF_ARGS)
  string(REPLACE "|" ";" ${var} "${${var}}")
endforeach()

# Run one command; stop the test with what it said when it fails.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " line)
    fail("${what} failed (${rc}): ${line}")
  endif()
endfunction()

# Nothing from an earlier run may answer for this one.
file(REMOVE ${OUTPUT} ${DIFF_OUT} ${JSON_OUT})
run_step("the command" ${COMMAND})
if(NOT EXISTS ${OUTPUT})
  fail("the command did not write ${OUTPUT}")
endif()

if(REFERENCE_COMMAND)
  list(TRANSFORM REFERENCE_COMMAND REPLACE "^@REFERENCE@$" "${REFERENCE}")
  file(REMOVE ${REFERENCE})
  run_step("the reference command" ${REFERENCE_COMMAND})
  if(NOT EXISTS ${REFERENCE})
    fail("the reference command did not write ${REFERENCE}")
  endif()
elseif("$ENV{RAST_UPDATE_REFERENCES}" STREQUAL "1")
  cmake_path(GET REFERENCE PARENT_PATH folder)
  file(MAKE_DIRECTORY ${folder})
  file(COPY_FILE ${OUTPUT} ${REFERENCE})
  message("RAST_UPDATE_REFERENCES=1: wrote the new reference ${REFERENCE} (from ${OUTPUT})")
  return()
elseif(NOT EXISTS ${REFERENCE})
  fail("no reference ${REFERENCE}: run the test with RAST_UPDATE_REFERENCES=1 "
       "in the environment to write it from ${OUTPUT}")
endif()

execute_process(COMMAND ${RAST_DIFF} ${REFERENCE} ${OUTPUT} ${DIFF_ARGS} --json
                        --diff ${DIFF_OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE report)
if(rc EQUAL 0)
  file(REMOVE ${DIFF_OUT})
  message("PASS: ${OUTPUT} matches ${REFERENCE}")
  return()
endif()
file(WRITE ${JSON_OUT} "${report}")
message("${report}")
fail("${OUTPUT} differs from ${REFERENCE} (rast-diff exit ${rc}); "
     "difference picture ${DIFF_OUT}, report ${JSON_OUT}")
