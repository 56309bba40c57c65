/*
 * A line's quad drawn with AVX2 along its long axis u (raster_line.h): the
 * eight lanes of a vector hold eight consecutive pixels of u, each at its
 * own place v across the line. A line one pixel thick has one pixel in
 * each column (or row) it crosses, so a vector holds eight of its pixels,
 * where a row of a block kernel holds one or two of them and each of its
 * blocks costs a job of its own.
 *
 * Which pixels: the integer edge test, exactly, as bounds on v at each u
 * (raster_line.c explains the rule): an edge with a v term holds the v
 * above or below floor(N(u) / d), and that quotient is kept for each lane
 * and stepped from one group of eight u to the next with its remainder,
 * so no division is left in the walk. The
 * edges without a v term bound u (rast_line_axes_of). The set of pixels is
 * then the edge test's, every pixel once.
 *
 * What each pixel gets: the block kernels' arithmetic (block.h,
 * block_pixel.h) lane by lane, from the corner of the 8 x 8 block that
 * holds the pixel: the corner's values from the double planes rounded to
 * float, plus the row's and then the column's float steps, the depth's
 * clamp, scale and rounding, and the colours' perspective divide. The
 * bytes are therefore the plain kernel's and the block kernels'. A lane's
 * depth is read with a gather and the pixels that pass are written one by
 * one (they are in different rows). The depth floors are neither read nor
 * raised here: a floor is a lower bound, and this only raises depths.
 */
#if defined(__x86_64__) || defined(__i386__)
#include "pipeline/raster_line.h"

#include <immintrin.h>
#include <string.h>

#define LANES 8

/* One edge with a v term, for the eight lanes of a group: q = floor(N(u) /
 * d) at each lane's u, N(u) = -c - au u, d = |av|, and r its remainder;
 * (dq, dr) the step of (q, r) for eight u. With av > 0 the edge holds v >=
 * q + 1, with av < 0 v < -q. q is kept in 32 bits (axis_edge_init checks
 * that it fits over the walk's u); a lane past the walk's end may wrap
 * around, and is never used again. */
typedef struct axis_edge {
    __m256i q, r, dq, dr, dm1; /* dm1: d - 1 */
    bool upper;
} axis_edge;

/* The quad's walk: its axes, and the edges that bound v (edges of them). */
typedef struct axis_walk {
    rast_line_axes ax;
    int edges;
    axis_edge edge[4];
} axis_walk;

/* Quotients below this size, with the steps of a walk's groups, fit the
 * 32-bit lanes with room to spare. */
#define LANE_LIMIT (INT64_C(1) << 28)

/* Edge e as an axis_edge over the lanes u0 + k, for a walk of [u0, u1);
 * false when its quotients might not fit 32 bits (the block walk then
 * draws the primitive). Two divisions: the lanes are stepped from the
 * first u, and the step for eight u is what eight steps gave. */
static bool axis_edge_init(const rast_edge *e, bool by_columns, int64_t u0, int64_t u1,
                           axis_edge *s)
{
    int64_t au = by_columns ? e->a : e->b, av = by_columns ? e->b : e->a;
    int64_t d = av > 0 ? av : -av, r0, dr;
    int64_t q0 = rast_floor_div(-e->c - au * u0, d, &r0), dq = rast_floor_div(-au, d, &dr);
    if (q0 <= -LANE_LIMIT || q0 >= LANE_LIMIT || d >= LANE_LIMIT) {
        return false;
    }
    int32_t lq[LANES], lr[LANES];
    int64_t q = q0, r = r0;
    for (int k = 0; k < LANES; k++) {
        lq[k] = (int32_t)q;
        lr[k] = (int32_t)r;
        r += dr;
        q += dq + (r >= d);
        r -= r >= d ? d : 0;
    }
    /* (q, r) now belong to u0 + 8: -8 au = (q - q0) d + (r - r0). */
    int64_t dq8 = q - q0 - (r < r0), dr8 = r - r0 + (r < r0 ? d : 0);
    int64_t groups = (u1 - u0 + LANES - 1) / LANES;
    int64_t reach = dq8 < 0 ? -dq8 : dq8;
    if (reach >= LANE_LIMIT || (reach + 1) * groups >= LANE_LIMIT) {
        return false; /* a quotient past the walk could leave 32 bits */
    }
    s->q = _mm256_loadu_si256((const __m256i *)(const void *)lq);
    s->r = _mm256_loadu_si256((const __m256i *)(const void *)lr);
    s->dq = _mm256_set1_epi32((int32_t)dq8);
    s->dr = _mm256_set1_epi32((int32_t)dr8);
    s->dm1 = _mm256_set1_epi32((int32_t)(d - 1));
    s->upper = av < 0;
    return true;
}

/* false when no u is left, or the walk cannot be kept in 32-bit lanes. */
static bool axis_walk_init(const rast_prim *p, int x0, int y0, int x1, int y1, axis_walk *w)
{
    if (!rast_line_axes_of(p, x0, y0, x1, y1, &w->ax)) {
        return false;
    }
    bool by_columns = w->ax.by_columns;
    w->edges = 0;
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        if ((by_columns ? e->b : e->a) == 0) {
            continue;
        }
        if (!axis_edge_init(e, by_columns, w->ax.u0, w->ax.u1, &w->edge[w->edges++])) {
            return false;
        }
    }
    return true;
}

