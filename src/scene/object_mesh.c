/*
 * Building an object once its block is read (scene/object.h): the table of
 * kinds and their meshes (a built-in shape, the vertex lines, or an OBJ
 * file), within the scene's vertex and index limits; its colours; and its
 * place in the scene: one object, or for an OBJ file one for each part
 * (kind and material, scene/obj.h), coloured before it is split.
 *
 * Colours, weakest first: white; the OBJ file's vertex colours; `color`
 * (one colour, or a colour from each vertex's place: `position`,
 * `direction`); colours on `vertex` lines; a `colors` list.
 */
#include "scene/files.h"
#include "scene/obj.h"
#include "scene/object.h"
#include "scene/shapes.h"
#include "scene/shown.h"
#include "scene/triangulate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- geometry ---- */

static rast_status scene_budget(scene_parser *p, const scene_token *at, size_t nv, size_t ni)
{
    if (nv > RAST_SCENE_MAX_VERTICES - p->vertices) {
        return scene_fail_tok(p, at, RAST_ELIMIT,
                              "this object would give the scene more than %d vertices",
                              RAST_SCENE_MAX_VERTICES);
    }
    if (ni > RAST_SCENE_MAX_INDICES - p->indices) {
        return scene_fail_tok(p, at, RAST_ELIMIT,
                              "this object would give the scene more than %d indices",
                              RAST_SCENE_MAX_INDICES);
    }
    return RAST_OK;
}

/* triangles, lines, points: the vertex lines in order, every 3, 2 or 1 a
 * primitive. */
static rast_status scene_explicit_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t n = c->vert_count, per = c->kind->per;
    if (n == 0) {
        return scene_fail_tok(p, &c->at, RAST_EPARSE,
                              "this %s object has no vertices (add 'vertex X Y Z' lines)",
                              c->kind->word);
    }
    if (n % per != 0) {
        return scene_fail_tok(p, &c->at, RAST_EPARSE,
                              "a %s object needs a multiple of %zu vertices, this one has %zu",
                              c->kind->word, per, n);
    }
    rast_mesh *m = &c->obj.mesh;
    if (scene_mesh_alloc(p->mem, c->kind->primitive, n, n, m) != RAST_OK) {
        return scene_nomem(p, &c->at);
    }
    for (size_t i = 0; i < n; i++) {
        m->positions[i] = c->verts[i].p;
        m->indices[i] = (uint32_t)i;
    }
    return RAST_OK;
}

/* polygon2d: one polygon, its vertex lines in order round it, cut into
 * triangles as an OBJ face is (scene/triangulate.h). */
static rast_status scene_polygon_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t n = c->vert_count;
    if (n < 3) {
        return scene_fail_tok(p, &c->at, RAST_EPARSE,
                              "a polygon2d object needs at least 3 vertices, this one has %zu", n);
    }
    rast_status s = scene_budget(p, &c->at, n, 3 * (n - 2));
    rast_vec3 *pos = malloc(n * sizeof *pos);
    uint32_t *corner = malloc(n * sizeof *corner);
    uint32_t *tri = malloc(3 * (n - 2) * sizeof *tri);
    scene_tri_work work = {0};
    size_t count = 0;
    if (s == RAST_OK && (pos == NULL || corner == NULL || tri == NULL)) {
        s = scene_nomem(p, &c->at);
    }
    for (size_t i = 0; s == RAST_OK && i < n; i++) {
        pos[i] = c->verts[i].p;
        corner[i] = (uint32_t)i;
    }
    scene_tri_result r =
        s == RAST_OK ? scene_triangulate(&work, p->mem, pos, corner, n, tri, &count) : SCENE_TRI_OK;
    if (s == RAST_OK && r != SCENE_TRI_OK) {
        s = r == SCENE_TRI_NOMEM
                ? scene_nomem(p, &c->at)
                : scene_fail_tok(
                      p, &c->at, RAST_EPARSE, "this polygon cannot be cut into triangles: %s",
                      r == SCENE_TRI_FLAT ? "it has no area" : "its edges cross each other");
    }
    rast_mesh *m = &c->obj.mesh;
    if (s == RAST_OK && scene_mesh_alloc(p->mem, RAST_TRIANGLES, n, 3 * count, m) != RAST_OK) {
        s = scene_nomem(p, &c->at);
    }
    for (size_t i = 0; s == RAST_OK && i < n; i++) {
        m->positions[i] = pos[i];
    }
    for (size_t k = 0; s == RAST_OK && k < 3 * count; k++) {
        m->indices[k] = tri[k];
    }
    scene_tri_work_free(&work);
    free(pos);
    free(corner);
    free(tri);
    return s;
}

