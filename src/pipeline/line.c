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
 * Everything up to the snapped corners is float, as in llvmpipe: the window
 * coordinates are rounded to float on entry (a tie written with more digits
 * than a float holds is then the tie, as GL sees it) and every operation of
 * the set-up rounds to float in llvmpipe's order. Ties are what these rules
 * are about (ends on pixel centres and edges, |dx| = |dy|, crossings at 0 or
 * 1), so the arithmetic has to be llvmpipe's, not merely close to it. What
 * rast cannot reproduce here is the float error in the window coordinates
 * themselves: when a scene's transform is not exact in float (a viewport
 * whose sides are not powers of two, say), GL's coordinate can sit one float
 * step off a tie that rast's double value is on (docs/llvmpipe-facts.md,
 * window coordinates).
 *
 * Attributes follow llvmpipe's "preferred wide-lines formula": they vary
 * only along the major axis, at the rate (a1 - a2) / (x1 - x2) of an x-major
 * line (or y for a y-major one).
 */
#include "pipeline/stages.h"

#include "pipeline/color.h"
#include "pipeline/fixed.h"

#include <math.h>

/* llvmpipe's subpixel_snap(v) in lp_setup_line.c: util_iround(256 v) on a
 * float, which on x86-64 is (int)(f + 0.5f) for f >= 0 and (int)(f - 0.5f)
 * below, the half added in float (so it rounds halves away from zero, and
 * rounds again where float steps are coarser than 1/2). */
static int64_t snap_away(float v)
{
    float f = (float)RAST_SUBPIXEL_ONE * v;
    float r = f >= 0.0f ? f + 0.5f : f - 0.5f;
    return (int64_t)r;
}

/* sign() in lp_setup_line.c: true for +0, -0 and positive. */
static bool nonneg(float v)
{
    return v >= 0.0f;
}

static float fracf_pos(float v)
{
    return v - floorf(v);
}

/* An end as llvmpipe sees it, along the line's major axis m and its minor
 * axis n (x and y of the y-down window for an x-major line, y and x for a
 * y-major one): its coordinates, and their offsets from the centre of its
 * pixel. Everything from here to the snapped corners is float, one
 * rounding per operation in llvmpipe's order (the build turns off fused
 * multiply-adds): on segments whose corners fall within float rounding of
 * a 1/512 step, double arithmetic moves a corner by 1/256. */
typedef struct line_end {
    float m, n;
    float mdiff, ndiff;
} line_end;

static line_end make_end(float m, float n)
{
    line_end e = {m, n, m - floorf(m) - 0.5f, n - floorf(n) - 0.5f};
    return e;
}

/* llvmpipe writes the two majors as two mirror images (try_setup_line),
 * and they differ in exactly two ways, which these parameters carry:
 *   sense         +1 for x-major, -1 for y-major: every sign test on the
 *                 major axis is taken of sense * value (the y-major tests
 *                 read as the x-major ones with that axis reversed);
 *   end_at_zero   whether the last pixel's minor-axis crossing may lie at
 *                 exactly 0 (y-major writes ">= 0" there, x-major "> 0"). */
typedef struct major_rules {
    float sense;
    bool end_at_zero;
} major_rules;

static const major_rules X_MAJOR = {1.0f, false};
static const major_rules Y_MAJOR = {-1.0f, true};

/* A line's quad in (m, n): corners m[i], n[i] in 1/256 pixel, and the
 * attribute gradient's direction along each axis. */
typedef struct axis_quad {
    int64_t m[4], n[4];
    double info_m, info_n;
} axis_quad;

/* Whether the first end's pixel is drawn (diamond exit). */
static bool draws_start(const line_end *v1, float dm, float dn, float dndm, float s)
{
    if (fabsf(v1->mdiff) + fabsf(v1->ndiff) < 0.5f) {
        return true; /* starts inside its pixel's diamond */
    }
    if (nonneg(s * v1->mdiff) == nonneg(-s * dm)) {
        return false;
    }
    if (nonneg(-s * v1->ndiff) != nonneg(s * dn)) {
        return true;
    }
    float cross = fracf_pos(v1->n) + v1->mdiff * dndm;
    return cross < 1.0f && cross > 0.0f;
}

