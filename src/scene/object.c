/*
 * `object KIND [PATH] {` ... `}` (scene/parser.h): what an object is made of,
 * how it is coloured and drawn, and its own transforms in the order they
 * apply.
 *
 * The statements are gathered here; object_mesh.c then makes the mesh and
 * colours it.
 */
#include "scene/object.h"
#include "scene/shapes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const prop_words[] = {"color", "colors",    "shading", "cull",
                                         "depth", "radius",    "slices",  "stacks",
                                         "size",  "divisions", NULL};

static void scene_object_ctx_free(scene_object_ctx *c)
{
    free(c->path);
    free(c->xforms);
    free(c->colors);
    free(c->verts);
    scene_mesh_free(&c->obj.mesh);
}

/* ---- statements ---- */

static rast_status scene_obj_color(scene_parser *p, const scene_stmt *st, size_t argc,
                                   scene_object_ctx *c)
{
    static const char usage[] =
        "color R G B [A] | color #rrggbb | color position | color direction";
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
    if (argc != 1 && argc != 3) {
        rast_status s = scene_arg_count(p, st, argc, argc < 3 ? 3 : 0, 4, usage);
        if (s != RAST_OK) {
            return s;
        }
    }
    c->mode = COLOR_SOLID;
    return scene_arg_color(p, a, argc, &c->color);
}

