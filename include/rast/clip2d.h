/*
 * rast/clip2d.h - clipping and shielding against a rectangular window
 * (notes §1.4).
 *
 * Clipping keeps the part of the picture inside the window; shielding is its
 * complement and keeps the part outside. The window is a rast_rect2 (see
 * rast/viewing2d.h) and its boundary counts as inside: a segment that only
 * touches an edge or a corner is visible, as a segment or a single point.
 * Points are plain (x, y) pairs here; no matrix is involved. As docs/api.md
 * asks of functions named after an operation, the window that defines the
 * clip comes first, then what is clipped, then the outputs.
 *
 * Lines use Liang-Barsky rather than Cohen-Sutherland: it finds the entry and
 * exit parameters t0 <= t1 of P(t) = P0 + t (P1 - P0) in one pass with no
 * repeated intersection, so the clipped segment lies on the original line by
 * construction, and the shielded pieces are simply [0, t0] and [t1, 1].
 * Clipped points are clamped into the window, so rounding never leaves one
 * a hair outside. Polygons use Sutherland-Hodgman.
 *
 * Errors: a window with zero, negative or non-finite width or height gives
 * RAST_EDEGENERATE; a non-finite point (or coordinates so large that their
 * differences overflow) gives RAST_EINVAL. Outputs are left untouched on
 * failure.
 *
 *     rast_segment2 out;
 *     bool visible;
 *     rast_clip2d_line(rast_rect2_unit(),
 *                      rast_segment2_make(rast_vec2_make(-1, 0.5), rast_vec2_make(0.5, 0.5)),
 *                      &visible, &out);
 *     // visible, out = (0, 0.5) - (0.5, 0.5)
 */
#ifndef RAST_CLIP2D_H
#define RAST_CLIP2D_H

#include "rast/status.h"
#include "rast/vec.h"
#include "rast/viewing2d.h"

#include <stdbool.h>
#include <stddef.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* The segment from p0 to p1 (p0 = p1 is allowed: a single point). */
typedef struct rast_segment2 {
    rast_vec2 p0, p1;
} rast_segment2;

rast_segment2 rast_segment2_make(rast_vec2 p0, rast_vec2 p1);

/* Liang-Barsky: *visible tells whether any of the segment is inside; if so
 * [*t0, *t1] (0 <= t0 <= t1 <= 1) is the inside part of P(t). */
rast_status rast_clip2d_line_params(rast_rect2 window, rast_segment2 seg, bool *visible, double *t0,
                                    double *t1);
/* The same, as the clipped segment (*out is set only when *visible). Its
 * direction is the original one. */
rast_status rast_clip2d_line(rast_rect2 window, rast_segment2 seg, bool *visible,
                             rast_segment2 *out);

/* Shielding: the parts of the segment outside the window, 0, 1 or 2 pieces
 * in out[0 .. *count - 1], in order from p0. A piece includes its end on the
 * boundary, so clipped and shielded parts share their ends and their lengths
 * add up to the segment's. */
rast_status rast_shield2d_line(rast_rect2 window, rast_segment2 seg, rast_segment2 out[2],
                               size_t *count);

/* The output capacity that always suffices for an n-vertex polygon: see
 * rast_clip2d_polygon. */
#define RAST_CLIP2D_POLYGON_MAX(n) (4 * (size_t)(n))

/* Sutherland-Hodgman: clip the polygon in[0 .. n-1] (any shape, the closing
 * edge implied, either sense) and write the clipped polygon to
 * out[0 .. *out_n - 1], in the same sense; its first vertex need not be the
 * image of in[0]. out must not overlap in. Every output vertex lies in the
 * window (boundary included).
 *
 * Capacity: the result can have more vertices than 2n (a triangle can clip
 * to a heptagon), but never more than RAST_CLIP2D_POLYGON_MAX(n) = 4n. When
 * capacity is too small the first `capacity` vertices are written, *out_n is
 * the number needed, and the result is RAST_ELIMIT.
 *
 * For a simple polygon the result's signed area is the area of the part
 * inside the window. An empty result (*out_n = 0) means no part of the
 * polygon is in the window, but the converse does not hold: a concave polygon
 * that leaves the window and comes back can give edges that run along the
 * window's boundary and back (zero-area slivers), and one that wraps round
 * the window without covering it can give a zero-area result. That is what
 * the algorithm produces; a filling rasteriser draws nothing for them. */
rast_status rast_clip2d_polygon(rast_rect2 window, const rast_vec2 *in, size_t n, rast_vec2 *out,
                                size_t capacity, size_t *out_n);

#pragma GCC visibility pop

#endif
