/*
 * The scene file: top-level settings, groups, includes and the block
 * structure every other part of the parser uses (scene/parser.h).
 *
 * A group's transforms apply to everything inside it after the objects' own
 * transforms, innermost group first. The parser flattens them: when a group
 * closes, its transforms are appended to every object created inside it
 * (includes too), so each object ends up with its full list in the order
 * the transforms apply (the notes' P . M1 . M2 ..., §2.5).
 */
#include "scene/parser.h"
#include "scene/files.h"
#include "scene/loader.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Where a list of members (objects, groups, includes) is being read. */
typedef enum scene_level { SCENE_AT_ROOT, SCENE_AT_INCLUDED, SCENE_AT_GROUP } scene_level;

typedef struct scene_members {
    scene_level level;
    rast_xform *xforms; /* a group's own transforms */
    size_t count, cap;
    bool has_members;
} scene_members;

static const char *const setting_words[] = {"size", "background", "viewport", "camera", NULL};

/* ---- blocks ---- */

rast_status scene_parse_block(scene_parser *p, scene_lexer *lx, const scene_token *open,
                              const char *what, scene_stmt_fn each, void *ctx)
{
    if (open != NULL && p->depth >= RAST_SCENE_MAX_DEPTH) {
        return scene_fail_tok(p, open, RAST_ELIMIT, "blocks are nested more than %d deep",
                              RAST_SCENE_MAX_DEPTH);
    }
    p->depth += (open != NULL);
    scene_stmt st = {0};
    rast_status s;
    for (;;) {
        s = scene_lexer_next(lx, &st);
        if (s != RAST_OK) {
            break;
        }
        if (st.count == 0) {
            if (open != NULL) {
                s = scene_fail_tok(p, open, RAST_EPARSE,
                                   "this '%s' block is never closed (missing '}')", what);
            }
            break;
        }
        size_t argc;
        bool opens;
        s = scene_check_shape(p, &st, &argc, &opens);
        if (s != RAST_OK) {
            break;
        }
        if (st.tok[0].kind == SCENE_TOK_CLOSE) {
            if (open == NULL) {
                s = scene_fail_tok(p, &st.tok[0], RAST_EPARSE, "'}' without a block to close");
            }
            break;
        }
        s = each(p, lx, &st, argc, opens, ctx);
        if (s != RAST_OK) {
            break;
        }
    }
    scene_stmt_free(&st);
    p->depth -= (open != NULL);
    return s;
}

/* ---- where words belong ---- */

rast_status scene_misplaced(scene_parser *p, const scene_token *t, const char *here)
{
    static const char *const camera_words[] = {"eye", "at",     "up",   "near",      "far",
                                               "fov", "aspect", "view", "placement", NULL};
    static const char *const object_words[] = {"color",  "colors",    "shading", "cull",
                                               "depth",  "vertex",    "radius",  "slices",
                                               "stacks", "divisions", NULL};
    static const char *const member_words[] = {"object", "group", "include", NULL};
    const char *belongs = NULL;
    if (scene_word_in(t, setting_words)) {
        belongs = "at the top level of the scene file";
    } else if (scene_word_in(t, camera_words)) {
        belongs = "in the camera block";
    } else if (scene_word_in(t, object_words)) {
        belongs = "in an object block";
    } else if (scene_is_xform_word(t)) {
        belongs = "in an object, a group, or the camera's view or placement block";
    } else if (scene_word_in(t, member_words)) {
        belongs = "at the top level of a scene file or in a group";
    }
    if (belongs == NULL) {
        return scene_fail_tok(p, t, RAST_EPARSE, "unknown statement '%.*s'", SCENE_TOK_ARGS(t));
    }
    return scene_fail_tok(p, t, RAST_EPARSE, "'%.*s' cannot appear %s; it belongs %s",
                          SCENE_TOK_ARGS(t), here, belongs);
}

/* ---- settings: size, background, viewport ---- */

static rast_status scene_once(scene_parser *p, const scene_token *t, rast_source_loc *at)
{
    if (at->line != 0) {
        return scene_fail_tok(p, t, RAST_EPARSE, "'%.*s' is given twice (first at line %d)",
                              SCENE_TOK_ARGS(t), at->line);
    }
    *at = scene_loc_of(p, t);
    return RAST_OK;
}