/* Whether the last end's pixel is drawn; ndiff is the end's (adjusted)
 * minor offset. */
static bool draws_end(const line_end *v2, float ndiff, float dm, float dn, float dndm,
                      const major_rules *r)
{
    float s = r->sense;
    if (fabsf(v2->mdiff) + fabsf(ndiff) < 0.5f) {
        return false; /* ends inside a diamond: that pixel is not left */
    }
    if (nonneg(s * v2->mdiff) != nonneg(-s * dm)) {
        return false;
    }
    if (nonneg(-s * ndiff) == nonneg(s * dn)) {
        return true;
    }
    float cross = fracf_pos(v2->n) + v2->mdiff * dndm;
    return cross < 1.0f && (r->end_at_zero ? cross >= 0.0f : cross > 0.0f);
}

/* A corner's coordinate: subpixel_snap(v + offset - pixel_offset), the
 * sums rounded to float one at a time as llvmpipe writes them. */
static int64_t snap_corner(float v, float offset)
{
    float moved = v + offset;
    return snap_away(moved - 0.5f);
}

/* The quad of a line from v1 to v2 (dm = v1.m - v2.m, |dm| >= |dn|): one
 * pixel across the minor axis, its ends on the major axis moved so that
 * the diamond rule decides the first and last pixels. */
static void major_quad(line_end v1, line_end v2, float dm, float dn, const major_rules *r,
                       axis_quad *q)
{
    float s = r->sense, dndm = dn / dm;
    float n2diff = (v2.ndiff == -0.5f && dn < 0.0f) ? 0.5f : v2.ndiff;
    bool draw_start = draws_start(&v1, dm, dn, dndm, s);
    bool draw_end = draws_end(&v2, n2diff, dm, dn, dndm, r);
    bool will_draw_start = nonneg(-s * v1.mdiff) != nonneg(s * dm);
    bool will_draw_end = (nonneg(s * v2.mdiff) == nonneg(-s * dm)) || v2.mdiff == 0.0f;

    q->info_m *= 1.0 + (double)dndm * (double)dndm;
    q->info_n = 0;

    float mo = 0.0f, mo_end = 0.0f;
    line_end s1 = v1, s2 = v2;
    if (s * dm < 0.0f) {
        /* v2 comes first along the major axis: walk from v2, and shift
         * the ends. */
        s1 = v2;
        s2 = v1;
        if (will_draw_start != draw_start) {
            mo_end = -v1.mdiff - 0.5f * s;
        }
        if (will_draw_end != draw_end) {
            mo = -v2.mdiff - 0.5f * s;
        }
    } else {
        if (will_draw_start != draw_start) {
            mo = -v1.mdiff + 0.5f * s;
        }
        if (will_draw_end != draw_end) {
            mo_end = -v2.mdiff + 0.5f * s;
        }
    }
    const int64_t half = RAST_SUBPIXEL_ONE / 2; /* width 1 */
    q->m[0] = snap_corner(s1.m, mo);
    q->m[1] = snap_corner(s2.m, mo_end);
    q->m[2] = q->m[1];
    q->m[3] = q->m[0];
    int64_t n1 = snap_corner(s1.n, mo * dndm), n2 = snap_corner(s2.n, mo_end * dndm);
    q->n[0] = n1 - half;
    q->n[1] = n2 - half;
    q->n[2] = n2 + half;
    q->n[3] = n1 + half;
}

typedef struct line_quad {
    int64_t x[4], y[4];
    double info_dx, info_dy; /* the attribute gradient's direction */
} line_quad;

/* The quad in window coordinates (y down), from the major axis's quad; the
 * ends are llvmpipe's float window coordinates. */
