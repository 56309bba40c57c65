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
add_test(NAME cli_render_to_fifo COMMAND ${CMAKE_CURRENT_LIST_DIR}/special_target.sh ${RAST} ${W})
set_tests_properties(cli_render_to_fifo PROPERTIES LABELS cli TIMEOUT 30)
