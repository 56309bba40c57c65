# `rast calc` and the factor block of `rast render --trace`: exact output
# against tests/calc/expected/ (check_output.py). Bad input (located errors,
# exit codes) is in tests/cli/suite.cmake.
find_program(RAST_CALC_PYTHON3 python3)
if(NOT RAST_CALC_PYTHON3)
  message(WARNING "python3 not found: the calc output tests are not run")
  return()
endif()
set(CALC_DIR ${CMAKE_CURRENT_LIST_DIR})

# rast_calc_test(NAME EXPECTED [--from RE --to RE] -- COMMAND...), run in
# tests/calc so that file names in the output are as written here.
function(rast_calc_test name expected)
  add_test(NAME calc_${name}
           COMMAND ${RAST_CALC_PYTHON3} ${CALC_DIR}/check_output.py ${CALC_DIR}/expected/${expected}
                   ${ARGN}
           WORKING_DIRECTORY ${CALC_DIR})
  set_tests_properties(calc_${name} PROPERTIES LABELS calc)
endfunction()

set(RAST_CALC $<TARGET_FILE:rast_cli>)
# §2.6 example (ii): T_-p, R_{45,j+k}, T_p and their product, and a point.
rast_calc_test(rotate_through_point rotate_through_point.txt
               -- ${RAST_CALC} calc "rotate 45 about 0 1 1 through 0 1 0" --point 1 0 0)
# A product in the order written, its inverse, a point both ways, 2 decimals.
rast_calc_test(product_inverse product_inverse.txt
               -- ${RAST_CALC} calc "translate 1 2 3" "rotate z 90" --inverse --point 1 0 0
                  --digits 2)
# §2.7 example 2: the unnormalised reflection leaves w' = 14; the divide.
rast_calc_test(reflect_divide reflect_divide.txt
               -- ${RAST_CALC} calc "reflect normal 2 1 -3 through 1 -1 -1" --point 3 2 1)
# The trace shows each transform with its factors before M_model.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/tests/calc-work)
rast_calc_test(trace_factors trace_factors.txt --from "^transforms as written" --to "^M_model =$"
               -- ${RAST_CALC} render -q --trace factors.scene
                  -o ${CMAKE_BINARY_DIR}/tests/calc-work/factors.png)
# §5.4: the product by the matrix method, M(b) shown.
rast_calc_test(quat_times quat_times.txt
               -- ${RAST_CALC} calc quat "2 + 3i - j + 2k" times "-1 + 2i + j - 3k")
# §6.1 example 4: q, the move to the axis and back, q p q^-1.
rast_calc_test(rotation_through rotation_through.txt
               -- ${RAST_CALC} calc rotation "rotate 60 about 1 2 -1 through 2 1 3" --point 1 0 -2)
# Chapter 4 tutorial 1(g): an expression, then its parts and polar form.
rast_calc_test(complex complex.txt
               -- ${RAST_CALC} calc complex "(2 + i)(3 - 2i)(1 + 2i)/(1 - i)^2")
# Chapter 1 example 2: T_w, S, T_v, their product and the labelled point.
rast_calc_test(window window.txt
               -- ${RAST_CALC} calc window 1 3 2 5 to 0.2 0.5 0.5 0.9 --point 2.5 3.5)
# §3.2.3 example 1: the general Per, the point's image and the test.
rast_calc_test(projection projection.txt
               -- ${RAST_CALC} calc projection "from 1 2 1 onto 1 -2 -3 4" --point 2 -3 4)