/* The v bounds [*lo, *hi) of the group of eight u from u (cut to [v0, v1),
 * empty on the lanes past u1); the edges then stand eight u further. */
static void axis_group(axis_walk *w, int64_t u, __m256i *lo, __m256i *hi)
{
    __m256i l = _mm256_set1_epi32((int32_t)w->ax.v0), h = _mm256_set1_epi32((int32_t)w->ax.v1);
    for (int i = 0; i < w->edges; i++) {
        axis_edge *e = &w->edge[i];
        if (e->upper) {
            h = _mm256_min_epi32(h, _mm256_sub_epi32(_mm256_setzero_si256(), e->q));
        } else {
            l = _mm256_max_epi32(l, _mm256_add_epi32(e->q, _mm256_set1_epi32(1)));
        }
        e->r = _mm256_add_epi32(e->r, e->dr);
        __m256i carry = _mm256_cmpgt_epi32(e->r, e->dm1); /* all ones where r >= d */
        e->q = _mm256_sub_epi32(_mm256_add_epi32(e->q, e->dq), carry);
        e->r = _mm256_sub_epi32(
            e->r, _mm256_and_si256(carry, _mm256_add_epi32(e->dm1, _mm256_set1_epi32(1))));
    }
    l = _mm256_min_epi32(l, _mm256_set1_epi32((int32_t)w->ax.v1));
    h = _mm256_max_epi32(h, l);
    /* lanes at u1 or past it hold nothing */
    __m256i past = _mm256_cmpgt_epi32(
        _mm256_add_epi32(_mm256_set1_epi32((int32_t)u), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)),
        _mm256_set1_epi32((int32_t)w->ax.u1 - 1));
    *lo = l;
    *hi = _mm256_blendv_epi8(h, l, past);
}

/* What every pixel of the primitive shares, as vectors. */
typedef struct line_shade {
    const rast_shade_setup *sh;
    __m256 dzdx, dzdy, dwdx, dwdy, dcdx[4], dcdy[4], zmax;
    __m256i constant; /* the constant channels' bytes in place */
    __m256i keep;     /* all ones in the bytes of the channels that vary */
    bool all_constant, depth_test;
} line_shade;

static void line_shade_init(const rast_prim *p, const rast_block_target *t, line_shade *s)
{
    rast_block_job job;
    rast_block_steps(&p->s.shade, &job);
    s->sh = &p->s.shade;
    s->dzdx = _mm256_set1_ps(job.dzdx);
    s->dzdy = _mm256_set1_ps(job.dzdy);
    s->dwdx = _mm256_set1_ps(job.dwdx);
    s->dwdy = _mm256_set1_ps(job.dwdy);
    for (int i = 0; i < 4; i++) {
        s->dcdx[i] = _mm256_set1_ps(job.dcdx[i]);
        s->dcdy[i] = _mm256_set1_ps(job.dcdy[i]);
    }
    s->zmax = _mm256_set1_ps(t->zmax);
    uint32_t keep = ~rast_constant_bytes(s->sh->constant_mask), constant;
    memcpy(&constant, s->sh->constant, sizeof constant); /* little-endian RGBA */
    s->constant = _mm256_set1_epi32((int)(constant & ~keep));
    s->keep = _mm256_set1_epi32((int)keep);
    s->all_constant = s->sh->constant_mask == 0xfu;
    s->depth_test = (p->flags & RAST_PRIM_DEPTH_TEST) != 0;
}

/* The block corners of the eight pixels, in double. */
typedef struct corners {
    __m256d x[2], y[2]; /* lanes 0-3 and 4-7 */
} corners;

/* A plane's value at each lane's block corner, a0 + dadx x + dady y in
 * rast_plane_corner's order, times scale, rounded once to float. */
static __m256 plane_at(const rast_attr_plane *p, const corners *c, double scale)
{
    __m256d a0 = _mm256_set1_pd(p->a0), dx = _mm256_set1_pd(p->dadx);
    __m256d dy = _mm256_set1_pd(p->dady), k = _mm256_set1_pd(scale);
    __m128 half[2];
    for (int h = 0; h < 2; h++) {
        __m256d v = _mm256_add_pd(_mm256_add_pd(a0, _mm256_mul_pd(dx, c->x[h])),
                                  _mm256_mul_pd(dy, c->y[h]));
        half[h] = _mm256_cvtpd_ps(scale == 1.0 ? v : _mm256_mul_pd(v, k));
    }
    return _mm256_set_m128(half[1], half[0]);
}

/* corner + row step * row + column step * column, in that order. */
static __m256 step(__m256 corner, __m256 dady, __m256 row, __m256 dadx, __m256 col)
{
    return _mm256_add_ps(_mm256_add_ps(corner, _mm256_mul_ps(dady, row)), _mm256_mul_ps(dadx, col));
}