static line_quad line_quad_of(float x1, float y1, float x2, float y2)
{
    float dx = x1 - x2, dy = y1 - y2;
    bool x_major = fabsf(dx) >= fabsf(dy);
    axis_quad a;
    line_quad q;
    if (x_major) {
        a.info_m = dx;
        major_quad(make_end(x1, y1), make_end(x2, y2), dx, dy, &X_MAJOR, &a);
    } else {
        a.info_m = dy;
        major_quad(make_end(y1, x1), make_end(y2, x2), dy, dx, &Y_MAJOR, &a);
    }
    for (int i = 0; i < 4; i++) {
        q.x[i] = x_major ? a.m[i] : a.n[i];
        q.y[i] = x_major ? a.n[i] : a.m[i];
    }
    q.info_dx = x_major ? a.info_m : a.info_n;
    q.info_dy = x_major ? a.info_n : a.info_m;
    return q;
}

/* lp_setup_line.c linear_coef, in y-down coordinates: the attribute at the
 * centre of pixel (px, py) is a0 + dadx px + dady py. */
static rast_attr_plane line_plane(const line_quad *q, double ooa, double x1, double y1, double a1,
                                  double a2)
{
    double da21 = a1 - a2;
    rast_attr_plane p;
    p.dadx = da21 * q->info_dx * ooa;
    p.dady = da21 * q->info_dy * ooa;
    p.a0 = a1 - (p.dadx * (x1 - 0.5) + p.dady * (y1 - 0.5));
    return p;
}

/* The same plane for y-up rows: py = H - 1 - r. */
static rast_attr_plane flip_plane(rast_attr_plane p, int fb_height)
{
    rast_attr_plane u = {p.a0 + p.dady * (double)(fb_height - 1), p.dadx, -p.dady};
    return u;
}

rast_setup_result rast_setup_line(const rast_window_vertex *a, const rast_window_vertex *b,
                                  rast_shading shading, int fb_height, rast_setup_prim *out)
{
    if (!rast_window_coord_ok(a->x) || !rast_window_coord_ok(a->y) || !rast_window_coord_ok(b->x) ||
        !rast_window_coord_ok(b->y)) {
        return RAST_SETUP_OUT_OF_RANGE;
    }
    /* llvmpipe's vertices are floats, y down: each coordinate rounded once. */
    const double h = (double)fb_height;
    float fx1 = (float)a->x, fy1 = (float)(h - a->y), fx2 = (float)b->x, fy2 = (float)(h - b->y);
    float fdx = fx1 - fx2, fdy = fy1 - fy2;
    if (fdx * fdx + fdy * fdy == 0.0f) {
        return RAST_SETUP_EMPTY;
    }
    double x1 = fx1, y1 = fy1, dx = fdx, dy = fdy;
    double area = dx * dx + dy * dy;
    line_quad q = line_quad_of(fx1, fy1, fx2, fy2);
    /* Corners back to y up: the sample of row py (256 py, y down) is the
     * sample of row H - 1 - py. */
    int64_t yup[4];
    for (int i = 0; i < 4; i++) {
        yup[i] = (int64_t)(fb_height - 1) * RAST_SUBPIXEL_ONE - q.y[i];
    }
    rast_setup_edges(q.x, yup, 4, out);

    double ooa = 1.0 / area;
    rast_shade_setup *s = &out->shade;
    s->z = flip_plane(line_plane(&q, ooa, x1, y1, a->z, b->z), fb_height);
    s->oow = flip_plane(line_plane(&q, ooa, x1, y1, a->oow, b->oow), fb_height);
    s->constant_mask = 0;
    for (int i = 0; i < 4; i++) {
        double c1 = rast_color_channel(&a->color, i), c2 = rast_color_channel(&b->color, i);
        if (shading == RAST_SHADE_FLAT || c1 == c2) {
            /* Flat lines take the colour of their last vertex, as GL does. */
            rast_shade_constant(s, i, c2);
        } else {
            s->cw[i] = flip_plane(line_plane(&q, ooa, x1, y1, c1 * a->oow, c2 * b->oow), fb_height);
        }
    }
    return RAST_SETUP_OK;
}
