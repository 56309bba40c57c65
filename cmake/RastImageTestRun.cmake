# RastImageTestRun.cmake - one test of rast_add_image_test (RastImageTest.cmake),
# run as `cmake -D... -P`: render, render the reference or update it, judge
# with rast-diff, print the verdict in one line. Lists arrive joined by '|'.
cmake_minimum_required(VERSION 3.25)

# Stop the test: the reason on one unwrapped line (FATAL_ERROR's own text is
# wrapped, which a PASS_REGULAR_EXPRESSION could not match).
# Each argument is taken whole: one that holds a ';' stays as written.
function(fail)
  set(reason "")
  math(EXPR last "${ARGC} - 1")
  foreach(i RANGE ${last})
    string(APPEND reason "${ARGV${i}}")
  endforeach()
  message("rast_add_image_test: error: ${reason}")
  message(FATAL_ERROR "image test failed")
endfunction()
foreach(var IN ITEMS COMMAND REFERENCE_COMMAND DIFF_ARGS NOTE)
  string(REPLACE "|" ";" ${var} "${${var}}")
endforeach()

# json_string(var text): var = text as a JSON string, quotes included.
function(json_string var text)
  string(REPLACE "\\" "\\\\" text "${text}")
  string(REPLACE "\"" "\\\"" text "${text}")
  string(REPLACE "\n" "\\n" text "${text}")
  string(REPLACE "\t" "\\t" text "${text}")
  set(${var} "\"${text}\"" PARENT_SCOPE)
endfunction()

# A step that could not be judged leaves a short report saying which one,
# for whoever reads JSON_OUT (docs: RastImageTest.cmake). rc is the
# program's exit code: 0 when it exited well but left a file unwritten.
function(error_report stage rc program log)
  cmake_path(GET program FILENAME program)
  json_string(program "${program}")
  if(log)
    json_string(log "${log}")
  else()
    set(log null)
  endif()
  if(NOT rc MATCHES "^[0-9]+$")
    set(rc null) # killed by a signal: execute_process says how, in words
  endif()
  file(WRITE ${JSON_OUT} "{
  \"verdict\": \"ERROR\",
  \"exit_code\": ${rc},
  \"reasons\": [\"${stage}_failed\"],
  \"identical_files\": false,
  \"failed_stage\": \"${stage}\",
  \"program\": ${program},
  \"log\": ${log}
}
")
endfunction()

# run_step(stage log file cmd...): run one command, its output into log when
# one is named; on failure, or when it leaves `file` unwritten, print what it
# said, leave the error report and stop.
function(run_step stage log file)
  set(to_log)
  if(log)
    set(to_log OUTPUT_FILE ${log} ERROR_FILE ${log})
  endif()
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ${to_log})
  if(NOT rc EQUAL 0)
    list(GET ARGN 0 program)
    error_report(${stage} "${rc}" "${program}" "${log}")
    if(log AND EXISTS ${log})
      file(READ ${log} said)
      message("${NAME}: what ${program} printed (${log}):\n${said}")
    endif()
    list(JOIN ARGN " " line)
    fail("the ${stage} failed (${rc}): ${line}; report ${JSON_OUT}")
  endif()
  if(NOT EXISTS ${file})
    list(GET ARGN 0 program)
    error_report(${stage} 0 "${program}" "${log}")
    string(REPLACE "_" " " what ${stage})
    fail("the ${what} did not write ${file}; report ${JSON_OUT}")
  endif()
endfunction()

# summary(var report): var = the verdict, its reasons, the counts of each
# class and the metrics of rast-diff's JSON report, in one line.
function(summary var report)
  string(JSON verdict GET "${report}" verdict)
  string(JSON n LENGTH "${report}" reasons)
  set(reasons)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON reason GET "${report}" reasons ${i})
      list(APPEND reasons ${reason})
    endforeach()
    list(JOIN reasons ", " reasons)
    set(reasons " (${reasons})")
  endif()
  string(JSON identical GET "${report}" identical_files)
  if(identical)
    set(${var} "${verdict}${reasons}: identical files" PARENT_SCOPE)
    return()
  endif()
  string(JSON counts_type TYPE "${report}" counts)
  if(counts_type STREQUAL "NULL")
    string(JSON w GET "${report}" expected width)
    string(JSON h GET "${report}" expected height)
    string(JSON aw GET "${report}" actual width)
    string(JSON ah GET "${report}" actual height)
    set(line "no counts: the reference is ${w}x${h}, the output ${aw}x${ah}")
  else()
    set(line "")
    foreach(class IN ITEMS identical within_tolerance shift_accepted antialiased failing masked)
      string(JSON count GET "${report}" counts ${class})
      string(APPEND line "${class} ${count}, ")
    endforeach()
    # The metrics as rast-diff wrote them (string(JSON) would reformat the
    # numbers); the first line of each key is the top-level one.
    foreach(key IN ITEMS max_delta mae psnr_db)
      string(REGEX MATCH "\"${key}\": ([^,\n]*)" match "${report}")
      set(${key} "${CMAKE_MATCH_1}")
    endforeach()
    if(psnr_db STREQUAL "null")
      set(psnr_db inf) # no pixel differs
    endif()
    string(APPEND line "max delta ${max_delta}, MAE ${mae}, PSNR ${psnr_db} dB")
  endif()
  set(${var} "${verdict}${reasons}: ${line}" PARENT_SCOPE)
