/*
 * Lines of width 1, as llvmpipe draws them (src/gallium/drivers/llvmpipe/
 * lp_setup_line.c, try_setup_line, the non-rectangular path GL uses when
 * neither multisampling nor line smoothing is on).
 *
 * llvmpipe turns a line into a quad one pixel thick across its minor axis
 * (an x-major line becomes a parallelogram with vertical ends, y +- 1/2) and
 * moves each end along the major axis to approximate GL's "diamond exit"
 * rule: a pixel is drawn when the line leaves the diamond |dx| + |dy| < 1/2
 * around its centre, so that the last pixel of a line is not drawn and lines
 * joined end to end share no pixel. The tests decide, for each end, whether
 * that end's pixel must be drawn and shift the end by up to half a pixel.
 * The quad then goes through the same edge functions as triangles.
 *
 * The rules are written in llvmpipe's own window coordinates, y down from
 * the top of the framebuffer (OSMesa renders upside down and flips on read),
 * because they are not symmetric under a flip of y; the quad's corners are
 * then mapped back to our y-up coordinates exactly (rows r <-> H - 1 - r).
 * Its coordinates are snapped with util_iround, which rounds halves away
 * from zero, unlike the triangle path.
 *
 * Attributes follow llvmpipe's "preferred wide-lines formula": they vary
 * only along the major axis, at the rate (a1 - a2) / (x1 - x2) of an x-major
 * line (or y for a y-major one).
 */
#include "pipeline/stages.h"

#include "pipeline/color.h"

#include <math.h>

/* llvmpipe's subpixel_snap(v) in lp_setup_line.c: util_iround(256 v), which
 * on x86-64 is (int)(v + 0.5) for v >= 0 and (int)(v - 0.5) below. */
static int64_t snap_away(double v)
{
    return (int64_t)round(v * RAST_SUBPIXEL_ONE);
}

/* sign() in lp_setup_line.c: true for +0 and positive. */
static bool nonneg(double v)
{
    return v >= 0.0;
}

static double fracf_pos(double v)
{
    return v - floor(v);
}

/* An end as llvmpipe sees it: position (y down) and its offset from the
 * centre of its pixel. */
typedef struct line_end {
    double x, y;
    double xdiff, ydiff;
} line_end;

static line_end make_end(double x, double y)
{
    line_end e = {x, y, x - floor(x) - 0.5, y - floor(y) - 0.5};
    return e;
}

typedef struct line_quad {
    int64_t x[4], y[4];
    double info_dx, info_dy; /* the attribute gradient's direction */
} line_quad;

/* An x-major line (|dx| >= |dy|): the diamond tests on x, a quad with
 * vertical ends 1 pixel tall. */
