# Small programs that reproduce the notes' worked examples with the library.
file(GLOB RAST_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src IN LISTS RAST_EXAMPLES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rast_internal)
  rast_set_warnings(${name})
endforeach()
