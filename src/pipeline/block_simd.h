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
 *   vi_set1 vi_load vi_store vi_add vi_cmpgt vi_min vi_least (of the lanes) vi_and vi_or vi_andnot
 * vi_slli vi_bits (the lanes' sign bits as an int) vi_mul_lanes(a, first) (a * (first + k) in lane
 * k)
 */
#include "pipeline/block.h"

#include <string.h>

#define GROUPS (RAST_BLOCK_SIZE / W)

#define INLINE static inline __attribute__((always_inline))

static const float lanes[RAST_BLOCK_SIZE] = {0, 1, 2, 3, 4, 5, 6, 7};

/* Everything the rows of one block read, held in locals: the colour stores
 * go through byte pointers, which may alias anything in memory, so values
 * read from the job or the target inside the row loop would be loaded
 * again after every store. The colour's part is filled only when a pixel
 * first passes the depth test (ready). */
typedef struct simd_block {
    VF dz[GROUPS];
    VI e[4][GROUPS]; /* the crossing edges along the current row */
    VI eb[4];        /* their steps from row to row */
    VI col[GROUPS];  /* all ones on the lanes inside the box */
    float z, dzdy;
    bool ready;
    float w, dwdy, c[4], dcdy[4];
    VF dw[GROUPS], dc[4][GROUPS];
    /* 1/w does not vary (a primitive parallel to the image plane): then
     * w + dwdy row + dwdx column is exactly w in every lane, and ow holds
     * its one division for the whole block. */
    VF ow;
    VI constant; /* the constant channels, in place in the RGBA word */
    VI keep;     /* all ones in the bytes of the channels that vary */
    unsigned cm; /* the constant mask itself: which channels need no work */
} simd_block;

/* The crossing edges along the first row, their steps, and the box's
 * columns: all that coverage needs. */
INLINE void coverage_init(const rast_block_job *j, simd_block *s)
{
    static const int32_t bits[RAST_BLOCK_SIZE] = {1, 2, 4, 8, 16, 32, 64, 128};
    for (int e = 0; e < j->edge_count; e++) {
        s->eb[e] = vi_set1(j->eb[e]);
    }
    for (int g = 0; g < GROUPS; g++) {
        for (int e = 0; e < j->edge_count; e++) {
            /* e + eb row + ea column, stepped exactly in 32 bits (block.h) */
            s->e[e][g] =
                vi_add(vi_set1(j->e[e] + j->eb[e] * j->row0), vi_mul_lanes(j->ea[e], g * W));
        }
        VI inside = vi_and(vi_set1((int32_t)j->col_mask), vi_load(bits + g * W));
        s->col[g] = vi_cmpgt(inside, vi_set1(0));
    }
}

INLINE void block_init(const rast_block_job *j, simd_block *s)
{
    const rast_shade_setup *p = &j->prim->s.shade;
    s->ready = false;
    /* Set by colour_init before any use; zero here only so that GCC's
     * maybe-uninitialized analysis (RelWithDebInfo) can see it. */
    s->w = 0.0f;
    s->dwdy = 0.0f;
    s->ow = vf_set1(0.0f);
    for (int g = 0; g < GROUPS; g++) {
        s->dw[g] = s->ow;
    }
    s->z = j->z;
    s->dzdy = j->dzdy;
    /* The constant bytes in place in the RGBA word (little-endian, as every
     * CPU these kernels run on). */
    uint32_t keep = ~rast_constant_bytes(p->constant_mask), constant;
    memcpy(&constant, p->constant, sizeof constant);
    s->constant = vi_set1(constant & ~keep);
    s->keep = vi_set1(keep);
    s->cm = p->constant_mask;
    for (int g = 0; g < GROUPS; g++) {
        s->dz[g] = vf_mul(vf_set1(j->dzdx), vf_load(lanes + g * W));
    }
    coverage_init(j, s);
}

/* The colour's corner values and steps, for the channels a body computes
 * (the others are constant): rast_block_colour_corner's values. */
INLINE void colour_init(const rast_block_job *j, simd_block *s, int channels)
{
    const rast_shade_setup *sh = &j->prim->s.shade;
    double x = (double)j->x, y = (double)j->y;
    s->w = rast_plane_corner(&sh->oow, x, y);
    s->dwdy = j->dwdy;
    s->ow = vf_div(vf_set1(1.0f), vf_set1(s->w));
    for (int i = 0; i < channels; i++) {
        s->c[i] = rast_plane_corner(&sh->cw[i], x, y);
        s->dcdy[i] = j->dcdy[i];
    }
    for (int g = 0; g < GROUPS; g++) {
        VF l = vf_load(lanes + g * W);
        s->dw[g] = vf_mul(vf_set1(j->dwdx), l);
        for (int i = 0; i < channels; i++) {
            s->dc[i][g] = vf_mul(vf_set1(j->dcdx[i]), l);
        }
    }
    s->ready = true;
}

