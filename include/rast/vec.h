/*
 * rast/vec.h - vectors, planes and angles: the small values the notes compute
 * with, in double precision.
 *
 * Convention (docs/api.md): points are row vectors, as everywhere in the
 * notes; a point (x, y, z) becomes the homogeneous row (x, y, z, 1) when a
 * 4x4 matrix acts on it (notes §2.5). A plane is written as the notes write
 * it, a x + b y + c z = d (notes §2.7, §3.1.1, §3.2.2). A function named
 * rast_vec2_..., rast_vec3_... or rast_plane_... takes that value first;
 * outputs come last. Angles are degrees, and every function that takes or
 * gives an angle has a _rad twin. Functions that cannot fail return their
 * value; the others return a rast_status and leave their outputs untouched
 * on failure.
 *
 * Implements: the vector algebra the chapters use (sums, dot and cross
 * products, lengths, angles), rotation of a plane point about the origin or
 * a centre (the multiplication by cos θ + i sin θ of chapter 4), the plane's
 * "distance" D = (a x + b y + c z - d) / √(a² + b² + c²) and the crossing of
 * a line with a plane, X(t) = P0 + t (P1 - P0) at t = D0 / (D0 - D1), as
 * §3.2.3 uses them.
 *
 *     rast_vec3 n = rast_vec3_cross(rast_vec3_make(1, 0, 0), rast_vec3_make(0, 1, 0));
 *     // n = (0, 0, 1)
 *     double t;
 *     rast_vec3 x;
 *     rast_plane_intersect_line(rast_plane_make(1, -2, -3, 4), rast_vec3_make(1, 2, 1),
 *                               rast_vec3_make(2, -3, 4), &t, &x);
 *     // t = 5, x = (6, -23, 16): the line from C through P of §3.2.3 example 1
 */
#ifndef RAST_VEC_H
#define RAST_VEC_H

#include "rast/status.h"

#include <stdbool.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

#define RAST_PI 3.14159265358979323846

typedef struct rast_vec2 {
    double x, y;
} rast_vec2;

typedef struct rast_vec3 {
    double x, y, z;
} rast_vec3;

typedef struct rast_vec4 {
    double x, y, z, w;
} rast_vec4;

/* The plane a x + b y + c z = d; (a, b, c) is its normal. */
typedef struct rast_plane {
    double a, b, c, d;
} rast_plane;

double rast_deg_to_rad(double angle_deg);
double rast_rad_to_deg(double angle_rad);

/* ---- 2D vectors and plane points ---- */

rast_vec2 rast_vec2_make(double x, double y);
rast_vec2 rast_vec2_add(rast_vec2 a, rast_vec2 b);
rast_vec2 rast_vec2_sub(rast_vec2 a, rast_vec2 b);
rast_vec2 rast_vec2_scale(rast_vec2 v, double s);
rast_vec2 rast_vec2_neg(rast_vec2 v);
double rast_vec2_dot(rast_vec2 a, rast_vec2 b);
/* a.x b.y - a.y b.x: the z of the cross product of (a, 0) and (b, 0), twice
 * the signed area of the triangle 0, a, b; positive when b lies
 * anticlockwise of a. */
double rast_vec2_cross(rast_vec2 a, rast_vec2 b);
double rast_vec2_length(rast_vec2 v);
bool rast_vec2_is_finite(rast_vec2 v);
/* v / |v|; RAST_EDEGENERATE when v is zero or not finite. */
rast_status rast_vec2_normalize(rast_vec2 v, rast_vec2 *out);
/* The direction of v as an angle from the +x axis, anticlockwise, in
 * (-180°, 180°]: the principal argument of v.x + v.y i (notes §4.9, as
 * rast_complex_arg). RAST_EDEGENERATE for a zero or non-finite v. */
rast_status rast_vec2_arg(rast_vec2 v, double *angle_deg);
rast_status rast_vec2_arg_rad(rast_vec2 v, double *angle_rad);
/* The angle between a and b, in [0°, 180°]; RAST_EDEGENERATE for a zero or
 * non-finite vector. */
rast_status rast_vec2_angle(rast_vec2 a, rast_vec2 b, double *angle_deg);
rast_status rast_vec2_angle_rad(rast_vec2 a, rast_vec2 b, double *angle_rad);
/* The point p turned anticlockwise about the origin, p (cos θ + i sin θ)
 * with p = x + yi (chapter 4), and about a centre c,
 * (p - c)(cos θ + i sin θ) + c. RAST_EDEGENERATE for non-finite input. */
