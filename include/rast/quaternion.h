/*
 * rast/quaternion.h - quaternions and rotation by quaternions: chapters 5 and
 * 6 and appendix A.4 of the notes.
 *
 * A quaternion a = a0 + a1 i + a2 j + a3 k is stored as {w = a0, x = a1,
 * y = a2, z = a3}: w is the scalar part S(a), (x, y, z) the vector part V(a)
 * (notes §5.1). Products follow Hamilton's rules i² = j² = k² = ijk = -1, so
 * ij = k = -ji, jk = i = -kj, ki = j = -ik (notes ch.5), and do not commute.
 *
 * Polar form (notes §5.5): a = r(cos θ + I sin θ) with r = |a|, θ in
 * [0°, 180°] and I the unit pure quaternion along V(a). When V(a) = 0 the
 * direction I is undefined; rast picks I = i, so a positive real has θ = 0°
 * and a negative real θ = 180° about i. Powers follow de Moivre,
 * a^n = r^n (cos nθ + I sin nθ).
 *
 * Rotation (notes §6.1): the unit quaternion q = cos θ + I sin θ turns a point
 * p (a pure quaternion) through 2θ about the unit axis I by p' = q p q⁻¹.
 * A rotation by φ therefore uses θ = φ/2; q and -q give the same rotation.
 * Rotations compose as q2 q1: the latest rotation is the left factor
 * (notes §6.2). An axis that misses the origin is handled by translating a
 * point of it to the origin, rotating, and translating back (§6.1 ex. 3, 4).
 *
 * The matrix of a unit quaternion is the notes' R_{2θ,I} (appendix A.4), in
 * the row-vector convention: p' = p . M, so "first q1, then q2" is
 * M(q1) . M(q2), the matrix form of q2 q1.
 *
 * Arguments follow docs/api.md: the quaternion first, then the point it
 * moves, then the point its axis passes through; outputs last.
 * Angles are degrees at the API, and every function that takes or gives an
 * angle has a _rad twin. Two angles appear, named for what they are: the
 * whole turn (angle_deg, of the axis-angle functions) and the notes' θ of
 * the polar form (half_angle_deg), half the turn.
 * Functions that can fail return a rast_status and leave their outputs
 * untouched on failure: RAST_EDEGENERATE for a zero quaternion where an
 * inverse or a direction is needed, a zero axis, a matrix that is not a
 * rotation, or non-finite input. Plain arithmetic returns its value.
 *
 *     rast_quat q;
 *     rast_vec3 p;
 *     rast_quat_from_axis_angle(rast_vec3_make(1, 0, 0), 90, &q); // (1 + i)/√2
 *     rast_quat_rotate_point(q, rast_vec3_make(2, 3, 1), &p);     // (2, -1, 3)
 */
#ifndef RAST_QUATERNION_H
#define RAST_QUATERNION_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

#include <stdbool.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

typedef struct rast_quat {
    double w, x, y, z;
} rast_quat;

/* ---- chapter 5: arithmetic ---- */

rast_quat rast_quat_make(double w, double x, double y, double z);
/* The real number s as a quaternion: s + 0i + 0j + 0k. */
rast_quat rast_quat_real(double s);
/* The pure quaternion x i + y j + z k of the vector v (a point for §6.1). */
rast_quat rast_quat_pure(rast_vec3 v);
bool rast_quat_is_finite(rast_quat a);

rast_quat rast_quat_add(rast_quat a, rast_quat b);
rast_quat rast_quat_sub(rast_quat a, rast_quat b);
/* s a for a real s (which commutes with every quaternion, ch.5 example 1). */
rast_quat rast_quat_scale(rast_quat a, double s);
rast_quat rast_quat_neg(rast_quat a);
/* The Hamilton product ab (a on the left). */
rast_quat rast_quat_mul(rast_quat a, rast_quat b);

/* §5.1: S(a) = a0, V(a) = a' = a1 i + a2 j + a3 k, and ā = a0 - a'. */
double rast_quat_scalar(rast_quat a);
rast_vec3 rast_quat_vector(rast_quat a);
rast_quat rast_quat_conj(rast_quat a);

