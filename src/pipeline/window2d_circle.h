/*
 * pipeline/window2d_circle.h - what the 2D trace says of tutorial 6's
 * circular window (window2d_circle.c): the mask's rule once, and for each
 * 2D point whether it lies inside the window circle. Not part of the
 * public API; the mask itself is in rast/window2d.h.
 */
#ifndef RAST_PIPELINE_WINDOW2D_CIRCLE_H
#define RAST_PIPELINE_WINDOW2D_CIRCLE_H

#include "rast/scene.h"

#include <stdio.h>

/* The circles, their bounding squares and the per-pixel rule with the
 * numbers of this scene's viewport; nothing for a window that is not a
 * circle. */
void rast_window2d_circle_trace(FILE *f, const rast_scene *scene);
/* How a world point stands to the window circle ("inside the circle",
 * "outside the circle, inside its square", ...), or to the window itself
 * when it is not a circle ("inside the window", "outside the window"). */
const char *rast_window2d_point_says(const rast_window2d *w, rast_vec2 world, bool in_frame);
/* What the mask does to a point the square keeps: "" inside the circle,
 * else a remark that the mask hides it. */
const char *rast_window2d_circle_fate(const rast_window2d *w, rast_vec2 world);

#endif
