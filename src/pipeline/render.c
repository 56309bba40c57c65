/*
 * rast_renderer: the whole pipeline over a scene (see rast/pipeline.h).
 *
 * Every object is drawn in order, in three passes that hand their results
 * one way:
 *   1. vertex: every vertex to clip coordinates, and its clip code;
 *   2. clip: primitives assembled from the indices; those inside the volume
 *      go on as they are, the others are clipped (new vertices appended);
 *      every vertex that is drawn is divided by w and taken through T;
 *   3. setup: each primitive is set up and queued, in order, for the tiler
 *      (pipeline/tiler.h), whose worker threads clear the framebuffer to
 *      the background (depth 0) tile by tile and rasterise into it.
 * The work buffers and the tiler belong to the renderer and are kept from
 * frame to frame: once they have grown, a frame allocates nothing.
 */
#include "pipeline/stages.h"

#include "pipeline/block.h"
#include "pipeline/color.h"
#include "pipeline/depth.h"
#include "pipeline/history.h"
#include "pipeline/tiler.h"
#include "pipeline/trace_triangle.h"

#include "rast/labels.h"
#include "rast/window2d.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct work {
    rast_clip_vertex *clip;
    unsigned *code;
    size_t clip_cap, code_cap;
    rast_window_vertex *win;
    /* For each window vertex, its snapped x and y (rast_snap_vertex), or
     * NO_SNAP in x when it has none. */
    int64_t *snap;
    size_t win_cap, win_count, snap_cap;
    uint32_t *prim;
    size_t prim_cap, prim_count, piece_count; /* indices, and primitives */
    /* For each primitive in prim, the mesh primitive it came from: the
     * pieces of one clipped triangle are counted as that one triangle. */
    uint32_t *source;
    size_t source_cap;
    /* Two-sided lighting (back_on): for each window vertex, its colour lit
     * with the normal reversed, which a triangle seen from behind takes. */
    rast_color *back;
    size_t back_cap;
    bool back_on;
    /* Every vertex of the object lies inside the volume, so pass 2 was
     * skipped: the pieces are the mesh's own triangles (pieces_of). */
    bool all_inside;
} work;

struct rast_renderer {
    int threads;
    rast_tiler *tiler;
    work w;
};

typedef struct render_ctx {
    const rast_scene *scene;
    rast_framebuffer *fb;
    rast_render_stats *stats;
    rast_tiler *tiler;
    rast_trace_state trace;
    bool tracing;
    /* The triangle trace: its state, and whether the object being drawn
     * has its triangles traced (trace_triangle.h). */
    rast_triangle_trace tri;
    bool tracing_triangles;
    bool trace_one;      /* rast_render_options.trace_one_object */
    size_t trace_object; /* and its object */
    work *w;
    uint32_t object;               /* the object being drawn */
    rast_object_outcome outcome;   /* the object's, as it is drawn */
    rast_object_outcome *outcomes; /* rast_render_options.outcomes */
} render_ctx;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* Room for `need` elements of `size` bytes in the block `old` holding *cap:
 * *out is the (possibly moved) block. Grows geometrically. */
static rast_status grow(void *old, size_t *cap, size_t need, size_t size, void **out,
                        rast_error *err)
{
    *out = old;
    if (need <= *cap) {
        return RAST_OK;
    }
    size_t n = *cap < 64 ? 64 : *cap;
    while (n < need) {
        n = n > SIZE_MAX / 2 ? need : n * 2;
    }
    void *q = n > SIZE_MAX / size ? NULL : realloc(old, n * size);
    if (q == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the pipeline");
    }
    *out = q;
    *cap = n;
    return RAST_OK;
}

static rast_status reserve_clip(work *w, size_t n, rast_error *err)
{
    void *p = NULL;
    rast_status st = grow(w->clip, &w->clip_cap, n, sizeof *w->clip, &p, err);
    w->clip = p;
    if (st == RAST_OK) {
        st = grow(w->code, &w->code_cap, n, sizeof *w->code, &p, err);
        w->code = p;
    }
    return st;
}

#define NO_SNAP INT64_MIN

static rast_status reserve_win(work *w, size_t n, rast_error *err)
{
    void *p = NULL;
    rast_status st = grow(w->win, &w->win_cap, n, sizeof *w->win, &p, err);
    w->win = p;
    if (st == RAST_OK) {
        st = grow(w->snap, &w->snap_cap, 2 * n, sizeof *w->snap, &p, err);
        w->snap = p;
    }
    if (st == RAST_OK && w->back_on) {
        st = grow(w->back, &w->back_cap, n, sizeof *w->back, &p, err);
        w->back = p;
    }
    return st;
}

/* Window vertex i: T of clip vertex v, and its snapped position. */
static rast_status window_vertex(work *w, size_t i, const rast_clip_vertex *v, const rast_mat4 *t)
{
    return rast_window_vertex_snapped(v, t, &w->win[i], &w->snap[2 * i], NO_SNAP);
}

static void work_free(work *w)
{
    free(w->clip);
    free(w->code);
    free(w->win);
    free(w->snap);
    free(w->prim);
    free(w->source);
    free(w->back);
    memset(w, 0, sizeof *w);
}

