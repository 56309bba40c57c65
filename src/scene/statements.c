/*
 * Running a block's statements from the tables (scene/statements.h): the
 * lookup, the checks every statement shares, and the messages for a word
 * that belongs elsewhere or nowhere.
 */
#include "scene/statements.h"
#include "scene/suggest.h"

#include <stdio.h>
#include <string.h>

const scene_table *const scene_tables[] = {
    &scene_settings_table, &scene_camera_table, &scene_object_table,   &scene_transform_table,
    &scene_members_table,  &scene_light_table,  &scene_material_table, NULL};

const scene_statement *scene_table_find(const scene_table *table, const scene_token *t)
{
    for (size_t i = 0; table != NULL && i < table->count; i++) {
        if (scene_tok_is(t, table->rows[i].word)) {
            return &table->rows[i];
        }
    }
    return NULL;
}

size_t scene_row_index(const scene_table *table, const scene_statement *row)
{
    return (size_t)(row - table->rows);
}

rast_status scene_given_once(scene_parser *p, const scene_call *call, const scene_table *table,
                             scene_token *seen_by_row, const char *where)
{
    const scene_token *w = &call->st->tok[0];
    size_t i = 0;
    while (i < table->count && &table->rows[i] != call->row) {
        i++; /* by equality: the row may belong to another of the block's tables */
    }
    if (i == table->count || !call->row->once) {
        return RAST_OK;
    }
    scene_token *seen = &seen_by_row[i];
    if (seen->line != 0) {
        return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' is given twice%s (first at line %d)",
                              SCENE_TOK_ARGS(w), where, seen->line);
    }
    *seen = *w;
    return RAST_OK;
}

/* ---- words that are not the block's ---- */

static void suggest_from(scene_suggestion *s, const scene_table *table)
{
    for (size_t i = 0; table != NULL && i < table->count; i++) {
        scene_suggest_consider(s, table->rows[i].word);
    }
}

/* "eye, at, up" from a table, appended to buf. */
static void list_words(char *buf, size_t size, const scene_table *table)
{
    for (size_t i = 0; table != NULL && i < table->count; i++) {
        size_t used = strlen(buf);
        snprintf(buf + used, size - used, "%s%s", used > 0 ? ", " : "", table->rows[i].word);
    }
}

/* What the block takes, for a message: "eye, at, up" and "the transforms
 * translate, scale, ...". */
static void block_words(char *buf, size_t size, const scene_block *b)
{
    buf[0] = '\0';
    list_words(buf, size, b->tables[0]);
    list_words(buf, size, b->tables[1]);
    if (b->transform != NULL) {
        size_t used = strlen(buf);
        snprintf(buf + used, size - used, "%sthe transforms ", used > 0 ? " and " : "");
        char xforms[256] = "";
        list_words(xforms, sizeof xforms, &scene_transform_table);
        used = strlen(buf);
        snprintf(buf + used, size - used, "%s", xforms);
    }
}

/* A word no table knows: the block's closest word, else the closest word
 * of another block (saying where it belongs), else what the block takes. */
static rast_status scene_unknown(scene_parser *p, const scene_block *b, const scene_token *w)
{
    scene_suggestion s;
    scene_suggest_init(&s, w);
    suggest_from(&s, b->tables[0]);
    suggest_from(&s, b->tables[1]);
    if (b->transform != NULL) {
        suggest_from(&s, &scene_transform_table);
    }
    if (s.word != NULL) {
        return scene_fail_tok(p, w, RAST_EPARSE, "unknown statement '%.*s'; did you mean '%s'?",
                              SCENE_TOK_ARGS(w), s.word);
    }
    for (size_t i = 0; scene_tables[i] != NULL; i++) {
        suggest_from(&s, scene_tables[i]);
        if (s.word != NULL) {
            return scene_fail_tok(p, w, RAST_EPARSE,
                                  "unknown statement '%.*s'; did you mean '%s' (which belongs %s)?",
                                  SCENE_TOK_ARGS(w), s.word, scene_tables[i]->belongs);
        }
    }
    char words[768];
    block_words(words, sizeof words, b);
    return scene_fail_tok(p, w, RAST_EPARSE, "unknown statement '%.*s' (%s takes %s)",
                          SCENE_TOK_ARGS(w), b->name, words[0] != '\0' ? words : "nothing");
}

