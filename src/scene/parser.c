/*
 * The scene file: the settings and members tables (scene/statements.h),
 * groups, and loading a scene.
 *
 * A group's transforms apply to everything inside it after the objects' own
 * transforms, innermost group first. The parser flattens them: when a group
 * closes, its transforms are appended to every object created inside it
 * (includes too), so each object ends up with its full list in the order
 * the transforms apply (the notes' P . M1 . M2 ..., §2.5).
 */
#include "scene/files.h"
#include "scene/lighting.h"
#include "scene/loader.h"
#include "scene/normals.h"
#include "scene/statements.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A list of members (objects, groups, includes) being read: a scene file,
 * an included file or a group. */
typedef struct scene_members {
    rast_xform *xforms; /* a group's own transforms */
    size_t count, cap;
    bool has_members;
} scene_members;

/* ---- settings: size, background, viewport (camera.c: the camera) ---- */

/* Each setting at most once. */
static rast_status scene_settings_before(scene_parser *p, const scene_call *c)
{
    return scene_given_once(p, c, &scene_settings_table, p->setting_at, "");
}

static rast_status scene_parse_size(scene_parser *p, const scene_call *c)
{
    long w = 0, h = 0;
    rast_status s = scene_arg_int(p, &c->st->tok[1], 1, RAST_IMAGE_MAX_SIZE, "the image width", &w);
    if (s == RAST_OK) {
        s = scene_arg_int(p, &c->st->tok[2], 1, RAST_IMAGE_MAX_SIZE, "the image height", &h);
    }
    if (s == RAST_OK) {
        p->scene->width = (int)w;
        p->scene->height = (int)h;
    }
    return s;
}

static rast_status scene_parse_background(scene_parser *p, const scene_call *c)
{
    rast_status s = RAST_OK;
    if (c->argc == 2) {
        s = scene_arg_count(p, c->st, c->argc, 3, 4, c->row->usage);
    }
    return (s != RAST_OK) ? s : scene_arg_color(p, &c->st->tok[1], c->argc, &p->scene->background);
}

/* The pipeline's limits on a viewport, checked where it is written. */
static rast_status check_viewport_limits(scene_parser *p, const scene_call *c,
                                         const rast_viewport *v)
{
    const double reach = RAST_SCENE_MAX_VIEWPORT_REACH;
    const scene_token *t = c->st->tok;
    if (fabs(v->x0) + v->w / 2 > reach) {
        return scene_fail_tok(p, &t[1], RAST_ELIMIT,
                              "the viewport reaches past x = %.0f (|X0| + W/2 is at most that)",
                              reach);
    }
    if (fabs(v->y0) + v->h / 2 > reach) {
        return scene_fail_tok(p, &t[2], RAST_ELIMIT,
                              "the viewport reaches past y = %.0f (|Y0| + H/2 is at most that)",
                              reach);
    }
    if (c->argc == 5 && v->zr > RAST_SCENE_MAX_DEPTH_RANGE) {
        return scene_fail_tok(p, &t[5], RAST_ELIMIT,
                              "the depth range ZR must be at most %.0f (2^32 - 1), found %g",
                              RAST_SCENE_MAX_DEPTH_RANGE, v->zr);
    }
    return RAST_OK;
}

static rast_status scene_parse_viewport(scene_parser *p, const scene_call *c)
{
    rast_viewport v = {0, 0, 0, 0, 16777215.0};
    const scene_token *t = c->st->tok;
    rast_status s = scene_arg_number(p, &t[1], &v.x0);
    if (s == RAST_OK) {
        s = scene_arg_number(p, &t[2], &v.y0);
    }
    if (s == RAST_OK) {
        s = scene_arg_positive(p, &t[3], "the viewport width", &v.w);
    }
    if (s == RAST_OK) {
        s = scene_arg_positive(p, &t[4], "the viewport height", &v.h);
    }
    if (s == RAST_OK && c->argc == 5) {
        s = scene_arg_positive(p, &t[5], "the depth range ZR", &v.zr);
    }
    if (s == RAST_OK) {
        s = check_viewport_limits(p, c, &v);
    }
    if (s == RAST_OK) {
        p->scene->viewport = v;
        p->scene->viewport_given = true;
    }
    return s;
}

