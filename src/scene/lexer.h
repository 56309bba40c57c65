/*
 * scene/lexer.h - from text to statements.
 *
 * Two layers. scene_lines splits a file into lines (LF or CRLF), refusing
 * what is not text (NUL bytes, control characters, a bare CR, UTF-16) and
 * lines longer than RAST_SCENE_MAX_LINE; a UTF-8 byte-order mark at the
 * start of the file is skipped (columns count from after it). The OBJ
 * reader uses it too. The scene lexer then cuts each line into tokens and
 * joins them into statements: one statement per line, except that a line
 * whose first word is a number continues the statement above it (so a
 * matrix can take four lines).
 *
 * Tokens: bare words and numbers (split at blanks, '#', '"', '{', '}'),
 * "quoted strings" (no escapes, on one line), '{', '}', and #rrggbb or
 * #rrggbbaa colours. A '#' starts a comment to the end of the line, unless
 * it follows another token on its line and is exactly six or eight hex
 * digits long: then it is a colour. Where a colour goes (the first argument
 * of color, background and colors, or after a vertex's X Y Z), '#' and hex
 * digits of another count is an error. Lines and columns count from 1; a column
 * counts bytes, a tab is one column. Not part of the public API.
 */
#ifndef RAST_SCENE_LEXER_H
#define RAST_SCENE_LEXER_H

#include "scene/context.h"

#include <stdbool.h>
#include <stddef.h>

/* ---- lines ---- */

typedef struct scene_lines {
    const char *text;
    size_t len, pos;
    int line; /* number of the next line */
    const scene_file *file;
    rast_error *err;
} scene_lines;

void scene_lines_init(scene_lines *lr, const char *text, size_t len, const scene_file *file,
                      rast_error *err);
/* The next line without its line end; *got is false at the end of the text.
 * A located error (RAST_EPARSE or RAST_ELIMIT) when the line is not text or
 * too long. */
rast_status scene_lines_next(scene_lines *lr, const char **line, size_t *len, int *line_no,
                             bool *got);

/* ---- tokens and statements ---- */

typedef enum scene_tok_kind {
    SCENE_TOK_WORD,   /* a bare word or number */
    SCENE_TOK_STRING, /* "..." (text is what is between the quotes) */
    SCENE_TOK_COLOR,  /* #rrggbb or #rrggbbaa (text includes the '#') */
    SCENE_TOK_OPEN,   /* { */
    SCENE_TOK_CLOSE   /* } */
} scene_tok_kind;

typedef struct scene_token {
    scene_tok_kind kind;
    const char *text; /* points into the file's text; not NUL-terminated */
    size_t len;
    int line, col;
} scene_token;

typedef struct scene_stmt {
    scene_token *tok;
    size_t count, cap;
} scene_stmt;

typedef struct scene_lexer {
    scene_lines lines;
    scene_mem *mem;
    scene_stmt ahead; /* a line read ahead to see whether it continues */
    bool has_ahead;
} scene_lexer;

void scene_lexer_init(scene_lexer *lx, const char *text, size_t len, const scene_file *file,
                      scene_mem *mem, rast_error *err);
void scene_lexer_free(scene_lexer *lx);
/* The next statement into st (which the caller owns and frees with
 * scene_stmt_free); st->count is 0 at the end of the text. */
rast_status scene_lexer_next(scene_lexer *lx, scene_stmt *st);
void scene_stmt_free(scene_stmt *st);

/* True when t is a bare word that looks like the start of a number. */
bool scene_tok_numeric(const scene_token *t);
/* True when t is the bare word `word`. */
bool scene_tok_is(const scene_token *t, const char *word);

#endif
