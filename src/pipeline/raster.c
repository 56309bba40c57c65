/*
 * The rasteriser: which pixels a primitive covers, block by block.
 *
 * A primitive's box, cut to a rectangle (the whole framebuffer, or a tile
 * when the work is split), is walked in 8 x 8 blocks on a fixed grid of
 * multiples of 8. For each block every edge function is evaluated once at
 * its corner, in 64-bit integers; its largest and smallest values over the
 * block follow from the signs of the steps, so a block outside one edge is
 * skipped, an edge the block lies wholly inside is dropped, and only the
 * edges that cross the block go to the kernel, as 32-bit values (block.h).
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

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int64_t max64(int64_t a, int64_t b)
{
    return a > b ? a : b;
}

static int64_t min64(int64_t a, int64_t b)
{
    return a < b ? a : b;
}

/* ceil(v / 256) for any sign. */
static int64_t ceil_div_subpixel(int64_t v)
{
    int64_t q = v / RAST_SUBPIXEL_ONE;
    return (v % RAST_SUBPIXEL_ONE != 0 && v > 0) ? q + 1 : q;
}

/* Steps below this keep every value of an edge that crosses a block inside
 * 32 bits: such a value lies within 7 (|a| + |b|) of zero, twice over for
 * the corner's distance to the far side. */
#define NARROW_LIMIT (INT64_C(1) << 27)

static rast_attr_plane scale_plane(rast_attr_plane p, double s)
{
    rast_attr_plane out = {p.a0 * s, p.dadx * s, p.dady * s};
    return out;
}

bool rast_prim_make(const rast_setup_prim *s, bool depth_test, double zr, int width, int height,
                    rast_prim *p)
{
    int64_t x0 = max64(s->x0, 0), y0 = max64(s->y0, 0);
    int64_t x1 = min64(s->x1, width), y1 = min64(s->y1, height);
    if (x0 >= x1 || y0 >= y1) {
        return false;
    }
    p->x0 = (int32_t)x0;
    p->y0 = (int32_t)y0;
    p->x1 = (int32_t)x1;
    p->y1 = (int32_t)y1;
    p->edge_count = s->edge_count;
    p->flags = depth_test ? RAST_PRIM_DEPTH_TEST : 0u;
    for (int i = 0; i < s->edge_count; i++) {
        p->c[i] = ceil_div_subpixel(s->edge[i].c);
        p->a[i] = s->edge[i].a / RAST_SUBPIXEL_ONE;
        p->b[i] = s->edge[i].b / RAST_SUBPIXEL_ONE;
        if (p->a[i] <= -NARROW_LIMIT || p->a[i] >= NARROW_LIMIT || p->b[i] <= -NARROW_LIMIT ||
            p->b[i] >= NARROW_LIMIT || llabs(p->a[i]) + llabs(p->b[i]) >= NARROW_LIMIT) {
            p->flags |= RAST_PRIM_WIDE;
        }
    }
    const rast_shade_setup *sh = &s->shade;
    p->zr = zr;
    if (zr <= RAST_DEPTH_GL_RANGE) {
        /* GL's window depth in [0, 1], interpolated in float as llvmpipe
         * does, and clamped to ZR's share of it. */
        p->z = scale_plane(sh->z, 1.0 / RAST_DEPTH_GL_RANGE);
        p->zmax = (float)(zr / RAST_DEPTH_GL_RANGE);
    } else {
        p->z = sh->z;
        p->zmax = 1.0f;
        p->flags |= RAST_PRIM_DEPTH_DOUBLE;
    }
    p->oow = sh->oow;
    memcpy(p->cw, sh->cw, sizeof p->cw);
    p->constant_mask = sh->constant_mask;
    memcpy(p->constant, sh->constant, sizeof p->constant);
    return true;
}

static float plane_at_f(const rast_attr_plane *pl, int x, int y)
{
    return (float)(pl->a0 + pl->dadx * (double)x + pl->dady * (double)y);
}

