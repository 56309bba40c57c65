/*
 * A window that is a rectangle at an angle (notes ch. 1 example 3, tutorials
 * 7 and 8; see rast/viewing2d.h): translate one corner to the origin, rotate
 * one of its edges onto the x axis, scale the edge lengths to the viewport's
 * size, translate into the viewport.
 */
#include "rast/viewing2d.h"

#include "math/angle_internal.h"

#include <math.h>

/* The three corners that matter, as edge vectors from the lower-left one:
 * u along the x axis, v the other edge, w the diagonal to the opposite corner. */
typedef struct edges {
    rast_vec2 origin, u, v, w;
} edges;

static rast_vec2 sub2(rast_vec2 a, rast_vec2 b)
{
    return rast_vec2_make(a.x - b.x, a.y - b.y);
}

static bool indices_ok(const rast_rotated_window *win)
{
    int ll = win->lower_left;
    int ax = win->along_x;
    if (ll < 0 || ll > 3 || ax < 0 || ax > 3) {
        return false;
    }
    return ax == (ll + 1) % 4 || ax == (ll + 3) % 4;
}

static edges edges_of(const rast_rotated_window *win)
{
    int ll = win->lower_left;
    /* The neighbour that is not along_x goes up the y axis. */
    int other = (win->along_x == (ll + 1) % 4) ? (ll + 3) % 4 : (ll + 1) % 4;
    rast_vec2 o = win->corner[ll];
    edges e = {o, sub2(win->corner[win->along_x], o), sub2(win->corner[other], o),
               sub2(win->corner[(ll + 2) % 4], o)};
    return e;
}

rast_rotated_window rast_rotated_window_make(rast_vec2 a, rast_vec2 b, rast_vec2 c, rast_vec2 d,
                                             int lower_left, int along_x)
{
    rast_rotated_window w = {{a, b, c, d}, lower_left, along_x};
    return w;
}

rast_status rast_rotated_window_check(const rast_rotated_window *window)
{
    if (!indices_ok(window)) {
        return RAST_EINVAL;
    }
    edges e = edges_of(window);
    double lu = hypot(e.u.x, e.u.y);
    double lv = hypot(e.v.x, e.v.y);
    if (!isfinite(lu) || !isfinite(lv) || lu == 0.0 || lv == 0.0 ||
        !isfinite(e.origin.x + e.origin.y + e.w.x + e.w.y)) {
        return RAST_EDEGENERATE;
    }
    /* A rectangle: the two edges are perpendicular, and the opposite corner
     * closes the parallelogram (w = u + v). */
    double dot = e.u.x * e.v.x + e.u.y * e.v.y;
    double gap = hypot(e.w.x - e.u.x - e.v.x, e.w.y - e.u.y - e.v.y);
    if (fabs(dot) > RAST_RECTANGLE_TOL * lu * lv || gap > RAST_RECTANGLE_TOL * (lu + lv)) {
        return RAST_EDEGENERATE;
    }
    return RAST_OK;
}

rast_status rast_rotated_window_angle_rad(const rast_rotated_window *window, double *angle_rad)
{
    rast_status st = rast_rotated_window_check(window);
    if (st != RAST_OK) {
        return st;
    }
    return rast_vec2_arg_rad(edges_of(window).u, angle_rad);
}

rast_status rast_rotated_window_angle(const rast_rotated_window *window, double *angle_deg)
{
    double t = 0.0;
    rast_status st = rast_rotated_window_angle_rad(window, &t);
    return rast_deg_result_(st, t, angle_deg);
}

rast_status rast_rotated_window_stages_make(const rast_rotated_window *window, rast_rect2 viewport,
                                            rast_rotated_window_stages *out)
{
    rast_status st = rast_rotated_window_check(window);
    if (st != RAST_OK) {
        return st;
    }
    if (!rast_rect2_is_valid(viewport)) {
        return RAST_EDEGENERATE;
    }
    edges e = edges_of(window);
    double sx = (viewport.xmax - viewport.xmin) / hypot(e.u.x, e.u.y);
    double sy = (viewport.ymax - viewport.ymin) / hypot(e.v.x, e.v.y);
    if (!isfinite(sx) || !isfinite(sy) || sx == 0.0 || sy == 0.0) {
        return RAST_EINVAL;
    }
    /* After the rotation v lies on the +y axis when it is counter-clockwise
     * of u, on the -y axis otherwise; a negative S_y brings it back up. */
    double cross = e.u.x * e.v.y - e.u.y * e.v.x;
    rast_rotated_window_stages r;
    r.t_w = rast_mat3_translate2(-e.origin.x, -e.origin.y);
    rast_mat3_rotate2_onto_x(e.u, &r.r); /* cannot fail: u was checked non-zero */
    r.s = rast_mat3_scale2(sx, cross > 0 ? sy : -sy);
    r.t_v = rast_mat3_translate2(viewport.xmin, viewport.ymin);
    *out = r;
    return RAST_OK;
}

rast_status rast_mat3_rotated_window_to_viewport(const rast_rotated_window *window,
                                                 rast_rect2 viewport, rast_mat3 *out)
{
    rast_rotated_window_stages s;
    rast_status st = rast_rotated_window_stages_make(window, viewport, &s);
    if (st == RAST_OK) {
        *out = rast_mat3_mul(rast_mat3_mul(rast_mat3_mul(s.t_w, s.r), s.s), s.t_v);
    }
    return st;
}
