/*
 * The teaching trace: every vertex's journey through the pipeline, in the
 * notes' notation (row vectors, §2.5; the clipped volume and T, §3.2.4).
 *
 * Per object it prints its transforms as written, each with its factors in
 * the notes' form and its own matrix (notation/notation.h, shared with
 * `rast calc`), then the matrices (M_model, M_view, S_fov, N, T) row by
 * row, then for each vertex its homogeneous coordinates after each stage:
 * object, world, eye, clip (x y z w), the cube coordinates after the divide,
 * window; the clip planes it fails; and its pixel and stored depth, or that
 * it lies outside the volume. The notes' §3.2.4 example (n = 2, f = 4) reads
 * (3, -2, -3) -> clip (3, -2, -1, 3) -> cube (1, -0.6667, -0.3333).
 */
#include "pipeline/stages.h"

#include "pipeline/depth.h"

#include "notation/notation.h"

#include <math.h>
#include <string.h>

const char *rast_trace_number(double v, char *buf, size_t size)
{
    return notation_number(v, 4, buf, size);
}

static void print_tuple(FILE *out, const char *label, const double *v, int n)
{
    char b[48];
    fprintf(out, "  %-8s(", label);
    for (int i = 0; i < n; i++) {
        fprintf(out, "%s%s", i ? ", " : "", rast_trace_number(v[i], b, sizeof b));
    }
    fprintf(out, ")\n");
}

static void print_vec4(FILE *out, const char *label, rast_vec4 v)
{
    double a[4] = {v.x, v.y, v.z, v.w};
    print_tuple(out, label, a, 4);
}

void rast_trace_matrix(FILE *out, const char *name, const rast_mat4 *m)
{
    notation_matrix4(out, name, m, 4);
}

/* The object's transforms as written, each with its factors and its own
 * matrix M1, M2, ... (notes §2.2-§2.7, §6.1); M_model is their product in
 * this order. */
static void trace_xforms(FILE *out, const rast_object *obj)
{
    if (obj->xform_count == 0) {
        fprintf(out, "no transforms: M_model = I\n");
        return;
    }
    fprintf(out, "transforms as written, in the order they apply:\n");
    for (size_t i = 0; i < obj->xform_count; i++) {
        char name[32];
        snprintf(name, sizeof name, "M%zu", i + 1);
        rast_error err;
        if (notation_xform(out, &obj->xforms[i], name, 4, NULL, &err) != RAST_OK) {
            fprintf(out, "%s: %s\n", name, err.message);
        }
    }
    fprintf(out, "M_model = M1");
    for (size_t i = 1; i < obj->xform_count; i++) {
        fprintf(out, " . M%zu", i + 1);
    }
    fprintf(out, "\n");
}

static void trace_planes(FILE *out, unsigned code)
{
    if ((code & RAST_CLIP_PLANES_MASK) == 0) {
        fprintf(out, "  inside all six planes -w <= x, y, z <= w\n");
        return;
    }
    fprintf(out, "  fails   ");
    const char *sep = "";
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        if (code & (1u << p)) {
            fprintf(out, "%s%s", sep, rast_clip_plane_name((rast_clip_plane)p));
            sep = ", ";
        }
    }
    fprintf(out, "\n");
}

static void trace_vertex(FILE *out, const rast_scene *scene, const rast_object_matrices *m,
                         rast_vec3 p, size_t i)
{
    char b[48];
    fprintf(out, "vertex %zu\n", i);
    rast_vec4 obj = rast_vec4_point(p);
    rast_vec4 world = rast_vec4_mul_mat4(obj, m->model);
    rast_vec4 eye = rast_vec4_mul_mat4(world, m->view);
    rast_vec4 clip = rast_vec4_mul_mat4(rast_vec4_mul_mat4(eye, m->fov), m->n);
    print_vec4(out, "object", obj);
    print_vec4(out, "world", world);
    print_vec4(out, "eye", eye);
    print_vec4(out, "clip", clip);
    unsigned code = rast_clip_code(clip);
    trace_planes(out, code);
    rast_vec3 cube;
    if (rast_perspective_divide(clip, &cube) == RAST_OK || (clip.w < 0.0 && isfinite(clip.w))) {
        /* Behind the eye the divide is still defined; the notes print it. */
        double c[3] = {clip.x / clip.w, clip.y / clip.w, clip.z / clip.w};
        print_tuple(out, "cube", c, 3);
    } else {
        fprintf(out, "  cube    (none: w = %s)\n", rast_trace_number(clip.w, b, sizeof b));
    }
    if (code != 0) {
        fprintf(out, "  outside the volume: not drawn by itself\n");
        return;
    }
    rast_vec4 win = rast_vec4_mul_mat4(rast_vec4_point(cube), m->t);
    double wv[3] = {win.x, win.y, win.z};
    print_tuple(out, "window", wv, 3);
    double px = floor(win.x), py = floor(win.y);
    uint32_t depth = rast_depth_quantize(win.z, scene->viewport.zr);
    bool in_image = px >= 0 && py >= 0 && px < scene->width && py < scene->height;
    fprintf(out, "  pixel   (%s, ", rast_trace_number(px, b, sizeof b));
    fprintf(out, "%s), depth %lu%s\n", rast_trace_number(py, b, sizeof b), (unsigned long)depth,
            in_image ? "" : " (outside the image)");
}

static const char *primitive_name(rast_primitive p)
{
    return p == RAST_TRIANGLES ? "triangles" : p == RAST_LINES ? "lines" : "points";
}

void rast_trace_begin(rast_trace_state *ts, const rast_scene *scene)
{
    ts->total = 0;
    for (size_t i = 0; i < scene->object_count; i++) {
        ts->total += scene->objects[i].mesh.vertex_count;
    }
    if (ts->total > ts->limit) {
        fprintf(ts->out,
                "trace: the scene has %zu vertices, more than the trace shows (%zu): only the "
                "first %zu are traced (rast render --trace-all traces them all)\n",
                ts->total, ts->limit, ts->limit);
    }
}

static void trace_stop(rast_trace_state *ts)
{
    fprintf(ts->out,
            "trace: stopped after %zu of %zu vertices (rast render --trace-all traces them all)\n",
            ts->printed, ts->total);
    ts->stopped = true;
}

void rast_trace_object(rast_trace_state *ts, const rast_scene *scene, size_t index,
                       const rast_object_matrices *m)
{
    if (ts->stopped) {
        return;
    }
    const rast_object *obj = &scene->objects[index];
    FILE *out = ts->out;
    if (ts->printed >= ts->limit) {
        trace_stop(ts);
        return;
    }
    fprintf(out, "object %zu: %.16s, %zu vertices, %s", index, obj->kind, obj->mesh.vertex_count,
            primitive_name(obj->mesh.primitive));
    if (obj->loc.file != NULL) {
        fprintf(out, " (%s:%d:%d)", obj->loc.file, obj->loc.line, obj->loc.col);
    }
    fprintf(out, "\n");
    trace_xforms(out, obj);
    rast_trace_matrix(out, "M_model", &m->model);
    rast_trace_matrix(out, "M_view", &m->view);
    rast_trace_matrix(out, "S_fov", &m->fov);
    rast_trace_matrix(out, "N", &m->n);
    rast_trace_matrix(out, "T", &m->t);
    for (size_t i = 0; i < obj->mesh.vertex_count; i++) {
        if (ts->printed >= ts->limit) {
            trace_stop(ts);
            return;
        }
        trace_vertex(out, scene, m, obj->mesh.positions[i], i);
        ts->printed++;
    }
}