/* polyline2d: each vertex joined to the next, n - 1 segments. */
static rast_status scene_polyline_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t n = c->vert_count;
    if (n < 2) {
        return scene_fail_tok(p, &c->at, RAST_EPARSE,
                              "a polyline2d object needs at least 2 vertices, this one has %zu", n);
    }
    rast_mesh *m = &c->obj.mesh;
    if (scene_mesh_alloc(p->mem, RAST_LINES, n, 2 * (n - 1), m) != RAST_OK) {
        return scene_nomem(p, &c->at);
    }
    for (size_t i = 0; i < n; i++) {
        m->positions[i] = c->verts[i].p;
    }
    for (size_t i = 0; i + 1 < n; i++) {
        m->indices[2 * i] = (uint32_t)i;
        m->indices[2 * i + 1] = (uint32_t)(i + 1);
    }
    return scene_budget(p, &c->at, n, 2 * (n - 1));
}

/* An OBJ file: while the object is coloured its mesh is all the file's
 * vertices, without indices (their colours, white without, are the
 * weakest); the parts wait in extra to become objects of their own
 * (scene_push_obj_parts). */
static rast_status scene_obj_file_mesh(scene_parser *p, scene_object_ctx *c)
{
    scene_obj *extra = c->extra;
    rast_status s = RAST_OK;
    char *path = scene_path_join(p->mem, p->file->name, c->path);
    scene_text text = {0};
    char why[256] = "";
    if (path == NULL) {
        return scene_nomem(p, &c->at);
    }
    s = scene_read_file(p->mem, path, false, &text, why, sizeof why);
    if (s == RAST_ENOMEM) {
        s = scene_nomem(p, &c->at);
    } else if (s != RAST_OK) {
        char shown[SCENE_SHOWN_PATH_SIZE];
        s = scene_fail_tok(p, &c->at, s, "cannot read OBJ file '%s': %s",
                           scene_shown_path(path, shown), why);
    }
    const char *name = NULL;
    if (s == RAST_OK &&
        ((name = scene_add_file(p, path)) == NULL || !scene_add_input(p, name, text.id))) {
        s = scene_nomem(p, &c->at);
    }
    if (s == RAST_OK) {
        scene_file file = {name, text.id, p->file, c->at.line, c->at.col};
        scene_warnings warn = {&p->scene->warnings, &p->scene->warning_count, &p->warning_cap};
        s = scene_obj_parse(text.data, text.len, &file, RAST_SCENE_MAX_VERTICES - p->vertices,
                            RAST_SCENE_MAX_INDICES - p->indices, p->mem, &warn, p->err, extra);
    }
    if (s == RAST_OK) {
        c->obj.mesh = (rast_mesh){.primitive = extra->parts[0].primitive,
                                  .positions = extra->positions,
                                  .colors = extra->colors,
                                  .vertex_count = extra->vertex_count};
        extra->positions = NULL;
        extra->colors = NULL;
    }
    /* The MTL files are inputs of the scene too. */
    for (size_t i = 0; s == RAST_OK && i < extra->mtls.input_count; i++) {
        const scene_mtl_input *in = &extra->mtls.inputs[i];
        const char *mtl = scene_add_file(p, in->path);
        if (mtl == NULL || !scene_add_input(p, mtl, in->id)) {
            s = scene_nomem(p, &c->at);
        }
    }
    free(text.data);
    free(path);
    return s;
}

