/* Rotations: the canonical R_x, R_y, R_z of notes §2.4, the tilt of §2.5,
 * R_{θ,v} about any axis (§2.6, derived in A.1), about an axis through a
 * point, and the direct 3x3 form of A.2 (see rast/transform.h). */
#include "rast/transform.h"

#include "math/transform_internal.h"

#include <math.h>

void rast_sincos_deg_(double angle_deg, double *s, double *c)
{
    double r = fmod(angle_deg, 360.0); /* exact, in (-360, 360) */
    if (r < 0.0) {
        r += 360.0;
    }
    if (r == 0.0 || r == 90.0 || r == 180.0 || r == 270.0) {
        static const double exact_s[4] = {0.0, 1.0, 0.0, -1.0};
        static const double exact_c[4] = {1.0, 0.0, -1.0, 0.0};
        int q = (int)(r / 90.0);
        *s = exact_s[q];
        *c = exact_c[q];
        return;
    }
    double rad = rast_deg_to_rad(angle_deg);
    *s = sin(rad);
    *c = cos(rad);
}

/* ---- §2.4: the canonical rotations, exactly as the notes print them ---- */

static rast_mat4 rotate_x_sc(double s, double c)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[1][1] = c;
    m.m[1][2] = s;
    m.m[2][1] = -s;
    m.m[2][2] = c;
    return m;
}

static rast_mat4 rotate_y_sc(double s, double c)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = c;
    m.m[0][2] = -s;
    m.m[2][0] = s;
    m.m[2][2] = c;
    return m;
}

static rast_mat4 rotate_z_sc(double s, double c)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = c;
    m.m[0][1] = s;
    m.m[1][0] = -s;
    m.m[1][1] = c;
    return m;
}

rast_mat4 rast_mat4_rotate_x(double angle_deg)
{
    double s, c;
    rast_sincos_deg_(angle_deg, &s, &c);
    return rotate_x_sc(s, c);
}

rast_mat4 rast_mat4_rotate_y(double angle_deg)
{
    double s, c;
    rast_sincos_deg_(angle_deg, &s, &c);
    return rotate_y_sc(s, c);
}

rast_mat4 rast_mat4_rotate_z(double angle_deg)
{
    double s, c;
    rast_sincos_deg_(angle_deg, &s, &c);
    return rotate_z_sc(s, c);
}

rast_mat4 rast_mat4_rotate_x_rad(double angle_rad)
{
    return rotate_x_sc(sin(angle_rad), cos(angle_rad));
}

rast_mat4 rast_mat4_rotate_y_rad(double angle_rad)
{
    return rotate_y_sc(sin(angle_rad), cos(angle_rad));
}

rast_mat4 rast_mat4_rotate_z_rad(double angle_rad)
{
    return rotate_z_sc(sin(angle_rad), cos(angle_rad));
}

/* ---- §2.5: the tilt ---- */

rast_mat4 rast_mat4_tilt(double x_angle_deg, double y_angle_deg)
{
    return rast_mat4_mul(rast_mat4_rotate_x(x_angle_deg), rast_mat4_rotate_y(y_angle_deg));
}

rast_mat4 rast_mat4_tilt_rad(double x_angle_rad, double y_angle_rad)
{
    return rast_mat4_mul(rast_mat4_rotate_x_rad(x_angle_rad), rast_mat4_rotate_y_rad(y_angle_rad));
}

/* ---- §2.6 / A.1: R_{θ,v} ---- */

rast_mat3 rast_rotation_block_(rast_vec3 v, double s, double c)
{
    /* The boxed matrix of §2.6, row by row; k = 1 - cos θ. */
    double a = v.x, b = v.y, g = v.z, k = 1.0 - c;
    return rast_mat3_make(a * a * k + c, a * b * k + g * s, a * g * k - b * s, /* row 1 */
                          a * b * k - g * s, b * b * k + c, b * g * k + a * s, /* row 2 */
                          a * g * k + b * s, b * g * k - a * s, g * g * k + c /* row 3 */);
}

