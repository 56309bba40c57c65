/* Planes a x + b y + c z = d: evaluation, normalisation, distance and the
 * crossing with a line or a segment (see rast/vec.h). */
#include "rast/vec.h"

#include <math.h>

rast_plane rast_plane_make(double a, double b, double c, double d)
{
    rast_plane p = {a, b, c, d};
    return p;
}

rast_plane rast_plane_through(rast_vec3 normal, rast_vec3 point)
{
    return rast_plane_make(normal.x, normal.y, normal.z, rast_vec3_dot(normal, point));
}

rast_vec3 rast_plane_normal(rast_plane plane)
{
    return rast_vec3_make(plane.a, plane.b, plane.c);
}

double rast_plane_eval(rast_plane plane, rast_vec3 p)
{
    return plane.a * p.x + plane.b * p.y + plane.c * p.z - plane.d;
}

/* |(a, b, c)|, or 0 when the normal is zero, not finite or its length
 * overflows: every caller refuses those alike. hypot keeps a normal of
 * 1e200 from overflowing on the way. */
static double normal_length(rast_plane plane)
{
    double len = hypot(hypot(plane.a, plane.b), plane.c);
    return (isfinite(len) && len > 0.0) ? len : 0.0;
}

rast_status rast_plane_normalize(rast_plane plane, rast_plane *out)
{
    double len = normal_length(plane);
    if (len == 0.0) {
        return RAST_EDEGENERATE;
    }
    if (!isfinite(plane.d)) {
        return RAST_EINVAL;
    }
    *out = rast_plane_make(plane.a / len, plane.b / len, plane.c / len, plane.d / len);
    return RAST_OK;
}

rast_status rast_plane_distance(rast_plane plane, rast_vec3 p, double *out)
{
    double len = normal_length(plane);
    if (len == 0.0) {
        return RAST_EDEGENERATE;
    }
    double d = rast_plane_eval(plane, p) / len;
    if (!isfinite(d)) {
        return RAST_EINVAL;
    }
    *out = d;
    return RAST_OK;
}

/* The checks both crossings share, and D0, D1: the ends' "distances"
 * (rast_plane_eval), from which t = D0 / (D0 - D1). */
static rast_status crossing(rast_plane plane, rast_vec3 p0, rast_vec3 p1, double *d0, double *d1)
{
    if (normal_length(plane) == 0.0) {
        return RAST_EDEGENERATE;
    }
    if (!isfinite(plane.d) || !rast_vec3_is_finite(p0) || !rast_vec3_is_finite(p1)) {
        return RAST_EINVAL;
    }
    *d0 = rast_plane_eval(plane, p0);
    *d1 = rast_plane_eval(plane, p1);
    if (!isfinite(*d0) || !isfinite(*d1)) {
        return RAST_EINVAL;
    }
    return RAST_OK;
}

/* X(t), written as a blend of the two points at the ends of the segment so
 * that t = 0 and t = 1 give p0 and p1 exactly. */
static rast_vec3 point_at(rast_vec3 p0, rast_vec3 p1, double t)
{
    return rast_vec3_add(rast_vec3_scale(p0, 1.0 - t), rast_vec3_scale(p1, t));
}

static rast_status store(rast_vec3 p0, rast_vec3 p1, double t, double *t_out, rast_vec3 *point)
{
    rast_vec3 x = point_at(p0, p1, t);
    if (!isfinite(t) || !rast_vec3_is_finite(x)) {
        return RAST_EINVAL; /* the crossing is too far away to represent */
    }
    if (t_out) {
        *t_out = t;
    }
    if (point) {
        *point = x;
    }
    return RAST_OK;
}

rast_status rast_plane_intersect_line(rast_plane plane, rast_vec3 p0, rast_vec3 p1, double *t,
                                      rast_vec3 *point)
{
    double d0 = 0.0, d1 = 0.0;
    rast_status st = crossing(plane, p0, p1, &d0, &d1);
    if (st != RAST_OK) {
        return st;
    }
    if (d0 == d1) {
        return RAST_EDEGENERATE;
    }
    return store(p0, p1, d0 / (d0 - d1), t, point);
}

rast_status rast_plane_intersect_segment(rast_plane plane, rast_vec3 p0, rast_vec3 p1, bool *hit,
                                         double *t, rast_vec3 *point)
{
    double d0 = 0.0, d1 = 0.0;
    rast_status st = crossing(plane, p0, p1, &d0, &d1);
    if (st != RAST_OK) {
        return st;
    }
    if (d0 == 0.0 && d1 == 0.0) {
        return RAST_EDEGENERATE; /* the whole segment lies in the plane */
    }
    /* The ends on opposite sides, or one on the plane: 0 <= t <= 1. Testing
     * the signs instead of t itself keeps an end on the plane a hit. */
    if ((d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0)) {
        *hit = false;
        return RAST_OK;
    }
    st = store(p0, p1, d0 / (d0 - d1), t, point);
    if (st == RAST_OK) {
        *hit = true;
    }
    return st;
}
