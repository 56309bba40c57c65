/*
 * The block walk of a line's quad (raster_line.h).
 *
 * The walk runs along one axis, u (x for a quad whose end edges are
 * vertical, an x-major line's; y otherwise), eight pixels at a time: one
 * column (or row) of blocks. An edge with no v term bounds u alone, once.
 * Any other edge bounds v on one side: with N(u) = -c - au u and d = |av|,
 * a pixel (u, v) is inside it when
 *
 *   av > 0:  v >= floor(N / d) + 1
 *   av < 0:  v <  -floor(N / d)
 *
 * Each bound is monotonic in u, so over the eight pixels of a group it is
 * widest at one end, and floor(N / d) at both ends is stepped from group
 * to group exactly, as a quotient and a remainder (a division per edge
 * only where a line's end or the rectangle's side cuts a group). That gives the span of v the
 * group can hold; each block of the span gets the rows and columns of the
 * span it lies in, cut further by the edges that cross it (whose values at
 * the block's corner the kernel needs anyway), and only those edges. Every
 * bound is worked in integers and errs only towards visiting more: the
 * kernel's own edge test decides every pixel.
 */
#include "pipeline/raster_line.h"

#include <stdbool.h>
#include <stdint.h>

/* One edge's bound on v: q = floor(N(u) / d) and r its remainder at the
 * current group's first u, and the steps of (q, r) over 7 and 8 pixels. */
typedef struct span_edge {
    int64_t c, au, av, d;
    int32_t ea, eb; /* the kernel's steps along x and y */
    int64_t q, r, dq7, dr7, dq8, dr8;
    bool upper; /* av < 0: the edge bounds v from above */
} span_edge;

/* The walk of one primitive along u, over the box [u0, u1) x [v0, v1). */
typedef struct span_walk {
    span_edge edge[4];
    int edges;
    rast_line_axes ax;
} span_walk;

/* Whether to walk along x: when more of p's edges are vertical than
 * horizontal (an x-major line's ends), else along the box's longer side. */
static bool walk_by_columns(const rast_prim *p, int x0, int y0, int x1, int y1)
{
    int vertical = 0, horizontal = 0;
    for (int i = 0; i < p->s.edge_count; i++) {
        vertical += p->s.edge[i].b == 0;
        horizontal += p->s.edge[i].a == 0;
    }
    return vertical != horizontal ? vertical > horizontal : x1 - x0 >= y1 - y0;
}

/* [*u0, *u1) cut to the u that p's edges without a v term leave inside.
 * Each such edge c + au u > 0 holds exactly the u above or below
 * floor(-c / |au|); false when none is left. */
static bool u_range(const rast_prim *p, bool by_columns, int64_t *u0, int64_t *u1)
{
    int64_t rem;
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        int64_t au = by_columns ? e->a : e->b, av = by_columns ? e->b : e->a;
        if (av != 0) {
            continue;
        }
        if (au == 0) {
            if (e->c <= 0) {
                return false;
            }
            continue;
        }
        int64_t q = rast_floor_div(-e->c, au > 0 ? au : -au, &rem);
        *u0 = au > 0 ? max64(*u0, q + 1) : *u0;
        *u1 = au < 0 ? min64(*u1, -q) : *u1;
    }
    return *u0 < *u1;
}

bool rast_line_axes_of(const rast_prim *p, int x0, int y0, int x1, int y1, rast_line_axes *a)
{
    bool by_columns = walk_by_columns(p, x0, y0, x1, y1);
    a->by_columns = by_columns;
    a->u0 = by_columns ? x0 : y0;
    a->u1 = by_columns ? x1 : y1;
    a->v0 = by_columns ? y0 : x0;
    a->v1 = by_columns ? y1 : x1;
    return u_range(p, by_columns, &a->u0, &a->u1);
}

/* The walk of p's edges along its axes over the box [x0, x1) x [y0, y1);
 * false when an edge with no v term leaves no u. */
static bool span_walk_init(const rast_prim *p, int x0, int y0, int x1, int y1, span_walk *w)
{
    if (!rast_line_axes_of(p, x0, y0, x1, y1, &w->ax)) {
        return false;
    }
    bool by_columns = w->ax.by_columns;
    int64_t first = w->ax.u0 & ~(int64_t)(RAST_BLOCK_SIZE - 1);
    w->edges = 0;
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        int64_t au = by_columns ? e->a : e->b, av = by_columns ? e->b : e->a;
        if (av == 0) {
            continue;
        }
        span_edge *s = &w->edge[w->edges++];
        s->c = e->c;
        s->au = au;
        s->av = av;
        s->ea = (int32_t)e->a; /* narrow: |a|, |b| < 2^27 */
        s->eb = (int32_t)e->b;
        s->upper = av < 0;
        s->d = av > 0 ? av : -av;
        s->q = rast_floor_div(-e->c - au * first, s->d, &s->r);
        s->dq7 = rast_floor_div(-au * (RAST_BLOCK_SIZE - 1), s->d, &s->dr7);
        s->dq8 = rast_floor_div(-au * RAST_BLOCK_SIZE, s->d, &s->dr8);
    }
    return true;
}

/* The span [*lo, *hi) of v that the group of u = [bu, bu + 8) can hold
 * (empty when *lo >= *hi), its u cut to [*ua, *ub]; the walk then steps to
 * the next group. */