/* A built-in shape once made (s its status): within the scene's limits. */
static rast_status scene_shape_made(scene_parser *p, scene_object_ctx *c, rast_status s)
{
    if (s != RAST_OK) {
        return scene_nomem(p, &c->at);
    }
    return scene_budget(p, &c->at, c->obj.mesh.vertex_count, c->obj.mesh.index_count);
}

static rast_status scene_cube_mesh(scene_parser *p, scene_object_ctx *c)
{
    return scene_shape_made(p, c, scene_shape_cube(p->mem, &c->obj.mesh));
}

static rast_status scene_pyramid_mesh(scene_parser *p, scene_object_ctx *c)
{
    return scene_shape_made(p, c, scene_shape_pyramid(p->mem, &c->obj.mesh));
}

static rast_status scene_quad_mesh(scene_parser *p, scene_object_ctx *c)
{
    return scene_shape_made(p, c, scene_shape_quad(p->mem, &c->obj.mesh));
}

/* Spheres and grids are checked against the limits before they are made. */
static rast_status scene_sphere_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t nv = 0, ni = 0;
    scene_sphere_size(c->slices, c->stacks, &nv, &ni);
    rast_status s = scene_budget(p, &c->at, nv, ni);
    if (s != RAST_OK) {
        return s;
    }
    return scene_shape_made(
        p, c, scene_shape_sphere(p->mem, c->radius, c->slices, c->stacks, &c->obj.mesh));
}

static rast_status scene_grid_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t nv = 0, ni = 0;
    scene_grid_size(c->divisions, &nv, &ni);
    rast_status s = scene_budget(p, &c->at, nv, ni);
    if (s != RAST_OK) {
        return s;
    }
    return scene_shape_made(p, c, scene_shape_grid(p->mem, c->size, c->divisions, &c->obj.mesh));
}

static rast_status scene_axes_mesh(scene_parser *p, scene_object_ctx *c)
{
    return scene_shape_made(p, c, scene_shape_axes(p->mem, c->length, &c->obj.mesh));
}

static rast_status scene_gridlines_mesh(scene_parser *p, scene_object_ctx *c)
{
    size_t nv = 0, ni = 0;
    scene_gridlines_size(c->divisions, &nv, &ni);
    rast_status s = scene_budget(p, &c->at, nv, ni);
    if (s != RAST_OK) {
        return s;
    }
    return scene_shape_made(p, c,
                            scene_shape_gridlines(p->mem, c->size, c->divisions, &c->obj.mesh));
}

const scene_kind scene_kinds[] = {
    {"cube", scene_cube_mesh, false, RAST_TRIANGLES, 3, 3},
    {"pyramid", scene_pyramid_mesh, false, RAST_TRIANGLES, 3, 3},
    {"quad", scene_quad_mesh, false, RAST_TRIANGLES, 3, 3},
    {"sphere", scene_sphere_mesh, false, RAST_TRIANGLES, 3, 3},
    {"grid", scene_grid_mesh, false, RAST_TRIANGLES, 3, 3},
    {"axes", scene_axes_mesh, false, RAST_LINES, 2, 3},
    {"gridlines", scene_gridlines_mesh, false, RAST_LINES, 2, 3},
    {"triangles", scene_explicit_mesh, false, RAST_TRIANGLES, 3, 3},
    {"lines", scene_explicit_mesh, false, RAST_LINES, 2, 3},
    {"points", scene_explicit_mesh, false, RAST_POINTS, 1, 3},
    {"obj", scene_obj_file_mesh, true, RAST_TRIANGLES, 3, 3},
    {"polygon2d", scene_polygon_mesh, false, RAST_TRIANGLES, 3, 2},
    {"polyline2d", scene_polyline_mesh, false, RAST_LINES, 2, 2},
    {"points2d", scene_explicit_mesh, false, RAST_POINTS, 1, 2},
};
const size_t scene_kind_count = sizeof scene_kinds / sizeof scene_kinds[0];

/* ---- colours ---- */

