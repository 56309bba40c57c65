/*
 * rast/transform.h - the 3D transformations of chapter 2 and appendix A.1-A.3.
 *
 * Convention: row vectors, P' = P . M (notes §2.5). Every matrix here is the
 * notes' own, so it is the transpose of the OpenGL (column-vector) matrix.
 * Compose in application order: "first A, then B" is rast_mat4_mul(A, B).
 * Angles are in degrees; each function that takes an angle has a _rad twin.
 * A positive angle turns by the right-hand rule about the axis (notes §2.4).
 *
 * Implements: §2.2 translation T_v, §2.3 scaling S (about the origin and about
 * a point), §2.4 R_x, R_y, R_z, §2.5 composition (tilting), §2.6 / A.1
 * rotation R_{θ,v} about any axis, and about an axis through any point
 * (T_-p . R . T_p), A.2 the direct form without 4x4 matrices, §2.7 / A.3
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

/* §2.2: T_v, the vector v in the bottom row. */
rast_mat4 rast_mat4_translate(rast_vec3 v);

/* §2.3: S_{sx,sy,sz} about the origin, and about a fixed point c
 * (T_-c . S . T_c). */
rast_mat4 rast_mat4_scale(rast_vec3 s);
rast_mat4 rast_mat4_scale_about(rast_vec3 s, rast_vec3 c);

/* §2.4: rotation about the x, y and z axes. */
rast_mat4 rast_mat4_rotate_x(double degrees);
rast_mat4 rast_mat4_rotate_y(double degrees);
rast_mat4 rast_mat4_rotate_z(double degrees);
rast_mat4 rast_mat4_rotate_x_rad(double radians);
rast_mat4 rast_mat4_rotate_y_rad(double radians);
rast_mat4 rast_mat4_rotate_z_rad(double radians);

/* §2.6 / A.1: R_{θ,v}, rotation by θ about the axis v through the origin (v
 * need not be unit). RAST_EDEGENERATE for a zero or non-finite axis. */
rast_status rast_mat4_rotate_axis(rast_vec3 axis, double degrees, rast_mat4 *out);
rast_status rast_mat4_rotate_axis_rad(rast_vec3 axis, double radians, rast_mat4 *out);

/* §2.6 example (ii): rotation about the axis v through the point p,
 * T_-p . R_{θ,v} . T_p. */
rast_status rast_mat4_rotate_axis_through(rast_vec3 axis, rast_vec3 point, double degrees,
                                          rast_mat4 *out);

/* A.2: the same rotation applied to one point directly, p' = R3 (p - c) + c,
 * with the 3x3 matrix and no homogeneous coordinates. */
rast_status rast_rotate_point_direct(rast_vec3 p, rast_vec3 axis, rast_vec3 point,
                                     double degrees, rast_vec3 *out);

/* §2.7 / A.3: reflection in the plane through the origin with normal
 * n = (a, b, c), in the notes' unnormalised form: the diagonal holds
 * -a²+b²+c², ... and the corner a²+b²+c², so w' ≠ 1 and points must be
 * divided by w. RAST_EDEGENERATE for a zero normal. */
rast_status rast_mat4_reflect_origin(rast_vec3 normal, rast_mat4 *out);
/* Reflection in the plane through `point` with normal n: T_-p . R . T_p. */
rast_status rast_mat4_reflect_plane(rast_vec3 normal, rast_vec3 point, rast_mat4 *out);

/* Chapter 2 tutorial 10: the rotation that turns the direction v onto the
 * direction u (axis v x u, angle between them). Parallel vectors give the
 * identity; opposite ones a half turn about an axis perpendicular to v.
 * RAST_EDEGENERATE for a zero vector. */
rast_status rast_mat4_align(rast_vec3 v, rast_vec3 u, rast_mat4 *out);

/* Chapter 2 tutorials 11-12: the angle (degrees, in [0, 180]) and the unit
 * axis of a rotation matrix, from its trace and the differences of its
 * off-diagonal pairs (R23 - R32, R31 - R13, R12 - R21) in the row-vector
 * convention. At 0° the axis is undefined and (0, 0, 0) is returned; at 180°
 * it comes from the diagonal. RAST_EDEGENERATE if r is not a rotation. */
rast_status rast_rotation_angle_axis(rast_mat3 r, double *degrees, rast_vec3 *axis);

/* Chapter 2 tutorial 13: a rigid body turning at angular speed omega
 * (radians per second) about the axis through the origin; the rotation after
 * t seconds (angle omega * t radians). */
rast_status rast_mat4_rigid_rotation(rast_vec3 axis, double omega_rad_per_s, double t_s,
                                     rast_mat4 *out);

/* The camera: world -> eye coordinates for an eye at `eye` looking at `at`
 * with `up` roughly up. The eye looks down its -z axis, x to the right, y up,
 * as the notes' standard frustum expects (§3.2.4). It is the translation
 * T_-eye followed by the rotation whose columns are the camera's right, up
 * and backward unit vectors. RAST_EDEGENERATE if eye = at or up is parallel
 * to the view direction. */
rast_status rast_mat4_look_at(rast_vec3 eye, rast_vec3 at, rast_vec3 up, rast_mat4 *out);

#endif
