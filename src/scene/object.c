/*
 * `object KIND [PATH] {` ... `}` and the object table (scene/statements.h):
 * what an object is made of, how it is coloured and drawn, and its own
 * transforms in the order they apply.
 *
 * The statements are gathered here; object_mesh.c then makes the mesh and
 * colours it.
 */
#include "scene/object.h"
#include "scene/lighting.h"
#include "scene/shapes.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void scene_object_ctx_free(scene_object_ctx *c)
{
    free(c->path);
    free(c->xforms);
    free(c->colors);
    free(c->verts);
    scene_mesh_free(&c->obj.mesh);
    free(c->corner_normals);
}

/* ---- statements ---- */

static rast_status scene_obj_color(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    const scene_stmt *st = call->st;
    size_t argc = call->argc;
    const char *usage = call->row->usage;
    const scene_token *a = &st->tok[1];
    if (argc == 1 && scene_tok_is(a, "position")) {
        c->mode = COLOR_POSITION;
        return RAST_OK;
    }
    if (argc == 1 && scene_tok_is(a, "direction")) {
        c->mode = COLOR_DIRECTION;
        return RAST_OK;
    }
    if (argc == 1 && a->kind == SCENE_TOK_WORD && !scene_tok_numeric(a)) {
        return scene_fail_tok(p, a, RAST_EPARSE, "unknown colour '%.*s' (usage: %s)",
                              SCENE_TOK_ARGS(a), usage);
    }
    if (argc == 2) {
        rast_status s = scene_arg_count(p, st, argc, 3, 4, usage);
        if (s != RAST_OK) {
            return s;
        }
    }
    c->mode = COLOR_SOLID;
    return scene_arg_color(p, a, argc, &c->color);
}

/* colors: one colour per vertex, each #rrggbb or three numbers r g b. */
static rast_status scene_obj_colors(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    const scene_stmt *st = call->st;
    size_t argc = call->argc;
    rast_status s = RAST_OK;
    c->colors_at = st->tok[0];
    for (size_t i = 1; s == RAST_OK && i <= argc;) {
        const scene_token *t = &st->tok[i];
        size_t n = (t->kind == SCENE_TOK_COLOR) ? 1 : 3;
        if (i + n > argc + 1) {
            return scene_fail_tok(p, t, RAST_EPARSE,
                                  "incomplete colour: 'colors' takes three numbers (r g b) or "
                                  "one #rrggbb for each vertex");
        }
        if (!scene_reserve(p->mem, (void **)&c->colors, &c->color_cap, c->color_count + 1,
                           sizeof *c->colors)) {
            return scene_nomem(p, t);
        }
        s = scene_arg_color(p, t, n, &c->colors[c->color_count]);
        c->color_count += (s == RAST_OK);
        i += n;
    }
    return s;
}

/* vertex X Y Z [R G B [A] | #rrggbb[aa]], or for a 2D kind
 * vertex X Y [R G B [A] | #rrggbb[aa]] at z = 0. */
static rast_status scene_obj_vertex(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    const scene_stmt *st = call->st;
    size_t argc = call->argc;
    size_t d = (c->kind != NULL && c->kind->dims == 2) ? 2 : 3;
    rast_status s = RAST_OK;
    if (argc < d) {
        return scene_arg_count(p, st, argc, d, SIZE_MAX, call->row->usage);
    }
    if (argc == d + 2 || argc > d + 4 ||
        (argc == d + 1 && st->tok[d + 1].kind != SCENE_TOK_COLOR)) {
        size_t bad = argc > d + 4 ? d + 5 : d + 1;
        return scene_fail_tok(p, &st->tok[bad], RAST_EPARSE,
                              "'vertex' takes %s, then optionally R G B [A] or a #rrggbb[aa] "
                              "colour: %zu, %zu or %zu numbers, and this one has %zu",
                              d == 2 ? "X Y" : "X Y Z", d, d + 3, d + 4, argc);
    }
    if (p->vertices + c->vert_count + 1 > RAST_SCENE_MAX_VERTICES) {
        return scene_fail_tok(p, &st->tok[0], RAST_ELIMIT, "the scene has more than %d vertices",
                              RAST_SCENE_MAX_VERTICES);
    }
    scene_vertex v = {{0, 0, 0}, {1, 1, 1, 1}, argc > d};
    if (d == 2) {
        s = scene_arg_number(p, &st->tok[1], &v.p.x);
        if (s == RAST_OK) {
            s = scene_arg_number(p, &st->tok[2], &v.p.y);
        }
    } else {
        s = scene_arg_vec3(p, &st->tok[1], &v.p);
    }
    if (s == RAST_OK && v.has_color) {
        s = scene_arg_color(p, &st->tok[d + 1], argc - d, &v.c);
    }
    if (s != RAST_OK) {
        return s;
    }
    if (!scene_reserve(p->mem, (void **)&c->verts, &c->vert_cap, c->vert_count + 1,
                       sizeof *c->verts)) {
        return scene_nomem(p, &st->tok[0]);
    }
    c->verts[c->vert_count++] = v;
    return RAST_OK;
}

