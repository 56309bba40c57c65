# render_scene.cmake - one corpus render test (run with cmake -P).
#
#   cmake -DRAST=rast -DPIXEL=pixel_check -DSCENE=x.scene -DOUT=x.png
#         -DWIDTH=W -DHEIGHT=H -P render_scene.cmake
#
# Renders SCENE with `rast render -q SCENE -o OUT` and checks that rast
# exits 0, that OUT exists and is not empty, and that it decodes as a PNG of
# WIDTH x HEIGHT (pixel_check --size). The old OUT is removed first, so a
# stale picture from an earlier run can never pass.
foreach(var RAST PIXEL SCENE OUT WIDTH HEIGHT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "render_scene.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE ${OUT})
execute_process(COMMAND ${RAST} render -q ${SCENE} -o ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rast render ${SCENE} exited ${rc}\n--- stdout:\n${out}\n--- stderr:\n${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "rast render ${SCENE} exited 0 but wrote no ${OUT}")
endif()
file(SIZE ${OUT} bytes)
if(bytes EQUAL 0)
  message(FATAL_ERROR "${OUT} is empty")
endif()
execute_process(COMMAND ${PIXEL} ${OUT} --size ${WIDTH} ${HEIGHT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out}${err}")
endif()
message(STATUS "${OUT}: ${bytes} bytes, ${WIDTH}x${HEIGHT}")
