/*
 * The stage pictures drawn straight from a framebuffer (rast/stages.h): the
 * z-buffer as distance from the eye, and the viewport's outline.
 */
#include "rast/stages.h"

#include "pipeline/depth.h"
#include "pipeline/stages.h"

#include <math.h>
#include <string.h>

/* Eye z on the view axis (x = y = 0) that the projection P = S_fov . N
 * sends to cube depth zc: with row vectors, (0, 0, z, 1) . P has
 * z' = (z P22 + P32) / (z P23 + P33), so z = (zc P33 - P32) / (P22 - zc P23). */
static double eye_z(const rast_mat4 *p, double zc)
{
    return (zc * p->m[3][3] - p->m[3][2]) / (p->m[2][2] - zc * p->m[2][3]);
}

rast_status rast_stage_depth_image(const rast_scene *scene, const rast_framebuffer *fb,
                                   uint8_t *rgba, rast_error *err)
{
    size_t pixels = (size_t)fb->width * (size_t)fb->height;
    memset(rgba, 0, 4 * pixels);
    for (size_t i = 0; i < pixels; i++) {
        rgba[4 * i + 3] = 255;
    }
    if (scene->object_count == 0) {
        return RAST_OK;
    }
    rast_object_matrices mats;
    rast_status st = rast_object_matrices_of(scene, 0, &mats, err);
    if (st != RAST_OK) {
        return st;
    }
    rast_mat4 p = rast_mat4_mul(mats.fov, mats.n);
    double zr = scene->viewport.zr;
    /* The near plane is at z' = +1 (notes' N), the far one at z' = -1. */
    double near = -eye_z(&p, 1.0), far = -eye_z(&p, -1.0);
    if (!isfinite(near) || !isfinite(far) || far == near) {
        return rast_error_set(err, RAST_EDEGENERATE,
                              "error: the camera's depth cannot be turned back into distances");
    }
    for (size_t i = 0; i < pixels; i++) {
        uint32_t d = fb->depth[i];
        if (d == RAST_DEPTH_CLEAR) {
            continue; /* nothing drawn: as far as the buffer goes */
        }
        /* T's z back to the cube's: z' = 2 z / ZR - 1. */
        double zc = 2.0 * (double)d / (zr <= RAST_DEPTH_GL_RANGE ? RAST_DEPTH_GL_RANGE : zr) - 1.0;
        double dist = -eye_z(&p, zc);
        double bright = (far - dist) / (far - near);
        bright = bright > 1.0 ? 1.0 : bright > 0.0 ? bright : 0.0;
        uint8_t g = (uint8_t)lround(bright * 255.0);
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = g;
    }
    return RAST_OK;
}

static void put_pixel(rast_framebuffer *fb, long x, long y, const uint8_t colour[4])
{
    if (x >= 0 && y >= 0 && x < fb->width && y < fb->height) {
        memcpy(fb->rgba + 4 * ((size_t)y * (size_t)fb->width + (size_t)x), colour, 4);
    }
}

void rast_stage_viewport_outline(const rast_scene *scene, rast_framebuffer *fb,
                                 const uint8_t colour[4])
{
    const rast_viewport *vp = &scene->viewport;
    /* The first and last pixel whose centres lie inside the viewport. */
    long x0 = lround(ceil(vp->x0 - vp->w / 2 - 0.5)), x1 = lround(floor(vp->x0 + vp->w / 2 - 0.5));
    long y0 = lround(ceil(vp->y0 - vp->h / 2 - 0.5)), y1 = lround(floor(vp->y0 + vp->h / 2 - 0.5));
    /* Only the part in the image is visited (a viewport may reach far
     * beyond it). */
    long xa = x0 > 0 ? x0 : 0, xb = x1 < fb->width - 1 ? x1 : fb->width - 1;
    long ya = y0 > 0 ? y0 : 0, yb = y1 < fb->height - 1 ? y1 : fb->height - 1;
    for (long x = xa; x <= xb; x++) {
        put_pixel(fb, x, y0, colour);
        put_pixel(fb, x, y1, colour);
    }
    for (long y = ya; y <= yb; y++) {
        put_pixel(fb, x0, y, colour);
        put_pixel(fb, x1, y, colour);
    }
}