static void x_major(line_end v1, line_end v2, double dx, double dy, line_quad *q)
{
    double dydx = dy / dx;
    double x1diff = v1.xdiff, y1diff = v1.ydiff, x2diff = v2.xdiff, y2diff = v2.ydiff;
    if (y2diff == -0.5 && dy < 0) {
        y2diff = 0.5;
    }
    bool draw_start, draw_end;
    if (fabs(x1diff) + fabs(y1diff) < 0.5) {
        draw_start = true; /* starts inside its pixel's diamond */
    } else if (nonneg(x1diff) == nonneg(-dx)) {
        draw_start = false;
    } else if (nonneg(-y1diff) != nonneg(dy)) {
        draw_start = true;
    } else {
        double yintersect = fracf_pos(v1.y) + x1diff * dydx;
        draw_start = (yintersect < 1.0 && yintersect > 0.0);
    }
    if (fabs(x2diff) + fabs(y2diff) < 0.5) {
        draw_end = false; /* ends inside a diamond: that pixel is not left */
    } else if (nonneg(x2diff) != nonneg(-dx)) {
        draw_end = false;
    } else if (nonneg(-y2diff) == nonneg(dy)) {
        draw_end = true;
    } else {
        double yintersect = fracf_pos(v2.y) + x2diff * dydx;
        draw_end = (yintersect < 1.0 && yintersect > 0.0);
    }
    bool will_draw_start = nonneg(-x1diff) != nonneg(dx);
    bool will_draw_end = (nonneg(x2diff) == nonneg(-dx)) || x2diff == 0;

    q->info_dx *= 1 + dydx * dydx;
    q->info_dy = 0;

    double xo = 0, yo = 0, xo_end = 0, yo_end = 0;
    line_end s1 = v1, s2 = v2;
    if (dx < 0) {
        /* v2 is to the right of v1: walk from v2, and shift the ends. */
        s1 = v2;
        s2 = v1;
        if (will_draw_start != draw_start) {
            xo_end = -x1diff - 0.5;
            yo_end = xo_end * dydx;
        }
        if (will_draw_end != draw_end) {
            xo = -x2diff - 0.5;
            yo = xo * dydx;
        }
    } else {
        if (will_draw_start != draw_start) {
            xo = -x1diff + 0.5;
            yo = xo * dydx;
        }
        if (will_draw_end != draw_end) {
            xo_end = -x2diff + 0.5;
            yo_end = xo_end * dydx;
        }
    }
    const int64_t half = RAST_SUBPIXEL_ONE / 2; /* width 1 */
    q->x[0] = snap_away(s1.x + xo - 0.5);
    q->x[1] = snap_away(s2.x + xo_end - 0.5);
    q->x[2] = q->x[1];
    q->x[3] = q->x[0];
    int64_t y1 = snap_away(s1.y + yo - 0.5), y2 = snap_away(s2.y + yo_end - 0.5);
    q->y[0] = y1 - half;
    q->y[1] = y2 - half;
    q->y[2] = y2 + half;
    q->y[3] = y1 + half;
}

/* A y-major line: the same with the axes' roles exchanged. */
static void y_major(line_end v1, line_end v2, double dx, double dy, line_quad *q)
{
    double dxdy = dx / dy;
    double x1diff = v1.xdiff, y1diff = v1.ydiff, x2diff = v2.xdiff, y2diff = v2.ydiff;
    if (x2diff == -0.5 && dx < 0) {
        x2diff = 0.5;
    }
    bool draw_start, draw_end;
    if (fabs(x1diff) + fabs(y1diff) < 0.5) {
        draw_start = true;
    } else if (nonneg(-y1diff) == nonneg(dy)) {
        draw_start = false;
    } else if (nonneg(x1diff) != nonneg(-dx)) {
        draw_start = true;
    } else {
        double xintersect = fracf_pos(v1.x) + y1diff * dxdy;
        draw_start = (xintersect < 1.0 && xintersect > 0.0);
    }
    if (fabs(x2diff) + fabs(y2diff) < 0.5) {
        draw_end = false;
    } else if (nonneg(-y2diff) != nonneg(dy)) {
        draw_end = false;
    } else if (nonneg(x2diff) == nonneg(-dx)) {
        draw_end = true;
    } else {
        double xintersect = fracf_pos(v2.x) + y2diff * dxdy;
        draw_end = (xintersect < 1.0 && xintersect >= 0.0); /* sic: >= here */
    }
    bool will_draw_start = nonneg(y1diff) == nonneg(dy);
    bool will_draw_end = (nonneg(-y2diff) == nonneg(dy)) || y2diff == 0;

    q->info_dx = 0;
    q->info_dy *= 1 + dxdy * dxdy;

    double xo = 0, yo = 0, xo_end = 0, yo_end = 0;
    line_end s1 = v1, s2 = v2;
    if (dy > 0) {
        /* v2 is above v1 (y down): walk from v2, and shift the ends. */
        s1 = v2;
        s2 = v1;
        if (will_draw_start != draw_start) {
            yo_end = -y1diff + 0.5;
            xo_end = yo_end * dxdy;
        }
        if (will_draw_end != draw_end) {
            yo = -y2diff + 0.5;
            xo = yo * dxdy;
        }
    } else {
        if (will_draw_start != draw_start) {
            yo = -y1diff - 0.5;
            xo = yo * dxdy;
        }
        if (will_draw_end != draw_end) {
            yo_end = -y2diff - 0.5;
            xo_end = yo_end * dxdy;
        }
    }
    const int64_t half = RAST_SUBPIXEL_ONE / 2;
    int64_t x1 = snap_away(s1.x + xo - 0.5), x2 = snap_away(s2.x + xo_end - 0.5);
    q->x[0] = x1 - half;
    q->x[1] = x2 - half;
    q->x[2] = x2 + half;
    q->x[3] = x1 + half;
    q->y[0] = snap_away(s1.y + yo - 0.5);
    q->y[1] = snap_away(s2.y + yo_end - 0.5);
    q->y[2] = q->y[1];
    q->y[3] = q->y[0];
}

