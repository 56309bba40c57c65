/*
 * rast/projection.h - the projections of chapter 3.
 *
 * Convention: row vectors, P' = P . M; every matrix is the notes' own. Most of
 * these matrices leave w ≠ 1, so the image of a point is found by the
 * homogeneous divide (rast_mat4_apply_point does it). A plane is
 * a x + b y + c z = d (rast_plane). Arguments follow docs/api.md: a centre
 * of projection before its plane, then the point, outputs last.
 *
 * Implements: §3.1 Par_i, Par_j, Par_k; §3.1.1 T_orth onto any plane;
 * tutorial 3.13 T_par along any direction onto any plane; §3.2.1 Per_k(D)
 * from (0, 0, -D) onto z = 0 and its x-z and y-z variants; §3.2.2 Per_n with
 * the centre at the origin onto any plane; §3.2.3 the general perspective from
 * any centre onto any plane and the test D_C, D_P of whether the projection
 * is possible; the axes of a view plane, in which the cameras draw these
 * images; §3.2.4 the clipped-volume matrix N(n, f) and the viewport
 * matrix T(w, h, ZR, X0, Y0).
 *
 * N sends the near plane z = -n to z' = +1 and the far plane z = -f to
 * z' = -1: the opposite of OpenGL's glFrustum, so after T a LARGER depth is
 * NEARER the eye (notes §3.2.4; docs/errata.md#conv-near-is-plus-one).
 *
 * Errors: a NaN or infinite argument gives RAST_EINVAL; a finite argument
 * with no answer (zero normal, D = 0, a centre on the view plane, a direction
 * parallel to the plane) gives RAST_EDEGENERATE. On failure *out is left
 * untouched.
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

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* §3.1: orthographic projection onto the coordinate planes x = 0, y = 0, z = 0
 * (the identity with the lost coordinate's column zeroed). */
rast_mat4 rast_mat4_par_i(void);
rast_mat4 rast_mat4_par_j(void);
rast_mat4 rast_mat4_par_k(void);

/* §3.1.1: T_orth, orthographic projection onto the plane (w' = a²+b²+c²).
 * RAST_EDEGENERATE for a zero normal. */
rast_status rast_mat4_orth_plane(rast_plane plane, rast_mat4 *out);

/* Tutorial 3.13: T_par, parallel projection along the direction v onto the
 * plane (w' = a vx + b vy + c vz); T_par with v = (a, b, c) is T_orth.
 * RAST_EDEGENERATE when v or the normal is zero, or v is parallel to the
 * plane. */
rast_status rast_mat4_par_plane(rast_plane plane, rast_vec3 dir, rast_mat4 *out);

/* §3.2.1: Per_k, perspective from (0, 0, -D) onto z = 0; Per_j from (0, -D, 0)
 * onto y = 0; Per_i from (-D, 0, 0) onto x = 0. Each is D times the identity
 * with the lost coordinate's column replaced by (0,..,1,..,0) and D at (3,3):
 * Per_k = rows (D 0 0 0) (0 D 0 0) (0 0 0 1) (0 0 0 D), so w' = z + D.
 * RAST_EDEGENERATE for D = 0. */
rast_status rast_mat4_per_k(double d, rast_mat4 *out);
rast_status rast_mat4_per_j(double d, rast_mat4 *out);
rast_status rast_mat4_per_i(double d, rast_mat4 *out);

/* §3.2.2: Per_n, perspective with the centre at the origin onto the plane:
 * rows (d 0 0 a) (0 d 0 b) (0 0 d c) (0 0 0 0), so w' = a x + b y + c z.
 * RAST_EDEGENERATE for a zero normal or a plane through the origin (d = 0). */
rast_status rast_mat4_per_origin(rast_plane plane, rast_mat4 *out);

/* §3.2.3: perspective from the centre C onto the plane,
 * T_-C . Per_n(d0) . T_C with d0 = d - (a xc + b yc + c zc).
 * RAST_EDEGENERATE for a zero normal or a centre on the plane (d0 = 0).
 * With C = (0, 0, -D) and the plane z = 0 this is exactly Per_k(D). The
 * matrix alone does not know whether a point can be projected: see below. */