/* Validate the axis and angle, then build the 3x3 block from sin/cos. */
static rast_status rotation_sc(rast_vec3 axis, double s, double c, rast_mat3 *out)
{
    rast_vec3 unit;
    if (rast_vec3_normalize(axis, &unit) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    if (!isfinite(s) || !isfinite(c)) {
        return RAST_EINVAL;
    }
    *out = rast_rotation_block_(unit, s, c);
    return RAST_OK;
}

rast_status rast_mat3_rotate_axis(rast_vec3 axis, double angle_deg, rast_mat3 *out)
{
    double s, c;
    if (!isfinite(angle_deg)) {
        return rast_vec3_is_finite(axis) ? RAST_EINVAL : RAST_EDEGENERATE;
    }
    rast_sincos_deg_(angle_deg, &s, &c);
    return rotation_sc(axis, s, c, out);
}

rast_status rast_mat3_rotate_axis_rad(rast_vec3 axis, double angle_rad, rast_mat3 *out)
{
    if (!isfinite(angle_rad)) {
        return rast_vec3_is_finite(axis) ? RAST_EINVAL : RAST_EDEGENERATE;
    }
    return rotation_sc(axis, sin(angle_rad), cos(angle_rad), out);
}

rast_status rast_mat4_rotate_axis(rast_vec3 axis, double angle_deg, rast_mat4 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis(axis, angle_deg, &r);
    if (st == RAST_OK) {
        *out = rast_mat4_from_mat3(r);
    }
    return st;
}

rast_status rast_mat4_rotate_axis_rad(rast_vec3 axis, double angle_rad, rast_mat4 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis_rad(axis, angle_rad, &r);
    if (st == RAST_OK) {
        *out = rast_mat4_from_mat3(r);
    }
    return st;
}

/* ---- §2.6 example (ii): about an axis through a point ---- */

/* T_-p . R . T_p for a pure rotation block r. */
static rast_status conjugate_by_translation(rast_mat3 r, rast_vec3 point, rast_mat4 *out)
{
    if (!rast_vec3_is_finite(point)) {
        return RAST_EINVAL;
    }
    rast_mat4 m = rast_mat4_mul(rast_mat4_translate(rast_vec3_neg(point)), rast_mat4_from_mat3(r));
    return rast_store_finite_(rast_then_translate_(m, point), out);
}

rast_status rast_mat4_rotate_axis_through(rast_vec3 axis, rast_vec3 axis_point, double angle_deg,
                                          rast_mat4 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis(axis, angle_deg, &r);
    return st != RAST_OK ? st : conjugate_by_translation(r, axis_point, out);
}

rast_status rast_mat4_rotate_axis_through_rad(rast_vec3 axis, rast_vec3 axis_point,
                                              double angle_rad, rast_mat4 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis_rad(axis, angle_rad, &r);
    return st != RAST_OK ? st : conjugate_by_translation(r, axis_point, out);
}

/* ---- A.2: one point, no homogeneous coordinates ---- */

/* p' = (p - c) . R + c. A.2 writes the column form R^T (p - c) + c; with
 * the row-vector block of §2.6 that is the row product below. */
static rast_status rotate_point_with(rast_mat3 r, rast_vec3 p, rast_vec3 point, rast_vec3 *out)
{
    if (!rast_vec3_is_finite(p) || !rast_vec3_is_finite(point)) {
        return RAST_EINVAL;
    }
    rast_vec3 moved = rast_vec3_add(rast_vec3_mul_mat3(rast_vec3_sub(p, point), r), point);
    return rast_store_finite_vec3_(moved, out);
}

rast_status rast_vec3_rotate_axis_through(rast_vec3 p, rast_vec3 axis, rast_vec3 axis_point,
                                          double angle_deg, rast_vec3 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis(axis, angle_deg, &r);
    return st != RAST_OK ? st : rotate_point_with(r, p, axis_point, out);
}

rast_status rast_vec3_rotate_axis_through_rad(rast_vec3 p, rast_vec3 axis, rast_vec3 axis_point,
                                              double angle_rad, rast_vec3 *out)
{
    rast_mat3 r;
    rast_status st = rast_mat3_rotate_axis_rad(axis, angle_rad, &r);
    return st != RAST_OK ? st : rotate_point_with(r, p, axis_point, out);
}

/* ---- chapter 2 tutorial 13: a body turning at angular speed ω ---- */

rast_status rast_mat4_rigid_rotation(rast_vec3 axis, double omega_deg_per_s, double t_s,
                                     rast_mat4 *out)
{
    return rast_mat4_rotate_axis(axis, omega_deg_per_s * t_s, out);
}

rast_status rast_mat4_rigid_rotation_rad(rast_vec3 axis, double omega_rad_per_s, double t_s,
                                         rast_mat4 *out)
{
    return rast_mat4_rotate_axis_rad(axis, omega_rad_per_s * t_s, out);
}
