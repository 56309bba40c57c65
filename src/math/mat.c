/*
 * 3x3 and 4x4 matrices, row-vector convention (see rast/mat.h).
 *
 * The inverse is Gauss-Jordan elimination with partial pivoting: it works
 * for every well-conditioned matrix the notes build, and it reports a
 * singular matrix instead of dividing by a zero pivot.
 */
#include "rast/mat.h"

#include <math.h>
#include <string.h>

/* A pivot smaller than this fraction of the largest entry counts as zero. */
#define SINGULAR_EPS 1e-12

/* ---- 3x3 ---- */

rast_mat3 rast_mat3_identity(void)
{
    return rast_mat3_make(1, 0, 0, 0, 1, 0, 0, 0, 1);
}

rast_mat3 rast_mat3_make(double m00, double m01, double m02, double m10, double m11, double m12,
                         double m20, double m21, double m22)
{
    rast_mat3 a = {{{m00, m01, m02}, {m10, m11, m12}, {m20, m21, m22}}};
    return a;
}

rast_mat3 rast_mat3_mul(rast_mat3 a, rast_mat3 b)
{
    rast_mat3 r;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
        }
    }
    return r;
}

rast_mat3 rast_mat3_transpose(rast_mat3 a)
{
    rast_mat3 r;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            r.m[i][j] = a.m[j][i];
        }
    }
    return r;
}

rast_mat3 rast_mat3_scale_by(rast_mat3 a, double s)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            a.m[i][j] *= s;
        }
    }
    return a;
}

double rast_mat3_det(rast_mat3 a)
{
    return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
           a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
           a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
}

double rast_mat3_trace(rast_mat3 a)
{
    return a.m[0][0] + a.m[1][1] + a.m[2][2];
}

/* Gauss-Jordan on an n x n block of doubles stored row by row (n <= 4). */
static rast_status invert(const double *a, double *out, int n)
{
    double w[4][8];
    double scale = 0.0;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            double v = a[i * n + j];
            if (!isfinite(v)) {
                return RAST_EDEGENERATE;
            }
            w[i][j] = v;
            w[i][j + n] = (i == j) ? 1.0 : 0.0;
            scale = fmax(scale, fabs(v));
        }
    }
    if (scale == 0.0) {
        return RAST_EDEGENERATE;
    }
    for (int col = 0; col < n; col++) {
        int pivot = col;
        for (int r = col + 1; r < n; r++) {
            if (fabs(w[r][col]) > fabs(w[pivot][col])) {
                pivot = r;
            }
        }
        if (fabs(w[pivot][col]) <= SINGULAR_EPS * scale) {
            return RAST_EDEGENERATE;
        }
        if (pivot != col) {
            double tmp[8];
            memcpy(tmp, w[col], sizeof tmp);
            memcpy(w[col], w[pivot], sizeof tmp);
            memcpy(w[pivot], tmp, sizeof tmp);
        }
        double p = w[col][col];
        for (int j = 0; j < 2 * n; j++) {
            w[col][j] /= p;
        }
        for (int r = 0; r < n; r++) {
            if (r != col && w[r][col] != 0.0) {
                double f = w[r][col];
                for (int j = 0; j < 2 * n; j++) {
                    w[r][j] -= f * w[col][j];
                }
            }
        }
    }
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            out[i * n + j] = w[i][j + n];
        }
    }
    return RAST_OK;
}

rast_status rast_mat3_inverse(rast_mat3 a, rast_mat3 *out)
{
    rast_mat3 r;
    rast_status st = invert(&a.m[0][0], &r.m[0][0], 3);
    if (st == RAST_OK) {
        *out = r;
    }
    return st;
}

rast_vec3 rast_vec3_mul_mat3(rast_vec3 v, rast_mat3 m)
{
    return rast_vec3_make(v.x * m.m[0][0] + v.y * m.m[1][0] + v.z * m.m[2][0],
                          v.x * m.m[0][1] + v.y * m.m[1][1] + v.z * m.m[2][1],
                          v.x * m.m[0][2] + v.y * m.m[1][2] + v.z * m.m[2][2]);
}

rast_status rast_mat3_apply_point(rast_mat3 m, rast_vec2 p, rast_vec2 *out)
{
    rast_vec3 h = rast_vec3_mul_mat3(rast_vec3_make(p.x, p.y, 1.0), m);
    if (h.z == 0.0 || !isfinite(h.z)) {
        return RAST_EDEGENERATE;
    }
    *out = rast_vec2_make(h.x / h.z, h.y / h.z);
    return RAST_OK;
}

rast_status rast_mat3_apply_points(rast_mat3 m, const rast_vec2 *in, rast_vec2 *out, size_t n)
{
    /* Every point is checked before any is written, so that a failure
     * leaves out as it was (in and out may be the same array). */
    for (size_t i = 0; i < n; i++) {
        rast_vec2 p;
        rast_status st = rast_mat3_apply_point(m, in[i], &p);
        if (st != RAST_OK) {
            return st;
        }
    }
    for (size_t i = 0; i < n; i++) {
        (void)rast_mat3_apply_point(m, in[i], &out[i]);
    }
    return RAST_OK;
}

/* ---- 4x4 ---- */

rast_mat4 rast_mat4_identity(void)
{
    rast_mat4 r = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    return r;
}

