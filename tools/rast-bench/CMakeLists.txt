# rast-bench: rast's own benchmark. Each scene is parsed once and drawn many
# frames in one process by rast's pipeline and by OSMesa (llvmpipe; softpipe
# on request), timing only the frames, and the pictures are compared
# (docs/performance.md). The GL side is tools/rast-osmesa/gl_scene.c, through
# the rast_gl_scene library, so both tools draw with the same calls.
if(NOT TARGET rast_gl_scene)
  return()
endif()

add_executable(rast-bench main.c bench.c options.c timing.c scenes.c rast_run.c gl_run.c
                          child.c picture.c machine.c report.c)
target_link_libraries(rast-bench PRIVATE rast_internal rast_gl_scene rast_args)
rast_lto_program(rast-bench)
# With no scene given, rast-bench runs RAST_SOURCE_DIR/scenes/bench/*.scene
# (the environment variable RAST_BENCH_SCENES names another folder).
target_compile_definitions(rast-bench PRIVATE RAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rast_set_warnings(rast-bench)
