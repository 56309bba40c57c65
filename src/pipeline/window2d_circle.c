/*
 * Tutorial 6's circular window (notes §1.2, ch. 1 tutorial 6;
 * docs/pipeline.md "2D scenes"). The viewing transformation maps the window
 * circle's bounding square onto the viewport circle's, and the geometry is
 * clipped against that square as for any axis-aligned window (window2d_clip.c),
 * which is also what GL's glOrtho does. Neither renderer can clip a
 * primitive to a circle, so the circle is applied per pixel once every
 * object is drawn: a pixel whose centre lies outside the viewport circle (as
 * the scene's viewport shows it, in window coordinates) gets the background
 * colour and the cleared depth back, as if no fragment had reached it.
 */
#include "rast/window2d.h"

#include "pipeline/color.h"
#include "pipeline/depth.h"
#include "pipeline/stages.h"
#include "pipeline/window2d_circle.h"

#include <string.h>

bool rast_window2d_circle_pixels(const rast_scene *scene, rast_ellipse2 *out)
{
    const rast_camera *cam = &scene->camera;
    if (cam->projection != RAST_PROJECT_WINDOW2D || !cam->view2d.circular) {
        return false;
    }
    /* NDC (0..1 across the scene's viewport) to window coordinates. */
    const rast_viewport *vp = &scene->viewport;
    const rast_circle2 *c = &cam->view2d.circle_viewport;
    double left = vp->x0 - vp->w / 2.0, bottom = vp->y0 - vp->h / 2.0;
    out->cx = left + vp->w * c->cx;
    out->cy = bottom + vp->h * c->cy;
    out->rx = vp->w * c->r;
    out->ry = vp->h * c->r;
    return true;
}

void rast_window2d_mask(const rast_scene *scene, rast_framebuffer *fb)
{
    rast_ellipse2 e;
    if (!rast_window2d_circle_pixels(scene, &e)) {
        return;
    }
    uint8_t background[4];
    rast_color_to_rgba8(scene->background, background);
    for (int y = 0; y < fb->height; y++) {
        for (int x = 0; x < fb->width; x++) {
            if (rast_ellipse2_contains(e, rast_vec2_make(x + 0.5, y + 0.5))) {
                continue;
            }
            size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
            memcpy(fb->rgba + 4 * i, background, 4);
            fb->depth[i] = RAST_DEPTH_CLEAR;
        }
    }
}

static const char *num(double v, char *buf)
{
    return rast_trace_number(v, buf, 32);
}

static void say_circle(FILE *f, const char *what, const rast_circle2 *c)
{
    char a[32], b[32], r[32];
    fprintf(f, "%s centre (%s, %s) radius %s", what, num(c->cx, a), num(c->cy, b), num(c->r, r));
}

/* The rule as the mask applies it, with this scene's numbers. */
static void say_rule(FILE *f, const rast_ellipse2 *e)
{
    char x[32], y[32], rx[32], ry[32];
    num(e->cx, x);
    num(e->cy, y);
    num(e->rx, rx);
    num(e->ry, ry);
    if (e->rx == e->ry) {
        fprintf(f, "(X - %s)^2 + (Y - %s)^2 <= %s^2", x, y, rx);
    } else {
        fprintf(f,
                "((X - %s)/%s)^2 + ((Y - %s)/%s)^2 <= 1 (the scene's viewport is not square, "
                "so the circle shows as an ellipse)",
                x, rx, y, ry);
    }
}

void rast_window2d_circle_trace(FILE *f, const rast_scene *scene)
{
    rast_ellipse2 e;
    if (f == NULL || !rast_window2d_circle_pixels(scene, &e)) {
        return;
    }
    const rast_window2d *w = &scene->camera.view2d;
    fprintf(f, "circular window (tutorial 6): ");
    say_circle(f, "the circle", &w->circle_window);
    say_circle(f, " onto the circle", &w->circle_viewport);
    fprintf(f, " of NDC, through their bounding squares (S = %g / %g on both axes)\n",
            w->circle_viewport.r, w->circle_window.r);
    fprintf(f, "  each primitive is clipped against the window's square below; then, per pixel, "
               "a pixel is kept when its centre (X, Y) = (x + 1/2, y + 1/2) in window "
               "coordinates has ");
    say_rule(f, &e);
    fprintf(f, " (a centre on the circle is kept); every other pixel is the background\n");
}

static bool in_window_circle(const rast_window2d *w, rast_vec2 world)
{
    const rast_circle2 *c = &w->circle_window;
    return rast_ellipse2_contains(rast_ellipse2_make(c->cx, c->cy, c->r, c->r), world);
}

const char *rast_window2d_circle_fate(const rast_window2d *w, rast_vec2 world)
{
    return in_window_circle(w, world) ? "" : " (outside the circle: the mask hides it)";
}

const char *rast_window2d_point_says(const rast_window2d *w, rast_vec2 world, bool in_frame)
{
    if (!w->circular) {
        return in_frame ? "inside the window" : "outside the window";
    }
    if (in_window_circle(w, world)) {
        return "inside the circle";
    }
    return in_frame ? "outside the circle, inside its square" : "outside the circle and its square";
}
