/*
 * The rasteriser: which pixels a set-up primitive covers, and what each
 * covered pixel receives.
 *
 * It walks the primitive's bounding box, cut to a rectangle of the
 * framebuffer (the whole image today; a tile when the work is split), in
 * 8 x 8 blocks. For each block the edge functions are evaluated once at its
 * corner; their largest and smallest values over the block follow from the
 * signs of the steps, so a block outside one edge is skipped and a block
 * inside all of them is filled without testing a pixel. In a partial block
 * the edge values are stepped by additions only, pixel to pixel and row to
 * row (llvmpipe does the same hierarchically, 64 -> 16 -> 4, in
 * lp_rast_tri_tmp.h; the pixels chosen depend only on the integer edge
 * values, so the block size does not change them).
 *
 * A covered pixel: depth from its affine plane, the depth test (pipeline/
 * depth.h), then colour = (colour / w) / (1 / w): one division per pixel,
 * the perspective one. Every attribute is evaluated straight from its plane
 * at the pixel's centre, so a pixel's value does not depend on the block or
 * the rectangle it was reached from.
 */
#include "pipeline/stages.h"

#include "pipeline/color.h"
#include "pipeline/depth.h"

#include <string.h>

#define BLOCK 8

static inline double plane_at(const rast_attr_plane *p, double x, double y)
{
    return p->a0 + p->dadx * x + p->dady * y;
}

static inline void shade_pixel(const rast_shade_setup *s, rast_raster_target *t, int px, int py)
{
    rast_framebuffer *fb = t->fb;
    size_t idx = (size_t)py * (size_t)fb->width + (size_t)px;
    double x = (double)px, y = (double)py;
    if (t->coverage != NULL) {
        t->coverage[idx]++;
    }
    t->pixels_tested++;
    if (t->depth_test) {
        uint32_t z = rast_depth_quantize(plane_at(&s->z, x, y), t->zr);
        if (!rast_depth_test(z, fb->depth[idx])) {
            return;
        }
        fb->depth[idx] = z;
    }
    /* With the test off GL writes no depth either. */
    uint8_t *dst = fb->rgba + 4 * idx;
    if (s->constant_mask == 0xfu) {
        memcpy(dst, s->constant, 4);
    } else {
        double w = 1.0 / plane_at(&s->oow, x, y); /* the perspective divide */
        for (int i = 0; i < 4; i++) {
            dst[i] = (s->constant_mask & (1u << i)) ? s->constant[i]
                                                    : rast_unorm8(plane_at(&s->cw[i], x, y) * w);
        }
    }
    t->pixels_written++;
}

static inline int64_t max64(int64_t a, int64_t b)
{
    return a > b ? a : b;
}

static inline int64_t min64(int64_t a, int64_t b)
{
    return a < b ? a : b;
}

/* One block [bx, bx + bw) x [by, by + bh). */
static void raster_block(const rast_setup_prim *p, rast_raster_target *t, int bx, int by, int bw,
                         int bh)
{
    int64_t e0[4];
    bool full = true;
    for (int i = 0; i < p->edge_count; i++) {
        const rast_edge *e = &p->edge[i];
        e0[i] = e->c + e->a * bx + e->b * by;
        int64_t ax = e->a * (bw - 1), by_ = e->b * (bh - 1);
        int64_t hi = e0[i] + max64(ax, 0) + max64(by_, 0);
        int64_t lo = e0[i] + min64(ax, 0) + min64(by_, 0);
        if (hi <= 0) {
            return; /* the whole block is outside this edge */
        }
        if (lo <= 0) {
            full = false;
        }
    }
    if (full) {
        for (int y = by; y < by + bh; y++) {
            for (int x = bx; x < bx + bw; x++) {
                shade_pixel(&p->shade, t, x, y);
            }
        }
        return;
    }
    int64_t row[4];
    memcpy(row, e0, sizeof row);
    for (int y = by; y < by + bh; y++) {
        int64_t e[4];
        memcpy(e, row, sizeof e);
        for (int x = bx; x < bx + bw; x++) {
            bool inside = true;
            for (int i = 0; i < p->edge_count; i++) {
                inside = inside && e[i] > 0;
                e[i] += p->edge[i].a;
            }
            if (inside) {
                shade_pixel(&p->shade, t, x, y);
            }
        }
        for (int i = 0; i < p->edge_count; i++) {
            row[i] += p->edge[i].b;
        }
    }
}

void rast_raster_prim(const rast_setup_prim *p, rast_raster_target *t, rast_rect region)
{
    int64_t x0 = max64(max64(p->x0, region.x0), 0);
    int64_t y0 = max64(max64(p->y0, region.y0), 0);
    int64_t x1 = min64(min64(p->x1, region.x1), t->fb->width);
    int64_t y1 = min64(min64(p->y1, region.y1), t->fb->height);
    if (x0 >= x1 || y0 >= y1) {
        return;
    }
    for (int64_t by = y0; by < y1; by += BLOCK) {
        int bh = (int)min64(BLOCK, y1 - by);
        for (int64_t bx = x0; bx < x1; bx += BLOCK) {
            int bw = (int)min64(BLOCK, x1 - bx);
            raster_block(p, t, (int)bx, (int)by, bw, bh);
        }
    }
}
