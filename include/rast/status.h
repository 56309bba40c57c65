/*
 * rast/status.h - how rast reports failure.
 *
 * Every function that can fail returns a rast_status. RAST_OK is zero, so
 * `if (rast_x(...) != RAST_OK)` and `if (rast_x(...))` both read naturally.
 * Functions that can fail for reasons a user must see (a parse error, a file
 * that cannot be opened) also fill a rast_error with a located message in the
 * compiler's form `FILE:LINE:COL: error: message`. The mathematics never
 * prints and never aborts: degenerate input (a zero axis, a singular matrix,
 * a point at the centre of projection) returns RAST_EDEGENERATE instead of
 * producing NaN.
 *
 *     rast_mat4 m;
 *     if (rast_mat4_rotate_axis(rast_vec3_make(0, 0, 0), 30, &m) == RAST_EDEGENERATE) {
 *         // no axis: m is untouched
 *     }
 *     rast_error err;
 *     if (rast_scene_load_file("bad.scene", &scene, &err) != RAST_OK) {
 *         rast_error_report(stderr, "rast", err.status, &err);  // bad.scene:2:5: error: ...
 *     }
 */
#ifndef RAST_STATUS_H
#define RAST_STATUS_H

#include <stddef.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

typedef enum rast_status {
    RAST_OK = 0,
    RAST_EDEGENERATE, /* the input has no answer: zero vector, singular matrix, w = 0 */
    RAST_EINVAL,      /* an argument is out of range (NaN, negative size, ...) */
    RAST_EPARSE,      /* malformed scene or model text */
    RAST_EIO,         /* a file could not be read or written */
    RAST_ENOMEM,      /* an allocation failed */
    RAST_ELIMIT       /* a documented limit was exceeded */
} rast_status;

/* A located, human-readable error message. */
#define RAST_ERROR_MAX 1024
typedef struct rast_error {
    rast_status status;
    char message[RAST_ERROR_MAX];
} rast_error;

/* Where something was written, for error messages: a scene statement
 * (rast/scene.h keeps these; file then points into the scene's file list).
 * file NULL: made in code, written nowhere. */
typedef struct rast_source_loc {
    const char *file;
    int line, col;
} rast_source_loc;

/* A short name for a status ("degenerate input", "out of memory", ...). */
const char *rast_status_name(rast_status status);

/* Fill err (if not NULL) with printf-style text; returns status for chaining. */
rast_status rast_error_set(rast_error *err, rast_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Fill err with `FILE:LINE:COL: error: message`. line and col count from 1. */
rast_status rast_error_at(rast_error *err, rast_status status, const char *file, int line, int col,
                          const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* The same, at loc: located (a line or column below 1 is shown as 1, the
 * start of the file) when loc names a file; otherwise `error: message`,
 * which rast_error_report prints after the program's name. The one
 * formatter for errors found at a statement after the scene was read. */
rast_status rast_error_at_loc(rast_error *err, rast_status status, rast_source_loc loc,
                              const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Print err on out as a command-line program reports it: a located message
 * (`FILE:LINE:COL: error: ...`) as it is, anything else as
 * `PROGRAM: error: message` (a message that already starts with `error: `
 * gets only the program's name in front). */
void rast_error_report(FILE *out, const char *program, rast_status status, const rast_error *err);

#pragma GCC visibility pop

#endif
