# Running out of memory at every allocation (docs/testing.md).
#
# rast_failalloc is the rast command linked with fail_alloc.c, which makes
# the Nth memory request (malloc, calloc, realloc, aligned_alloc, strdup,
# mmap, pthread_create, ...) fail when RAST_FAIL_ALLOC=N. alloc_sweep.py
# counts the K requests a few renders make, then runs each render K times,
# failing request 1, 2, ..., K in turn: each run must end in one clear
# error and leave the output as it was, or (when rast recovers) write the
# same picture as the run that failed nothing, with no crash and, in the
# sanitizer build, no leak.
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
target_link_libraries(rast_failalloc PRIVATE rast::rast rast_args ${CMAKE_DL_LIBS})
rast_set_warnings(rast_failalloc)

add_test(NAME alloc_fail_every_site
         COMMAND ${RAST_ALLOC_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/alloc_sweep.py
                 $<TARGET_FILE:rast_failalloc> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tests/alloc-work)
set_tests_properties(alloc_fail_every_site PROPERTIES LABELS alloc TIMEOUT 600)
