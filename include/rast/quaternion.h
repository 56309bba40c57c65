/*
 * rast/quaternion.h - quaternions and rotation by quaternions: chapters 5 and
 * 6 and appendix A.4 of the notes.
 *
 * A quaternion a = a0 + a1 i + a2 j + a3 k is stored as {w = a0, x = a1,
 * y = a2, z = a3}. Products follow i² = j² = k² = ijk = -1 (notes ch.5).
 *
 * Rotation (notes §6.1): the unit quaternion q = cos θ + I sin θ turns a point
 * p (a pure quaternion) through 2θ about the unit axis I by p' = q p q⁻¹.
 * A rotation by φ therefore uses θ = φ/2. Rotations compose as q2 q1: the
 * latest rotation is the left factor (notes §6.2).
 *
 * The matrix of a unit quaternion is the notes' R_{2θ,I} (appendix A.4), in
 * the row-vector convention: p' = p . M.
 */
#ifndef RAST_QUATERNION_H
#define RAST_QUATERNION_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

typedef struct rast_quat {
    double w, x, y, z;
} rast_quat;

rast_quat rast_quat_make(double w, double x, double y, double z);

/* The unit quaternion cos(φ/2) + I sin(φ/2) that rotates by φ degrees about
 * axis (notes §6.1). RAST_EDEGENERATE for a zero or non-finite axis. */
rast_status rast_quat_from_axis_angle(rast_vec3 axis, double degrees, rast_quat *out);

/* R_{2θ,I} for the unit quaternion q (q is normalised first), row-vector form
 * (notes A.4). RAST_EDEGENERATE for the zero quaternion. */
rast_status rast_quat_to_mat4(rast_quat q, rast_mat4 *out);

#endif
