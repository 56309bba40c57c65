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

/* (c, 1) . T read through the pointer, with rast_vec4_mul_mat4's products
 * and sums in its order (a by-value matrix is a 128-byte copy a vertex). */
static rast_vec4 point_times(rast_vec3 c, const rast_mat4 *t)
{
    const double(*m)[4] = t->m;
    rast_vec4 r;
    r.x = c.x * m[0][0] + c.y * m[1][0] + c.z * m[2][0] + m[3][0];
    r.y = c.x * m[0][1] + c.y * m[1][1] + c.z * m[2][1] + m[3][1];
    r.z = c.x * m[0][2] + c.y * m[1][2] + c.z * m[2][2] + m[3][2];
    r.w = c.x * m[0][3] + c.y * m[1][3] + c.z * m[2][3] + m[3][3];
    return r;
}

rast_status rast_viewport_stage(const rast_clip_vertex *v, const rast_mat4 *t,
                                rast_window_vertex *out)
{
    rast_vec3 cube;
    rast_status st = rast_perspective_divide(v->clip, &cube);
    if (st != RAST_OK) {
        return st;
    }
    rast_vec4 win = point_times(cube, t);
    if (!(win.w != 0.0) || !isfinite(win.x) || !isfinite(win.y) || !isfinite(win.z)) {
        return RAST_EDEGENERATE;
    }
    /* The notes' T keeps w = 1; a general matrix in its place still works.
     * Dividing by 1 changes nothing, so that division is skipped. */
    if (win.w == 1.0) {
        out->x = win.x;
        out->y = win.y;
        out->z = win.z;
    } else {
        out->x = win.x / win.w;
        out->y = win.y / win.w;
        out->z = win.z / win.w;
    }
    out->oow = 1.0 / v->clip.w;
    out->color = v->color;
    return RAST_OK;
}
