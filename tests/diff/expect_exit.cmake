# Runs one rast-diff command and checks what it did.
#   -DCMD=prog|arg|arg...   the command, words separated by '|'
#   -DEXPECT=N              the exit code it must return
#   -DMATCH=regex           (optional) stdout must match
#   -DERROR_MATCH=regex     (optional) stderr must match
#   -DSTDIN=file            (optional) the command reads this file on stdin
#   -DJSON=1                (optional) stdout must be valid JSON
#   -DPYTHON=path           (optional) python3, to validate JSON properly
#   -DPNG=file -DPNG_SIZE=WxH  (optional) a PNG the command wrote, and its size
string(REPLACE "|" ";" cmd "${CMD}")
set(input "")
if(DEFINED STDIN)
  set(input INPUT_FILE "${STDIN}")
endif()
execute_process(COMMAND ${cmd} ${input} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${rc}\nstdout: ${out}\nstderr: ${err}")
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT}")
endif()
if(DEFINED MATCH AND NOT out MATCHES "${MATCH}")
  message(FATAL_ERROR "stdout does not match '${MATCH}'")
endif()
if(DEFINED ERROR_MATCH AND NOT err MATCHES "${ERROR_MATCH}")
  message(FATAL_ERROR "stderr does not match '${ERROR_MATCH}'")
endif()
if(JSON)
  string(STRIP "${out}" body)
  if(NOT body MATCHES "^{.*}$")
    message(FATAL_ERROR "stdout is not a JSON object")
  endif()
  if(PYTHON)
    string(RANDOM LENGTH 8 tag)
    set(json_file "${CMAKE_CURRENT_BINARY_DIR}/rast-diff-${tag}.json")
    file(WRITE "${json_file}" "${out}")
    execute_process(COMMAND "${PYTHON}" -m json.tool "${json_file}"
                    RESULT_VARIABLE jrc OUTPUT_QUIET ERROR_VARIABLE jerr)
    file(REMOVE "${json_file}")
    if(NOT jrc EQUAL 0)
      message(FATAL_ERROR "invalid JSON: ${jerr}")
    endif()
  endif()
endif()
if(DEFINED PNG)
  if(NOT EXISTS "${PNG}")
    message(FATAL_ERROR "${PNG} was not written")
  endif()
  # IHDR: width and height are the big-endian words at bytes 16 and 20.
  file(READ "${PNG}" ihdr OFFSET 16 LIMIT 8 HEX)
  string(SUBSTRING "${ihdr}" 0 8 w_hex)
  string(SUBSTRING "${ihdr}" 8 8 h_hex)
  math(EXPR w "0x${w_hex}")
  math(EXPR h "0x${h_hex}")
  if(NOT "${w}x${h}" STREQUAL "${PNG_SIZE}")
    message(FATAL_ERROR "${PNG} is ${w}x${h}, expected ${PNG_SIZE}")
  endif()
endif()
