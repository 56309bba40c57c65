/*
 * Parallel projections: Par_i, Par_j, Par_k (notes §3.1), T_orth onto any
 * plane (notes §3.1.1) and T_par along any direction (notes, tutorial 3.13).
 */
#include "rast/projection.h"

#include "math/transform_internal.h"

#include <float.h>
#include <math.h>

/* The identity with column `lost` zeroed: that coordinate becomes 0. */
static rast_mat4 par_axis(int lost)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[lost][lost] = 0.0;
    return m;
}

rast_mat4 rast_mat4_par_i(void)
{
    return par_axis(0);
}

rast_mat4 rast_mat4_par_j(void)
{
    return par_axis(1);
}

rast_mat4 rast_mat4_par_k(void)
{
    return par_axis(2);
}

rast_status rast_mat4_orth_plane(rast_plane plane, rast_mat4 *out)
{
    if (!rast_plane_is_finite_(plane)) {
        return RAST_EINVAL;
    }
    if (!rast_plane_has_normal_(plane)) {
        return RAST_EDEGENERATE;
    }
    double a = plane.a, b = plane.b, c = plane.c, d = plane.d;
    /* P' = P + t n with t = (d - n.P) / |n|², scaled through by |n|². */
    rast_mat4 m = {{
        {b * b + c * c, -a * b, -a * c, 0.0},
        {-a * b, a * a + c * c, -b * c, 0.0},
        {-a * c, -b * c, a * a + b * b, 0.0},
        {a * d, b * d, c * d, a * a + b * b + c * c},
    }};
    return rast_store_finite_(m, out);
}

rast_status rast_mat4_par_plane(rast_plane plane, rast_vec3 dir, rast_mat4 *out)
{
    if (!rast_plane_is_finite_(plane) || !rast_vec3_is_finite(dir)) {
        return RAST_EINVAL;
    }
    double a = plane.a, b = plane.b, c = plane.c, d = plane.d;
    double vx = dir.x, vy = dir.y, vz = dir.z;
    double nv = a * vx + b * vy + c * vz;
    /* n.v is zero when v runs along the plane (or either vector is zero); the
     * bound allows for the rounding of the three products. */
    double scale = fabs(a * vx) + fabs(b * vy) + fabs(c * vz);
    if (!rast_plane_has_normal_(plane) || !(fabs(nv) > 8.0 * DBL_EPSILON * scale)) {
        return RAST_EDEGENERATE;
    }
    /* P' = P + t v with t = (d - n.P) / (n.v), scaled through by n.v. */
    rast_mat4 m = {{
        {b * vy + c * vz, -a * vy, -a * vz, 0.0},
        {-b * vx, a * vx + c * vz, -b * vz, 0.0},
        {-c * vx, -c * vy, a * vx + b * vy, 0.0},
        {d * vx, d * vy, d * vz, nv},
    }};
    return rast_store_finite_(m, out);
}
