/*
 * scene/statements.h - the scene language as tables: each block's
 * statements are rows of {word, arguments, usage, handler}, and everything
 * that knows the words reads them from here: the parser's dispatch, the
 * argument counts and usage quoted by errors, "did you mean" and the list of
 * the words a block takes, where a misplaced word belongs, the statement
 * reference of docs/scene-format.md (§13, checked against these tables by
 * tests/unit/test_scene_words.c), and the words rast-osmesa names the
 * transforms by. Adding a statement is one row, its handler, its doc line,
 * and (for a new transform kind) its mapping to OpenGL. Not part of the
 * public API.
 *
 * The tables: settings and members (parser.c), the camera (camera.c), an
 * object (object.c), the transforms (transforms.c), a light and a material
 * (lighting.c); and the object kinds,
 * the argument of `object` (object_mesh.c).
 */
#ifndef RAST_SCENE_STATEMENTS_H
#define RAST_SCENE_STATEMENTS_H

#include "scene/parser.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct scene_statement scene_statement;

/* A keyword part of a statement: the keyword and the three numbers that
 * must follow it ("through": "a point", "PX PY PZ"). */
typedef struct scene_part {
    const char *word;
    const char *what;
    const char *names;
} scene_part;

/* One statement as its handler sees it. */
typedef struct scene_call {
    scene_lexer *lx;            /* for a statement that opens a block */
    const scene_stmt *st;       /* st->tok[0] is the word, then the arguments */
    size_t argc;                /* arguments, not counting a final '{' */
    bool opens;                 /* the statement ends in '{' */
    const scene_statement *row; /* its row: usage, ... */
    void *ctx;                  /* the block's state (a transform's: the rast_xform to fill) */
} scene_call;

typedef rast_status (*scene_handler)(scene_parser *p, const scene_call *c);

/* Whether a statement opens a block: never, always, or as the user likes. */
typedef enum scene_opens { SCENE_LINE, SCENE_BLOCK, SCENE_LINE_OR_BLOCK } scene_opens;

struct scene_statement {
    const char *word;
    /* Arguments: how many may follow the word (checked, with the usage, before
     * the handler runs; the handler checks the forms in between), and
     * whether it opens a block. */
    size_t min_args, max_args;
    scene_opens opens;
    /* Every form, " | " between them, as errors quote it and as the
     * statement reference lists it. */
    const char *usage;
    scene_handler handler;
    bool once; /* given at most once per block */
    /* Object statements only: the kinds of object that take it (NULL: all),
     * NULL-terminated. */
    const char *const *kinds;
    /* Transforms only: the model's kinds the statement writes. */
    rast_xform_kind makes[4];
    size_t make_count;
    /* Its keyword parts, ended by a part whose word is NULL (NULL: none):
     * a keyword given with fewer than three numbers after it (before the
     * end or the next keyword) is an error at the keyword, checked before
     * the argument count, saying what the part takes. */
    const scene_part *parts;
};

/* The rows of one table. title heads its part of the statement reference;
 * belongs says where its words go, for a word found in the wrong place. */
typedef struct scene_table {
    const char *title;
    const char *belongs;
    const scene_statement *rows;
    size_t count;
} scene_table;

#define SCENE_TABLE(title, belongs, rows)                                                          \
    {                                                                                              \
        title, belongs, rows, sizeof rows / sizeof rows[0]                                         \
    }

extern const scene_table scene_settings_table;  /* size background viewport camera label */
extern const scene_table scene_members_table;   /* object group include */
extern const scene_table scene_camera_table;    /* eye at up near far fov aspect view placement */
extern const scene_table scene_object_table;    /* color colors shading ... vertex */
extern const scene_table scene_transform_table; /* translate scale rotate ... matrix */
extern const scene_table scene_light_table;     /* directional point ambient ... attenuation */
extern const scene_table scene_material_table;  /* ambient diffuse specular emission shininess */

/* Every table, in the order a misplaced word is looked up (so `size` is
 * the image size before the grid's), NULL-terminated. */
extern const scene_table *const scene_tables[];

/* The row of the word t in table, or NULL. */
const scene_statement *scene_table_find(const scene_table *table, const scene_token *t);

/*
 * A block: the tables of the statements it takes, and what a transform
 * does in it (NULL: transforms do not belong here). before, when not NULL,
 * checks what the block itself rules (a word given twice, a statement for
 * another kind of object) before a statement's arguments are. misplaced,
 * when not NULL, may give a better message than the usual one for a word
 * that belongs elsewhere (it returns RAST_OK to leave it to the usual one).
 */
typedef struct scene_block {
    const char *what; /* "camera": names the block in "this 'camera' block is never closed" */
    const char *here; /* "in the camera block": where a misplaced word was found */
    const char *name; /* "the camera block": which words it takes, in messages */
    const scene_table *tables[2];
    scene_handler transform;
    scene_handler before;
    scene_handler misplaced;
} scene_block;

/* The index of a statement's row in its table, for blocks that keep
 * something per row (where each was given). */
size_t scene_row_index(const scene_table *table, const scene_statement *row);

/* The rule of a row marked `once`: given a second time, the statement is
 * an error naming the line of the first. seen_by_row holds, for each row
 * of `table`, the word where it was given (line 0: not yet); `where` ends
 * "is given twice" (" in this object", or ""). Rows not marked once, and
 * rows of the block's other tables, pass. */
rast_status scene_given_once(scene_parser *p, const scene_call *call, const scene_table *table,
                             scene_token *seen_by_row, const char *where);

/* Run one statement of a block: find its row (a misplaced or unknown word
 * is a located error with a suggestion), check that it opens a block or
 * not, check its argument count against the row, and call the handler. */
rast_status scene_dispatch(scene_parser *p, const scene_block *block, scene_lexer *lx,
                           const scene_stmt *st, size_t argc, bool opens, void *ctx);

/* Read statements until the '}' that closes the block opened by `open`
 * (NULL: until the end of the file), dispatching each. */
rast_status scene_parse_block(scene_parser *p, scene_lexer *lx, const scene_token *open,
                              const scene_block *block, void *ctx);

/* Handlers the tables of other modules name: the camera block (camera.c),
 * an object and its block (object.c), an include (include.c). */
rast_status scene_parse_camera(scene_parser *p, const scene_call *c);
rast_status scene_parse_object(scene_parser *p, const scene_call *c);
rast_status scene_parse_include(scene_parser *p, const scene_call *c);
rast_status scene_parse_label(scene_parser *p, const scene_call *c); /* label.c */

/* The transform statement of c (its row in scene_transform_table) read
 * into *out: what a block's transform handler calls first. */
rast_status scene_parse_xform(scene_parser *p, const scene_call *c, rast_xform *out);

#endif
