/*
 * Perspective projections: Per_k, Per_j, Per_i (notes §3.2.1), Per_n from the
 * origin (notes §3.2.2), the general case from any centre with the D_C, D_P
 * test (notes §3.2.3), and the image of one point.
 */
#include "rast/projection.h"
#include "rast/transform.h"

#include "math/transform_internal.h"

#include <float.h>
#include <math.h>

/* D on the diagonal except at the lost coordinate, whose column carries the
 * 1 that makes w' = (that coordinate) + D. */
static rast_status per_axis(double d, int lost, rast_mat4 *out)
{
    if (!isfinite(d)) {
        return RAST_EINVAL;
    }
    if (d == 0.0) {
        return RAST_EDEGENERATE;
    }
    rast_mat4 m = {{{0}}};
    for (int i = 0; i < 4; i++) {
        m.m[i][i] = d;
    }
    m.m[lost][lost] = 0.0;
    m.m[lost][3] = 1.0;
    *out = m;
    return RAST_OK;
}

rast_status rast_mat4_per_k(double d, rast_mat4 *out)
{
    return per_axis(d, 2, out);
}

rast_status rast_mat4_per_j(double d, rast_mat4 *out)
{
    return per_axis(d, 1, out);
}

rast_status rast_mat4_per_i(double d, rast_mat4 *out)
{
    return per_axis(d, 0, out);
}

/* Per_n for the plane with its d replaced by d0 (no checks). */
static rast_mat4 per_n(rast_plane plane, double d0)
{
    rast_mat4 m = {{
        {d0, 0.0, 0.0, plane.a},
        {0.0, d0, 0.0, plane.b},
        {0.0, 0.0, d0, plane.c},
        {0.0, 0.0, 0.0, 0.0},
    }};
    return m;
}

rast_status rast_mat4_per_origin(rast_plane plane, rast_mat4 *out)
{
    if (!rast_plane_is_finite_(plane)) {
        return RAST_EINVAL;
    }
    if (!rast_plane_has_normal_(plane) || plane.d == 0.0) {
        return RAST_EDEGENERATE;
    }
    return rast_store_finite_(per_n(plane, plane.d), out);
}

rast_status rast_mat4_perspective(rast_vec3 centre, rast_plane plane, rast_mat4 *out)
{
    if (!rast_plane_is_finite_(plane) || !rast_vec3_is_finite(centre)) {
        return RAST_EINVAL;
    }
    if (!rast_plane_has_normal_(plane)) {
        return RAST_EDEGENERATE;
    }
    /* Moving C to the origin turns the plane into a X + b Y + c Z = d0. */
    double ax = plane.a * centre.x, by = plane.b * centre.y, cz = plane.c * centre.z;
    double d0 = plane.d - (ax + by + cz);
    double scale = fabs(plane.d) + fabs(ax) + fabs(by) + fabs(cz);
    if (!(fabs(d0) > 8.0 * DBL_EPSILON * scale)) {
        return RAST_EDEGENERATE; /* the centre lies on the view plane */
    }
    rast_mat4 chain[3] = {rast_mat4_translate(rast_vec3_neg(centre)), per_n(plane, d0),
                          rast_mat4_translate(centre)};
    return rast_store_finite_(rast_mat4_chain(chain, 3), out);
}

rast_projection_check rast_projection_possible(rast_vec3 centre, rast_plane plane, rast_vec3 point)
{
    rast_projection_check r;
    r.d_c = rast_plane_eval(plane, centre);
    r.d_p = rast_plane_eval(plane, point);
    /* The notes' rule (opposite signs, or the same sign with |D_C| > |D_P|)
     * is t* = D_C / (D_C - D_P) > 0; written this way it also accepts
     * D_P = 0 and rejects D_C = 0, D_C = D_P and NaN. */
    r.possible = (r.d_c > 0.0 && r.d_p < r.d_c) || (r.d_c < 0.0 && r.d_p > r.d_c);
    return r;
}

rast_status rast_project_point(rast_vec3 centre, rast_plane plane, rast_vec3 p, rast_vec3 *out)
{
    if (!rast_plane_is_finite_(plane) || !rast_vec3_is_finite(centre) || !rast_vec3_is_finite(p)) {
        return RAST_EINVAL;
    }
    if (!rast_projection_possible(centre, plane, p).possible) {
        return RAST_EDEGENERATE;
    }
    rast_mat4 m;
    rast_status st = rast_mat4_perspective(centre, plane, &m);
    if (st != RAST_OK) {
        return st;
    }
    return rast_mat4_apply_point(m, p, out);
}
