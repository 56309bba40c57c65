# Command-line tests of `rast`: exit codes, messages, and that a failed render
# writes nothing and leaves an existing output untouched.
set(RAST_EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.sh)
set(RAST_CLI_WORK ${CMAKE_BINARY_DIR}/tests/cli-work)
file(MAKE_DIRECTORY ${RAST_CLI_WORK})
# A file that failing renders must leave byte-for-byte as it is.
file(WRITE ${RAST_CLI_WORK}/keep.png "not really a png, and it must stay this way\n")

function(rast_cli_test name)
  add_test(NAME cli_${name} COMMAND ${RAST_EXPECT} ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
endfunction()

set(RAST $<TARGET_FILE:rast_cli>)
set(W ${RAST_CLI_WORK})
set(S ${PROJECT_SOURCE_DIR}/scenes)

rast_cli_test(help --code 0 --stdout "usage: rast" --no-stderr -- ${RAST} --help)
rast_cli_test(version --code 0 --stdout "^rast [0-9]+\\.[0-9]+\\.[0-9]+$" -- ${RAST} --version)
rast_cli_test(no_arguments --code 2 --stderr "usage: rast" -- ${RAST})
rast_cli_test(unknown_option --code 2 --stderr "unknown option.*--frobnicate" --no-stdout
              -- ${RAST} --frobnicate)
rast_cli_test(render_help --code 0 --stdout "usage: rast render" -- ${RAST} render --help)
rast_cli_test(render_unknown_option --code 2 --stderr "unknown option '--bogus'"
              -- ${RAST} render --bogus -o ${W}/x.png)
rast_cli_test(render_needs_output --code 2 --stderr "no output file" -- ${RAST} render)
rast_cli_test(render_bad_size --code 2 --stderr "--size" --absent ${W}/bad-size.png
              -- ${RAST} render --size 0x10 -o ${W}/bad-size.png)
rast_cli_test(render_huge_size --code 2 --stderr "--size" --absent ${W}/huge.png
              -- ${RAST} render --size 16385x16 -o ${W}/huge.png)
rast_cli_test(render_size_junk --code 2 --stderr "--size" -- ${RAST} render --size 10x10x -o ${W}/j.png)
rast_cli_test(render_two_scenes --code 2 --stderr "more than one scene"
              -- ${RAST} render a.scene b.scene -o ${W}/x.png)
rast_cli_test(render_missing_scene --code 1 --stderr "no-such\\.scene.*error" --untouched ${W}/keep.png
              -- ${RAST} render ${W}/no-such.scene -o ${W}/keep.png)
rast_cli_test(render_missing_folder --code 1 --stderr "cannot write"
              -- ${RAST} render -o ${W}/no/such/folder/out.png)
rast_cli_test(render_default --code 0 --exists ${W}/default.png
              -- ${RAST} render -o ${W}/default.png)
rast_cli_test(render_default_depth --code 0 --exists ${W}/default-depth.png --exists ${W}/default2.png
              -- ${RAST} render -q -o ${W}/default2.png --depth-out ${W}/default-depth.png)
rast_cli_test(render_quiet --code 0 --no-stderr --no-stdout -- ${RAST} render -q -o ${W}/quiet.png)
rast_cli_test(render_stats --code 0 --stderr "triangles: [0-9]+ in, [0-9]+ culled"
              -- ${RAST} render --stats -o ${W}/stats.png --size 64x48)
rast_cli_test(render_stdin --code 0 --stdin ${S}/default.scene --exists ${W}/stdin.png
              -- ${RAST} render - -o ${W}/stdin.png)
rast_cli_test(render_bad_scene_stdin --code 1 --stdin ${CMAKE_CURRENT_LIST_DIR}/bad.scene
              --stderr "^<stdin>:[0-9]+:[0-9]+: error: " --untouched ${W}/keep.png
              -- ${RAST} render - -o ${W}/keep.png)
# --png-level: 0..9 reach the writer; anything else is a usage error that
# writes nothing.
add_test(NAME cli_render_png_level
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/png_level.sh ${RAST} ${W} render -q --size 160x120)
set_tests_properties(cli_render_png_level PROPERTIES LABELS cli TIMEOUT 60)
foreach(bad 10 -1 x 1.5 "")
  string(MAKE_C_IDENTIFIER "png_level_bad_${bad}" name)
  rast_cli_test(render_${name} --code 2 --stderr "--png-level (wants a whole number from 0 to 9|needs a value)"
                --no-stdout --untouched ${W}/keep.png
                -- ${RAST} render -q --png-level=${bad} -o ${W}/keep.png)
endforeach()
add_test(NAME cli_render_to_fifo COMMAND ${CMAKE_CURRENT_LIST_DIR}/special_target.sh ${RAST} ${W})
set_tests_properties(cli_render_to_fifo PROPERTIES LABELS cli TIMEOUT 30)

# --trace on a scene of 651 vertices (169 in the grid, 482 in the sphere):
# it says so, traces the first 300 (the grid's 0..168 and the sphere's
# 0..130, so no vertex number reaches 169) and stops; --trace-all traces
# every one and says nothing of a limit.
rast_cli_test(render_trace_stops_at_300 --code 0
              --stdout "^trace: stopped after 300 of 651 vertices.*--trace-all"
              --stdout-lacks "^vertex (169|1[7-9][0-9]|[2-9][0-9][0-9])$"
              -- ${RAST} render -q --trace ${S}/sphere-grid.scene -o ${W}/trace-limit.png)
rast_cli_test(render_trace_says_so_first --code 0
              --stdout "^trace: the scene has 651 vertices, more than the trace shows \\(300\\)"
              -- ${RAST} render -q --trace ${S}/sphere-grid.scene -o ${W}/trace-first.png)
rast_cli_test(render_trace_all --code 0 --stdout "^vertex 481$" --stdout-lacks "^trace:"
              -- ${RAST} render -q --trace-all ${S}/sphere-grid.scene -o ${W}/trace-all.png)

# An OBJ file in several materials is an object per part (docs/scene-format.md
# §9, "Parts"): in scenes/lit-obj-materials.scene the first ball's parts are
# objects 0 to 2 (the band without a material, red, blue) and the second's
# 3 to 5, all located at their `object` statement; object 2 is the blue cap
# alone, its 61 vertices (3 rings of 20 and the pole).
rast_cli_test(render_trace_object_obj_part --code 0
              --stdout "^object 2: obj, 61 vertices, triangles \\(.*lit-obj-materials\\.scene:33:1\\)$"
              --stdout-lacks "^object [013-5]:"
              -- ${RAST} render -q --trace-object 2 --size 32x16 ${S}/lit-obj-materials.scene
                 -o ${W}/trace-obj-part.png)

# --trace on chapter 1's example 2 (scenes/window2d-1-2-example-2.scene):
# the labelled point P through T_w, S and T_v to the notes' (0.65, 0.6),
# and the 2D clipping's decisions, Liang-Barsky's t for the line, the
# heptagon Sutherland-Hodgman leaves of the triangle, a point dropped.
set(EX2 ${S}/window2d-1-2-example-2.scene)
rast_cli_test(render_trace_2d_point --code 0
              --stdout "^  vertex 0  P \\(2\\.5, 3\\.5\\)  \\.T_w \\(1\\.5, 0\\.5\\)  \\.S \\(0\\.45, 0\\.1\\)  \\.T_v \\(0\\.65, 0\\.6\\)  inside the window$"
              -- ${RAST} render -q --trace ${EX2} -o ${W}/trace-2d-point.png)
rast_cli_test(render_trace_2d_segment --code 0
              --stdout "^  segment 0: Liang-Barsky keeps t in \\[0\\.25, 0\\.75\\]: \\(1, 4\\.3\\) to \\(3, 3\\.7\\)$"
              -- ${RAST} render -q --trace ${EX2} -o ${W}/trace-2d-segment.png)
rast_cli_test(render_trace_2d_polygon --code 0
              --stdout "^  triangle 0: Sutherland-Hodgman leaves 7 vertices: .* -> 5 triangles$"
              -- ${RAST} render -q --trace ${EX2} -o ${W}/trace-2d-polygon.png)
rast_cli_test(render_trace_2d_point_dropped --code 0 --stdout "^  point 1: outside, dropped$"
              -- ${RAST} render -q --trace ${EX2} -o ${W}/trace-2d-dropped.png)
rast_cli_test(render_trace_2d_matrix --code 0
              --stdout "^T_w \\. S \\. T_v =$"
              -- ${RAST} render -q --trace ${EX2} -o ${W}/trace-2d-matrix.png)

# --trace on tutorial 6's circular window (scenes/window2d-1-2-tutorial-6-circle.scene;
# the notes' answer as the product is trace_window2d_1_2_tutorial_6_circle in
# tests/render): the per-pixel rule with the scene's
# numbers, each point inside or outside the circle, and a point the square
# keeps but the mask hides (in the rule a "." matches each ";", at which
# CMake would split the argument).
set(TUT6 ${S}/window2d-1-2-tutorial-6-circle.scene)
rast_cli_test(render_trace_2d_circle_rule --code 0
              --stdout "^  each primitive is clipped against the window's square below. then, per pixel, a pixel is kept when its centre \\(X, Y\\) = \\(x \\+ 1/2, y \\+ 1/2\\) in window coordinates has \\(X - 128\\)\\^2 \\+ \\(Y - 128\\)\\^2 <= 128\\^2 \\(a centre on the circle is kept\\). every other pixel is the background$"
              -- ${RAST} render -q --trace ${TUT6} -o ${W}/trace-2d-circle-rule.png)
rast_cli_test(render_trace_2d_circle_vertex --code 0
              --stdout "^  vertex 1  P \\(4\\.8, 4\\.8\\) .*  outside the circle, inside its square$"
              -- ${RAST} render -q --trace ${TUT6} -o ${W}/trace-2d-circle-vertex.png)
rast_cli_test(render_trace_2d_circle_point --code 0
              --stdout "^  point 1: inside the window, kept \\(outside the circle: the mask hides it\\)$"
              -- ${RAST} render -q --trace ${TUT6} -o ${W}/trace-2d-circle-point.png)
# --circle-mask writes the viewport circle in window coordinates, and an
# empty file for a scene without one.
add_test(NAME cli_render_circle_mask
         COMMAND bash -c "\"$1\" render -q \"$2\" -o \"$3.png\" --circle-mask \"$3.txt\" && [ \"$(cat \"$3.txt\")\" = 128,128,128,128 ] && \"$1\" render -q -o \"$3.png\" --circle-mask \"$3.txt\" && [ ! -s \"$3.txt\" ]"
                 circle ${RAST} ${TUT6} ${W}/circle-mask)
set_tests_properties(cli_render_circle_mask PROPERTIES LABELS cli)

# A failed depth write (here its name is a folder) leaves OUT.png as it
# was: both files are staged before either replaces its target.
file(MAKE_DIRECTORY ${RAST_CLI_WORK}/depth-is-a-folder.png)
rast_cli_test(render_depth_fails_keeps_output --code 1
              --stderr "depth-is-a-folder\\.png: error: cannot write: Is a directory"
              --untouched ${W}/keep.png
              -- ${RAST} render -q --size 16x16 -o ${W}/keep.png
                 --depth-out ${W}/depth-is-a-folder.png)
rast_cli_test(render_depth_same_as_output --code 2 --stderr "--depth-out and -o both name"
              --untouched ${W}/keep.png
              -- ${RAST} render -q -o ${W}/keep.png --depth-out ${W}/keep.png)

# Every bad input of tests/cli/bad/*.scene through `rast render`: one located
# error matching the scene's `# expect:` line, exit 1, nothing written, the
# existing output untouched (bad_input.sh says exactly what is checked).
file(GLOB RAST_BAD_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/bad/*.scene)
foreach(scene IN LISTS RAST_BAD_SCENES)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME cli_bad_${name}
           COMMAND ${CMAKE_CURRENT_LIST_DIR}/bad_input.sh ${RAST} ${scene} ${W}/bad-${name})
  set_tests_properties(cli_bad_${name} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()
rast_cli_test(render_scene_is_a_folder --code 1
              --stderr "bad/parts:1:1: error: cannot read scene file: Is a directory"
              --untouched ${W}/keep.png
              -- ${RAST} render ${CMAKE_CURRENT_LIST_DIR}/bad/parts -o ${W}/keep.png)
# A render killed while it writes its PNG leaves the old file and nothing
# else, with unnamed temporary files (SIGINT, SIGTERM, SIGHUP, SIGKILL) and
# named ones (SIGINT, SIGTERM, SIGHUP).
find_program(RAST_CLI_PYTHON3 python3)
if(RAST_CLI_PYTHON3)
  add_test(NAME cli_killed_while_writing
           COMMAND ${RAST_CLI_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/killed_write.py ${RAST} ${W})
  set_tests_properties(cli_killed_while_writing PROPERTIES LABELS cli TIMEOUT 900)
else()
  message(WARNING "python3 not found: cli_killed_while_writing is not run")
endif()

# -o through a symbolic link replaces the file it leads to and keeps the
# link; a link that leads nowhere is refused and writes nothing.
add_test(NAME cli_render_through_link
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/through_link.sh ${RAST} ${W})
set_tests_properties(cli_render_through_link PROPERTIES LABELS cli)

# -o - and --depth-out - write the same bytes as to a file, and nothing else
# goes to standard output; a terminal there is refused.
add_test(NAME cli_render_to_stdout COMMAND ${CMAKE_CURRENT_LIST_DIR}/to_stdout.sh ${RAST} ${S} ${W})
set_tests_properties(cli_render_to_stdout PROPERTIES LABELS cli TIMEOUT 60)

# An output that is an input (the scene, an include, an OBJ file; for
# rast-diff --diff, a compared PNG) or another output is refused, exit 2,
# before anything is written.
set(RAST_OSMESA_OR_NONE none)
set(RAST_DIFF_OR_NONE none)
if(TARGET rast-osmesa)
  set(RAST_OSMESA_OR_NONE $<TARGET_FILE:rast-osmesa>)
endif()
if(TARGET rast-diff)
  set(RAST_DIFF_OR_NONE $<TARGET_FILE:rast-diff>)
endif()
add_test(NAME cli_outputs_not_inputs
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/outputs_not_inputs.sh ${RAST} ${RAST_OSMESA_OR_NONE}
                 ${RAST_DIFF_OR_NONE} ${W})
set_tests_properties(cli_outputs_not_inputs PROPERTIES LABELS cli TIMEOUT 120)

# A FIFO, a socket or a device as the scene, an include or an OBJ file is
# refused at once; standard input still works from a pipe.
add_test(NAME cli_inputs_not_regular
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/not_regular.sh ${RAST} ${W})
set_tests_properties(cli_inputs_not_regular PROPERTIES LABELS cli TIMEOUT 90)
add_test(NAME cli_out_of_memory
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/out_of_memory.sh ${RAST} ${CMAKE_CURRENT_LIST_DIR} ${W})
set_tests_properties(cli_out_of_memory PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 60)

# rast render --pixel X,Y: the pixel history agrees with the PNG.
if(RAST_CLI_PYTHON3)
  add_test(NAME cli_pixel_history
           COMMAND ${RAST_CLI_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/pixel_history.py ${RAST}
                   ${CMAKE_CURRENT_LIST_DIR}/pixel-history.scene ${W}/pixel-history)
  set_tests_properties(cli_pixel_history PROPERTIES LABELS "cli;render")
  # rast render --trace past the vertices: each triangle's clipping, setup and pixels.
  add_test(NAME cli_triangle_trace
           COMMAND ${RAST_CLI_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/triangle_trace.py ${RAST}
                   ${PROJECT_SOURCE_DIR}/scenes ${W}/triangle-trace)
  set_tests_properties(cli_triangle_trace PROPERTIES LABELS "cli;render")
  # rast render --stages DIR: the stage scenes and pictures.
  add_test(NAME cli_stages
           COMMAND ${RAST_CLI_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/stages.py ${RAST}
                   ${PROJECT_SOURCE_DIR}/scenes ${W}/stages)
  set_tests_properties(cli_stages PROPERTIES LABELS "cli;render")
endif()

# Warnings that teach: an object that draws nothing says why, in the notes'
# terms, and what to change; the render still succeeds (exit 0) and writes.
# (A ';' in a test's argument would split it in two: '.' stands for it.)
set(N ${CMAKE_CURRENT_LIST_DIR}/nothing)
rast_cli_test(nothing_behind --code 0 --exists ${W}/nothing-behind.png
  --stderr "^${N}/behind\\.scene:2:1: warning: object 0 \\(cube\\) draws nothing: it lies behind the eye \\(w <= 0 at every vertex\\). turn the camera towards it \\('at' in the camera block\\) or move it in front of the eye$"
  -- ${RAST} render ${N}/behind.scene -o ${W}/nothing-behind.png)
rast_cli_test(nothing_far --code 0 --exists ${W}/nothing-far.png
  --stderr "^${N}/far\\.scene:6:1: warning: object 0 \\(cube\\) draws nothing: it lies beyond the far plane z = -f. raise the camera's far, or bring it nearer$"
  -- ${RAST} render ${N}/far.scene -o ${W}/nothing-far.png)
rast_cli_test(nothing_left --code 0 --exists ${W}/nothing-left.png
  --stderr "^${N}/left\\.scene:5:1: warning: object 0 \\(cube\\) draws nothing: it lies outside the left plane of the view volume \\(x < -w\\). move it right, or widen the camera's fov$"
  -- ${RAST} render ${N}/left.scene -o ${W}/nothing-left.png)
rast_cli_test(nothing_window --code 0 --exists ${W}/nothing-window.png
  --stderr "^${N}/window\\.scene:6:1: warning: object 0 \\(cube\\) draws nothing: it lies beyond the left edge of the camera's window \\(x < -w\\). move it right, or widen the camera's window$"
  -- ${RAST} render ${N}/window.scene -o ${W}/nothing-window.png)
rast_cli_test(nothing_behind_centre --code 0 --exists ${W}/nothing-behind-centre.png
  --stderr "^${N}/behind-centre\\.scene:5:1: warning: object 0 \\(cube\\) draws nothing: it lies behind the centre of projection \\(w <= 0 at every vertex\\). move it to the view plane's side of the centre$"
  -- ${RAST} render ${N}/behind-centre.scene -o ${W}/nothing-behind-centre.png)
rast_cli_test(nothing_culled --code 0 --exists ${W}/nothing-culled.png
  --stderr "^${N}/culled\\.scene:5:1: warning: object 0 \\(triangles\\) draws nothing: every triangle is culled as a back face \\(clockwise in window coordinates\\). give it 'cull none', or reverse the order of its vertices$"
  -- ${RAST} render ${N}/culled.scene -o ${W}/nothing-culled.png)
rast_cli_test(nothing_empty --code 0 --exists ${W}/nothing-empty.png
  --stderr "^${N}/empty\\.scene:5:1: warning: object 0 \\(triangles\\) draws nothing: every triangle has no area once snapped to 1/256 pixel. make it larger, or bring it nearer$"
  -- ${RAST} render ${N}/empty.scene -o ${W}/nothing-empty.png)
rast_cli_test(nothing_near --code 0 --exists ${W}/nothing-near.png
  --stderr "^${N}/near\\.scene:6:1: warning: object 0 \\(cube\\) draws nothing: it lies between the eye and the near plane z = -n. lower the camera's near, or move it away from the eye$"
  -- ${RAST} render ${N}/near.scene -o ${W}/nothing-near.png)
rast_cli_test(nothing_at_all --code 0
  --stderr "^rast: warning: no pixel was drawn: the picture is the background alone$"
  -- ${RAST} render ${N}/behind.scene -o ${W}/nothing-behind-2.png)
rast_cli_test(nothing_quiet --code 0 --no-stderr
  -- ${RAST} render ${N}/behind.scene -o ${W}/nothing-quiet.png -q)
rast_cli_test(nothing_default_draws --code 0 --stderr-lacks "warning"
  -- ${RAST} render ${S}/default.scene -o ${W}/nothing-default.png)

# ---- rast calc: bad input ----
# A wrong transform is an error located in it (calc:K:COL, K the transform's
# place on the command line), exit 1, nothing on stdout; a bad option or
# option value is a usage error, exit 2.
rast_cli_test(calc_help --code 0 --stdout "usage: rast calc" --no-stderr -- ${RAST} calc --help)
rast_cli_test(calc_nothing --code 2 --stderr "nothing to calculate" --no-stdout -- ${RAST} calc)
rast_cli_test(calc_unknown_statement --code 1 --no-stdout
              --stderr "^calc:1:1: error: unknown statement 'rotat'. did you mean 'rotate'\\?$"
              -- ${RAST} calc "rotat 45 about 1 1 1")
rast_cli_test(calc_wrong_count --code 1 --no-stdout
              --stderr "^calc:2:23: error: 'through' needs a point, three numbers PX PY PZ, and none follow it"
              -- ${RAST} calc "translate 1 2 3" "rotate 30 about 0 0 1 through")
rast_cli_test(calc_too_many --code 1 --no-stdout
              --stderr "^calc:1:17: error: too many arguments to 'translate' \\(usage: translate X Y Z\\)$"
              -- ${RAST} calc "translate 1 2 3 4")
rast_cli_test(calc_nan --code 1 --no-stdout
              --stderr "^calc:1:13: error: 'nan' is not allowed: numbers must be finite$"
              -- ${RAST} calc "translate 1 nan 3")
rast_cli_test(calc_zero_axis --code 1 --no-stdout
              --stderr "^calc:1:17: error: the rotation axis is the zero vector$"
              -- ${RAST} calc "rotate 30 about 0 0 0")
rast_cli_test(calc_empty --code 1 --no-stdout --stderr "^calc:1:1: error: no transform statement"
              -- ${RAST} calc " ")
rast_cli_test(calc_point_nan --code 2 --no-stdout --stderr "^rast calc: --point wants a finite number, not 'nan'$"
              -- ${RAST} calc "translate 1 2 3" --point 1 2 nan)
rast_cli_test(calc_point_short --code 2 --no-stdout --stderr "^rast calc: --point wants two or three numbers"
              -- ${RAST} calc "translate 1 2 3" --point 1)
rast_cli_test(calc_bad_digits --code 2 --no-stdout --stderr "--digits wants a whole number from 0 to 12"
              -- ${RAST} calc "translate 1 2 3" --digits 13)
rast_cli_test(calc_unknown_option --code 2 --no-stdout --stderr "^rast calc: unknown option '--frob'$"
              -- ${RAST} calc "translate 1 2 3" --frob)
rast_cli_test(calc_singular_inverse --code 1 --no-stdout --stderr "M1 is singular: it has no inverse"
              -- ${RAST} calc "scale 0" --inverse)
rast_cli_test(calc_quat_bad_term --code 1 --no-stdout
              --stderr "^calc:2:5: error: expected a number or i, j, k, found 'x'$"
              -- ${RAST} calc quat "2 + x")
rast_cli_test(calc_quat_bad_op --code 2 --no-stdout --stderr "'over' is not times, plus, minus"
              -- ${RAST} calc quat "1 + i" over "2")
rast_cli_test(calc_rotation_not_a_rotation --code 1 --no-stdout
              --stderr "^calc:2:1: error: 'translate 1 2 3' is not a rotation"
              -- ${RAST} calc rotation "translate 1 2 3" --point 1 0 0)
rast_cli_test(calc_complex_unclosed --code 1 --no-stdout --stderr "^calc:2:7: error: expected '\\)'$"
              -- ${RAST} calc complex "2 + (3")
rast_cli_test(calc_complex_divide_by_zero --code 1 --no-stdout
              --stderr "^calc:2:3: error: division by zero$" -- ${RAST} calc complex "1/(i - i)")
rast_cli_test(calc_quadratic_nan --code 2 --no-stdout --stderr "quadratic wants a finite number, not 'nan'"
              -- ${RAST} calc quadratic 1 nan 2)
rast_cli_test(calc_point_dims --code 2 --no-stdout
              --stderr "^rast calc: transforms takes points of 3 numbers \\(--point X Y Z\\)$"
              -- ${RAST} calc "translate 1 2 3" --point 1 2)
rast_cli_test(calc_window_bad_rect --code 1 --no-stdout --stderr "no width or no height"
              -- ${RAST} calc window 1 1 1 5)
rast_cli_test(calc_projection_unknown --code 1 --no-stdout
              --stderr "^calc:2:1: error: unknown projection" -- ${RAST} calc projection "ortho 1 2 3 4")
