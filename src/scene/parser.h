/*
 * scene/parser.h - the state of one scene being read, shared by the parts of
 * the parser: statements.c (blocks, and the tables of their statements,
 * scene/statements.h), parser.c (settings, groups, loading), object.c
 * (object blocks, with object_mesh.c for their geometry and colours),
 * camera.c (the camera block), include.c (includes), transforms.c
 * (transform statements) and args.c (arguments: numbers, angles, colours,
 * paths). Not part of the public API.
 */
#ifndef RAST_SCENE_PARSER_H
#define RAST_SCENE_PARSER_H

#include "scene/context.h"
#include "scene/lexer.h"
#include "scene/shown.h"

#include "rast/scene.h"

#include <stdbool.h>
#include <stddef.h>

/* Room for this many top-level settings (size, background, ...). */
#define SCENE_SETTINGS_MAX 12

typedef struct scene_parser {
    rast_scene *scene;
    rast_error *err;
    scene_mem *mem;
    const scene_file *file; /* the file being read now */
    size_t object_cap, file_cap, view_cap, input_cap, warning_cap, label_cap;
    size_t vertices, indices, xforms; /* totals so far, for the limits */
    int includes;                     /* include statements run */
    int include_depth;
    int depth; /* blocks open, across includes */
    /* Where each scene setting was given (line 0: not yet), by its row in
     * scene_settings_table. */
    scene_token setting_at[SCENE_SETTINGS_MAX]; /* where each setting was given */
    /* For each object of the scene, its OBJ file's normals (scene/normals.h)
     * or NULL, until the scene is read. */
    rast_vec3 **corner_normals;
    size_t corner_normals_cap;
    /* For each object, how many objects from it on have their normals
     * computed together as one mesh: 1, or for an OBJ file's first face
     * part the number of its face parts, and 0 for the others. */
    size_t *normals_span;
    size_t normals_span_cap;
} scene_parser;

/* ---- errors ---- */
rast_status scene_fail_tok(scene_parser *p, const scene_token *t, rast_status st, const char *fmt,
                           ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
rast_status scene_nomem(scene_parser *p, const scene_token *t);
rast_source_loc scene_loc_of(const scene_parser *p, const scene_token *t);
/* printf arguments for "%.*s" quoting a token as scene/shown.h says (its
 * first bytes, nothing invisible as it is), in a buffer that lasts until
 * the end of the enclosing block. */
#define SCENE_TOK_ARGS(t)                                                                          \
    (int)SCENE_SHOWN_SIZE, scene_shown((t)->text, (t)->len, (char[SCENE_SHOWN_SIZE]){0})

/* ---- arguments ---- */
/* The statement has between min and max arguments (after its first word and
 * not counting a final '{'); otherwise a located error quoting usage. */
rast_status scene_arg_count(scene_parser *p, const scene_stmt *st, size_t argc, size_t min,
                            size_t max, const char *usage);
rast_status scene_arg_number(scene_parser *p, const scene_token *t, double *out);
/* Degrees, or radians with the suffix "rad" ("1.5708rad"); "deg" is allowed. */
rast_status scene_arg_angle(scene_parser *p, const scene_token *t, double *degrees);
rast_status scene_arg_vec3(scene_parser *p, const scene_token *t, rast_vec3 *out);
/* A whole number in [lo, hi]; what names it in messages. */
rast_status scene_arg_int(scene_parser *p, const scene_token *t, long lo, long hi, const char *what,
                          long *out);
/* A number > 0. */
rast_status scene_arg_positive(scene_parser *p, const scene_token *t, const char *what,
                               double *out);
/* A colour from n tokens: one #rrggbb[aa], or 3 or 4 numbers in [0, 1]. */
rast_status scene_arg_color(scene_parser *p, const scene_token *t, size_t n, rast_color *out);
/* A path (a "string" or a bare word) as a new string. */
rast_status scene_arg_path(scene_parser *p, const scene_token *t, char **out);
/* The token is exactly one of the words in the NULL-terminated list; *index
 * says which. Otherwise a located error listing them, with the closest as
 * a suggestion ("did you mean 'cube'?"). */
rast_status scene_arg_choice(scene_parser *p, const scene_token *t, const char *const *words,
                             const char *what, int *index);
/* The same over count rows of stride bytes that each start with their word
 * (a `const char *`), such as a table of kinds. */
rast_status scene_arg_choice_of(scene_parser *p, const scene_token *t, const void *rows,
                                size_t count, size_t stride, const char *what, int *index);
/* Whether word is one of the NULL-terminated list. */
bool scene_word_is_one_of(const char *word, const char *const *list);

/* ---- statement shape ---- */
/* Braces where they may be: '{' only at the end, '}' only alone, a word
 * first. On success *argc is the number of arguments and *opens whether the
 * statement ends in '{'. */
rast_status scene_check_shape(scene_parser *p, const scene_stmt *st, size_t *argc, bool *opens);
/* The statement must (wants = true) or must not open a block. */
rast_status scene_check_opens(scene_parser *p, const scene_stmt *st, bool opens, bool wants);

/* ---- transforms (transforms.c) ---- */
/* The transform that undoes xf, for a camera placement; RAST_EDEGENERATE
 * (located at xf) when there is none. */
rast_status scene_xform_inverse(scene_parser *p, const scene_token *at, const rast_xform *xf,
                                rast_xform *out);
/* Append xf to a list, counting it against RAST_SCENE_MAX_XFORMS. */
rast_status scene_xform_push(scene_parser *p, const scene_token *at, rast_xform **list,
                             size_t *count, size_t *cap, const rast_xform *xf);

/* The scene's own copy of a file name, shared when a file is read twice;
 * NULL when out of memory. */
const char *scene_add_file(scene_parser *p, const char *name);
/* Record that the file `name` (the scene's own copy) with identity id was
 * read, once per file; a file without an identity (a pipe) is not kept.
 * False when out of memory. */
bool scene_add_input(scene_parser *p, const char *name, scene_file_id id);

/* parser.c: the members (objects, groups, includes) of an included file. */
rast_status scene_parse_file_members(scene_parser *p, const scene_file *file, const char *text,
                                     size_t len);

#endif
