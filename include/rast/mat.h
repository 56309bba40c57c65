/*
 * rast/mat.h - 3x3 and 4x4 matrices in the notes' row-vector convention.
 *
 * Convention (notes §1.2, §2.5): a point is a row vector and a matrix acts on
 * its right, P' = P . M. Matrices therefore compose left to right in the order
 * they are applied: "first A, then B" is A . B, and rast_mat4_mul(a, b) is
 * exactly that product. A translation sits in the bottom row. Each matrix is
 * the transpose of the column-vector (OpenGL) form.
 *
 * m[r][c] is row r, column c, both from 0, so the notes' entry R23 is m[1][2].
 * Argument order, names and errors follow docs/api.md: the matrix first,
 * outputs last.
 *
 * 3x3 matrices act on 2D homogeneous rows (x, y, 1) (the viewing
 * transformations of chapter 1) or on 3D vectors (rotations without
 * translation). 4x4 matrices act on 3D homogeneous rows (x, y, z, 1).
 *
 *     rast_mat4 m = rast_mat4_mul(rast_mat4_translate(t), rast_mat4_rotate_z(90));
 *     rast_vec3 q;
 *     rast_mat4_apply_point(&m, p, &q);   // q = p translated, then rotated
 */
#ifndef RAST_MAT_H
#define RAST_MAT_H

#include "rast/status.h"
#include "rast/vec.h"

#include <stddef.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

typedef struct rast_mat3 {
    double m[3][3];
} rast_mat3;

typedef struct rast_mat4 {
    double m[4][4];
} rast_mat4;

/* ---- 3x3 ---- */
rast_mat3 rast_mat3_identity(void);
rast_mat3 rast_mat3_make(double m00, double m01, double m02, double m10, double m11, double m12,
                         double m20, double m21, double m22);
/* a . b: apply a, then b. */
rast_mat3 rast_mat3_mul(rast_mat3 a, rast_mat3 b);
rast_mat3 rast_mat3_transpose(rast_mat3 a);
rast_mat3 rast_mat3_scale_by(rast_mat3 a, double s);
double rast_mat3_det(rast_mat3 a);
double rast_mat3_trace(rast_mat3 a);
/* RAST_EDEGENERATE when the determinant is zero (relative to the entries). */
rast_status rast_mat3_inverse(rast_mat3 a, rast_mat3 *out);
/* (x, y, z) . M, a plain 3-vector product. */
rast_vec3 rast_vec3_mul_mat3(rast_vec3 v, rast_mat3 m);
/* The 2D point (x, y, 1) . M, divided by its third coordinate. */
rast_status rast_mat3_apply_point(rast_mat3 m, rast_vec2 p, rast_vec2 *out);
/* The same for n points, as rast_mat4_apply_points does. */
rast_status rast_mat3_apply_points(rast_mat3 m, const rast_vec2 *in, rast_vec2 *out, size_t n);

/* ---- 4x4 ---- */
rast_mat4 rast_mat4_identity(void);
rast_mat4 rast_mat4_make(const double rows[16]);
/* The 3x3 matrix a in the top-left corner, 1 at (3,3): the notes' §2.5 embedding. */
rast_mat4 rast_mat4_from_mat3(rast_mat3 a);
/* The top-left 3x3 block. */
rast_mat3 rast_mat4_linear(rast_mat4 a);
/* a . b: apply a, then b. */
rast_mat4 rast_mat4_mul(rast_mat4 a, rast_mat4 b);
/* m[0] . m[1] . ... . m[n-1]: the product in the order the matrices apply. */
rast_mat4 rast_mat4_chain(const rast_mat4 *m, size_t n);
rast_mat4 rast_mat4_transpose(rast_mat4 a);
rast_mat4 rast_mat4_scale_by(rast_mat4 a, double s);
double rast_mat4_det(rast_mat4 a);
/* RAST_EDEGENERATE when the determinant is zero (relative to the entries). */
rast_status rast_mat4_inverse(rast_mat4 a, rast_mat4 *out);
bool rast_mat4_is_finite(rast_mat4 a);
bool rast_mat3_is_finite(rast_mat3 a);
/* Whether a is finite with a . a^T within `tolerance` of I in every entry:
 * its rows are unit vectors at right angles (a rotation, or a rotation and
 * a reflection when det a = -1). */
bool rast_mat3_is_orthonormal(rast_mat3 a, double tolerance);
/* Largest |a - b| over the sixteen entries. */
double rast_mat4_max_diff(rast_mat4 a, rast_mat4 b);

/* (x, y, z, w) . M: no divide. */
rast_vec4 rast_vec4_mul_mat4(rast_vec4 v, rast_mat4 m);
/* (x, y, z, 1) . M, then the homogeneous divide; RAST_EDEGENERATE when w' = 0. */
rast_status rast_mat4_apply_point(rast_mat4 m, rast_vec3 p, rast_vec3 *out);
/* The same for n points (in and out may be one array). When any point
 * fails, its status is returned and out is left as it was. */
rast_status rast_mat4_apply_points(rast_mat4 m, const rast_vec3 *in, rast_vec3 *out, size_t n);

#pragma GCC visibility pop

#endif