rast_status rast_mat4_perspective(rast_vec3 centre, rast_plane plane, rast_mat4 *out);

/* §3.2.3: D_C = a xc + b yc + c zc - d and D_P likewise. The projection of P
 * is possible when they differ in sign, or share it with |D_C| > |D_P|.
 *
 * Why: the line from C through P is X(t) = C + t (P - C) and meets the plane
 * where D_C + t (D_P - D_C) = 0, at t* = D_C / (D_C - D_P)
 * (rast_plane_intersect_line(plane, C, P, &t, &x) computes it). The rule above is
 * exactly t* > 0: the plane is met in front of C, on P's side, between C and
 * P (0 < t* <= 1, opposite sides or P on the plane) or beyond P (t* > 1, the
 * same side). t* < 0 would give an image behind the eye, "upside down".
 * So `possible` is false when C is on the plane (D_C = 0), when CP is
 * parallel to the plane (D_C = D_P, P goes to infinity; P = C included) and
 * for NaN input; it is true when P itself is on the plane (D_P = 0, the
 * image is P). */
typedef struct rast_projection_check {
    double d_c, d_p;
    bool possible;
} rast_projection_check;
rast_projection_check rast_projection_possible(rast_vec3 centre, rast_plane plane, rast_vec3 p);

/* Perspective image of one point: the check above, then the matrix and the
 * divide. The arguments are those of rast_mat4_perspective, then the point,
 * as rast_mat4_apply_point takes the matrix, then the point. The image is
 * where the line from C through P meets the plane, at t*: for that crossing
 * on its own see rast_plane_intersect_line. RAST_EDEGENERATE when the
 * projection is not possible or the point is the centre of projection. */
rast_status rast_project_point(rast_vec3 centre, rast_plane plane, rast_vec3 p, rast_vec3 *out);

/* The view plane's own axes, in which a camera of chapter 3 draws the image
 * it projects onto the plane (docs/pipeline.md, "Cameras"): the unit normal
 * n = (a, b, c)/|(a, b, c)|, right = the unit vector along y x n (or -z x n
 * when n is along the y axis: a view from above or below), and
 * up = n x right. (right, up, n) is right-handed, so the image is seen from
 * the side the normal points to, not mirrored; for a plane z = const with
 * the normal +z the axes are x, y and z themselves. RAST_EINVAL for a NaN
 * or infinite plane, RAST_EDEGENERATE for a zero normal. */
rast_status rast_plane_axes(rast_plane plane, rast_vec3 *right, rast_vec3 *up, rast_vec3 *normal);

/* §3.2.4: N(n, f), the standard frustum between z = -n and z = -f (bounded by
 * x = ±z, y = ±z) onto the cube |x|, |y|, |z| <= 1, near plane to z' = +1:
 *   ( 1 0 0          0 )
 *   ( 0 1 0          0 )
 *   ( 0 0 (f+n)/(f-n) -1 )
 *   ( 0 0 2fn/(f-n)   0 )
 * so w' = -z and, inside the frustum, z1 > z2 gives z1' > z2'.
 * RAST_EINVAL unless 0 < n < f and both are finite. */
rast_status rast_mat4_clip_volume(double n, double f, rast_mat4 *out);

/* §3.2.4: whether a point after N and the divide lies in the cube
 * |x|, |y|, |z| <= 1 (the boundary counts as inside). Every point of the
 * frustum passes; every point with w' > 0 outside it fails, in front of the
 * near plane and behind the eye included (their z' falls outside [-1, 1]).
 * False for NaN. */
bool rast_clip_cube_contains(rast_vec3 p);

/* §3.2.4: T(w, h, ZR, X0, Y0), scale by (w/2, h/2, ZR/2) then translate by
 * (X0, Y0, ZR/2): the cube onto a screen of width w and height h centred on
 * (X0, Y0), with z' in [0, ZR] (z' = +1, the near plane, goes to ZR). The
 * arguments are not checked: the matrix is the product as written. */
rast_mat4 rast_mat4_viewport(double w, double h, double zr, double x0, double y0);

#pragma GCC visibility pop

#endif
