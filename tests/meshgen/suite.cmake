# Tests of tools/meshgen, the generator of scenes/models/ (label `meshgen`):
#
#   meshgen_regenerates_<file>  each generated file of scenes/models/ holds
#                               the very bytes meshgen writes for the command
#                               in its first lines (torus-knot.obj: the
#                               command below), so the files can be made
#                               again and the generators are deterministic
#   meshgen_check_<kind>        a small output of each generator keeps what
#                               meshgen.c promises (check_mesh.py): corners
#                               on whole pixels inside the image, areas and
#                               lengths, one depth level each, palette
#                               colours; for clipped, every triangle crosses
#                               the near plane, lies in a plane of its own,
#                               and its clipped corners keep off the
#                               snapping ties (an independent clipper)
#   meshgen_usage_*, meshgen_fit_*  bad arguments: one error line, exit 2
#                               (1 when the shapes cannot fit), nothing written
if(NOT TARGET meshgen)
  return()
endif()

set(MESHGEN_DIR ${CMAKE_CURRENT_LIST_DIR})
set(MESHGEN_OUT ${CMAKE_BINARY_DIR}/tests/meshgen-out)
file(MAKE_DIRECTORY ${MESHGEN_OUT})
set(MESHGEN $<TARGET_FILE:meshgen>)
set(MODELS ${PROJECT_SOURCE_DIR}/scenes/models)

function(meshgen_regenerate file args)
  string(REPLACE ";" "@@" args "${args}")
  add_test(NAME meshgen_regenerates_${file}
    COMMAND ${CMAKE_COMMAND} -DMESHGEN=${MESHGEN} -DARGS=${args} -DOUT=${MESHGEN_OUT}/${file}
            -DEXPECTED=${MODELS}/${file} -P ${MESHGEN_DIR}/regenerate.cmake)
  set_tests_properties(meshgen_regenerates_${file} PROPERTIES LABELS meshgen)
endfunction()

# torus-knot.obj predates the command line in the header.
meshgen_regenerate(torus-knot.obj "torus-knot;2;3;400;64;1;0.18")
# Every other file that names its meshgen command.
file(GLOB MESHGEN_MODELS CONFIGURE_DEPENDS ${MODELS}/*)
foreach(model IN LISTS MESHGEN_MODELS)
  file(STRINGS ${model} command LIMIT_INPUT 2000 LIMIT_COUNT 1 REGEX "^#     meshgen ")
  if(command)
    get_filename_component(file ${model} NAME)
    string(REGEX REPLACE "^#     meshgen " "" command "${command}")
    separate_arguments(command UNIX_COMMAND "${command}")
    meshgen_regenerate(${file} "${command}")
  endif()
endforeach()

find_program(RAST_MESHGEN_PYTHON3 python3)
if(RAST_MESHGEN_PYTHON3)
  # meshgen_check(KIND OUTPUT SEED ARGS...): meshgen KIND SEED ARGS > OUTPUT,
  # then check_mesh.py KIND OUTPUT ARGS.
  function(meshgen_check kind out)
    add_test(NAME meshgen_check_${kind}
      COMMAND ${MESHGEN_DIR}/check.sh ${MESHGEN} ${RAST_MESHGEN_PYTHON3} ${MESHGEN_OUT}/${out}
              ${kind} ${ARGN})
    set_tests_properties(meshgen_check_${kind} PROPERTIES LABELS meshgen)
  endfunction()
  meshgen_check(soup check-soup.obj 7 2000 650 640 360)
  meshgen_check(lines check-lines.scene 7 2000 40 640 360)
  meshgen_check(clipped check-clipped.obj 7 2000 640 360)
endif()

# ---- bad arguments ----
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
function(meshgen_bad name code reason)
  add_test(NAME meshgen_${name} COMMAND ${EXPECT} --code ${code} --no-stdout
           --stderr "^meshgen: error: ${reason}" -- ${MESHGEN} ${ARGN})
  set_tests_properties(meshgen_${name} PROPERTIES LABELS meshgen)
endfunction()
meshgen_bad(usage_none 2 "name a generator")
meshgen_bad(usage_unknown 2 "unknown generator 'cube'" cube 1 2)
meshgen_bad(usage_count 2 "'soup' takes 5 arguments, not 4" soup 1 10 650 64)
meshgen_bad(usage_seed 2 "SEED must be a whole number from 0 to [0-9]+, not '-1'"
            soup -1 10 650 64 64)
meshgen_bad(usage_count_zero 2 "COUNT must be a whole number from 1 to 3000000, not '0'"
            soup 1 0 650 64 64)
meshgen_bad(usage_area_word 2 "AREA must be a number above 0 and at most 1e\\+08, not 'big'"
            soup 1 10 big 64 64)
meshgen_bad(usage_width 2 "WIDTH must be a whole number from 1 to 16384, not '64.5'"
            lines 1 10 20 64.5 64)
meshgen_bad(usage_length 2 "LENGTH must be a number above 2 and at most 100000, not 'nan'"
            lines 1 10 nan 64 64)
meshgen_bad(usage_torus 2 "SIDES must be a whole number from 3 to 100000, not '2'"
            torus-knot 2 3 400 2 1 0.18)
meshgen_bad(fit_soup 1 "triangles of 650 pixels do not fit in 64 x 64" soup 1 10 650 64 64)
meshgen_bad(fit_lines 1 "segments of 100 pixels do not fit in 64 x 64" lines 1 10 100 64 64)
meshgen_bad(fit_clipped 1 "50000 triangles need an image at least [0-9]+ pixels high"
            clipped 1 50000 640 64)
add_test(NAME meshgen_usage_help COMMAND ${EXPECT} --code 0 --no-stderr
         --stdout "^usage: meshgen torus-knot" -- ${MESHGEN} --help)
set_tests_properties(meshgen_usage_help PROPERTIES LABELS meshgen)
