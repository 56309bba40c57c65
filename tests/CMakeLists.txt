# The cmocka suite. Every tests/unit/test_NAME.c is one executable and one
# ctest test called NAME; its cmocka cases are named after the notes' places
# (ch1_ex3, ch3_tut11, appA_2, ...) and after the behaviour they pin.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(rast_test_support STATIC support/check.c support/scene_build.c
            support/raster_canvas.c support/png_raw.c support/scene_render.c
            support/temp_dir.c)
target_include_directories(rast_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rast_test_support PUBLIC rast_internal PkgConfig::CMOCKA)
rast_set_test_warnings(rast_test_support)

file(GLOB RAST_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
foreach(src IN LISTS RAST_UNIT_TESTS)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE rast_test_support)
  target_include_directories(${stem} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${stem} PRIVATE
    RAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  rast_set_test_warnings(${stem})
  add_test(NAME ${name} COMMAND ${stem})
  set_tests_properties(${name} PROPERTIES LABELS unit
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT")
endforeach()

# The command line rast render and rast-osmesa share (args/picture.h).
target_link_libraries(test_picture_args PRIVATE rast_args)

# The PNG writer's staging again with named temporary files, the way it
# works on a filesystem without O_TMPFILE (rast/image.h).
foreach(name IN ITEMS png png_staging)
  add_test(NAME ${name}_named_temp COMMAND test_${name})
  set_tests_properties(${name}_named_temp PROPERTIES LABELS unit
    ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=STDOUT;RAST_TEST_NAMED_TEMP=1")
endforeach()

# Further suites (command-line and image comparison tests) add themselves here.
file(GLOB RAST_TEST_SUITES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/suite.cmake)
foreach(suite IN LISTS RAST_TEST_SUITES)
  include(${suite})
endforeach()
