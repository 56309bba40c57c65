/* Tokens and statements of the scene language (scene/lexer.h). */
#include "scene/lexer.h"

#include <stdlib.h>
#include <string.h>

void scene_lexer_init(scene_lexer *lx, const char *text, size_t len, const scene_file *file,
                      scene_mem *mem, rast_error *err)
{
    scene_lines_init(&lx->lines, text, len, file, err);
    lx->mem = mem;
    lx->ahead = (scene_stmt){0};
    lx->has_ahead = false;
}

void scene_stmt_free(scene_stmt *st)
{
    free(st->tok);
    *st = (scene_stmt){0};
}

void scene_lexer_free(scene_lexer *lx)
{
    scene_stmt_free(&lx->ahead);
    lx->has_ahead = false;
}

bool scene_tok_numeric(const scene_token *t)
{
    if (t->kind != SCENE_TOK_WORD || t->len == 0) {
        return false;
    }
    char c = t->text[0];
    return (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-';
}

bool scene_tok_is(const scene_token *t, const char *word)
{
    size_t n = strlen(word);
    return t->kind == SCENE_TOK_WORD && t->len == n && memcmp(t->text, word, n) == 0;
}

static bool scene_is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

static bool scene_is_hex(char c)
{
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

/* Ends a bare word. */
static bool scene_is_delimiter(char c)
{
    return scene_is_blank(c) || c == '#' || c == '"' || c == '{' || c == '}';
}

static rast_status scene_push_token(scene_lexer *lx, scene_stmt *out, scene_token t)
{
    if (out->count >= RAST_SCENE_MAX_STATEMENT_WORDS) {
        return scene_fail(lx->lines.err, lx->lines.file, t.line, t.col, RAST_ELIMIT,
                          "statement has more than %d words and numbers",
                          RAST_SCENE_MAX_STATEMENT_WORDS);
    }
    if (!scene_reserve(lx->mem, (void **)&out->tok, &out->cap, out->count + 1, sizeof t)) {
        return scene_fail_nomem(lx->lines.err, lx->lines.file, t.line, t.col);
    }
    out->tok[out->count++] = t;
    return RAST_OK;
}

/* Length of a #rrggbb or #rrggbbaa colour at s[0] == '#', or 0 when it is
 * the start of a comment. */
static size_t scene_color_length(const char *s, size_t n)
{
    size_t digits = 0;
    while (1 + digits < n && scene_is_hex(s[1 + digits])) {
        digits++;
    }
    bool ends = (1 + digits == n) || scene_is_blank(s[1 + digits]);
    return ((digits == 6 || digits == 8) && ends) ? 1 + digits : 0;
}

/* Length of '#' and the hex digits after it at s[0] == '#' when they end
 * the word there, else 0: what was meant as a colour if it stands where
 * one goes. */
static size_t scene_hex_word_length(const char *s, size_t n)
{
    size_t digits = 0;
    while (1 + digits < n && scene_is_hex(s[1 + digits])) {
        digits++;
    }
    bool ends = (1 + digits == n) || scene_is_blank(s[1 + digits]);
    return (digits > 0 && ends) ? 1 + digits : 0;
}

/* Whether the next token of a line whose tokens so far are tok[0..n) takes
 * the place of a colour: the first argument of the statements that take
 * one (color, background), any argument of colors, or what follows X Y Z
 * of a vertex. */
static bool scene_colour_place(const scene_token *tok, size_t n)
{
    return (n == 1 && (scene_tok_is(&tok[0], "color") || scene_tok_is(&tok[0], "background"))) ||
           (n >= 1 && scene_tok_is(&tok[0], "colors")) ||
           (n == 4 && scene_tok_is(&tok[0], "vertex"));
}

/* Append the tokens of one line to out. */
static rast_status scene_lex_line(scene_lexer *lx, const char *s, size_t n, int line_no,
                                  scene_stmt *out)
{
    size_t first = out->count;
    size_t i = 0;
    while (i < n) {
        char c = s[i];
        if (scene_is_blank(c)) {
            i++;
            continue;
        }
        scene_token t = {SCENE_TOK_WORD, s + i, 1, line_no, (int)i + 1};
        if (c == '#') {
            size_t len = (out->count > first) ? scene_color_length(s + i, n - i) : 0;
            size_t hex = scene_hex_word_length(s + i, n - i);
            /* Only after a word: at the start of a line '#' is a comment
             * (and the token list may not exist yet). */
            bool after_word = out->count > first;
            if (len == 0 && hex > 0 && after_word &&
                scene_colour_place(&out->tok[first], out->count - first)) {
                return scene_fail(lx->lines.err, lx->lines.file, line_no, (int)i + 1, RAST_EPARSE,
                                  "'%.*s' is not a colour (#rrggbb or #rrggbbaa)", (int)hex, s + i);
            }
            if (len == 0) {
                break; /* a comment, to the end of the line */
            }
            t.kind = SCENE_TOK_COLOR;
            t.len = len;
        } else if (c == '"') {
            const char *close = memchr(s + i + 1, '"', n - i - 1);
            if (close == NULL) {
                return scene_fail(lx->lines.err, lx->lines.file, line_no, (int)i + 1, RAST_EPARSE,
                                  "unterminated string (no closing '\"' on this line)");
            }
            t.kind = SCENE_TOK_STRING;
            t.text = s + i + 1;
            t.len = (size_t)(close - (s + i + 1));
            i = (size_t)(close - s) + 1;
            rast_status st = scene_push_token(lx, out, t);
            if (st != RAST_OK) {
                return st;
            }
            continue;
        } else if (c == '{' || c == '}') {
            t.kind = (c == '{') ? SCENE_TOK_OPEN : SCENE_TOK_CLOSE;
        } else {
            size_t j = i;
            while (j < n && !scene_is_delimiter(s[j])) {
                j++;
            }
            t.len = j - i;
        }
        i += t.len;
        rast_status st = scene_push_token(lx, out, t);
        if (st != RAST_OK) {
            return st;
        }
    }
    return RAST_OK;
}

/* Read lines until one has a token, appending its tokens to out; *got is
 * false when the text ends first. */
static rast_status scene_lex_next_line(scene_lexer *lx, scene_stmt *out, bool *got)
{
    size_t before = out->count;
    for (;;) {
        const char *line;
        size_t len;
        int line_no;
        rast_status st = scene_lines_next(&lx->lines, &line, &len, &line_no, got);
        if (st != RAST_OK || !*got) {
            return st;
        }
        st = scene_lex_line(lx, line, len, line_no, out);
        if (st != RAST_OK || out->count > before) {
            return st;
        }
    }
}

/* A statement that opens a block or closes one never continues. */
static bool scene_may_continue(const scene_stmt *st)
{
    return st->tok[0].kind != SCENE_TOK_CLOSE && st->tok[st->count - 1].kind != SCENE_TOK_OPEN;
}

rast_status scene_lexer_next(scene_lexer *lx, scene_stmt *st)
{
    st->count = 0;
    rast_status status;
    bool got = true;
    if (lx->has_ahead) {
        scene_stmt tmp = *st;
        *st = lx->ahead;
        lx->ahead = tmp;
        lx->has_ahead = false;
    } else {
        status = scene_lex_next_line(lx, st, &got);
        if (status != RAST_OK || !got) {
            return status;
        }
    }
    /* Lines that start with a number belong to this statement. */
    while (scene_may_continue(st)) {
        lx->ahead.count = 0;
        status = scene_lex_next_line(lx, &lx->ahead, &got);
        if (status != RAST_OK || !got) {
            return status;
        }
        if (!scene_tok_numeric(&lx->ahead.tok[0])) {
            lx->has_ahead = true;
            return RAST_OK;
        }
        for (size_t i = 0; i < lx->ahead.count; i++) {
            status = scene_push_token(lx, st, lx->ahead.tok[i]);
            if (status != RAST_OK) {
                return status;
            }
        }
    }
    return RAST_OK;
}
