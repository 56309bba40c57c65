/* Quaternions and rotation matrices (notes appendix A.4): see
 * rast/quaternion.h. */
#include "rast/quaternion.h"

#include <math.h>

/* How far from orthonormal a matrix may be and still count as a rotation. */
#define ROTATION_TOL 1e-6

rast_status rast_quat_to_mat3(rast_quat q, rast_mat3 *out)
{
    rast_quat u;
    if (rast_quat_normalize(q, &u) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    double w = u.w, x = u.x, y = u.y, z = u.z;
    /* With α sin θ = x, β sin θ = y, γ sin θ = z and cos θ = w, the entries
     * of the notes' R_{2θ,I} before simplification (A.4) read, e.g.,
     * (α² - β² - γ²) sin²θ + cos²θ = 1 - 2(y² + z²) and
     * 2αβ sin²θ + 2γ sin θ cos θ = 2(xy + wz). Row-vector form: p' = p . M. */
    *out =
        rast_mat3_make(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),
                       2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),
                       2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
    return RAST_OK;
}

rast_status rast_quat_to_mat4(rast_quat q, rast_mat4 *out)
{
    rast_mat3 r;
    rast_status s = rast_quat_to_mat3(q, &r);
    if (s == RAST_OK) {
        *out = rast_mat4_from_mat3(r);
    }
    return s;
}

static bool is_rotation(rast_mat3 m)
{
    /* Orthonormal with determinant -1 is a reflection. */
    return rast_mat3_is_orthonormal(m, ROTATION_TOL) && rast_mat3_det(m) > 0.0;
}

rast_status rast_quat_from_mat3(rast_mat3 m, rast_quat *out)
{
    if (!is_rotation(m)) {
        return RAST_EDEGENERATE;
    }
    /* From rast_quat_to_mat3: the diagonal gives 4w² = 1 + trace,
     * 4x² = 1 + m00 - m11 - m22 (and likewise y, z); the off-diagonal pairs
     * give 4wx = m12 - m21, 4wy = m20 - m02, 4wz = m01 - m10,
     * 4xy = m01 + m10, 4xz = m02 + m20, 4yz = m12 + m21. Take the square
     * root of the largest of the four squares (at least 1/4 of the total, so
     * well away from zero) and divide the three products by it. */
    double a = m.m[0][0], b = m.m[1][1], c = m.m[2][2];
    double sq[4] = {1.0 + a + b + c, 1.0 + a - b - c, 1.0 - a + b - c, 1.0 - a - b + c};
    int k = 0;
    for (int i = 1; i < 4; i++) {
        if (sq[i] > sq[k]) {
            k = i;
        }
    }
    double big = sqrt(sq[k]) / 2.0; /* the chosen component */
    double f = 1.0 / (4.0 * big);
    double wx = m.m[1][2] - m.m[2][1], wy = m.m[2][0] - m.m[0][2], wz = m.m[0][1] - m.m[1][0];
    double xy = m.m[0][1] + m.m[1][0], xz = m.m[0][2] + m.m[2][0], yz = m.m[1][2] + m.m[2][1];
    rast_quat q;
    switch (k) {
    case 0:
        q = rast_quat_make(big, wx * f, wy * f, wz * f);
        break;
    case 1:
        q = rast_quat_make(wx * f, big, xy * f, xz * f);
        break;
    case 2:
        q = rast_quat_make(wy * f, xy * f, big, yz * f);
        break;
    default:
        q = rast_quat_make(wz * f, xz * f, yz * f, big);
        break;
    }
    if (q.w < 0.0) {
        q = rast_quat_neg(q); /* the same rotation, canonical sign */
    }
    return rast_quat_normalize(q, out);
}

rast_status rast_quat_from_mat4(rast_mat4 m, rast_quat *out)
{
    /* A rotation about the origin: no translation, no projective column. */
    for (int i = 0; i < 3; i++) {
        if (m.m[3][i] != 0.0 || m.m[i][3] != 0.0) {
            return RAST_EDEGENERATE;
        }
    }
    if (m.m[3][3] != 1.0) {
        return RAST_EDEGENERATE;
    }
    return rast_quat_from_mat3(rast_mat4_linear(m), out);
}