/* Each vertex coloured by where it lies: its place in the bounding box
 * (position: the unit cube becomes the RGB cube), or its direction from the
 * box's centre (direction: a sphere shows its normals). */
static void scene_color_by_place(rast_mesh *m, scene_color_mode mode)
{
    rast_vec3 lo = m->positions[0], hi = m->positions[0];
    for (size_t i = 1; i < m->vertex_count; i++) {
        rast_vec3 q = m->positions[i];
        lo = rast_vec3_make(fmin(lo.x, q.x), fmin(lo.y, q.y), fmin(lo.z, q.z));
        hi = rast_vec3_make(fmax(hi.x, q.x), fmax(hi.y, q.y), fmax(hi.z, q.z));
    }
    rast_vec3 size = rast_vec3_sub(hi, lo);
    rast_vec3 mid = rast_vec3_scale(rast_vec3_add(lo, hi), 0.5);
    for (size_t i = 0; i < m->vertex_count; i++) {
        rast_vec3 q = m->positions[i];
        rast_vec3 c;
        if (mode == COLOR_POSITION) {
            c.x = (size.x > 0) ? (q.x - lo.x) / size.x : 0;
            c.y = (size.y > 0) ? (q.y - lo.y) / size.y : 0;
            c.z = (size.z > 0) ? (q.z - lo.z) / size.z : 0;
        } else if (rast_vec3_normalize(rast_vec3_sub(q, mid), &c) == RAST_OK) {
            c = rast_vec3_add(rast_vec3_scale(c, 0.5), rast_vec3_make(0.5, 0.5, 0.5));
        } else {
            c = rast_vec3_make(0.5, 0.5, 0.5);
        }
        /* Rounding can step a hair outside [0, 1]. */
        m->colors[i] =
            (rast_color){fmin(fmax(c.x, 0), 1), fmin(fmax(c.y, 0), 1), fmin(fmax(c.z, 0), 1), 1.0};
    }
}

static rast_status scene_object_colors(scene_parser *p, scene_object_ctx *c)
{
    rast_mesh *m = &c->obj.mesh;
    if (c->mode == COLOR_SOLID) {
        for (size_t i = 0; i < m->vertex_count; i++) {
            m->colors[i] = c->color;
        }
    } else if (c->mode != COLOR_NONE) {
        scene_color_by_place(m, c->mode);
    }
    for (size_t i = 0; i < c->vert_count && i < m->vertex_count; i++) {
        if (c->verts[i].has_color) {
            m->colors[i] = c->verts[i].c;
        }
    }
    if (c->colors_at.line == 0) {
        return RAST_OK;
    }
    if (c->color_count != m->vertex_count) {
        return scene_fail_tok(p, &c->colors_at, RAST_EPARSE,
                              "'colors' gives %zu colours but this %s has %zu vertices",
                              c->color_count, c->kind->word, m->vertex_count);
    }
    memcpy(m->colors, c->colors, m->vertex_count * sizeof *m->colors);
    return RAST_OK;
}

/* ---- the object ---- */

static rast_status scene_push_object(scene_parser *p, scene_object_ctx *c)
{
    rast_scene *sc = p->scene;
    if (sc->object_count >= RAST_SCENE_MAX_OBJECTS) {
        return scene_fail_tok(p, &c->at, RAST_ELIMIT, "the scene has more than %d objects",
                              RAST_SCENE_MAX_OBJECTS);
    }
    if (!scene_reserve(p->mem, (void **)&sc->objects, &p->object_cap, sc->object_count + 1,
                       sizeof *sc->objects) ||
        !scene_reserve(p->mem, (void **)&p->corner_normals, &p->corner_normals_cap,
                       sc->object_count + 1, sizeof *p->corner_normals) ||
        !scene_reserve(p->mem, (void **)&p->normals_span, &p->normals_span_cap,
                       sc->object_count + 1, sizeof *p->normals_span)) {
        return scene_nomem(p, &c->at);
    }
    p->corner_normals[sc->object_count] = c->corner_normals;
    p->normals_span[sc->object_count] = 1;
    c->corner_normals = NULL;
    c->obj.xforms = c->xforms;
    c->obj.xform_count = c->xform_count;
    sc->objects[sc->object_count++] = c->obj;
    p->vertices += c->obj.mesh.vertex_count;
    p->indices += c->obj.mesh.index_count;
    /* The scene owns them now. */
    c->xforms = NULL;
    c->obj.mesh = (rast_mesh){0};
    return RAST_OK;
}

