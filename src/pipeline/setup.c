/*
 * Triangle setup: from three window vertices to edge functions and
 * interpolation planes, with llvmpipe's rules (src/gallium/drivers/llvmpipe/
 * lp_setup_tri.c, calc_fixed_position and do_triangle_ccw; lp_state_setup.c
 * for the planes). docs/pipeline.md derives each rule.
 *
 * Snapping. Pixel centres are at +1/2 (GL's half_pixel_center); llvmpipe
 * subtracts 1/2 and scales by 256 (8 sub-pixel bits), rounding to nearest
 * with ties to even (SSE cvtps2dq). A snapped coordinate therefore counts
 * 1/256 pixel from the centre of pixel 0, and pixel (px, py) is sampled at
 * (256 px, 256 py).
 *
 * Area and facing. The snapped signed area, counter-clockwise positive with
 * y up, decides everything: zero draws nothing; its sign is the face (GL's
 * default glFrontFace(GL_CCW): counter-clockwise is the front); culling
 * compares the two. A clockwise triangle that survives is turned round by
 * swapping its first two vertices, which keeps the provoking vertex last.
 *
 * The fill rule. For a counter-clockwise polygon a pixel centre P is inside
 * the directed edge A -> B when cross(B - A, P - A) > 0. On the edge
 * (cross = 0) it belongs to the edge only if the edge goes down (a left
 * edge of the triangle: walking it, the interior lies towards +x) or is
 * horizontal going right (a bottom edge, y up). The edge constant carries a
 * +1 for those edges, so the test is E > 0 everywhere; stages.h says how
 * the edge is then divided by 256, exactly. This is llvmpipe's
 * rule (the "c++ for dcdx < 0, and for dcdx == 0 with dcdy < 0 under
 * bottom_edge_rule") carried over from its y-down raster to our y-up one:
 * OSMesa draws into a y-down surface with the viewport flipped and
 * bottom_edge_rule set, so that the GL-bottom edges own their pixels. Two
 * triangles sharing an edge walk it in opposite directions, so exactly one
 * of them owns the centres on it: every pixel is drawn once.
 *
 * Planes. Depth, 1/w and colour/w are fitted as a0 + dadx px + dady py
 * through the three unsnapped window positions (llvmpipe does the same in
 * lp_state_setup.c, origin at the centre of pixel 0).
 */
#include "pipeline/stages.h"

#include "pipeline/color.h"
#include "pipeline/fixed.h"

#include <math.h>

int64_t rast_snap(double coord)
{
    return (int64_t)rast_round_half_even((coord - 0.5) * RAST_SUBPIXEL_ONE);
}

