/*
 * The rasteriser: which pixels a primitive covers, block by block.
 *
 * A primitive's box, cut to a rectangle (the whole framebuffer, or a tile
 * when the work is split), is walked in 8 x 8 blocks on a fixed grid of
 * multiples of 8. Every edge function is known at each block's corner, in
 * 64-bit integers, stepped exactly from block to block; its largest and
 * smallest values over the block follow from the signs of the steps, so a
 * block outside one edge is skipped, an edge the block lies wholly inside
 * is dropped, and only the edges that cross the block go to the kernel, as
 * 32-bit values (block.h). A wide box first bounds each band of blocks by
 * where its edges cross the band, so that a thin primitive does not test
 * every block of its box; a line's quad has a walk of its own along its
 * long axis (raster_line.c), which also cuts each block's rows.
 * llvmpipe does the same hierarchically, 64 -> 16 -> 4, in
 * lp_rast_tri_tmp.h; which pixels are inside depends only on the integer
 * edge values, never on the block size or the rectangle.
 *
 * The kernel then does, for each covered pixel: depth from its plane, the
 * depth test (pipeline/depth.h), and colour = (colour / w) / (1 / w), the
 * perspective divide, as block.h describes.
 */
#include "pipeline/block.h"

#include "pipeline/depth.h"
#include "pipeline/history.h"
#include "pipeline/raster_line.h"

#include <math.h>
#include <stdlib.h>

/* Steps below this keep every value of an edge that crosses a block inside
 * 32 bits: such a value lies within 7 (|a| + |b|) of zero, twice over for
 * the corner's distance to the far side. */
#define NARROW_LIMIT (INT64_C(1) << 27)

bool rast_prim_finish(rast_prim *p, bool depth_test, int width, int height)
{
    const rast_setup_prim *s = &p->s;
    int64_t x0 = max64(s->x0, 0), y0 = max64(s->y0, 0);
    int64_t x1 = min64(s->x1, width), y1 = min64(s->y1, height);
    if (x0 >= x1 || y0 >= y1) {
        return false;
    }
    p->x0 = (int32_t)x0;
    p->y0 = (int32_t)y0;
    p->x1 = (int32_t)x1;
    p->y1 = (int32_t)y1;
    p->flags = depth_test ? RAST_PRIM_DEPTH_TEST : 0u;
    if (s->max_step >= NARROW_LIMIT) {
        p->flags |= RAST_PRIM_WIDE;
    }
    return true;
}

rast_block_target rast_block_target_of(rast_framebuffer *fb, double zr)
{
    rast_block_target t = {fb->rgba, fb->depth, fb->width, zr, 1.0f, false, NULL, NULL, NULL, 0, 0};
    if (zr <= RAST_DEPTH_GL_RANGE) {
        t.zmax = (float)(zr / RAST_DEPTH_GL_RANGE);
    } else {
        t.depth_double = true;
    }
    return t;
}

/* One edge over the blocks of one primitive: its value at the current
 * block's corner, stepped by exact integer additions, and the offsets to
 * its largest and smallest values over an 8 x 8 block. */
typedef struct edge_walk {
    int64_t e, step_x, step_y, hi, lo;
} edge_walk;

static void edge_walk_init(const rast_edge *ed, int x, int y, edge_walk *w)
{
    const int64_t span = RAST_BLOCK_SIZE - 1;
    int64_t ax = ed->a * span, by = ed->b * span;
    w->e = ed->c + ed->a * x + ed->b * y;
    w->step_x = ed->a * RAST_BLOCK_SIZE;
    w->step_y = ed->b * RAST_BLOCK_SIZE;
    w->hi = max64(ax, 0) + max64(by, 0);
    w->lo = min64(ax, 0) + min64(by, 0);
}

#define ALWAYS_INLINE static inline __attribute__((always_inline))

/* The edges crossing the block whose corner values ew[i].e hold (the first
 * n of p's), into job; false when the block is outside one edge. Written
 * without branches on the values: whether a block is inside, outside or
 * crossed by an edge is as good as random along a primitive's border, and
 * such branches are mispredicted. Every edge is written at the next free
 * place and kept there only when it crosses. */
ALWAYS_INLINE bool classify_edges_n(const rast_prim *p, const edge_walk *ew, rast_block_job *job,
                                    int n)
{
    /* Narrow prims only reach here with |e| small; a wide one goes to the
     * plain kernel, which ignores these values. */
    bool wide = (p->flags & RAST_PRIM_WIDE) != 0;
    bool outside = false;
    int k = 0;
    for (int i = 0; i < n; i++) {
        int64_t e = ew[i].e;
        outside |= e + ew[i].hi <= 0;
        job->e[k] = wide ? 0 : (int32_t)e;
        job->ea[k] = wide ? 0 : (int32_t)p->s.edge[i].a;
        job->eb[k] = wide ? 0 : (int32_t)p->s.edge[i].b;
        k += e + ew[i].lo <= 0; /* else the whole block is inside this edge */
    }
    job->edge_count = k;
    return !outside;
}

