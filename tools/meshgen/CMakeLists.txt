add_executable(meshgen meshgen.c common.c torus_knot.c soup.c lines.c clipped.c)
target_link_libraries(meshgen PRIVATE ${MATH_LIBRARY})
rast_set_warnings(meshgen)
