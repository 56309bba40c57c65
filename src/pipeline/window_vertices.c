/*
 * Pass 1's second half for a run of vertices (notes §3.2.4): each clip
 * vertex's clip code, and for a vertex inside the volume its window
 * position (the divide by w, then T) and its position snapped to the
 * 1/256-pixel grid.
 *
 * Two vertices go through at once, one in each lane of a pair of doubles,
 * with every operation of rast_clip_code, rast_viewport_stage and
 * rast_snap_vertex in the same order in each lane (the tree builds with
 * -ffp-contract=off, so no product and sum are fused), so each lane's
 * result is the same bits the one-at-a-time functions give. A pair where
 * either vertex is not plainly inside and drawable (outside a plane, not
 * finite, too far to snap) goes through those functions instead.
 */
#include "pipeline/stages.h"

#include "pipeline/fixed.h"

typedef double f64x2 __attribute__((vector_size(16)));
typedef int64_t i64x2 __attribute__((vector_size(16)));

rast_status rast_window_vertex_snapped(const rast_clip_vertex *v, const rast_mat4 *t,
                                       rast_window_vertex *out, int64_t snap[2], int64_t no_snap)
{
    rast_status st = rast_viewport_stage(v, t, out);
    if (st == RAST_OK && !rast_snap_vertex(out, &snap[0], &snap[1])) {
        snap[0] = no_snap;
    }
    return st;
}

/* One vertex the scalar way: its code, and its window vertex when the
 * code is 0 (a vertex the viewport stage refuses is degenerate). */
static void one_vertex(const rast_clip_vertex *v, const rast_mat4 *t, unsigned *code,
                       rast_window_vertex *win, int64_t snap[2], int64_t no_snap)
{
    *code = rast_clip_code(v->clip);
    if (*code == 0 && rast_window_vertex_snapped(v, t, win, snap, no_snap) != RAST_OK) {
        *code = RAST_CLIP_DEGENERATE;
    }
}

/* -1 in the lanes where a, b, c and d are all finite: v - v is 0 for a
 * finite v and NaN otherwise, and a NaN makes the sum NaN. */
static inline i64x2 finite2(f64x2 a, f64x2 b, f64x2 c, f64x2 d)
{
    return ((a - a) + (b - b) + (c - c) + (d - d)) == 0.0;
}

/* fabs in each lane: the sign bit cleared. */
static inline f64x2 abs2(f64x2 v)
{
    const i64x2 magnitude = {INT64_MAX, INT64_MAX};
    return (f64x2)((i64x2)v & magnitude);
}

/* rast_round_half_even in each lane, as an integer (the scalar function's
 * double holds that integer exactly): the truncation, and one step away
 * from zero past halfway or at halfway from an odd value. Comparisons give
 * -1 for true, so the steps are subtracted and added the other way. */
static inline i64x2 round_half_even2(f64x2 v)
{
    i64x2 t = __builtin_convertvector(v, i64x2);
    f64x2 d = v - __builtin_convertvector(t, f64x2);
    i64x2 odd = -(t & 1);
    i64x2 up = (d > 0.5) | ((d == 0.5) & odd);
    i64x2 down = (d < -0.5) | ((d == -0.5) & odd);
    return t - up + down;
}

/* T with every entry in both lanes. */
typedef struct matrix2 {
    f64x2 m[4][4];
} matrix2;

/* Lane k of (x, y, z, 1) . T's column j: rast_vec4_mul_mat4's sum (1 . m
 * is m). */
static inline f64x2 column2(f64x2 x, f64x2 y, f64x2 z, const matrix2 *t, int j)
{
    return x * t->m[0][j] + y * t->m[1][j] + z * t->m[2][j] + t->m[3][j];
}

/* Vertices v[0] and v[1] in the lanes; false (nothing written) unless both
 * have code 0, pass the viewport stage and can be snapped. */
static bool two_vertices(const rast_clip_vertex *v, const matrix2 *t, rast_window_vertex *win,
                         int64_t *snap)
{
    f64x2 x = {v[0].clip.x, v[1].clip.x}, y = {v[0].clip.y, v[1].clip.y};
    f64x2 z = {v[0].clip.z, v[1].clip.z}, w = {v[0].clip.w, v[1].clip.w};
    /* rast_clip_code's six planes, its finiteness and w > 0. */
    i64x2 ok = (w - x >= 0.0) & (w + x >= 0.0) & (w - y >= 0.0) & (w + y >= 0.0) & (w + z >= 0.0) &
               (w - z >= 0.0) & (w > 0.0) & finite2(x, y, z, w);
    /* rast_perspective_divide. Its test that the results are finite always
     * passes here: |x|, |y|, |z| <= w with w > 0 puts them within [-1, 1]. */
    f64x2 cx = x / w, cy = y / w, cz = z / w;
    /* T and rast_viewport_stage's checks. */
    f64x2 wx = column2(cx, cy, cz, t, 0), wy = column2(cx, cy, cz, t, 1);
    f64x2 wz = column2(cx, cy, cz, t, 2), ww = column2(cx, cy, cz, t, 3);
    ok &= (ww != 0.0) & finite2(wx, wy, wz, wz);
    if ((ww[0] != 1.0) | (ww[1] != 1.0)) {
        wx /= ww; /* the scalar stage skips this division by 1, which changes nothing */
        wy /= ww;
        wz /= ww;
    }
    /* rast_snap_vertex's rast_window_coord_ok: |c| <= reach fails for
     * infinities and NaN, so it is the finiteness test too. */
    ok &= (abs2(wx) <= RAST_MAX_WINDOW_COORD) & (abs2(wy) <= RAST_MAX_WINDOW_COORD);
    if ((ok[0] & ok[1]) != -1) {
        return false;
    }
    f64x2 oow = 1.0 / w;
    i64x2 sx = round_half_even2((wx - 0.5) * (double)RAST_SUBPIXEL_ONE);
    i64x2 sy = round_half_even2((wy - 0.5) * (double)RAST_SUBPIXEL_ONE);
    for (int k = 0; k < 2; k++) {
        win[k].x = wx[k];
        win[k].y = wy[k];
        win[k].z = wz[k];
        win[k].oow = oow[k];
        win[k].color = v[k].color;
        snap[2 * k] = sx[k];
        snap[2 * k + 1] = sy[k];
    }
    return true;
}

void rast_window_vertices(const rast_clip_vertex *clip, const rast_mat4 *t, size_t first,
                          size_t end, unsigned *code, rast_window_vertex *win, int64_t *snap,
                          int64_t no_snap)
{
    const rast_mat4 m = *t; /* a copy the stores cannot alias */
    matrix2 m2;
    for (int r = 0; r < 4; r++) {
        for (int j = 0; j < 4; j++) {
            m2.m[r][j] = (f64x2){m.m[r][j], m.m[r][j]};
        }
    }
    size_t i = first;
    for (; i + 2 <= end; i += 2) {
        if (two_vertices(&clip[i], &m2, &win[i], &snap[2 * i])) {
            code[i] = 0;
            code[i + 1] = 0;
            continue;
        }
        one_vertex(&clip[i], &m, &code[i], &win[i], &snap[2 * i], no_snap);
        one_vertex(&clip[i + 1], &m, &code[i + 1], &win[i + 1], &snap[2 * i + 2], no_snap);
    }
    if (i < end) {
        one_vertex(&clip[i], &m, &code[i], &win[i], &snap[2 * i], no_snap);
    }
}
