/* Statement arguments: counts, numbers, angles, colours, paths (scene/parser.h). */
#include "scene/numbers.h"
#include "scene/parser.h"
#include "scene/suggest.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

rast_status scene_fail_tok(scene_parser *p, const scene_token *t, rast_status st, const char *fmt,
                           ...)
{
    char text[RAST_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    return scene_fail(p->err, p->file, t->line, t->col, st, "%s", text);
}

rast_status scene_nomem(scene_parser *p, const scene_token *t)
{
    return scene_fail_nomem(p->err, p->file, t->line, t->col);
}

rast_source_loc scene_loc_of(const scene_parser *p, const scene_token *t)
{
    return (rast_source_loc){p->file->name, t->line, t->col};
}

rast_status scene_check_shape(scene_parser *p, const scene_stmt *st, size_t *argc, bool *opens)
{
    const scene_token *t = st->tok;
    *argc = 0;
    *opens = false;
    if (t[0].kind == SCENE_TOK_CLOSE) {
        if (st->count > 1) {
            return scene_fail_tok(p, &t[1], RAST_EPARSE, "'}' must be alone on its line");
        }
        return RAST_OK;
    }
    if (t[0].kind == SCENE_TOK_OPEN) {
        return scene_fail_tok(p, &t[0], RAST_EPARSE,
                              "'{' must end the line that opens its block (write 'group {', "
                              "'object cube {', 'camera {')");
    }
    if (t[0].kind != SCENE_TOK_WORD || scene_tok_numeric(&t[0])) {
        return scene_fail_tok(p, &t[0], RAST_EPARSE, "expected a statement, found '%.*s'",
                              SCENE_TOK_ARGS(&t[0]));
    }
    for (size_t i = 1; i < st->count; i++) {
        if (t[i].kind == SCENE_TOK_CLOSE) {
            return scene_fail_tok(p, &t[i], RAST_EPARSE, "'}' must be alone on its line");
        }
        if (t[i].kind == SCENE_TOK_OPEN && i + 1 < st->count) {
            return scene_fail_tok(p, &t[i + 1], RAST_EPARSE,
                                  "nothing may follow '{' on its line (one statement per line)");
        }
    }
    *opens = (t[st->count - 1].kind == SCENE_TOK_OPEN);
    *argc = st->count - 1 - (*opens ? 1 : 0);
    return RAST_OK;
}

rast_status scene_check_opens(scene_parser *p, const scene_stmt *st, bool opens, bool wants)
{
    const scene_token *w = &st->tok[0];
    if (wants && !opens) {
        return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' needs '{' at the end of its line",
                              SCENE_TOK_ARGS(w));
    }
    if (!wants && opens) {
        return scene_fail_tok(p, &st->tok[st->count - 1], RAST_EPARSE,
                              "'%.*s' does not open a block", SCENE_TOK_ARGS(w));
    }
    return RAST_OK;
}

rast_status scene_arg_count(scene_parser *p, const scene_stmt *st, size_t argc, size_t min,
                            size_t max, const char *usage)
{
    const scene_token *w = &st->tok[0];
    if (argc < min) {
        return scene_fail_tok(p, w, RAST_EPARSE, "too few arguments to '%.*s' (usage: %s)",
                              SCENE_TOK_ARGS(w), usage);
    }
    if (argc > max) {
        return scene_fail_tok(p, &st->tok[1 + max], RAST_EPARSE,
                              "too many arguments to '%.*s' (usage: %s)", SCENE_TOK_ARGS(w), usage);
    }
    return RAST_OK;
}

/* Case-insensitive: is s[0..n) the word w? */
static bool scene_same_word(const char *s, size_t n, const char *w)
{
    if (strlen(w) != n) {
        return false;
    }
    for (size_t i = 0; i < n; i++) {
        char c = s[i];
        if (c >= 'A' && c <= 'Z') {
            c = (char)(c - 'A' + 'a');
        }
        if (c != w[i]) {
            return false;
        }
    }
    return true;
}

/* "nan", "inf", "-infinity", ...: spelled like a number strtod would take. */
static bool scene_is_nonfinite_word(const scene_token *t)
{
    const char *s = t->text;
    size_t n = t->len;
    if (n > 0 && (s[0] == '+' || s[0] == '-')) {
        s++;
        n--;
    }
    return scene_same_word(s, n, "nan") || scene_same_word(s, n, "inf") ||
           scene_same_word(s, n, "infinity");
}

/* A number and what follows it in the same token (*suffix, *suffix_len). */
static rast_status scene_number_with_suffix(scene_parser *p, const scene_token *t, double *out,
                                            const char **suffix, size_t *suffix_len)
{
    if (t->kind != SCENE_TOK_WORD) {
        return scene_fail_tok(p, t, RAST_EPARSE, "expected a number, found %s",
                              t->kind == SCENE_TOK_STRING  ? "a string"
                              : t->kind == SCENE_TOK_COLOR ? "a colour"
                                                           : "a brace");
    }
    if (scene_is_nonfinite_word(t)) {
        return scene_fail_tok(p, t, RAST_EINVAL, "'%.*s' is not allowed: numbers must be finite",
                              SCENE_TOK_ARGS(t));
    }
    size_t used = 0;
    scene_num r = scene_parse_double(t->text, t->len, out, &used);
    if (r == SCENE_NUM_BAD) {
        return scene_fail_tok(p, t, RAST_EPARSE, "expected a number, found '%.*s'",
                              SCENE_TOK_ARGS(t));
    }
    if (r == SCENE_NUM_RANGE) {
        return scene_fail_tok(p, t, RAST_EINVAL,
                              "number '%.*s' is out of range (too large for a double)",
                              SCENE_TOK_ARGS(t));
    }
    *suffix = t->text + used;
    *suffix_len = t->len - used;
    return RAST_OK;
}

rast_status scene_arg_number(scene_parser *p, const scene_token *t, double *out)
{
    const char *suffix;
    size_t n;
    rast_status st = scene_number_with_suffix(p, t, out, &suffix, &n);
    if (st == RAST_OK && n > 0) {
        return scene_fail_tok(p, t, RAST_EPARSE, "expected a number, found '%.*s'",
                              SCENE_TOK_ARGS(t));
    }
    return st;
}

rast_status scene_arg_angle(scene_parser *p, const scene_token *t, double *degrees)
{
    const char *suffix;
    size_t n;
    double v = 0;
    rast_status st = scene_number_with_suffix(p, t, &v, &suffix, &n);
    if (st != RAST_OK) {
        return st;
    }
    if (n == 3 && memcmp(suffix, "rad", 3) == 0) {
        v = rast_rad_to_deg(v);
    } else if (n != 0 && !(n == 3 && memcmp(suffix, "deg", 3) == 0)) {
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "unknown angle unit in '%.*s' (angles are degrees; write 'rad' "
                              "after the number for radians)",
                              SCENE_TOK_ARGS(t));
    }
    if (!isfinite(v)) {
        return scene_fail_tok(p, t, RAST_EINVAL, "angle '%.*s' is out of range", SCENE_TOK_ARGS(t));
    }
    *degrees = v;
    return RAST_OK;
}

