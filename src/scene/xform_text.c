/*
 * One transform statement from a string (rast_xform_parse, rast/scene.h):
 * the scene language's own transform table and handlers, run on a text that
 * holds nothing else, so a transform given on the command line is read
 * exactly as it would be in an object block and its errors are located the
 * same way (NAME:LINE:COL).
 */
#include "scene/statements.h"

#include <string.h>

/* What the block's transform handler fills: the statement, and how many
 * were given (only one is allowed). */
typedef struct xform_text {
    rast_xform xf;
    size_t count;
} xform_text;

static rast_status xform_text_one(scene_parser *p, const scene_call *c)
{
    xform_text *t = c->ctx;
    if (t->count > 0) {
        return scene_fail_tok(p, &c->st->tok[0], RAST_EPARSE,
                              "one transform statement is read here; '%.*s' is a second one",
                              SCENE_TOK_ARGS(&c->st->tok[0]));
    }
    t->count++;
    return scene_parse_xform(p, c, &t->xf);
}

static const scene_block xform_text_block = {
    "transform", "in a transform", "a transform", {NULL, NULL}, xform_text_one, NULL, NULL,
};

rast_status rast_xform_parse(const char *text, const char *name, rast_xform *out, rast_error *err)
{
    if (text == NULL || out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "rast_xform_parse: no text or no transform");
    }
    if (name == NULL) {
        name = "<string>";
    }
    rast_scene sc;
    rast_scene_init(&sc);
    scene_mem mem = {0, 0};
    scene_parser p;
    memset(&p, 0, sizeof p);
    p.scene = &sc;
    p.err = err;
    p.mem = &mem;
    scene_file file = {name, {false, 0, 0}, NULL, 0, 0};
    p.file = &file;
    scene_lexer lx;
    scene_lexer_init(&lx, text, strlen(text), &file, &mem, err);
    xform_text t;
    memset(&t, 0, sizeof t);
    rast_status s = scene_parse_block(&p, &lx, NULL, &xform_text_block, &t);
    scene_lexer_free(&lx);
    if (s == RAST_OK && t.count == 0) {
        s = rast_error_at(err, RAST_EPARSE, name, 1, 1,
                          "no transform statement (translate, scale, rotate, reflect, align, "
                          "quaternion or matrix)");
    }
    if (s == RAST_OK) {
        *out = t.xf;
    }
    return s;
}
