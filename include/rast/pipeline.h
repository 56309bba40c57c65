/*
 * rast/pipeline.h - the fixed-function pipeline, stage by stage, as the notes
 * define it.
 *
 *   object P --M_model--> world --M_view--> eye --S_fov . N--> clip (x y z w)
 *     --clip against -w <= x, y, z <= w--> divide by w --T--> window (pixels,
 *     z in [0, ZR]) --setup, rasterise, depth test--> framebuffer
 *
 * Row vectors throughout (P' = P . M, the notes' §2.5); N and T are the
 * notes' clipped-volume and viewport matrices (§3.2.4), and clipping happens
 * against the cube they define. Each stage is its own module in
 * src/pipeline/ (vertex.c, clip.c, viewport.c, setup.c, raster.c, ...);
 * docs/pipeline.md explains each one. This header is what callers need:
 * render a scene into a framebuffer, with statistics and an optional
 * teaching trace.
 *
 *     rast_scene scene;
 *     rast_framebuffer fb;
 *     rast_render_stats stats;
 *     rast_error err;
 *     if (rast_scene_load_file("scenes/default.scene", &scene, &err) == RAST_OK &&
 *         rast_framebuffer_init(&fb, scene.width, scene.height, &err) == RAST_OK) {
 *         rast_render_options opt = {.trace = stdout};  // or {0}: no trace
 *         if (rast_render(&scene, &fb, &opt, &stats, &err) == RAST_OK) { ... fb.rgba ... }
 *         rast_framebuffer_free(&fb);
 *     }
 *     rast_scene_free(&scene);  // also fine after a failed load
 */
#ifndef RAST_PIPELINE_H
#define RAST_PIPELINE_H

#include "rast/image.h"
#include "rast/mat.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* What a render did (docs/pipeline.md, "Statistics"). Every triangle of the
 * scene's meshes ends in exactly one of outside, culled, empty and drawn, so
 *     triangles_in = triangles_outside + triangles_culled + triangles_empty
 *                    + triangles_drawn;
 * a triangle the clipper cuts into several pieces still counts once.
 *   triangles_in       triangles in the scene's meshes;
 *   triangles_clipped  those that cross the volume's boundary and were cut
 *                      by the clipper (they end drawn, culled, empty, or
 *                      outside when nothing of them is left);
 *   triangles_outside  nothing of them inside the volume: wholly outside
 *                      one plane, or clipped to nothing;
 *   triangles_culled   removed by face culling (cull back or front);
 *   triangles_empty    no area left after snapping to the pixel grid;
 *   triangles_drawn    at least one piece reached the rasteriser;
 *   lines_in/points_in, lines_drawn/points_drawn  the same for lines, points;
 *   pixels_tested      covered pixels (each meets the depth test, if on);
 *   pixels_written     those written (that passed the test, if on);
 *   ms_vertex (the vertex stage, with the divide and T of the vertices
 *   inside the volume), ms_clip (clipping, and T of the clipped vertices),
 *   ms_raster (setup and
 *   binning; the worker threads rasterise meanwhile), ms_total (all of it,
 *   with clearing the framebuffer and waiting for the workers): wall-clock
 *   times (CLOCK_MONOTONIC) on the calling thread;
 *   threads, simd  how it ran (docs/performance.md). */
typedef struct rast_render_stats {
    uint64_t triangles_in, triangles_culled, triangles_clipped, triangles_drawn;
    uint64_t triangles_outside, triangles_empty;
    uint64_t lines_in, lines_drawn, points_in, points_drawn;
    uint64_t pixels_tested, pixels_written;
    double ms_vertex, ms_clip, ms_raster, ms_total;
    int threads;      /* worker threads that rasterised */
    const char *simd; /* the block kernel that ran: "c", "sse2" or "avx2" */
} rast_render_stats;

/* The most worker threads a renderer takes. */
#define RAST_MAX_THREADS 256

/* What became of one object's primitives in a frame
 * (rast_render_options.outcomes): the counts the renderer's stats give for
 * the whole scene, for this object alone, so a caller can say why an
 * object drew nothing. Clipped triangles count once, as their mesh
 * triangle. */
typedef struct rast_object_outcome {
    uint64_t primitives; /* in the mesh */
    uint64_t drawn;      /* set up with area and handed to the rasteriser */
    uint64_t culled;     /* removed by face culling */
    uint64_t empty;      /* no area once snapped to 1/256 pixel */
    /* Wholly outside the volume, by the first of the planes it lies beyond,
     * indexed as rast_clip_plane: right, left, top, bottom, far, near. */
    uint64_t outside[6];
    bool behind_eye; /* every vertex has w <= 0: behind the eye, or at it */
} rast_object_outcome;

