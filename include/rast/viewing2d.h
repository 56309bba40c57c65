/*
 * rast/viewing2d.h - the two-dimensional viewing transformations of chapter 1:
 * a window in world coordinates onto a viewport in normalised device
 * coordinates (NDC, the unit square), and NDC onto a device.
 *
 * Convention: a 2D point is the homogeneous row (x, y, 1) and P' = P . M
 * (rast_mat3_apply_point). Matrices compose left to right in the order they
 * apply, so "T_w, then S, then T_v" is T_w . S . T_v, and a translation sits
 * in the bottom row. Arguments follow docs/api.md: the value acted on first
 * (a window before its viewport), outputs last, angles in degrees with _rad
 * twins.
 *
 * Implements:
 *   §1.2  T_w, S_{sx,sy}, T_v one by one, their product, and the closed form
 *         with S_x, S_y and the determinant expressions for X and Y;
 *   §1.3  the aspect ratio a = (xmax - xmin) / (ymax - ymin), the largest
 *         subviewport with the window's aspect, and the map onto it;
 *   ch. 1 example 3, tutorials 7 and 8: a window that is a rotated rectangle
 *         (translate a corner to the origin, rotate an edge onto the x axis,
 *         scale, translate into the viewport);
 *   tutorial 6: circular windows and viewports (the bounding squares'
 *         map, and the inside test of a circle as the device shows it);
 *   tutorials 3 and 5: the workstation transformation (NDC onto a device)
 *         and the two-stage complete viewing transformation.
 * Clipping and shielding (§1.4) are in rast/clip2d.h.
 *
 * Errors: a rectangle with zero, negative or non-finite width or height, a
 * circle with a radius that is not positive and finite, or four points that
 * are not a rectangle give RAST_EDEGENERATE; an argument out of range (a
 * corner index, an alignment outside [0, 1], sizes so far apart that a scale
 * factor or an entry overflows) gives RAST_EINVAL. On failure *out is left
 * untouched.
 *
 *     rast_mat3 m;
 *     rast_mat3_window_to_viewport(rast_rect2_make(1, 1, 3, 5), rast_rect2_unit(), &m);
 *     // notes ch. 1 example 1(a): m = [0.5 0 0; 0 0.25 0; -0.5 -0.25 1]
 */
#ifndef RAST_VIEWING2D_H
#define RAST_VIEWING2D_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

#include <stdbool.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* An axis-aligned rectangle: a window, a viewport or a device surface.
 * Valid when every field is finite, xmin < xmax and ymin < ymax. */
typedef struct rast_rect2 {
    double xmin, ymin, xmax, ymax;
} rast_rect2;

/* A circle: centre (cx, cy), radius r > 0 (tutorial 6). */
typedef struct rast_circle2 {
    double cx, cy, r;
} rast_circle2;

rast_rect2 rast_rect2_make(double xmin, double ymin, double xmax, double ymax);
/* The circle of centre (cx, cy) and radius r (checked where it is used). */
rast_circle2 rast_circle2_make(double cx, double cy, double r);
/* The normalised device screen 0 <= x, y <= 1. */
rast_rect2 rast_rect2_unit(void);
bool rast_rect2_is_valid(rast_rect2 r);
/* Inclusive: a point on the boundary is inside. */
bool rast_rect2_contains(rast_rect2 r, rast_vec2 p);

/* ---- 2D building blocks (row vectors) ---- */

/* Translation by (tx, ty): the vector in the bottom row. */
rast_mat3 rast_mat3_translate2(double tx, double ty);
/* diag(sx, sy, 1): S_{sx,sy} about the origin. */
rast_mat3 rast_mat3_scale2(double sx, double sy);
/* Rotation about the origin by θ, anticlockwise: rows (cos θ, sin θ, 0),
 * (-sin θ, cos θ, 0), (0, 0, 1), the 2D block of R_z (notes §2.4.1). Whole
 * multiples of 90° give exact 0 and ±1 in the degree form. A non-finite
 * angle gives a non-finite matrix. */
