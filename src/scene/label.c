/*
 * The label statement (rast/labels.h): `label "TEXT" at X Y Z [colour]`,
 * a name written next to a point of the figure, kept in the scene model for
 * the renderer to draw after the 3D pass.
 */
#include "scene/statements.h"

#include "rast/labels.h"

#include <string.h>

/* The text: a quoted string of 1 to RAST_LABEL_MAX_TEXT characters the
 * font has. */
static rast_status label_text(scene_parser *p, const scene_token *t, rast_label *out)
{
    if (t->kind != SCENE_TOK_STRING) {
        return scene_fail_tok(
            p, t, RAST_EPARSE,
            "a label's text is written in double quotes: label \"TEXT\" at X Y Z");
    }
    if (t->len == 0 || t->len > RAST_LABEL_MAX_TEXT) {
        return scene_fail_tok(p, t, RAST_EPARSE, "a label's text has 1 to %d characters, found %zu",
                              RAST_LABEL_MAX_TEXT, t->len);
    }
    for (size_t i = 0; i < t->len; i++) {
        if (!rast_label_glyph_known(t->text[i])) {
            scene_token at = *t;
            at.col += (int)i + 1; /* past the opening quote */
            return scene_fail_tok(p, &at, RAST_EPARSE,
                                  "a label's text is printable ASCII (the font has no other "
                                  "characters); byte %zu is 0x%02x",
                                  i + 1, (unsigned)(unsigned char)t->text[i]);
        }
    }
    memcpy(out->text, t->text, t->len);
    out->text[t->len] = '\0';
    return RAST_OK;
}

/* An optional text colour after the point, with enough contrast against
 * the label's dark box (RAST_LABEL_MIN_CONTRAST). */
static rast_status label_color(scene_parser *p, const scene_call *c, rast_label *out)
{
    const scene_token *t = &c->st->tok[6];
    size_t n = c->argc - 5;
    if (n == 0) {
        return RAST_OK;
    }
    if (n == 2 || (n == 1 && t->kind != SCENE_TOK_COLOR)) {
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "a label's colour is R G B or #rrggbb after the point (usage: %s)",
                              c->row->usage);
    }
    rast_status s = scene_arg_color(p, t, n, &out->color);
    double ratio = rast_label_contrast(out->color);
    if (s == RAST_OK && ratio < RAST_LABEL_MIN_CONTRAST) {
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "this label colour has contrast %.2f against the label's dark box; "
                              "it needs at least %.1f (a lighter colour)",
                              ratio, RAST_LABEL_MIN_CONTRAST);
    }
    return s;
}

static rast_status label_push(scene_parser *p, const scene_token *w, const rast_label *label)
{
    rast_scene *sc = p->scene;
    if (sc->label_count >= RAST_SCENE_MAX_LABELS) {
        return scene_fail_tok(p, w, RAST_ELIMIT, "the scene has more than %d labels",
                              RAST_SCENE_MAX_LABELS);
    }
    if (!scene_reserve(p->mem, (void **)&sc->labels, &p->label_cap, sc->label_count + 1,
                       sizeof *sc->labels)) {
        return scene_nomem(p, w);
    }
    sc->labels[sc->label_count++] = *label;
    return RAST_OK;
}

rast_status scene_parse_label(scene_parser *p, const scene_call *c)
{
    const scene_token *t = c->st->tok;
    rast_label label;
    memset(&label, 0, sizeof label);
    label.color = (rast_color){1, 1, 1, 1};
    label.loc = scene_loc_of(p, &t[0]);
    rast_status s = label_text(p, &t[1], &label);
    if (s == RAST_OK && !scene_tok_is(&t[2], "at")) {
        s = scene_fail_tok(p, &t[2], RAST_EPARSE,
                           "expected 'at' after the label's text (usage: %s)", c->row->usage);
    }
    if (s == RAST_OK) {
        s = scene_arg_vec3(p, &t[3], &label.at);
    }
    if (s == RAST_OK) {
        s = label_color(p, c, &label);
    }
    return s == RAST_OK ? label_push(p, &t[0], &label) : s;
}
