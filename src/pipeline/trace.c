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
 * it lies outside the volume; for a lit object, its normal in eye
 * coordinates and each term of its lit colour. The notes' §3.2.4 example (n = 2, f = 4) reads
 * (3, -2, -3) -> clip (3, -2, -1, 3) -> cube (1, -0.6667, -0.3333).
 *
 * A camera of chapter 3 prints the notes' projection matrix, K and W in
 * place of S_fov and N, and each vertex also through the notes' matrix: its
 * image point on the view plane, whose x and y the window maps to the
 * cube's (docs/pipeline.md, "Cameras").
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

/* A camera of chapter 3: the eye point through the notes' own matrix, the
 * image point that gives on the view plane, and (when the plane's axes are
 * not x and y) its coordinates in those axes. The window then maps these
 * x, y to the cube's. */
static void trace_image(FILE *out, const rast_camera_matrix *cm, rast_vec4 eye)
{
    rast_vec4 h = rast_vec4_mul_mat4(eye, cm->notes);
    print_vec4(out, cm->name, h);
    double img[3] = {h.x / h.w, h.y / h.w, h.z / h.w};
    if (!(h.w != 0.0) || !isfinite(img[0] + img[1] + img[2])) {
        fprintf(out, "  image   (none: projected out to infinity)\n");
        return;
    }
    print_tuple(out, "image", img, 3);
    if (!cm->axes_are_xy) {
        rast_vec4 a = rast_vec4_mul_mat4(h, cm->axes);
        double uv[2] = {a.x / a.w, a.y / a.w};
        print_tuple(out, "axes", uv, 2);
    }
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
                         const rast_camera_matrix *cm, rast_vec3 p, size_t i)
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
    if (cm != NULL) {
        trace_image(out, cm, eye);
    }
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

/* The matrices of a camera of chapter 3, each with what it is. */
static void trace_camera(FILE *out, const rast_camera *cam, const rast_camera_matrix *cm)
{
    char a[48], b[48];
    fprintf(out, "camera: %s onto the plane", cm->name);
    const double k[3] = {cam->plane.a, cam->plane.b, cam->plane.c};
    const char *const names[3] = {"x", "y", "z"};
    bool first = true;
    for (int i = 0; i < 3; i++) {
        if (k[i] == 0.0) {
            continue;
        }
        const char *sign = k[i] < 0 ? (first ? " -" : " - ") : (first ? " " : " + ");
        double mag = fabs(k[i]);
        fprintf(out, "%s%s%s", sign, mag == 1.0 ? "" : rast_trace_number(mag, a, sizeof a),
                names[i]);
        first = false;
    }
    fprintf(out, " = %s", rast_trace_number(cam->plane.d, a, sizeof a));
    fprintf(out, ", depth kept from near %s to far %s\n",
            rast_trace_number(cam->near_plane, a, sizeof a),
            rast_trace_number(cam->far_plane, b, sizeof b));
    rast_trace_matrix(out, cm->name, &cm->notes);
    if (!cm->axes_are_xy) {
        fprintf(out, "(A reads the image point in the plane's axes: right, up)\n");
        rast_trace_matrix(out, "A", &cm->axes);
    }
    fprintf(out, "(K is %s%s with its third column replaced by the depth column)\n", cm->name,
            cm->axes_are_xy ? "" : " . A");
    rast_trace_matrix(out, "K", &cm->keep);
    fprintf(out, "(W maps the window onto the cube's x and y)\n");
    rast_trace_matrix(out, "W", &cm->window);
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
    rast_camera_matrix cm;
    bool notes_camera = scene->camera.projection != RAST_PROJECT_FRUSTUM &&
                        rast_camera_matrix_of(&scene->camera, &cm, NULL) == RAST_OK;
    if (notes_camera) {
        trace_camera(out, &scene->camera, &cm);
    } else {
        rast_trace_matrix(out, "S_fov", &m->fov);
        rast_trace_matrix(out, "N", &m->n);
    }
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
        trace_vertex(out, scene, m, notes_camera ? &cm : NULL, obj->mesh.positions[i], i);
        if (lit_on) {
            trace_lighting(out, &lit, &obj->mesh, i);
        }
        ts->printed++;
    }
}
