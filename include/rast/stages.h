/*
 * rast/stages.h - the pipeline's stages as pictures: scenes derived from a
 * scene that show what its camera and the clipping did (notes §3.2.4: the
 * frustum, N mapping it onto the cube |x|, |y|, |z| <= 1, clipping against
 * the cube, T).
 *
 *   world scene  the scene's objects in world coordinates, with its viewing
 *                volume drawn as lines (the cube's eight corners taken back
 *                through (M_view S_fov N)^-1), seen by a camera outside it;
 *   cube scene   what is left after clipping, in the notes' cube
 *                coordinates (x/w, y/w, z/w, near at z = +1): every triangle
 *                clipped by the pipeline's own clipper and divided by w, so
 *                nothing with w <= 0 reaches it, with the cube's twelve
 *                edges, seen obliquely by a camera outside the cube.
 *
 * Both are written as ordinary scene files (docs/scene-format.md): each
 * object's vertices as literal triangles, lines or points with the colours
 * the vertex stage gave them, so rast and rast-osmesa draw them like any
 * other scene. Numbers are written as the nearest float (GL's own
 * precision), so both renderers start from the same coordinates.
 *
 *   rast_render_options opt = {0};
 *   FILE *f = fopen("world.scene", "w");
 *   if (rast_stage_world_scene(&scene, "scene.scene", f, &err) != RAST_OK) ...
 */
#ifndef RAST_STAGES_H
#define RAST_STAGES_H

#include "rast/image.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stdint.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* The world scene of `scene` (named `name` in its header comment) to out. */
rast_status rast_stage_world_scene(const rast_scene *scene, const char *name, FILE *out,
                                   rast_error *err);

/* The cube scene of `scene` to out. */
rast_status rast_stage_cube_scene(const rast_scene *scene, const char *name, FILE *out,
                                  rast_error *err);

/* The z-buffer of fb, rendered from `scene`, as grey RGBA pixels in rgba
 * (4 width height bytes, row 0 at the bottom as in fb): each pixel's
 * distance from the eye along the view direction, recovered from its depth
 * through T and N, mapped linearly from the near plane (white) to the far
 * plane (black); pixels nothing was drawn on are black. */
rast_status rast_stage_depth_image(const rast_scene *scene, const rast_framebuffer *fb,
                                   uint8_t *rgba, rast_error *err);

/* Draw the outline of the scene's viewport (one pixel wide, just inside
 * it, where it lies in the image) into the RGBA pixels of fb, in colour. */
void rast_stage_viewport_outline(const rast_scene *scene, rast_framebuffer *fb,
                                 const uint8_t colour[4]);

#pragma GCC visibility pop

#endif
