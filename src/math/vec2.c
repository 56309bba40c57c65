/* 2D vectors and plane points (see rast/vec.h). */
#include "rast/vec.h"

#include "math/angle_internal.h"

#include <math.h>

rast_vec2 rast_vec2_make(double x, double y)
{
    rast_vec2 v = {x, y};
    return v;
}

rast_vec2 rast_vec2_add(rast_vec2 a, rast_vec2 b)
{
    return rast_vec2_make(a.x + b.x, a.y + b.y);
}

rast_vec2 rast_vec2_sub(rast_vec2 a, rast_vec2 b)
{
    return rast_vec2_make(a.x - b.x, a.y - b.y);
}

rast_vec2 rast_vec2_scale(rast_vec2 v, double s)
{
    return rast_vec2_make(v.x * s, v.y * s);
}

rast_vec2 rast_vec2_neg(rast_vec2 v)
{
    return rast_vec2_make(-v.x, -v.y);
}

double rast_vec2_dot(rast_vec2 a, rast_vec2 b)
{
    return a.x * b.x + a.y * b.y;
}

double rast_vec2_cross(rast_vec2 a, rast_vec2 b)
{
    return a.x * b.y - a.y * b.x;
}

double rast_vec2_length(rast_vec2 v)
{
    return hypot(v.x, v.y);
}

bool rast_vec2_is_finite(rast_vec2 v)
{
    return isfinite(v.x) && isfinite(v.y);
}

rast_status rast_vec2_normalize(rast_vec2 v, rast_vec2 *out)
{
    double len = rast_vec2_length(v);
    if (!rast_vec2_is_finite(v) || !(len > 0.0) || !isfinite(len)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_vec2_make(v.x / len, v.y / len);
    return RAST_OK;
}

rast_status rast_vec2_arg_rad(rast_vec2 v, double *angle_rad)
{
    if (!rast_vec2_is_finite(v) || (v.x == 0.0 && v.y == 0.0)) {
        return RAST_EDEGENERATE;
    }
    double t = atan2(v.y, v.x);
    /* atan2 gives -π for the negative x axis approached from y = -0; the
     * range is half-open, (-π, π], as the principal argument's. */
    if (t <= -RAST_PI) {
        t = RAST_PI;
    }
    *angle_rad = t;
    return RAST_OK;
}

rast_status rast_vec2_arg(rast_vec2 v, double *angle_deg)
{
    double t = 0.0;
    rast_status st = rast_vec2_arg_rad(v, &t);
    return rast_deg_result_(st, t, angle_deg);
}

rast_status rast_vec2_angle_rad(rast_vec2 a, rast_vec2 b, double *angle_rad)
{
    rast_vec2 ua, ub;
    if (rast_vec2_normalize(a, &ua) || rast_vec2_normalize(b, &ub)) {
        return RAST_EDEGENERATE;
    }
    /* atan2 of |a x b| and a . b, accurate near 0° and 180° alike. */
    *angle_rad = atan2(fabs(rast_vec2_cross(ua, ub)), rast_vec2_dot(ua, ub));
    return RAST_OK;
}

rast_status rast_vec2_angle(rast_vec2 a, rast_vec2 b, double *angle_deg)
{
    double t = 0.0;
    rast_status st = rast_vec2_angle_rad(a, b, &t);
    return rast_deg_result_(st, t, angle_deg);
}

rast_status rast_vec2_rotate_rad(rast_vec2 p, double angle_rad, rast_vec2 *out)
{
    if (!rast_vec2_is_finite(p) || !isfinite(angle_rad)) {
        return RAST_EDEGENERATE;
    }
    /* (x + yi)(cos θ + i sin θ) = (x cos θ - y sin θ) + (x sin θ + y cos θ)i:
     * the argument grows by θ and the modulus stays, a turn about 0. */
    double c = cos(angle_rad), s = sin(angle_rad);
    *out = rast_vec2_make(p.x * c - p.y * s, p.x * s + p.y * c);
    return RAST_OK;
}

rast_status rast_vec2_rotate(rast_vec2 p, double angle_deg, rast_vec2 *out)
{
    return rast_vec2_rotate_rad(p, rast_deg_to_rad(angle_deg), out);
}

rast_status rast_vec2_rotate_about_rad(rast_vec2 p, rast_vec2 centre, double angle_rad,
                                       rast_vec2 *out)
{
    if (!rast_vec2_is_finite(centre)) {
        return RAST_EDEGENERATE;
    }
    /* Move the centre to the origin, turn, move back. */
    rast_vec2 turned;
    rast_status st = rast_vec2_rotate_rad(rast_vec2_sub(p, centre), angle_rad, &turned);
    if (st == RAST_OK) {
        *out = rast_vec2_add(turned, centre);
    }
    return st;
}

rast_status rast_vec2_rotate_about(rast_vec2 p, rast_vec2 centre, double angle_deg, rast_vec2 *out)
{
    return rast_vec2_rotate_about_rad(p, centre, rast_deg_to_rad(angle_deg), out);
}
