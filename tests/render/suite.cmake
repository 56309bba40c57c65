# End-to-end tests of `rast render` on the scene corpus (docs/scenes.md),
# label `render` (`ctest -L render`):
#
#   render_<scene>        for every scenes/*.scene (globbed when CMake runs):
#                         rast render exits 0 and writes a PNG of the
#                         scene's size, to tests/render-out/<scene>.png
#   pixel_<scene>_<what>  known pixels of those pictures, each derived from
#                         the scene by hand (the comment says how), checked
#                         with pixel_check; each requires its scene's render
#                         (fixture render_<scene>), so `ctest -j` is safe
#   trace_*               `rast render --trace` prints the notes' numbers
#   bench_parse_<scene>   every scenes/bench/*.scene loads, and every
#                         scenes/bench/scaling/*.scene (bench_parse_scaling_*)
#                         (not rendered: the benchmarks are far too slow for
#                         the sanitizers)
#
# pixel_check takes PNG coordinates: (0, 0) is the TOP-left pixel, y down. A
# scene's window coordinates have y up from the bottom row, so window pixel
# (x, y) of an H-high image is PNG pixel (x, H - 1 - y). Colours are bytes:
# a component c becomes round(255 c). Objects of one colour give it in hex
# (#4d = 77), exact bytes; a value that lands on .5 (a background of 0.1
# is 25.5) may go either way and is checked with --tol 1, as are
# interpolated colours.
set(RENDER_DIR ${CMAKE_CURRENT_LIST_DIR})
set(RENDER_OUT ${CMAKE_BINARY_DIR}/tests/render-out)
file(MAKE_DIRECTORY ${RENDER_OUT})

add_executable(pixel_check ${RENDER_DIR}/pixel_check.c)
target_link_libraries(pixel_check PRIVATE rast_internal)
rast_set_test_warnings(pixel_check)

add_executable(scene_parse_check ${RENDER_DIR}/scene_parse_check.c)
target_link_libraries(scene_parse_check PRIVATE rast_internal)
rast_set_test_warnings(scene_parse_check)

set(RAST_RENDER $<TARGET_FILE:rast_cli>)
set(RENDER_SCENES ${PROJECT_SOURCE_DIR}/scenes)

