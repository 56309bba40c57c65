/*
 * The covered-pixel kernel: the pixels of a small primitive that setup
 * found inside (rast_setup_cover), drawn one at a time with the plain
 * kernel's arithmetic (block_pixel.h). Most triangles of a dense mesh cover
 * one or two pixels; for them a block kernel's set-up of a whole 8 x 8
 * block costs far more than the pixels themselves.
 *
 * Each pixel's values start from the corner of the 8 x 8 block holding it,
 * exactly as in the block kernels, so the bytes are theirs wherever the
 * box falls on the block grid.
 */
#include "pipeline/block.h"

#include "pipeline/block_pixel.h"
#include "pipeline/depth.h"

#include <limits.h>
#include <string.h>

void rast_block_cover(rast_block_job *j, unsigned cover, rast_block_target *t)
{
    const rast_prim *p = j->prim;
    const int mask = RAST_BLOCK_SIZE - 1;
    bool depth_test = (p->flags & RAST_PRIM_DEPTH_TEST) != 0;
    bool constant = p->s.shade.constant_mask == 0xfu;
    /* The colour's corner values wait for the block's first pixel that
     * passes. */
    bool ready = constant;
    j->x = INT_MIN;
    j->y = INT_MIN;
    uint64_t tested = 0, written = 0;
    for (; cover != 0; cover &= cover - 1) {
        int bit = __builtin_ctz(cover);
        int px = (int)p->s.x0 + bit % RAST_COVER_SIZE, py = (int)p->s.y0 + bit / RAST_COVER_SIZE;
        if ((px & ~mask) != j->x || (py & ~mask) != j->y) {
            j->x = px & ~mask;
            j->y = py & ~mask;
            rast_block_depth_corner(j);
            ready = constant;
        }
        int r = py - j->y, k = px - j->x;
        size_t idx = (size_t)py * (size_t)t->width + (size_t)px;
        float fr = (float)r, fk = (float)k;
        double before;
        uint32_t depth = rast_pixel_depth((j->z + j->dzdy * fr) + j->dzdx * fk, t->zmax, &before);
        tested++;
        if (depth_test) {
            if (!rast_depth_test(depth, t->depth[idx])) {
                continue;
            }
            t->depth[idx] = depth; /* with the test off GL writes no depth either */
        }
        if (!ready) {
            rast_block_colour_corner(j);
            ready = true;
        }
        rast_row_values v = rast_row_start(j, r);
        float f[4];
        uint8_t rgba[4];
        rast_pixel_colour(j, &v, fk, f, rgba);
        memcpy(t->rgba + 4 * idx, rgba, 4);
        written++;
    }
    t->tested += tested;
    t->written += written;
}