rast_status rast_vec2_rotate(rast_vec2 p, double angle_deg, rast_vec2 *out);
rast_status rast_vec2_rotate_rad(rast_vec2 p, double angle_rad, rast_vec2 *out);
rast_status rast_vec2_rotate_about(rast_vec2 p, rast_vec2 centre, double angle_deg, rast_vec2 *out);
rast_status rast_vec2_rotate_about_rad(rast_vec2 p, rast_vec2 centre, double angle_rad,
                                       rast_vec2 *out);

/* ---- 3D vectors ---- */

rast_vec3 rast_vec3_make(double x, double y, double z);
rast_vec3 rast_vec3_add(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_sub(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_scale(rast_vec3 v, double s);
rast_vec3 rast_vec3_neg(rast_vec3 v);
double rast_vec3_dot(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_cross(rast_vec3 a, rast_vec3 b);
double rast_vec3_length(rast_vec3 v);
bool rast_vec3_is_finite(rast_vec3 v);
/* v / |v|; RAST_EDEGENERATE (out untouched) when v is zero or not finite. */
rast_status rast_vec3_normalize(rast_vec3 v, rast_vec3 *out);
/* The angle between a and b, in [0°, 180°]; RAST_EDEGENERATE for a zero
 * vector. */
rast_status rast_vec3_angle(rast_vec3 a, rast_vec3 b, double *angle_deg);
rast_status rast_vec3_angle_rad(rast_vec3 a, rast_vec3 b, double *angle_rad);

/* ---- homogeneous points ---- */

rast_vec4 rast_vec4_make(double x, double y, double z, double w);
/* (x, y, z, 1): a point in homogeneous form. */
rast_vec4 rast_vec4_point(rast_vec3 p);
/* (x/w, y/w, z/w): the homogeneous divide; RAST_EDEGENERATE when w = 0. */
rast_status rast_vec4_divide(rast_vec4 h, rast_vec3 *out);

/* ---- planes ---- (the mirror plane of two points, chapter 2 tutorial 9, is
 * rast_plane_mirror in rast/transform.h) */

/* The plane a x + b y + c z = d, as the notes write it. */
rast_plane rast_plane_make(double a, double b, double c, double d);
/* The plane through `point` with normal n: a x + b y + c z = n . point. */
rast_plane rast_plane_through(rast_vec3 normal, rast_vec3 point);
/* The plane's normal (a, b, c). */
rast_vec3 rast_plane_normal(rast_plane plane);
/* a x + b y + c z - d: the notes' signed "distance" numerator D_P
 * (notes §3.2.3); zero on the plane, of one sign on each side. */
double rast_plane_eval(rast_plane plane, rast_vec3 p);
/* The same plane with a unit normal: (a, b, c, d) / √(a² + b² + c²), so that
 * rast_plane_eval gives true distances and d is the distance from the
 * origin. RAST_EDEGENERATE for a zero or non-finite normal, RAST_EINVAL for
 * a non-finite d. */
rast_status rast_plane_normalize(rast_plane plane, rast_plane *out);
/* The signed distance of p from the plane, D = (a x + b y + c z - d) /
 * √(a² + b² + c²) (notes §3.2.3). RAST_EDEGENERATE for a zero or non-finite
 * normal, RAST_EINVAL for non-finite input. */
rast_status rast_plane_distance(rast_plane plane, rast_vec3 p, double *out);

/* Where the line through p0 and p1 meets the plane. The line is
 * X(t) = p0 + t (p1 - p0), so X(0) = p0 and X(1) = p1; with D0 and D1 the
 * two points' rast_plane_eval it meets the plane at t = D0 / (D0 - D1)
 * (the t* of §3.2.3, with p0 the centre of projection and p1 the point).
 * Either output may be NULL. RAST_EDEGENERATE when there is no single
 * point: the line is parallel to the plane or lies in it (D0 = D1, which
 * includes p0 = p1), or the normal is zero; RAST_EINVAL for non-finite
 * input or a crossing too far away to represent. */
rast_status rast_plane_intersect_line(rast_plane plane, rast_vec3 p0, rast_vec3 p1, double *t,
                                      rast_vec3 *point);
/* The same for the segment from p0 to p1: *hit tells whether it meets the
 * plane, at 0 <= t <= 1 (an end on the plane counts); *t and *point (either
 * may be NULL) are set only when it does. A segment parallel to the plane and
 * off it is no hit; RAST_EDEGENERATE when it lies in the plane (every point
 * is a crossing; a segment of length 0 on the plane too) or the normal is
 * zero, RAST_EINVAL for non-finite input. */
rast_status rast_plane_intersect_segment(rast_plane plane, rast_vec3 p0, rast_vec3 p1, bool *hit,
                                         double *t, rast_vec3 *point);

#pragma GCC visibility pop

#endif
