/* A framebuffer with coverage counters for the rasteriser's tests. */
#include "raster_canvas.h"

#include "check.h"

#include <stdlib.h>
#include <string.h>

void canvas_init(canvas *c, int w, int h)
{
    rast_error err;
    assert_ok(rast_framebuffer_init(&c->fb, w, h, &err));
    c->cov = calloc((size_t)w * (size_t)h, sizeof *c->cov);
    assert_non_null(c->cov);
    memset(&c->t, 0, sizeof c->t);
    c->t.fb = &c->fb;
    c->t.zr = 16777215.0;
    c->t.coverage = c->cov;
}

void canvas_free(canvas *c)
{
    rast_framebuffer_free(&c->fb);
    free(c->cov);
}

uint32_t cov(const canvas *c, int x, int y)
{
    return c->cov[(size_t)y * (size_t)c->fb.width + (size_t)x];
}

rast_window_vertex wv(double x, double y)
{
    rast_window_vertex v = {x, y, 1000.0, 1.0, {1, 1, 1, 1}};
    return v;
}

bool edges_inside(const rast_setup_prim *p, int64_t x, int64_t y)
{
    for (int i = 0; i < p->edge_count; i++) {
        const rast_edge *e = &p->edge[i];
        if (e->c + e->a * x + e->b * y <= 0) {
            return false;
        }
    }
    return true;
}

rast_block_target cleared_target(rast_framebuffer *fb)
{
    static const uint8_t black[4] = {0, 0, 0, 255};
    rast_framebuffer_clear(fb, black, 0);
    return rast_block_target_of(fb, 16777215.0);
}

bool draw_triangle(const rast_window_vertex v[3], rast_shading shading, rast_block_kernel k,
                   const rast_framebuffer *fb, rast_block_target *t)
{
    const rast_window_vertex *pv[3] = {&v[0], &v[1], &v[2]};
    rast_prim p;
    memset(&p, 0, sizeof p);
    if (rast_setup_triangle(pv, RAST_CULL_NONE, shading, &p.s) != RAST_SETUP_OK ||
        (p.s.covered && p.s.cover == 0) || !rast_prim_finish(&p, true, fb->width, fb->height)) {
        return false;
    }
    rast_rect all = {0, 0, fb->width, fb->height};
    rast_prim_raster(&p, all, k, t);
    return true;
}