static rast_status scene_parse_size(scene_parser *p, const scene_stmt *st, size_t argc)
{
    long w = 0, h = 0;
    rast_status s = scene_once(p, &st->tok[0], &p->size_at);
    if (s == RAST_OK) {
        s = scene_arg_count(p, st, argc, 2, 2, "size WIDTH HEIGHT");
    }
    if (s == RAST_OK) {
        s = scene_arg_int(p, &st->tok[1], 1, RAST_MAX_IMAGE_SIZE, "the image width", &w);
    }
    if (s == RAST_OK) {
        s = scene_arg_int(p, &st->tok[2], 1, RAST_MAX_IMAGE_SIZE, "the image height", &h);
    }
    if (s == RAST_OK) {
        p->scene->width = (int)w;
        p->scene->height = (int)h;
    }
    return s;
}

static rast_status scene_parse_background(scene_parser *p, const scene_stmt *st, size_t argc)
{
    static const char usage[] = "background R G B [A] | background #rrggbb[aa]";
    rast_status s = scene_once(p, &st->tok[0], &p->background_at);
    if (s == RAST_OK && argc != 1 && argc != 3) {
        s = scene_arg_count(p, st, argc, argc < 3 ? 3 : 0, 4, usage);
    }
    return (s != RAST_OK) ? s : scene_arg_color(p, &st->tok[1], argc, &p->scene->background);
}

/* The pipeline's limits on a viewport, checked where it is written. */
static rast_status check_viewport_limits(scene_parser *p, const scene_stmt *st, size_t argc,
                                         const rast_viewport *v)
{
    const double reach = RAST_SCENE_MAX_VIEWPORT_REACH;
    if (fabs(v->x0) + v->w / 2 > reach) {
        return scene_fail_tok(p, &st->tok[1], RAST_ELIMIT,
                              "the viewport reaches past x = %.0f (|X0| + W/2 is at most that)",
                              reach);
    }
    if (fabs(v->y0) + v->h / 2 > reach) {
        return scene_fail_tok(p, &st->tok[2], RAST_ELIMIT,
                              "the viewport reaches past y = %.0f (|Y0| + H/2 is at most that)",
                              reach);
    }
    if (argc == 5 && v->zr > RAST_SCENE_MAX_DEPTH_RANGE) {
        return scene_fail_tok(p, &st->tok[5], RAST_ELIMIT,
                              "the depth range ZR must be at most %.0f (2^32 - 1), found %g",
                              RAST_SCENE_MAX_DEPTH_RANGE, v->zr);
    }
    return RAST_OK;
}

static rast_status scene_parse_viewport(scene_parser *p, const scene_stmt *st, size_t argc)
{
    rast_viewport v = {0, 0, 0, 0, 16777215.0};
    rast_status s = scene_once(p, &st->tok[0], &p->viewport_at);
    if (s == RAST_OK) {
        s = scene_arg_count(p, st, argc, 4, 5, "viewport X0 Y0 WIDTH HEIGHT [ZR]");
    }
    if (s == RAST_OK) {
        s = scene_arg_number(p, &st->tok[1], &v.x0);
    }
    if (s == RAST_OK) {
        s = scene_arg_number(p, &st->tok[2], &v.y0);
    }
    if (s == RAST_OK) {
        s = scene_arg_positive(p, &st->tok[3], "the viewport width", &v.w);
    }
    if (s == RAST_OK) {
        s = scene_arg_positive(p, &st->tok[4], "the viewport height", &v.h);
    }
    if (s == RAST_OK && argc == 5) {
        s = scene_arg_positive(p, &st->tok[5], "the depth range ZR", &v.zr);
    }
    if (s == RAST_OK) {
        s = check_viewport_limits(p, st, argc, &v);
    }
    if (s == RAST_OK) {
        p->scene->viewport = v;
        p->scene->viewport_given = true;
    }
    return s;
}

static rast_status scene_setting(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                 size_t argc, bool opens)
{
    const scene_token *w = &st->tok[0];
    bool camera = scene_tok_is(w, "camera");
    rast_status s = scene_check_opens(p, st, opens, camera);
    if (s != RAST_OK) {
        return s;
    }
    if (camera) {
        s = scene_once(p, w, &p->camera_at);
        return (s != RAST_OK) ? s : scene_parse_camera(p, lx, st, argc, opens);
    }
    if (scene_tok_is(w, "size")) {
        return scene_parse_size(p, st, argc);
    }
    if (scene_tok_is(w, "background")) {
        return scene_parse_background(p, st, argc);
    }
    return scene_parse_viewport(p, st, argc);
}

static rast_status scene_members_stmt(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                      size_t argc, bool opens, void *ctx);

/* ---- groups ---- */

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

