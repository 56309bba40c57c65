# Real-world OBJ files: every one of Debian's assimp-testmodels and
# glmark2-data renders or fails with the located error corpus.txt lists.
add_test(NAME obj_corpus
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/corpus.sh $<TARGET_FILE:rast_cli>
                 ${CMAKE_BINARY_DIR}/tests/obj-corpus ${CMAKE_CURRENT_LIST_DIR}/corpus.txt)
set_tests_properties(obj_corpus PROPERTIES LABELS "obj;cli" SKIP_RETURN_CODE 77 TIMEOUT 300)

# What exporters write: drawn, the skipped statements warned of once per
# kind (not with -q).
set(RAST_OBJ_WORK ${CMAKE_BINARY_DIR}/tests/obj-work)
file(MAKE_DIRECTORY ${RAST_OBJ_WORK})
add_test(NAME obj_exporter_warns
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh --code 0
                 --stderr "exporter\\.obj:11:1: warning: 'lod' skipped.*exporter\\.obj:12:1: warning: 'usemap' skipped.*exporter\\.obj:18:1: warning: 'vp' skipped.*:19:1: warning: 'cstype'.*:20:1: warning: 'deg'.*:21:1: warning: 'curv'.*:22:1: warning: 'end' skipped"
                 --exists ${RAST_OBJ_WORK}/exporter.png
                 -- ${PROJECT_SOURCE_DIR}/tests/osmesa/stderr_joined.sh $<TARGET_FILE:rast_cli> render
                 ${CMAKE_CURRENT_LIST_DIR}/exporter.scene -o ${RAST_OBJ_WORK}/exporter.png)
add_test(NAME obj_exporter_quiet
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh --code 0 --no-stderr
                 -- $<TARGET_FILE:rast_cli> render -q ${CMAKE_CURRENT_LIST_DIR}/exporter.scene
                 -o ${RAST_OBJ_WORK}/exporter-quiet.png)
set_tests_properties(obj_exporter_warns obj_exporter_quiet PROPERTIES LABELS "obj;cli")