static const scene_part label_parts[] = {{"at", "a point", "X Y Z"}, {NULL, NULL, NULL}};

static const scene_statement settings_rows[] = {
    {"size", 2, 2, SCENE_LINE, "size WIDTH HEIGHT", scene_parse_size, true, NULL, {0}, 0, NULL},
    {"background",
     1,
     4,
     SCENE_LINE,
     "background R G B [A] | background #rrggbb[aa]",
     scene_parse_background,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"viewport",
     4,
     5,
     SCENE_LINE,
     "viewport X0 Y0 WIDTH HEIGHT [ZR]",
     scene_parse_viewport,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"camera", 0, 0, SCENE_BLOCK, "camera {", scene_parse_camera, true, NULL, {0}, 0, NULL},
    {"light", 0, 0, SCENE_BLOCK, "light {", scene_parse_light, false, NULL, {0}, 0, NULL},
    {"ambient",
     1,
     4,
     SCENE_LINE,
     "ambient R G B [A] | ambient #rrggbb[aa]",
     scene_parse_global_ambient,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"two-sided",
     1,
     1,
     SCENE_LINE,
     "two-sided on|off",
     scene_parse_two_sided,
     true,
     NULL,
     {0},
     0,
     NULL},
    {"label",
     5,
     8,
     SCENE_LINE,
     "label \"TEXT\" at X Y Z | label \"TEXT\" at X Y Z R G B | label \"TEXT\" at X Y Z #rrggbb",
     scene_parse_label,
     false,
     NULL,
     {0},
     0,
     label_parts},
};
const scene_table scene_settings_table = SCENE_TABLE(
    "The main scene file's settings", "at the top level of the scene file", settings_rows);
_Static_assert(sizeof settings_rows / sizeof settings_rows[0] <= SCENE_SETTINGS_MAX,
               "room in scene_parser.setting_at for every setting");

/* ---- groups ---- */

static const scene_block scene_group_block;

/* Append the group's transforms to each object made inside it. */
static rast_status scene_apply_group(scene_parser *p, const scene_token *at, const scene_members *g,
                                     size_t first)
{
    rast_scene *sc = p->scene;
    for (size_t i = first; i < sc->object_count && g->count > 0; i++) {
        rast_object *o = &sc->objects[i];
        if (p->xforms + g->count > RAST_SCENE_MAX_XFORMS) {
            return scene_fail_tok(p, at, RAST_ELIMIT, "the scene has more than %d transforms",
                                  RAST_SCENE_MAX_XFORMS);
        }
        rast_xform *grown =
            scene_realloc(p->mem, o->xforms, (o->xform_count + g->count) * sizeof *grown);
        if (grown == NULL) {
            return scene_nomem(p, at);
        }
        memcpy(grown + o->xform_count, g->xforms, g->count * sizeof *grown);
        o->xforms = grown;
        o->xform_count += g->count;
        p->xforms += g->count;
    }
    return RAST_OK;
}

static rast_status scene_parse_group(scene_parser *p, const scene_call *c)
{
    scene_token open = c->st->tok[0];
    scene_members g = {NULL, 0, 0, false};
    size_t first = p->scene->object_count;
    rast_status s = scene_parse_block(p, c->lx, &open, &scene_group_block, &g);
    if (s == RAST_OK) {
        s = scene_apply_group(p, &open, &g, first);
    }
    free(g.xforms);
    return s;
}

/* A transform in a group, before its members. */
static rast_status scene_group_xform(scene_parser *p, const scene_call *c)
{
    scene_members *m = c->ctx;
    const scene_token *w = &c->st->tok[0];
    if (m->has_members) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "a group's transforms must come before its objects, groups and "
                              "includes (they apply to all of them)");
    }
    rast_xform xf;
    rast_status s = scene_parse_xform(p, c, &xf);
    return (s != RAST_OK) ? s : scene_xform_push(p, w, &m->xforms, &m->count, &m->cap, &xf);
}

