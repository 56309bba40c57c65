# rast-bench: rast's own benchmark. Each scene is parsed once and drawn many
# frames in one process by rast's pipeline and by OSMesa (llvmpipe; softpipe
# on request), timing only the frames, and the pictures are compared
# (docs/performance.md). The GL side is tools/rast-osmesa/gl_scene.c, through
# the rast_gl_scene library, so both tools draw with the same calls.
if(NOT TARGET rast_gl_scene)
  return()
endif()

add_executable(rast-bench main.c bench.c options.c timing.c scenes.c scene_dir.c rast_run.c
                          gl_run.c child.c picture.c machine.c report.c)
target_link_libraries(rast-bench PRIVATE rast_internal rast_gl_scene rast_args)
rast_lto_program(rast-bench)
# With no scene given, rast-bench runs the *.scene files of scenes/bench
# (scene_dir.h): of the source tree when it runs from this build's bin
# folder, else of the installed copy (cmake/install.cmake puts scenes/ in
# DATADIR/rast/scenes), found from its own folder by the path from BINDIR
# to there, so a moved prefix works too. The environment variable
# RAST_BENCH_SCENES names another folder.
set(RAST_BENCH_INSTALLED_SCENES ${CMAKE_INSTALL_FULL_DATADIR}/rast/scenes/bench)
file(RELATIVE_PATH RAST_BENCH_BIN_TO_SCENES ${CMAKE_INSTALL_FULL_BINDIR}
     ${RAST_BENCH_INSTALLED_SCENES})
target_compile_definitions(rast-bench PRIVATE
  RAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAST_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  RAST_BENCH_BIN_TO_SCENES="${RAST_BENCH_BIN_TO_SCENES}"
  RAST_BENCH_INSTALLED_SCENES="${RAST_BENCH_INSTALLED_SCENES}")
rast_set_warnings(rast-bench)