/* A word in the wrong block: say where it belongs. */
static rast_status scene_misplaced(scene_parser *p, const scene_block *b, const scene_call *c)
{
    const scene_token *w = &c->st->tok[0];
    if (b->misplaced != NULL) {
        rast_status s = b->misplaced(p, c);
        if (s != RAST_OK) {
            return s;
        }
    }
    for (size_t i = 0; scene_tables[i] != NULL; i++) {
        if (scene_table_find(scene_tables[i], w) != NULL) {
            return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' cannot appear %s; it belongs %s",
                                  SCENE_TOK_ARGS(w), b->here, scene_tables[i]->belongs);
        }
    }
    return scene_unknown(p, b, w);
}

/* ---- running a statement ---- */

/* How many arguments follow argument i before the end or the next of the
 * row's keywords. */
static size_t part_run(const scene_call *c, size_t i)
{
    size_t n = 0;
    for (size_t j = i + 1; j <= c->argc; j++, n++) {
        for (const scene_part *k = c->row->parts; k->word != NULL; k++) {
            if (scene_tok_is(&c->st->tok[j], k->word)) {
                return n;
            }
        }
    }
    return n;
}

/* Each keyword part has its three numbers (scene_statement.parts). */
static rast_status scene_check_parts(scene_parser *p, const scene_call *c)
{
    for (size_t i = 1; c->row->parts != NULL && i <= c->argc; i++) {
        const scene_token *t = &c->st->tok[i];
        for (const scene_part *k = c->row->parts; k->word != NULL; k++) {
            size_t n = scene_tok_is(t, k->word) ? part_run(c, i) : 3;
            if (n < 3) {
                return scene_fail_tok(p, t, RAST_EPARSE,
                                      "'%s' needs %s, three numbers %s, and %s (usage: %s)",
                                      k->word, k->what, k->names,
                                      n == 0   ? "none follow it"
                                      : n == 1 ? "1 follows it"
                                               : "2 follow it",
                                      c->row->usage);
            }
        }
    }
    return RAST_OK;
}

/* What every statement is checked for, in this order: a block where it
 * must or must not open one, the block's own rules, its keyword parts, the argument
 * count. */
static rast_status scene_check_row(scene_parser *p, const scene_block *b, const scene_call *c)
{
    const scene_statement *row = c->row;
    rast_status s = RAST_OK;
    if (row->opens != SCENE_LINE_OR_BLOCK) {
        s = scene_check_opens(p, c->st, c->opens, row->opens == SCENE_BLOCK);
    }
    if (s == RAST_OK && b->before != NULL) {
        s = b->before(p, c);
    }
    if (s == RAST_OK) {
        s = scene_check_parts(p, c);
    }
    if (s != RAST_OK) {
        return s;
    }
    return scene_arg_count(p, c->st, c->argc, row->min_args, row->max_args, row->usage);
}

rast_status scene_dispatch(scene_parser *p, const scene_block *block, scene_lexer *lx,
                           const scene_stmt *st, size_t argc, bool opens, void *ctx)
{
    scene_call c = {lx, st, argc, opens, NULL, ctx};
    const scene_token *w = &st->tok[0];
    scene_handler handler = NULL;
    for (size_t i = 0; i < 2 && c.row == NULL; i++) {
        c.row = scene_table_find(block->tables[i], w);
    }
    if (c.row != NULL) {
        handler = c.row->handler;
    } else if (block->transform != NULL) {
        c.row = scene_table_find(&scene_transform_table, w);
        handler = block->transform;
    }
    if (c.row == NULL) {
        return scene_misplaced(p, block, &c);
    }
    rast_status s = scene_check_row(p, block, &c);
    return (s != RAST_OK) ? s : handler(p, &c);
}

rast_status scene_parse_block(scene_parser *p, scene_lexer *lx, const scene_token *open,
                              const scene_block *block, void *ctx)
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
                                   "this '%s' block is never closed (missing '}')", block->what);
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
        s = scene_dispatch(p, block, lx, &st, argc, opens, ctx);
        if (s != RAST_OK) {
            break;
        }
    }
    scene_stmt_free(&st);
    p->depth -= (open != NULL);
    return s;
}

rast_status scene_parse_xform(scene_parser *p, const scene_call *c, rast_xform *out)
{
    rast_xform xf;
    memset(&xf, 0, sizeof xf);
    xf.m = rast_mat4_identity();
    xf.q = rast_quat_make(1, 0, 0, 0);
    xf.loc = scene_loc_of(p, &c->st->tok[0]);
    scene_call own = *c;
    own.ctx = &xf;
    rast_status s = c->row->handler(p, &own);
    if (s == RAST_OK) {
        *out = xf;
    }
    return s;
}