int64_t rast_snapped_area(const int64_t x[3], const int64_t y[3])
{
    return (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
}

/* The box of the n snapped corners: the pixels whose centre can pass, 256 px
 * in [min, max) (the fill rule never keeps a centre on the rightmost or
 * topmost boundary), and max_step. A primitive smaller than a pixel can
 * hold no centre at all: its box is then empty, and it is not drawn. */
static inline __attribute__((always_inline)) void setup_box(const int64_t *x, const int64_t *y,
                                                            int n, rast_setup_prim *out)
{
    int64_t minx = x[0], maxx = x[0], miny = y[0], maxy = y[0];
    for (int i = 1; i < n; i++) {
        minx = x[i] < minx ? x[i] : minx;
        maxx = x[i] > maxx ? x[i] : maxx;
        miny = y[i] < miny ? y[i] : miny;
        maxy = y[i] > maxy ? y[i] : maxy;
    }
    /* Every edge joins two corners inside the box of the corners, so its
     * |dx| + |dy| is at most the box's width plus height. */
    out->max_step = (maxx - minx) + (maxy - miny);
    out->covered = false;
    out->x0 = rast_ceil_div_subpixel(minx);
    out->x1 = rast_floor_div_subpixel(maxx - 1) + 1;
    out->y0 = rast_ceil_div_subpixel(miny);
    out->y1 = rast_floor_div_subpixel(maxy - 1) + 1;
}

/* The n edges of the corners, in order. Inlined where n is known so that
 * a triangle's three edges are unrolled. */
static inline __attribute__((always_inline)) void setup_edges(const int64_t *x, const int64_t *y,
                                                              int n, rast_setup_prim *out)
{
    for (int i = 0; i < n; i++) {
        int j = i + 1 < n ? i + 1 : 0;
        int64_t dx = x[j] - x[i], dy = y[j] - y[i];
        /* Left edges (going down) and bottom edges (horizontal, going right)
         * keep the centres on them: dy < 0, or dy = 0 and dx > 0, which is
         * the sign of dy 2^32 - dx (|dx| < 2^31, docs/pipeline.md), taken
         * without branches since the directions of a mesh's edges are as
         * good as random. */
        int64_t bias = (int64_t)((((uint64_t)dy << 32) - (uint64_t)dx) >> 63);
        out->edge[i].a = -dy;
        out->edge[i].b = dx;
        out->edge[i].c = rast_ceil_div_subpixel(dy * x[i] - dx * y[i] + bias);
    }
    out->edge_count = n;
}

void rast_setup_edges(const int64_t *x, const int64_t *y, int n, rast_setup_prim *out)
{
    setup_box(x, y, n, out);
    setup_edges(x, y, n, out);
}

/* The plane through (x_i, y_i, a_i), i = 0..2, evaluated at pixel centres,
 * as llvmpipe's calc_coef4 writes it. */
typedef struct plane_fit {
    double dx01, dy01, dx20, dy20, ooa, x0c, y0c;
} plane_fit;

static bool plane_fit_init(const rast_window_vertex *const v[3], plane_fit *f)
{
    f->dx01 = v[0]->x - v[1]->x;
    f->dy01 = v[0]->y - v[1]->y;
    f->dx20 = v[2]->x - v[0]->x;
    f->dy20 = v[2]->y - v[0]->y;
    f->ooa = 1.0 / (f->dx01 * f->dy20 - f->dy01 * f->dx20);
    f->x0c = v[0]->x - 0.5;
    f->y0c = v[0]->y - 0.5;
    return isfinite(f->ooa);
}

static rast_attr_plane plane_through(const plane_fit *f, double a0, double a1, double a2)
{
    double da01 = a0 - a1, da20 = a2 - a0;
    rast_attr_plane p;
    p.dadx = (da01 * f->dy20 - da20 * f->dy01) * f->ooa;
    p.dady = (da20 * f->dx01 - da01 * f->dx20) * f->ooa;
    p.a0 = a0 - (p.dadx * f->x0c + p.dady * f->y0c);
    return p;
}

static rast_attr_plane plane_constant(double a)
{
    rast_attr_plane p = {a, 0.0, 0.0};
    return p;
}

static void shade_constant(rast_shade_setup *s, int channel, double value)
{
    s->constant_mask |= 1u << channel;
    s->constant[channel] = rast_unorm8(value);
    s->cw[channel] = plane_constant(value);
}

void rast_shade_constant(rast_shade_setup *s, int channel, double value)
{
    shade_constant(s, channel, value);
}

/* Channel i with the values c0, c1, c2 at the three vertices: constant
 * when told so or when the three are equal, else its plane of colour / w. */
static inline __attribute__((always_inline)) void
shade_channel(rast_shade_setup *s, int i, bool constant, const plane_fit *f,
              const rast_window_vertex *const v[3], double c0, double c1, double c2)
{
    if (constant || (c0 == c1 && c1 == c2)) {
        shade_constant(s, i, c2);
    } else {
        s->cw[i] = plane_through(f, c0 * v[0]->oow, c1 * v[1]->oow, c2 * v[2]->oow);
    }
}

static void shade_triangle(const rast_window_vertex *const v[3], bool flat, rast_shade_setup *s)
{
    plane_fit f;
    /* A triangle with area after snapping can have none before it (three
     * nearly collinear points); it then takes its provoking vertex's values
     * everywhere instead of dividing by zero. */
    bool fitted = plane_fit_init(v, &f);
    s->constant_mask = 0;
    bool constant = flat || !fitted;
    /* The channels one by one, each read by name (not by an index the
     * compiler has to turn back into a choice of field). */
    shade_channel(s, 0, constant, &f, v, v[0]->color.r, v[1]->color.r, v[2]->color.r);
    shade_channel(s, 1, constant, &f, v, v[0]->color.g, v[1]->color.g, v[2]->color.g);
    shade_channel(s, 2, constant, &f, v, v[0]->color.b, v[1]->color.b, v[2]->color.b);
    shade_channel(s, 3, constant, &f, v, v[0]->color.a, v[1]->color.a, v[2]->color.a);
    if (fitted) {
        s->z = plane_through(&f, v[0]->z, v[1]->z, v[2]->z);
        s->oow = plane_through(&f, v[0]->oow, v[1]->oow, v[2]->oow);
    } else {
        s->z = plane_constant(v[2]->z);
        s->oow = plane_constant(v[2]->oow);
    }
}

bool rast_snap_vertex(const rast_window_vertex *v, int64_t *x, int64_t *y)
{
    if (!rast_window_coord_ok(v->x) || !rast_window_coord_ok(v->y)) {
        return false;
    }
    *x = rast_snap(v->x);
    *y = rast_snap(v->y);
    return true;
}

rast_setup_result rast_setup_triangle(const rast_window_vertex *const v[3], rast_cull cull,
                                      rast_shading shading, rast_setup_prim *out)
{
    int64_t snapped[3][2];
    for (int i = 0; i < 3; i++) {
        if (!rast_snap_vertex(v[i], &snapped[i][0], &snapped[i][1])) {
            return RAST_SETUP_OUT_OF_RANGE;
        }
    }
    const int64_t *const at[3] = {snapped[0], snapped[1], snapped[2]};
    return rast_setup_triangle_snapped(v, at, cull, shading, out);
}

rast_setup_result rast_setup_triangle_snapped(const rast_window_vertex *const v[3],
                                              const int64_t *const snapped[3], rast_cull cull,
                                              rast_shading shading, rast_setup_prim *out)
{
    int64_t x[3] = {snapped[0][0], snapped[1][0], snapped[2][0]};
    int64_t y[3] = {snapped[0][1], snapped[1][1], snapped[2][1]};
    int64_t area = rast_snapped_area(x, y);
    if (area == 0) {
        return RAST_SETUP_EMPTY;
    }
    bool front = area > 0;
    if ((cull == RAST_CULL_BACK && !front) || (cull == RAST_CULL_FRONT && front)) {
        return RAST_SETUP_CULLED;
    }
    const rast_window_vertex *o[3] = {v[0], v[1], v[2]};
    if (!front) {
        /* Turn it counter-clockwise; v[2] stays the provoking vertex. */
        int64_t t = x[0];
        x[0] = x[1];
        x[1] = t;
        t = y[0];
        y[0] = y[1];
        y[1] = t;
        o[0] = v[1];
        o[1] = v[0];
    }
    setup_box(x, y, 3, out);
    if (out->x0 >= out->x1 || out->y0 >= out->y1) {
        /* No pixel centre can be inside: nothing will read the edges or
         * the planes (most triangles of a dense mesh are smaller than a
         * pixel, and about one in eight of geometry.scene's holds none). */
        out->edge_count = 0;
        out->shade.constant_mask = 0xfu;
        return RAST_SETUP_OK;
    }
    setup_edges(x, y, 3, out);
    rast_setup_cover(out);
    if (out->covered && out->cover == 0) {
        out->shade.constant_mask = 0xfu; /* a small box with no centre inside */
        return RAST_SETUP_OK;
    }
    shade_triangle(o, shading == RAST_SHADE_FLAT, &out->shade);
    return RAST_SETUP_OK;
}
