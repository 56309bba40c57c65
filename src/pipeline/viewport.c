/*
 * The perspective divide and the viewport matrix T (notes §3.2.4).
 *
 * A clip vertex (x, y, z, w) inside the volume has w > 0; dividing by w puts
 * it in the cube |x|, |y|, |z| <= 1, and (x/w, y/w, z/w, 1) . T scales by
 * (w/2, h/2, ZR/2) and translates by (X0, Y0, ZR/2): window pixels with y up
 * and the origin at the lower left, z in [0, ZR]. GL computes the same with
 * glViewport(X0 - w/2, Y0 - h/2, w, h) and glDepthRange(0, 1) scaled by ZR
 * (Mesa: x * (1/w) * scale + translate, draw_cliptest_tmp.h).
 *
 * The clipper only lets through vertices with w > 0; the checks here make
 * sure no other vertex is ever divided.
 */
#include "pipeline/stages.h"

#include <math.h>

rast_status rast_perspective_divide(rast_vec4 clip, rast_vec3 *cube)
{
    if (!(clip.w > 0.0) || !isfinite(clip.w)) {
        return RAST_EDEGENERATE;
    }
    rast_vec3 c = {clip.x / clip.w, clip.y / clip.w, clip.z / clip.w};
    if (!rast_vec3_is_finite(c)) {
        return RAST_EDEGENERATE;
    }
    *cube = c;
    return RAST_OK;
}

rast_status rast_viewport_stage(const rast_clip_vertex *v, const rast_mat4 *t,
                                rast_window_vertex *out)
{
    rast_vec3 cube;
    rast_status st = rast_perspective_divide(v->clip, &cube);
    if (st != RAST_OK) {
        return st;
    }
    rast_vec4 win = rast_vec4_mul_mat4(rast_vec4_point(cube), *t);
    if (!(win.w != 0.0) || !isfinite(win.x) || !isfinite(win.y) || !isfinite(win.z)) {
        return RAST_EDEGENERATE;
    }
    /* The notes' T keeps w = 1; a general matrix in its place still works. */
    out->x = win.x / win.w;
    out->y = win.y / win.w;
    out->z = win.z / win.w;
    out->oow = 1.0 / v->clip.w;
    out->color = v->color;
    return RAST_OK;
}