/* The covered lanes of group g of the current row. */
INLINE VI coverage(int edges, const simd_block *s, int g)
{
    VI m = s->col[g];
    for (int e = 0; e < edges; e++) {
        m = vi_and(m, vi_cmpgt(s->e[e][g], vi_set1(0)));
    }
    return m;
}

INLINE VI depth_of(VF z, VF zmax)
{
    VF c = vf_min(vf_max(z, vf_set1(0.0f)), zmax);
    return vf_cvt(vf_mul(c, vf_set1(16777215.0f)));
}

INLINE VI unorm8(VF c)
{
    VF f = vf_min(vf_max(c, vf_set1(0.0f)), vf_set1(1.0f));
    return vf_cvt(vf_mul(f, vf_set1(255.0f)));
}

/* How a kernel body treats the colour channels, fixed at compile time for
 * each body below so that the compiler drops what a body does not need. */
typedef enum channels {
    ALL_CONSTANT,   /* one RGBA word for the whole primitive */
    RGB_VARY,       /* red, green, blue from their planes, alpha constant */
    ALL_VARY,       /* all four from their planes */
    ALPHA_CONSTANT, /* red, green, blue, some of them constant */
    ANY_CONSTANT,   /* all four, some of them constant */
} channels;

/* The channels a body computes, and whether it must skip the constant
 * ones among them. */
#define CHANNELS(ch) ((ch) == RGB_VARY || (ch) == ALPHA_CONSTANT ? 3 : 4)
#define MIXED(ch)    ((ch) == ALPHA_CONSTANT || (ch) == ANY_CONSTANT)

/* The RGBA8 colours of group g of row r, as one int per pixel (r in the low
 * byte). A constant channel is skipped (the branch goes the same way for
 * every row of a primitive) and its byte merged in from the primitive's
 * own value (the plain kernel's) with the keep mask. flat: 1/w is
 * constant, and colour_init's ow serves every lane. */
INLINE VI colours(const simd_block *s, float fr, int g, channels ch, bool flat)
{
    if (ch == ALL_CONSTANT) {
        return s->constant;
    }
    /* The perspective divide, or its one value for the block. */
    VF ow = flat ? s->ow : vf_div(vf_set1(1.0f), vf_add(vf_set1(s->w + s->dwdy * fr), s->dw[g]));
    VI out = vi_set1(0);
    for (int i = 0; i < CHANNELS(ch); i++) {
        if (MIXED(ch) && ((s->cm >> i) & 1u)) {
            continue; /* constant: its byte comes from s->constant (the same branch every row) */
        }
        VF row = vf_set1(s->c[i] + s->dcdy[i] * fr);
        VI c = unorm8(vf_mul(vf_add(row, s->dc[i][g]), ow));
        out = vi_or(out, i == 0 ? c : vi_slli(c, 8 * i));
    }
    return vi_or(vi_and(out, s->keep), s->constant);
}

INLINE VI blend(VI mask, VI new_value, VI old_value)
{
    return vi_or(vi_and(mask, new_value), vi_andnot(mask, old_value));
}

/* Pixel counts of one block, added to the target's at its end. */
typedef struct block_counts {
    unsigned tested, written;
} block_counts;

/* One group of W pixels of a row: depth, test, colour. With the depth test,
 * *low takes the least of the depths the group leaves (the floor's new
 * value, when the block is visited whole). */
INLINE void group(rast_block_job *j, simd_block *s, float fr, int g, VI cov, uint32_t *depth,
                  uint8_t *rgba, VF zmax, block_counts *n, VI *low, bool depth_test, channels ch,
                  bool flat)
{
    VI pass = cov;
    if (depth_test) {
        VF z = vf_add(vf_set1(s->z + s->dzdy * fr), s->dz[g]);
        VI q = depth_of(z, zmax);
        VI stored = vi_load(depth);
        pass = vi_and(cov, vi_cmpgt(q, stored));
        VI left = blend(pass, q, stored);
        vi_store(depth, left);
        *low = vi_min(*low, left);
    }
    int bits = vi_bits(pass);
    if (bits == 0) {
        return;
    }
    if (ch != ALL_CONSTANT && !s->ready) {
        colour_init(j, s, CHANNELS(ch));
    }
    VI col = colours(s, fr, g, ch, flat);
    vi_store(rgba, blend(pass, col, vi_load(rgba)));
    n->written += (unsigned)__builtin_popcount((unsigned)bits);
}

/* floor: the block's depth floor when the body visits all its rows with
 * the depth test, else NULL; it is raised to the least depth the block
 * holds afterwards (the groups no pixel covers are read for it too). */