/* The transforms of a part after the first: a copy of the first's. */
static rast_status scene_part_xforms(scene_parser *p, scene_object_ctx *c, const rast_object *o)
{
    if (o->xform_count > RAST_SCENE_MAX_XFORMS - p->xforms) {
        return scene_fail_tok(p, &c->at, RAST_ELIMIT, "the scene has more than %d transforms",
                              RAST_SCENE_MAX_XFORMS);
    }
    if (o->xform_count > 0) {
        c->xforms = scene_alloc_array(p->mem, o->xform_count, sizeof *c->xforms);
        if (c->xforms == NULL) {
            return scene_nomem(p, &c->at);
        }
        memcpy(c->xforms, o->xforms, o->xform_count * sizeof *c->xforms);
    }
    c->xform_count = o->xform_count;
    c->xform_cap = o->xform_count;
    p->xforms += o->xform_count;
    return RAST_OK;
}

/* One part of an OBJ file as an object (all: the coloured vertices of the
 * file): the object's settings, with the part's material unless the scene
 * gave a `material` block. */
static rast_status scene_push_obj_part(scene_parser *p, scene_object_ctx *c, const rast_object *o,
                                       rast_mesh *all, scene_obj_part *part, bool last)
{
    c->obj = *o;
    if (part->has_material && !c->material_given) {
        c->obj.material = part->material;
        c->obj.colors_material = false;
    }
    if (scene_obj_part_mesh(p->mem, all, part, last, &c->obj.mesh) != RAST_OK) {
        return scene_nomem(p, &c->at);
    }
    c->corner_normals = part->corner_normals;
    part->corner_normals = NULL;
    rast_status s = scene_budget(p, &c->at, c->obj.mesh.vertex_count, c->obj.mesh.index_count);
    return s == RAST_OK ? scene_push_object(p, c) : s;
}

/* An OBJ file's parts, each an object of the scene, in order; the first
 * takes the object's transforms, the others copies. The normals of the
 * face parts are computed together (scene/normals.h), as one mesh. */
static rast_status scene_push_obj_parts(scene_parser *p, scene_object_ctx *c, scene_obj *file)
{
    rast_mesh all = c->obj.mesh;
    rast_object o = c->obj;
    o.mesh = (rast_mesh){0};
    c->obj.mesh = (rast_mesh){0};
    size_t first = p->scene->object_count, faces = 0;
    rast_status s = RAST_OK;
    for (size_t i = 0; s == RAST_OK && i < file->part_count; i++) {
        if (i > 0) {
            s = scene_part_xforms(p, c, &p->scene->objects[first]);
        }
        if (s == RAST_OK) {
            s = scene_push_obj_part(p, c, &o, &all, &file->parts[i], i + 1 == file->part_count);
        }
        faces += (s == RAST_OK && file->parts[i].primitive == RAST_TRIANGLES);
    }
    for (size_t j = 0; s == RAST_OK && j < faces; j++) {
        p->normals_span[first + j] = (j == 0) ? faces : 0;
    }
    scene_mesh_free(&all);
    return s;
}

rast_status scene_object_build(scene_parser *p, scene_object_ctx *c)
{
    scene_obj file = {0};
    c->extra = &file;
    rast_status s = c->kind->mesh(p, c);
    c->extra = NULL;
    if (s == RAST_OK) {
        s = scene_object_colors(p, c);
    }
    if (s == RAST_OK) {
        s = file.part_count > 0 ? scene_push_obj_parts(p, c, &file) : scene_push_object(p, c);
    }
    scene_obj_free(&file);
    return s;
}
