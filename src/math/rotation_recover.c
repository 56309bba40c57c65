/* The angle and axis of a rotation matrix, chapter 2 tutorials 11-12 (the
 * trace method). See rast/transform.h. */
#include "rast/transform.h"

#include "math/transform_internal.h"

#include <float.h>
#include <math.h>

/* How far r . r^T may stray from I, and det r from 1, for r to count as a
 * rotation: room for rounding in products of computed matrices, far too
 * little for a matrix printed to a few decimals. */
#define ROTATION_TOLERANCE 1e-6

/* |sin θ| below this (a few units of rounding) reads as θ = 0. */
#define ROTATION_ZERO_SIN (8.0 * DBL_EPSILON)

static bool is_rotation(rast_mat3 r)
{
    return rast_mat3_is_orthonormal(r, ROTATION_TOLERANCE) &&
           fabs(rast_mat3_det(r) - 1.0) <= ROTATION_TOLERANCE;
}

/* For θ past 90° the off-diagonal differences shrink with sin θ, so the
 * axis comes from the symmetric part instead:
 * (r + r^T)/2 - cos θ I = (1 - cos θ) v v^T. Its column with the largest
 * diagonal entry is the best-conditioned multiple of v. The sign is then
 * taken from w = sin θ v when w says anything; at exactly 180° both senses
 * describe the same rotation and the one with a positive largest component
 * is returned. */
static rast_vec3 axis_from_symmetric_part(rast_mat3 r, double c, rast_vec3 w)
{
    double b[3][3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            b[i][j] = 0.5 * (r.m[i][j] + r.m[j][i]) - (i == j ? c : 0.0);
        }
    }
    int k = 0;
    for (int i = 1; i < 3; i++) {
        if (b[i][i] > b[k][k]) {
            k = i;
        }
    }
    rast_vec3 col = rast_vec3_make(b[0][k], b[1][k], b[2][k]);
    rast_vec3 axis = rast_vec3_scale(col, 1.0 / rast_vec3_length(col));
    if (rast_vec3_dot(axis, w) < 0.0) {
        axis = rast_vec3_neg(axis);
    }
    return axis;
}

rast_status rast_mat3_to_axis_angle_rad(rast_mat3 r, rast_vec3 *axis, double *angle_rad)
{
    if (!is_rotation(r)) {
        return RAST_EDEGENERATE;
    }
    /* trace = 1 + 2 cos θ, and the differences of the mirrored off-diagonal
     * pairs of the row-vector matrix are 2 sin θ (α, β, γ). */
    double c = 0.5 * (rast_mat3_trace(r) - 1.0);
    c = fmax(-1.0, fmin(1.0, c));
    rast_vec3 w = rast_vec3_scale(
        rast_vec3_make(r.m[1][2] - r.m[2][1], r.m[2][0] - r.m[0][2], r.m[0][1] - r.m[1][0]), 0.5);
    double s = rast_vec3_length(w);
    if (c > 0.0 && s < ROTATION_ZERO_SIN) {
        *angle_rad = 0.0;
        *axis = rast_vec3_make(0, 0, 0);
        return RAST_OK;
    }
    /* atan2 rather than acos(c): accurate near 0° and 180° alike. */
    *angle_rad = atan2(s, c);
    *axis = c >= 0.0 ? rast_vec3_scale(w, 1.0 / s) : axis_from_symmetric_part(r, c, w);
    return RAST_OK;
}

rast_status rast_mat3_to_axis_angle(rast_mat3 r, rast_vec3 *axis, double *angle_deg)
{
    double rad;
    rast_status st = rast_mat3_to_axis_angle_rad(r, axis, &rad);
    if (st == RAST_OK) {
        *angle_deg = rast_rad_to_deg(rad);
    }
    return st;
}
