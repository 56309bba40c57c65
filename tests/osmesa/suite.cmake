# Tests of rast-osmesa, the OpenGL reference renderer (docs/validation.md),
# and of the llvmpipe facts rast's rasteriser copies (docs/llvmpipe-facts.md).
#
#   osmesa_cli_*      exit codes, messages, --verbose, files left alone
#   osmesa_render_*   tiny scenes rendered, known pixels checked
#   osmesa_matrices   GL's matrices (built by GL's calls) against rast's
#   osmesa_probe_*    the measured llvmpipe facts, pinned
if(NOT TARGET rast-osmesa)
  return()
endif()

# PkgConfig::OSMESA: found by cmake/osmesa.cmake (rast-osmesa exists only then).

set(OSM_DIR ${CMAKE_CURRENT_LIST_DIR})
set(OSM_WORK ${CMAKE_BINARY_DIR}/tests/osmesa-work)
file(MAKE_DIRECTORY ${OSM_WORK})
file(WRITE ${OSM_WORK}/keep.png "not really a png, and it must stay this way\n")

# Mesa's OSMesa and LLVM keep some memory until exit: suppress those leaks
# (only theirs) so that the sanitizer build still catches rast's.
set(OSM_ENV "LSAN_OPTIONS=suppressions=${OSM_DIR}/lsan.supp:print_suppressions=0")

add_executable(osmesa_png_pixel ${OSM_DIR}/png_pixel.c)
target_link_libraries(osmesa_png_pixel PRIVATE rast_internal)
rast_set_test_warnings(osmesa_png_pixel)

add_executable(test_gl_matrices ${OSM_DIR}/test_gl_matrices.c
                                ${PROJECT_SOURCE_DIR}/tools/rast-osmesa/gl_scene.c)
target_include_directories(test_gl_matrices PRIVATE ${PROJECT_SOURCE_DIR}/tools/rast-osmesa
                           ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_gl_matrices PRIVATE rast_test_support PkgConfig::OSMESA)
rast_set_test_warnings(test_gl_matrices)

set(OSM $<TARGET_FILE:rast-osmesa>)
set(PROBE $<TARGET_FILE:rast-osmesa-probe>)
set(PIXEL $<TARGET_FILE:osmesa_png_pixel>)
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
set(CHECK ${OSM_DIR}/render_check.sh)
set(W ${OSM_WORK})

function(osm_test name)
  add_test(NAME osmesa_${name} COMMAND ${ARGN})
  set_tests_properties(osmesa_${name} PROPERTIES LABELS osmesa ENVIRONMENT "${OSM_ENV}")
endfunction()

# ---- the command line ----
osm_test(cli_help ${EXPECT} --code 0 --stdout "usage: rast-osmesa" --no-stderr -- ${OSM} --help)
osm_test(cli_unknown_option ${EXPECT} --code 2 --stderr "unknown option '--frobnicate'"
         --absent ${W}/unknown.png -- ${OSM} --frobnicate -o ${W}/unknown.png)
osm_test(cli_needs_output ${EXPECT} --code 2 --stderr "no output file" -- ${OSM} ${OSM_DIR}/order.scene)
osm_test(cli_bad_size ${EXPECT} --code 2 --stderr "--size" --absent ${W}/bad-size.png
         -- ${OSM} --size 0x10 -o ${W}/bad-size.png)
osm_test(cli_png_level ${PROJECT_SOURCE_DIR}/tests/cli/png_level.sh ${OSM} ${W}
         ${OSM_DIR}/order.scene --size 64x48)
osm_test(cli_bad_png_level ${EXPECT} --code 2 --stderr "--png-level wants a whole number from 0 to 9, not '10'"
         --untouched ${W}/keep.png -- ${OSM} --png-level 10 -o ${W}/keep.png)
osm_test(cli_two_scenes ${EXPECT} --code 2 --stderr "more than one scene"
         -- ${OSM} a.scene b.scene -o ${W}/x.png)
# A scene error: the parser's located message, exit 1, the output untouched.
osm_test(cli_bad_scene ${EXPECT} --code 1 --stderr "bad\\.scene:3:1: error: " --no-stdout
         --untouched ${W}/keep.png -- ${OSM} ${OSM_DIR}/bad.scene -o ${W}/keep.png)
osm_test(cli_bad_scene_new_file ${EXPECT} --code 1 --stderr "bad\\.scene:3:1: error: "
         --absent ${W}/bad-new.png -- ${OSM} ${OSM_DIR}/bad.scene -o ${W}/bad-new.png)
osm_test(cli_missing_scene ${EXPECT} --code 1 --stderr "no-such\\.scene.*error"
         --untouched ${W}/keep.png -- ${OSM} ${W}/no-such.scene -o ${W}/keep.png)