static rast_status scene_parse_group(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                     size_t argc, bool opens)
{
    rast_status s = scene_check_opens(p, st, opens, true);
    if (s == RAST_OK) {
        s = scene_arg_count(p, st, argc, 0, 0, "group {");
    }
    if (s != RAST_OK) {
        return s;
    }
    scene_token open = st->tok[0];
    scene_members g = {SCENE_AT_GROUP, NULL, 0, 0, false};
    size_t first = p->scene->object_count;
    s = scene_parse_block(p, lx, &open, "group", scene_members_stmt, &g);
    if (s == RAST_OK) {
        s = scene_apply_group(p, &open, &g, first);
    }
    free(g.xforms);
    return s;
}

static rast_status scene_group_xform(scene_parser *p, const scene_stmt *st, size_t argc,
                                     scene_members *m)
{
    const scene_token *w = &st->tok[0];
    if (m->level != SCENE_AT_GROUP) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "'%.*s' outside a block: a transform belongs in an object, a group, "
                              "or the camera's view or placement block",
                              SCENE_TOK_ARGS(w));
    }
    if (m->has_members) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "a group's transforms must come before its objects, groups and "
                              "includes (they apply to all of them)");
    }
    rast_xform xf;
    rast_status s = scene_parse_xform(p, st, argc, &xf);
    return (s != RAST_OK) ? s : scene_xform_push(p, w, &m->xforms, &m->count, &m->cap, &xf);
}

static const char *scene_level_name(scene_level level)
{
    return level == SCENE_AT_GROUP ? "inside a group" : "at the top level";
}

static rast_status scene_members_stmt(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                      size_t argc, bool opens, void *ctx)
{
    scene_members *m = ctx;
    const scene_token *w = &st->tok[0];
    if (scene_tok_is(w, "object") || scene_tok_is(w, "group") || scene_tok_is(w, "include")) {
        m->has_members = true;
        if (scene_tok_is(w, "object")) {
            return scene_parse_object(p, lx, st, argc, opens);
        }
        if (scene_tok_is(w, "group")) {
            return scene_parse_group(p, lx, st, argc, opens);
        }
        rast_status s = scene_check_opens(p, st, opens, false);
        return (s != RAST_OK) ? s : scene_parse_include(p, st, argc);
    }
    if (scene_is_xform_word(w)) {
        rast_status s = scene_check_opens(p, st, opens, false);
        return (s != RAST_OK) ? s : scene_group_xform(p, st, argc, m);
    }
    if (scene_word_in(w, setting_words)) {
        if (m->level == SCENE_AT_ROOT) {
            return scene_setting(p, lx, st, argc, opens);
        }
        if (m->level == SCENE_AT_INCLUDED) {
            return scene_fail_tok(p, w, RAST_EPARSE,
                                  "'%.*s' cannot appear in an included file: only the main scene "
                                  "file sets the image size, background, camera and viewport",
                                  SCENE_TOK_ARGS(w));
        }
    }
    return scene_misplaced(p, w, scene_level_name(m->level));
}

rast_status scene_parse_file_members(scene_parser *p, const scene_file *file, const char *text,
                                     size_t len)
{
    scene_lexer lx;
    scene_lexer_init(&lx, text, len, file, p->mem, p->err);
    const scene_file *outer = p->file;
    p->file = file;
    p->include_depth++;
    scene_members m = {SCENE_AT_INCLUDED, NULL, 0, 0, false};
    rast_status s = scene_parse_block(p, &lx, NULL, "file", scene_members_stmt, &m);
    p->include_depth--;
    p->file = outer;
    scene_lexer_free(&lx);
    return s;
}

/* ---- loading ---- */

/* What the statements leave for the pipeline: the viewport follows the
 * image unless one was given; the camera's location names the scene file
 * when there was no camera block. */
static void scene_finish(scene_parser *p, const scene_file *root)
{
    rast_scene *sc = p->scene;
    if (!sc->viewport_given) {
        sc->viewport = rast_viewport_default(sc->width, sc->height);
    }
    if (sc->camera.loc.file == NULL) {
        sc->camera.loc = (rast_source_loc){root->name, 0, 0};
    }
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
        scene_members m = {SCENE_AT_ROOT, NULL, 0, 0, false};
        s = scene_parse_block(&p, &lx, NULL, "scene", scene_members_stmt, &m);
        scene_lexer_free(&lx);
    }
    if (s != RAST_OK) {
        rast_scene_free(&sc);
        return s;
    }
    scene_finish(&p, &root);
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
