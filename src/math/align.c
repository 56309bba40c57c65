/* The alignment transform of chapter 2 tutorial 10 (see rast/transform.h). */
#include "rast/transform.h"

#include "math/transform_internal.h"

#include <math.h>

/* Below this |v̂ x û| the two directions count as parallel or opposite: the
 * angle is then within 1e-12 rad of 0 or 180°, and the axis v̂ x û too short
 * to trust. */
#define ALIGN_PARALLEL_SIN 1e-12

rast_vec3 rast_unit_perpendicular_(rast_vec3 v)
{
    double ax = fabs(v.x), ay = fabs(v.y), az = fabs(v.z);
    rast_vec3 e = rast_vec3_make(0, 0, 1);
    if (ax <= ay && ax <= az) {
        e = rast_vec3_make(1, 0, 0);
    } else if (ay <= az) {
        e = rast_vec3_make(0, 1, 0);
    }
    rast_vec3 w = rast_vec3_cross(v, e);
    return rast_vec3_scale(w, 1.0 / rast_vec3_length(w));
}

rast_status rast_mat4_align(rast_vec3 v, rast_vec3 u, rast_mat4 *out)
{
    rast_vec3 vh, uh;
    if (rast_vec3_normalize(v, &vh) != RAST_OK || rast_vec3_normalize(u, &uh) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    /* The tutorial's recipe: axis v x u, angle between v and u. atan2 of
     * |v̂ x û| and v̂ . û keeps the angle accurate at both ends. */
    rast_vec3 axis = rast_vec3_cross(vh, uh);
    double s = rast_vec3_length(axis);
    double c = rast_vec3_dot(vh, uh);
    if (s < ALIGN_PARALLEL_SIN) {
        if (c > 0.0) {
            *out = rast_mat4_identity();
            return RAST_OK;
        }
        /* Opposite: any half turn about an axis perpendicular to v. */
        *out = rast_mat4_from_mat3(rast_rotation_block_(rast_unit_perpendicular_(vh), 0.0, -1.0));
        return RAST_OK;
    }
    rast_vec3 unit_axis = rast_vec3_scale(axis, 1.0 / s);
    double theta = atan2(s, c);
    *out = rast_mat4_from_mat3(rast_rotation_block_(unit_axis, sin(theta), cos(theta)));
    return RAST_OK;
}