/* The float steps of every attribute, the same for every block: depth as
 * GL's window depth z / (2^24 - 1), as llvmpipe interpolates it. */
void rast_block_steps(const rast_shade_setup *sh, rast_block_job *job)
{
    job->dzdx = (float)(sh->z.dadx * RAST_GL_DEPTH_SCALE);
    job->dzdy = (float)(sh->z.dady * RAST_GL_DEPTH_SCALE);
    job->dwdx = (float)sh->oow.dadx;
    job->dwdy = (float)sh->oow.dady;
    for (int i = 0; i < 4; i++) {
        job->dcdx[i] = (float)sh->cw[i].dadx;
        job->dcdy[i] = (float)sh->cw[i].dady;
    }
    rast_block_floor_steps(job);
}

/* Where each edge crosses a row: x = k0 + k1 y on the line c + a x + b y =
 * 0, in double, for the band bound below (edges with a = 0 have none). */
typedef struct edge_line {
    double k0, k1;
    int side; /* +1: inside to the right (a > 0), -1: to the left, 0: a = 0 */
} edge_line;

static void edge_lines(const rast_prim *p, edge_line *l)
{
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        l[i].side = e->a > 0 ? 1 : e->a < 0 ? -1 : 0;
        l[i].k0 = e->a != 0 ? -(double)e->c / (double)e->a : 0.0;
        l[i].k1 = e->a != 0 ? -(double)e->b / (double)e->a : 0.0;
    }
}

/* The columns [*x0, *x1) of the band of rows [y0, y1) that p's edges can
 * leave inside: an edge with a > 0 is positive only right of its line, one
 * with a < 0 only left of it. The bound is worked in double with a pixel to
 * spare on each side; it only saves visiting blocks, whose own exact test
 * still decides (a thin line's box would otherwise cost a block test for
 * every block of its box). */
static void band_columns(const rast_prim *p, const edge_line *l, int y0, int y1, int *x0, int *x1)
{
    double box0 = (double)*x0, box1 = (double)*x1;
    double lo = box0, hi = box1;
    for (int i = 0; i < p->s.edge_count; i++) {
        if (l[i].side == 0) {
            continue;
        }
        double at0 = l[i].k0 + l[i].k1 * y0, at1 = l[i].k0 + l[i].k1 * (y1 - 1);
        if (l[i].side > 0) {
            double x = (at0 < at1 ? at0 : at1) - 1.0;
            lo = x > lo ? x : lo;
        } else {
            double x = (at0 > at1 ? at0 : at1) + 2.0;
            hi = x < hi ? x : hi;
        }
    }
    /* Clamped to the box before any conversion: a nearly horizontal edge
     * crosses the band far outside it. */
    lo = lo > box1 ? box1 : lo;
    hi = hi < lo ? lo : hi;
    *x0 = (int)lo;
    *x1 = (int)hi;
}

/* Boxes at most this many blocks wide visit every block of a row: bounding
 * the band costs more than it saves. */
#define BAND_MIN_BLOCKS 4

/* Run the kernel on one block, or the plain kernel when the block holds a
 * pixel whose history is being kept (it records what it does there). */
void rast_block_run(rast_block_kernel k, rast_block_job *job, rast_block_target *t)
{
    if (t->probes != NULL && rast_probes_in(t->probes, job->x, job->y + job->row0,
                                            job->x + RAST_BLOCK_SIZE, job->y + job->row1)) {
        k = rast_block_c;
    }
    k(job, t);
}

/* A box inside one block (most primitives of a dense mesh): the block is
 * the whole walk, with none of the stepping below. */
static void raster_one_block(const rast_prim *p, int x0, int y0, int x1, int y1,
                             rast_block_kernel k, rast_block_target *t)
{
    const int mask = RAST_BLOCK_SIZE - 1;
    int bx = x0 & ~mask, by = y0 & ~mask;
    edge_walk ew[4];
    for (int i = 0; i < p->s.edge_count; i++) {
        edge_walk_init(&p->s.edge[i], bx, by, &ew[i]);
    }
    rast_block_job job;
    job.prim = p;
    if (!classify_edges_n(p, ew, &job, p->s.edge_count)) {
        return;
    }
    rast_block_steps(&p->s.shade, &job);
    job.x = bx;
    job.y = by;
    job.row0 = y0 - by;
    job.row1 = y1 - by;
    job.col_mask = ((1u << (x1 - bx)) - 1u) & ~((1u << (x0 - bx)) - 1u);
    rast_block_depth_corner(&job); /* the colour waits for the kernel */
    rast_block_run(k, &job, t);
}

/* A primitive whose pixels setup found, those of them inside
 * [x0, x1) x [y0, y1). */
static void raster_covered(const rast_prim *p, int x0, int y0, int x1, int y1, rast_block_target *t)
{
    int bx = (int)p->s.x0, by = (int)p->s.y0;
    unsigned row = (1u << (x1 - bx)) - (1u << (x0 - bx));
    unsigned rows = 0;
    for (int y = y0; y < y1; y++) {
        rows |= row << (RAST_COVER_SIZE * (y - by));
    }
    unsigned cover = p->s.cover & rows;
    if (cover == 0) {
        return;
    }
    rast_block_job job;
    job.prim = p;
    rast_block_steps(&p->s.shade, &job);
    rast_block_cover(&job, cover, t);
}