INLINE void block_body(rast_block_job *j, rast_block_target *t, uint32_t *floor, int edges,
                       bool depth_test, channels ch, bool flat)
{
    simd_block s;
    block_init(j, &s);
    const int width = t->width;
    const VF zmax = vf_set1(t->zmax);
    size_t first = (size_t)(j->y + j->row0) * (size_t)width + (size_t)j->x;
    uint32_t *depth = t->depth + first;
    uint8_t *rgba = t->rgba + 4 * first;
    block_counts n = {0, 0};
    VI low = vi_set1(INT32_MAX);
    for (int r = j->row0; r < j->row1; r++) {
        float fr = (float)r;
        for (int g = 0; g < GROUPS; g++) {
            VI cov = coverage(edges, &s, g);
            int bits = vi_bits(cov);
            if (bits != 0) {
                n.tested += (unsigned)__builtin_popcount((unsigned)bits);
                group(j, &s, fr, g, cov, depth + g * W, rgba + 4 * g * W, zmax, &n, &low,
                      depth_test, ch, flat);
            } else if (floor != NULL) {
                low = vi_min(low, vi_load(depth + g * W));
            }
            for (int e = 0; e < edges; e++) {
                s.e[e][g] = vi_add(s.e[e][g], s.eb[e]);
            }
        }
        depth += width;
        rgba += 4 * (size_t)width;
    }
    if (floor != NULL) {
        *floor = (uint32_t)vi_least(low); /* depths are below 2^24: positive */
    }
    t->tested += n.tested;
    t->written += n.written;
}

/* The covered pixels of a job with `edges` crossing edges. */
INLINE unsigned covered_pixels(const rast_block_job *j, int edges)
{
    if (edges == 0) {
        return (unsigned)(j->row1 - j->row0) * (unsigned)__builtin_popcount(j->col_mask);
    }
    simd_block s;
    coverage_init(j, &s);
    unsigned n = 0;
    for (int r = j->row0; r < j->row1; r++) {
        for (int g = 0; g < GROUPS; g++) {
            n += (unsigned)__builtin_popcount((unsigned)vi_bits(coverage(edges, &s, g)));
            for (int e = 0; e < edges; e++) {
                s.e[e][g] = vi_add(s.e[e][g], s.eb[e]);
            }
        }
    }
    return n;
}

/* One body per depth test, channel kind, constant 1/w and number of
 * crossing edges: the branches on them leave the row loop, and the loops
 * over the edges unroll. */
INLINE void body_for(rast_block_job *j, rast_block_target *t, uint32_t *floor, int edges,
                     bool depth_test, channels ch)
{
    bool flat = j->dwdx == 0.0f && j->dwdy == 0.0f; /* 1/w constant: ow serves every lane */
    if (ch == ALL_CONSTANT) {
        block_body(j, t, floor, edges, depth_test, ALL_CONSTANT, false);
    } else if (flat) {
        block_body(j, t, floor, edges, depth_test, ch, true);
    } else {
        block_body(j, t, floor, edges, depth_test, ch, false);
    }
}

INLINE void body_for_channels(rast_block_job *j, rast_block_target *t, uint32_t *floor, int edges,
                              bool depth_test)
{
    unsigned cm = j->prim->s.shade.constant_mask;
    if (cm == 0xfu) {
        body_for(j, t, floor, edges, depth_test, ALL_CONSTANT);
    } else if (cm == 0x8u) {
        body_for(j, t, floor, edges, depth_test, RGB_VARY);
    } else if (cm == 0u) {
        body_for(j, t, floor, edges, depth_test, ALL_VARY);
    } else if (cm & 0x8u) {
        body_for(j, t, floor, edges, depth_test, ALPHA_CONSTANT);
    } else {
        body_for(j, t, floor, edges, depth_test, ANY_CONSTANT);
    }
}

/* The kernel for a job with `edges` crossing edges, a constant in each
 * call below. With the depth test and floors, a job the block's floor
 * hides (block.h) only has its covered pixels counted. */
INLINE void kernel_for_edges(rast_block_job *j, rast_block_target *t, int edges)
{
    if ((j->prim->flags & RAST_PRIM_DEPTH_TEST) == 0) {
        body_for_channels(j, t, NULL, edges, false);
        return;
    }
    uint32_t *floor = NULL;
    if (t->floor != NULL) {
        floor = rast_floor_at(t->floor, j->x, j->y);
        if (rast_block_hidden(j, *floor)) {
            t->tested += covered_pixels(j, edges);
            return;
        }
        if (j->row0 != 0 || j->row1 != RAST_BLOCK_SIZE) {
            floor = NULL; /* part of the block only: its least depth is not known */
        }
    }
    body_for_channels(j, t, floor, edges, true);
}

void KERNEL(rast_block_job *j, rast_block_target *t)
{
    if (j->x + RAST_BLOCK_SIZE > t->width) {
        rast_block_c(j, t);
        return;
    }
    switch (j->edge_count) {
    case 0:
        kernel_for_edges(j, t, 0);
        break;
    case 1:
        kernel_for_edges(j, t, 1);
        break;
    case 2:
        kernel_for_edges(j, t, 2);
        break;
    case 3:
        kernel_for_edges(j, t, 3);
        break;
    default:
        kernel_for_edges(j, t, 4);
        break;
    }
}
