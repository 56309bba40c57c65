add_executable(meshgen meshgen.c)
target_link_libraries(meshgen PRIVATE ${MATH_LIBRARY})
rast_set_warnings(meshgen)
