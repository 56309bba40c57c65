/* Reflection in a plane, notes §2.7 (derived in A.3), and the mirror plane
 * of two points (chapter 2 tutorial 9). See rast/transform.h. */
#include "rast/transform.h"

#include "math/transform_internal.h"

/* The notes' matrix for the plane a x + b y + c z = 0, unnormalised:
 * every entry carries the factor a² + b² + c², which sits in the corner. */
static rast_mat4 reflection_block(rast_vec3 n)
{
    double a = n.x, b = n.y, c = n.z;
    double aa = a * a, bb = b * b, cc = c * c;
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = -aa + bb + cc;
    m.m[0][1] = -2.0 * a * b;
    m.m[0][2] = -2.0 * a * c;
    m.m[1][0] = -2.0 * a * b;
    m.m[1][1] = aa - bb + cc;
    m.m[1][2] = -2.0 * b * c;
    m.m[2][0] = -2.0 * a * c;
    m.m[2][1] = -2.0 * b * c;
    m.m[2][2] = aa + bb - cc;
    m.m[3][3] = aa + bb + cc;
    return m;
}

static rast_status check_normal(rast_vec3 normal)
{
    rast_vec3 unit;
    return rast_vec3_normalize(normal, &unit) == RAST_OK ? RAST_OK : RAST_EDEGENERATE;
}

rast_status rast_mat4_reflect_origin(rast_vec3 normal, rast_mat4 *out)
{
    if (check_normal(normal) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    return rast_store_finite_(reflection_block(normal), out);
}

rast_status rast_mat4_reflect_plane(rast_vec3 normal, rast_vec3 point, rast_mat4 *out)
{
    if (check_normal(normal) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    if (!rast_vec3_is_finite(point)) {
        return RAST_EINVAL;
    }
    /* T_-p . R . T_p (§2.7, example 2). */
    rast_mat4 m =
        rast_mat4_mul(rast_mat4_translate(rast_vec3_neg(point)), reflection_block(normal));
    return rast_store_finite_(rast_then_translate_(m, point), out);
}

/* Divide every entry by the corner a² + b² + c², so that w' = 1. */
static rast_status to_unit_w(rast_status st, rast_mat4 *out)
{
    if (st == RAST_OK) {
        *out = rast_mat4_scale_by(*out, 1.0 / out->m[3][3]);
    }
    return st;
}

rast_status rast_mat4_reflect_origin_unit(rast_vec3 normal, rast_mat4 *out)
{
    return to_unit_w(rast_mat4_reflect_origin(normal, out), out);
}

rast_status rast_mat4_reflect_plane_unit(rast_vec3 normal, rast_vec3 point, rast_mat4 *out)
{
    return to_unit_w(rast_mat4_reflect_plane(normal, point, out), out);
}

rast_status rast_plane_mirror(rast_vec3 p, rast_vec3 q, rast_plane *out)
{
    if (!rast_vec3_is_finite(p) || !rast_vec3_is_finite(q)) {
        return RAST_EINVAL;
    }
    /* The plane bisects PQ at right angles: normal q - p, through the
     * midpoint (p + q) / 2. */
    rast_vec3 n = rast_vec3_sub(q, p);
    if (check_normal(n) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    *out = rast_plane_through(n, rast_vec3_scale(rast_vec3_add(p, q), 0.5));
    return RAST_OK;
}
