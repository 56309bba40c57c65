/*
 * The world and cube scenes of rast/stages.h: a scene's geometry written
 * out as literal objects, before the camera (world) or after clipping and
 * the divide (cube), with the viewing volume or the cube as lines and a
 * camera outside them.
 */
#include "rast/stages.h"

#include "pipeline/stages.h"
#include "rast/transform.h"

#include <math.h>
#include <stdlib.h>

/* More vertices than this in a derived scene is more than a scene holds. */
#define STAGE_MAX_VERTICES 10000000u

typedef struct stage_writer {
    FILE *out;
    size_t vertices;
    rast_error *err;
} stage_writer;

/* Coordinates are written as the nearest float, in 9 digits: both
 * renderers then start from the same numbers (GL takes floats), so the
 * derived scenes do not put a tie of the rasteriser's rules between the
 * float and the double of one coordinate. */
static double f32(double v)
{
    return (double)(float)v;
}

static void put_vertex(stage_writer *w, rast_vec3 p, const rast_color *c)
{
    fprintf(w->out, "    vertex %.9g %.9g %.9g  %.9g %.9g %.9g %.9g\n", f32(p.x), f32(p.y),
            f32(p.z), f32(c->r), f32(c->g), f32(c->b), f32(c->a));
    w->vertices++;
}

static const char *kind_of(rast_primitive p)
{
    return p == RAST_TRIANGLES ? "triangles" : p == RAST_LINES ? "lines" : "points";
}

static void open_object(stage_writer *w, const rast_object *obj, size_t index)
{
    fprintf(w->out, "\n# object %zu (%s)\nobject %s {\n", index, obj->kind,
            kind_of(obj->mesh.primitive));
    fprintf(w->out, "    shading %s\n    cull none\n    depth %s\n",
            obj->shading == RAST_SHADE_FLAT ? "flat" : "smooth", obj->depth_test ? "on" : "off");
}

static void put_camera(stage_writer *w, rast_vec3 eye, rast_vec3 at, rast_vec3 up, double near,
                       double far)
{
    fprintf(w->out,
            "camera {\n    eye %.9g %.9g %.9g\n    at %.9g %.9g %.9g\n"
            "    up %.9g %.9g %.9g\n    near %.9g\n    far %.9g\n    fov 45\n}\n",
            f32(eye.x), f32(eye.y), f32(eye.z), f32(at.x), f32(at.y), f32(at.z), f32(up.x),
            f32(up.y), f32(up.z), f32(near), f32(far));
}

static void put_header(stage_writer *w, const rast_scene *scene, const char *name, const char *what)
{
    const rast_color *b = &scene->background;
    fprintf(w->out, "# %s of %s, written by rast render --stages\n", what, name);
    fprintf(w->out, "size %d %d\nbackground %.17g %.17g %.17g %.17g\n", scene->width, scene->height,
            b->r, b->g, b->b, b->a);
}

/* A lines object of the segments between corners[i] and corners[j] for
 * each edge (i, j) of the cube: corner k has x, y, z = +1 where bit 0, 1, 2
 * of k is set. The near face (z' = +1) is yellow, the far face blue, the
 * edges between them grey. */
static void put_cube_edges(stage_writer *w, const rast_vec3 corners[8], const char *comment)
{
    static const rast_color near = {1.0, 0.85, 0.2, 1.0}, far = {0.35, 0.55, 1.0, 1.0},
                            side = {0.7, 0.7, 0.7, 1.0};
    fprintf(w->out, "\n# %s\nobject lines {\n    shading flat\n", comment);
    for (int a = 0; a < 8; a++) {
        for (int bit = 0; bit < 3; bit++) {
            int b = a | (1 << bit);
            if (b == a) {
                continue;
            }
            const rast_color *c = bit == 2 ? &side : (a & 4) ? &near : &far;
            put_vertex(w, corners[a], c);
            put_vertex(w, corners[b], c);
        }
    }
    fprintf(w->out, "}\n");
}

