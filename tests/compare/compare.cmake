# compare.cmake - one comparison test of tests/compare/ (docs/validation.md),
# made with rast_add_image_test (cmake/RastImageTest.cmake), rast-osmesa
# rendering the reference at test time. Included by suite.cmake and by the
# selftest's project (tests/compare/selftest/), so both make the same tests.
#
#   rast_compare(NAME test [SCENE file] OUT dir RAST prog OSMESA prog
#                [DEPTH] [NOTE text] POLICY option...)
#
# Without SCENE both programs draw their embedded default scene (rast render
# and rast-osmesa given no scene file), and no scene-path is written.
#
# A picture comparison writes into OUT:
#   rast.png      rast render SCENE
#   osmesa.png    rast-osmesa SCENE (the reference)
#   diff.png      rast-diff's picture: OSMesa | differences | rast
#   result.json   rast-diff --json, or the ERROR report of a failed renderer
#   labels.txt    the boxes of the scene's labels (rast render --label-boxes):
#                 OpenGL has no call for them, so each is a rast-diff --mask
#   circle.txt    a circular 2D window's viewport circle (rast render
#                 --circle-mask), empty for other scenes: OpenGL has no
#                 circular clip, so the pixels outside it are masked
#                 (rast-diff --mask-outside-ellipse); test_window2d_circle
#                 checks rast's pixels there on their own
#   rast.log, osmesa.log   the renderers' messages
#   scene-path    the scene file's absolute path, for the gallery's caption
#                 (written at configure time)
# diff.png and result.json are kept after a pass too: the gallery shows them.
#
# DEPTH compares the z-buffers instead: rast-depth.png and osmesa-depth.png
# (--depth-out, 16-bit grey), judged under the same POLICY; no masks, and
# diff.png and result.json are left only when the buffers differ.
function(rast_compare)
  cmake_parse_arguments(PARSE_ARGV 0 C "DEPTH" "NAME;SCENE;OUT;RAST;OSMESA;NOTE" "POLICY")
  if(C_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rast_compare(${C_NAME}): unknown arguments ${C_UNPARSED_ARGUMENTS}")
  endif()
  if(C_SCENE)
    cmake_path(ABSOLUTE_PATH C_SCENE)
  endif()
  file(MAKE_DIRECTORY ${C_OUT})
  set(judge DIFF_OUT ${C_OUT}/diff.png JSON_OUT ${C_OUT}/result.json
    COMMAND_LOG ${C_OUT}/rast.log REFERENCE_LOG ${C_OUT}/osmesa.log DIFF_OPTIONS ${C_POLICY})
  if(C_DEPTH)
    rast_add_image_test(NAME ${C_NAME}
      COMMAND ${C_RAST} render ${C_SCENE} -o ${C_OUT}/rast.png
        --depth-out ${C_OUT}/rast-depth.png -q
      OUTPUT ${C_OUT}/rast-depth.png
      REFERENCE_COMMAND ${C_OSMESA} ${C_SCENE} -o ${C_OUT}/osmesa.png --depth-out @REFERENCE@
      REFERENCE ${C_OUT}/osmesa-depth.png NOTE "${C_NOTE}" ${judge})
    return()
  endif()
  if(C_SCENE)
    file(WRITE ${C_OUT}/scene-path "${C_SCENE}\n")
  endif()
  rast_add_image_test(NAME ${C_NAME}
    COMMAND ${C_RAST} render ${C_SCENE} -o ${C_OUT}/rast.png --label-boxes ${C_OUT}/labels.txt
      --circle-mask ${C_OUT}/circle.txt
    OUTPUT ${C_OUT}/rast.png MASK_FILE ${C_OUT}/labels.txt ELLIPSE_MASK_FILE ${C_OUT}/circle.txt
    REFERENCE_COMMAND ${C_OSMESA} ${C_SCENE} -o @REFERENCE@
    REFERENCE ${C_OUT}/osmesa.png KEEP_REPORT NOTE "${C_NOTE}" ${judge})
endfunction()
