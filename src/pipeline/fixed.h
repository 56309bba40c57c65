/*
 * pipeline/fixed.h - the fixed-point window coordinates shared by the
 * primitive set-ups (setup.c for triangles, line.c, point.c).
 *
 * Positions are snapped to 1/256 pixel (RAST_SUBPIXEL_ONE, stages.h) and
 * kept in 64-bit integers; a window coordinate is accepted only when it is
 * finite and within RAST_MAX_WINDOW_COORD pixels of the origin, which keeps
 * every edge function inside 64 bits (docs/pipeline.md, setup).
 */
#ifndef RAST_PIPELINE_FIXED_H
#define RAST_PIPELINE_FIXED_H

#include "pipeline/stages.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

/* Whether the window coordinate c can be snapped. */
static inline bool rast_window_coord_ok(double c)
{
    return isfinite(c) && fabs(c) <= RAST_MAX_WINDOW_COORD;
}

/* floor(v / 256) for any sign (>> on a negative value is not portable C). */
static inline int64_t rast_floor_div_subpixel(int64_t v)
{
    int64_t q = v / RAST_SUBPIXEL_ONE;
    return (v % RAST_SUBPIXEL_ONE != 0 && v < 0) ? q - 1 : q;
}

/* ceil(v / 256) for any sign. */
static inline int64_t rast_ceil_div_subpixel(int64_t v)
{
    int64_t q = v / RAST_SUBPIXEL_ONE;
    return (v % RAST_SUBPIXEL_ONE != 0 && v > 0) ? q + 1 : q;
}

#endif
