/*
 * pipeline/history.h - pixel history: what every primitive did at a few
 * chosen pixels, in draw order (rast_render_options.history).
 *
 * A probe is a pixel in window coordinates (y up, as the trace prints it).
 * The rasteriser sends every block that holds a probe to the plain C
 * kernel (block_c.c), which is the reference every other kernel matches
 * byte for byte; it records, for each primitive covering the probe, the
 * numbers it used: the interpolated depth before and after rounding, the
 * value then in the depth buffer and the test's outcome, the colour before
 * and after rounding to 8 bits. A probe's pixel lies in one tile, and a
 * tile is drawn by one thread at a time, so its events arrive in the
 * scene's order with no lock.
 */
#ifndef RAST_PIPELINE_HISTORY_H
#define RAST_PIPELINE_HISTORY_H

#include "rast/image.h"
#include "rast/pipeline.h"
#include "rast/scene.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* What one primitive did at a probe's pixel. */
typedef struct rast_pixel_event {
    uint32_t object,
        primitive;   /* the scene's object, the mesh primitive (a clipped piece: its triangle) */
    bool depth_test; /* the object is depth-tested */
    bool passed;     /* the depth test passed (always, without it) */
    double z;        /* the depth before rounding, in T's units (0 .. ZR) */
    uint32_t depth, stored; /* after rounding; the value the buffer held */
    float colour[4];        /* r, g, b, a before rounding (not clamped) */
    uint8_t rgba[4];        /* after rounding: what was written when it passed */
} rast_pixel_event;

typedef struct rast_probe {
    int x, y;
    rast_pixel_event *events;
    size_t count, cap;
    bool truncated; /* an event could not be kept (out of memory) */
} rast_probe;

typedef struct rast_probes {
    rast_probe *probe;
    size_t count;
} rast_probes;

/* Probes for the pixels of options (none when it asks for none); an error
 * for a pixel outside width x height. */
rast_status rast_probes_init(rast_probes *ps, const rast_render_options *options, int width,
                             int height, rast_error *err);
void rast_probes_free(rast_probes *ps);
/* The probe at (x, y), or NULL. */
rast_probe *rast_probes_at(const rast_probes *ps, int x, int y);
/* Whether a probe lies in [x0, x1) x [y0, y1). */
bool rast_probes_in(const rast_probes *ps, int x0, int y0, int x1, int y1);
/* Keep e (when memory allows). */
void rast_probe_record(rast_probe *p, const rast_pixel_event *e);
/* Each probe's history, then the pixel's final colour and depth in fb. */
void rast_probes_print(const rast_probes *ps, const rast_scene *scene, const rast_framebuffer *fb,
                       FILE *out);

#endif