rast_mat3 rast_mat3_rotate2(double angle_deg);
rast_mat3 rast_mat3_rotate2_rad(double angle_rad);
/* The rotation about the origin that turns the direction d onto the positive
 * x axis (the notes' R_B in example 3: rotation by -θ, tan θ = d.y / d.x,
 * i.e. rast_mat3_rotate2 of minus rast_vec2_arg(d), built from d itself).
 * RAST_EDEGENERATE for a zero or non-finite d. */
rast_status rast_mat3_rotate2_onto_x(rast_vec2 d, rast_mat3 *out);

/* ---- §1.2 the viewing transformation, stage by stage ---- */

/* T_w: the window's lower left corner to the origin. */
rast_status rast_mat3_window_tw(rast_rect2 window, rast_mat3 *out);
/* S_x = viewport width / window width, S_y = viewport height / window height. */
rast_status rast_rect2_scale_factors(rast_rect2 window, rast_rect2 viewport, double *sx,
                                     double *sy);
/* S_{sx,sy} = diag(S_x, S_y, 1). */
rast_status rast_mat3_window_scale(rast_rect2 window, rast_rect2 viewport, rast_mat3 *out);
/* T_v: the origin to the viewport's lower left corner. */
rast_status rast_mat3_viewport_tv(rast_rect2 viewport, rast_mat3 *out);
/* The product T_w . S_{sx,sy} . T_v (the normalisation transformation when the
 * viewport is in NDC). */
rast_status rast_mat3_window_to_viewport(rast_rect2 window, rast_rect2 viewport, rast_mat3 *out);
/* The same matrix from the notes' closed form: diag(S_x, S_y) with bottom row
 * (X, Y), X = det[xwmax xwmin; xvmax xvmin] / (xwmax - xwmin) and Y alike. */
rast_status rast_mat3_window_to_viewport_closed(rast_rect2 window, rast_rect2 viewport,
                                                rast_mat3 *out);

/* ---- §1.3 aspect ratio ---- */

/* a = (xmax - xmin) / (ymax - ymin). */
rast_status rast_rect2_aspect(rast_rect2 r, double *a);

/* Where the subviewport sits in the room the viewport has to spare, per axis:
 * 0 = at the left / bottom, 0.5 = centred, 1 = at the right / top. */
#define RAST_ALIGN_LOW    0.0
#define RAST_ALIGN_CENTRE 0.5
#define RAST_ALIGN_HIGH   1.0

/* The largest rectangle inside the viewport whose aspect ratio equals the
 * window's. It fills the viewport along one axis; along the other it is
 * placed by align_x / align_y. RAST_ALIGN_LOW on both axes anchors it at the
 * viewport's lower left corner, which is what tutorial 4's answer uses. */
rast_status rast_rect2_subviewport(rast_rect2 window, rast_rect2 viewport, double align_x,
                                   double align_y, rast_rect2 *out);
/* The window onto that subviewport: S_x = S_y, so shapes are not distorted. */
rast_status rast_mat3_window_to_subviewport(rast_rect2 window, rast_rect2 viewport, double align_x,
                                            double align_y, rast_mat3 *out);

/* ---- rotated rectangular windows (example 3, tutorials 7 and 8) ---- */

/* A window that is a rectangle at any angle. corner[] lists its corners in
 * order around it (either sense). corner[lower_left] goes to the viewport's
 * lower left corner and the edge from it to corner[along_x] (a neighbour:
 * lower_left +- 1 mod 4) goes along the viewport's bottom edge. */
typedef struct rast_rotated_window {
    rast_vec2 corner[4];
    int lower_left;
    int along_x;
} rast_rotated_window;

/* The window with corners a, b, c, d (indices 0 to 3), not checked: see
 * rast_rotated_window_check. Example 3: A, B, C, D with lower_left 0 (A) and
 * along_x 1 (B). */
