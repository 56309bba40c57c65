# expect_lines.cmake - run a command and find lines of its output in order
# (run with cmake -P).
#
#   cmake "-DCMD=prog@@arg@@..." "-DLINES=regex1@@regex2@@..." [-DSTREAM=stdout|stderr]
#         -P expect_lines.cmake
#
# The command must exit 0. Its output (stdout unless STREAM says otherwise)
# is cut into lines, and each regular expression must match some line
# after the line the previous one matched: the expressions are found in
# the order given, each on one line. ("@@" separates the items, since the
# patterns hold characters that CMake's lists would split on.)
foreach(var CMD LINES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_lines.cmake needs -D${var}=...")
  endif()
endforeach()
if(NOT DEFINED STREAM)
  set(STREAM stdout)
endif()

string(REPLACE "@@" ";" cmd "${CMD}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${cmd} exited ${rc}\n--- stderr:\n${err}")
endif()
if(STREAM STREQUAL "stderr")
  set(text "${err}")
else()
  set(text "${out}")
endif()

# One list item per line; a semicolon in the output would split a line in
# two, which only makes the lines shorter.
string(REPLACE ";" "," text "${text}")
string(REPLACE "\n" ";" lines "${text}")
list(LENGTH lines count)

string(REPLACE "@@" ";" patterns "${LINES}")
set(at 0)
foreach(pattern IN LISTS patterns)
  set(found -1)
  set(i ${at})
  while(i LESS count)
    list(GET lines ${i} line)
    if(line MATCHES "${pattern}")
      set(found ${i})
      break()
    endif()
    math(EXPR i "${i} + 1")
  endwhile()
  if(found LESS 0)
    message(FATAL_ERROR "no line matching /${pattern}/ after line ${at} of the ${STREAM} of\n"
                        "  ${cmd}\n--- ${STREAM}:\n${text}")
  endif()
  math(EXPR at "${found} + 1")
endforeach()