/* §5.2: |a|² = a ā = a0² + a1² + a2² + a3², and |a|. */
double rast_quat_norm2(rast_quat a);
double rast_quat_norm(rast_quat a);
/* Whether ||a| - 1| <= tol. */
bool rast_quat_is_unit(rast_quat a, double tol);
/* a / |a|. RAST_EDEGENERATE for the zero or a non-finite quaternion. */
rast_status rast_quat_normalize(rast_quat a, rast_quat *out);

/* §5.3: a⁻¹ = ā / |a|². RAST_EDEGENERATE for the zero or a non-finite
 * quaternion. */
rast_status rast_quat_inverse(rast_quat a, rast_quat *out);

/* §5.4, the matrix method: the 4x4 matrix M(b) with
 * (a0 a1 a2 a3) . M(b) = ab, i.e. rows (b0 b1 b2 b3), (-b1 b0 -b3 b2),
 * (-b2 b3 b0 -b1), (-b3 -b2 b1 b0). */
rast_mat4 rast_quat_product_matrix(rast_quat b);

/* The row (a0 a1 a2 a3) the matrix method multiplies: a[k] is the notes'
 * a_k, so a[0] is the scalar part (rast_quat.w) and a[1..3] the vector part
 * (x, y, z). A rast_vec4 would put a0 in .x, beside rast_quat's .x = a1;
 * this type keeps the notes' subscripts instead. */
typedef struct rast_quat_row {
    double a[4];
} rast_quat_row;

rast_quat_row rast_quat_row_make(double a0, double a1, double a2, double a3);
rast_quat_row rast_quat_to_row(rast_quat q);
rast_quat rast_quat_from_row(rast_quat_row row);
/* (a0 a1 a2 a3) . M, a row times a matrix:
 * rast_quat_from_row(rast_quat_row_mul_mat4(rast_quat_to_row(a),
 * rast_quat_product_matrix(b))) is ab. */
rast_quat_row rast_quat_row_mul_mat4(rast_quat_row row, rast_mat4 m);

/* ---- §5.5: polar form, powers, square roots ---- */

/* a = r(cos θ + I sin θ), the fields in the order of that formula: r >= 0,
 * θ, and I a unit vector. θ is named half_angle: a unit quaternion of
 * this form turns a point through 2θ (§6.1), so θ is half the turn that
 * rast_quat_from_axis_angle takes as angle_deg. rast_quat_polar_rad holds
 * the same with θ in radians. */
typedef struct rast_quat_polar {
    double r;
    double half_angle_deg;
    rast_vec3 axis; /* I */
} rast_quat_polar;

typedef struct rast_quat_polar_rad {
    double r;
    double half_angle_rad;
    rast_vec3 axis; /* I */
} rast_quat_polar_rad;

rast_quat_polar rast_quat_polar_make(double r, double half_angle_deg, rast_vec3 axis);
rast_quat_polar_rad rast_quat_polar_rad_make(double r, double half_angle_rad, rast_vec3 axis);

/* The polar form with θ in [0°, 180°] and I = V(a)/|V(a)| (I = i when
 * V(a) = 0, see above). RAST_EDEGENERATE for the zero quaternion (no
 * argument) or non-finite input. */
rast_status rast_quat_to_polar(rast_quat a, rast_quat_polar *out);
rast_status rast_quat_to_polar_rad(rast_quat a, rast_quat_polar_rad *out);
/* r(cos θ + I sin θ); I is normalised first. RAST_EDEGENERATE for a zero or
 * non-finite axis or non-finite r, θ. */
rast_status rast_quat_from_polar(rast_quat_polar polar, rast_quat *out);
rast_status rast_quat_from_polar_rad(rast_quat_polar_rad polar, rast_quat *out);

/* Tutorial 4: a^n in polar form by de Moivre, r^n (cos nθ + I sin nθ) with
 * the I of a and nθ not reduced (so (I)^2 is reported as 1[180°] about I).
 * RAST_EDEGENERATE for a = 0 (no polar form) or non-finite input. */
rast_status rast_quat_pow_polar(rast_quat a, int n, rast_quat_polar *out);
rast_status rast_quat_pow_polar_rad(rast_quat a, int n, rast_quat_polar_rad *out);
/* a^n for any integer n, through the polar form. a^0 = 1 (also for a = 0),
 * 0^n = 0 for n > 0; RAST_EDEGENERATE for a = 0 with n < 0, non-finite input,
 * or overflow. */
rast_status rast_quat_pow(rast_quat a, int n, rast_quat *out);

