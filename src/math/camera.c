/* The camera's change of coordinates, world -> eye (see rast/transform.h). */
#include "rast/transform.h"

#include "math/transform_internal.h"

/* |f̂ x ûp| below this means up is (numerically) along the view direction:
 * about 6e-8 degrees between them. */
#define LOOK_AT_PARALLEL_SIN 1e-9

rast_status rast_mat4_look_at(rast_vec3 eye, rast_vec3 at, rast_vec3 up, rast_mat4 *out)
{
    if (!rast_vec3_is_finite(eye) || !rast_vec3_is_finite(at)) {
        return RAST_EDEGENERATE;
    }
    rast_vec3 f, upn, right;
    if (rast_vec3_normalize(rast_vec3_sub(at, eye), &f) != RAST_OK ||
        rast_vec3_normalize(up, &upn) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    rast_vec3 side = rast_vec3_cross(f, upn);
    if (rast_vec3_length(side) < LOOK_AT_PARALLEL_SIN ||
        rast_vec3_normalize(side, &right) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    /* x right, y up, z backward: a right-handed frame in which the eye looks
     * down -z. */
    rast_vec3 cam_up = rast_vec3_cross(right, f);
    rast_vec3 back = rast_vec3_neg(f);

    /* Row vectors: an eye coordinate is (P - eye) . axis, so each axis is a
     * column of the rotation; T_-eye in front puts -eye . axis in the
     * bottom row. */
    rast_vec3 axes[3] = {right, cam_up, back};
    rast_mat4 m = rast_mat4_identity();
    for (int j = 0; j < 3; j++) {
        m.m[0][j] = axes[j].x;
        m.m[1][j] = axes[j].y;
        m.m[2][j] = axes[j].z;
        m.m[3][j] = -rast_vec3_dot(eye, axes[j]);
    }
    return rast_store_finite_(m, out);
}