# A depth picture that cannot be written leaves an existing OUT.png alone:
# both files are staged before either is renamed into place.
file(MAKE_DIRECTORY ${W}/depth-is-a-folder.png)
osm_test(cli_depth_fails_keeps_output ${EXPECT} --code 1
         --stderr "depth-is-a-folder\\.png: error: cannot write: Is a directory"
         --untouched ${W}/keep.png -- ${OSM} --size 16x16 -o ${W}/keep.png
         --depth-out ${W}/depth-is-a-folder.png)
# A render error (a viewport larger than OpenGL takes): exit 1, nothing written.
osm_test(cli_render_error ${EXPECT} --code 1 --stderr "rast-osmesa: error: the viewport"
         --untouched ${W}/keep.png -- ${OSM} ${OSM_DIR}/huge-viewport.scene -o ${W}/keep.png)
osm_test(cli_unwritable ${EXPECT} --code 1 --stderr "error"
         -- ${OSM} ${OSM_DIR}/order.scene -o ${W}/no/such/folder/out.png)
osm_test(cli_quiet ${EXPECT} --code 0 --no-stderr --no-stdout --exists ${W}/quiet.png
         -- ${OSM} ${OSM_DIR}/order.scene -o ${W}/quiet.png)
# --verbose: the renderer, Mesa's version and LP_NUM_THREADS, then every call
# (the lines joined, so that one pattern can follow them in order).
set(OSM_JOINED ${OSM_DIR}/stderr_joined.sh)
osm_test(cli_verbose ${EXPECT} --code 0
         --stderr "GL_RENDERER llvmpipe.* GL_VERSION .*Mesa [0-9]+\\.[0-9]+.* LP_NUM_THREADS (unset|[0-9]+) "
         -- ${OSM_JOINED} ${OSM} ${OSM_DIR}/order.scene -o ${W}/verbose.png --verbose)
# Rotate z 90 then translate (1, 0, -2) in the scene: GL gets them reversed.
osm_test(cli_verbose_calls ${EXPECT} --code 0
         --stderr "glScaled\\(1, 1, -1\\) +glFrustum\\(-1, 1, -1, 1, 1, 10\\) .*glLoadIdentity\\(\\) +glTranslated\\(1, 0, -2\\) +glRotated\\(90, 0, 0, 1\\) +glScaled\\(0.25, 0.25, 0.25\\) +glTranslated\\(-0.5, -0.5, -0.5\\)"
         -- ${OSM_JOINED} ${OSM} ${OSM_DIR}/order.scene -o ${W}/calls.png -v)
add_test(NAME osmesa_cli_verbose_threads
         COMMAND ${EXPECT} --code 0 --stderr "LP_NUM_THREADS 1"
         -- ${OSM} ${OSM_DIR}/order.scene -o ${W}/threads.png --verbose)
set_tests_properties(osmesa_cli_verbose_threads PROPERTIES LABELS osmesa
                     ENVIRONMENT "${OSM_ENV};LP_NUM_THREADS=1")
osm_test(cli_default_scene ${CHECK} ${OSM} ${PIXEL} ${W}/default.png -- --size 512 512)
osm_test(cli_size ${CHECK} ${OSM} ${PIXEL} ${W}/size.png ${OSM_DIR}/order.scene --size 32x16
         -- --size 32 16)
osm_test(cli_depth_out ${EXPECT} --code 0 --exists ${W}/depth.png --exists ${W}/depth-colour.png
         -- ${OSM} ${OSM_DIR}/depth.scene -o ${W}/depth-colour.png --depth-out ${W}/depth.png)