rast_status scene_arg_vec3(scene_parser *p, const scene_token *t, rast_vec3 *out)
{
    double c[3];
    for (int i = 0; i < 3; i++) {
        rast_status st = scene_arg_number(p, &t[i], &c[i]);
        if (st != RAST_OK) {
            return st;
        }
    }
    *out = rast_vec3_make(c[0], c[1], c[2]);
    return RAST_OK;
}

rast_status scene_arg_int(scene_parser *p, const scene_token *t, long lo, long hi, const char *what,
                          long *out)
{
    long v = 0;
    scene_num r = (t->kind == SCENE_TOK_WORD) ? scene_parse_long(t->text, t->len, 100000000L, &v)
                                              : SCENE_NUM_BAD;
    if (r == SCENE_NUM_BAD) {
        double d;
        size_t used;
        bool decimal = t->kind == SCENE_TOK_WORD &&
                       scene_parse_double(t->text, t->len, &d, &used) == SCENE_NUM_OK &&
                       used == t->len;
        return scene_fail_tok(p, t, RAST_EPARSE, "%s must be a whole number, found '%.*s'%s", what,
                              SCENE_TOK_ARGS(t), decimal ? "" : " (not a number)");
    }
    if (r == SCENE_NUM_RANGE || v > hi) {
        return scene_fail_tok(p, t, RAST_ELIMIT, "%s must be at most %ld, found '%.*s'", what, hi,
                              SCENE_TOK_ARGS(t));
    }
    if (v < lo) {
        return scene_fail_tok(p, t, RAST_EINVAL, "%s must be at least %ld, found %ld", what, lo, v);
    }
    *out = v;
    return RAST_OK;
}

