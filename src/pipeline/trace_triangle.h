/*
 * pipeline/trace_triangle.h - the teaching trace past the vertices: what
 * became of each triangle (notes §3.2.4: clipping against the cube, the
 * divide and T; then the rasteriser's setup, docs/pipeline.md).
 *
 * For each triangle of a traced object the renderer reports, as it works:
 * the clip codes of its vertices; whether it was inside the volume,
 * rejected (all three vertices outside one plane) or clipped, and for a
 * clipped one the polygon after each plane that cut it (every new vertex
 * with its t along the edge it cut, and its clip, cube and window
 * coordinates) and the fan it became; for each piece, its snapped window
 * coordinates (in 1/256 pixel and in pixels), its signed area and winding
 * and the culling decision, and its bounding box; then the pixels the
 * triangle covered, that passed the depth test and that were written, read
 * from the rasteriser's own counters once the triangle has been drawn. The
 * numbers printed are the ones the pipeline used, so the trace never
 * disagrees with the picture.
 */
#ifndef RAST_PIPELINE_TRACE_TRIANGLE_H
#define RAST_PIPELINE_TRACE_TRIANGLE_H

#include "pipeline/block.h"
#include "pipeline/stages.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

typedef struct rast_triangle_trace {
    FILE *out;
    size_t limit;             /* the most triangles printed (SIZE_MAX: all) */
    size_t printed;           /* so far, in the whole scene */
    bool stopped;             /* the limit was reached and said so */
    const rast_mat4 *t;       /* the viewport matrix T, for the new vertices */
    int width, height;        /* the image, for the boxes cut to it */
    uint64_t tested, written; /* the rasteriser's counts before this triangle */
    uint32_t idx[3];          /* the triangle's mesh vertices */
} rast_triangle_trace;

/* The header of triangle `index` (its mesh indices idx) and its vertices'
 * clip codes. */
void rast_trace_triangle_begin(rast_triangle_trace *tt, size_t index, const uint32_t idx[3],
                               const unsigned code[3]);
/* The clipping decision for a triangle that was not clipped: inside the
 * volume (any == 0), rejected by the planes in all, or not drawable. */
void rast_trace_triangle_unclipped(rast_triangle_trace *tt, unsigned any, unsigned all);
/* A clipped triangle: the polygon after each plane of `planes` that the
 * triangle crosses, then the fan of n vertices it became (n < 3: nothing
 * left). */
void rast_trace_triangle_clipped(rast_triangle_trace *tt, const rast_clip_vertex in[3],
                                 unsigned planes, size_t n);
/* One piece handed to setup: its window vertices v, their snapped
 * positions, the face culling asked for, what setup decided and, when it
 * drew, the primitive it set up (its box). */
void rast_trace_triangle_piece(rast_triangle_trace *tt, size_t piece,
                               const rast_window_vertex *const v[3],
                               const int64_t *const snapped[3], rast_cull cull, rast_setup_result r,
                               const rast_prim *p);
/* The pixels of the triangle: the rasteriser's counts now (after the
 * triangle was drawn) less those before it. */
void rast_trace_triangle_pixels(rast_triangle_trace *tt, uint64_t tested, uint64_t written,
                                bool depth_test);
/* Say once that the limit is reached: the rest is drawn without a trace. */
void rast_trace_triangle_stop(rast_triangle_trace *tt);

#endif
