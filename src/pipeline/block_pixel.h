/*
 * pipeline/block_pixel.h - one pixel of a block job in scalar float: the
 * arithmetic of block.h written once, for the plain kernel (block_c.c) and
 * the covered-pixel kernel (block_cover.c), which must write the same
 * bytes as each other and as the SIMD kernels.
 *
 * From the job's corner values and float steps:
 *   row start  r = corner + dady * (float)row
 *   pixel      v = r + dadx * (float)column
 *   depth      clamp(v_z, 0, zmax) * (2^24 - 1) in float, rounded to even
 *   colour     (c / w) * (1 / (1 / w)), clamped to [0, 1], * 255, rounded
 */
#ifndef RAST_PIPELINE_BLOCK_PIXEL_H
#define RAST_PIPELINE_BLOCK_PIXEL_H

#include "pipeline/block.h"
#include "pipeline/color.h"

#include <float.h>
#include <string.h>

/* The attributes at the start of one row of the block. */
typedef struct rast_row_values {
    float z, w, c[4];
} rast_row_values;

static inline rast_row_values rast_row_start(const rast_block_job *j, int r)
{
    float fr = (float)r;
    rast_row_values v;
    v.z = j->z + j->dzdy * fr;
    v.w = j->w + j->dwdy * fr;
    for (int i = 0; i < 4; i++) {
        v.c[i] = j->c[i] + j->dcdy[i] * fr;
    }
    return v;
}

/* v (0 <= v < 2^51) to the nearest integer, ties to even, as the SIMD
 * kernels' conversion instruction rounds it: adding 2^52 leaves no
 * fraction bits, so the sum is rounded by the FPU's mode, which is to
 * nearest even unless a program changed it (the SIMD kernels, and
 * llvmpipe, assume the same). Two additions, against rast_round_half_even's
 * dozen instructions for any mode. Where doubles are evaluated in a wider
 * format (FLT_EVAL_METHOD != 0, the x87 unit) the sum would not be rounded
 * to a double, so the portable rounding is used there. */
static inline uint32_t rast_pixel_round(double v)
{
#if FLT_EVAL_METHOD == 0
    return (uint32_t)((v + 0x1p52) - 0x1p52);
#else
    return (uint32_t)rast_round_half_even(v);
#endif
}

/* GL's window depth in float (clamped to [0, zmax]; NaN lands on 0) to the
 * 24-bit value; *before is the value rounded, in T's units. */
static inline uint32_t rast_pixel_depth(float zw, float zmax, double *before)
{
    float c = zw > 0.0f ? zw : 0.0f;
    c = c < zmax ? c : zmax;
    *before = (double)(c * 16777215.0f);
    return rast_pixel_round(*before);
}

/* One channel in float to 0..255: rast_unorm8's rule, in float. */
static inline uint8_t rast_pixel_unorm8(float f)
{
    if (!(f > 0.0f)) {
        return 0;
    }
    if (f >= 1.0f) {
        return 255;
    }
    return (uint8_t)rast_pixel_round((double)(f * 255.0f));
}

/* The colour of the pixel in column fk of the row v: the constant channels
 * as set up, the others through the perspective divide; before rounding in
 * f, after it in out. The job's colour corner must be set
 * (rast_block_colour_corner) unless every channel is constant. */
static inline void rast_pixel_colour(const rast_block_job *j, const rast_row_values *v, float fk,
                                     float f[4], uint8_t out[4])
{
    const rast_shade_setup *sh = &j->prim->s.shade;
    if (sh->constant_mask == 0xfu) {
        memcpy(out, sh->constant, 4);
        for (int i = 0; i < 4; i++) {
            f[i] = (float)sh->cw[i].a0;
        }
        return;
    }
    float ow = 1.0f / (v->w + j->dwdx * fk);
    for (int i = 0; i < 4; i++) {
        bool constant = (sh->constant_mask & (1u << i)) != 0;
        f[i] = constant ? (float)sh->cw[i].a0 : (v->c[i] + j->dcdx[i] * fk) * ow;
        out[i] = constant ? sh->constant[i] : rast_pixel_unorm8(f[i]);
    }
}

#endif
