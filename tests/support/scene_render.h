/*
 * scene_render.h - one frame of a scene built in code (scene_build.h), for
 * the pipeline tests: a framebuffer the scene's size, the default options,
 * and a cmocka failure if anything goes wrong; and a scene read from text.
 *
 *     rast_framebuffer fb;
 *     rast_render_stats st;
 *     scene_render(&s, &fb, &st);
 *     ... assert on st and fb.rgba ...
 *     scene_render_free(&s, &fb);
 */
#ifndef RAST_TEST_SCENE_RENDER_H
#define RAST_TEST_SCENE_RENDER_H

#include "rast/image.h"
#include "rast/pipeline.h"
#include "rast/scene.h"

/* Initialises fb at s's width x height and renders s into it with the
 * default options, filling st (which may be NULL); asserts success. */
void scene_render(const rast_scene *s, rast_framebuffer *fb, rast_render_stats *st);
/* Loads a scene from text (named t.scene in its errors); a failure
 * prints the error and fails the test. */
void scene_from_text(const char *text, rast_scene *s);
/* Frees the framebuffer and then the scene built with scene_build_init. */
void scene_render_free(rast_scene *s, rast_framebuffer *fb);

#endif
