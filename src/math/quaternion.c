/* Quaternion arithmetic (notes §5.1-§5.4): see rast/quaternion.h. */
#include "rast/quaternion.h"

#include <math.h>

rast_quat rast_quat_make(double w, double x, double y, double z)
{
    rast_quat q = {w, x, y, z};
    return q;
}

rast_quat rast_quat_real(double s)
{
    return rast_quat_make(s, 0.0, 0.0, 0.0);
}

rast_quat rast_quat_pure(rast_vec3 v)
{
    return rast_quat_make(0.0, v.x, v.y, v.z);
}

bool rast_quat_is_finite(rast_quat a)
{
    return isfinite(a.w) && isfinite(a.x) && isfinite(a.y) && isfinite(a.z);
}

rast_quat rast_quat_add(rast_quat a, rast_quat b)
{
    return rast_quat_make(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
}

rast_quat rast_quat_sub(rast_quat a, rast_quat b)
{
    return rast_quat_make(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
}

rast_quat rast_quat_scale(rast_quat a, double s)
{
    return rast_quat_make(a.w * s, a.x * s, a.y * s, a.z * s);
}

rast_quat rast_quat_neg(rast_quat a)
{
    return rast_quat_make(-a.w, -a.x, -a.y, -a.z);
}

rast_quat rast_quat_mul(rast_quat a, rast_quat b)
{
    /* Expanding (a0 + a')(b0 + b') with i² = j² = k² = ijk = -1 gives
     * a0 b0 - a'.b' for the scalar and a0 b' + b0 a' + a' x b' for the
     * vector: the cross product carries the non-commuting part. */
    return rast_quat_make(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                          a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,
                          a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x);
}

double rast_quat_scalar(rast_quat a)
{
    return a.w;
}

rast_vec3 rast_quat_vector(rast_quat a)
{
    return rast_vec3_make(a.x, a.y, a.z);
}

rast_quat rast_quat_conj(rast_quat a)
{
    return rast_quat_make(a.w, -a.x, -a.y, -a.z);
}

double rast_quat_norm2(rast_quat a)
{
    return a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z;
}

double rast_quat_norm(rast_quat a)
{
    return sqrt(rast_quat_norm2(a));
}

bool rast_quat_is_unit(rast_quat a, double tol)
{
    return fabs(rast_quat_norm(a) - 1.0) <= tol;
}

rast_status rast_quat_normalize(rast_quat a, rast_quat *out)
{
    double n = rast_quat_norm(a);
    if (!rast_quat_is_finite(a) || !isfinite(n) || n == 0.0) {
        return RAST_EDEGENERATE;
    }
    *out = rast_quat_scale(a, 1.0 / n);
    return RAST_OK;
}

rast_status rast_quat_inverse(rast_quat a, rast_quat *out)
{
    double n2 = rast_quat_norm2(a);
    if (!rast_quat_is_finite(a) || !isfinite(n2) || n2 == 0.0) {
        return RAST_EDEGENERATE;
    }
    /* a ā = |a|², so ā / |a|² undoes a from either side (notes §5.3). */
    *out = rast_quat_scale(rast_quat_conj(a), 1.0 / n2);
    return RAST_OK;
}

rast_mat4 rast_quat_product_matrix(rast_quat b)
{
    /* Column c of M(b) holds the coefficients of a0, a1, a2, a3 in
     * component c of ab (the expansion in rast_quat_mul). */
    rast_mat4 m = {{
        {b.w, b.x, b.y, b.z},
        {-b.x, b.w, -b.z, b.y},
        {-b.y, b.z, b.w, -b.x},
        {-b.z, -b.y, b.x, b.w},
    }};
    return m;
}

rast_quat_row rast_quat_row_make(double a0, double a1, double a2, double a3)
{
    rast_quat_row row = {{a0, a1, a2, a3}};
    return row;
}

rast_quat_row rast_quat_to_row(rast_quat q)
{
    return rast_quat_row_make(q.w, q.x, q.y, q.z);
}

rast_quat rast_quat_from_row(rast_quat_row row)
{
    return rast_quat_make(row.a[0], row.a[1], row.a[2], row.a[3]);
}

rast_quat_row rast_quat_row_mul_mat4(rast_quat_row row, rast_mat4 m)
{
    /* The same sums, in the same order, as rast_vec4_mul_mat4. */
    rast_vec4 v = rast_vec4_mul_mat4(rast_vec4_make(row.a[0], row.a[1], row.a[2], row.a[3]), m);
    rast_quat_row out = {{v.x, v.y, v.z, v.w}};
    return out;
}
