# Running out of memory at every allocation (docs/testing.md), label
# `alloc`.
#
# rast_failalloc and rast_diff_failalloc are rast and rast-diff linked with
# fail_alloc.c, which makes the Nth memory request (malloc, calloc,
# realloc, aligned_alloc, strdup, mmap, pthread_create, ...) fail when
# RAST_FAIL_ALLOC=N. alloc_sweep.py counts the K requests of a few renders
# and a comparison, then runs each K times, failing request 1, 2, ..., K in
# turn: each run must end in one clear error and leave the outputs as they
# were, or (when the program recovers) give what the run that failed
# nothing gave, with no crash and, in the sanitizer build, no leak.
#
# The ThreadSanitizer build leaves it out: it checks races, not memory.
if(RAST_SANITIZE_THREAD)
  return()
endif()
find_program(RAST_ALLOC_PYTHON3 python3)
if(NOT RAST_ALLOC_PYTHON3)
  message(WARNING "python3 not found: alloc_fail_every_site is not run")
  return()
endif()

add_executable(rast_failalloc ${RAST_CLI_SOURCES} ${CMAKE_CURRENT_LIST_DIR}/fail_alloc.c)
target_include_directories(rast_failalloc PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(rast_failalloc PRIVATE rast_internal rast_args ${CMAKE_DL_LIBS})
rast_set_warnings(rast_failalloc)

set(RAST_DIFF_DIR ${PROJECT_SOURCE_DIR}/tools/rast-diff)
add_executable(rast_diff_failalloc ${RAST_DIFF_DIR}/main.c ${RAST_DIFF_DIR}/options.c
                                   ${CMAKE_CURRENT_LIST_DIR}/fail_alloc.c)
target_link_libraries(rast_diff_failalloc PRIVATE rast_internal rast_args ${CMAKE_DL_LIBS})
rast_set_warnings(rast_diff_failalloc)

add_test(NAME alloc_fail_every_site
         COMMAND ${RAST_ALLOC_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/alloc_sweep.py
                 $<TARGET_FILE:rast_failalloc> $<TARGET_FILE:rast_diff_failalloc>
                 ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tests/alloc-work)
set_tests_properties(alloc_fail_every_site PROPERTIES LABELS alloc TIMEOUT 600)
