/*
 * scene/context.h - what every part of the scene reader shares: checked
 * allocation (with a failure switch the tests use to prove that every
 * allocation is checked), the chain of files being read, and located errors
 * and warnings that name that chain. Not part of the public API.
 */
#ifndef RAST_SCENE_CONTEXT_H
#define RAST_SCENE_CONTEXT_H

#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>
#include <stddef.h>

/* ---- allocation ---- */

/* Every allocation of the scene reader goes through one of these. With
 * fail_at = n > 0 the n-th allocation returns NULL, as if memory had run
 * out; fail_at = 0 never fails on purpose. count says how many were made. */
typedef struct scene_mem {
    size_t fail_at;
    size_t count;
} scene_mem;

void *scene_malloc(scene_mem *mem, size_t size);
/* Like realloc: on failure NULL is returned and ptr is left as it was. */
void *scene_realloc(scene_mem *mem, void *ptr, size_t size);
/* Room for count elements of size bytes; NULL on overflow or failure. */
void *scene_alloc_array(scene_mem *mem, size_t count, size_t size);
/* Make *array hold at least need elements, growing its capacity *cap
 * geometrically. On failure *array and *cap are unchanged. */
bool scene_reserve(scene_mem *mem, void **array, size_t *cap, size_t need, size_t size);
char *scene_strdup(scene_mem *mem, const char *s);
char *scene_strndup(scene_mem *mem, const char *s, size_t n);

/* ---- files and errors ---- */

/* Which file a name leads to (device and inode), so that two names of one
 * file are known to be the same: has_id is false when that is unknown. */
typedef struct scene_file_id {
    bool has_id;
    unsigned long long dev, ino;
} scene_file_id;

/* One file of the include chain. name is the file as messages show it
 * (owned by the scene's file list); parent and from_* say which statement of
 * which file brought it in (parent NULL for the scene file itself). */
typedef struct scene_file {
    const char *name;
    scene_file_id id; /* for cycle detection */
    const struct scene_file *parent;
    int from_line, from_col;
} scene_file;

/* Fill err with `FILE:LINE:COL: error: message`, then one line
 * `  included from FILE:LINE:COL` for each file up the chain. Returns st. */
rast_status scene_fail(rast_error *err, const scene_file *file, int line, int col, rast_status st,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* The same message for an allocation that failed. */
rast_status scene_fail_nomem(rast_error *err, const scene_file *file, int line, int col);

/* ---- warnings ---- */

/* Where warnings go: a list of messages (the scene's rast_scene.warnings,
 * with its count) and the list's capacity. */
typedef struct scene_warnings {
    char ***list;
    size_t *count, *cap;
} scene_warnings;

/* Add `FILE:LINE:COL: warning: message`, with the include chain as
 * scene_fail writes it, to w (none when w is NULL), unless the same
 * warning at the same place is there already (a file read twice warns
 * once, with the chain that reached it first) or RAST_SCENE_MAX_WARNINGS
 * are. False only when out of memory. */
bool scene_warn(scene_warnings *w, scene_mem *mem, const scene_file *file, int line, int col,
                const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

#endif
