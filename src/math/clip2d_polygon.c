/*
 * Sutherland-Hodgman polygon clipping against a rectangular window (notes
 * §1.4; see rast/clip2d.h).
 *
 * The polygon is clipped by the four half-planes x >= xmin, x <= xmax,
 * y >= ymin, y <= ymax in turn. Instead of a buffer per half-plane, the four
 * stages form a pipeline: each vertex a stage emits is handed straight to the
 * next stage, so the only storage is the caller's output array.
 *
 * For one half-plane, the edge from a to b emits:
 *   a in,  b in:  b
 *   a in,  b out: the crossing point
 *   a out, b in:  the crossing point, then b
 *   a out, b out: nothing
 * "In" includes the boundary line. When a or b lies exactly on the line the
 * crossing point is that vertex itself and is not emitted twice.
 *
 * Why 4n output vertices always suffice (rast/clip2d.h): a stage emits one
 * vertex per input vertex it keeps plus one per edge that crosses into its
 * half-plane, so it adds one vertex per entering edge. Take the first two
 * stages together (the slab xmin <= x <= xmax). Stage 1's output edges are
 * pieces of the input edges (at most one piece each) and new edges along
 * x = xmin, which lie inside stage 2's half-plane and never enter it. An input
 * edge can enter the slab at most once: across x = xmin it must run towards
 * +x, across x = xmax towards -x. So the slab adds at most n vertices and its
 * output has m <= 2n. The same argument for the y slab, applied to those m
 * edges, gives at most 2m <= 4n. The bound is not tight (random searches
 * reach about 3n), but 2n is too small: a triangle can clip to a heptagon.
 */
#include "rast/clip2d.h"

#include <math.h>

typedef struct stage {
    rast_vec2 first, prev;
    bool started;
} stage;

typedef struct pipeline {
    rast_rect2 w;
    stage st[4];
    rast_vec2 *out;
    size_t capacity, count;
} pipeline;

/* >= 0 inside half-plane k (0: x >= xmin, 1: x <= xmax, 2: y >= ymin, 3: y <= ymax). */
static double inside(const rast_rect2 *w, int k, rast_vec2 p)
{
    switch (k) {
    case 0:
        return p.x - w->xmin;
    case 1:
        return w->xmax - p.x;
    case 2:
        return p.y - w->ymin;
    default:
        return w->ymax - p.y;
    }
}

static double lerp_between(double a, double b, double t)
{
    double v = a + t * (b - a);
    /* Keep the rounding between the ends: they already satisfy the earlier
     * half-planes, so the crossing point does too. */
    return fmin(fmax(v, fmin(a, b)), fmax(a, b));
}

/* Where the edge a -> b crosses line k; da, db are inside() of a and b, of
 * opposite signs. The coordinate the line fixes is set exactly. */
static rast_vec2 crossing(const rast_rect2 *w, int k, rast_vec2 a, rast_vec2 b, double da,
                          double db)
{
    double t = da / (da - db);
    if (k < 2) {
        return rast_vec2_make(k == 0 ? w->xmin : w->xmax, lerp_between(a.y, b.y, t));
    }
    return rast_vec2_make(lerp_between(a.x, b.x, t), k == 2 ? w->ymin : w->ymax);
}

static void feed(pipeline *pl, int k, rast_vec2 p);

/* Clip the edge a -> b by half-plane k; pass what survives to stage k + 1. */
static void clip_edge(pipeline *pl, int k, rast_vec2 a, rast_vec2 b)
{
    double da = inside(&pl->w, k, a);
    double db = inside(&pl->w, k, b);
    if (db >= 0.0) {
        if (da < 0.0 && db > 0.0) {
            feed(pl, k + 1, crossing(&pl->w, k, a, b, da, db));
        }
        feed(pl, k + 1, b);
    } else if (da > 0.0) {
        feed(pl, k + 1, crossing(&pl->w, k, a, b, da, db));
    }
}

/* Hand vertex p to stage k; stage 4 is the output array. */
static void feed(pipeline *pl, int k, rast_vec2 p)
{
    if (k == 4) {
        if (pl->count < pl->capacity) {
            pl->out[pl->count] = p;
        }
        pl->count++; /* counted even when full, to report the size needed */
        return;
    }
    stage *s = &pl->st[k];
    if (!s->started) {
        s->started = true;
        s->first = p;
    } else {
        clip_edge(pl, k, s->prev, p);
    }
    s->prev = p;
}

/* The closing edge of each stage, in pipeline order: stage k's closing edge
 * may still feed stage k + 1 before that one closes. */
static void close_all(pipeline *pl)
{
    for (int k = 0; k < 4; k++) {
        if (pl->st[k].started) {
            clip_edge(pl, k, pl->st[k].prev, pl->st[k].first);
        }
    }
}

static bool finite_diff(double a, double b)
{
    return isfinite(a) && isfinite(b) && isfinite(a - b);
}

/* Finite vertices whose distances to the window's lines and to the next
 * vertex are finite too, so that no crossing parameter can overflow. */
static bool vertices_ok(rast_rect2 w, const rast_vec2 *in, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        rast_vec2 p = in[i];
        rast_vec2 q = in[(i + 1) % n];
        if (!finite_diff(p.x, w.xmin) || !finite_diff(w.xmax, p.x) || !finite_diff(p.y, w.ymin) ||
            !finite_diff(w.ymax, p.y) || !finite_diff(p.x, q.x) || !finite_diff(p.y, q.y)) {
            return false;
        }
    }
    return true;
}

rast_status rast_clip2d_polygon(rast_rect2 window, const rast_vec2 *in, size_t n, rast_vec2 *out,
                                size_t capacity, size_t *out_n)
{
    if (!rast_rect2_is_valid(window)) {
        return RAST_EDEGENERATE;
    }
    if (!vertices_ok(window, in, n)) {
        return RAST_EINVAL;
    }
    pipeline pl = {window, {{{0, 0}, {0, 0}, false}}, out, capacity, 0};
    for (size_t i = 0; i < n; i++) {
        feed(&pl, 0, in[i]);
    }
    close_all(&pl);
    *out_n = pl.count;
    return pl.count <= capacity ? RAST_OK : RAST_ELIMIT;
}
