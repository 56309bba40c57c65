/*
 * pipeline/block.h - the rasteriser's inner loop: one primitive over one
 * 8 x 8 block of pixels.
 *
 * A set-up primitive (stages.h: its edge functions already divided by 256,
 * its planes in double) is made ready for the hot path by rast_prim_finish:
 * its box cut to the framebuffer and its flags set. The rasteriser (raster.c)
 * walks the 8 x 8 blocks of a rectangle, always aligned to multiples of 8 in
 * window coordinates, and for each block hands a kernel a rast_block_job:
 *
 *   coverage  the edges that cross the block, as 32-bit values at its
 *             corner with their steps (the edges wholly inside it are left
 *             out, a block outside one edge never reaches a kernel);
 *   shading   every attribute at the block's corner in float, from its
 *             double plane, with its float steps per pixel.
 *
 * Inside the block every value is a fixed sequence of float operations
 * from the corner value, the same in every kernel:
 *
 *   row value  r = corner + dady * (float)row
 *   pixel      v = r + dadx * (float)column
 *
 * so the plain C kernel and the SIMD kernels (block_sse2.c, block_avx2.c)
 * write the same bytes, and since blocks sit on a fixed grid, so does any
 * split of the image into tiles and threads. docs/pipeline.md, "The block
 * kernels", gives the arithmetic and why it stays within llvmpipe's float
 * rounding.
 */
#ifndef RAST_PIPELINE_BLOCK_H
#define RAST_PIPELINE_BLOCK_H

#include "pipeline/depth.h"
#include "pipeline/stages.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#define RAST_BLOCK_SIZE 8

/* Flags of a rast_prim. */
enum {
    RAST_PRIM_DEPTH_TEST = 1u << 0,
    /* Edge steps too large for 32-bit values inside a block: only the plain
     * kernel, in 64-bit arithmetic, draws it. */
    RAST_PRIM_WIDE = 1u << 1,
};

/* A primitive ready for the blocks: the set-up primitive, its box cut to
 * the framebuffer, and how it is drawn. Setup writes s in place (the
 * renderer sets up straight into the tiler's chunk). */
typedef struct rast_prim {
    rast_setup_prim s;
    int32_t x0, y0, x1, y1; /* s's box inside the framebuffer, [x0, x1) x [y0, y1) */
    uint32_t flags;
    uint32_t object, source; /* the scene's object and its mesh primitive (pixel history) */
} rast_prim;

/* Finish p, whose s is set up, for a framebuffer of width x height. false
 * when its box misses the framebuffer (then there is nothing to draw). */
bool rast_prim_finish(rast_prim *p, bool depth_test, int width, int height);

/* Where a block's pixels go, and what they met. */
typedef struct rast_block_target {
    uint8_t *rgba;              /* the framebuffer, row 0 at the bottom */
    uint32_t *depth;            /* the same, one value per pixel */
    int width;                  /* pixels per row */
    double zr;                  /* the depth range ZR */
    float zmax;                 /* GL's window depth is clamped to ZR / (2^24 - 1) */
    bool depth_double;          /* ZR past 2^24 - 1: depth in double, plain kernel only */
    uint32_t *coverage;         /* test hook (stages.h); plain kernel only */
    struct rast_probes *probes; /* pixel history (history.h): its blocks go to the plain kernel */
    /* The depth floors of the tile being drawn, or NULL: for each of its
     * 8 x 8 blocks, a value no stored depth of the block is below
     * (rast_floor_at). Used and raised by the SIMD kernels only. */
    uint32_t *floor;
    uint64_t tested, written;
} rast_block_target;

/* A target over fb with depth range zr, counters at 0. */
rast_block_target rast_block_target_of(rast_framebuffer *fb, double zr);

/* One block of one primitive for a kernel. */
typedef struct rast_block_job {
    int x, y;             /* the block's corner pixel (multiples of 8) */
    int row0, row1;       /* rows to visit, [row0, row1) in 0..8 */
    unsigned col_mask;    /* bit k: column k is inside the box */
    int edge_count;       /* edges crossing the block */
    int32_t e[4];         /* their values at the corner pixel */
    int32_t ea[4], eb[4]; /* their steps per column and per row */
    float z, dzdx, dzdy;
    double zreach, zslack; /* rast_block_floor_steps */
    float w, dwdx, dwdy;
    float c[4], dcdx[4], dcdy[4];
    const rast_prim *prim;
} rast_block_job;

/* 0xff in each byte of an RGBA8 word (red in the low byte, as the SIMD
 * kernels store it on the little-endian CPUs they run on) whose channel
 * constant_mask (rast_shade_setup) says is constant, 0 in the others: the
 * multiplication takes bit i of the mask to bit 0 of byte i (no two of its
 * terms meet there), and 0xff spreads that bit over its byte. */
static inline uint32_t rast_constant_bytes(unsigned constant_mask)
{
    return ((constant_mask & 0xfu) * 0x204081u & 0x01010101u) * 0xffu;
}

/* A double plane at pixel (x, y), rounded once to float: how every
 * attribute reaches a block's corner. */
static inline float rast_plane_corner(const rast_attr_plane *p, double x, double y)
{
    return (float)(p->a0 + p->dadx * x + p->dady * y);
}

/* 1/w and colour/w at the job's corner, from their double planes, into
 * job->w and job->c. A kernel calls it only once some pixel of the block has
 * passed the depth test: many blocks never need the colour. */