/* Room for `indices` primitive indices and `pieces` sources. */
static rast_status reserve_prims(work *w, size_t indices, size_t pieces, rast_error *err)
{
    void *p = NULL;
    rast_status st = grow(w->prim, &w->prim_cap, indices, sizeof *w->prim, &p, err);
    w->prim = p;
    if (st == RAST_OK) {
        st = grow(w->source, &w->source_cap, pieces, sizeof *w->source, &p, err);
        w->source = p;
    }
    return st;
}

/* Append one primitive of n indices, a piece of mesh primitive `source`. */
static rast_status push_prim(work *w, const uint32_t *idx, size_t n, size_t source, rast_error *err)
{
    size_t count = w->piece_count;
    rast_status st = RAST_OK;
    /* Only clipping can outgrow what render_object reserved. */
    if (w->prim_count + n > w->prim_cap || count >= w->source_cap) {
        st = reserve_prims(w, w->prim_count + n, count + 1, err);
    }
    if (st == RAST_OK) {
        for (size_t k = 0; k < n; k++) { /* n <= 3: no call to memcpy */
            w->prim[w->prim_count + k] = idx[k];
        }
        w->prim_count += n;
        w->piece_count++;
        w->source[count] = (uint32_t)source;
    }
    return st;
}

/* Divide and map n clipped vertices to new window vertices; *first is the
 * index of the first. false when one cannot be divided (then none is kept). */
static rast_status append_window(render_ctx *c, const rast_clip_vertex *v, size_t n,
                                 const rast_mat4 *t, uint32_t *first, bool *ok, rast_error *err)
{
    work *w = c->w;
    if (w->win_count + n > UINT32_MAX) {
        return rast_error_set(err, RAST_ELIMIT, "error: too many clipped vertices");
    }
    rast_status st = reserve_win(w, w->win_count + n, err);
    if (st != RAST_OK) {
        return st;
    }
    *ok = true;
    for (size_t i = 0; i < n; i++) {
        if (window_vertex(w, w->win_count + i, &v[i], t) != RAST_OK) {
            *ok = false;
            return RAST_OK;
        }
    }
    *first = (uint32_t)w->win_count;
    w->win_count += n;
    return RAST_OK;
}

static size_t prim_size(rast_primitive p)
{
    return p == RAST_TRIANGLES ? 3 : p == RAST_LINES ? 2 : 1;
}

static rast_status check_mesh(const rast_object *obj, rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    size_t per = prim_size(m->primitive);
    if (m->index_count % per != 0) {
        return rast_error_at_loc(err, RAST_EINVAL, obj->loc, "%zu indices do not make whole %s",
                                 m->index_count,
                                 per == 3   ? "triangles"
                                 : per == 2 ? "lines"
                                            : "points");
    }
    if (m->vertex_count > UINT32_MAX || (m->vertex_count > 0 && m->positions == NULL) ||
        (m->index_count > 0 && m->indices == NULL)) {
        return rast_error_at_loc(err, RAST_EINVAL, obj->loc, "malformed mesh");
    }
    /* The largest index first, in a loop without branches that the
     * compiler turns into vector code (this runs every frame over every
     * index); the first bad index only when there is one. */
    uint32_t largest = 0;
    for (size_t i = 0; i < m->index_count; i++) {
        largest = m->indices[i] > largest ? m->indices[i] : largest;
    }
    if (m->index_count == 0 || largest < m->vertex_count) {
        return RAST_OK;
    }
    size_t bad = 0;
    while (m->indices[bad] < m->vertex_count) {
        bad++;
    }
    return rast_error_at_loc(err, RAST_EINVAL, obj->loc, "index %u is past the %zu vertices",
                             (unsigned)m->indices[bad], m->vertex_count);
}

/* Two-sided lighting: the back colours of a clipped triangle's new window
 * vertices first .. first + n - 1. The clipper runs again on the same
 * positions with the back colours: its vertices and their t are the same,
 * so each new vertex gets the back colour interpolated as its colour was. */
static void clip_back_colours(work *w, const uint32_t *idx, unsigned planes, bool flat,
                              uint32_t first, size_t n)
{
    rast_clip_vertex in[3], poly[RAST_CLIP_MAX_VERTICES];
    for (int k = 0; k < 3; k++) {
        in[k] = w->clip[idx[k]];
        in[k].color = w->back[idx[k]];
    }
    if (rast_clip_triangle(in, planes, flat, poly) != n) {
        return; /* cannot happen: the same positions clip the same way */
    }
    for (size_t k = 0; k < n; k++) {
        w->back[first + k] = poly[k].color;
    }
}

/* Pass 2 for one triangle that is not wholly inside: its pieces, or none
 * (then it counts as outside the volume). */
