/*
 * rast/projection.h - the projections of chapter 3.
 *
 * Convention: row vectors, P' = P . M; every matrix is the notes' own. Most of
 * these matrices leave w ≠ 1, so the image of a point is found by the
 * homogeneous divide (rast_mat4_apply_point does it). A plane is
 * a x + b y + c z = d (rast_plane).
 *
 * Implements: §3.1 Par_i, Par_j, Par_k; §3.1.1 T_orth onto any plane;
 * tutorial 3.13 T_par along any direction onto any plane; §3.2.1 Per_k(D)
 * from (0, 0, -D) onto z = 0 and its x-z and y-z variants; §3.2.2 Per_n with
 * the centre at the origin onto any plane; §3.2.3 the general perspective from
 * any centre onto any plane and the test D_C, D_P of whether the projection
 * is possible; §3.2.4 the clipped-volume matrix N(n, f) and the viewport
 * matrix T(w, h, ZR, X0, Y0).
 *
 * N sends the near plane z = -n to z' = +1 and the far plane z = -f to
 * z' = -1: the opposite of OpenGL's glFrustum, so after T a LARGER depth is
 * NEARER the eye (notes §3.2.4, ERRATA "Conventions").
 *
 *     rast_mat4 n;
 *     rast_mat4_clip_volume(2, 4, &n);       // notes §3.2.4 example
 *     // (3, -2, -3) . N = (3, -2, -1, 3)  ->  (1, -2/3, -1/3)
 */
#ifndef RAST_PROJECTION_H
#define RAST_PROJECTION_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

#include <stdbool.h>

/* §3.1: orthographic projection onto the coordinate planes x = 0, y = 0, z = 0. */
rast_mat4 rast_mat4_par_i(void);
rast_mat4 rast_mat4_par_j(void);
rast_mat4 rast_mat4_par_k(void);

/* §3.1.1: T_orth, orthographic projection onto the plane (w' = a²+b²+c²).
 * RAST_EDEGENERATE for a zero normal. */
rast_status rast_mat4_orth_plane(rast_plane plane, rast_mat4 *out);

/* Tutorial 3.13: T_par, parallel projection along the direction v onto the
 * plane. RAST_EDEGENERATE when v is zero or parallel to the plane. */
rast_status rast_mat4_par_plane(rast_plane plane, rast_vec3 dir, rast_mat4 *out);

/* §3.2.1: Per_k, perspective from (0, 0, -D) onto z = 0; Per_j from (0, -D, 0)
 * onto y = 0; Per_i from (-D, 0, 0) onto x = 0. RAST_EDEGENERATE for D = 0. */
rast_status rast_mat4_per_k(double d, rast_mat4 *out);
rast_status rast_mat4_per_j(double d, rast_mat4 *out);
rast_status rast_mat4_per_i(double d, rast_mat4 *out);

/* §3.2.2: Per_n, perspective with the centre at the origin onto the plane.
 * RAST_EDEGENERATE for a zero normal or a plane through the origin (d = 0). */
rast_status rast_mat4_per_origin(rast_plane plane, rast_mat4 *out);

/* §3.2.3: perspective from the centre C onto the plane,
 * T_-C . Per_n(d0) . T_C with d0 = d - (a xc + b yc + c zc).
 * RAST_EDEGENERATE for a zero normal or a centre on the plane. */
rast_status rast_mat4_perspective(rast_vec3 centre, rast_plane plane, rast_mat4 *out);

/* §3.2.3: D_C = a xc + b yc + c zc - d and D_P likewise. The projection of P
 * is possible when they differ in sign, or share it with |D_C| > |D_P|. */
typedef struct rast_projection_check {
    double d_c, d_p;
    bool possible;
} rast_projection_check;
rast_projection_check rast_projection_possible(rast_vec3 centre, rast_vec3 point,
                                               rast_plane plane);

/* Perspective image of one point: the check above, then the matrix and the
 * divide. RAST_EDEGENERATE when the projection is not possible or the point
 * is the centre of projection. */
rast_status rast_project_point(rast_vec3 centre, rast_plane plane, rast_vec3 p, rast_vec3 *out);

/* §3.2.4: N(n, f), the standard frustum between z = -n and z = -f (bounded by
 * x = ±z, y = ±z) onto the cube |x|, |y|, |z| <= 1, near plane to z' = +1:
 *   ( 1 0 0          0 )
 *   ( 0 1 0          0 )
 *   ( 0 0 (f+n)/(f-n) -1 )
 *   ( 0 0 2fn/(f-n)   0 )
 * RAST_EINVAL unless 0 < n < f and both are finite. */
rast_status rast_mat4_clip_volume(double n, double f, rast_mat4 *out);

/* §3.2.4: T(w, h, ZR, X0, Y0), scale by (w/2, h/2, ZR/2) then translate by
 * (X0, Y0, ZR/2): the cube onto a screen of width w and height h centred on
 * (X0, Y0), with z' in [0, ZR]. */
rast_mat4 rast_mat4_viewport(double w, double h, double zr, double x0, double y0);

#endif
