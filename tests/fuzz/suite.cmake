# Fuzzing the scene reader, the OBJ reader and the PNG reader
# (docs/fuzzing.md).
#
# Every build: replay_scene, replay_obj and replay_png run the fuzz targets
# over the saved inputs in tests/fuzz/regress/ (the PNG seeds, inputs that
# once crashed or hung, kept so they never do again), as ctest tests
# fuzz_regress_scene, fuzz_regress_obj and fuzz_regress_png.
# make_png_seeds writes the PNG seeds (regress/png came from it).
#
# With -DRAST_FUZZ=ON and clang (the preset fuzz): the libFuzzer programs
# fuzz_scene, fuzz_obj and fuzz_png, with ASan and UBSan, and the library
# built with coverage for the fuzzer. ctest does not run them: run.sh does,
# for a fixed time (tools/quickstart.sh fuzz in CI).
option(RAST_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})

set(RAST_FUZZ_TARGETS scene obj png)

add_executable(make_png_seeds ${FUZZ_DIR}/make_png_seeds.c ${PROJECT_SOURCE_DIR}/tests/support/png_raw.c)
target_include_directories(make_png_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(make_png_seeds PRIVATE PkgConfig::PNG)
rast_set_test_warnings(make_png_seeds)

foreach(target IN LISTS RAST_FUZZ_TARGETS)
  add_executable(replay_${target} ${FUZZ_DIR}/fuzz_${target}.c ${FUZZ_DIR}/replay.c)
  target_link_libraries(replay_${target} PRIVATE rast_internal)
  target_include_directories(replay_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src
                             ${PROJECT_SOURCE_DIR}/tests/support)
  rast_set_test_warnings(replay_${target})
  file(GLOB inputs CONFIGURE_DEPENDS ${FUZZ_DIR}/regress/${target}/*)
  if(inputs)
    add_test(NAME fuzz_regress_${target} COMMAND replay_${target} ${inputs})
    # Includes in the saved scenes resolve against this folder.
    set_tests_properties(fuzz_regress_${target} PROPERTIES LABELS unit TIMEOUT 120
                         WORKING_DIRECTORY ${FUZZ_DIR}/regress/${target})
  endif()
endforeach()

if(RAST_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAST_FUZZ needs clang: configure with CC=clang")
  endif()
  if(RAST_SANITIZE_THREAD)
    message(FATAL_ERROR "RAST_FUZZ builds with AddressSanitizer, which RAST_SANITIZE_THREAD excludes")
  endif()
  # Coverage for the fuzzer in the library it explores.
  target_compile_options(${rast_in_tree} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  foreach(target IN LISTS RAST_FUZZ_TARGETS)
    add_executable(fuzz_${target} ${FUZZ_DIR}/fuzz_${target}.c)
    target_link_libraries(fuzz_${target} PRIVATE rast_internal)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src
                               ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    rast_set_test_warnings(fuzz_${target})
  endforeach()
endif()
