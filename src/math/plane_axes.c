/*
 * The axes of a view plane (rast/projection.h): the frame in which a camera
 * of chapter 3 draws the image a projection leaves on the plane.
 */
#include "rast/projection.h"

#include "math/transform_internal.h"

#include <math.h>

/* |n x y| below this means the normal runs along the y axis: the plane is
 * horizontal, and the image's up is taken from -z instead. */
#define PLANE_AXES_VERTICAL_SIN 1e-9

rast_status rast_plane_axes(rast_plane plane, rast_vec3 *right, rast_vec3 *up, rast_vec3 *normal)
{
    if (!rast_plane_is_finite_(plane)) {
        return RAST_EINVAL;
    }
    rast_vec3 n;
    if (!rast_plane_has_normal_(plane) ||
        rast_vec3_normalize(rast_vec3_make(plane.a, plane.b, plane.c), &n) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    rast_vec3 ref = rast_vec3_make(0.0, 1.0, 0.0);
    if (rast_vec3_length(rast_vec3_cross(ref, n)) < PLANE_AXES_VERTICAL_SIN) {
        ref = rast_vec3_make(0.0, 0.0, -1.0);
    }
    rast_vec3 r;
    if (rast_vec3_normalize(rast_vec3_cross(ref, n), &r) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    *right = r;
    *up = rast_vec3_cross(n, r);
    *normal = n;
    return RAST_OK;
}
