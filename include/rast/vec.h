/*
 * rast/vec.h - vectors, planes and angles: the small values the notes compute
 * with, in double precision.
 *
 * Convention: points are row vectors, as everywhere in the notes; a point
 * (x, y, z) becomes the homogeneous row (x, y, z, 1) when a 4x4 matrix acts
 * on it (notes §2.5). A plane is written as the notes write it,
 * a x + b y + c z = d (notes §2.7, §3.1.1, §3.2.2).
 *
 *     rast_vec3 n = rast_vec3_cross(rast_vec3_make(1, 0, 0), rast_vec3_make(0, 1, 0));
 *     // n = (0, 0, 1)
 */
#ifndef RAST_VEC_H
#define RAST_VEC_H

#include "rast/status.h"

#include <stdbool.h>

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

double rast_deg_to_rad(double degrees);
double rast_rad_to_deg(double radians);

rast_vec2 rast_vec2_make(double x, double y);
rast_vec3 rast_vec3_make(double x, double y, double z);
rast_vec4 rast_vec4_make(double x, double y, double z, double w);
/* (x, y, z, 1): a point in homogeneous form. */
rast_vec4 rast_vec4_point(rast_vec3 p);

rast_vec3 rast_vec3_add(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_sub(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_scale(rast_vec3 v, double s);
rast_vec3 rast_vec3_neg(rast_vec3 v);
double rast_vec3_dot(rast_vec3 a, rast_vec3 b);
rast_vec3 rast_vec3_cross(rast_vec3 a, rast_vec3 b);
double rast_vec3_length(rast_vec3 v);
/* v / |v|; RAST_EDEGENERATE (out untouched) when v is zero or not finite. */
rast_status rast_vec3_normalize(rast_vec3 v, rast_vec3 *out);
/* Angle between a and b in degrees, in [0, 180]; RAST_EDEGENERATE for a zero vector. */
rast_status rast_vec3_angle(rast_vec3 a, rast_vec3 b, double *degrees);
bool rast_vec3_is_finite(rast_vec3 v);

/* (x/w, y/w, z/w): the homogeneous divide; RAST_EDEGENERATE when w = 0. */
rast_status rast_vec4_divide(rast_vec4 h, rast_vec3 *out);

/* The plane's normal (a, b, c). */
rast_vec3 rast_plane_normal(rast_plane plane);
/* The plane through `point` with normal n: a x + b y + c z = n . point. */
rast_plane rast_plane_through(rast_vec3 normal, rast_vec3 point);
/* a x + b y + c z - d: the notes' signed "distance" numerator (notes §3.2.3). */
double rast_plane_eval(rast_plane plane, rast_vec3 p);

#endif
