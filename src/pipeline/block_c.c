/*
 * The plain C block kernel: the reference every SIMD kernel must match byte
 * for byte (block.h gives the arithmetic). It decides coverage from the
 * primitive's own 64-bit edges, so it also draws the primitives whose edges
 * do not fit the SIMD kernels' 32 bits, and it keeps the test hook that
 * counts coverage.
 */
#include "pipeline/block.h"

#include "pipeline/color.h"
#include "pipeline/depth.h"
#include "pipeline/history.h"

#include <string.h>

static bool inside(const rast_prim *p, int px, int py)
{
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        if (e->c + e->a * px + e->b * py <= 0) {
            return false;
        }
    }
    return true;
}

/* GL's window depth (float) to the 24-bit value: clamp, scale, round;
 * *before is the value rounded, in T's units. */
static uint32_t depth_of(const rast_prim *p, const rast_block_target *t, float zw, int px, int py,
                         double *before)
{
    if (t->depth_double) {
        const rast_attr_plane *z = &p->s.shade.z;
        *before = z->a0 + z->dadx * (double)px + z->dady * (double)py;
        return rast_depth_quantize(*before, t->zr);
    }
    float c = zw > 0.0f ? zw : 0.0f; /* NaN lands on 0 */
    c = c < t->zmax ? c : t->zmax;
    *before = (double)(c * 16777215.0f);
    return (uint32_t)rast_round_half_even(*before);
}

/* One channel in float to 0..255: rast_unorm8's rule, in float. */
static uint8_t unorm8_f(float f)
{
    if (!(f > 0.0f)) {
        return 0;
    }
    if (f >= 1.0f) {
        return 255;
    }
    return (uint8_t)rast_round_half_even((double)(f * 255.0f));
}

typedef struct row_values {
    float z, w, c[4];
} row_values;

static row_values row_start(const rast_block_job *j, int r)
{
    float fr = (float)r;
    row_values v;
    v.z = j->z + j->dzdy * fr;
    v.w = j->w + j->dwdy * fr;
    for (int i = 0; i < 4; i++) {
        v.c[i] = j->c[i] + j->dcdy[i] * fr;
    }
    return v;
}

/* The pixel's colour: the constant channels as set up, the others
 * (c / w) / (1 / w) in float, the perspective divide; before rounding in
 * f, after it in out. */
static void colour_of(const rast_block_job *j, const row_values *v, float fk, float f[4],
                      uint8_t out[4])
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
        out[i] = constant ? sh->constant[i] : unorm8_f(f[i]);
    }
}

static void shade(const rast_block_job *j, const row_values *v, int k, rast_block_target *t, int px,
                  int py)
{
    const rast_prim *p = j->prim;
    size_t idx = (size_t)py * (size_t)t->width + (size_t)px;
    float fk = (float)k;
    if (t->coverage != NULL) {
        t->coverage[idx]++;
    }
    t->tested++;
    rast_probe *probe = t->probes != NULL ? rast_probes_at(t->probes, px, py) : NULL;
    rast_pixel_event e = {p->object, p->source, false, true, 0.0, 0, t->depth[idx], {0}, {0}};
    e.depth = depth_of(p, t, v->z + j->dzdx * fk, px, py, &e.z);
    if ((p->flags & RAST_PRIM_DEPTH_TEST) != 0) {
        e.depth_test = true;
        e.passed = rast_depth_test(e.depth, e.stored);
        if (e.passed) {
            t->depth[idx] = e.depth; /* with the test off GL writes no depth either */
        }
    }
    if (e.passed) {
        colour_of(j, v, fk, e.colour, e.rgba);
        memcpy(t->rgba + 4 * idx, e.rgba, 4);
        t->written++;
    }
    if (probe != NULL) {
        rast_probe_record(probe, &e);
    }
}

void rast_block_c(rast_block_job *j, rast_block_target *t)
{
    if (j->prim->s.shade.constant_mask != 0xfu) {
        rast_block_colour_corner(j);
    }
    for (int r = j->row0; r < j->row1; r++) {
        row_values v = row_start(j, r);
        int py = j->y + r;
        for (int k = 0; k < RAST_BLOCK_SIZE; k++) {
            int px = j->x + k;
            if ((j->col_mask & (1u << k)) != 0 && inside(j->prim, px, py)) {
                shade(j, &v, k, t, px, py);
            }
        }
    }
}
