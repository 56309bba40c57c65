# The documentation's citations: the notes' misprints are cited by their
# anchor in docs/errata.md, every cited entry exists there, and nothing
# points at an errata file outside the tree (tests/docs/check_errata_refs.py).
find_program(RAST_DOCS_PYTHON3 python3)
if(RAST_DOCS_PYTHON3)
  add_test(NAME docs_errata_references
           COMMAND ${RAST_DOCS_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_errata_refs.py
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_errata_checker_self_test
           COMMAND ${RAST_DOCS_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_errata_refs.py --self-test)
  set_tests_properties(docs_errata_references docs_errata_checker_self_test
                       PROPERTIES LABELS docs)
else()
  message(WARNING "python3 not found: docs_errata_references is not run")
endif()