# ---- pictures ----
# order.scene: one marker per transform kind (the scene says where each lands).
osm_test(render_order ${CHECK} ${OSM} ${PIXEL} ${W}/order.png ${OSM_DIR}/order.scene --
         48 32 \#ff0000  32 56 \#00ff00  28 16 \#0000ff  48 16 \#ffff00
         56 20 \#ff00ff  12 32 \#00ffff  20 52 \#ffffff  8 48 \#ff8000
         24 32 \#808080  16 24 \#8000ff
         # where the first two would be with the calls in the scene's order
         32 48 \#000000  56 32 \#000000
         # the background, opaque black
         0 0 \#000000ff  63 63 \#000000ff)
osm_test(render_order_rgb ${CHECK} ${OSM} ${PIXEL} ${W}/order-rgb.png ${OSM_DIR}/order.scene --rgb --
         48 32 \#ff0000ff  0 0 \#000000ff)
# depth.scene: the z flip and GL_GREATER keep the nearer square; depth off
# draws without testing or writing.
osm_test(render_depth ${CHECK} ${OSM} ${PIXEL} ${W}/depth2.png ${OSM_DIR}/depth.scene --
         20 32 \#ff0000  38 32 \#0000ff  50 32 \#ffff00  32 8 \#40404080)
# state.scene: flat shading takes the last vertex; culling in window space.
osm_test(render_state ${CHECK} ${OSM} ${PIXEL} ${W}/state.png ${OSM_DIR}/state.scene --
         12 12 \#0000ff  44 12 \#000000  12 44 \#000000  44 44 \#00ff00
         # smooth: the centroid of red, green, blue
         51 53 \#555555)
# prims.scene: a line and a point, one pixel wide.
osm_test(render_prims ${CHECK} ${OSM} ${PIXEL} ${W}/prims.png ${OSM_DIR}/prims.scene --
         32 40 \#ffffff  32 41 \#000000  32 39 \#000000  16 40 \#ffffff  47 40 \#000000
         36 24 \#ffff00  37 24 \#000000  35 24 \#000000  36 25 \#000000  36 23 \#000000)
# viewport.scene: a viewport with fractional corners, window [3.5, 13]^2.
osm_test(render_viewport ${CHECK} ${OSM} ${PIXEL} ${W}/viewport.png ${OSM_DIR}/viewport.scene --
         3 3 \#ffffff  12 12 \#ffffff  2 3 \#000000  3 2 \#000000  13 12 \#000000  12 13 \#000000)
# camera.scene: a look-at camera with a field of view and an aspect.
osm_test(render_camera ${CHECK} ${OSM} ${PIXEL} ${W}/camera.png ${OSM_DIR}/camera.scene --
         40 20 \#ff0000  60 20 \#00ff00  40 30 \#0000ff  20 10 \#000000)

# ---- GL's matrices against rast's ----
add_test(NAME osmesa_matrices COMMAND test_gl_matrices)
set_tests_properties(osmesa_matrices PROPERTIES LABELS osmesa
                     ENVIRONMENT "${OSM_ENV};CMOCKA_MESSAGE_OUTPUT=STDOUT")

# ---- the llvmpipe facts of docs/llvmpipe-facts.md ----
function(osm_probe name section regex)
  osm_test(probe_${name} ${PROBE} ${section})
  set_tests_properties(osmesa_probe_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
osm_probe(order order "bottom row\\).*last vertex\\).*last vertex\\).*first row = bottom row.*drawn \\(front\\)")
osm_probe(fill fill "y=4 \\.\\.BBA\\.\\.\\.\n  y=3 \\.\\.BAA\\.\\.\\.\n  y=2 \\.\\.AAA\\.\\.\\.")
osm_probe(fill_model fill "fact: 3000 covered exactly the model's pixels.*fact: 100 covered exactly the model's pixels")
osm_probe(snap snap "fact: 16 of 16 ties went to the even 1/256 step")
osm_probe(color color "765 of 765 tie floats; 2000 random c: 2000 round\\(255c exact\\), 2000 the model")
osm_probe(depth depth "2000 random z in \\[0,1\\]: [0-9]+ stored round\\(z_w\\*\\(2\\^24-1\\)\\), 2000 the model")
osm_probe(points points "fact: points light pixel \\(floor\\(x\\), floor\\(y\\)\\) of x rounded half up, y rounded half down, to 1/256")
osm_probe(lines lines "2000 random segments in 16x16 .*: 1998 light exactly the diamond-exit pixels")
osm_probe(lines_float lines "float set-up \\(424[^\n]*: \\(424,212\\) \\(425,212\\) \\(426,213\\);.*float set-up \\(297[^\n]*: \\(299,183\\) \\(298,184\\) \\(297,185\\) \\(297,186\\);")
osm_probe(window window "fact: 2160 of 2160 points light the row of y_c = fl\\(fl\\(s y\\) - 1\\), y_down = fma\\(y_c, -h/2, fb_h - h/2\\)")
osm_probe(persp persp "91 pixels: colour = round\\(255 \\* perspective-correct\\) at 91.*127048 pixels: colour = round\\(255 c\\) \\(c perspective-correct\\) at 127039.*exact ties .* up 2 0 159, down 22 0 0")
osm_probe(viewport viewport "glViewportIndexedf\\(0, 1\\.5, 1\\.5, 5, 5\\) = window x 1\\.5\\.\\.6\\.5, quad over NDC \\+-4: pixels x 1\\.\\.5")
# The same picture whatever the number of llvmpipe threads.
foreach(threads 1 2 4)
  add_test(NAME osmesa_probe_hash_${threads} COMMAND ${PROBE} hash)
  set_tests_properties(osmesa_probe_hash_${threads} PROPERTIES LABELS osmesa
    ENVIRONMENT "${OSM_ENV};LP_NUM_THREADS=${threads}"
    PASS_REGULAR_EXPRESSION "colour 3f7ccbbbbfe9e478 depth a089b3a7c247f623")
endforeach()
