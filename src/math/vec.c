/* 3D and homogeneous vectors and angles (see rast/vec.h); 2D vectors are in
 * vec2.c, planes in plane.c. */
#include "rast/vec.h"

#include "math/angle_internal.h"

#include <math.h>

double rast_deg_to_rad(double angle_deg)
{
    return angle_deg * (RAST_PI / 180.0);
}

double rast_rad_to_deg(double angle_rad)
{
    return angle_rad * (180.0 / RAST_PI);
}

rast_vec3 rast_vec3_make(double x, double y, double z)
{
    rast_vec3 v = {x, y, z};
    return v;
}

rast_vec4 rast_vec4_make(double x, double y, double z, double w)
{
    rast_vec4 v = {x, y, z, w};
    return v;
}

rast_vec4 rast_vec4_point(rast_vec3 p)
{
    return rast_vec4_make(p.x, p.y, p.z, 1.0);
}

rast_vec3 rast_vec3_add(rast_vec3 a, rast_vec3 b)
{
    return rast_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

rast_vec3 rast_vec3_sub(rast_vec3 a, rast_vec3 b)
{
    return rast_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

rast_vec3 rast_vec3_scale(rast_vec3 v, double s)
{
    return rast_vec3_make(v.x * s, v.y * s, v.z * s);
}

rast_vec3 rast_vec3_neg(rast_vec3 v)
{
    return rast_vec3_make(-v.x, -v.y, -v.z);
}

double rast_vec3_dot(rast_vec3 a, rast_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

rast_vec3 rast_vec3_cross(rast_vec3 a, rast_vec3 b)
{
    return rast_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

double rast_vec3_length(rast_vec3 v)
{
    return sqrt(rast_vec3_dot(v, v));
}

bool rast_vec3_is_finite(rast_vec3 v)
{
    return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

rast_status rast_vec3_normalize(rast_vec3 v, rast_vec3 *out)
{
    double len = rast_vec3_length(v);
    if (!rast_vec3_is_finite(v) || !(len > 0.0) || !isfinite(len)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_vec3_scale(v, 1.0 / len);
    return RAST_OK;
}

rast_status rast_vec3_angle_rad(rast_vec3 a, rast_vec3 b, double *angle_rad)
{
    rast_vec3 ua, ub;
    if (rast_vec3_normalize(a, &ua) || rast_vec3_normalize(b, &ub)) {
        return RAST_EDEGENERATE;
    }
    /* atan2 of |a x b| and a . b stays accurate near 0 and 180 degrees,
     * where acos of the dot product loses half its digits. */
    double s = rast_vec3_length(rast_vec3_cross(ua, ub));
    double c = rast_vec3_dot(ua, ub);
    *angle_rad = atan2(s, c);
    return RAST_OK;
}

rast_status rast_vec3_angle(rast_vec3 a, rast_vec3 b, double *angle_deg)
{
    double t = 0.0;
    rast_status st = rast_vec3_angle_rad(a, b, &t);
    return rast_deg_result_(st, t, angle_deg);
}

rast_status rast_vec4_divide(rast_vec4 h, rast_vec3 *out)
{
    if (h.w == 0.0 || !isfinite(h.w)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_vec3_make(h.x / h.w, h.y / h.w, h.z / h.w);
    return RAST_OK;
}