/* The crossing edges of p over the 8 x 8 block at (x, y) into job; false
 * when the block is outside one edge. */
static bool classify_edges(const rast_prim *p, int x, int y, rast_block_job *job)
{
    const int64_t span = RAST_BLOCK_SIZE - 1;
    job->edge_count = 0;
    for (int i = 0; i < p->edge_count; i++) {
        int64_t e = p->c[i] + p->a[i] * x + p->b[i] * y;
        int64_t ax = p->a[i] * span, by = p->b[i] * span;
        int64_t hi = e + max64(ax, 0) + max64(by, 0);
        int64_t lo = e + min64(ax, 0) + min64(by, 0);
        if (hi <= 0) {
            return false;
        }
        if (lo > 0) {
            continue; /* the whole block is inside this edge */
        }
        int k = job->edge_count++;
        /* Narrow prims only reach here with |e| small; a wide one goes to
         * the plain kernel, which ignores these values. */
        job->e[k] = (p->flags & RAST_PRIM_WIDE) ? 0 : (int32_t)e;
        job->ea[k] = (p->flags & RAST_PRIM_WIDE) ? 0 : (int32_t)p->a[i];
        job->eb[k] = (p->flags & RAST_PRIM_WIDE) ? 0 : (int32_t)p->b[i];
    }
    return true;
}

static void shade_corner(const rast_prim *p, int x, int y, rast_block_job *job)
{
    job->z = plane_at_f(&p->z, x, y);
    job->dzdx = (float)p->z.dadx;
    job->dzdy = (float)p->z.dady;
    if (p->constant_mask == 0xfu) {
        return; /* neither 1/w nor colour is needed */
    }
    job->w = plane_at_f(&p->oow, x, y);
    job->dwdx = (float)p->oow.dadx;
    job->dwdy = (float)p->oow.dady;
    for (int i = 0; i < 4; i++) {
        job->c[i] = plane_at_f(&p->cw[i], x, y);
        job->dcdx[i] = (float)p->cw[i].dadx;
        job->dcdy[i] = (float)p->cw[i].dady;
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
    if ((p->flags & (RAST_PRIM_WIDE | RAST_PRIM_DEPTH_DOUBLE)) != 0 || t->coverage != NULL) {
        k = rast_block_c;
    }
    rast_block_job job;
    memset(&job, 0, sizeof job);
    job.prim = p;
    const int mask = RAST_BLOCK_SIZE - 1;
    for (int by = y0 & ~mask; by < y1; by += RAST_BLOCK_SIZE) {
        job.y = by;
        job.row0 = y0 > by ? y0 - by : 0;
        job.row1 = y1 - by < RAST_BLOCK_SIZE ? y1 - by : RAST_BLOCK_SIZE;
        for (int bx = x0 & ~mask; bx < x1; bx += RAST_BLOCK_SIZE) {
            int c0 = x0 > bx ? x0 - bx : 0;
            int c1 = x1 - bx < RAST_BLOCK_SIZE ? x1 - bx : RAST_BLOCK_SIZE;
            if (!classify_edges(p, bx, by, &job)) {
                continue;
            }
            job.x = bx;
            job.col_mask = ((1u << c1) - 1u) & ~((1u << c0) - 1u);
            shade_corner(p, bx, by, &job);
            k(&job, t);
        }
    }
}

void rast_raster_prim(const rast_setup_prim *s, rast_raster_target *t, rast_rect region)
{
    rast_prim p;
    if (!rast_prim_make(s, t->depth_test, t->zr, t->fb->width, t->fb->height, &p)) {
        return;
    }
    rast_block_target bt = {t->fb->rgba, t->fb->depth, t->fb->width, t->coverage, 0, 0};
    rast_prim_raster(&p, region, rast_block_c, &bt);
    t->pixels_tested += bt.tested;
    t->pixels_written += bt.written;
}
