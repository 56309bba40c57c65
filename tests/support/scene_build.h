/*
 * scene_build.h - scenes built in code for the pipeline tests, without the
 * scene parser.
 *
 * A scene starts as the parser's defaults would leave it: black background,
 * the camera at the origin looking down -z (no look-at, no view transforms,
 * no field of view), near 1, far 10, and the whole image as viewport with
 * ZR = 2^24 - 1. Objects are appended with copies of the arrays given; the
 * pointer scene_build_add returns stays valid until the next add.
 *
 *     rast_scene s;
 *     scene_build_init(&s, 16, 16);
 *     rast_object *o = scene_build_add(&s, RAST_TRIANGLES, 3, pos, col, 3, idx);
 *     scene_build_xform(o, scene_build_translate(0, 0, -2));
 *     ... rast_render(&s, &fb, NULL, &stats, &err) ...
 *     scene_build_free(&s);
 */
#ifndef RAST_TEST_SCENE_BUILD_H
#define RAST_TEST_SCENE_BUILD_H

#include "rast/scene.h"

#include <stddef.h>
#include <stdint.h>

/* ZR for a 24-bit depth buffer. */
#define SCENE_BUILD_ZR 16777215.0

void scene_build_init(rast_scene *s, int width, int height);
/* Append an object; NULL colours make every vertex white. NULL on failure. */
rast_object *scene_build_add(rast_scene *s, rast_primitive primitive, size_t vertex_count,
                             const rast_vec3 *positions, const rast_color *colors,
                             size_t index_count, const uint32_t *indices);
/* Append a transform to an object's list (applied after those before it). */
void scene_build_xform(rast_object *o, rast_xform xf);
/* Free everything scene_build_* allocated. */
void scene_build_free(rast_scene *s);

rast_xform scene_build_translate(double x, double y, double z);
rast_xform scene_build_rotate_y(double degrees);
rast_color scene_build_rgb(double r, double g, double b);

#endif