rast_status scene_arg_positive(scene_parser *p, const scene_token *t, const char *what, double *out)
{
    rast_status st = scene_arg_number(p, t, out);
    if (st == RAST_OK && !(*out > 0)) {
        return scene_fail_tok(p, t, RAST_EINVAL, "%s must be greater than 0, found %g", what, *out);
    }
    return st;
}

rast_status scene_arg_color(scene_parser *p, const scene_token *t, size_t n, rast_color *out)
{
    double c[4] = {0, 0, 0, 1};
    if (n == 1 && t[0].kind == SCENE_TOK_COLOR) {
        scene_parse_hex_color(t[0].text, t[0].len, c);
    } else if (n == 3 || n == 4) {
        for (size_t i = 0; i < n; i++) {
            rast_status st = scene_arg_number(p, &t[i], &c[i]);
            if (st != RAST_OK) {
                return st;
            }
            if (c[i] < 0 || c[i] > 1) {
                return scene_fail_tok(p, &t[i], RAST_EINVAL,
                                      "colour components lie between 0 and 1, found %g", c[i]);
            }
        }
    } else {
        return scene_fail_tok(p, &t[0], RAST_EPARSE,
                              "a colour is 3 or 4 numbers (r g b [a], each 0 to 1) or #rrggbb");
    }
    *out = (rast_color){c[0], c[1], c[2], c[3]};
    return RAST_OK;
}

rast_status scene_arg_path(scene_parser *p, const scene_token *t, char **out)
{
    if (t->kind != SCENE_TOK_STRING && t->kind != SCENE_TOK_WORD) {
        return scene_fail_tok(p, t, RAST_EPARSE, "expected a file name");
    }
    if (t->len == 0) {
        return scene_fail_tok(p, t, RAST_EINVAL, "the file name is empty");
    }
    *out = scene_strndup(p->mem, t->text, t->len);
    return (*out == NULL) ? scene_nomem(p, t) : RAST_OK;
}

bool scene_word_is_one_of(const char *word, const char *const *list)
{
    for (size_t i = 0; list[i] != NULL; i++) {
        if (strcmp(word, list[i]) == 0) {
            return true;
        }
    }
    return false;
}

/* The word that row i of rows (each stride bytes, its word first) starts with. */
static const char *scene_row_word(const void *rows, size_t stride, size_t i)
{
    const void *row = (const char *)rows + i * stride;
    return *(const char *const *)row;
}

rast_status scene_arg_choice_of(scene_parser *p, const scene_token *t, const void *rows,
                                size_t count, size_t stride, const char *what, int *index)
{
    char list[256] = "";
    scene_suggestion near;
    scene_suggest_init(&near, t);
    for (size_t i = 0; i < count; i++) {
        const char *word = scene_row_word(rows, stride, i);
        if (scene_tok_is(t, word)) {
            *index = (int)i;
            return RAST_OK;
        }
        scene_suggest_consider(&near, word);
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s'%s'", i == 0 ? "" : ", ", word);
    }
    if (near.word != NULL) {
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "%s must be one of %s, found '%.*s'; did you mean '%s'?", what, list,
                              SCENE_TOK_ARGS(t), near.word);
    }
    return scene_fail_tok(p, t, RAST_EPARSE, "%s must be one of %s, found '%.*s'", what, list,
                          SCENE_TOK_ARGS(t));
}

rast_status scene_arg_choice(scene_parser *p, const scene_token *t, const char *const *words,
                             const char *what, int *index)
{
    size_t n = 0;
    while (words[n] != NULL) {
        n++;
    }
    return scene_arg_choice_of(p, t, words, n, sizeof words[0], what, index);
}
