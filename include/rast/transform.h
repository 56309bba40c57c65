/*
 * rast/transform.h - the 3D transformations of chapter 2 and appendix A.1-A.3.
 *
 * Convention: row vectors, P' = P . M (notes §2.5). Every matrix here is the
 * notes' own, so it is the transpose of the OpenGL (column-vector) matrix.
 * Compose in application order: "first A, then B" is rast_mat4_mul(A, B).
 * Arguments follow docs/api.md: the object first, then the notes' order (an
 * axis, then the point it passes through, then the angle), outputs last.
 * Angles are in degrees; each function that takes an angle has a _rad twin.
 * A positive angle turns by the right-hand rule about the axis (notes §2.4).
 * The degree forms give exact 0 and ±1 for whole multiples of 90°.
 *
 * Errors: translate, scale, rotate_x/y/z and tilt cannot fail; a non-finite
 * input gives a non-finite matrix (check with rast_mat4_is_finite). The
 * functions returning rast_status leave their outputs untouched on failure:
 * RAST_EDEGENERATE for a zero or non-finite axis, normal or direction,
 * RAST_EINVAL for a non-finite angle or point.
 *
 * Implements: §2.2 translation T_v, §2.3 scaling S (about the origin and about
 * a point), §2.4 R_x, R_y, R_z, §2.5 composition (tilting), §2.6 / A.1
 * rotation R_{θ,v} about any axis, and about an axis through any point
 * (T_-p . R . T_p), A.2 the direct form on one point, §2.7 / A.3
 * reflection in a plane (through the origin or any point), chapter 2
 * tutorials: the alignment transform, angle and axis from a rotation matrix
 * (trace method), a rigid body rotating at angular speed ω; and the camera
 * (look-at) change of coordinates the pipeline uses.
 *
 *     rast_mat4 r;
 *     rast_mat4_rotate_axis_through(rast_vec3_make(0, 1, 1), rast_vec3_make(0, 1, 0), 45, &r);
 *     // r rotates the pyramid OBCD 45° about j + k through C (notes §2.6 example (ii))
 */
#ifndef RAST_TRANSFORM_H
#define RAST_TRANSFORM_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* §2.2: T_v, the vector v in the bottom row. */
rast_mat4 rast_mat4_translate(rast_vec3 v);

/* §2.3: S_{sx,sy,sz} about the origin, and about a fixed point, the centre
 * c (T_-c . S . T_c). */
rast_mat4 rast_mat4_scale(rast_vec3 s);
rast_mat4 rast_mat4_scale_about(rast_vec3 s, rast_vec3 centre);

/* §2.4: rotation about the x, y and z axes. */
rast_mat4 rast_mat4_rotate_x(double angle_deg);
rast_mat4 rast_mat4_rotate_y(double angle_deg);
rast_mat4 rast_mat4_rotate_z(double angle_deg);
rast_mat4 rast_mat4_rotate_x_rad(double angle_rad);
rast_mat4 rast_mat4_rotate_y_rad(double angle_rad);
rast_mat4 rast_mat4_rotate_z_rad(double angle_rad);

/* §2.5 example / chapter 2 tutorial 2: the tilt, R_x(θx) . R_y(θy), a turn
 * about x followed by one about y. The order matters: R_y . R_x differs. */
rast_mat4 rast_mat4_tilt(double x_angle_deg, double y_angle_deg);
rast_mat4 rast_mat4_tilt_rad(double x_angle_rad, double y_angle_rad);

/* §2.6 / A.1: R_{θ,v}, rotation by θ about the axis v through the origin (v
 * need not be unit; it is normalised to (α, β, γ) for the boxed matrix).
 * RAST_EDEGENERATE for a zero or non-finite axis, RAST_EINVAL for a
 * non-finite angle. */
rast_status rast_mat4_rotate_axis(rast_vec3 axis, double angle_deg, rast_mat4 *out);
rast_status rast_mat4_rotate_axis_rad(rast_vec3 axis, double angle_rad, rast_mat4 *out);
/* The same R_{θ,v} as a 3x3 matrix acting on vectors, (x y z) . R. */
rast_status rast_mat3_rotate_axis(rast_vec3 axis, double angle_deg, rast_mat3 *out);
rast_status rast_mat3_rotate_axis_rad(rast_vec3 axis, double angle_rad, rast_mat3 *out);

/* §2.6 example (ii): rotation about the axis v through the point
 * p = axis_point, T_-p . R_{θ,v} . T_p. RAST_EINVAL for a non-finite point. */
rast_status rast_mat4_rotate_axis_through(rast_vec3 axis, rast_vec3 axis_point, double angle_deg,
                                          rast_mat4 *out);
rast_status rast_mat4_rotate_axis_through_rad(rast_vec3 axis, rast_vec3 axis_point,
                                              double angle_rad, rast_mat4 *out);

/* A.2: the same rotation applied to one point p directly,
 * p' = R3 (p - c) + c, with the 3x3 matrix and no homogeneous coordinates
 * (c = axis_point, on the axis). A.2 prints the column form; in rows it is
 * (p - c) . R + c with the block of §2.6. */