/* ---- members: object, group, include ---- */

static rast_status scene_member_object(scene_parser *p, const scene_call *c)
{
    ((scene_members *)c->ctx)->has_members = true;
    return scene_parse_object(p, c);
}

static rast_status scene_member_group(scene_parser *p, const scene_call *c)
{
    ((scene_members *)c->ctx)->has_members = true;
    return scene_parse_group(p, c);
}

static rast_status scene_member_include(scene_parser *p, const scene_call *c)
{
    ((scene_members *)c->ctx)->has_members = true;
    return scene_parse_include(p, c);
}

static const scene_statement member_rows[] = {
    {"object",
     1,
     2,
     SCENE_LINE_OR_BLOCK,
     "object cube|pyramid|quad|sphere|grid|axes|gridlines|triangles|lines|points [{] | object obj "
     "\"PATH\" [{] | object polygon2d|polyline2d|points2d [{]",
     scene_member_object,
     false,
     NULL,
     {0},
     0,
     NULL},
    {"group", 0, 0, SCENE_BLOCK, "group {", scene_member_group, false, NULL, {0}, 0, NULL},
    {"include",
     1,
     1,
     SCENE_LINE,
     "include \"PATH\"",
     scene_member_include,
     false,
     NULL,
     {0},
     0,
     NULL},
};
const scene_table scene_members_table =
    SCENE_TABLE("Members, at the top level of any scene file and in groups",
                "at the top level of a scene file or in a group", member_rows);

/* Outside every block a transform has nothing to act on; an included file
 * cannot set what only the main scene file sets. */
static rast_status scene_outside_misplaced(scene_parser *p, const scene_call *c)
{
    const scene_token *w = &c->st->tok[0];
    if (scene_table_find(&scene_transform_table, w) != NULL) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "'%.*s' outside a block: a transform belongs in an object, a group, "
                              "or the camera's view or placement block",
                              SCENE_TOK_ARGS(w));
    }
    if (scene_table_find(&scene_settings_table, w) != NULL) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "'%.*s' cannot appear in an included file: only the main scene "
                              "file sets the image size, background, camera, viewport, lighting "
                              "and labels",
                              SCENE_TOK_ARGS(w));
    }
    return RAST_OK;
}

static const scene_block scene_root_block = {
    "scene",
    "at the top level",
    "the top level",
    {&scene_settings_table, &scene_members_table},
    NULL,
    scene_settings_before,
    scene_outside_misplaced,
};
static const scene_block scene_included_block = {
    "file", "at the top level",      "an included file", {&scene_members_table, NULL}, NULL,
    NULL,   scene_outside_misplaced,
};
static const scene_block scene_group_block = {
    "group", "inside a group", "a group", {&scene_members_table, NULL}, scene_group_xform, NULL,
    NULL,
};

rast_status scene_parse_file_members(scene_parser *p, const scene_file *file, const char *text,
                                     size_t len)
{
    scene_lexer lx;
    scene_lexer_init(&lx, text, len, file, p->mem, p->err);
    const scene_file *outer = p->file;
    p->file = file;
    p->include_depth++;
    scene_members m = {NULL, 0, 0, false};
    rast_status s = scene_parse_block(p, &lx, NULL, &scene_included_block, &m);
    p->include_depth--;
    p->file = outer;
    scene_lexer_free(&lx);
    return s;
}

/* ---- loading ---- */

/* What the statements leave for the pipeline: the viewport follows the
 * image unless one was given; the camera's location names the scene file
 * when there was no camera block. */
