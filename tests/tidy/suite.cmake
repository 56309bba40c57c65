# The code's tidiness: no two files of the library share a block of six
# lines, as written or by shape (tests/tidy/shared_blocks.py).
add_test(NAME src_shares_no_block
  COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/shared_blocks.py ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(src_shares_no_block PROPERTIES LABELS tidy)
