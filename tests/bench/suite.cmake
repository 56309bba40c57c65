# Tests of rast-bench, rast's benchmark (docs/performance.md). They check
# what it reports and how it fails, never how fast anything is: every run
# is a tiny scene, two frames, 64x64.
#
#   bench_text_*     the text report: both renderers' lines, the ratio, the
#                    picture check, the threads each used
#   bench_json_*     --json, checked key by key (check_json.py)
#   bench_usage_*    usage errors exit 2; bench_scene_* bad scenes exit 1
#   bench_gl_buffers the buffer objects rast-bench draws from give
#                    rast-osmesa's picture, byte for byte
if(NOT TARGET rast-bench)
  return()
endif()

set(BENCH_DIR ${CMAKE_CURRENT_LIST_DIR})
set(BENCH_WORK ${CMAKE_BINARY_DIR}/tests/bench-work)
file(MAKE_DIRECTORY ${BENCH_WORK}/one-scene ${BENCH_WORK}/no-scene)
file(COPY ${BENCH_DIR}/tiny.scene DESTINATION ${BENCH_WORK}/one-scene)
set(BENCH_ENV "LSAN_OPTIONS=suppressions=${BENCH_DIR}/lsan.supp:print_suppressions=0")

set(BENCH $<TARGET_FILE:rast-bench>)
set(CHECK ${BENCH_DIR}/check.sh)
set(TINY ${BENCH_DIR}/tiny.scene)
set(QUICK --frames 2 --warmup 1 --size 64x64)
find_program(RAST_BENCH_PYTHON3 python3)

function(bench_test name)
  add_test(NAME bench_${name} COMMAND ${ARGN})
  set_tests_properties(bench_${name} PROPERTIES LABELS bench ENVIRONMENT "${BENCH_ENV}")
endfunction()

# ---- the text report ----
# One line per renderer with median, min, max, cpu/wall, Mtri/s, Mpix/s;
# the ratio; llvmpipe's first frame the same as rast's; who used how many
# threads.
set(ROW "[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9.e+-]+ +[0-9.e+-]+")
bench_test(text_smoke ${CHECK} --code 0
  --has "^  rast +${ROW}  reference$"
  --has "^  llvmpipe +${ROW}  same as rast's \\([0-9]+ identical"
  --has "^  ratio llvmpipe/rast [0-9]+\\.[0-9]+: rast is [0-9]+\\.[0-9]+x (faster|slower)$"
  --has "tiny\\.scene  64x64: 4 triangles, [1-9][0-9]* pixels written per frame$"
  --has "^rast-bench [0-9.]+: 2 timed frames per renderer and scene, after 1 warm-up$"
  --has "^rast      1 worker thread for the 64x64 tiles, setup and binning on the calling thread \\(a large mesh's shared with the workers\\), (c|sse2|avx2) kernel$"
  --has "^llvmpipe  LP_NUM_THREADS=1: 1 rasteriser thread"
  --has "^          llvmpipe .*Mesa [0-9]+\\.[0-9]+"
  --has "^GL input  meshes in buffer objects"
  --lacks "softpipe|note: --threads"
  -- ${BENCH} ${TINY} ${QUICK})
# --threads 2: llvmpipe gets LP_NUM_THREADS=2, rast two workers.
bench_test(text_threads ${CHECK} --code 0
  --has "^llvmpipe  LP_NUM_THREADS=2: 2 rasteriser threads"
  --has "^rast      2 worker threads for the 64x64 tiles"
  --has "^  llvmpipe +${ROW}  same as rast's"
  -- ${BENCH} ${TINY} ${QUICK} --threads 2)
bench_test(text_threads_zero ${CHECK} --code 0
  --has "^llvmpipe  LP_NUM_THREADS=0: everything on the calling thread$"
  --has "^rast      1 worker thread for the"
  --lacks "^note:"
  -- ${BENCH} ${TINY} ${QUICK} --threads=0)
# --no-osmesa: rast alone, no comparison and no ratio.
bench_test(text_no_osmesa ${CHECK} --code 0
  --has "^  rast +${ROW}  reference$"
  --lacks "llvmpipe|ratio"
  -- ${BENCH} ${TINY} ${QUICK} --no-osmesa)
# --softpipe: a third line from softpipe, which says it is softpipe.
bench_test(text_softpipe ${CHECK} --code 0
  --has "^  softpipe +${ROW}  (same as|DIFFERS from) rast's"
  --has "^          softpipe. .*Mesa"
  --has "^  ratio softpipe/rast [0-9]+\\.[0-9]+: rast is"
  --has "^  ratio llvmpipe/rast [0-9]+\\.[0-9]+: rast is"
  -- ${BENCH} ${TINY} ${QUICK} --softpipe)
bench_test(text_client_arrays ${CHECK} --code 0
  --has "^GL input  the scene's arrays of doubles, every frame"
  --has "^  llvmpipe +${ROW}  same as rast's"
  -- ${BENCH} ${TINY} ${QUICK} --gl-client-arrays)
# Two scenes, each reported.
bench_test(text_two_scenes ${CHECK} --code 0
  --has "tiny\\.scene  64x64: 4 triangles"
  --has "torus-knot\\.scene  64x64: 51200 triangles"
  -- ${BENCH} ${TINY} ${PROJECT_SOURCE_DIR}/tests/bench/torus-knot.scene ${QUICK})
