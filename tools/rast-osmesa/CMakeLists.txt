# rast-osmesa: the reference renderer. It reads a scene with rast's own parser
# and draws it with OpenGL 1.x fixed-function calls through OSMesa (Mesa's
# llvmpipe), rebuilding every transform with GL's own calls, so that rast's
# mathematics is checked against an independent implementation
# (docs/validation.md).
#
# rast-osmesa-probe: tiny raw-GL scenes that show what llvmpipe does at the
# edges of its rules: fill rule, snapping, colour and depth conversion, points
# and lines (docs/llvmpipe-facts.md). Not installed.
#
# libOSMesa carries the whole GL API itself, so no separate libGL is linked;
# the headers come from <GL/gl.h> and <GL/osmesa.h>.
# PkgConfig::OSMESA comes from cmake/osmesa.cmake; tools/CMakeLists.txt adds
# this folder only when OSMesa was found.

# gl_scene.c, the scene as GL calls, is a small library of its own: rast-osmesa
# draws with it, and rast-bench (tools/rast-bench) times the same calls.
add_library(rast_gl_scene STATIC gl_scene.c)
target_include_directories(rast_gl_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/src) # math/transform_internal.h
target_link_libraries(rast_gl_scene PUBLIC rast_internal PkgConfig::OSMESA)
rast_set_warnings(rast_gl_scene)

add_executable(rast-osmesa main.c)
target_link_libraries(rast-osmesa PRIVATE rast_gl_scene rast_args)
rast_set_warnings(rast-osmesa)

add_executable(rast-osmesa-probe probe.c)
target_link_libraries(rast-osmesa-probe PRIVATE PkgConfig::OSMESA ${MATH_LIBRARY})
rast_set_warnings(rast-osmesa-probe)
