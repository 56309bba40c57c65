/* Polar form, powers and square roots of quaternions (notes §5.5, ch.5
 * tutorials 4-5): see rast/quaternion.h. */
#include "rast/quaternion.h"

#include <math.h>

/* The polar form with θ in radians. θ = atan2(|V(a)|, S(a)) lies in [0, π]
 * and is accurate near 0 and π, where acos(S(a)/r) is not. */
static rast_status polar_rad(rast_quat a, double *r, double *theta, rast_vec3 *axis)
{
    if (!rast_quat_is_finite(a)) {
        return RAST_EDEGENERATE;
    }
    double n = rast_quat_norm(a);
    if (n == 0.0 || !isfinite(n)) {
        return RAST_EDEGENERATE;
    }
    rast_vec3 v = rast_quat_vector(a);
    double len = rast_vec3_length(v);
    *r = n;
    *theta = atan2(len, a.w);
    /* A real quaternion has no direction of its own: take I = i. */
    *axis = len > 0.0 ? rast_vec3_scale(v, 1.0 / len) : rast_vec3_make(1.0, 0.0, 0.0);
    return RAST_OK;
}

/* r(cos θ + I sin θ) for a unit I. */
static rast_quat from_polar_rad(double r, double theta, rast_vec3 axis)
{
    double s = r * sin(theta);
    return rast_quat_make(r * cos(theta), axis.x * s, axis.y * s, axis.z * s);
}

rast_quat_polar rast_quat_polar_make(double r, double half_angle_deg, rast_vec3 axis)
{
    rast_quat_polar p = {r, half_angle_deg, axis};
    return p;
}

rast_quat_polar_rad rast_quat_polar_rad_make(double r, double half_angle_rad, rast_vec3 axis)
{
    rast_quat_polar_rad p = {r, half_angle_rad, axis};
    return p;
}

/* The polar form at the API: the angle in degrees. */
static rast_quat_polar polar_deg(double r, double theta_rad, rast_vec3 axis)
{
    return rast_quat_polar_make(r, rast_rad_to_deg(theta_rad), axis);
}

rast_status rast_quat_to_polar_rad(rast_quat a, rast_quat_polar_rad *out)
{
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = polar_rad(a, &r, &theta, &axis);
    if (s == RAST_OK) {
        *out = rast_quat_polar_rad_make(r, theta, axis);
    }
    return s;
}

rast_status rast_quat_to_polar(rast_quat a, rast_quat_polar *out)
{
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = polar_rad(a, &r, &theta, &axis);
    if (s == RAST_OK) {
        *out = polar_deg(r, theta, axis);
    }
    return s;
}

rast_status rast_quat_from_polar_rad(rast_quat_polar_rad polar, rast_quat *out)
{
    rast_vec3 axis;
    if (!isfinite(polar.r) || !isfinite(polar.half_angle_rad) ||
        rast_vec3_normalize(polar.axis, &axis) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    *out = from_polar_rad(polar.r, polar.half_angle_rad, axis);
    return RAST_OK;
}

rast_status rast_quat_from_polar(rast_quat_polar polar, rast_quat *out)
{
    if (!isfinite(polar.half_angle_deg)) {
        return RAST_EDEGENERATE;
    }
    return rast_quat_from_polar_rad(
        rast_quat_polar_rad_make(polar.r, rast_deg_to_rad(polar.half_angle_deg), polar.axis), out);
}

/* de Moivre in radians: r^n and nθ, with the I of a. */
static rast_status pow_polar_rad(rast_quat a, int n, double *r, double *theta, rast_vec3 *axis)
{
    double r1 = 0.0, t1 = 0.0;
    rast_status s = polar_rad(a, &r1, &t1, axis);
    if (s != RAST_OK) {
        return s;
    }
    double rn = pow(r1, (double)n);
    if (!isfinite(rn)) {
        return RAST_EDEGENERATE; /* overflow */
    }
    *r = rn;
    *theta = (double)n * t1;
    return RAST_OK;
}

rast_status rast_quat_pow_polar_rad(rast_quat a, int n, rast_quat_polar_rad *out)
{
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = pow_polar_rad(a, n, &r, &theta, &axis);
    if (s == RAST_OK) {
        *out = rast_quat_polar_rad_make(r, theta, axis);
    }
    return s;
}

rast_status rast_quat_pow_polar(rast_quat a, int n, rast_quat_polar *out)
{
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = pow_polar_rad(a, n, &r, &theta, &axis);
    if (s == RAST_OK) {
        *out = polar_deg(r, theta, axis);
    }
    return s;
}

rast_status rast_quat_pow(rast_quat a, int n, rast_quat *out)
{
    if (!rast_quat_is_finite(a)) {
        return RAST_EDEGENERATE;
    }
    if (n == 0) {
        *out = rast_quat_real(1.0);
        return RAST_OK;
    }
    if (rast_quat_norm2(a) == 0.0) {
        if (n < 0) {
            return RAST_EDEGENERATE; /* 0⁻¹ does not exist */
        }
        *out = rast_quat_real(0.0);
        return RAST_OK;
    }
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = pow_polar_rad(a, n, &r, &theta, &axis);
    if (s != RAST_OK) {
        return s;
    }
    *out = from_polar_rad(r, theta, axis);
    return RAST_OK;
}

rast_status rast_quat_sqrt(rast_quat a, rast_quat roots[2])
{
    if (!rast_quat_is_finite(a)) {
        return RAST_EDEGENERATE;
    }
    if (rast_quat_norm2(a) == 0.0) {
        roots[0] = rast_quat_real(0.0);
        roots[1] = rast_quat_real(0.0);
        return RAST_OK;
    }
    double r = 0.0, theta = 0.0;
    rast_vec3 axis;
    rast_status s = polar_rad(a, &r, &theta, &axis);
    if (s != RAST_OK) {
        return s;
    }
    /* (√r (cos θ/2 + I sin θ/2))² = r (cos θ + I sin θ) by de Moivre; θ/2 is
     * in [0, π/2], so this root has the non-negative scalar part. */
    roots[0] = from_polar_rad(sqrt(r), theta / 2.0, axis);
    roots[1] = rast_quat_neg(roots[0]);
    return RAST_OK;
}
