/*
 * Line clipping (Liang-Barsky) and shielding against a rectangular window
 * (notes §1.4; see rast/clip2d.h).
 *
 * Liang-Barsky writes the segment as P(t) = P0 + t (P1 - P0), 0 <= t <= 1, and
 * each window edge as an inequality p_k t <= q_k. An edge the segment runs
 * into (p_k < 0) raises the entry parameter t0, an edge it runs out of
 * (p_k > 0) lowers the exit parameter t1; the part inside is t0 <= t <= t1.
 */
#include "rast/clip2d.h"

#include <math.h>

rast_segment2 rast_segment2_make(rast_vec2 p0, rast_vec2 p1)
{
    rast_segment2 s = {p0, p1};
    return s;
}

static bool vec2_is_finite(rast_vec2 v)
{
    return isfinite(v.x) && isfinite(v.y);
}

/* Common argument checks: a degenerate window, a non-finite segment. */
static rast_status check_args(rast_rect2 window, rast_segment2 seg)
{
    if (!rast_rect2_is_valid(window)) {
        return RAST_EDEGENERATE;
    }
    rast_vec2 d = rast_vec2_make(seg.p1.x - seg.p0.x, seg.p1.y - seg.p0.y);
    if (!vec2_is_finite(seg.p0) || !vec2_is_finite(seg.p1) || !vec2_is_finite(d)) {
        return RAST_EINVAL;
    }
    return RAST_OK;
}

/* One edge's inequality p t <= q narrows [t0, t1]; false when nothing is left. */
static bool narrow(double p, double q, double *t0, double *t1)
{
    if (p == 0.0) {
        return q >= 0.0; /* parallel to the edge: inside it (or on it) or not */
    }
    double r = q / p;
    if (p < 0.0) {
        *t0 = fmax(*t0, r);
    } else {
        *t1 = fmin(*t1, r);
    }
    return *t0 <= *t1;
}

rast_status rast_clip2d_line_params(rast_rect2 window, rast_segment2 seg, bool *visible, double *t0,
                                    double *t1)
{
    rast_status st = check_args(window, seg);
    if (st != RAST_OK) {
        return st;
    }
    double dx = seg.p1.x - seg.p0.x;
    double dy = seg.p1.y - seg.p0.y;
    double a = 0.0;
    double b = 1.0;
    bool in =
        narrow(-dx, seg.p0.x - window.xmin, &a, &b) && narrow(dx, window.xmax - seg.p0.x, &a, &b) &&
        narrow(-dy, seg.p0.y - window.ymin, &a, &b) && narrow(dy, window.ymax - seg.p0.y, &a, &b);
    *visible = in;
    if (in) {
        *t0 = a;
        *t1 = b;
    }
    return RAST_OK;
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* P(t), exact at the ends; a point inside is clamped into the window so that
 * rounding cannot put it a hair outside. */
static rast_vec2 point_at(rast_rect2 w, rast_segment2 s, double t)
{
    if (t == 0.0) {
        return s.p0;
    }
    if (t == 1.0) {
        return s.p1;
    }
    double x = s.p0.x + t * (s.p1.x - s.p0.x);
    double y = s.p0.y + t * (s.p1.y - s.p0.y);
    return rast_vec2_make(clamp(x, w.xmin, w.xmax), clamp(y, w.ymin, w.ymax));
}

rast_status rast_clip2d_line(rast_rect2 window, rast_segment2 seg, bool *visible,
                             rast_segment2 *out)
{
    double t0, t1;
    rast_status st = rast_clip2d_line_params(window, seg, visible, &t0, &t1);
    if (st == RAST_OK && *visible) {
        *out = rast_segment2_make(point_at(window, seg, t0), point_at(window, seg, t1));
    }
    return st;
}

rast_status rast_shield2d_line(rast_rect2 window, rast_segment2 seg, rast_segment2 out[2],
                               size_t *count)
{
    bool visible;
    double t0, t1;
    rast_status st = rast_clip2d_line_params(window, seg, &visible, &t0, &t1);
    if (st != RAST_OK) {
        return st;
    }
    if (!visible) {
        out[0] = seg;
        *count = 1;
        return RAST_OK;
    }
    /* The complement of [t0, t1] in [0, 1]: what lies before the entry and
     * after the exit. Each piece shares its end with the clipped segment. */
    size_t n = 0;
    if (t0 > 0.0) {
        out[n++] = rast_segment2_make(seg.p0, point_at(window, seg, t0));
    }
    if (t1 < 1.0) {
        out[n++] = rast_segment2_make(point_at(window, seg, t1), seg.p1);
    }
    *count = n;
    return RAST_OK;
}