static rast_status scene_finish(scene_parser *p, const scene_file *root)
{
    rast_scene *sc = p->scene;
    if (!sc->viewport_given) {
        sc->viewport = rast_viewport_default(sc->width, sc->height);
    }
    if (sc->camera.loc.file == NULL) {
        sc->camera.loc = (rast_source_loc){root->name, 0, 0};
    }
    rast_status s = RAST_OK;
    for (size_t i = 0; s == RAST_OK && sc->lighting.light_count > 0 && i < sc->object_count; i++) {
        if (p->normals_span[i] > 0) {
            s = scene_object_normals(p, i, p->normals_span[i], &p->corner_normals[i]);
        }
    }
    return s;
}

static void scene_corner_normals_free(scene_parser *p)
{
    for (size_t i = 0; p->corner_normals != NULL && i < p->scene->object_count; i++) {
        free(p->corner_normals[i]);
    }
    free(p->corner_normals);
    p->corner_normals = NULL;
    free(p->normals_span);
    p->normals_span = NULL;
}

/* Parse text as the scene file `name`. read is the identity of the file the
 * text was read from (it becomes the scene's first input), or NULL for text
 * handed over as a string. */
static rast_status scene_load(const char *text, size_t len, const char *name,
                              const scene_file_id *read, scene_mem *mem, rast_scene *out,
                              rast_error *err)
{
    rast_scene sc;
    rast_scene_init(&sc);
    scene_parser p;
    memset(&p, 0, sizeof p);
    p.scene = &sc;
    p.err = err;
    p.mem = mem;
    scene_file root = {NULL, read != NULL ? *read : scene_file_id_of(name), NULL, 0, 0};
    rast_status s = RAST_OK;
    if ((root.name = scene_add_file(&p, name)) == NULL ||
        (read != NULL && !scene_add_input(&p, root.name, root.id))) {
        s = rast_error_at(err, RAST_ENOMEM, name, 1, 1, "out of memory");
    }
    if (s == RAST_OK) {
        p.file = &root;
        scene_lexer lx;
        scene_lexer_init(&lx, text, len, &root, mem, err);
        scene_members m = {NULL, 0, 0, false};
        s = scene_parse_block(&p, &lx, NULL, &scene_root_block, &m);
        scene_lexer_free(&lx);
    }
    if (s == RAST_OK) {
        s = scene_finish(&p, &root);
    }
    scene_corner_normals_free(&p);
    if (s != RAST_OK) {
        rast_scene_free(&sc);
        return s;
    }
    *out = sc;
    return RAST_OK;
}

rast_status scene_load_text(const char *text, size_t len, const char *name, scene_mem *mem,
                            rast_scene *out, rast_error *err)
{
    if (out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "rast_scene_load: no scene to fill");
    }
    rast_scene_init(out);
    if (text == NULL) {
        return rast_error_set(err, RAST_EINVAL, "rast_scene_load: no text");
    }
    return scene_load(text, len, name != NULL ? name : "<string>", NULL, mem, out, err);
}

rast_status scene_load_path(const char *path, scene_mem *mem, rast_scene *out, rast_error *err)
{
    if (out == NULL || path == NULL) {
        return rast_error_set(err, RAST_EINVAL, "rast_scene_load_file: no path or no scene");
    }
    rast_scene_init(out);
    const char *name = (strcmp(path, "-") == 0) ? "<stdin>" : path;
    char why[256] = "";
    scene_text text = {0};
    rast_status s = scene_read_file(mem, path, true, &text, why, sizeof why);
    if (s == RAST_ENOMEM) {
        return rast_error_at(err, s, name, 1, 1, "out of memory");
    }
    if (s != RAST_OK) {
        return rast_error_at(err, s, name, 1, 1, "cannot read scene file: %s", why);
    }
    s = scene_load(text.data, text.len, name, &text.id, mem, out, err);
    free(text.data);
    return s;
}

rast_status rast_scene_load_file(const char *path, rast_scene *out, rast_error *err)
{
    return scene_load_path(path, NULL, out, err);
}

rast_status rast_scene_load_string(const char *text, const char *name, rast_scene *out,
                                   rast_error *err)
{
    return scene_load_text(text, text == NULL ? 0 : strlen(text), name, NULL, out, err);
}