rast_rotated_window rast_rotated_window_make(rast_vec2 a, rast_vec2 b, rast_vec2 c, rast_vec2 d,
                                             int lower_left, int along_x);

/* The four stages, each a matrix a teacher can show:
 * t_w: corner[lower_left] to the origin; r: the edge onto the +x axis;
 * s: the edge lengths onto the viewport's width and height (s_y < 0 when the
 * remaining neighbour ends up below the x axis, i.e. the corners run clockwise
 * from along_x: the map then includes a mirror); t_v: into the viewport. */
typedef struct rast_rotated_window_stages {
    rast_mat3 t_w, r, s, t_v;
} rast_rotated_window_stages;

/* How far (relative to the edge lengths) four points may be from a rectangle. */
#define RAST_RECTANGLE_TOL 1e-9

/* RAST_OK when the corners form a rectangle of non-zero size (within
 * RAST_RECTANGLE_TOL), RAST_EINVAL for bad indices, RAST_EDEGENERATE else. */
rast_status rast_rotated_window_check(const rast_rotated_window *window);
/* The angle θ the window is turned by: the direction of the edge from
 * corner[lower_left] to corner[along_x], from the +x axis, in
 * (-180°, 180°]. Example 3 has tan θ = 1/2 (θ ≈ 26.57°), and its stage r is
 * rast_mat3_rotate2(-θ). The same errors as rast_rotated_window_check. */
rast_status rast_rotated_window_angle(const rast_rotated_window *window, double *angle_deg);
rast_status rast_rotated_window_angle_rad(const rast_rotated_window *window, double *angle_rad);
rast_status rast_rotated_window_stages_make(const rast_rotated_window *window, rast_rect2 viewport,
                                            rast_rotated_window_stages *out);
/* t_w . r . s . t_v. */
rast_status rast_mat3_rotated_window_to_viewport(const rast_rotated_window *window,
                                                 rast_rect2 viewport, rast_mat3 *out);

/* ---- circular windows (tutorial 6) ---- */

/* The square the circle is inscribed in, (cx - r, cy - r) to
 * (cx + r, cy + r); all zero (invalid) when r is not positive. */
rast_rect2 rast_circle2_bounding_square(rast_circle2 c);
/* Centre onto centre, radius onto radius: the bounding squares' map. */
rast_status rast_mat3_circle_window_to_viewport(rast_circle2 window, rast_circle2 viewport,
                                                rast_mat3 *out);

/* An ellipse with its axes along x and y: centre (cx, cy), semi-axes
 * rx, ry > 0. A circle of NDC becomes one on a device whose two axes are
 * scaled differently (a viewport that is not square). */
typedef struct rast_ellipse2 {
    double cx, cy, rx, ry;
} rast_ellipse2;

rast_ellipse2 rast_ellipse2_make(double cx, double cy, double rx, double ry);

/* Inclusive: a point on the curve is inside. With dx = x - cx and
 * dy = y - cy the test is dx^2 + dy^2 <= r^2 when rx = ry = r (the
 * circle's own form, exact for exact inputs), else
 * dx^2 ry^2 + dy^2 rx^2 <= rx^2 ry^2. NaN anywhere is outside. */
bool rast_ellipse2_contains(rast_ellipse2 e, rast_vec2 p);

/* ---- device coordinates (tutorials 3 and 5) ---- */

/* The workstation transformation: the NDC unit square onto the device. */
rast_status rast_mat3_workstation(rast_rect2 device, rast_mat3 *out);
/* The complete viewing transformation in two stages: the normalisation
 * (window onto ndc_viewport), then the workstation stage (ndc_window, a part of
 * NDC, onto device_viewport). */
rast_status rast_mat3_viewing_complete(rast_rect2 window, rast_rect2 ndc_viewport,
                                       rast_rect2 ndc_window, rast_rect2 device_viewport,
                                       rast_mat3 *out);

#pragma GCC visibility pop

#endif
