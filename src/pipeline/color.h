/*
 * pipeline/color.h - colours to 8 bits per channel.
 *
 * A channel c is stored as rint(fl32(fl32(c) . 255)): c taken to single
 * precision (GL receives colours as floats), clamped to [0, 1], multiplied by
 * 255 in single precision, and rounded to the nearest integer with ties to
 * even. That is llvmpipe's conversion of a fragment colour to UNORM8
 * (src/gallium/auxiliary/gallivm/lp_bld_conv.c, lp_build_conv: min(c, 1)
 * times 255 in float, then lp_build_iround, i.e. cvtps2dq, with a saturating
 * pack that takes negatives and NaN to 0), and the clear colour follows the
 * same rule (util_format's float_to_ubyte). docs/llvmpipe-facts.md §3 has
 * the measurements; away from ties this is just round(255 c).
 */
#ifndef RAST_PIPELINE_COLOR_H
#define RAST_PIPELINE_COLOR_H

#include "rast/scene.h"

#include <math.h>
#include <stdint.h>

/* The nearest integer to v, ties to even (as SSE's cvtps2dq rounds in its
 * default mode), whatever the FPU rounding mode is. For |v| < 2^52: the
 * truncation and the fraction are exact there, so only integer steps and
 * exact compares decide. */
static inline double rast_round_half_even(double v)
{
    int64_t t = (int64_t)v;   /* towards zero */
    double d = v - (double)t; /* exact: the fraction, with v's sign */
    /* Past halfway, or halfway with t odd, moves one step away from zero.
     * Written with & and | on the comparisons, not branches: the fraction
     * of a snapped coordinate is as good as random, and a branch on it is
     * mispredicted half the time. */
    int64_t odd = t & 1;
    int64_t up = (int64_t)(d > 0.5) | ((int64_t)(d == 0.5) & odd);
    int64_t down = (int64_t)(d < -0.5) | ((int64_t)(d == -0.5) & odd);
    return (double)(t + up - down);
}

/* One channel to 0..255. */
static inline uint8_t rast_unorm8(double c)
{
    float f = (float)c;
    if (!(f > 0.0f)) {
        return 0; /* also NaN */
    }
    if (f >= 1.0f) {
        return 255;
    }
    float scaled = f * 255.0f; /* rounded to single precision, as llvmpipe does */
    return (uint8_t)rast_round_half_even((double)scaled);
}

/* Channel i of c: r, g, b, a for i = 0 .. 3. */
static inline double rast_color_channel(const rast_color *c, int i)
{
    return i == 0 ? c->r : i == 1 ? c->g : i == 2 ? c->b : c->a;
}

/* A colour to RGBA8. */
void rast_color_to_rgba8(rast_color c, uint8_t out[4]);

#endif
