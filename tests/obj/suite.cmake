# Real-world OBJ files: every one of Debian's assimp-testmodels and
# glmark2-data renders or fails with the located error corpus.txt lists.
add_test(NAME obj_corpus
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/corpus.sh $<TARGET_FILE:rast_cli>
                 ${CMAKE_BINARY_DIR}/tests/obj-corpus ${CMAKE_CURRENT_LIST_DIR}/corpus.txt)
set_tests_properties(obj_corpus PROPERTIES LABELS "obj;cli" SKIP_RETURN_CODE 77 TIMEOUT 300)