# No SCENE: every *.scene of the folder RAST_BENCH_SCENES names.
add_test(NAME bench_text_scene_folder COMMAND ${CHECK} --code 0
  --has "one-scene/tiny\\.scene  64x64: 4 triangles"
  -- ${BENCH} ${QUICK})
set_tests_properties(bench_text_scene_folder PROPERTIES LABELS bench
  ENVIRONMENT "${BENCH_ENV};RAST_BENCH_SCENES=${BENCH_WORK}/one-scene")

# ---- --json ----
if(RAST_BENCH_PYTHON3)
  set(JSON_CHECK ${RAST_BENCH_PYTHON3} ${BENCH_DIR}/check_json.py)
  bench_test(json_keys ${CHECK} --code 0
    --json ${JSON_CHECK} --renderers rast,llvmpipe --threads 1 --scenes 1 --end-json
    -- ${BENCH} ${TINY} ${QUICK} --json)
  bench_test(json_softpipe ${CHECK} --code 0
    --json ${JSON_CHECK} --renderers rast,llvmpipe,softpipe --threads 2 --scenes 2 --end-json
    -- ${BENCH} ${TINY} ${TINY} ${QUICK} --json --softpipe --threads 2)
  bench_test(json_no_osmesa ${CHECK} --code 0
    --json ${JSON_CHECK} --renderers rast --end-json
    -- ${BENCH} ${TINY} ${QUICK} --json --no-osmesa)
endif()
# Without Python, at least the keys by name.
bench_test(json_keys_grep ${CHECK} --code 0
  --has "\"median_ms\": [0-9.e+-]+, \"min_ms\": [0-9.e+-]+, \"max_ms\": [0-9.e+-]+"
  --has "\"llvmpipe\": \\{\"ok\": true, .*\"ratio\": [0-9.e+-]+, \"picture\": \\{\"same\": true"
  --has "\"triangles_per_s\": [0-9.e+-]+, \"pixels_per_s\": [0-9.e+-]+"
  --has "\"lp_num_threads\": 1"
  --has "^  \"ok\": true$"
  --lacks "^rast-bench"
  -- ${BENCH} ${TINY} ${QUICK} --json)

# ---- usage: exit 2, the reason and the usage text on stderr ----
function(bench_usage name reason)
  bench_test(usage_${name} ${CHECK} --code 2 --no-stdout --stderr "${reason}" -- ${BENCH} ${ARGN})
endfunction()
bench_usage(unknown_option "unknown option '--frobnicate'.*" --frobnicate ${TINY})
bench_usage(frames_zero "--frames wants a whole number from 1" --frames 0 ${TINY})
bench_usage(frames_word "--frames wants a whole number from 1 to 1000000, not 'ten'" --frames ten)
bench_usage(frames_missing "option --frames needs a value" ${TINY} --frames)
bench_usage(warmup_negative "--warmup wants a whole number from 0" --warmup=-1)
bench_usage(size_bad "--size wants WxH" --size 64 ${TINY})
bench_usage(size_zero "--size wants WxH" --size 0x64 ${TINY})
bench_usage(threads_too_many "--threads wants a whole number from 0 to 64, not '65'" --threads 65)
bench_usage(softpipe_no_osmesa "--softpipe runs OSMesa" --softpipe --no-osmesa ${TINY})
bench_usage(client_arrays_no_osmesa "--gl-client-arrays is about OSMesa" --gl-client-arrays
            --no-osmesa ${TINY})
bench_test(usage_help ${CHECK} --code 0 --has "^usage: rast-bench \\[SCENE...\\]" -- ${BENCH} --help)

# ---- scenes that cannot be read: exit 1, the parser's located message ----
bench_test(scene_bad ${CHECK} --code 1 --no-stdout --stderr "bad\\.scene:3:[0-9]+: error: "
  -- ${BENCH} ${TINY} ${BENCH_DIR}/bad.scene ${QUICK})
bench_test(scene_missing ${CHECK} --code 1 --no-stdout --stderr "no-such\\.scene.*error"
  -- ${BENCH} ${BENCH_WORK}/no-such.scene ${QUICK})
add_test(NAME bench_scene_empty_folder COMMAND ${CHECK} --code 1 --no-stdout
  --stderr "no-scene: no \\.scene files in it" -- ${BENCH} ${QUICK})
set_tests_properties(bench_scene_empty_folder PROPERTIES LABELS bench
  ENVIRONMENT "${BENCH_ENV};RAST_BENCH_SCENES=${BENCH_WORK}/no-scene")

# ---- the GL buffer objects against rast-osmesa's arrays ----
add_executable(test_gl_buffers ${BENCH_DIR}/test_gl_buffers.c)
target_link_libraries(test_gl_buffers PRIVATE rast_test_support rast_gl_scene)
target_compile_definitions(test_gl_buffers PRIVATE RAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rast_set_test_warnings(test_gl_buffers)
add_test(NAME bench_gl_buffers COMMAND test_gl_buffers)
set_tests_properties(bench_gl_buffers PROPERTIES LABELS bench
  ENVIRONMENT "${BENCH_ENV};CMOCKA_MESSAGE_OUTPUT=STDOUT")
