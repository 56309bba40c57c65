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

/* An offset that makes every value setup divides positive: they are
 * below 2^61 in size (products of coordinates within 2^29 and deltas
 * within 2^30, docs/pipeline.md), and it is a multiple of 256. */
#define RAST_DIV_OFFSET (UINT64_C(1) << 62)

/* floor(v / 256) for |v| < 2^62, either sign: shifted after moving v up by
 * RAST_DIV_OFFSET (>> on a negative value is not portable C, and a branch
 * on the sign would be mispredicted as often as the signs change). */
static inline int64_t rast_floor_div_subpixel(int64_t v)
{
    uint64_t up = (uint64_t)v + RAST_DIV_OFFSET;
    return (int64_t)(up >> RAST_SUBPIXEL_BITS) - (int64_t)(RAST_DIV_OFFSET >> RAST_SUBPIXEL_BITS);
}

/* ceil(v / 256) for |v| < 2^62. */
static inline int64_t rast_ceil_div_subpixel(int64_t v)
{
    return -rast_floor_div_subpixel(-v);
}

#endif
