/*
 * Aspect ratio and the aspect-preserving subviewport (notes §1.3, tutorial 4;
 * see rast/viewing2d.h).
 */
#include "rast/viewing2d.h"

#include <math.h>

rast_status rast_rect2_aspect(rast_rect2 r, double *a)
{
    if (!rast_rect2_is_valid(r)) {
        return RAST_EDEGENERATE;
    }
    double ratio = (r.xmax - r.xmin) / (r.ymax - r.ymin);
    if (!isfinite(ratio) || ratio == 0.0) {
        return RAST_EINVAL;
    }
    *a = ratio;
    return RAST_OK;
}

static bool is_alignment(double f)
{
    return f >= 0.0 && f <= 1.0; /* false for NaN too */
}

/* Place an interval of length `len` inside [lo, hi]: `align` of the spare room
 * goes below it. The interval that fills the room is returned exactly. */
static void place(double lo, double hi, double len, double align, double *out_lo, double *out_hi)
{
    if (len >= hi - lo) {
        *out_lo = lo;
        *out_hi = hi;
        return;
    }
    *out_lo = lo + align * ((hi - lo) - len);
    *out_hi = *out_lo + len;
}

rast_status rast_rect2_subviewport(rast_rect2 window, rast_rect2 viewport, double align_x,
                                   double align_y, rast_rect2 *out)
{
    double sx, sy;
    rast_status st = rast_rect2_scale_factors(window, viewport, &sx, &sy);
    if (st != RAST_OK) {
        return st;
    }
    if (!is_alignment(align_x) || !is_alignment(align_y)) {
        return RAST_EINVAL;
    }
    /* One scale for both axes, the smaller of the two: the window then fits
     * the viewport along one axis and leaves room along the other. */
    double s = fmin(sx, sy);
    double w = (sx <= sy) ? viewport.xmax - viewport.xmin : s * (window.xmax - window.xmin);
    double h = (sy <= sx) ? viewport.ymax - viewport.ymin : s * (window.ymax - window.ymin);
    rast_rect2 r;
    place(viewport.xmin, viewport.xmax, w, align_x, &r.xmin, &r.xmax);
    place(viewport.ymin, viewport.ymax, h, align_y, &r.ymin, &r.ymax);
    if (!rast_rect2_is_valid(r)) {
        return RAST_EINVAL; /* the spare axis shrank to nothing in floating point */
    }
    *out = r;
    return RAST_OK;
}

rast_status rast_mat3_window_to_subviewport(rast_rect2 window, rast_rect2 viewport, double align_x,
                                            double align_y, rast_mat3 *out)
{
    rast_rect2 sub;
    rast_status st = rast_rect2_subviewport(window, viewport, align_x, align_y, &sub);
    if (st != RAST_OK) {
        return st;
    }
    /* T_w . S_{s,s} . T_v with the one scale s, so that S_x = S_y exactly. */
    double sx, sy;
    rast_rect2_scale_factors(window, viewport, &sx, &sy);
    double s = fmin(sx, sy);
    rast_mat3 tw, tv;
    rast_mat3_window_tw(window, &tw);
    rast_mat3_viewport_tv(sub, &tv);
    *out = rast_mat3_mul(rast_mat3_mul(tw, rast_mat3_scale2(s, s)), tv);
    return RAST_OK;
}
