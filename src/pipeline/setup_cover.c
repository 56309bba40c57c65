/*
 * Which pixels of a small primitive are inside, found at setup.
 *
 * Most triangles of a dense mesh have a box of a few pixels. For them the
 * exact edge test of the rasteriser (E = c + a px + b py > 0, stages.h) is
 * made here, for the whole box at once, four pixels of a row in the four
 * lanes of a vector: a triangle that holds no pixel centre is then never
 * fitted with planes, binned or drawn, and the others reach the
 * rasteriser with their pixels known (rast_block_cover).
 *
 * 32-bit lanes are exact here. Every vertex lies within one pixel of the
 * box, so a box of at most 4 x 4 centres spans at most 5 pixels each way:
 * |a| and |b| (snapped deltas, 1/256 pixel) stay below 5 x 256, and an
 * edge, zero at its own vertices, stays within 9 (|a| + |b|) of zero over
 * the 4 x 4 pixels from the box's corner.
 */
#include "pipeline/stages.h"

typedef int32_t lanes4 __attribute__((vector_size(16)));

void rast_setup_cover(rast_setup_prim *p)
{
    int64_t w = p->x1 - p->x0, h = p->y1 - p->y0;
    p->covered = false;
    if (w > RAST_COVER_SIZE || h > RAST_COVER_SIZE) {
        return;
    }
    lanes4 in[RAST_COVER_SIZE] = {
        {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}};
    for (int i = 0; i < p->edge_count; i++) {
        const rast_edge *e = &p->edge[i];
        int32_t e0 = (int32_t)(e->c + e->a * p->x0 + e->b * p->y0);
        int32_t a = (int32_t)e->a, b = (int32_t)e->b;
        lanes4 v = {e0, e0 + a, e0 + 2 * a, e0 + 3 * a};
        for (int dy = 0; dy < h; dy++) {
            in[dy] &= v > 0;
            v += b;
        }
    }
    const lanes4 bit = {1, 2, 4, 8};
    unsigned cover = 0;
    for (int dy = 0; dy < h; dy++) {
        lanes4 m = in[dy] & bit;
        cover |= (unsigned)(m[0] | m[1] | m[2] | m[3]) << (RAST_COVER_SIZE * dy);
    }
    /* Lanes right of the box are not its pixels. */
    unsigned columns = (1u << w) - 1u;
    p->cover = (uint16_t)(cover & (columns * 0x1111u));
    p->covered = true;
}