static rast_status clip_triangle(render_ctx *c, const rast_object *obj, size_t source,
                                 unsigned planes, const rast_mat4 *t, rast_error *err)
{
    const work *w = c->w;
    const uint32_t *idx = obj->mesh.indices + 3 * source;
    rast_clip_vertex in[3] = {w->clip[idx[0]], w->clip[idx[1]], w->clip[idx[2]]};
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    size_t n = rast_clip_triangle(in, planes, obj->shading == RAST_SHADE_FLAT, poly);
    if (c->tracing_triangles) {
        rast_trace_triangle_clipped(&c->tri, in, planes, n);
    }
    if (n < 3) {
        c->stats->triangles_outside++;
        return RAST_OK;
    }
    uint32_t first = 0;
    bool ok = false;
    rast_status st = append_window(c, poly, n, t, &first, &ok, err);
    if (st == RAST_OK && !ok) {
        c->stats->triangles_outside++;
    }
    if (st == RAST_OK && ok && w->back_on) {
        clip_back_colours(c->w, idx, planes, obj->shading == RAST_SHADE_FLAT, first, n);
    }
    for (size_t k = 2; st == RAST_OK && ok && k < n; k++) {
        uint32_t tri[3] = {first + (uint32_t)k - 1, first + (uint32_t)k, first};
        st = push_prim(c->w, tri, 3, source, err);
    }
    return st;
}

static rast_status clip_line(render_ctx *c, const rast_object *obj, size_t source,
                             const rast_mat4 *t, rast_error *err)
{
    const uint32_t *idx = obj->mesh.indices + 2 * source;
    const work *w = c->w;
    rast_clip_vertex out[2];
    if (!rast_clip_segment(&w->clip[idx[0]], &w->clip[idx[1]], w->code[idx[0]], w->code[idx[1]],
                           out)) {
        return RAST_OK;
    }
    if (obj->shading == RAST_SHADE_FLAT) {
        out[1].color = w->clip[idx[1]].color;
    }
    uint32_t first = 0;
    bool ok = false;
    rast_status st = append_window(c, out, 2, t, &first, &ok, err);
    if (st == RAST_OK && ok) {
        uint32_t seg[2] = {first, first + 1};
        st = push_prim(c->w, seg, 2, source, err);
    }
    return st;
}

/* Pass 2 for the mesh primitives first .. end - 1: primitives in,
 * primitives inside the volume out. */
static rast_status clip_range(render_ctx *c, const rast_object *obj, const rast_mat4 *t,
                              size_t first, size_t end, rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    work *w = c->w;
    size_t per = prim_size(m->primitive);
    rast_status st = RAST_OK;
    for (size_t p = first; st == RAST_OK && p < end; p++) {
        const uint32_t *idx = m->indices + p * per;
        unsigned any = 0, all = ~0u;
        for (size_t k = 0; k < per; k++) {
            any |= w->code[idx[k]];
            all &= w->code[idx[k]];
        }
        if (c->tracing_triangles) {
            unsigned code[3] = {w->code[idx[0]], w->code[idx[1]], w->code[idx[2]]};
            rast_trace_triangle_begin(&c->tri, p, idx, code);
            if (any == 0 || (any & RAST_CLIP_DEGENERATE) != 0 ||
                (all & RAST_CLIP_PLANES_MASK) != 0) {
                rast_trace_triangle_unclipped(&c->tri, any, all);
            }
        }
        if (m->primitive == RAST_TRIANGLES) {
            c->stats->triangles_in++;
        } else if (m->primitive == RAST_LINES) {
            c->stats->lines_in++;
        } else {
            c->stats->points_in++;
        }
        if (any == 0) {
            st = push_prim(w, idx, per, p, err); /* trivially inside */
            continue;
        }
        if ((any & RAST_CLIP_DEGENERATE) != 0 || (all & RAST_CLIP_PLANES_MASK) != 0 ||
            m->primitive == RAST_POINTS) {
            if (m->primitive == RAST_TRIANGLES) {
                c->stats->triangles_outside++; /* wholly outside one plane */
            }
            unsigned beyond = all & RAST_CLIP_PLANES_MASK;
            if (beyond != 0) {
                c->outcome.outside[__builtin_ctz(beyond)]++;
            }
            continue;
        }
        if (m->primitive == RAST_TRIANGLES) {
            c->stats->triangles_clipped++;
            st = clip_triangle(c, obj, p, any, t, err);
        } else {
            st = clip_line(c, obj, p, t, err);
        }
    }
    return st;
}

static rast_status clip_pass(render_ctx *c, const rast_object *obj, const rast_mat4 *t,
                             rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    return clip_range(c, obj, t, 0, m->index_count / prim_size(m->primitive), err);
}

/* What became of one mesh triangle, from its pieces' setup results: drawn
 * when any piece was, else culled when any piece was, else empty. */
typedef enum triangle_fate { FATE_EMPTY, FATE_CULLED, FATE_DRAWN } triangle_fate;

/* The mesh triangles of a run of pieces, by fate. */
typedef struct triangle_counts {
    uint64_t drawn, culled, empty;
} triangle_counts;

static void count_triangle(triangle_counts *n, triangle_fate fate)
{
    if (fate == FATE_DRAWN) {
        n->drawn++;
    } else if (fate == FATE_CULLED) {
        n->culled++;
    } else {
        n->empty++;
    }
}

