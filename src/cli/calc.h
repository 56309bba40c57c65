/*
 * calc.h - `rast calc`: the notes' constructions from the command line, no
 * scene and no C (docs/calc.md). calc.c reads the options shared by every
 * form and chooses the form; calc_transform.c writes transform statements
 * as their factors, their product and the points they move; calc_quat.c
 * and calc_rotation.c the quaternions of chapters 5 and 6, read as the notes
 * write them by calc_written.c. Output follows
 * the notes: row vectors, matrices row by row, --digits decimals.
 */
#ifndef RAST_CLI_CALC_H
#define RAST_CLI_CALC_H

#include "rast/scene.h"
#include "rast/vec.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

/* The most --point options one command takes. */
#define CALC_MAX_POINTS 64

typedef struct calc_args {
    int digits; /* --digits, 4 unless given */
    bool inverse;
    rast_vec3 points[CALC_MAX_POINTS]; /* --point X Y [Z], in the order given */
    int point_dims[CALC_MAX_POINTS];   /* 2 or 3: how many numbers it had */
    size_t point_count;
    char **words; /* what is not an option, in order */
    size_t word_count;
} calc_args;

/* A usage error: "rast calc: MESSAGE" and a pointer to --help on stderr;
 * returns EXIT_USAGE. */
int calc_usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* A located error "calc:ARG:COL: error: MESSAGE" on stderr, for an error
 * in the ARG-th word (from 1) at column COL (from 1). */
void calc_error_at(size_t arg, int col, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void calc_error_at_v(size_t arg, int col, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));

/* The whole of s as a finite number; false (and a usage error naming
 * `what`) otherwise. */
bool calc_number(const char *s, const char *what, double *out);

/* A complex number (units "i": part[0] + part[1] i) or a quaternion (units
 * "ijk": part[0] + part[1] i + part[2] j + part[3] k) as the notes write it:
 * "2 - i + 2j - 3k", "(2 - 3i + j)/7", "3(4i + 2j)", "1/2 + i/3". False
 * after a located error calc:ARG:COL on stderr. */
bool calc_written(const char *text, const char *units, size_t arg, double *part);

/* rast calc quat A [OP B | power N | sqrt] (calc_quat.c, chapter 5). */
int calc_quat(const calc_args *a);
/* rast calc rotation 'DEG about AX AY AZ [through PX PY PZ]' ... with
 * --point (calc_rotation.c, chapter 6). */
int calc_rotation(const calc_args *a);

/* rast calc mirror-plane X1 Y1 Z1 X2 Y2 Z2 (calc_plane.c, chapter 2
 * tutorial 9) and rast calc quadratic A B C (calc_quadratic.c, §4.1). */
int calc_mirror_plane(const calc_args *a);
/* rast calc complex 'EXPRESSION' (calc_complex.c, chapter 4). */
int calc_complex(const calc_args *a);
int calc_quadratic(const calc_args *a);

/* The transform statement `word`, the k-th (from 1) of the command line,
 * read as line k of a file named "calc" so that its errors say calc:K:COL. */
rast_status calc_parse_transform(const char *word, size_t k, rast_xform *out, rast_error *err);

/* "(x, y, z, 1) . NAME = (x', y', z', w')" on stdout, then the divide by w'
 * when w' != 1. */
void calc_map_point(rast_vec3 p, const char *name, const rast_mat4 *m, int digits);

/* rast calc projection 'KIND ...' ... (calc_projection.c, chapter 3). */
int calc_projection(const calc_args *a);

/* Every --point has `dims` numbers (3 for the 3D forms, 2 for the plane's);
 * otherwise a usage error naming the form. */
bool calc_points_are(const calc_args *a, int dims, const char *form);

/* rast calc window | workstation | circle | rotated | complete | clip
 * (calc_window.c, calc_clip.c: chapter 1). */
int calc_window(const calc_args *a);
int calc_clip(const calc_args *a);

/* rast calc TRANSFORM [TRANSFORM ...]: each statement, its factors and
 * matrix, the product, --inverse, and the --point images. */
int calc_transforms(const calc_args *a);

#endif