static rast_vec3 cube_corner(int k)
{
    return rast_vec3_make((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
}

static rast_vec3 point_of(rast_vec4 h)
{
    return rast_vec3_make(h.x / h.w, h.y / h.w, h.z / h.w);
}

/* The vertex stage as the renderer runs it: clip coordinates and the
 * colours the pipeline draws, lit when the object is (so a derived scene
 * needs no lights of its own). */
static void vertex_colours(const rast_scene *scene, const rast_object *obj,
                           const rast_object_matrices *mats, rast_clip_vertex *cv)
{
    rast_mat4 clip = rast_object_clip_matrix(mats);
    rast_vertex_stage(&obj->mesh, &clip, cv);
    rast_vertex_lighting lit;
    if (rast_lighting_prepare(scene, obj, mats, &lit)) {
        rast_light_vertices(&lit, &obj->mesh, cv, 0, obj->mesh.vertex_count);
    }
}

/* Object `index` through the vertex stage: its matrices into *mats, its
 * clip vertices into *out (freed by the caller), and its object block
 * opened in the derived scene. */
static rast_status begin_object(stage_writer *w, const rast_scene *scene, size_t index,
                                rast_object_matrices *mats, rast_clip_vertex **out)
{
    const rast_object *obj = &scene->objects[index];
    size_t n = obj->mesh.vertex_count;
    rast_status st = rast_object_matrices_of(scene, index, mats, w->err);
    if (st != RAST_OK) {
        return st;
    }
    *out = malloc((n > 0 ? n : 1) * sizeof **out);
    if (*out == NULL) {
        return rast_error_set(w->err, RAST_ENOMEM, "error: out of memory for the stage scenes");
    }
    vertex_colours(scene, obj, mats, *out);
    open_object(w, obj, index);
    return RAST_OK;
}

/* ---- the world scene ----------------------------------------------------- */

typedef struct box3 {
    rast_vec3 lo, hi;
    bool empty;
} box3;

static void box_add(box3 *b, rast_vec3 p)
{
    if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z)) {
        return;
    }
    if (b->empty) {
        b->lo = b->hi = p;
        b->empty = false;
        return;
    }
    b->lo = rast_vec3_make(fmin(b->lo.x, p.x), fmin(b->lo.y, p.y), fmin(b->lo.z, p.z));
    b->hi = rast_vec3_make(fmax(b->hi.x, p.x), fmax(b->hi.y, p.y), fmax(b->hi.z, p.z));
}

static rast_status world_object(stage_writer *w, const rast_scene *scene, size_t index, box3 *box)
{
    const rast_object *obj = &scene->objects[index];
    const rast_mesh *m = &obj->mesh;
    rast_object_matrices mats;
    rast_clip_vertex *cv = NULL;
    rast_status st = begin_object(w, scene, index, &mats, &cv);
    if (st != RAST_OK) {
        return st;
    }
    for (size_t i = 0; i < m->index_count && w->vertices < STAGE_MAX_VERTICES; i++) {
        uint32_t v = m->indices[i];
        rast_vec3 p = point_of(rast_vec4_mul_mat4(rast_vec4_point(m->positions[v]), mats.model));
        box_add(box, p);
        put_vertex(w, p, &cv[v].color);
    }
    fprintf(w->out, "}\n");
    free(cv);
    return RAST_OK;
}

/* What the outside camera frames: the objects (in *box), and the eye and
 * the corners of the viewing volume that are not far beyond them (a far
 * plane a hundred times away would leave the objects a dot). */
static void frame_volume(box3 *box, const rast_vec3 corners[8], rast_vec3 eye)
{
    if (box->empty) {
        for (int k = 0; k < 8; k++) {
            box_add(box, corners[k]);
        }
        return;
    }
    rast_vec3 centre = rast_vec3_scale(rast_vec3_add(box->lo, box->hi), 0.5);
    double radius = 0.5 * rast_vec3_length(rast_vec3_sub(box->hi, box->lo));
    double reach = 4.0 * (radius > 1e-6 ? radius : 1.0);
    for (int k = 0; k < 9; k++) {
        rast_vec3 p = k < 8 ? corners[k] : eye;
        if (rast_vec3_length(rast_vec3_sub(p, centre)) <= reach) {
            box_add(box, p);
        }
    }
}

