/* Rotation by quaternions (notes §6.1-§6.2): see rast/quaternion.h. */
#include "rast/quaternion.h"

#include <math.h>

rast_status rast_quat_from_axis_angle_rad(rast_vec3 axis, double angle_rad, rast_quat *out)
{
    rast_vec3 u;
    if (!isfinite(angle_rad) || rast_vec3_normalize(axis, &u) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    /* q = cos θ + I sin θ turns by 2θ, so θ is half the wanted angle. */
    double half = angle_rad / 2.0;
    double s = sin(half);
    *out = rast_quat_make(cos(half), u.x * s, u.y * s, u.z * s);
    return RAST_OK;
}

rast_status rast_quat_from_axis_angle(rast_vec3 axis, double angle_deg, rast_quat *out)
{
    return rast_quat_from_axis_angle_rad(axis, rast_deg_to_rad(angle_deg), out);
}

rast_status rast_quat_to_axis_angle_rad(rast_quat q, rast_vec3 *axis, double *angle_rad)
{
    rast_quat u;
    if (rast_quat_normalize(q, &u) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    /* -q is the same rotation; with S(q) >= 0 the half angle θ is at most
     * 90°, so the turn 2θ is at most 180°. */
    if (u.w < 0.0) {
        u = rast_quat_neg(u);
    }
    rast_vec3 v = rast_quat_vector(u);
    double len = rast_vec3_length(v);
    *angle_rad = 2.0 * atan2(len, u.w);
    *axis = len > 0.0 ? rast_vec3_scale(v, 1.0 / len) : rast_vec3_make(1.0, 0.0, 0.0);
    return RAST_OK;
}

rast_status rast_quat_to_axis_angle(rast_quat q, rast_vec3 *axis, double *angle_deg)
{
    double rad = 0.0;
    rast_status s = rast_quat_to_axis_angle_rad(q, axis, &rad);
    if (s == RAST_OK) {
        *angle_deg = rast_rad_to_deg(rad);
    }
    return s;
}

rast_status rast_quat_rotate_point(rast_quat q, rast_vec3 p, rast_vec3 *out)
{
    rast_quat inv;
    if (!rast_vec3_is_finite(p) || rast_quat_inverse(q, &inv) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    /* q p q⁻¹ is always pure (notes §6.1); its scalar part is rounding only. */
    rast_quat image = rast_quat_mul(rast_quat_mul(q, rast_quat_pure(p)), inv);
    *out = rast_quat_vector(image);
    return RAST_OK;
}

rast_status rast_quat_rotate_point_through(rast_quat q, rast_vec3 p, rast_vec3 axis_point,
                                           rast_vec3 *out)
{
    if (!rast_vec3_is_finite(axis_point)) {
        return RAST_EDEGENERATE;
    }
    /* Translate the axis to the origin, rotate, translate back. */
    rast_vec3 turned;
    rast_status s = rast_quat_rotate_point(q, rast_vec3_sub(p, axis_point), &turned);
    if (s != RAST_OK) {
        return s;
    }
    *out = rast_vec3_add(turned, axis_point);
    return RAST_OK;
}

rast_quat rast_quat_compose(rast_quat q1, rast_quat q2)
{
    /* q2 (q1 p q1⁻¹) q2⁻¹ = (q2 q1) p (q2 q1)⁻¹ (notes §6.2). */
    return rast_quat_mul(q2, q1);
}