/* ---- properties: one value each ---- */

static rast_status scene_obj_shading(scene_parser *p, const scene_call *call)
{
    static const char *const shading[] = {"smooth", "flat", NULL};
    scene_object_ctx *c = call->ctx;
    int choice = 0;
    rast_status s = scene_arg_choice(p, &call->st->tok[1], shading, "'shading'", &choice);
    c->obj.shading = (choice == 1) ? RAST_SHADE_FLAT : RAST_SHADE_SMOOTH;
    return s;
}

static rast_status scene_obj_cull(scene_parser *p, const scene_call *call)
{
    static const char *const cull[] = {"none", "back", "front", NULL};
    static const rast_cull modes[] = {RAST_CULL_NONE, RAST_CULL_BACK, RAST_CULL_FRONT};
    scene_object_ctx *c = call->ctx;
    int choice = 0;
    rast_status s = scene_arg_choice(p, &call->st->tok[1], cull, "'cull'", &choice);
    c->obj.cull = modes[choice];
    return s;
}

static rast_status scene_obj_depth(scene_parser *p, const scene_call *call)
{
    static const char *const onoff[] = {"off", "on", NULL};
    scene_object_ctx *c = call->ctx;
    int choice = 0;
    rast_status s = scene_arg_choice(p, &call->st->tok[1], onoff, "'depth'", &choice);
    c->obj.depth_test = (choice == 1);
    return s;
}

static rast_status scene_obj_radius(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    return scene_arg_positive(p, &call->st->tok[1], "the radius", &c->radius);
}

static rast_status scene_obj_size(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    return scene_arg_positive(p, &call->st->tok[1], "the grid size", &c->size);
}

static rast_status scene_obj_length(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    return scene_arg_positive(p, &call->st->tok[1], "the axis length", &c->length);
}

/* slices, stacks, divisions: a whole number from lo, named by its word. */
static rast_status scene_obj_count(scene_parser *p, const scene_call *call, long lo, long *out)
{
    return scene_arg_int(p, &call->st->tok[1], lo, RAST_SCENE_MAX_SUBDIVISIONS, call->row->word,
                         out);
}

static rast_status scene_obj_slices(scene_parser *p, const scene_call *call)
{
    return scene_obj_count(p, call, 3, &((scene_object_ctx *)call->ctx)->slices);
}

static rast_status scene_obj_stacks(scene_parser *p, const scene_call *call)
{
    return scene_obj_count(p, call, 2, &((scene_object_ctx *)call->ctx)->stacks);
}

static rast_status scene_obj_divisions(scene_parser *p, const scene_call *call)
{
    return scene_obj_count(p, call, 1, &((scene_object_ctx *)call->ctx)->divisions);
}

static rast_status scene_obj_material(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    c->material_given = true;
    return scene_parse_material(p, call, &c->obj.material, &c->obj.colors_material);
}

/* ---- the table ---- */

static const char *const for_sphere[] = {"sphere", NULL};
static const char *const for_grid[] = {"grid", "gridlines", NULL};
static const char *const for_axes[] = {"axes", NULL};
static const char *const for_vertices[] = {"triangles",  "lines",    "points", "polygon2d",
                                           "polyline2d", "points2d", NULL};
/* What lighting reaches: every kind made of triangles. */
static const char *const for_triangles[] = {"cube", "pyramid",   "quad", "sphere",
                                            "grid", "triangles", "obj",  NULL};

static const scene_statement object_rows[] = {
    {"color",
     1,
     4,
     SCENE_LINE,
     "color R G B [A] | color #rrggbb[aa] | color position | color direction",
     scene_obj_color,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"colors",
     1,
     (size_t)-1,
     SCENE_LINE,
     "colors R G B  R G B ...",
     scene_obj_colors,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"shading",
     1,
     1,
     SCENE_LINE,
     "shading flat|smooth",
     scene_obj_shading,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"cull", 1, 1, SCENE_LINE, "cull back|front|none", scene_obj_cull, true, NULL, {0}, 0, NULL},
    {"depth", 1, 1, SCENE_LINE, "depth on|off", scene_obj_depth, true, NULL, {0}, 0, NULL},
    {"radius", 1, 1, SCENE_LINE, "radius R", scene_obj_radius, true, for_sphere, {0}, 0, NULL},
    {"slices", 1, 1, SCENE_LINE, "slices N", scene_obj_slices, true, for_sphere, {0}, 0, NULL},
    {"stacks", 1, 1, SCENE_LINE, "stacks N", scene_obj_stacks, true, for_sphere, {0}, 0, NULL},
    {"length", 1, 1, SCENE_LINE, "length L", scene_obj_length, true, for_axes, {0}, 0, NULL},
    {"size", 1, 1, SCENE_LINE, "size S", scene_obj_size, true, for_grid, {0}, 0, NULL},
    {"divisions",
     1,
     1,
     SCENE_LINE,
     "divisions N",
     scene_obj_divisions,
     true,
     for_grid,
     {0},
     0,
     NULL},
    {"material",
     0,
     0,
     SCENE_BLOCK,
     "material {",
     scene_obj_material,
     true,
     for_triangles,
     {0},
     0,
     NULL},
    {"vertex",
     2,
     SIZE_MAX, /* scene_obj_vertex says what a vertex takes */
     SCENE_LINE,
     "vertex X Y Z | vertex X Y Z R G B [A] | vertex X Y Z #rrggbb[aa] | vertex X Y | vertex X Y "
     "R G B [A] | vertex X Y #rrggbb[aa]",
     scene_obj_vertex,
     false,
     for_vertices,
     {0},
     0,
     NULL},
};
const scene_table scene_object_table =
    SCENE_TABLE("In an object block (with its transforms)", "in an object block", object_rows);
