/*
 * The teaching trace: every vertex's journey through the pipeline, in the
 * notes' notation (row vectors, §2.5; the clipped volume and T, §3.2.4).
 *
 * Per object it prints the matrices (M_model, M_view, S_fov, N, T) row by
 * row, then for each vertex its homogeneous coordinates after each stage:
 * object, world, eye, clip (x y z w), the cube coordinates after the divide,
 * window; the clip planes it fails; and its pixel and stored depth, or that
 * it lies outside the volume; for a lit object, its normal in eye
 * coordinates and each term of its lit colour. The notes' §3.2.4 example (n = 2, f = 4) reads
 * (3, -2, -3) -> clip (3, -2, -1, 3) -> cube (1, -0.6667, -0.3333).
 */
#include "pipeline/stages.h"

#include "pipeline/depth.h"

#include <math.h>
#include <string.h>

const char *rast_trace_number(double v, char *buf, size_t size)
{
    if (!isfinite(v)) {
        snprintf(buf, size, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
        return buf;
    }
    snprintf(buf, size, "%.4f", v);
    char *dot = strchr(buf, '.');
    if (dot != NULL) {
        char *end = buf + strlen(buf) - 1;
        while (end > dot && *end == '0') {
            *end-- = '\0';
        }
        if (end == dot) {
            *end = '\0';
        }
    }
    if (strcmp(buf, "-0") == 0) {
        snprintf(buf, size, "0");
    }
    return buf;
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
    char b[48];
    fprintf(out, "%s =\n", name);
    for (int r = 0; r < 4; r++) {
        fprintf(out, "  (");
        for (int c = 0; c < 4; c++) {
            fprintf(out, " %9s", rast_trace_number(m->m[r][c], b, sizeof b));
        }
        fprintf(out, " )\n");
    }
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

static void print_rgb(FILE *out, const char *label, rast_color c)
{
    double a[3] = {c.r, c.g, c.b};
    print_tuple(out, label, a, 3);
}

static void print_vec3(FILE *out, const char *label, rast_vec3 v)
{
    double a[3] = {v.x, v.y, v.z};
    print_tuple(out, label, a, 3);
}

/* A lit vertex: its normal into eye coordinates, then every term of the
 * lighting equation (pipeline/lighting.c) and their sum. */
static void trace_lighting(FILE *out, const rast_vertex_lighting *lit, const rast_mesh *mesh,
                           size_t i)
{
    char b[3][48];
    rast_lit_vertex v;
    rast_light_vertex(lit, mesh->positions[i], mesh->normals[i], mesh->colors[i], &v);
    print_vec3(out, "normal", mesh->normals[i]);
    print_vec3(out, "eye n", v.normal);
    print_vec3(out, "unit n", v.unit);
    print_rgb(out, "emit", v.emission);
    print_rgb(out, "ambient", v.scene_ambient);
    for (size_t k = 0; k < lit->light_count; k++) {
        const rast_light_terms *t = &v.light[k];
        fprintf(out, "  light %zu  n.l %s, n.h %s, attenuation %s\n", k,
                rast_trace_number(t->n_dot_l, b[0], sizeof b[0]),
                rast_trace_number(t->n_dot_h, b[1], sizeof b[1]),
                rast_trace_number(t->attenuation, b[2], sizeof b[2]));
        print_rgb(out, "  amb", t->ambient);
        print_rgb(out, "  diff", t->diffuse);
        print_rgb(out, "  spec", t->specular);
    }
    print_rgb(out, "sum", v.sum);
    double c[4] = {v.color.r, v.color.g, v.color.b, v.color.a};
    print_tuple(out, "colour", c, 4);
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
    rast_trace_matrix(out, "M_model", &m->model);
    rast_trace_matrix(out, "M_view", &m->view);
    rast_trace_matrix(out, "S_fov", &m->fov);
    rast_trace_matrix(out, "N", &m->n);
    rast_trace_matrix(out, "T", &m->t);
    rast_vertex_lighting lit;
    bool lit_on = rast_lighting_prepare(scene, obj, m, &lit);
    if (lit_on) {
        fprintf(out, "lit: n goes to eye coordinates as n . (M_model . M_view)_3x3^-T, then is "
                     "normalised; colour = emit + ambient + the sum over lights of "
                     "attenuation (amb + diff + spec), clamped\n");
    }
    for (size_t i = 0; i < obj->mesh.vertex_count; i++) {
        if (ts->printed >= ts->limit) {
            trace_stop(ts);
            return;
        }
        trace_vertex(out, scene, m, obj->mesh.positions[i], i);
        if (lit_on) {
            trace_lighting(out, &lit, &obj->mesh, i);
        }
        ts->printed++;
    }
}
