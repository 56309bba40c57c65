/*
 * pipeline/raster_line.h - the block walk of a line's quad (raster_line.c)
 * and the two steps of the block walk (raster.c) it shares.
 *
 * A line of width 1 is a thin quad (line.c); the general walk visits its
 * blocks band by band and runs the kernel on all the box's rows of each,
 * though the quad crosses only one to three rows of most. The line walk
 * instead bounds each group of eight pixels along the quad's long axis by
 * its edges (the rasteriser's integer edge test, docs/pipeline.md §6,
 * stepped exactly), and gives each block the quad's span reaches only the
 * rows and columns of that span. The kernel still applies the edge test
 * itself: the bounds only choose which blocks, rows and columns it
 * visits, so the bytes are the general walk's.
 */
#ifndef RAST_PIPELINE_RASTER_LINE_H
#define RAST_PIPELINE_RASTER_LINE_H

#include "pipeline/block.h"

#include <stdbool.h>
#include <stdint.h>

/* Run the kernel k on one job (the plain kernel where pixel histories are
 * kept, raster.c). */
void rast_block_run(rast_block_kernel k, rast_block_job *job, rast_block_target *t);

/* The float steps of p's attributes into job (the same for every block). */
void rast_block_steps(const rast_shade_setup *sh, rast_block_job *job);

/* Draw p, a primitive whose edge steps fit 32 bits (not RAST_PRIM_WIDE),
 * over the pixels of [x0, x1) x [y0, y1) (inside its box) with kernel k,
 * visiting only the blocks, and in them only the rows and columns, that
 * hold a pixel inside every edge. Correct for any convex primitive;
 * quickest for a line's quad, whose end edges are parallel to an axis. */
void rast_line_raster(const rast_prim *p, int x0, int y0, int x1, int y1, rast_block_kernel k,
                      rast_block_target *t);

/* The larger and the smaller of two 64-bit edge values or bounds, for the
 * walks of raster.c and raster_line.c. */
static inline int64_t max64(int64_t a, int64_t b)
{
    return a > b ? a : b;
}

static inline int64_t min64(int64_t a, int64_t b)
{
    return a < b ? a : b;
}

/* floor(n / d) for d > 0, and its remainder in [0, d) into *rem. */
static inline int64_t rast_floor_div(int64_t n, int64_t d, int64_t *rem)
{
    int64_t q = n / d, r = n % d;
    if (r < 0) {
        q--;
        r += d;
    }
    *rem = r;
    return q;
}

/* The axes of a walk over [x0, x1) x [y0, y1): u along x (by_columns)
 * when more of p's edges are vertical than horizontal (an x-major line's
 * ends), else along the box's longer side; v across it. [u0, u1) is the
 * box's range of u cut to what p's edges without a v term leave inside
 * (each such edge c + au u > 0 holds exactly the u on one side of
 * floor(-c / |au|)), [v0, v1) the box's range of v. */
typedef struct rast_line_axes {
    bool by_columns; /* u is x */
    int64_t u0, u1, v0, v1;
} rast_line_axes;

/* p's axes over the box into *a; false when no u is left. */
bool rast_line_axes_of(const rast_prim *p, int x0, int y0, int x1, int y1, rast_line_axes *a);

#if defined(__x86_64__) || defined(__i386__)
/* rast_line_raster's pixels with the AVX2 kernel's bytes, eight pixels of
 * the long axis to a vector (line_avx2.c). Only for targets without pixel
 * histories or a coverage hook, and depth in float (those go to the plain
 * kernel). false, having drawn nothing, when the quad's edges are too
 * steep for its 32-bit lanes: then the block walk draws it. */
bool rast_line_avx2(const rast_prim *p, int x0, int y0, int x1, int y1, rast_block_target *t);
#endif

#endif