endfunction()

if(NOTE)
  message("${NAME}: note: ${NOTE}")
endif()
# Nothing from an earlier run may answer for this one.
file(REMOVE ${OUTPUT} ${DIFF_OUT} ${JSON_OUT} ${MASK_FILE} ${ELLIPSE_MASK_FILE} ${COMMAND_LOG}
     ${REFERENCE_LOG})
run_step(command "${COMMAND_LOG}" ${OUTPUT} ${COMMAND})

set(update "$ENV{RAST_UPDATE_REFERENCES}")
if(REFERENCE_COMMAND)
  if(update STREQUAL "1")
    message("RAST_UPDATE_REFERENCES=1: nothing to update, ${NAME}'s reference is rendered "
            "by its REFERENCE_COMMAND at every run; comparing as always")
  endif()
  list(TRANSFORM REFERENCE_COMMAND REPLACE "^@REFERENCE@$" "${REFERENCE}")
  file(REMOVE ${REFERENCE})
  run_step(reference_command "${REFERENCE_LOG}" ${REFERENCE} ${REFERENCE_COMMAND})
elseif(update STREQUAL "1")
  cmake_path(GET REFERENCE PARENT_PATH folder)
  file(MAKE_DIRECTORY ${folder})
  file(COPY_FILE ${OUTPUT} ${REFERENCE})
  message("RAST_UPDATE_REFERENCES=1: wrote the new reference ${REFERENCE} (from ${OUTPUT})")
  return()
elseif(NOT EXISTS ${REFERENCE})
  fail("no reference ${REFERENCE}: run the test with RAST_UPDATE_REFERENCES=1 "
       "in the environment to write it from ${OUTPUT}")
endif()

# The masks a file the command wrote gives: each non-empty line of `file`
# follows `option` (at most `most` lines) in DIFF_ARGS.
function(masks_from file option most)
  if(NOT EXISTS ${file})
    list(GET COMMAND 0 program)
    error_report(command 0 "${program}" "${COMMAND_LOG}")
    fail("the command did not write the mask file ${file}; report ${JSON_OUT}")
  endif()
  file(STRINGS ${file} masks REGEX "[^ \t]")
  list(LENGTH masks count)
  if(count GREATER most)
    fail("${file} holds ${count} masks; rast-diff takes ${most} of ${option}")
  endif()
  foreach(mask IN LISTS masks)
    list(APPEND DIFF_ARGS ${option} ${mask})
  endforeach()
  set(DIFF_ARGS "${DIFF_ARGS}" PARENT_SCOPE)
endfunction()

if(MASK_FILE)
  masks_from(${MASK_FILE} --mask 64)
endif()
if(ELLIPSE_MASK_FILE)
  masks_from(${ELLIPSE_MASK_FILE} --mask-outside-ellipse 1)
endif()

execute_process(COMMAND ${RAST_DIFF} ${REFERENCE} ${OUTPUT} ${DIFF_ARGS} --json
                        --diff ${DIFF_OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE said)
if(NOT rc MATCHES "^[01]$" OR report STREQUAL "")
  error_report(diff "${rc}" "${RAST_DIFF}" "")
  fail("rast-diff could not compare (${rc}): ${said}; report ${JSON_OUT}")
endif()
summary(line "${report}")
message("${NAME}: ${line}")
if(rc EQUAL 0)
  if(KEEP_REPORT)
    file(WRITE ${JSON_OUT} "${report}")
  else()
    file(REMOVE ${DIFF_OUT})
  endif()
  message("PASS: ${OUTPUT} matches ${REFERENCE}")
  return()
endif()
file(WRITE ${JSON_OUT} "${report}")
message("${report}")
fail("${OUTPUT} differs from ${REFERENCE} (rast-diff exit ${rc}); "
     "difference picture ${DIFF_OUT}, report ${JSON_OUT}")