static void add_counts(rast_render_stats *stats, const triangle_counts *n)
{
    stats->triangles_drawn += n->drawn;
    stats->triangles_culled += n->culled;
    stats->triangles_empty += n->empty;
}

static rast_status out_of_memory(rast_error *err)
{
    return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the renderer");
}

/* Where set-up primitives are queued: the tiler's own queue (batch NULL),
 * or the batch of a setup task (rast_tiler_setup). */
typedef struct prim_sink {
    rast_tiler *tiler;
    rast_batch *batch;
} prim_sink;

/* Queue the primitive just set up in the sink's next slot *slot (nothing
 * when its box misses the framebuffer). Once it is queued *slot is NULL:
 * the next primitive needs a new slot. One that is not queued leaves the
 * slot to the next primitive, so a new slot is asked for only after a
 * commit (the tiler would return the same one). */
static inline __attribute__((always_inline)) rast_status
emit(const render_ctx *c, const prim_sink *sink, rast_prim **slot, bool depth_test, rast_error *err)
{
    rast_prim *p = *slot;
    if (p->s.covered && p->s.cover == 0) {
        return RAST_OK; /* a small box with no pixel centre inside */
    }
    if (!rast_prim_finish(p, depth_test, c->fb->width, c->fb->height)) {
        return RAST_OK;
    }
    *slot = NULL;
    return sink->batch != NULL ? rast_batch_commit(sink->tiler, sink->batch, err)
                               : rast_tiler_commit(sink->tiler, err);
}

/* The slot the next primitive is set up in: *slot, or a new one. */
static inline __attribute__((always_inline)) rast_prim *slot_for_next(const prim_sink *sink,
                                                                      rast_prim **slot)
{
    if (*slot == NULL) {
        *slot = sink->batch != NULL ? rast_batch_next(sink->batch) : rast_tiler_next(sink->tiler);
    }
    return *slot;
}

/* Whether a triangle is clockwise in window coordinates: GL's back face,
 * which two-sided lighting gives its back colours (setup decides the same
 * facing from the same snapped corners). */
static bool seen_from_behind(const int64_t *const snapped[3])
{
    int64_t x[3] = {snapped[0][0], snapped[1][0], snapped[2][0]};
    int64_t y[3] = {snapped[0][1], snapped[1][1], snapped[2][1]};
    return rast_snapped_area(x, y) < 0;
}

/* The triangle pieces pass 3 draws: the index triples (count indices)
 * and for each piece its mesh triangle (NULL: piece k is triangle k). */
typedef struct pieces {
    const uint32_t *idx;
    const uint32_t *source;
    size_t count;
} pieces;

static pieces pieces_of(const work *w, const rast_object *obj)
{
    if (w->all_inside) {
        pieces own = {obj->mesh.indices, NULL, obj->mesh.index_count};
        return own;
    }
    pieces clipped = {w->prim, w->source, w->prim_count};
    return clipped;
}

static uint32_t piece_source(const pieces *ps, size_t k)
{
    return ps->source != NULL ? ps->source[k] : (uint32_t)k;
}

/* Set up pieces [from, end) into the sink, counting their mesh triangles
 * into n; `from` and `end` lie between two mesh triangles' pieces. The
 * triangle trace, when on, numbers the pieces from `from`. */
static rast_status setup_triangles(render_ctx *c, const rast_object *obj, const pieces *ps,
                                   size_t from, size_t end, const prim_sink *sink,
                                   triangle_counts *n, rast_error *err)
{
    const work *w = c->w;
    /* Counted here and added to *n at the end: n may share a cache line
     * with what other threads' tasks write. */
    triangle_counts counts = {0, 0, 0};
    triangle_fate fate = FATE_EMPTY;
    rast_status st = RAST_OK;
    rast_prim *next = NULL;
    uint32_t previous = 0; /* the source of the piece before */
    for (size_t k = from; st == RAST_OK && k < end; k++) {
        uint32_t source = piece_source(ps, k);
        if (k > from && source != previous) {
            count_triangle(&counts, fate); /* the previous triangle's last piece */
            fate = FATE_EMPTY;
        }
        previous = source;
        const uint32_t *idx = ps->idx + 3 * k;
        const rast_window_vertex *v[3] = {&w->win[idx[0]], &w->win[idx[1]], &w->win[idx[2]]};
        const int64_t *snapped[3] = {&w->snap[2 * idx[0]], &w->snap[2 * idx[1]],
                                     &w->snap[2 * idx[2]]};
        rast_setup_result r =
            (snapped[0][0] == NO_SNAP || snapped[1][0] == NO_SNAP || snapped[2][0] == NO_SNAP)
                ? RAST_SETUP_OUT_OF_RANGE
                : RAST_SETUP_OK;
        rast_prim *slot = slot_for_next(sink, &next); /* set up in place */
        if (slot == NULL) {
            return out_of_memory(err);
        }
        rast_window_vertex behind[3];
        if (r == RAST_SETUP_OK && w->back_on && seen_from_behind(snapped)) {
            for (int i = 0; i < 3; i++) {
                behind[i] = *v[i];
                behind[i].color = w->back[idx[i]];
                v[i] = &behind[i];
            }
        }
        if (r == RAST_SETUP_OK) {
            r = rast_setup_triangle_snapped(v, snapped, obj->cull, obj->shading, &slot->s);
        }
        slot->object = c->object;
        slot->source = source;
        if (c->tracing_triangles) {
            rast_trace_triangle_piece(&c->tri, k - from, v, snapped, obj->cull, r, slot);
        }
        if (r == RAST_SETUP_OK) {
            st = emit(c, sink, &next, obj->depth_test, err);
            fate = FATE_DRAWN;
        } else if (r == RAST_SETUP_CULLED && fate == FATE_EMPTY) {
            fate = FATE_CULLED;
        }
    }
    if (end > from) {
        count_triangle(&counts, fate);
    }
    n->drawn += counts.drawn;
    n->culled += counts.culled;
    n->empty += counts.empty;
    return st;
}

