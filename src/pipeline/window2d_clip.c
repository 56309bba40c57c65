/*
 * Chapter 1's 2D clipping of a scene (rast/window2d.h, notes §1.4): each
 * 2D object's primitives clipped against the window in the window's own
 * frame by rast/clip2d.h (a circular window's bounding square: the circle
 * itself is a mask of window2d_circle.c), what is left written out in world
 * coordinates for the pipeline, and (for --trace) each step said as it is
 * taken.
 */
#include "rast/window2d.h"

#include "pipeline/stages.h"
#include "pipeline/window2d_circle.h"
#include "rast/clip2d.h"

#include <stdlib.h>
#include <string.h>

/* The clipped object being built: every piece has vertices of its own. */
typedef struct piece_mesh {
    rast_vec3 *pos;
    rast_color *col;
    size_t n, cap;
} piece_mesh;

/* One 2D vertex as the clipper sees it: in the world, in the window's
 * frame, and its colour. */
typedef struct vertex2d {
    rast_vec2 world, frame;
    rast_color color;
} vertex2d;

typedef struct clip_job {
    const rast_window2d_matrix *wm;
    const rast_window2d *view2d;
    rast_mat3 from_frame; /* the inverse of wm->to_frame */
    FILE *trace;
    piece_mesh out;
    bool flat;
} clip_job;

bool rast_object_is_2d(const rast_object *obj)
{
    return strcmp(obj->kind, "polygon2d") == 0 || strcmp(obj->kind, "polyline2d") == 0 ||
           strcmp(obj->kind, "points2d") == 0;
}

static bool push(piece_mesh *m, rast_vec2 p, rast_color c)
{
    if (m->n == m->cap) {
        size_t cap = m->cap ? 2 * m->cap : 64;
        rast_vec3 *pos = realloc(m->pos, cap * sizeof *pos);
        if (pos != NULL) {
            m->pos = pos;
        }
        rast_color *col = realloc(m->col, cap * sizeof *col);
        if (col != NULL) {
            m->col = col;
        }
        if (pos == NULL || col == NULL) {
            return false;
        }
        m->cap = cap;
    }
    m->pos[m->n] = rast_vec3_make(p.x, p.y, 0.0);
    m->col[m->n++] = c;
    return true;
}

static rast_color mix3(const rast_color c[3], const double w[3])
{
    rast_color r = {0, 0, 0, 0};
    for (int i = 0; i < 3; i++) {
        r.r += w[i] * c[i].r;
        r.g += w[i] * c[i].g;
        r.b += w[i] * c[i].b;
        r.a += w[i] * c[i].a;
    }
    return r;
}

/* The weights of q in the triangle t (all in the window's frame): colours
 * are affine across a triangle, so these give a clipped corner's colour. */
