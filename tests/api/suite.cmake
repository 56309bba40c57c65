# The public maths headers against the written convention of docs/api.md:
# the object first, outputs last, angles named for what they are with a _rad
# twin each, a constructor for every struct a caller builds.
find_program(RAST_API_PYTHON3 python3)
if(RAST_API_PYTHON3)
  add_test(NAME api_convention
           COMMAND ${RAST_API_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_convention.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(api_convention PROPERTIES LABELS unit)
else()
  message(WARNING "python3 not found: api_convention is not run")
endif()