rast_status rast_stage_world_scene(const rast_scene *scene, const char *name, FILE *out,
                                   rast_error *err)
{
    stage_writer w = {out, 0, err};
    if (scene->object_count == 0) {
        return rast_error_set(err, RAST_EINVAL, "error: the scene has no object to show");
    }
    rast_object_matrices mats;
    rast_status st = rast_object_matrices_of(scene, 0, &mats, err);
    rast_mat4 to_clip = rast_mat4_mul(rast_mat4_mul(mats.view, mats.fov), mats.n), from_clip,
              from_eye;
    if (st == RAST_OK && (rast_mat4_inverse(to_clip, &from_clip) != RAST_OK ||
                          rast_mat4_inverse(mats.view, &from_eye) != RAST_OK)) {
        st = rast_error_set(err, RAST_EDEGENERATE,
                            "error: the camera's matrices cannot be inverted");
    }
    if (st != RAST_OK) {
        return st;
    }
    box3 box = {.empty = true};
    rast_vec3 corners[8];
    for (int k = 0; k < 8; k++) {
        rast_vec3 c = cube_corner(k);
        corners[k] = point_of(rast_vec4_mul_mat4(rast_vec4_make(c.x, c.y, c.z, 1.0), from_clip));
    }
    rast_vec3 eye = point_of(rast_vec4_mul_mat4(rast_vec4_make(0, 0, 0, 1), from_eye));
    put_header(&w, scene, name, "The world");
    /* The objects first, for their box; the camera is written after them
     * (a scene may place its camera block anywhere at the top level). */
    for (size_t i = 0; st == RAST_OK && i < scene->object_count; i++) {
        st = world_object(&w, scene, i, &box);
    }
    if (st != RAST_OK) {
        return st;
    }
    frame_volume(&box, corners, eye);
    put_cube_edges(&w, corners,
                   "the viewing volume: the cube's corners through (M_view S_fov N)^-1");
    /* The outside camera: behind, right of and above the scene's eye, in
     * its frame, looking at the middle of everything drawn. */
    rast_vec3 ex = rast_vec3_make(from_eye.m[0][0], from_eye.m[0][1], from_eye.m[0][2]);
    rast_vec3 ey = rast_vec3_make(from_eye.m[1][0], from_eye.m[1][1], from_eye.m[1][2]);
    rast_vec3 ez = rast_vec3_make(from_eye.m[2][0], from_eye.m[2][1], from_eye.m[2][2]);
    rast_vec3 centre = rast_vec3_scale(rast_vec3_add(box.lo, box.hi), 0.5);
    double radius = 0.5 * rast_vec3_length(rast_vec3_sub(box.hi, box.lo));
    radius = radius > 1e-6 ? radius : 1.0;
    rast_vec3 dir =
        rast_vec3_add(rast_vec3_add(rast_vec3_scale(ex, 0.6), rast_vec3_scale(ey, 0.45)),
                      rast_vec3_scale(ez, 0.8));
    rast_vec3 unit;
    if (rast_vec3_normalize(dir, &unit) != RAST_OK) {
        unit = rast_vec3_make(0, 0, 1);
    }
    double far = 8.0 * radius;
    for (int k = 0; k < 8; k++) {
        double d = rast_vec3_length(rast_vec3_sub(corners[k], centre)) + 3.2 * radius;
        far = isfinite(d) && d > far ? d : far;
    }
    put_camera(&w, rast_vec3_add(centre, rast_vec3_scale(unit, 3.2 * radius)), centre, ey,
               0.5 * radius, far);
    if (w.vertices >= STAGE_MAX_VERTICES) {
        return rast_error_set(err, RAST_ELIMIT,
                              "error: the world scene would hold more than %u vertices",
                              STAGE_MAX_VERTICES);
    }
    return ferror(out) ? rast_error_set(err, RAST_EIO, "error: cannot write the world scene")
                       : RAST_OK;
}

/* ---- the cube scene ------------------------------------------------------ */

static void put_cube_point(stage_writer *w, const rast_clip_vertex *v)
{
    put_vertex(w, point_of(v->clip), &v->color);
}