/* Tutorial 5: the two square roots s with s² = a: roots[0] =
 * √r (cos θ/2 + I sin θ/2), whose scalar part is >= 0, and roots[1] =
 * -roots[0]. For a negative real every √|a| J with J a unit pure quaternion
 * is a root; rast returns ±√|a| i (its choice I = i). sqrt(0) = ±0.
 * RAST_EDEGENERATE for non-finite input. */
rast_status rast_quat_sqrt(rast_quat a, rast_quat roots[2]);

/* ---- chapter 6: rotation ---- */

/* The unit quaternion cos(φ/2) + I sin(φ/2) that rotates by φ = angle_deg
 * about axis (notes §6.1): the angle is the whole turn, and the polar form's
 * half_angle is φ/2. RAST_EDEGENERATE for a zero or non-finite axis or a
 * non-finite angle. */
rast_status rast_quat_from_axis_angle(rast_vec3 axis, double angle_deg, rast_quat *out);
rast_status rast_quat_from_axis_angle_rad(rast_vec3 axis, double angle_rad, rast_quat *out);

/* The rotation of a unit (or any non-zero) quaternion q as a unit axis and an
 * angle in [0°, 180°] (q and -q are the same rotation; the sign of q is
 * chosen so that the angle is at most 180°). For the identity the axis is
 * undefined and i = (1, 0, 0) is returned with angle 0. RAST_EDEGENERATE for
 * the zero or a non-finite quaternion. */
rast_status rast_quat_to_axis_angle(rast_quat q, rast_vec3 *axis, double *angle_deg);
rast_status rast_quat_to_axis_angle_rad(rast_quat q, rast_vec3 *axis, double *angle_rad);

/* §6.1: p' = q p q⁻¹ for the point p (as a pure quaternion). q need not be
 * unit: any non-zero multiple of a unit quaternion gives the same turn.
 * RAST_EDEGENERATE for q = 0 or non-finite input. */
rast_status rast_quat_rotate_point(rast_quat q, rast_vec3 p, rast_vec3 *out);
/* §6.1 examples 3-4: the same rotation about the parallel axis through
 * axis_point c: q (p - c) q⁻¹ + c. The arguments of rast_quat_rotate_point,
 * then the point the axis passes through, as rast_mat4_rotate_axis_through
 * adds it after the axis. */
rast_status rast_quat_rotate_point_through(rast_quat q, rast_vec3 p, rast_vec3 axis_point,
                                           rast_vec3 *out);

/* §6.2: the single quaternion for "first q1, then q2": q2 q1. */
rast_quat rast_quat_compose(rast_quat q1, rast_quat q2);

/* ---- appendix A.4: quaternions and rotation matrices ---- */

/* R_{2θ,I} for the unit quaternion q (q is normalised first), row-vector form
 * (notes A.4): p . M = q p q⁻¹. rast_quat_to_mat3 is its top-left 3x3 block.
 * RAST_EDEGENERATE for the zero or a non-finite quaternion. */
rast_status rast_quat_to_mat4(rast_quat q, rast_mat4 *out);
rast_status rast_quat_to_mat3(rast_quat q, rast_mat3 *out);

/* The unit quaternion (scalar part >= 0) of a rotation matrix in row-vector
 * form, by Shepperd's method: the largest of 4w², 4x², 4y², 4z² (all read
 * off the trace and the diagonal) is found first, so no division is by a
 * small number. RAST_EDEGENERATE unless m is a rotation (orthonormal to
 * 1e-6, determinant +1; for the 4x4 form also no translation and last column
 * (0, 0, 0, 1)). */
rast_status rast_quat_from_mat3(rast_mat3 m, rast_quat *out);
rast_status rast_quat_from_mat4(rast_mat4 m, rast_quat *out);

/* ---- interpolation ---- */

/* Spherical linear interpolation from a (t = 0) to b (t = 1) along the
 * shorter arc (b is negated when a . b < 0), at constant angular speed. a and
 * b are normalised first; when they are nearly parallel the normalised linear
 * interpolation is used instead. The result is a unit quaternion.
 * RAST_EDEGENERATE for a zero or non-finite quaternion or non-finite t;
 * RAST_EINVAL when t is outside [0, 1]. */
rast_status rast_quat_slerp(rast_quat a, rast_quat b, double t, rast_quat *out);

#pragma GCC visibility pop

#endif
