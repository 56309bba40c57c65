/*
 * pipeline/depth.h - the z-buffer's convention (notes §3.2.4).
 *
 * Depth is T's window z, in [0, ZR]. The notes' N sends the near plane to
 * z' = +1 and the far plane to z' = -1, so after T the near plane is at ZR
 * and the far plane at 0: a LARGER depth is NEARER the eye. The buffer
 * therefore starts at 0 (as far as anything can be) and a fragment passes
 * when its depth is GREATER than the stored one. OpenGL's glFrustum is the
 * other way round (near at -1), so the same picture in GL needs
 * glClearDepth(0) and glDepthFunc(GL_GREATER); the reference renderer does
 * exactly that.
 *
 * Quantisation follows llvmpipe for its 24-bit depth buffer: GL's window
 * depth z_w in [0, 1] (our z / (2^24 - 1)) is clamped to [0, 1]
 * (lp_state_fs.c, lp_build_depth_clamp with restrict_depth_values), then
 * stored as rint(fl32(z_w . (2^24 - 1))): the product in single precision,
 * rounded to nearest with ties to even (gallivm/lp_bld_conv.c,
 * lp_build_clamped_float_to_unsigned_norm, the dst_width == mantissa + 1
 * branch, then lp_build_iround). docs/llvmpipe-facts.md §4 measures it. With
 * ZR = 2^24 - 1 (the default) rast stores exactly those integers from its
 * own z; a larger ZR has no GL counterpart and is rounded in double.
 */
#ifndef RAST_PIPELINE_DEPTH_H
#define RAST_PIPELINE_DEPTH_H

#include "pipeline/color.h"

#include "rast/scene.h"

#include <stdbool.h>
#include <stdint.h>

/* What the depth buffer is cleared to: the far limit. */
#define RAST_DEPTH_CLEAR 0u

/* The largest ZR a 32-bit depth buffer holds. */
#define RAST_DEPTH_MAX_RANGE RAST_SCENE_MAX_DEPTH_RANGE

/* The range of a 24-bit depth buffer, GL's (2^24 - 1). */
#define RAST_DEPTH_GL_RANGE 16777215.0

/* Window z -> stored depth: clamp to [0, zr], round half to even. */
static inline uint32_t rast_depth_quantize(double z, double zr)
{
    if (!(z > 0.0)) {
        return 0; /* also NaN */
    }
    if (z >= zr) {
        z = zr;
    }
    if (zr <= RAST_DEPTH_GL_RANGE) {
        /* As llvmpipe: z_w = z / (2^24 - 1) in float, times 2^24 - 1 in float. */
        float zw = (float)(z / RAST_DEPTH_GL_RANGE);
        float scaled = zw * 16777215.0f;
        return (uint32_t)rast_round_half_even((double)scaled);
    }
    return (uint32_t)rast_round_half_even(z);
}

/* The depth test. It is `>` and not `<` because the notes' N puts the near
 * plane at z' = +1: nearer means larger. It is `>` and not `>=` because that
 * is GL_GREATER: of two fragments at the same depth the first one drawn
 * stays. */
static inline bool rast_depth_test(uint32_t incoming, uint32_t stored)
{
    return incoming > stored;
}

/* Whether zr is a depth range the buffer can hold: finite, > 0, < 2^32. */
bool rast_depth_range_valid(double zr);

#endif