static void span_group(span_walk *w, int64_t bu, int64_t *ua, int64_t *ub, int64_t *lo, int64_t *hi)
{
    *ua = max64(bu, w->ax.u0);
    *ub = min64(bu + RAST_BLOCK_SIZE - 1, w->ax.u1 - 1);
    bool whole = *ua == bu && *ub == bu + RAST_BLOCK_SIZE - 1;
    int64_t l = w->ax.v0, h = w->ax.v1, rem;
    for (int i = 0; i < w->edges; i++) {
        span_edge *e = &w->edge[i];
        int64_t qa = e->q, qb = e->q + e->dq7 + (e->r + e->dr7 >= e->d);
        if (!whole) { /* a line's end or the rectangle's side cuts the group */
            qa = rast_floor_div(-e->c - e->au * *ua, e->d, &rem);
            qb = rast_floor_div(-e->c - e->au * *ub, e->d, &rem);
        }
        if (e->upper) {
            h = min64(h, -min64(qa, qb));
        } else {
            l = max64(l, min64(qa, qb) + 1);
        }
        e->q += e->dq8;
        e->r += e->dr8;
        if (e->r >= e->d) {
            e->r -= e->d;
            e->q++;
        }
    }
    *lo = l;
    *hi = h;
}

/* The positions t of [*lo, *hi) where m + s t > 0 can hold, s != 0. */
static void cut(int64_t m, int64_t s, int *lo, int *hi)
{
    if (s > 0) {
        int64_t t = m > 0 ? 0 : -m / s + 1;
        *lo = t > *lo ? (int)min64(t, RAST_BLOCK_SIZE) : *lo;
    } else {
        int64_t t = m <= 0 ? 0 : (m - 1) / -s + 1;
        *hi = t < *hi ? (int)t : *hi;
    }
}

/* The job of the block whose corner is (bu, bv) in (u, v), for the pixels
 * [a0, a1) along u and [v0, v1) across it: the edges not positive over all
 * of them, as the kernel takes them, and [a0, a1) cut by those. Only the
 * edges with a v term can be kept: an edge without one holds every u of
 * the walk. Each of them holds some pixel of the rectangle (the span's end
 * on its side), so a kept one crosses the block and its values there fit
 * 32 bits (raster.c, NARROW_LIMIT). false when the cut leaves nothing. */
static bool job_edges(const span_walk *w, int bu, int bv, int a0, int a1, int v0, int v1,
                      rast_block_job *job)
{
    job->edge_count = 0;
    for (int i = 0; i < w->edges; i++) {
        const span_edge *s = &w->edge[i];
        int64_t e = s->c + s->au * bu + s->av * bv;
        int64_t u_lo = s->au < 0 ? s->au * (a1 - 1) : s->au * a0;
        int64_t v_lo = s->av < 0 ? s->av * (v1 - 1) : s->av * v0;
        int64_t v_hi = s->av < 0 ? s->av * v0 : s->av * (v1 - 1);
        if (e + u_lo + v_lo > 0) {
            continue; /* every pixel of the rectangle is inside this edge */
        }
        int k = job->edge_count++;
        job->e[k] = (int32_t)e;
        job->ea[k] = s->ea;
        job->eb[k] = s->eb;
        if (s->au != 0) {
            cut(e + v_hi, s->au, &a0, &a1);
        }
    }
    if (a0 >= a1) {
        return false;
    }
    bool by_columns = w->ax.by_columns;
    job->x = by_columns ? bu : bv;
    job->y = by_columns ? bv : bu;
    job->row0 = by_columns ? v0 : a0;
    job->row1 = by_columns ? v1 : a1;
    job->col_mask = by_columns ? (1u << a1) - (1u << a0) : (1u << v1) - (1u << v0);
    return true;
}

/* The block at v = bv of the group at u = bu, whose u are [ua, ub] and
 * whose span of v is [lo, hi), through the kernel. */
static void span_block(const span_walk *w, int bu, int bv, int ua, int ub, int lo, int hi,
                       rast_block_job *job, rast_block_kernel k, rast_block_target *t)
{
    int v0 = lo > bv ? lo - bv : 0;
    int v1 = hi - bv < RAST_BLOCK_SIZE ? hi - bv : RAST_BLOCK_SIZE;
    if (job_edges(w, bu, bv, ua - bu, ub - bu + 1, v0, v1, job)) {
        rast_block_depth_corner(job);
        rast_block_run(k, job, t);
    }
}

void rast_line_raster(const rast_prim *p, int x0, int y0, int x1, int y1, rast_block_kernel k,
                      rast_block_target *t)
{
    span_walk w;
    if (!span_walk_init(p, x0, y0, x1, y1, &w)) {
        return;
    }
    rast_block_job job;
    job.prim = p;
    rast_block_steps(&p->s.shade, &job);
    const int mask = RAST_BLOCK_SIZE - 1;
    for (int bu = (int)w.ax.u0 & ~mask; bu < w.ax.u1; bu += RAST_BLOCK_SIZE) {
        int64_t ua, ub, lo, hi;
        span_group(&w, bu, &ua, &ub, &lo, &hi);
        /* lo and hi cut to the box before they become ints. */
        lo = min64(lo, w.ax.v1);
        hi = max64(hi, lo);
        for (int bv = (int)lo & ~mask; bv < hi; bv += RAST_BLOCK_SIZE) {
            span_block(&w, bu, bv, (int)ua, (int)ub, (int)lo, (int)hi, &job, k, t);
        }
    }
}
