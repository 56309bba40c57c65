/*
 * raster_canvas.h - a framebuffer with a coverage counter per pixel, for the
 * rasteriser's tests: every pixel a primitive writes increments its counter,
 * so "each pixel exactly once" is a plain count.
 */
#ifndef RAST_TEST_RASTER_CANVAS_H
#define RAST_TEST_RASTER_CANVAS_H

#include "pipeline/block.h"
#include "pipeline/stages.h"

#include "rast/image.h"

#include <stdint.h>

typedef struct canvas {
    rast_framebuffer fb;
    uint32_t *cov;
    rast_raster_target t;
} canvas;

/* A w x h canvas, depth range 2^24 - 1, all counters 0 (asserts on failure). */
void canvas_init(canvas *c, int w, int h);
void canvas_free(canvas *c);
/* How many times pixel (x, y) (y up) was written. */
uint32_t cov(const canvas *c, int x, int y);
/* A white window-space vertex at (x, y), depth 1000, w = 1. */
rast_window_vertex wv(double x, double y);

/* Whether the centre of pixel (x, y) is inside every edge of p: the
 * rasteriser's integer test, written out for the walks to be checked
 * against. */
bool edges_inside(const rast_setup_prim *p, int64_t x, int64_t y);

/* fb cleared to opaque black at depth 0, and a block target over it with
 * the depth range 2^24 - 1 and its counters at 0. */
rast_block_target cleared_target(rast_framebuffer *fb);

/* Set up the triangle v (no culling, depth-tested) for fb and draw it over
 * the whole of fb with kernel k into t, a target over fb; false when it
 * draws nothing. */
bool draw_triangle(const rast_window_vertex v[3], rast_shading shading, rast_block_kernel k,
                   const rast_framebuffer *fb, rast_block_target *t);

#endif
