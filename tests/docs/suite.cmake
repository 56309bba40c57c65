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
  # docs/maths.md gives a command for every example and exercise of the
  # notes: each is run and its answer checked, and the notes' text (when it
  # is at RAST_NOTES_TEXT) says which places must be listed.
  set(RAST_NOTES_TEXT "${PROJECT_SOURCE_DIR}/../shared/notes/cmp502-notes.txt"
      CACHE FILEPATH "The notes as text, for the list of their examples and exercises")
  set(notes_arg -)
  if(EXISTS ${RAST_NOTES_TEXT})
    set(notes_arg ${RAST_NOTES_TEXT})
  else()
    message(STATUS "RAST_NOTES_TEXT not found: docs_maths_commands does not check the list")
  endif()
  add_test(NAME docs_maths_commands
           COMMAND ${RAST_DOCS_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_maths_commands.py
                   ${PROJECT_SOURCE_DIR} ${notes_arg} $<TARGET_FILE:rast_cli>)
  add_test(NAME docs_maths_commands_self_test
           COMMAND ${RAST_DOCS_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_maths_commands.py --self-test)
  set_tests_properties(docs_maths_commands docs_maths_commands_self_test PROPERTIES LABELS docs)
else()
  message(WARNING "python3 not found: docs_errata_references is not run")
endif()