static __m256i unorm8(__m256 c)
{
    __m256 f = _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    return _mm256_cvtps_epi32(_mm256_mul_ps(f, _mm256_set1_ps(255.0f)));
}

/* The RGBA words of the eight pixels. */
static __m256i colours(const line_shade *s, const corners *c, __m256 row, __m256 col)
{
    if (s->all_constant) {
        return s->constant;
    }
    __m256 w = step(plane_at(&s->sh->oow, c, 1.0), s->dwdy, row, s->dwdx, col);
    __m256 ow = _mm256_div_ps(_mm256_set1_ps(1.0f), w);
    __m256i out = _mm256_setzero_si256();
    for (int i = 0; i < 4; i++) {
        if ((s->sh->constant_mask >> i) & 1u) {
            continue; /* its byte comes from s->constant */
        }
        __m256 cw = step(plane_at(&s->sh->cw[i], c, 1.0), s->dcdy[i], row, s->dcdx[i], col);
        __m256i v = unorm8(_mm256_mul_ps(cw, ow));
        out = _mm256_or_si256(out, _mm256_sllv_epi32(v, _mm256_set1_epi32(8 * i)));
    }
    return _mm256_or_si256(_mm256_and_si256(out, s->keep), s->constant);
}

/* The pixels (x, y) of the lanes in `active`: depth, test, colour. */
static void pixels(const line_shade *s, __m256i x, __m256i y, __m256i active, rast_block_target *t)
{
    const __m256i seven = _mm256_set1_epi32(RAST_BLOCK_SIZE - 1);
    __m256i bx = _mm256_andnot_si256(seven, x), by = _mm256_andnot_si256(seven, y);
    __m256 col = _mm256_cvtepi32_ps(_mm256_and_si256(x, seven));
    __m256 row = _mm256_cvtepi32_ps(_mm256_and_si256(y, seven));
    corners c;
    c.x[0] = _mm256_cvtepi32_pd(_mm256_castsi256_si128(bx));
    c.x[1] = _mm256_cvtepi32_pd(_mm256_extracti128_si256(bx, 1));
    c.y[0] = _mm256_cvtepi32_pd(_mm256_castsi256_si128(by));
    c.y[1] = _mm256_cvtepi32_pd(_mm256_extracti128_si256(by, 1));
    __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(y, _mm256_set1_epi32(t->width)), x);
    __m256 z = step(plane_at(&s->sh->z, &c, RAST_GL_DEPTH_SCALE), s->dzdy, row, s->dzdx, col);
    __m256 zc = _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), s->zmax);
    __m256i q = _mm256_cvtps_epi32(_mm256_mul_ps(zc, _mm256_set1_ps(16777215.0f)));
    __m256i pass = active;
    if (s->depth_test) {
        __m256i stored = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), (const int *)t->depth,
                                                     idx, active, 4);
        pass = _mm256_and_si256(active, _mm256_cmpgt_epi32(q, stored));
    }
    unsigned tested = (unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(active));
    unsigned bits = (unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(pass));
    t->tested += (unsigned)__builtin_popcount(tested);
    t->written += (unsigned)__builtin_popcount(bits);
    if (bits == 0) {
        return;
    }
    int32_t at[LANES], depth[LANES];
    uint32_t rgba[LANES];
    _mm256_storeu_si256((__m256i *)(void *)at, idx);
    _mm256_storeu_si256((__m256i *)(void *)depth, q);
    _mm256_storeu_si256((__m256i *)(void *)rgba, colours(s, &c, row, col));
    for (; bits != 0; bits &= bits - 1) {
        int k = __builtin_ctz(bits);
        size_t i = (size_t)at[k];
        if (s->depth_test) {
            t->depth[i] = (uint32_t)depth[k]; /* with the test off GL writes no depth either */
        }
        memcpy(t->rgba + 4 * i, &rgba[k], 4);
    }
}

bool rast_line_avx2(const rast_prim *p, int x0, int y0, int x1, int y1, rast_block_target *t)
{
    axis_walk w;
    if (!axis_walk_init(p, x0, y0, x1, y1, &w)) {
        return w.ax.u0 >= w.ax.u1; /* nothing to draw, or the block walk draws it */
    }
    line_shade s;
    line_shade_init(p, t, &s);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (int64_t u = w.ax.u0; u < w.ax.u1; u += LANES) {
        __m256i lo, hi;
        axis_group(&w, u, &lo, &hi);
        __m256i vu = _mm256_add_epi32(_mm256_set1_epi32((int)u), lane);
        /* The k-th pixel of each lane's span in layer k: one layer for a
         * line one pixel thick. */
        for (__m256i v = lo;; v = _mm256_add_epi32(v, _mm256_set1_epi32(1))) {
            __m256i active = _mm256_cmpgt_epi32(hi, v);
            if (_mm256_testz_si256(active, active)) {
                break;
            }
            if (w.ax.by_columns) {
                pixels(&s, vu, v, active, t);
            } else {
                pixels(&s, v, vu, active, t);
            }
        }
    }
    return true;
}
#endif