rast_status rast_vec3_rotate_axis_through(rast_vec3 p, rast_vec3 axis, rast_vec3 axis_point,
                                          double angle_deg, rast_vec3 *out);
rast_status rast_vec3_rotate_axis_through_rad(rast_vec3 p, rast_vec3 axis, rast_vec3 axis_point,
                                              double angle_rad, rast_vec3 *out);

/* §2.7 / A.3: reflection in the plane through the origin with normal
 * n = (a, b, c), in the notes' unnormalised form: the diagonal holds
 * -a²+b²+c², ... and the corner a²+b²+c², so w' ≠ 1 and points must be
 * divided by w. RAST_EDEGENERATE for a zero normal. */
rast_status rast_mat4_reflect_origin(rast_vec3 normal, rast_mat4 *out);
/* Reflection in the plane through `point` with normal n: T_-p . R . T_p
 * (§2.7 example 2). The corner is still a²+b²+c². */
rast_status rast_mat4_reflect_plane(rast_vec3 normal, rast_vec3 point, rast_mat4 *out);
/* The same two matrices divided by a²+b²+c², so w' = 1 (the form chapter 2
 * tutorials 6 and 7 print; a proper affine matrix for a scene). */
rast_status rast_mat4_reflect_origin_unit(rast_vec3 normal, rast_mat4 *out);
rast_status rast_mat4_reflect_plane_unit(rast_vec3 normal, rast_vec3 point, rast_mat4 *out);

/* Chapter 2 tutorial 9: the plane in which p and q are mirror images: normal
 * q - p through their midpoint, as a x + b y + c z = d, not scaled down
 * (rast_plane_normalize gives it a unit normal). RAST_EDEGENERATE when
 * p = q, RAST_EINVAL for a non-finite point. */
rast_status rast_plane_mirror(rast_vec3 p, rast_vec3 q, rast_plane *out);

/* Chapter 2 tutorial 10: the rotation that turns the direction v onto the
 * direction u (axis v x u, angle between them). Parallel vectors give the
 * identity; opposite ones a half turn about an axis perpendicular to v.
 * RAST_EDEGENERATE for a zero vector. */
rast_status rast_mat4_align(rast_vec3 v, rast_vec3 u, rast_mat4 *out);

/* Chapter 2 tutorials 11-12: the angle (degrees, in [0, 180]) and the unit
 * axis of a rotation matrix, from its trace and the differences of its
 * off-diagonal pairs (R23 - R32, R31 - R13, R12 - R21) in the row-vector
 * convention, so that rast_mat3_rotate_axis(axis, angle) gives r back: the
 * outputs in the order that function takes them, axis then angle.
 * (The print of tutorial 12 states its axis with the opposite sense.)
 * The angle is atan2(|differences| / 2, (trace - 1) / 2), accurate near 0°
 * and 180° alike. When sin θ is within rounding of 0 at θ ≈ 0 the axis is
 * undefined: the angle is 0 and (0, 0, 0) is returned. Past 90° the axis is
 * read from the symmetric part (r + r^T)/2 - cos θ I = (1 - cos θ) v v^T,
 * which stays accurate up to 180°; its sense follows the differences, and
 * at exactly 180° (both senses the same rotation) its component largest in
 * magnitude (the first, on a tie) is positive.
 * RAST_EDEGENERATE if r is not a rotation: a non-finite entry, or r r^T or
 * det r more than 1e-6 away from I and 1. */
rast_status rast_mat3_to_axis_angle(rast_mat3 r, rast_vec3 *axis, double *angle_deg);
rast_status rast_mat3_to_axis_angle_rad(rast_mat3 r, rast_vec3 *axis, double *angle_rad);

/* Chapter 2 tutorial 13: a rigid body turning at angular speed ω about the
 * axis through the origin; the rotation after t seconds, by the angle ω t.
 * ω in degrees per second, or radians per second for the _rad twin (the
 * tutorial's 3 rad/s). */
rast_status rast_mat4_rigid_rotation(rast_vec3 axis, double omega_deg_per_s, double t_s,
                                     rast_mat4 *out);
rast_status rast_mat4_rigid_rotation_rad(rast_vec3 axis, double omega_rad_per_s, double t_s,
                                         rast_mat4 *out);

/* The camera: world -> eye coordinates for an eye at `eye` looking at `at`
 * with `up` roughly up. The eye looks down its -z axis, x to the right, y up,
 * as the notes' standard frustum expects (§3.2.4). It is the translation
 * T_-eye followed by the rotation whose columns are the camera's right, up
 * and backward unit vectors. RAST_EDEGENERATE if eye = at, if up is zero or
 * (to within 1e-9 in sin of the angle) parallel to the view direction, or if
 * any input is not finite. */
rast_status rast_mat4_look_at(rast_vec3 eye, rast_vec3 at, rast_vec3 up, rast_mat4 *out);

#pragma GCC visibility pop

#endif