/* lp_setup_line.c linear_coef, in y-down coordinates: the attribute at the
 * centre of pixel (px, py) is a0 + dadx px + dady py. */
static rast_attr_plane line_plane(const line_quad *q, double ooa, line_end v1, double a1, double a2)
{
    double da21 = a1 - a2;
    rast_attr_plane p;
    p.dadx = da21 * q->info_dx * ooa;
    p.dady = da21 * q->info_dy * ooa;
    p.a0 = a1 - (p.dadx * (v1.x - 0.5) + p.dady * (v1.y - 0.5));
    return p;
}

/* The same plane for y-up rows: py = H - 1 - r. */
static rast_attr_plane flip_plane(rast_attr_plane p, int fb_height)
{
    rast_attr_plane u = {p.a0 + p.dady * (double)(fb_height - 1), p.dadx, -p.dady};
    return u;
}

static double channel(const rast_color *c, int i)
{
    return i == 0 ? c->r : i == 1 ? c->g : i == 2 ? c->b : c->a;
}

static bool coord_ok(double c)
{
    return isfinite(c) && fabs(c) <= RAST_MAX_WINDOW_COORD;
}

rast_setup_result rast_setup_line(const rast_window_vertex *a, const rast_window_vertex *b,
                                  rast_shading shading, int fb_height, rast_setup_prim *out)
{
    if (!coord_ok(a->x) || !coord_ok(a->y) || !coord_ok(b->x) || !coord_ok(b->y)) {
        return RAST_SETUP_OUT_OF_RANGE;
    }
    const double h = (double)fb_height;
    line_end v1 = make_end(a->x, h - a->y), v2 = make_end(b->x, h - b->y);
    double dx = v1.x - v2.x, dy = v1.y - v2.y;
    double area = dx * dx + dy * dy;
    if (area == 0.0) {
        return RAST_SETUP_EMPTY;
    }
    line_quad q = {.info_dx = dx, .info_dy = dy};
    if (fabs(dx) >= fabs(dy)) {
        x_major(v1, v2, dx, dy, &q);
    } else {
        y_major(v1, v2, dx, dy, &q);
    }
    /* Corners back to y up: the sample of row py (256 py, y down) is the
     * sample of row H - 1 - py. */
    int64_t yup[4];
    for (int i = 0; i < 4; i++) {
        yup[i] = (int64_t)(fb_height - 1) * RAST_SUBPIXEL_ONE - q.y[i];
    }
    rast_setup_edges(q.x, yup, 4, out);

    double ooa = 1.0 / area;
    rast_shade_setup *s = &out->shade;
    s->z = flip_plane(line_plane(&q, ooa, v1, a->z, b->z), fb_height);
    s->oow = flip_plane(line_plane(&q, ooa, v1, a->oow, b->oow), fb_height);
    s->constant_mask = 0;
    for (int i = 0; i < 4; i++) {
        double c1 = channel(&a->color, i), c2 = channel(&b->color, i);
        if (shading == RAST_SHADE_FLAT || c1 == c2) {
            /* Flat lines take the colour of their last vertex, as GL does. */
            s->constant_mask |= 1u << i;
            s->constant[i] = rast_unorm8(c2);
            s->cw[i] = (rast_attr_plane){c2, 0.0, 0.0};
        } else {
            s->cw[i] = flip_plane(line_plane(&q, ooa, v1, c1 * a->oow, c2 * b->oow), fb_height);
        }
    }
    return RAST_SETUP_OK;
}