/* A pixel in window coordinates: column x from the left, row y from the
 * bottom of the image, as the trace prints them. */
typedef struct rast_pixel {
    int x, y;
} rast_pixel;

typedef struct rast_render_options {
    /* Print every vertex's journey through the stages, in the notes'
     * notation, then what became of every triangle (clipping plane by
     * plane, setup, culling, pixels), to trace (NULL: no trace). */
    FILE *trace;
    /* Above this many vertices the trace says so and stops, unless
     * trace_all is set. 0 means 300. */
    size_t trace_limit;
    bool trace_all;
    /* Trace only object trace_object of the scene (numbered from 0): its
     * matrices, vertices and triangles. */
    bool trace_one_object;
    size_t trace_object;
    /* Pixel history: for each of the history_count pixels, every primitive
     * that covered it in draw order (its depth and colour before and after
     * rounding, the depth test against the value then in the buffer) and
     * the pixel's final colour, printed to history_out after the frame.
     * Each pixel must lie in the image. The blocks that hold one are drawn
     * by the plain C kernel, which gives the same bytes as the others. */
    const rast_pixel *history;
    size_t history_count;
    FILE *history_out;
    /* Room for one outcome per object of the scene, filled by the render
     * (NULL: none). */
    rast_object_outcome *outcomes;
    /* Called now and then with the work done so far (objects finished out of
     * objects in the scene), for a progress display; NULL for none. */
    void (*progress)(void *context, size_t done, size_t total);
    void *progress_context;
    /* Worker threads for rast_render (a rast_renderer has its own): 0 for
     * the default, rast_default_threads(). */
    int threads;
} rast_render_options;

/* The matrices one object passes through, for the trace and for tests.
 * A vertex P (row vector) reaches clip coordinates as
 * P . model . view . fov . n, and window coordinates as (clip / w) . t. */
typedef struct rast_object_matrices {
    rast_mat4 model; /* the object's transforms in order */
    rast_mat4 view;  /* the camera */
    rast_mat4 fov;   /* S_fov (identity for the standard frustum); for a camera of
                      * chapter 3, K: its projection keeping depth (docs/pipeline.md) */
    rast_mat4 n;     /* N(near, far); for a camera of chapter 3, W: its window */
    rast_mat4 t;     /* T(w, h, ZR, X0, Y0) */
} rast_object_matrices;

/* The matrix of one scene transform (rast_xform) in the notes' form. */
rast_status rast_xform_matrix(const rast_xform *xf, rast_mat4 *out, rast_error *err);

/* Every matrix that object `index` of the scene uses. */
rast_status rast_object_matrices_of(const rast_scene *scene, size_t index,
                                    rast_object_matrices *out, rast_error *err);

/* A renderer: worker threads and work buffers kept from frame to frame, so
 * that drawing many frames allocates nothing once the buffers have grown.
 * The primitives are binned into 64 x 64 tiles and each tile is drawn by
 * one thread in the scene's order, so the picture is the same for every
 * number of threads (docs/architecture.md). One renderer draws one frame
 * at a time; several renderers may draw at once.
 *
 *     rast_renderer *r;
 *     if (rast_renderer_create(0, &r, &err) == RAST_OK) {
 *         for (int frame = 0; frame < 100; frame++) {
 *             rast_renderer_render(r, &scene, &fb, NULL, &stats, &err);
 *         }
 *         rast_renderer_destroy(r);
 *     }
 */
typedef struct rast_renderer rast_renderer;

/* The default number of worker threads: RAST_THREADS from the environment
 * when it is a number from 1 to RAST_MAX_THREADS, else the online CPUs. */
int rast_default_threads(void);
/* A renderer with `threads` workers (0: rast_default_threads()). */
rast_status rast_renderer_create(int threads, rast_renderer **out, rast_error *err);
/* Render the scene into fb (which must match scene->width x height): clear
 * to the background with depth 0, then draw every object. */
rast_status rast_renderer_render(rast_renderer *r, const rast_scene *scene, rast_framebuffer *fb,
                                 const rast_render_options *options, rast_render_stats *stats,
                                 rast_error *err);
int rast_renderer_threads(const rast_renderer *r);
/* NULL is fine. */
void rast_renderer_destroy(rast_renderer *r);

/* One frame with a renderer of its own (options->threads workers). */
rast_status rast_render(const rast_scene *scene, rast_framebuffer *fb,
                        const rast_render_options *options, rast_render_stats *stats,
                        rast_error *err);

#pragma GCC visibility pop

#endif