static inline void rast_block_colour_corner(rast_block_job *job)
{
    const rast_shade_setup *sh = &job->prim->s.shade;
    double x = (double)job->x, y = (double)job->y;
    job->w = rast_plane_corner(&sh->oow, x, y);
    for (int i = 0; i < 4; i++) {
        job->c[i] = rast_plane_corner(&sh->cw[i], x, y);
    }
}

/* 1 / (2^24 - 1): T's z to GL's window depth, which is what the blocks
 * interpolate (as llvmpipe does). */
#define RAST_GL_DEPTH_SCALE (1.0 / RAST_DEPTH_GL_RANGE)

/* Depth at the job's corner, from its double plane, rounded once to
 * float. */
static inline void rast_block_depth_corner(rast_block_job *job)
{
    const rast_attr_plane *z = &job->prim->s.shade.z;
    job->z = (float)((z->a0 + z->dadx * (double)job->x + z->dady * (double)job->y) *
                     RAST_GL_DEPTH_SCALE);
}

/* The depth floor. The depth test keeps a fragment only when it is nearer,
 * that is larger (depth.h), so within a frame a stored depth never goes
 * down: a value once below every depth of a block stays below them, however
 * the block is drawn afterwards and by whichever kernel. A kernel that has
 * read all 64 depths of a block after drawing it raises the block's floor
 * to their least; a job none of whose pixels can come out above the floor
 * fails the depth test everywhere, and the kernel only counts its covered
 * pixels. The picture is the same with or without it.
 *
 * The floors are kept tile by tile, the 64 blocks of a 64 x 64 tile
 * together (the tiler's tile: tiler.c checks it), so that the threads
 * drawing neighbouring tiles never write to the same cache line. */
#define RAST_FLOOR_TILE 64

/* In the floors of a tile, the floor of the block whose corner is pixel
 * (x, y) of the framebuffer (multiples of 8). */
static inline uint32_t *rast_floor_at(uint32_t *tile, int x, int y)
{
    const unsigned side = RAST_FLOOR_TILE / RAST_BLOCK_SIZE, mask = RAST_FLOOR_TILE - 1;
    return tile + ((unsigned)y & mask) / RAST_BLOCK_SIZE * side +
           ((unsigned)x & mask) / RAST_BLOCK_SIZE;
}

/* Whether no pixel of the job can pass the depth test against stored
 * depths of at least `floor`. The kernels compute a pixel's depth in float
 * (two products and two sums from the corner value, then the scale to
 * 2^24 - 1 and the rounding); in double, the plane's largest value over
 * the block's 8 x 8 pixels is bounded from above, each float operation's
 * rounding by 2^-24 of its operands' size (one unit of the 24-bit depth
 * per unit of size; four operations, counted twice over), and the scaling
 * and rounding by two units. A NaN or infinite depth is never hidden. */
static inline bool rast_block_hidden(const rast_block_job *j, uint32_t floor)
{
    double z = (double)j->z;
    double bound = (z + j->zreach) * RAST_DEPTH_GL_RANGE + 8.0 * fabs(z) + j->zslack;
    return bound <= (double)floor;
}

/* The parts of that bound which are the same for every block: the depth's
 * largest rise from a block's corner over its 8 x 8 pixels, and the
 * rounding of the rises, 8 units per unit of their size, plus 2. */
static inline void rast_block_floor_steps(rast_block_job *j)
{
    double dx = 7.0 * (double)j->dzdx, dy = 7.0 * (double)j->dzdy;
    j->zreach = (dx > 0.0 ? dx : 0.0) + (dy > 0.0 ? dy : 0.0);
    j->zslack = 8.0 * (fabs(dx) + fabs(dy)) + 2.0;
}

/* A kernel may write job's colour fields (rast_block_colour_corner). */
typedef void (*rast_block_kernel)(rast_block_job *job, rast_block_target *t);

/* The plain C kernel, built everywhere, and the reference for the others. */
void rast_block_c(rast_block_job *job, rast_block_target *t);
#if defined(__x86_64__) || defined(__i386__)
#define RAST_HAVE_X86_KERNELS 1
void rast_block_sse2(rast_block_job *job, rast_block_target *t);
void rast_block_avx2(rast_block_job *job, rast_block_target *t);
#endif

/* The pixels of a primitive whose small box setup has covered
 * (rast_setup_prim's cover), those of `cover` only (the same bits, cut to
 * the rectangle being drawn): one at a time with the plain kernel's
 * arithmetic, each from the corner of the 8 x 8 block holding it, so the
 * bytes are the block kernels'. job holds the primitive and its steps. */
void rast_block_cover(rast_block_job *job, unsigned cover, rast_block_target *t);

/* The SIMD paths. */
typedef enum rast_simd {
    RAST_SIMD_C,
    RAST_SIMD_SSE2,
    RAST_SIMD_AVX2,
} rast_simd;

/* The path to use: RAST_SIMD=c|sse2|avx2 in the environment when it names
 * one this CPU runs, else the best this CPU runs. */
rast_simd rast_simd_choose(void);
/* Whether this CPU (and this build) runs s. */
bool rast_simd_supported(rast_simd s);
const char *rast_simd_name(rast_simd s);
rast_block_kernel rast_simd_kernel(rast_simd s);

/* Draw p over the pixels of rect (aligned or not) with the kernel k; what
 * the SIMD kernels cannot take (RAST_PRIM_WIDE, a target's depth_double or
 * coverage hook) goes to the plain kernel. With any other kernel, a
 * primitive whose pixels setup found (covered) goes to rast_block_cover,
 * unless pixel histories are kept: the plain kernel stays the reference
 * the faster paths are compared with. */
void rast_prim_raster(const rast_prim *p, rast_rect rect, rast_block_kernel k,
                      rast_block_target *t);

#endif
