/*
 * rast/window2d.h - a scene of chapter 1 clipped as the notes clip it.
 *
 * A scene whose camera is a 2D window (`window2d`, docs/scene-format.md
 * "2D scenes") is drawn through the notes' viewing transformation
 * T_w . S . T_v (§1.2, with the rotation R of example 3 for a turned
 * window) after the notes' 2D clipping against the window (§1.4): each
 * polygon2d triangle by Sutherland-Hodgman, each polyline2d segment by
 * Liang-Barsky, each points2d point by the inside test, all in the
 * window's own frame (the world for an axis-aligned window, after T_w . R
 * for a turned one), as rast/clip2d.h does them. What is left is what the
 * pipeline draws; its cube then stands on the window's edges and has
 * nothing more to cut. A circular window (tutorial 6) is clipped against
 * its bounding square, then per pixel against the viewport circle
 * (rast_window2d_mask below).
 *
 * New vertices take the colour the primitive has there (affine in the
 * plane, as a triangle's colours are); with flat shading every piece keeps
 * the colour of the primitive's last vertex, as GL's clipper does.
 *
 *     rast_scene clipped;
 *     if (rast_window2d_clip(&scene, stdout, &clipped, &err) == RAST_OK) {
 *         rast_render(&clipped, &fb, NULL, NULL, &err);
 *         rast_window2d_clipped_free(&clipped);
 *     }
 */
#ifndef RAST_WINDOW2D_H
#define RAST_WINDOW2D_H

#include "rast/image.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stdio.h>

/* *out is *in with each 2D object replaced by its clipped copy, in world
 * coordinates (its transforms already applied); every other part is
 * shared with *in, which must outlive *out. A scene without a 2D camera
 * comes out as it is. When trace is not NULL it receives the 2D
 * viewing transformation's matrices, each 2D point's way through T_w,
 * (R,) S and T_v, and what the clipping did to each primitive. Free *out
 * with rast_window2d_clipped_free, never rast_scene_free. */
rast_status rast_window2d_clip(const rast_scene *in, FILE *trace, rast_scene *out, rast_error *err);
void rast_window2d_clipped_free(rast_scene *clipped);

/* Tutorial 6's circular window: the geometry is clipped against the
 * window circle's bounding square as above, and the picture keeps only the
 * pixels whose centres lie inside or on the viewport circle. This is that
 * circle in window coordinates (pixel (x, y), y up from the bottom row, has
 * its centre at (x + 1/2, y + 1/2)): an ellipse when the scene's viewport
 * is not square. False, *out untouched, when the window is not a circle. */
bool rast_window2d_circle_pixels(const rast_scene *scene, rast_ellipse2 *out);
/* Every pixel whose centre rast_ellipse2_contains does not keep gets the
 * scene's background and the cleared depth; nothing for another window.
 * rast_render calls it once the objects are drawn, before the labels. */
void rast_window2d_mask(const rast_scene *scene, rast_framebuffer *fb);

/* Whether the object is one of chapter 1's 2D kinds. */
bool rast_object_is_2d(const rast_object *obj);

#endif