/* colors: one colour per vertex, each #rrggbb or three numbers r g b. */
static rast_status scene_obj_colors(scene_parser *p, const scene_stmt *st, size_t argc,
                                    scene_object_ctx *c)
{
    rast_status s =
        scene_arg_count(p, st, argc, 1, (size_t)-1, "colors R G B  R G B ... (one per vertex)");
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

/* vertex X Y Z [R G B [A] | #rrggbb[aa]] */
static rast_status scene_obj_vertex(scene_parser *p, const scene_stmt *st, size_t argc,
                                    scene_object_ctx *c)
{
    static const char usage[] = "vertex X Y Z [R G B [A] | #rrggbb]";
    rast_status s = RAST_OK;
    if (argc != 3 && argc != 4 && argc != 6 && argc != 7) {
        s = scene_arg_count(p, st, argc, argc < 3 ? 3 : 0, argc < 6 ? 4 : 7, usage);
        return s;
    }
    if (p->vertices + c->vert_count + 1 > RAST_SCENE_MAX_VERTICES) {
        return scene_fail_tok(p, &st->tok[0], RAST_ELIMIT, "the scene has more than %d vertices",
                              RAST_SCENE_MAX_VERTICES);
    }
    scene_vertex v = {{0, 0, 0}, {1, 1, 1, 1}, argc > 3};
    s = scene_arg_vec3(p, &st->tok[1], &v.p);
    if (s == RAST_OK && v.has_color) {
        s = scene_arg_color(p, &st->tok[4], argc - 3, &v.c);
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

/* A kind-specific statement must be in an object of kind `want` (K_TRIANGLES
 * standing for all three kinds made of vertex lines); kinds names them. */
static rast_status scene_obj_kind_check(scene_parser *p, const scene_token *w,
                                        const scene_object_ctx *c, int want, const char *kinds)
{
    bool ok = (want == K_TRIANGLES)
                  ? (c->kind == K_TRIANGLES || c->kind == K_LINES || c->kind == K_POINTS)
                  : (c->kind == want);
    if (!ok) {
        return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' is only for %s objects (this is a %s)",
                              SCENE_TOK_ARGS(w), kinds, scene_kind_words[c->kind]);
    }
    return RAST_OK;
}

/* The one value of a property statement (all but color and colors). */
static rast_status scene_obj_prop_value(scene_parser *p, const scene_token *a, int prop,
                                        scene_object_ctx *c)
{
    static const char *const shading[] = {"smooth", "flat", NULL};
    static const char *const cull[] = {"none", "back", "front", NULL};
    static const char *const onoff[] = {"off", "on", NULL};
    int choice = 0;
    long n = 0;
    const long most = RAST_SCENE_MAX_SUBDIVISIONS;
    rast_status s = RAST_OK;
    switch (prop) {
    case P_SHADING:
        s = scene_arg_choice(p, a, shading, "'shading'", &choice);
        c->obj.shading = (choice == 1) ? RAST_SHADE_FLAT : RAST_SHADE_SMOOTH;
        return s;
    case P_CULL:
        s = scene_arg_choice(p, a, cull, "'cull'", &choice);
        c->obj.cull = (choice == 1)   ? RAST_CULL_BACK
                      : (choice == 2) ? RAST_CULL_FRONT
                                      : RAST_CULL_NONE;
        return s;
    case P_DEPTH:
        s = scene_arg_choice(p, a, onoff, "'depth'", &choice);
        c->obj.depth_test = (choice == 1);
        return s;
    case P_RADIUS:
        return scene_arg_positive(p, a, "the radius", &c->radius);
    case P_SIZE:
        return scene_arg_positive(p, a, "the grid size", &c->size);
    case P_SLICES:
        s = scene_arg_int(p, a, 3, most, "slices", &n);
        c->slices = n;
        return s;
    case P_STACKS:
        s = scene_arg_int(p, a, 2, most, "stacks", &n);
        c->stacks = n;
        return s;
    default:
        s = scene_arg_int(p, a, 1, most, "divisions", &n);
        c->divisions = n;
        return s;
    }
}

static rast_status scene_obj_prop(scene_parser *p, const scene_stmt *st, size_t argc, int prop,
                                  scene_object_ctx *c)
{
    static const char *const usage[] = {"",
                                        "",
                                        "shading flat|smooth",
                                        "cull back|front|none",
                                        "depth on|off",
                                        "radius R",
                                        "slices N",
                                        "stacks N",
                                        "size S",
                                        "divisions N"};
    const scene_token *w = &st->tok[0];
    rast_status s = RAST_OK;
    if (prop >= P_RADIUS) {
        int want = (prop == P_SIZE || prop == P_DIVISIONS) ? K_GRID : K_SPHERE;
        s = scene_obj_kind_check(p, w, c, want, scene_kind_words[want]);
    }
    if (s == RAST_OK && c->seen[prop] != 0) {
        s = scene_fail_tok(p, w, RAST_EPARSE,
                           "'%.*s' is given twice in this object (first at line %d)",
                           SCENE_TOK_ARGS(w), c->seen[prop]);
    }
    if (s != RAST_OK) {
        return s;
    }
    c->seen[prop] = w->line;
    if (prop == P_COLOR) {
        return scene_obj_color(p, st, argc, c);
    }
    if (prop == P_COLORS) {
        return scene_obj_colors(p, st, argc, c);
    }
    s = scene_arg_count(p, st, argc, 1, 1, usage[prop]);
    return (s != RAST_OK) ? s : scene_obj_prop_value(p, &st->tok[1], prop, c);
}

static rast_status scene_object_stmt(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                     size_t argc, bool opens, void *vctx)
{
    (void)lx;
    scene_object_ctx *c = vctx;
    const scene_token *w = &st->tok[0];
    bool known =
        scene_is_xform_word(w) || scene_word_in(w, prop_words) || scene_tok_is(w, "vertex");
    if (!known) {
        return scene_misplaced(p, w, "in an object block");
    }
    rast_status s = scene_check_opens(p, st, opens, false);
    if (s != RAST_OK) {
        return s;
    }
    if (scene_is_xform_word(w)) {
        rast_xform xf;
        s = scene_parse_xform(p, st, argc, &xf);
        return (s != RAST_OK)
                   ? s
                   : scene_xform_push(p, w, &c->xforms, &c->xform_count, &c->xform_cap, &xf);
    }
    if (scene_tok_is(w, "vertex")) {
        s = scene_obj_kind_check(p, w, c, K_TRIANGLES, "triangles, lines and points");
        return (s != RAST_OK) ? s : scene_obj_vertex(p, st, argc, c);
    }
    for (int i = 0; i < P_COUNT; i++) {
        if (scene_tok_is(w, prop_words[i])) {
            return scene_obj_prop(p, st, argc, i, c);
        }
    }
    return RAST_OK;
}

const char *const scene_kind_words[] = {"cube",      "pyramid", "quad",   "sphere", "grid",
                                        "triangles", "lines",   "points", "obj",    NULL};

static rast_status scene_object_head(scene_parser *p, const scene_stmt *st, size_t argc,
                                     scene_object_ctx *c)
{
    static const char usage[] = "object cube|pyramid|quad|sphere|grid|triangles|lines|points [{] "
                                "| object obj \"PATH\" [{]";
    rast_status s = scene_arg_count(p, st, argc, 1, 2, usage);
    if (s == RAST_OK) {
        s = scene_arg_choice(p, &st->tok[1], scene_kind_words, "the object kind", &c->kind);
    }
    if (s == RAST_OK && c->kind == K_OBJ) {
        if (argc != 2) {
            return scene_fail_tok(p, &st->tok[1], RAST_EPARSE,
                                  "an obj object needs its file: object obj \"PATH\"");
        }
        s = scene_arg_path(p, &st->tok[2], &c->path);
    } else if (s == RAST_OK && argc != 1) {
        s = scene_arg_count(p, st, argc, 1, 1, usage);
    }
    return s;
}

rast_status scene_parse_object(scene_parser *p, scene_lexer *lx, const scene_stmt *st, size_t argc,
                               bool opens)
{
    scene_object_ctx c;
    memset(&c, 0, sizeof c);
    c.at = st->tok[0];
    c.radius = 1.0;
    c.slices = 24;
    c.stacks = 12;
    c.size = 2.0;
    c.divisions = 8;
    c.obj.shading = RAST_SHADE_SMOOTH;
    c.obj.cull = RAST_CULL_NONE;
    c.obj.depth_test = true;
    c.obj.loc = scene_loc_of(p, &c.at);
    rast_status s = scene_object_head(p, st, argc, &c);
    if (s == RAST_OK) {
        snprintf(c.obj.kind, sizeof c.obj.kind, "%s", scene_kind_words[c.kind]);
        if (opens) {
            s = scene_parse_block(p, lx, &c.at, "object", scene_object_stmt, &c);
        }
    }
    if (s == RAST_OK) {
        s = scene_object_build(p, &c);
    }
    scene_object_ctx_free(&c);
    return s;
}