rast_mat4 rast_mat4_make(const double rows[16])
{
    rast_mat4 r;
    memcpy(r.m, rows, sizeof r.m);
    return r;
}

rast_mat4 rast_mat4_from_mat3(rast_mat3 a)
{
    rast_mat4 r = rast_mat4_identity();
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            r.m[i][j] = a.m[i][j];
        }
    }
    return r;
}

rast_mat3 rast_mat4_linear(rast_mat4 a)
{
    return rast_mat3_make(a.m[0][0], a.m[0][1], a.m[0][2], a.m[1][0], a.m[1][1], a.m[1][2],
                          a.m[2][0], a.m[2][1], a.m[2][2]);
}

rast_mat4 rast_mat4_mul(rast_mat4 a, rast_mat4 b)
{
    rast_mat4 r;
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] +
                        a.m[i][3] * b.m[3][j];
        }
    }
    return r;
}

rast_mat4 rast_mat4_chain(const rast_mat4 *m, size_t n)
{
    rast_mat4 r = rast_mat4_identity();
    for (size_t i = 0; i < n; i++) {
        r = rast_mat4_mul(r, m[i]);
    }
    return r;
}

rast_mat4 rast_mat4_transpose(rast_mat4 a)
{
    rast_mat4 r;
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            r.m[i][j] = a.m[j][i];
        }
    }
    return r;
}

rast_mat4 rast_mat4_scale_by(rast_mat4 a, double s)
{
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            a.m[i][j] *= s;
        }
    }
    return a;
}

/* Determinant of the 3x3 minor that leaves out row r and column c. */
static double minor3(rast_mat4 a, int r, int c)
{
    double b[3][3];
    for (int i = 0, bi = 0; i < 4; i++) {
        if (i == r) {
            continue;
        }
        for (int j = 0, bj = 0; j < 4; j++) {
            if (j != c) {
                b[bi][bj++] = a.m[i][j];
            }
        }
        bi++;
    }
    return rast_mat3_det(rast_mat3_make(b[0][0], b[0][1], b[0][2], b[1][0], b[1][1], b[1][2],
                                        b[2][0], b[2][1], b[2][2]));
}

double rast_mat4_det(rast_mat4 a)
{
    /* Cofactor expansion along the first row: exact for the small integer
     * matrices of the notes' examples. */
    double det = 0.0;
    for (int j = 0; j < 4; j++) {
        double sign = (j % 2 == 0) ? 1.0 : -1.0;
        det += sign * a.m[0][j] * minor3(a, 0, j);
    }
    return det;
}

rast_status rast_mat4_inverse(rast_mat4 a, rast_mat4 *out)
{
    rast_mat4 r;
    rast_status st = invert(&a.m[0][0], &r.m[0][0], 4);
    if (st == RAST_OK) {
        *out = r;
    }
    return st;
}

bool rast_mat3_is_finite(rast_mat3 a)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            if (!isfinite(a.m[i][j])) {
                return false;
            }
        }
    }
    return true;
}

bool rast_mat3_is_orthonormal(rast_mat3 a, double tolerance)
{
    if (!rast_mat3_is_finite(a)) {
        return false;
    }
    rast_mat3 aat = rast_mat3_mul(a, rast_mat3_transpose(a));
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            double want = i == j ? 1.0 : 0.0;
            if (fabs(aat.m[i][j] - want) > tolerance) {
                return false;
            }
        }
    }
    return true;
}

bool rast_mat4_is_finite(rast_mat4 a)
{
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            if (!isfinite(a.m[i][j])) {
                return false;
            }
        }
    }
    return true;
}

double rast_mat4_max_diff(rast_mat4 a, rast_mat4 b)
{
    double d = 0.0;
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            d = fmax(d, fabs(a.m[i][j] - b.m[i][j]));
        }
    }
    return d;
}

rast_vec4 rast_vec4_mul_mat4(rast_vec4 v, rast_mat4 m)
{
    rast_vec4 r;
    r.x = v.x * m.m[0][0] + v.y * m.m[1][0] + v.z * m.m[2][0] + v.w * m.m[3][0];
    r.y = v.x * m.m[0][1] + v.y * m.m[1][1] + v.z * m.m[2][1] + v.w * m.m[3][1];
    r.z = v.x * m.m[0][2] + v.y * m.m[1][2] + v.z * m.m[2][2] + v.w * m.m[3][2];
    r.w = v.x * m.m[0][3] + v.y * m.m[1][3] + v.z * m.m[2][3] + v.w * m.m[3][3];
    return r;
}

rast_status rast_mat4_apply_point(rast_mat4 m, rast_vec3 p, rast_vec3 *out)
{
    return rast_vec4_divide(rast_vec4_mul_mat4(rast_vec4_point(p), m), out);
}

rast_status rast_mat4_apply_points(rast_mat4 m, const rast_vec3 *in, rast_vec3 *out, size_t n)
{
    /* Every point is checked before any is written, so that a failure
     * leaves out as it was (in and out may be the same array). */
    for (size_t i = 0; i < n; i++) {
        rast_vec3 p;
        rast_status st = rast_mat4_apply_point(m, in[i], &p);
        if (st != RAST_OK) {
            return st;
        }
    }
    for (size_t i = 0; i < n; i++) {
        (void)rast_mat4_apply_point(m, in[i], &out[i]);
    }
    return RAST_OK;
}