_Static_assert(sizeof object_rows / sizeof object_rows[0] <= SCENE_OBJECT_ROWS_MAX,
               "room in scene_object_ctx.seen for every row");

/* "triangles, lines and points" */
static void scene_kind_list(char *buf, size_t size, const char *const *kinds)
{
    buf[0] = '\0';
    for (size_t i = 0; kinds[i] != NULL; i++) {
        size_t used = strlen(buf);
        const char *sep = (i == 0) ? "" : (kinds[i + 1] == NULL) ? " and " : ", ";
        snprintf(buf + used, size - used, "%s%s", sep, kinds[i]);
    }
}

/* A statement for some kinds only must be in one of them; a property is
 * given at most once. */
static rast_status scene_object_before(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    const scene_statement *row = call->row;
    const scene_token *w = &call->st->tok[0];
    if (row->kinds != NULL && !scene_word_is_one_of(c->kind->word, row->kinds)) {
        char kinds[128];
        scene_kind_list(kinds, sizeof kinds, row->kinds);
        return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' is only for %s objects (this is a %s)",
                              SCENE_TOK_ARGS(w), kinds, c->kind->word);
    }
    return scene_given_once(p, call, &scene_object_table, c->seen, " in this object");
}

static rast_status scene_object_xform(scene_parser *p, const scene_call *call)
{
    scene_object_ctx *c = call->ctx;
    rast_xform xf;
    rast_status s = scene_parse_xform(p, call, &xf);
    return (s != RAST_OK) ? s
                          : scene_xform_push(p, &call->st->tok[0], &c->xforms, &c->xform_count,
                                             &c->xform_cap, &xf);
}

static const scene_block scene_object_block = {
    "object",
    "in an object block",
    "an object block",
    {&scene_object_table, NULL},
    scene_object_xform,
    scene_object_before,
    NULL,
};

/* ---- the object statement ---- */

/* object KIND [PATH]: the kind, and an obj object's file. */
static rast_status scene_object_head(scene_parser *p, const scene_call *call, scene_object_ctx *c)
{
    const scene_stmt *st = call->st;
    int kind = 0;
    rast_status s = scene_arg_choice_of(p, &st->tok[1], scene_kinds, scene_kind_count,
                                        sizeof scene_kinds[0], "the object kind", &kind);
    if (s != RAST_OK) {
        return s;
    }
    c->kind = &scene_kinds[kind];
    if (c->kind->takes_path) {
        if (call->argc != 2) {
            return scene_fail_tok(p, &st->tok[1], RAST_EPARSE,
                                  "an obj object needs its file: object obj \"PATH\"");
        }
        return scene_arg_path(p, &st->tok[2], &c->path);
    }
    return scene_arg_count(p, st, call->argc, 1, 1, call->row->usage);
}

rast_status scene_parse_object(scene_parser *p, const scene_call *call)
{
    const scene_stmt *st = call->st;
    scene_object_ctx c;
    memset(&c, 0, sizeof c);
    c.at = st->tok[0];
    c.radius = 1.0;
    c.slices = 24;
    c.stacks = 12;
    c.size = 2.0;
    c.length = 1.0;
    c.divisions = 8;
    c.obj.shading = RAST_SHADE_SMOOTH;
    c.obj.cull = RAST_CULL_NONE;
    c.obj.depth_test = true;
    c.obj.material = rast_material_default();
    c.obj.colors_material = true;
    c.obj.loc = scene_loc_of(p, &c.at);
    rast_status s = scene_object_head(p, call, &c);
    if (s == RAST_OK) {
        snprintf(c.obj.kind, sizeof c.obj.kind, "%s", c.kind->word);
        /* 2D shapes are drawn in the order written, as on paper (§1.1),
         * unless the object says 'depth on'. */
        c.obj.depth_test = c.kind->dims != 2;
        if (call->opens) {
            s = scene_parse_block(p, call->lx, &c.at, &scene_object_block, &c);
        }
    }
    if (s == RAST_OK) {
        s = scene_object_build(p, &c);
    }
    scene_object_ctx_free(&c);
    return s;
}
