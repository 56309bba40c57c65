/*
 * pipeline/block_simd.h - the block kernel written once for any vector
 * width; block_sse2.c (4 lanes) and block_avx2.c (8 lanes) include it with
 * their own intrinsics behind the macros below. Every operation is the one
 * the plain kernel (block_c.c) does, lane for lane and in the same order:
 *
 *   coverage  e + eb * row + ea * column > 0 for each crossing edge (32-bit)
 *   depth     clamp(z, 0, zmax) * (2^24 - 1), rounded to nearest even by
 *             the conversion instruction, then the `>` test (signed 32-bit
 *             compares are exact: depths are below 2^24)
 *   colour    (c / w) * (1 / (1 / w)), clamped to [0, 1], * 255, rounded
 *
 * max(x, 0) is written with x first: the instruction returns its second
 * operand when the first is NaN, which is how NaN lands on 0 as in the
 * plain kernel. The conversion rounds as the MXCSR says, to nearest even
 * unless a program changed it (llvmpipe's code makes the same assumption).
 *
 * A vector covers a whole group of W pixels of a row; the lanes outside the
 * primitive's box are read and written back unchanged, which is safe
 * because a block lies inside one tile and a tile belongs to one thread. A
 * block that runs past the framebuffer's last column goes to the plain
 * kernel instead.
 *
 * The including file defines W, VF, VI, KERNEL (the function's name) and:
 *   vf_set1 vf_load vf_add vf_mul vf_div vf_max vf_min vf_cvt (to VI)
 *   vi_set1 vi_load vi_store vi_add vi_cmpgt vi_and vi_or vi_andnot vi_slli
 *   vi_bits (the lanes' sign bits as an int)
 *   vi_mul_lanes(a, first) (a * (first + k) in lane k)
 */
#include "pipeline/block.h"

#include <string.h>

#define GROUPS (RAST_BLOCK_SIZE / W)

/* What does not change from row to row of one block. The colour's part is
 * filled only when a pixel first passes the depth test (colour_ready). */
typedef struct simd_block {
    VF dz[GROUPS];
    VI de[4][GROUPS];
    VI col[GROUPS]; /* all ones on the lanes inside the box */
    bool colour_ready;
    VF dw[GROUPS], dc[4][GROUPS];
    /* 1/w does not vary (a primitive parallel to the image plane): then
     * w + dwdy row + dwdx column is exactly w in every lane, and ow holds
     * its one division for the whole block. */
    VF ow;
} simd_block;

static const float lanes[RAST_BLOCK_SIZE] = {0, 1, 2, 3, 4, 5, 6, 7};

static void block_init(const rast_block_job *j, simd_block *s)
{
    static const int32_t bits[RAST_BLOCK_SIZE] = {1, 2, 4, 8, 16, 32, 64, 128};
    s->colour_ready = false;
    s->ow = vf_set1(0.0f);
    for (int g = 0; g < GROUPS; g++) {
        s->dz[g] = vf_mul(vf_set1(j->dzdx), vf_load(lanes + g * W));
        s->dw[g] = vf_set1(0.0f); /* colour_init fills these when needed */
        for (int i = 0; i < 4; i++) {
            s->dc[i][g] = vf_set1(0.0f);
        }
        for (int e = 0; e < j->edge_count; e++) {
            s->de[e][g] = vi_mul_lanes(j->ea[e], g * W); /* exact in 32 bits (block.h) */
        }
        VI inside = vi_and(vi_set1((int32_t)j->col_mask), vi_load(bits + g * W));
        s->col[g] = vi_cmpgt(inside, vi_set1(0));
    }
}

static void colour_init(rast_block_job *j, simd_block *s)
{
    rast_block_colour_corner(j);
    s->ow = vf_div(vf_set1(1.0f), vf_set1(j->w));
    for (int g = 0; g < GROUPS; g++) {
        VF l = vf_load(lanes + g * W);
        s->dw[g] = vf_mul(vf_set1(j->dwdx), l);
        for (int i = 0; i < 4; i++) {
            s->dc[i][g] = vf_mul(vf_set1(j->dcdx[i]), l);
        }
    }
    s->colour_ready = true;
}

/* The covered lanes of group g of row r. */
static VI coverage(const rast_block_job *j, const simd_block *s, int r, int g)
{
    VI m = s->col[g];
    for (int e = 0; e < j->edge_count; e++) {
        VI v = vi_add(vi_set1(j->e[e] + j->eb[e] * r), s->de[e][g]);
        m = vi_and(m, vi_cmpgt(v, vi_set1(0)));
    }
    return m;
}

static VI depth_of(VF z, VF zmax)
{
    VF c = vf_min(vf_max(z, vf_set1(0.0f)), zmax);
    return vf_cvt(vf_mul(c, vf_set1(16777215.0f)));
}

