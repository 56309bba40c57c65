# The code's tidiness: no two files of the library share a block of six
# lines, as written or by shape (tests/tidy/shared_blocks.py).
add_test(NAME src_shares_no_block
  COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/shared_blocks.py ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(src_shares_no_block PROPERTIES LABELS tidy)

# The tools share code with the library and with each other only through
# the library (and tests/support for the tests): no block of six lines
# appears twice across src/ and tools/.
add_test(NAME tools_share_no_block
  COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/shared_blocks.py ${PROJECT_SOURCE_DIR}/src
          ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(tools_share_no_block PROPERTIES LABELS tidy)
# The tests share code through tests/support alone.
add_test(NAME tests_share_no_block
  COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/shared_blocks.py ${PROJECT_SOURCE_DIR}/tests)
set_tests_properties(tests_share_no_block PROPERTIES LABELS tidy)