/* Pieces a setup task takes (a few more when a mesh triangle's pieces
 * straddle the cut). Runs shorter than two tasks are set up on the calling
 * thread alone. */
#define SETUP_TASK 2048

/* A run of pieces set up by parallel tasks (rast_tiler_setup). */
typedef struct setup_job {
    render_ctx *c; /* only read: its tasks run no trace */
    const rast_object *obj;
    pieces ps;
    size_t from, end;
    triangle_counts counts[RAST_TILER_ROUND]; /* per slot (task % RAST_TILER_ROUND) */
} setup_job;

/* Task k's first piece: the first from SETUP_TASK k on that starts a mesh
 * triangle, so that each triangle's pieces are one task's. */
static size_t task_start(const setup_job *j, size_t task)
{
    size_t k = j->from + task * SETUP_TASK;
    if (k >= j->end) {
        return j->end;
    }
    while (k > j->from && k < j->end && piece_source(&j->ps, k) == piece_source(&j->ps, k - 1)) {
        k++;
    }
    return k;
}

static rast_status setup_task(void *ctx, size_t task, rast_batch *b, rast_error *err)
{
    setup_job *j = ctx;
    size_t from = task_start(j, task), end = task_start(j, task + 1);
    rast_status st = rast_batch_reserve(b, end - from, err);
    if (st != RAST_OK) {
        return st;
    }
    prim_sink sink = {j->c->tiler, b};
    return setup_triangles(j->c, j->obj, &j->ps, from, end, &sink,
                           &j->counts[task % RAST_TILER_ROUND], err);
}

/* Pass 3 for the triangle pieces from piece `from` on: in parallel tasks
 * when there are many and no trace follows them one by one. */
static rast_status raster_triangles(render_ctx *c, const rast_object *obj, size_t from,
                                    rast_error *err)
{
    const pieces ps = pieces_of(c->w, obj);
    size_t end = ps.count / 3;
    rast_status st;
    if (!c->tracing_triangles && end > from && end - from >= 2 * SETUP_TASK) {
        setup_job job = {c, obj, ps, from, end, {{0, 0, 0}}};
        size_t tasks = (end - from + SETUP_TASK - 1) / SETUP_TASK;
        st = rast_tiler_setup(c->tiler, setup_task, &job, tasks, err);
        for (int k = 0; k < RAST_TILER_ROUND; k++) {
            add_counts(c->stats, &job.counts[k]);
        }
        return st;
    }
    triangle_counts n = {0, 0, 0};
    prim_sink sink = {c->tiler, NULL};
    st = setup_triangles(c, obj, &ps, from, end, &sink, &n, err);
    add_counts(c->stats, &n);
    return st;
}

/* Pass 3. */
static rast_status raster_pass(render_ctx *c, const rast_object *obj, rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    const work *w = c->w;
    if (m->primitive == RAST_TRIANGLES) {
        return raster_triangles(c, obj, 0, err);
    }
    size_t per = prim_size(m->primitive);
    rast_status st = RAST_OK;
    rast_prim *next = NULL;
    prim_sink sink = {c->tiler, NULL};
    for (size_t p = 0; st == RAST_OK && p + per <= w->prim_count; p += per) {
        const uint32_t *idx = w->prim + p;
        rast_prim *slot = slot_for_next(&sink, &next); /* set up in place */
        if (slot == NULL) {
            return out_of_memory(err);
        }
        slot->object = c->object;
        slot->source = w->source[p / per];
        rast_setup_result r = (m->primitive == RAST_LINES)
                                  ? rast_setup_line(&w->win[idx[0]], &w->win[idx[1]], obj->shading,
                                                    c->fb->height, &slot->s)
                                  : rast_setup_point(&w->win[idx[0]], c->fb->height, &slot->s);
        if (r != RAST_SETUP_OK) {
            continue;
        }
        st = emit(c, &sink, &next, obj->depth_test, err);
        if (m->primitive == RAST_LINES) {
            c->stats->lines_drawn++;
        } else {
            c->stats->points_drawn++;
        }
    }
    return st;
}

/* An error of the stages (out of memory, a limit) names no place: put it
 * at the object's statement, as the scene reader's errors are. */