/* The blocks of p's first n edges over [x0, x1) x [y0, y1), row of blocks
 * by row, each that some pixel may cover handed to kernel k. */
ALWAYS_INLINE void walk_blocks(const rast_prim *p, int x0, int y0, int x1, int y1,
                               rast_block_kernel k, rast_block_target *t, int n)
{
    const int mask = RAST_BLOCK_SIZE - 1;
    int bx0 = x0 & ~mask, by0 = y0 & ~mask;
    edge_walk rows[4];
    for (int i = 0; i < n; i++) {
        edge_walk_init(&p->s.edge[i], bx0, by0, &rows[i]);
    }
    bool banded = x1 - bx0 > BAND_MIN_BLOCKS * RAST_BLOCK_SIZE;
    edge_line lines[4];
    if (banded) {
        edge_lines(p, lines);
    }
    rast_block_job job;
    job.prim = p;
    rast_block_steps(&p->s.shade, &job);
    for (int by = by0; by < y1; by += RAST_BLOCK_SIZE) {
        job.y = by;
        job.row0 = y0 > by ? y0 - by : 0;
        job.row1 = y1 - by < RAST_BLOCK_SIZE ? y1 - by : RAST_BLOCK_SIZE;
        int sx0 = x0, sx1 = x1;
        if (banded) {
            band_columns(p, lines, by + job.row0, by + job.row1, &sx0, &sx1);
        }
        int first = sx0 & ~mask;
        edge_walk ew[4];
        for (int i = 0; i < n; i++) {
            ew[i] = rows[i];
            ew[i].e += ew[i].step_x * ((first - bx0) / RAST_BLOCK_SIZE);
        }
        for (int bx = first; bx < sx1; bx += RAST_BLOCK_SIZE) {
            bool hit = classify_edges_n(p, ew, &job, n);
            for (int i = 0; i < n; i++) {
                ew[i].e += ew[i].step_x;
            }
            if (!hit) {
                continue;
            }
            int c0 = x0 > bx ? x0 - bx : 0;
            int c1 = x1 - bx < RAST_BLOCK_SIZE ? x1 - bx : RAST_BLOCK_SIZE;
            job.x = bx;
            job.col_mask = ((1u << c1) - 1u) & ~((1u << c0) - 1u);
            rast_block_depth_corner(&job);
            rast_block_run(k, &job, t);
        }
        for (int i = 0; i < n; i++) {
            rows[i].e += rows[i].step_y;
        }
    }
}

void rast_prim_raster(const rast_prim *p, rast_rect rect, rast_block_kernel k, rast_block_target *t)
{
    int x0 = p->x0 > rect.x0 ? p->x0 : rect.x0;
    int y0 = p->y0 > rect.y0 ? p->y0 : rect.y0;
    int x1 = p->x1 < rect.x1 ? p->x1 : rect.x1;
    int y1 = p->y1 < rect.y1 ? p->y1 : rect.y1;
    if (x0 >= x1 || y0 >= y1) {
        return;
    }
    if ((p->flags & RAST_PRIM_WIDE) != 0 || t->depth_double || t->coverage != NULL) {
        k = rast_block_c;
    }
    if (p->s.covered && k != rast_block_c && t->probes == NULL) {
        raster_covered(p, x0, y0, x1, y1, t);
        return;
    }
    const int mask = RAST_BLOCK_SIZE - 1;
    int bx0 = x0 & ~mask, by0 = y0 & ~mask;
    if (bx0 == ((x1 - 1) & ~mask) && by0 == ((y1 - 1) & ~mask)) {
        raster_one_block(p, x0, y0, x1, y1, k, t);
        return;
    }
    if (p->s.edge_count == 4 && (p->flags & RAST_PRIM_WIDE) == 0) {
#if defined(RAST_HAVE_X86_KERNELS)
        if (k == rast_block_avx2 && t->probes == NULL && rast_line_avx2(p, x0, y0, x1, y1, t)) {
            return; /* a line's quad, along its long axis */
        }
#endif
        rast_line_raster(p, x0, y0, x1, y1, k, t); /* a line's quad */
        return;
    }
    if (p->s.edge_count == 3) {
        walk_blocks(p, x0, y0, x1, y1, k, t, 3); /* a triangle: its loops unrolled */
    } else {
        walk_blocks(p, x0, y0, x1, y1, k, t, p->s.edge_count);
    }
}

void rast_raster_prim(const rast_setup_prim *s, rast_raster_target *t, rast_rect region)
{
    rast_prim p;
    p.s = *s;
    if (!rast_prim_finish(&p, t->depth_test, t->fb->width, t->fb->height)) {
        return;
    }
    rast_block_target bt = rast_block_target_of(t->fb, t->zr);
    bt.coverage = t->coverage;
    rast_prim_raster(&p, region, rast_block_c, &bt);
    t->pixels_tested += bt.tested;
    t->pixels_written += bt.written;
}
