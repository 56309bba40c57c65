# regenerate.cmake: runs meshgen with ARGS (separated by @@) into OUT and
# fails unless OUT holds the same bytes as EXPECTED.
#   cmake -DMESHGEN=... -DARGS=soup@@1@@... -DOUT=... -DEXPECTED=... -P regenerate.cmake
string(REPLACE "@@" ";" args "${ARGS}")
execute_process(COMMAND ${MESHGEN} ${args} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "meshgen ${args} exited with ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${EXPECTED} RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "meshgen ${args} no longer writes ${EXPECTED} (see ${OUT})")
endif()
