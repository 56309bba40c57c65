/*
 * The clipped-volume matrix N(n, f) and the viewport matrix T of notes §3.2.4.
 */
#include "rast/projection.h"

#include "math/transform_internal.h"

#include <math.h>

rast_status rast_mat4_clip_volume(double n, double f, rast_mat4 *out)
{
    /* !(n > 0) also rejects NaN; f <= n covers f = n (a flat frustum). */
    if (!isfinite(n) || !isfinite(f) || !(n > 0.0) || !(f > n)) {
        return RAST_EINVAL;
    }
    rast_mat4 m = {{{0}}};
    m.m[0][0] = 1.0;
    m.m[1][1] = 1.0;
    /* alpha and beta solve -alpha + beta/n = 1 and -alpha + beta/f = -1. */
    m.m[2][2] = (f + n) / (f - n);
    m.m[2][3] = -1.0;
    m.m[3][2] = 2.0 * f * n / (f - n);
    return rast_store_finite_(m, out);
}

rast_mat4 rast_mat4_viewport(double w, double h, double zr, double x0, double y0)
{
    /* scale(w/2, h/2, ZR/2) . translate(X0, Y0, ZR/2), multiplied out. */
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = 0.5 * w;
    m.m[1][1] = 0.5 * h;
    m.m[2][2] = 0.5 * zr;
    m.m[3][0] = x0;
    m.m[3][1] = y0;
    m.m[3][2] = 0.5 * zr;
    return m;
}

bool rast_clip_cube_contains(rast_vec3 p)
{
    /* Written so that NaN fails every comparison and gives false. */
    return fabs(p.x) <= 1.0 && fabs(p.y) <= 1.0 && fabs(p.z) <= 1.0;
}