/* A triangle as the pipeline clips it: nothing, itself, or its fan. */
static void cube_triangle(stage_writer *w, const rast_clip_vertex *cv, const uint32_t *idx,
                          bool flat)
{
    rast_clip_vertex in[3] = {cv[idx[0]], cv[idx[1]], cv[idx[2]]};
    unsigned any = 0, all = ~0u;
    for (int k = 0; k < 3; k++) {
        unsigned code = rast_clip_code(in[k].clip);
        any |= code;
        all &= code;
    }
    if (any == 0) {
        for (int k = 0; k < 3; k++) {
            put_cube_point(w, &in[k]);
        }
        return;
    }
    if ((any & RAST_CLIP_DEGENERATE) != 0 || (all & RAST_CLIP_PLANES_MASK) != 0) {
        return;
    }
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    size_t n = rast_clip_triangle(in, any & RAST_CLIP_PLANES_MASK, flat, poly);
    for (size_t k = 2; k < n; k++) {
        put_cube_point(w, &poly[k - 1]);
        put_cube_point(w, &poly[k]);
        put_cube_point(w, &poly[0]);
    }
}

static void cube_line(stage_writer *w, const rast_clip_vertex *cv, const uint32_t *idx, bool flat)
{
    rast_clip_vertex out[2];
    if (!rast_clip_segment(&cv[idx[0]], &cv[idx[1]], rast_clip_code(cv[idx[0]].clip),
                           rast_clip_code(cv[idx[1]].clip), out)) {
        return;
    }
    if (flat) {
        out[1].color = cv[idx[1]].color;
    }
    put_cube_point(w, &out[0]);
    put_cube_point(w, &out[1]);
}

static rast_status cube_object(stage_writer *w, const rast_scene *scene, size_t index)
{
    const rast_object *obj = &scene->objects[index];
    const rast_mesh *m = &obj->mesh;
    rast_object_matrices mats;
    rast_clip_vertex *cv = NULL;
    rast_status st = begin_object(w, scene, index, &mats, &cv);
    if (st != RAST_OK) {
        return st;
    }
    bool flat = obj->shading == RAST_SHADE_FLAT;
    size_t per = m->primitive == RAST_TRIANGLES ? 3 : m->primitive == RAST_LINES ? 2 : 1;
    for (size_t p = 0; p + per <= m->index_count && w->vertices < STAGE_MAX_VERTICES; p += per) {
        const uint32_t *idx = m->indices + p;
        if (per == 3) {
            cube_triangle(w, cv, idx, flat);
        } else if (per == 2) {
            cube_line(w, cv, idx, flat);
        } else if (rast_clip_code(cv[idx[0]].clip) == 0) {
            put_cube_point(w, &cv[idx[0]]);
        }
    }
    fprintf(w->out, "}\n");
    free(cv);
    return RAST_OK;
}

rast_status rast_stage_cube_scene(const rast_scene *scene, const char *name, FILE *out,
                                  rast_error *err)
{
    stage_writer w = {out, 0, err};
    put_header(&w, scene, name, "The notes' cube after clipping (x/w, y/w, z/w; near at z = +1)");
    /* Outside the cube, on the near side (+z), above and to the right. */
    put_camera(&w, rast_vec3_make(2.56, 1.92, 3.84), rast_vec3_make(0, 0, 0),
               rast_vec3_make(0, 1, 0), 1.0, 20.0);
    rast_status st = RAST_OK;
    for (size_t i = 0; st == RAST_OK && i < scene->object_count; i++) {
        st = cube_object(&w, scene, i);
    }
    if (st != RAST_OK) {
        return st;
    }
    rast_vec3 corners[8];
    for (int k = 0; k < 8; k++) {
        corners[k] = cube_corner(k);
    }
    put_cube_edges(&w, corners, "the cube |x|, |y|, |z| <= 1");
    if (w.vertices >= STAGE_MAX_VERTICES) {
        return rast_error_set(err, RAST_ELIMIT,
                              "error: the cube scene would hold more than %u vertices",
                              STAGE_MAX_VERTICES);
    }
    return ferror(out) ? rast_error_set(err, RAST_EIO, "error: cannot write the cube scene")
                       : RAST_OK;
}