static rast_status locate_error(rast_status st, const rast_object *obj, rast_error *err)
{
    if (st == RAST_OK || err == NULL || obj->loc.file == NULL ||
        strncmp(err->message, "error: ", 7) != 0) {
        return st;
    }
    char msg[RAST_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err->message + 7);
    return rast_error_at(err, st, obj->loc.file, obj->loc.line, obj->loc.col, "%s", msg);
}

/* Pass 1 for one object, split into tasks of VERTEX_TASK vertices that the
 * worker threads share: clip coordinates and clip codes, then window
 * coordinates for the vertices inside the volume (clipped primitives
 * append their own vertices after these in pass 2). */
#define VERTEX_TASK 2048

typedef struct vertex_job {
    const rast_mesh *mesh;
    rast_mat4 to_clip, t;
    work *w;
    const rast_vertex_lighting *lit; /* NULL: the object is not lit */
} vertex_job;

static void vertex_task(void *ctx, size_t task)
{
    const vertex_job *job = ctx;
    work *w = job->w;
    size_t first = task * VERTEX_TASK;
    size_t end = first + VERTEX_TASK < job->mesh->vertex_count ? first + VERTEX_TASK
                                                               : job->mesh->vertex_count;
    rast_vertex_stage_range(job->mesh, &job->to_clip, w->clip, first, end);
    if (job->lit != NULL) {
        rast_light_vertices(job->lit, job->mesh, w->clip, first, end);
    }
    if (job->lit != NULL && w->back_on) {
        rast_light_vertices_back(job->lit, job->mesh, w->back, first, end);
    }
    rast_window_vertices(w->clip, &job->t, first, end, w->code, w->win, w->snap, NO_SNAP);
}

/* Whether every vertex has clip code 0: inside all six planes, with
 * window coordinates. */
static bool codes_all_inside(const unsigned *code, size_t vertices)
{
    unsigned any = 0;
    for (size_t i = 0; i < vertices; i++) {
        any |= code[i];
    }
    return any == 0;
}

/* Whether every vertex of the object's mesh has w <= 0 in clip
 * coordinates: it lies behind the eye (with the notes' N, w is the eye's
 * -z). */
static bool behind_eye(const work *w, size_t vertices)
{
    for (size_t i = 0; i < vertices; i++) {
        if (w->clip[i].clip.w > 0.0) {
            return false;
        }
    }
    return vertices > 0;
}

/* The object's outcome: its counts from the difference of the stats
 * before and after it. */
static void finish_outcome(render_ctx *c, const rast_render_stats *before, const rast_mesh *m)
{
    const rast_render_stats *s = c->stats;
    rast_object_outcome *o = &c->outcome;
    o->primitives = (s->triangles_in - before->triangles_in) + (s->lines_in - before->lines_in) +
                    (s->points_in - before->points_in);
    o->drawn = (s->triangles_drawn - before->triangles_drawn) +
               (s->lines_drawn - before->lines_drawn) + (s->points_drawn - before->points_drawn);
    o->culled = s->triangles_culled - before->triangles_culled;
    o->empty = s->triangles_empty - before->triangles_empty;
    o->behind_eye = o->drawn == 0 && behind_eye(c->w, m->vertex_count);
}

/* Passes 2 and 3 one triangle at a time, each drawn before the next is
 * traced so that its pixels are counted by the rasteriser itself; past the
 * trace's limit the rest of the object goes through as usual. */
static rast_status traced_triangles(render_ctx *c, const rast_object *obj, const rast_mat4 *t,
                                    rast_error *err)
{
    work *w = c->w;
    size_t count = obj->mesh.index_count / 3, p = 0;
    rast_status st = RAST_OK;
    rast_tiler_sync(c->tiler, &c->tri.tested, &c->tri.written);
    for (; st == RAST_OK && p < count && c->tri.printed < c->tri.limit; p++) {
        size_t from = w->piece_count;
        st = clip_range(c, obj, t, p, p + 1, err);
        if (st == RAST_OK && w->piece_count > from) {
            st = raster_triangles(c, obj, from, err);
            uint64_t tested = 0, written = 0;
            rast_tiler_sync(c->tiler, &tested, &written);
            rast_trace_triangle_pixels(&c->tri, tested, written, obj->depth_test);
        }
        c->tri.printed++;
    }
    c->tracing_triangles = false;
    if (st == RAST_OK && p < count) {
        rast_trace_triangle_stop(&c->tri);
        size_t from = w->piece_count;
        st = clip_range(c, obj, t, p, count, err);
        if (st == RAST_OK) {
            st = raster_triangles(c, obj, from, err);
        }
    }
    return st;
}

/* Whether the trace follows object `index`. */
static bool traced(const render_ctx *c, size_t index)
{
    return c->tracing && (!c->trace_one || index == c->trace_object);
}