static void barycentric(const rast_vec2 t[3], rast_vec2 q, double w[3])
{
    double d = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    if (d == 0.0) {
        w[0] = 1.0;
        w[1] = w[2] = 0.0;
        return;
    }
    w[1] = ((q.x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (q.y - t[0].y)) / d;
    w[2] = ((t[1].x - t[0].x) * (q.y - t[0].y) - (q.x - t[0].x) * (t[1].y - t[0].y)) / d;
    w[0] = 1.0 - w[1] - w[2];
}

static const char *num(double v, char *buf)
{
    return rast_trace_number(v, buf, 32);
}

static void say_point(FILE *f, const char *label, rast_vec2 p)
{
    char a[32], b[32];
    fprintf(f, "%s(%s, %s)", label, num(p.x, a), num(p.y, b));
}

static rast_status triangle(clip_job *j, const vertex2d v[3], size_t k)
{
    rast_vec2 in[3] = {v[0].frame, v[1].frame, v[2].frame}, out[12];
    size_t n = 0;
    rast_status st = rast_clip2d_polygon(j->wm->frame_window, in, 3, out, 12, &n);
    if (st != RAST_OK) {
        return st;
    }
    rast_color c[3] = {v[0].color, v[1].color, v[2].color};
    if (j->trace != NULL) {
        fprintf(j->trace, "  triangle %zu: Sutherland-Hodgman leaves %zu vertices%s", k, n,
                n == 0   ? ": nothing inside, dropped\n"
                : n >= 3 ? ":"
                         : "\n");
        for (size_t i = 0; n >= 3 && i < n; i++) {
            rast_vec2 w;
            rast_mat3_apply_point(j->from_frame, out[i], &w);
            say_point(j->trace, " ", w);
        }
        if (n >= 3) {
            fprintf(j->trace, " -> %zu triangle%s\n", n - 2, n == 3 ? "" : "s");
        }
    }
    for (size_t i = 2; n >= 3 && i < n; i++) {
        size_t fan[3] = {0, i - 1, i};
        for (int m = 0; m < 3; m++) {
            double wt[3];
            barycentric(in, out[fan[m]], wt);
            rast_vec2 w;
            rast_mat3_apply_point(j->from_frame, out[fan[m]], &w);
            if (!push(&j->out, w, j->flat ? c[2] : mix3(c, wt))) {
                return RAST_ENOMEM;
            }
        }
    }
    return RAST_OK;
}

static rast_color lerp_color(rast_color a, rast_color b, double t)
{
    rast_color r = {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
                    a.a + t * (b.a - a.a)};
    return r;
}

static rast_vec2 lerp2(rast_vec2 a, rast_vec2 b, double t)
{
    return rast_vec2_make(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
}

static rast_status segment(clip_job *j, const vertex2d v[2], size_t k)
{
    bool visible = false;
    double t0 = 0.0, t1 = 1.0;
    rast_status st = rast_clip2d_line_params(
        j->wm->frame_window, rast_segment2_make(v[0].frame, v[1].frame), &visible, &t0, &t1);
    if (st != RAST_OK) {
        return st;
    }
    rast_vec2 a = lerp2(v[0].world, v[1].world, t0), b = lerp2(v[0].world, v[1].world, t1);
    if (j->trace != NULL) {
        char s0[32], s1[32];
        fprintf(j->trace, "  segment %zu: Liang-Barsky ", k);
        if (!visible) {
            fprintf(j->trace, "finds no part inside, dropped\n");
        } else {
            fprintf(j->trace, "keeps t in [%s, %s]: ", num(t0, s0), num(t1, s1));
            say_point(j->trace, "", a);
            say_point(j->trace, " to ", b);
            fprintf(j->trace, "\n");
        }
    }
    if (!visible) {
        return RAST_OK;
    }
    rast_color cb = j->flat ? v[1].color : lerp_color(v[0].color, v[1].color, t1);
    if (!push(&j->out, a, lerp_color(v[0].color, v[1].color, t0)) || !push(&j->out, b, cb)) {
        return RAST_ENOMEM;
    }
    return RAST_OK;
}

static rast_status point(clip_job *j, const vertex2d *v, size_t k)
{
    bool inside = rast_rect2_contains(j->wm->frame_window, v->frame);
    if (j->trace != NULL) {
        fprintf(j->trace, "  point %zu: %s%s\n", k,
                inside ? "inside the window, kept" : "outside, dropped",
                inside && j->view2d->circular ? rast_window2d_circle_fate(j->view2d, v->world)
                                              : "");
    }
    return inside && !push(&j->out, v->world, v->color) ? RAST_ENOMEM : RAST_OK;
}

/* Each vertex of the mesh in the world (its object's transforms applied)
 * and in the window's frame, said stage by stage for the trace. */
static rast_status vertices_of(const clip_job *j, const rast_object *obj, const rast_mat4 *model,
                               vertex2d *v)
{
    const rast_window2d_matrix *wm = j->wm;
    for (size_t i = 0; i < obj->mesh.vertex_count; i++) {
        rast_vec3 w3;
        rast_status st = rast_mat4_apply_point(*model, obj->mesh.positions[i], &w3);
        v[i].world = rast_vec2_make(w3.x, w3.y);
        v[i].color = rast_color_clamp(obj->mesh.colors[i]);
        if (st == RAST_OK) {
            st = rast_mat3_apply_point(wm->to_frame, v[i].world, &v[i].frame);
        }
        if (st != RAST_OK) {
            return st;
        }
        if (j->trace != NULL) {
            rast_vec2 p = v[i].world;
            fprintf(j->trace, "  vertex %zu  ", i);
            say_point(j->trace, "P ", p);
            const rast_mat3 *m[4] = {&wm->t_w, &wm->r, &wm->s, &wm->t_v};
            const char *name[4] = {"  .T_w ", "  .R ", "  .S ", "  .T_v "};
            for (int s = 0; s < 4; s++) {
                rast_mat3_apply_point(*m[s], p, &p);
                if (s != 1 || wm->rotated) {
                    say_point(j->trace, name[s], p);
                }
            }
            bool in_frame = rast_rect2_contains(wm->frame_window, v[i].frame);
            fprintf(j->trace, "  %s\n", rast_window2d_point_says(j->view2d, v[i].world, in_frame));
        }
    }
    return RAST_OK;
}

static rast_status primitives(clip_job *j, const rast_object *obj, const vertex2d *v)
{
    const rast_mesh *m = &obj->mesh;
    size_t per = m->primitive == RAST_TRIANGLES ? 3 : m->primitive == RAST_LINES ? 2 : 1;
    rast_status st = RAST_OK;
    for (size_t k = 0; st == RAST_OK && (k + 1) * per <= m->index_count; k++) {
        vertex2d p[3];
        for (size_t i = 0; i < per; i++) {
            p[i] = v[m->indices[k * per + i]];
        }
        st = per == 3 ? triangle(j, p, k) : per == 2 ? segment(j, p, k) : point(j, p, k);
    }
    return st;
}

static void trace_matrix3(FILE *f, const char *name, const rast_mat3 *m)
{
    fprintf(f, "%s =\n", name);
    for (int r = 0; r < 3; r++) {
        char a[32], b[32], c[32];
        fprintf(f, "  ( %9s %9s %9s )\n", num(m->m[r][0], a), num(m->m[r][1], b),
                num(m->m[r][2], c));
    }
}

static void trace_head(FILE *f, const rast_window2d_matrix *wm, bool circular)
{
    char a[32], b[32], c[32], d[32];
    const rast_rect2 *w = &wm->frame_window, *v = &wm->viewport;
    fprintf(f, "2D viewing (notes §1.2-§1.4): the window [%s, %s] x [%s, %s]%s", num(w->xmin, a),
            num(w->xmax, b), num(w->ymin, c), num(w->ymax, d),
            wm->rotated ? " (in its own frame, after T_w . R)"
            : circular  ? " (the window circle's bounding square)"
                        : "");
    fprintf(f, " onto the viewport [%s, %s] x [%s, %s] of NDC\n", num(v->xmin, a), num(v->xmax, b),
            num(v->ymin, c), num(v->ymax, d));
    trace_matrix3(f, "T_w", &wm->t_w);
    if (wm->rotated) {
        trace_matrix3(f, "R", &wm->r);
    }
    trace_matrix3(f, "S", &wm->s);
    trace_matrix3(f, "T_v", &wm->t_v);
    trace_matrix3(f, wm->rotated ? "T_w . R . S . T_v" : "T_w . S . T_v", &wm->product);
}

static rast_status clip_object(const rast_scene *in, size_t i, clip_job *j, rast_object *out,
                               rast_error *err)
{
    const rast_object *obj = &in->objects[i];
    rast_object_matrices m;
    rast_status st = rast_object_matrices_of(in, i, &m, err);
    if (st != RAST_OK) {
        return st;
    }
    vertex2d *v = malloc((obj->mesh.vertex_count ? obj->mesh.vertex_count : 1) * sizeof *v);
    if (v == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory");
    }
    if (j->trace != NULL) {
        fprintf(j->trace, "2D object %zu: %s (%s:%d:%d)\n", i, obj->kind, obj->loc.file,
                obj->loc.line, obj->loc.col);
    }
    j->out = (piece_mesh){0};
    j->flat = obj->shading == RAST_SHADE_FLAT;
    st = vertices_of(j, obj, &m.model, v);
    if (st == RAST_OK) {
        st = primitives(j, obj, v);
    }
    free(v);
    *out = *obj;
    out->xforms = NULL;
    out->xform_count = 0;
    out->mesh.vertex_count = out->mesh.index_count = j->out.n;
    out->mesh.positions = j->out.pos;
    out->mesh.colors = j->out.col;
    out->mesh.indices = malloc((j->out.n ? j->out.n : 1) * sizeof *out->mesh.indices);
    for (size_t k = 0; out->mesh.indices != NULL && k < j->out.n; k++) {
        out->mesh.indices[k] = (uint32_t)k;
    }
    if (st == RAST_OK && out->mesh.indices == NULL) {
        st = RAST_ENOMEM;
    }
    if (st != RAST_OK) {
        return rast_error_at_loc(err, st, obj->loc, "%s: cannot clip it against the window",
                                 obj->kind);
    }
    return RAST_OK;
}

rast_status rast_window2d_clip(const rast_scene *in, FILE *trace, rast_scene *out, rast_error *err)
{
    *out = *in;
    if (in->camera.projection != RAST_PROJECT_WINDOW2D) {
        return RAST_OK; /* it shares everything, and has nothing to free */
    }
    rast_window2d_matrix wm;
    rast_status st = rast_window2d_matrix_of(in, &wm, err);
    clip_job j = {&wm, &in->camera.view2d, rast_mat3_identity(), trace, {0}, false};
    if (st == RAST_OK && rast_mat3_inverse(wm.to_frame, &j.from_frame) != RAST_OK) {
        st =
            rast_error_at_loc(err, RAST_EDEGENERATE, in->camera.loc, "camera: a degenerate window");
    }
    rast_object *objs = st == RAST_OK ? calloc(in->object_count + 1, sizeof *objs) : NULL;
    if (st == RAST_OK && objs == NULL) {
        st = rast_error_set(err, RAST_ENOMEM, "error: out of memory");
    }
    if (st == RAST_OK && trace != NULL) {
        trace_head(trace, &wm, in->camera.view2d.circular);
        rast_window2d_circle_trace(trace, in);
    }
    size_t done = 0;
    for (; st == RAST_OK && done < in->object_count; done++) {
        if (rast_object_is_2d(&in->objects[done])) {
            st = clip_object(in, done, &j, &objs[done], err);
        } else {
            objs[done] = in->objects[done];
        }
    }
    out->objects = objs;
    out->object_count = done; /* on failure, the objects made so far */
    if (st != RAST_OK) {
        rast_window2d_clipped_free(out);
        *out = (rast_scene){0};
    }
    return st;
}

void rast_window2d_clipped_free(rast_scene *clipped)
{
    if (clipped == NULL || clipped->camera.projection != RAST_PROJECT_WINDOW2D) {
        return;
    }
    for (size_t i = 0; clipped->objects != NULL && i < clipped->object_count; i++) {
        rast_object *o = &clipped->objects[i];
        if (rast_object_is_2d(o)) {
            free(o->mesh.positions);
            free(o->mesh.colors);
            free(o->mesh.indices);
        }
    }
    free(clipped->objects);
    clipped->objects = NULL;
}
