/*
 * The plain C block kernel: the reference every SIMD kernel must match byte
 * for byte (block.h gives the arithmetic). It decides coverage from the
 * primitive's own 64-bit edges, so it also draws the primitives whose edges
 * do not fit the SIMD kernels' 32 bits, and it keeps the test hook that
 * counts coverage.
 */
#include "pipeline/block.h"

#include "pipeline/block_pixel.h"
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
    return rast_pixel_depth(zw, t->zmax, before);
}

static void shade(const rast_block_job *j, const rast_row_values *v, int k, rast_block_target *t,
                  int px, int py)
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
        rast_pixel_colour(j, v, fk, e.colour, e.rgba);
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
        rast_row_values v = rast_row_start(j, r);
        int py = j->y + r;
        for (int k = 0; k < RAST_BLOCK_SIZE; k++) {
            int px = j->x + k;
            if ((j->col_mask & (1u << k)) != 0 && inside(j->prim, px, py)) {
                shade(j, &v, k, t, px, py);
            }
        }
    }
}