# ---- every scene of the corpus renders, at its size ----
file(GLOB RAST_CORPUS CONFIGURE_DEPENDS ${RENDER_SCENES}/*.scene)
foreach(scene IN LISTS RAST_CORPUS)
  get_filename_component(name ${scene} NAME_WE)
  # The image size: the scene's `size W H` (a grid's `size S` has one
  # number), else the default 512 x 512.
  set(width 512)
  set(height 512)
  file(STRINGS ${scene} size_lines REGEX "^[ \t]*size[ \t]+[0-9]+[ \t]+[0-9]+[ \t\r]*(#.*)?$")
  if(size_lines)
    list(GET size_lines 0 size_line)
    string(REGEX MATCH "size[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${size_line}")
    set(width ${CMAKE_MATCH_1})
    set(height ${CMAKE_MATCH_2})
  endif()
  add_test(NAME render_${name}
    COMMAND ${CMAKE_COMMAND} -DRAST=${RAST_RENDER} -DPIXEL=$<TARGET_FILE:pixel_check>
            -DSCENE=${scene} -DOUT=${RENDER_OUT}/${name}.png -DWIDTH=${width} -DHEIGHT=${height}
            -P ${RENDER_DIR}/render_scene.cmake)
  set_tests_properties(render_${name} PROPERTIES LABELS render FIXTURES_SETUP render_${name})
endforeach()

# ---- the same bytes whatever the kernel and the number of threads ----
# same_bytes_<scene>: every scene of the corpus, and outside the sanitizer
# build (far too slow there) every benchmark scene too.
set(SAME_SCENES ${RAST_CORPUS})
if(NOT RAST_SANITIZE AND NOT RAST_SANITIZE_THREAD)
  file(GLOB RAST_BENCH_CORPUS CONFIGURE_DEPENDS ${RENDER_SCENES}/bench/*.scene)
  list(APPEND SAME_SCENES ${RAST_BENCH_CORPUS})
endif()
foreach(scene IN LISTS SAME_SCENES)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME same_bytes_${name}
    COMMAND ${RENDER_DIR}/same_bytes.sh ${RAST_RENDER} ${scene} ${RENDER_OUT}/same-bytes)
  set_tests_properties(same_bytes_${name} PROPERTIES LABELS "render;threads" TIMEOUT 600)
endforeach()

# rast_pixel_test(SCENE WHAT X Y R G B [A] [--tol N]): pixel_<SCENE>_<WHAT>.
function(rast_pixel_test scene what)
  set(test pixel_${scene}_${what})
  add_test(NAME ${test} COMMAND pixel_check ${RENDER_OUT}/${scene}.png ${ARGN})
  set_tests_properties(${test} PROPERTIES LABELS render FIXTURES_REQUIRED render_${scene})
endfunction()

# ---- known pixels ----
# default: the background, 0.08 0.08 0.1, opaque, in the corner.
rast_pixel_test(default background 0 0 20 20 26 255 --tol 1)

# clip-volume-3-2-4 (notes §3.2.4): viewport centre (256, 256), 448 wide.
# (3, -2, -3) -> cube (1, -2/3): window (256 + 224, 256 - 224 * 2/3) =
# (480, 106.67), pixel (480, 106), PNG (480, 405), colour #ff4d4d; one
# pixel only. (-2.4, 0.5, -2.6) -> (-12/13, 5/26): window (49.23, 299.08),
# PNG (49, 212), #4dff4d. The background is opaque black.
rast_pixel_test(clip-volume-3-2-4 edge_point 480 405 255 77 77)
rast_pixel_test(clip-volume-3-2-4 edge_point_alone 481 405 0 0 0)
rast_pixel_test(clip-volume-3-2-4 inside_point 49 212 77 255 77)
rast_pixel_test(clip-volume-3-2-4 background 0 0 0 0 0 255)

# projection-orthographic-3-1-1 (notes §3.1.1): 550 x 350, window -3 -1 8 6,
# 50 pixels to a unit of the plane's axes. A' = (29/7, 19/7, -3/7) has
# right . A' = -sqrt 5 = -2.2361 and up . A' = 4.3916 (right = (-1, 0, 2)/sqrt 5,
# up = n x right for n = (-2, 4, -1)/sqrt 21): window (38.20, 269.58),
# PNG (38, 80); B' = (-10/3, 2/3, 19/3): (7.1554, 0.1952) -> (507.77, 59.76),
# PNG (507, 290). Both points are white, drawn without the depth test.
rast_pixel_test(projection-orthographic-3-1-1 image_a 38 80 255 255 255)
rast_pixel_test(projection-orthographic-3-1-1 image_b 507 290 255 255 255)
rast_pixel_test(projection-orthographic-3-1-1 beside_a 40 80 26 26 31)

# projection-per-3-2-3 (notes §3.2.3 example 2): 512 x 384, window
# -4.5 2.5 -0.5 5.5, 128 pixels to a unit. P1' = (2, 10/3, 7/3) in the plane's
# axes (right = (1, 0, -3)/sqrt 10, up = n x right, n = (3, -1, 1)/sqrt 11):
# (-1.5811, 3.9728) -> window (373.6, 188.5), PNG (373, 195); P2' =
# (13/9, 10/3, 4): (-3.3380, 3.9728) -> (148.7, 188.5), PNG (148, 195).
rast_pixel_test(projection-per-3-2-3 image_p1 373 195 255 255 255)
rast_pixel_test(projection-per-3-2-3 image_p2 148 195 255 255 255)

# lines-points: at z = -1, w = 1 and window x = 128 + 128 x, so every point
# written at a pixel centre lights that pixel.
rast_pixel_test(lines-points corner_white 0 255 255 255 255)
rast_pixel_test(lines-points corner_red 255 255 255 0 0)
rast_pixel_test(lines-points corner_green 0 0 0 255 0)
rast_pixel_test(lines-points corner_blue 255 0 77 128 255)
# The rainbow row at window y = 24 (PNG 231): k = 0 red at x 16, k = 5
# green at x 56, k = 10 light blue (#4d80ff) at x 96; its neighbours stay
# black. (The corner blue is #4d80ff too; the scene's labels keep clear of
# every pixel checked here.)
rast_pixel_test(lines-points point_red 16 231 255 0 0)
rast_pixel_test(lines-points point_green 56 231 0 255 0)
rast_pixel_test(lines-points point_blue 96 231 77 128 255)
rast_pixel_test(lines-points point_right_of 17 231 0 0 0)
rast_pixel_test(lines-points point_above 16 230 0 0 0)
# A quarter pixel off centre, (16.25, 12.75): still pixel (16, 12), PNG
# (16, 243); colour #ff8080.
rast_pixel_test(lines-points point_off_centre 16 243 255 128 128)
rast_pixel_test(lines-points point_off_centre_alone 17 243 0 0 0)
# The yellow square from centre (140.5, 140.5) to (240.5, 240.5): its bottom
# side lights window row 140 (PNG 115), its right side column 240; inside
# and just outside it stay black.
rast_pixel_test(lines-points square_bottom 190 115 255 255 0)
rast_pixel_test(lines-points square_right 240 65 255 255 0)
rast_pixel_test(lines-points square_inside 190 65 0 0 0)
rast_pixel_test(lines-points square_outside 241 65 0 0 0)
# The fan's hub, the centre of pixel (72, 120): every line starts there in
# white.
rast_pixel_test(lines-points fan_hub 72 135 255 255 255 --tol 1)
# The clipped red line, window (-64, 102.4) to (140.8, 320): at the centre
# of row 200 it is at x = -64 + 98.1 * 204.8 / 217.6 = 28.33, inside pixel
# 28's diamond: PNG (28, 55), colour 1 0.2 0.2.
rast_pixel_test(lines-points clipped_line 28 55 255 51 51 --tol 1)

# viewport-window (ch.1 example 1(b)): the viewport is window x 128..320,
# y 192..432 (y up), 96 pixels per unit across and 60 up, centre (224, 312)
# = the world point (2, 3). Background 0.08 0.08 0.1; sky 0.45 0.65 0.95.
rast_pixel_test(viewport-window left_of_viewport 127 179 20 20 26 --tol 1)
# window (128, 300): world (1.005, 2.81), sky (the walls start at x = 1.2).
rast_pixel_test(viewport-window left_edge_inside 128 179 115 166 242 --tol 1)
# window (224, 312): the dark marker (#1a1a1a) round P = (2, 3).
rast_pixel_test(viewport-window centre_marker 224 167 26 26 26)
# window (200, 431): world (1.755, 4.99), left of the roof: sky.
rast_pixel_test(viewport-window top_edge_inside 200 48 115 166 242 --tol 1)
rast_pixel_test(viewport-window above_viewport 200 47 20 20 26 --tol 1)
# window (319, 300): world (2.995, 2.808), on the wall, whose corner
# colours are affine in (u, v) = (0.816, 0.920): 0.85 - 0.05u + 0.15v, ...
# = 0.9472 0.8972 0.7972.
rast_pixel_test(viewport-window right_edge_inside 319 179 242 229 203 --tol 1)
rast_pixel_test(viewport-window right_of_viewport 320 179 20 20 26 --tol 1)

# cube-perspective-solid (notes §3.2.1 example 1(a)): x' = x / (z + 1),
# window x = 32 + 448 x'. 'color position' is linear in the point and the
# interpolation is perspective-correct, so a pixel shows the position of the
# point it sees. Window (144, 144), x' = y' = 0.2511: the far face z = 1 at
# x = y = 0.5022: 0.502 0.502 1. Window (400, 200), x' = 0.8225,
# y' = 0.3761: the face x = 1 at z = 1/x' - 1 = 0.2157, y = 0.4573.
rast_pixel_test(cube-perspective-solid far_face 144 367 128 128 255 --tol 1)
rast_pixel_test(cube-perspective-solid side_face 400 311 255 117 55 --tol 1)
rast_pixel_test(cube-perspective-solid background 10 10 26 26 31 255 --tol 1)

# clip-all-six: the plane of A, B, C, cut by the near plane in the upper
# right corner (PNG (511, 0) sees it at z = -0.92) and by the far plane in
# the lower left (z = -31 at PNG (0, 511)): background there. Elsewhere the
# colour is the 3D barycentric blend of A's red, B's green and C's #4d80ff
# (77 128 255) at the point seen (perspective-correct): PNG (0, 0) at
# z = -1.79: 78.2 127.5 251.9; the centre at z = -1.79: 77.6 128.0 251.9;
# PNG (40, 470) at z = -8.65: 80.8 128.0 235.6. The scene's labels stand
# clear of these pixels (their boxes start 4 pixels in from the edges).
rast_pixel_test(clip-all-six near_cut 511 0 26 26 31 --tol 1)
rast_pixel_test(clip-all-six far_cut 0 511 26 26 31 --tol 1)
rast_pixel_test(clip-all-six top_left 0 0 78 128 252 --tol 1)
rast_pixel_test(clip-all-six centre 256 256 78 128 252 --tol 1)
rast_pixel_test(clip-all-six near_far_corner 40 470 81 128 236 --tol 1)

# zbuffer-intersect: the ray through each pixel centre meets two triangles
# well apart in depth; the nearer one's interpolated colour must show (the
# 3D barycentric blend of its corners' colours at the point the ray meets,
# red's top corner 0.85 0.1 0.1 and blue's lower left 0.2 0.4 0.9).
#   (312, 208): red, green 1.30 further along the ray: 230.9 71.9 53.4
#   (200, 288): green, red 1.28 behind: 50.9 181.2 50.9
#   (256, 200): blue, red 0.29 behind: 102.3 153.3 254.9
#   (352, 272): red, blue 1.40 behind: 238.8 98.3 69.2
# The scene's labels stand clear of these pixels.
rast_pixel_test(zbuffer-intersect red_over_green 312 208 231 72 53 --tol 1)
rast_pixel_test(zbuffer-intersect green_over_red 200 288 51 181 51 --tol 1)
rast_pixel_test(zbuffer-intersect blue_over_red 256 200 102 153 255 --tol 1)
rast_pixel_test(zbuffer-intersect red_over_blue 352 272 239 98 69 --tol 1)

# culling: the squares' centres, (gx -+ 0.6, -1.2, 0) for the columns
# gx = -2.4, 0, 2.4, project to PNG x 125/190, 255/320, 385/450, y 219.
# Orange #ff8c26 faces the camera, teal #26bfbf faces away (hex colours,
# so exact bytes); background 0.1 0.1 0.12.
rast_pixel_test(culling back_keeps_front 125 219 255 140 38)
rast_pixel_test(culling back_drops_back 190 219 26 26 31 --tol 1)
rast_pixel_test(culling front_drops_front 255 219 26 26 31 --tol 1)
rast_pixel_test(culling front_keeps_back 320 219 38 191 191)
rast_pixel_test(culling none_keeps_front 385 219 255 140 38)
rast_pixel_test(culling none_keeps_back 450 219 38 191 191)

# quaternion-x-axis (ch.6 examples 1 and 3): the camera at (20, 1, 1.5)
# looking down -x, fov 20, 384 x 384. The markers' centres: (2, 3, 1) white
# at PNG (222, 71); example 1's image (2, -1, 3) red at (101, 312); example
# 3's image (2, 2, 2) blue (0.35 0.55 1) at (161, 131). Each is a cube of
# one colour about 16 pixels across.
rast_pixel_test(quaternion-x-axis start 222 71 230 230 230)
rast_pixel_test(quaternion-x-axis example1 101 312 255 77 77)
rast_pixel_test(quaternion-x-axis example3 161 131 89 140 255 --tol 1)

# quaternion-tilted-axis (ch.6 examples 2 and 4): looking back along
# (1, 2, -1). (1, 0, -2) white at PNG (250, 309); example 2's image
# (-0.664, 0.854, -1.957) green at (299, 245); example 4's image
# (-2.222, 2.955, 0.687) yellow at (266, 87).
rast_pixel_test(quaternion-tilted-axis start 250 309 230 230 230)
rast_pixel_test(quaternion-tilted-axis example2 299 245 77 255 77)
rast_pixel_test(quaternion-tilted-axis example4 266 87 255 230 51)

# reflect-plane-y-2z (ch.2 tutorial 6): (6, 2, 5) orange (1 0.6 0.2)
# projects to window x = 256.0 exactly, PNG y 414, and its image
# (6, 5.2, -1.4) blue (#4d99ff) to PNG y 89; x 254 keeps off the white
# segment on the column x = 256.
rast_pixel_test(reflect-plane-y-2z point 254 414 255 153 51 --tol 1)
rast_pixel_test(reflect-plane-y-2z image 254 89 77 153 255)

# reflect-plane-2x-y-3z (§2.7 example 2): the image of (-1, 0, 1) by the
# notes' matrix, (1.571, 1.286, -2.857), green at PNG (228, 99); the image
# of (3, 2, 1) by 'reflect', (2.714, 1.857, 1.429), red at (295, 305).
rast_pixel_test(reflect-plane-2x-y-3z matrix_image 228 99 77 255 77)
rast_pixel_test(reflect-plane-2x-y-3z reflect_image 295 305 255 77 77)

# ---- the teaching trace ----
# rast_trace_test(NAME ARGS... LINES regex...): `rast ARGS` must exit 0 and
# print lines matching the regexes, in order.
function(rast_trace_test name)
  cmake_parse_arguments(T "" "" "ARGS;LINES" ${ARGN})
  string(REPLACE ";" "@@" cmd "${RAST_RENDER};${T_ARGS}")
  string(REPLACE ";" "@@" lines "${T_LINES}")
  add_test(NAME trace_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DLINES=${lines}"
            -P ${RENDER_DIR}/expect_lines.cmake)
  set_tests_properties(trace_${name} PROPERTIES LABELS render)
endfunction()

# Notes §3.2.4: N(2, 4) = (1 0 0 0; 0 1 0 0; 0 0 3 -1; 0 0 8 0), then
# (3, -2, -3) -> (1, -0.6667, -0.3333), (-2.4, 0.5, -2.6) ->
# (-0.9231, 0.1923, 0.0769), and (1, 3.5, 0.5) outside (w = -0.5).
set(ROW "\\( *")
set(END " *\\)")
rast_trace_test(clip_volume_3_2_4
  ARGS render --trace ${RENDER_SCENES}/clip-volume-3-2-4.scene -o ${RENDER_OUT}/trace-clip.png
  LINES "^N ="
        "${ROW}1 +0 +0 +0${END}" "${ROW}0 +1 +0 +0${END}"
        "${ROW}0 +0 +3 +-1${END}" "${ROW}0 +0 +8 +0${END}"
        "^vertex 0"
        "\\(1(\\.0*)?, -0\\.666[67][0-9]*, -0\\.333[0-9]*\\)"
        "^vertex 1"
        "\\(-0\\.923[0-9]*, 0\\.192[0-9]*, 0\\.0769[0-9]*\\)"
        "^vertex 2"
        "outside")
# Notes §3.1.1 example: T_orth for -2x + 4y - z = 3 is (17 8 -2 0; 8 5 4 0;
# -2 4 20 0; -6 12 -3 21); A(3, 5, -1) -> (87, 57, -9, 21), the image
# (29/7, 19/7, -3/7) = (4.1429, 2.7143, -0.4286), in the plane's axes
# (-sqrt 5, 4.3916); the window -3 -1 8 6 takes that to the cube's
# ((2 (-2.2361) - 5)/11, (2 (4.3916) - 5)/7) = (-0.8611, 0.5404).
rast_trace_test(projection_orthographic_3_1_1
  ARGS render --trace ${RENDER_SCENES}/projection-orthographic-3-1-1.scene
       -o ${RENDER_OUT}/trace-orthographic.png
  LINES "^camera: T_orth onto the plane -2x \\+ 4y - z = 3"
        "^T_orth ="
        "${ROW}17 +8 +-2 +0${END}" "${ROW}8 +5 +4 +0${END}"
        "${ROW}-2 +4 +20 +0${END}" "${ROW}-6 +12 +-3 +21${END}"
        "^vertex 0"
        "^  T_orth +\\(87, 57, -9, 21\\)"
        "^  image +\\(4\\.1429, 2\\.7143, -0\\.4286\\)"
        "^  axes +\\(-2\\.2361, 4\\.3916\\)"
        "^  cube +\\(-0\\.8611, 0\\.5404, ")
# Notes §3.2.3 example 2: the notes' row (-12, -20, -14, -6) for P1, the
# image (2, 10/3, 7/3); the camera's w is 6 (the notes' times -1).
rast_trace_test(projection_per_3_2_3
  ARGS render --trace ${RENDER_SCENES}/projection-per-3-2-3.scene
       -o ${RENDER_OUT}/trace-per.png
  LINES "^camera: Per onto the plane 3x - y \\+ z = 5"
        "^vertex 0"
        "^  Per +\\(-12, -20, -14, -6\\)"
        "^  image +\\(2, 3\\.3333, 2\\.3333\\)"
        "^  clip +\\(.*, 6\\)")
# Chapter 3's projections of single points and a segment, each the notes'
# answer: rast_trace_projection(NAME CAMERA LINES...) runs `--trace` on
# scenes/NAME.scene, finds the camera line CAMERA, then LINES in order.
function(rast_trace_projection name camera)
  string(MAKE_C_IDENTIFIER "${name}" id)
  rast_trace_test(${id}
    ARGS render --trace ${RENDER_SCENES}/${name}.scene -o ${RENDER_OUT}/trace-${name}.png
    LINES "^camera: ${camera}" ${ARGN})
endfunction()
# §3.2.3 example 1: (2, -3, 4) from C(1, 2, 1): the notes' row
# (12, -46, 32, 2), the image (6, -23, 16).
rast_trace_projection(projection-per-3-2-3-example-1 "Per onto the plane x - 2y - 3z = 4"
  "^vertex 0" "^  Per +\\(12, -46, 32, 2\\)$" "^  image +\\(6, -23, 16\\)$")
# §3.2.1 example 2(b), D = 1: the matrix's row for P1 has w = -1 (P1 is
# behind the centre, outside the volume: docs/errata.md ch3-per-ex2b);
# P2 is its own image.
rast_trace_projection(projection-per-k-3-2-1-example-2 "Per_k onto the plane z = 0"
  "^vertex 0" "^  Per_k +\\(-1, 1, 0, -1\\)$" "^  outside the volume"
  "^vertex 1" "^  image +\\(2, -2, 0\\)$")
# Tutorial 1: (-1, 4, 3) onto 5x - 2y + 3z = 2 -> (-4/19, 70/19, 66/19).
rast_trace_projection(projection-orthographic-tutorial-1 "T_orth onto the plane 5x - 2y \\+ 3z = 2"
  "^vertex 0" "^  T_orth +\\(-8, 140, 132, 38\\)$" "^  image +\\(-0\\.2105, 3\\.6842, 3\\.4737\\)$")
# Tutorial 2: onto x + y + 2z = 0, (1, 1, 2) -> O and (-1, 4, -3) ->
# (-0.5, 4.5, -2).
rast_trace_projection(projection-orthographic-tutorial-2 "T_orth onto the plane x \\+ y \\+ 2z = 0"
  "^vertex 0" "^  image +\\(0, 0, 0\\)$" "^vertex 1" "^  T_orth +\\(-3, 27, -12, 6\\)$"
  "^  image +\\(-0\\.5, 4\\.5, -2\\)$")
# Tutorials 6 and 9: (5, 4, -6) onto 2x + 3y - z = 3 from the origin ->
# (15/28, 3/7, -9/14), from (1, -1, 1) -> (5/3, -1/6, -1/6) by the row
# (50, -5, -5, 30).
rast_trace_projection(projection-per-tutorial-6 "Per_n onto the plane 2x \\+ 3y - z = 3"
  "^vertex 0" "^  image +\\(0\\.5357, 0\\.4286, -0\\.6429\\)$")
rast_trace_projection(projection-per-tutorial-9 "Per onto the plane 2x \\+ 3y - z = 3"
  "^vertex 0" "^  Per +\\(50, -5, -5, 30\\)$" "^  image +\\(1\\.6667, -0\\.1667, -0\\.1667\\)$")
# Tutorial 7 (as docs/errata.md ch3-tut7 corrects it): the ends go to
# (2/5)(-1, 2, -4) and (2/15)(1, 5, -9), as points (object 0) and as the
# segment's ends (object 1).
set(TUT7_ENDS "^vertex 0" "^  image +\\(-0\\.4, 0\\.8, -1\\.6\\)$"
  "^vertex 1" "^  image +\\(0\\.1333, 0\\.6667, -1\\.2\\)$")
rast_trace_projection(projection-per-tutorial-7 "Per_n onto the plane x \\+ y - z = 2"
  ${TUT7_ENDS} "^object 1: lines" ${TUT7_ENDS})
# Tutorials 11 and 12: the point's place in the cube, then on the screen
# at 100 (tutorial 11) and 50 (tutorial 12) pixels to the screen's unit:
# (1.094, 1.672) and (2.2, 5.3); tutorial 12's second point is outside.
rast_trace_test(clip_volume_tutorial_11
  ARGS render --trace ${RENDER_SCENES}/clip-volume-tutorial-11.scene
       -o ${RENDER_OUT}/trace-clip-volume-tutorial-11.png
  LINES "^vertex 0" "^  cube +\\(0\\.0625, -0\\.4375, " "^  window +\\(109\\.375, 167\\.1875, ")
rast_trace_test(clip_volume_tutorial_12
  ARGS render --trace ${RENDER_SCENES}/clip-volume-tutorial-12.scene
       -o ${RENDER_OUT}/trace-clip-volume-tutorial-12.png
  LINES "^vertex 0" "^  cube +\\(0\\.1, 0\\.2, " "^  window +\\(110, 265, "
        "^vertex 1" "^  cube +\\(0\\.3333, 1\\.3333, " "^  outside the volume")
# The default scene (near 1, far 10, 512 x 512): N(1, 10) has
# (f + n)/(f - n) = 11/9 and 2fn/(f - n) = 20/9; T (§3.2.4) scales by
# (256, 256, ZR/2) and moves by (256, 256, ZR/2), ZR = 2^24 - 1.
set(DEFAULT_MATRICES
  "^N ="
  "${ROW}1 +0 +0 +0${END}" "${ROW}0 +1 +0 +0${END}"
  "${ROW}0 +0 +1\\.222[0-9]* +-1${END}" "${ROW}0 +0 +2\\.222[0-9]* +0${END}"
  "^T ="
  "${ROW}256 +0 +0 +0${END}" "${ROW}0 +256 +0 +0${END}"
  "${ROW}0 +0 +8388607\\.5 +0${END}" "${ROW}256 +256 +8388607\\.5 +1${END}")
rast_trace_test(default_scene
  ARGS render --trace ${RENDER_SCENES}/default.scene -o ${RENDER_OUT}/trace-default.png
  LINES ${DEFAULT_MATRICES})
rast_trace_test(default_embedded
  ARGS render --trace -o ${RENDER_OUT}/trace-embedded.png
  LINES ${DEFAULT_MATRICES})

# Chapter 1's 2D scenes: T_w . S . T_v as `--trace` prints it, the three
# rows right after the heading and before the first 2D object, each the
# notes' answer. rast_trace_2d_matrix(NAME SCENE ROW1 ROW2 ROW3), a row's
# three numbers as regexes separated by " +".
function(rast_trace_2d_matrix name scene r1 r2 r3)
  rast_trace_test(${name}
    ARGS render --trace ${RENDER_SCENES}/${scene}.scene -o ${RENDER_OUT}/trace-${scene}.png
    LINES "^T_w \\. S \\. T_v =$"
          "^  ${ROW}${r1}${END}$" "^  ${ROW}${r2}${END}$" "^  ${ROW}${r3}${END}$"
          "^2D object 0: ")
endfunction()
# §1.2 example 1(a): (1, 1)-(3, 5) onto the whole screen.
rast_trace_2d_matrix(window2d_1_2_example_1a window2d-1-2-example-1a
  "0\\.5 +0 +0" "0 +0\\.25 +0" "-0\\.5 +-0\\.25 +1")
# Tutorial 1: (2, 3)-(4, 7) onto (a) the whole screen, (b) (0.1, 0.3)-(0.4, 0.5).
rast_trace_2d_matrix(window2d_1_2_tutorial_1a window2d-1-2-tutorial-1a
  "0\\.5 +0 +0" "0 +0\\.25 +0" "-1 +-0\\.75 +1")
rast_trace_2d_matrix(window2d_1_2_tutorial_1b window2d-1-2-tutorial-1b
  "0\\.15 +0 +0" "0 +0\\.05 +0" "-0\\.2 +0\\.15 +1")
# Tutorial 3: the first stage T_1 = (1/18 0 0; 0 1/18 0; 7/36 -1/18 1)
# (1/18 = 0.0556, 7/36 = 0.1944), and the overall T = (2 0 0; 0 2 0;
# -1 -10 1) on the device 0..10, which is a tenth of it in the image's
# normalised coordinates.
rast_trace_2d_matrix(window2d_1_2_tutorial_3a_ndc window2d-1-2-tutorial-3a-ndc
  "0\\.0556 +0 +0" "0 +0\\.0556 +0" "0\\.1944 +-0\\.0556 +1")
rast_trace_2d_matrix(window2d_1_2_tutorial_3b_device window2d-1-2-tutorial-3b-device
  "0\\.2 +0 +0" "0 +0\\.2 +0" "-0\\.1 +-1 +1")
# Tutorial 5: the normalised screen onto the device 0..199 x 0..639. The
# 2D map is the identity; the workstation transformation is N then T,
# N = (2 0; 0 2; -1 -1) and T = (99.5 0; 0 319.5; 99.5 319.5) on x and y,
# whose product is the notes' diag(199, 639): the screen's centre
# (0.5, 0.5), the scene's last object, lands on the window point
# (99.5, 319.5).
rast_trace_2d_matrix(window2d_1_2_tutorial_5_identity window2d-1-2-tutorial-5-workstation
  "1 +0 +0" "0 +1 +0" "0 +0 +1")
# Tutorial 6's circles: T_w . S . T_v of their bounding squares, the
# notes' answer, row by row after the heading.
rast_trace_test(window2d_1_2_tutorial_6_circle
  ARGS render --trace ${RENDER_SCENES}/window2d-1-2-tutorial-6-circle.scene
       -o ${RENDER_OUT}/trace-window2d-1-2-tutorial-6.png
  LINES "^T_w \\. S \\. T_v =$" "^  ${ROW}0\\.1 +0 +0${END}$" "^  ${ROW}0 +0\\.1 +0${END}$"
        "^  ${ROW}0\\.4 +0\\.4 +1${END}$")
rast_trace_test(window2d_1_2_tutorial_5_workstation
  ARGS render --trace ${RENDER_SCENES}/window2d-1-2-tutorial-5-workstation.scene
       -o ${RENDER_OUT}/trace-window2d-1-2-tutorial-5.png
  LINES "^object 8: points2d, 1 vertices"
        "^N =$" "^  ${ROW}2 +0 +0 +0${END}$" "^  ${ROW}0 +2 +0 +0${END}$"
        "^  ${ROW}0 +0 +1 +0${END}$" "^  ${ROW}-1 +-1 +0 +1${END}$"
        "^T =$" "^  ${ROW}99\\.5 +0 +0 +0${END}$" "^  ${ROW}0 +319\\.5 +0 +0${END}$"
        "^  ${ROW}0 +0 +[0-9.]+ +0${END}$" "^  ${ROW}99\\.5 +319\\.5 +[0-9.]+ +1${END}$"
        "^  object +\\(0\\.5, 0\\.5, 0, 1\\)$"
        "^  window +\\(99\\.5, 319\\.5, ")

# ---- the benchmark scenes still load ----
# scenes/bench/*.scene (rast-bench's default run) and the scaling series of
# scenes/bench/scaling/ (bench_parse_scaling_<name>).
file(GLOB RAST_BENCH_SCENES CONFIGURE_DEPENDS ${RENDER_SCENES}/bench/*.scene)
file(GLOB RAST_BENCH_SCALING CONFIGURE_DEPENDS ${RENDER_SCENES}/bench/scaling/*.scene)
foreach(scene IN LISTS RAST_BENCH_SCENES RAST_BENCH_SCALING)
  get_filename_component(name ${scene} NAME_WE)
  if(scene IN_LIST RAST_BENCH_SCALING)
    set(name scaling_${name})
  endif()
  add_test(NAME bench_parse_${name} COMMAND scene_parse_check ${scene})
  set_tests_properties(bench_parse_${name} PROPERTIES LABELS render)
endforeach()