static rast_status render_object(render_ctx *c, size_t index, rast_error *err)
{
    const rast_object *obj = &c->scene->objects[index];
    c->object = (uint32_t)index;
    rast_object_matrices mats;
    rast_status st = rast_object_matrices_of(c->scene, index, &mats, err);
    if (st == RAST_OK) {
        st = check_mesh(obj, err);
    }
    if (st != RAST_OK) {
        return st;
    }
    if (traced(c, index) && !c->trace.stopped) {
        rast_trace_object(&c->trace, c->scene, index, &mats);
    }
    const rast_mesh *m = &obj->mesh;
    work *w = c->w;
    rast_render_stats before = *c->stats;
    memset(&c->outcome, 0, sizeof c->outcome);

    double t0 = now_ms();
    rast_vertex_lighting lit;
    bool lit_on = rast_lighting_prepare(c->scene, obj, &mats, &lit);
    w->back_on = lit_on && c->scene->lighting.two_sided;
    st = reserve_clip(w, m->vertex_count, err);
    if (st == RAST_OK) {
        st = reserve_win(w, m->vertex_count, err);
    }
    if (st != RAST_OK) {
        return st;
    }
    vertex_job job = {m, rast_object_clip_matrix(&mats), mats.t, w, lit_on ? &lit : NULL};
    size_t tasks = (m->vertex_count + VERTEX_TASK - 1) / VERTEX_TASK;
    if (tasks > 1) {
        rast_tiler_parallel(c->tiler, vertex_task, &job, tasks);
    } else if (tasks == 1) {
        vertex_task(&job, 0);
    }
    double t1 = now_ms();
    w->win_count = m->vertex_count;
    w->prim_count = 0;
    w->piece_count = 0;
    /* Room for every primitive as it is: only clipping adds more. */
    st = reserve_prims(w, m->index_count, m->index_count / prim_size(m->primitive), err);
    if (st != RAST_OK) {
        return st;
    }
    c->tracing_triangles = traced(c, index) && m->primitive == RAST_TRIANGLES && !c->tri.stopped;
    c->tri.t = &mats.t;
    double t2 = t1;
    /* A mesh wholly inside the volume (the common case) needs no clip
     * pass: every triangle is drawn as it is, from the mesh's indices. */
    w->all_inside = !c->tracing_triangles && m->primitive == RAST_TRIANGLES &&
                    codes_all_inside(w->code, m->vertex_count);
    if (c->tracing_triangles) {
        st = traced_triangles(c, obj, &mats.t, err);
    } else if (w->all_inside) {
        c->stats->triangles_in += m->index_count / 3;
        st = raster_pass(c, obj, err);
    } else {
        st = clip_pass(c, obj, &mats.t, err);
        t2 = now_ms();
        if (st == RAST_OK) {
            st = raster_pass(c, obj, err);
        }
    }
    double t3 = now_ms();
    c->stats->ms_vertex += t1 - t0;
    c->stats->ms_clip += t2 - t1;
    c->stats->ms_raster += t3 - t2;
    if (st == RAST_OK && c->outcomes != NULL) {
        finish_outcome(c, &before, m);
        c->outcomes[index] = c->outcome;
    }
    return st;
}

static rast_status check_inputs(const rast_scene *scene, const rast_framebuffer *fb,
                                rast_error *err)
{
    if (scene == NULL || fb == NULL || fb->rgba == NULL || fb->depth == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: nothing to render into");
    }
    if (fb->width != scene->width || fb->height != scene->height) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: the framebuffer is %dx%d but the scene is %dx%d", fb->width,
                              fb->height, scene->width, scene->height);
    }
    if (scene->object_count > 0 && scene->objects == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: the scene lists objects it does not hold");
    }
    const rast_viewport *vp = &scene->viewport;
    if (!isfinite(vp->x0) || !isfinite(vp->y0) || !isfinite(vp->w) || !isfinite(vp->h)) {
        return rast_error_set(err, RAST_EINVAL, "error: the viewport is not finite");
    }
    /* Every vertex drawn lies inside the viewport, so this bounds the window
     * coordinates setup has to hold in integers. */
    if (fabs(vp->x0) + fabs(vp->w) / 2 > RAST_MAX_WINDOW_COORD ||
        fabs(vp->y0) + fabs(vp->h) / 2 > RAST_MAX_WINDOW_COORD) {
        return rast_error_set(err, RAST_ELIMIT,
                              "error: the viewport reaches past %.0f pixels from the origin",
                              RAST_MAX_WINDOW_COORD);
    }
    if (!rast_depth_range_valid(vp->zr)) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: the depth range ZR = %g must be positive and below 2^32",
                              vp->zr);
    }
    return RAST_OK;
}

int rast_default_threads(void)
{
    const char *env = getenv("RAST_THREADS");
    if (env != NULL && *env != '\0') {
        char *end = NULL;
        long n = strtol(env, &end, 10);
        if (*end == '\0' && n >= 1 && n <= RAST_MAX_THREADS) {
            return (int)n;
        }
    }
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    if (cpus < 1) {
        return 1;
    }
    return cpus > RAST_MAX_THREADS ? RAST_MAX_THREADS : (int)cpus;
}

