/*
 * Rectangles, the 2D building-block matrices and the window-to-viewport
 * transformation of notes §1.2, stage by stage and in closed form
 * (see rast/viewing2d.h).
 */
#include "rast/viewing2d.h"

#include "rast/transform.h"

#include <math.h>

rast_rect2 rast_rect2_make(double xmin, double ymin, double xmax, double ymax)
{
    rast_rect2 r = {xmin, ymin, xmax, ymax};
    return r;
}

rast_rect2 rast_rect2_unit(void)
{
    return rast_rect2_make(0, 0, 1, 1);
}

bool rast_rect2_is_valid(rast_rect2 r)
{
    bool finite = isfinite(r.xmin) && isfinite(r.ymin) && isfinite(r.xmax) && isfinite(r.ymax);
    /* The widths are tested too: xmax - xmin overflows for huge finite corners. */
    return finite && r.xmin < r.xmax && r.ymin < r.ymax && isfinite(r.xmax - r.xmin) &&
           isfinite(r.ymax - r.ymin);
}

bool rast_rect2_contains(rast_rect2 r, rast_vec2 p)
{
    return p.x >= r.xmin && p.x <= r.xmax && p.y >= r.ymin && p.y <= r.ymax;
}

rast_mat3 rast_mat3_translate2(double tx, double ty)
{
    return rast_mat3_make(1, 0, 0, 0, 1, 0, tx, ty, 1);
}

rast_mat3 rast_mat3_scale2(double sx, double sy)
{
    return rast_mat3_make(sx, 0, 0, 0, sy, 0, 0, 0, 1);
}

/* The turn in the plane is R_z's x-y block (cos, sin; -sin, cos) with the
 * homogeneous 1 (notes §2.4.1), so it inherits R_z's exact quarter turns. */
static rast_mat3 plane_block(rast_mat4 rz)
{
    return rast_mat3_make(rz.m[0][0], rz.m[0][1], 0, rz.m[1][0], rz.m[1][1], 0, 0, 0, 1);
}

rast_mat3 rast_mat3_rotate2(double angle_deg)
{
    return plane_block(rast_mat4_rotate_z(angle_deg));
}

rast_mat3 rast_mat3_rotate2_rad(double angle_rad)
{
    return plane_block(rast_mat4_rotate_z_rad(angle_rad));
}

rast_status rast_mat3_rotate2_onto_x(rast_vec2 d, rast_mat3 *out)
{
    double len = hypot(d.x, d.y);
    if (!isfinite(len) || len == 0.0) {
        return RAST_EDEGENERATE;
    }
    /* d makes the angle θ with the x axis: cos θ = d.x/|d|, sin θ = d.y/|d|.
     * Rotating by -θ in row form is [cos θ, -sin θ; sin θ, cos θ]. */
    double c = d.x / len;
    double s = d.y / len;
    *out = rast_mat3_make(c, -s, 0, s, c, 0, 0, 0, 1);
    return RAST_OK;
}

rast_status rast_mat3_window_tw(rast_rect2 window, rast_mat3 *out)
{
    if (!rast_rect2_is_valid(window)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_mat3_translate2(-window.xmin, -window.ymin);
    return RAST_OK;
}

rast_status rast_rect2_scale_factors(rast_rect2 window, rast_rect2 viewport, double *sx, double *sy)
{
    if (!rast_rect2_is_valid(window) || !rast_rect2_is_valid(viewport)) {
        return RAST_EDEGENERATE;
    }
    double x = (viewport.xmax - viewport.xmin) / (window.xmax - window.xmin);
    double y = (viewport.ymax - viewport.ymin) / (window.ymax - window.ymin);
    if (!isfinite(x) || !isfinite(y) || x == 0.0 || y == 0.0) {
        return RAST_EINVAL; /* sizes so unequal that the ratio over- or underflows */
    }
    *sx = x;
    *sy = y;
    return RAST_OK;
}

rast_status rast_mat3_window_scale(rast_rect2 window, rast_rect2 viewport, rast_mat3 *out)
{
    double sx, sy;
    rast_status st = rast_rect2_scale_factors(window, viewport, &sx, &sy);
    if (st == RAST_OK) {
        *out = rast_mat3_scale2(sx, sy);
    }
    return st;
}

rast_status rast_mat3_viewport_tv(rast_rect2 viewport, rast_mat3 *out)
{
    if (!rast_rect2_is_valid(viewport)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_mat3_translate2(viewport.xmin, viewport.ymin);
    return RAST_OK;
}

rast_status rast_mat3_window_to_viewport(rast_rect2 window, rast_rect2 viewport, rast_mat3 *out)
{
    rast_mat3 tw, s, tv;
    rast_status st = rast_mat3_window_tw(window, &tw);
    if (st == RAST_OK) {
        st = rast_mat3_window_scale(window, viewport, &s);
    }
    if (st == RAST_OK) {
        st = rast_mat3_viewport_tv(viewport, &tv);
    }
    if (st != RAST_OK) {
        return st;
    }
    rast_mat3 m = rast_mat3_mul(rast_mat3_mul(tw, s), tv);
    if (!rast_mat3_is_finite(m)) {
        return RAST_EINVAL; /* finite corners whose products overflow */
    }
    *out = m;
    return RAST_OK;
}

/* det [a b; c d] */
static double det2(double a, double b, double c, double d)
{
    return a * d - b * c;
}

rast_status rast_mat3_window_to_viewport_closed(rast_rect2 window, rast_rect2 viewport,
                                                rast_mat3 *out)
{
    double sx, sy;
    rast_status st = rast_rect2_scale_factors(window, viewport, &sx, &sy);
    if (st != RAST_OK) {
        return st;
    }
    double x =
        det2(window.xmax, window.xmin, viewport.xmax, viewport.xmin) / (window.xmax - window.xmin);
    double y =
        det2(window.ymax, window.ymin, viewport.ymax, viewport.ymin) / (window.ymax - window.ymin);
    rast_mat3 m = rast_mat3_make(sx, 0, 0, 0, sy, 0, x, y, 1);
    if (!rast_mat3_is_finite(m)) {
        return RAST_EINVAL;
    }
    *out = m;
    return RAST_OK;
}
