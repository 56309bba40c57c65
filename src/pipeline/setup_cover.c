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

/* Bit 4 dy + dx for the pixel in lane dx of row dy. */
#define ROW_BITS(dy)                                                                               \
    {                                                                                              \
        1 << (4 * (dy)), 2 << (4 * (dy)), 4 << (4 * (dy)), 8 << (4 * (dy))                         \
    }

void rast_setup_cover(rast_setup_prim *p)
{
    int64_t w = p->x1 - p->x0, h = p->y1 - p->y0;
    p->covered = false;
    if (w > RAST_COVER_SIZE || h > RAST_COVER_SIZE) {
        return;
    }
    /* All four rows, whatever the box's height, so that everything stays
     * in registers; the rows and columns outside the box are cut below. */
    lanes4 in0 = {-1, -1, -1, -1}, in1 = in0, in2 = in0, in3 = in0;
    for (int i = 0; i < p->edge_count; i++) {
        const rast_edge *e = &p->edge[i];
        int32_t e0 = (int32_t)(e->c + e->a * p->x0 + e->b * p->y0);
        int32_t a = (int32_t)e->a, b = (int32_t)e->b;
        lanes4 v = {e0, e0 + a, e0 + 2 * a, e0 + 3 * a};
        in0 &= v > 0;
        v += b;
        in1 &= v > 0;
        v += b;
        in2 &= v > 0;
        v += b;
        in3 &= v > 0;
    }
    const lanes4 bits0 = ROW_BITS(0), bits1 = ROW_BITS(1), bits2 = ROW_BITS(2), bits3 = ROW_BITS(3);
    lanes4 m = (in0 & bits0) | (in1 & bits1) | (in2 & bits2) | (in3 & bits3);
    m |= __builtin_shufflevector(m, m, 2, 3, 0, 1);
    m |= __builtin_shufflevector(m, m, 1, 0, 3, 2);
    unsigned columns = (1u << w) - 1u, rows = (1u << (RAST_COVER_SIZE * h)) - 1u;
    p->cover = (uint16_t)((unsigned)m[0] & columns * 0x1111u & rows);
    p->covered = true;
}