rast_status rast_renderer_create(int threads, rast_renderer **out, rast_error *err)
{
    *out = NULL;
    if (threads < 0 || threads > RAST_MAX_THREADS) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: %d threads: give 1 to %d, or 0 for the default", threads,
                              RAST_MAX_THREADS);
    }
    rast_renderer *r = calloc(1, sizeof *r);
    if (r == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the renderer");
    }
    r->threads = threads == 0 ? rast_default_threads() : threads;
    rast_status st = rast_tiler_create(r->threads, &r->tiler, err);
    if (st != RAST_OK) {
        free(r);
        return st;
    }
    *out = r;
    return RAST_OK;
}

void rast_renderer_destroy(rast_renderer *r)
{
    if (r == NULL) {
        return;
    }
    rast_tiler_destroy(r->tiler);
    work_free(&r->w);
    free(r);
}

int rast_renderer_threads(const rast_renderer *r)
{
    return r->threads;
}

static rast_status trace_begin(render_ctx *c, const rast_render_options *options, rast_error *err)
{
    if (options == NULL || options->trace == NULL) {
        return RAST_OK;
    }
    const rast_scene *scene = c->scene;
    rast_scene one;
    if (options->trace_one_object) {
        if (options->trace_object >= scene->object_count) {
            return rast_error_set(err, RAST_EINVAL,
                                  "error: there is no object %zu to trace: the scene has %zu "
                                  "(numbered from 0)",
                                  options->trace_object, scene->object_count);
        }
        /* The trace counts the vertices it will print: that object's. */
        one = *scene;
        one.objects = &scene->objects[options->trace_object];
        one.object_count = 1;
        scene = &one;
        c->trace_one = true;
        c->trace_object = options->trace_object;
    }
    c->tracing = true;
    c->trace.out = options->trace;
    c->trace.limit = options->trace_all     ? SIZE_MAX
                     : options->trace_limit ? options->trace_limit
                                            : 300;
    rast_trace_begin(&c->trace, scene);
    c->tri.out = options->trace;
    c->tri.limit = c->trace.limit;
    c->tri.width = c->fb->width;
    c->tri.height = c->fb->height;
    return RAST_OK;
}

rast_status rast_renderer_render(rast_renderer *r, const rast_scene *scene, rast_framebuffer *fb,
                                 const rast_render_options *options, rast_render_stats *stats,
                                 rast_error *err)
{
    rast_render_stats local;
    if (stats == NULL) {
        stats = &local;
    }
    memset(stats, 0, sizeof *stats);
    rast_status st = check_inputs(scene, fb, err);
    if (st != RAST_OK) {
        return st;
    }
    double start = now_ms();
    rast_simd simd = rast_simd_choose();
    stats->threads = r->threads;
    stats->simd = rast_simd_name(simd);
    render_ctx c;
    memset(&c, 0, sizeof c);
    c.scene = scene;
    c.fb = fb;
    c.stats = stats;
    c.tiler = r->tiler;
    c.w = &r->w;
    st = trace_begin(&c, options, err);
    if (st != RAST_OK) {
        return st;
    }
    c.outcomes = options != NULL ? options->outcomes : NULL;

    rast_probes probes;
    st = rast_probes_init(&probes, options, fb->width, fb->height, err);
    if (st != RAST_OK) {
        return st;
    }
    rast_tiler_set_probes(r->tiler, probes.count > 0 ? &probes : NULL);
    uint8_t background[4];
    rast_color_to_rgba8(scene->background, background);
    st = rast_tiler_begin(r->tiler, fb, scene->viewport.zr, background, RAST_DEPTH_CLEAR,
                          rast_simd_kernel(simd), err);
    if (st != RAST_OK) {
        rast_probes_free(&probes);
        return st;
    }
    for (size_t i = 0; st == RAST_OK && i < scene->object_count; i++) {
        st = locate_error(render_object(&c, i, err), &scene->objects[i], err);
        if (st == RAST_OK && options != NULL && options->progress != NULL) {
            options->progress(options->progress_context, i + 1, scene->object_count);
        }
    }
    /* Also after an error: the workers finish what was queued. */
    rast_tiler_finish(r->tiler, &stats->pixels_tested, &stats->pixels_written);
    if (st == RAST_OK) {
        rast_window2d_mask(scene, fb);         /* a circular 2D window; nothing for others */
        st = rast_labels_draw(scene, fb, err); /* over the finished picture */
    }
    stats->ms_total = now_ms() - start;
    if (st == RAST_OK && probes.count > 0 && options->history_out != NULL) {
        rast_probes_print(&probes, scene, fb, options->history_out);
    }
    rast_tiler_set_probes(r->tiler, NULL);
    rast_probes_free(&probes);
    return st;
}

rast_status rast_render(const rast_scene *scene, rast_framebuffer *fb,
                        const rast_render_options *options, rast_render_stats *stats,
                        rast_error *err)
{
    if (stats != NULL) {
        memset(stats, 0, sizeof *stats);
    }
    rast_renderer *r = NULL;
    rast_status st = rast_renderer_create(options != NULL ? options->threads : 0, &r, err);
    if (st == RAST_OK) {
        st = rast_renderer_render(r, scene, fb, options, stats, err);
    }
    rast_renderer_destroy(r);
    return st;
}