static VI unorm8(VF c)
{
    VF f = vf_min(vf_max(c, vf_set1(0.0f)), vf_set1(1.0f));
    return vf_cvt(vf_mul(f, vf_set1(255.0f)));
}

/* The RGBA8 colours of group g, as one int per pixel (r in the low byte). */
#define INLINE static inline __attribute__((always_inline))

/* The state a block's work depends on most, passed as arguments so that
 * the kernel below can call the same body with constants for the common
 * cases and let the compiler drop the branches: whether the depth test is
 * on, which colour channels are constant (cm, a mask as in
 * rast_shade_setup), and whether 1/w is constant (flat: then colour_init's
 * ow serves every lane). */
INLINE VI colours(const rast_block_job *j, const simd_block *s, const float rc[4], float rw, int g,
                  unsigned cm, bool flat)
{
    const rast_shade_setup *p = &j->prim->s.shade;
    VI out = vi_set1(0);
    if (cm == 0xfu) {
        int32_t rgba;
        memcpy(&rgba, p->constant, 4);
        return vi_set1(rgba);
    }
    /* The perspective divide, or its one value for the block. */
    VF ow = flat ? s->ow : vf_div(vf_set1(1.0f), vf_add(vf_set1(rw), s->dw[g]));
    for (int i = 0; i < 4; i++) {
        VI ch = (cm & (1u << i)) ? vi_set1(p->constant[i])
                                 : unorm8(vf_mul(vf_add(vf_set1(rc[i]), s->dc[i][g]), ow));
        out = vi_or(out, i == 0 ? ch : vi_slli(ch, 8 * i));
    }
    return out;
}

INLINE VI blend(VI mask, VI new_value, VI old_value)
{
    return vi_or(vi_and(mask, new_value), vi_andnot(mask, old_value));
}

INLINE void group(rast_block_job *j, simd_block *s, int r, int g, VI cov, rast_block_target *t,
                  bool depth_test, unsigned cm, bool flat)
{
    float fr = (float)r;
    size_t idx = (size_t)(j->y + r) * (size_t)t->width + (size_t)(j->x + g * W);
    VI pass = cov;
    if (depth_test) {
        VF z = vf_add(vf_set1(j->z + j->dzdy * fr), s->dz[g]);
        VI q = depth_of(z, vf_set1(t->zmax));
        VI stored = vi_load(t->depth + idx);
        pass = vi_and(cov, vi_cmpgt(q, stored));
        vi_store(t->depth + idx, blend(pass, q, stored));
    }
    int bits = vi_bits(pass);
    if (bits == 0) {
        return;
    }
    if (cm != 0xfu && !s->colour_ready) {
        colour_init(j, s);
    }
    float rc[4];
    for (int i = 0; i < 4; i++) {
        rc[i] = j->c[i] + j->dcdy[i] * fr;
    }
    VI col = colours(j, s, rc, j->w + j->dwdy * fr, g, cm, flat);
    uint8_t *dst = t->rgba + 4 * idx;
    vi_store(dst, blend(pass, col, vi_load(dst)));
    t->written += (uint64_t)__builtin_popcount((unsigned)bits);
}

INLINE void block_body(rast_block_job *j, rast_block_target *t, bool depth_test, unsigned cm,
                       bool flat)
{
    simd_block s;
    block_init(j, &s);
    for (int r = j->row0; r < j->row1; r++) {
        for (int g = 0; g < GROUPS; g++) {
            VI cov = coverage(j, &s, r, g);
            int bits = vi_bits(cov);
            if (bits != 0) {
                t->tested += (uint64_t)__builtin_popcount((unsigned)bits);
                group(j, &s, r, g, cov, t, depth_test, cm, flat);
            }
        }
    }
}

void KERNEL(rast_block_job *j, rast_block_target *t)
{
    if (j->x + RAST_BLOCK_SIZE > t->width) {
        rast_block_c(j, t);
        return;
    }
    bool depth_test = (j->prim->flags & RAST_PRIM_DEPTH_TEST) != 0;
    unsigned cm = j->prim->s.shade.constant_mask;
    bool flat = j->dwdx == 0.0f && j->dwdy == 0.0f; /* 1/w constant: ow serves every lane */
    /* The same body, specialised for the usual states: depth-tested, with
     * constant alpha (vertex colours) or all channels constant. */
    if (depth_test && cm == 0x8u) {
        block_body(j, t, true, 0x8u, flat);
    } else if (depth_test && cm == 0xfu) {
        block_body(j, t, true, 0xfu, false);
    } else {
        block_body(j, t, depth_test, cm, flat);
    }
}
