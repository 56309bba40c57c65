/*
 * calc.h - `rast calc`: the notes' constructions from the command line, no
 * scene and no C (docs/calc.md). calc.c reads the options shared by every
 * form and chooses the form; calc_transform.c writes transform statements
 * as their factors, their product and the points they move. Output follows
 * the notes: row vectors, matrices row by row, --digits decimals.
 */
#ifndef RAST_CLI_CALC_H
#define RAST_CLI_CALC_H

#include "rast/vec.h"

#include <stdbool.h>
#include <stddef.h>

/* The most --point options one command takes. */
#define CALC_MAX_POINTS 64

typedef struct calc_args {
    int digits; /* --digits, 4 unless given */
    bool inverse;
    rast_vec3 points[CALC_MAX_POINTS]; /* --point X Y Z, in the order given */
    size_t point_count;
    char **words; /* what is not an option, in order */
    size_t word_count;
} calc_args;

/* A usage error: "rast calc: MESSAGE" and a pointer to --help on stderr;
 * returns EXIT_USAGE. */
int calc_usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The whole of s as a finite number; false (and a usage error naming
 * `what`) otherwise. */
bool calc_number(const char *s, const char *what, double *out);

/* rast calc TRANSFORM [TRANSFORM ...]: each statement, its factors and
 * matrix, the product, --inverse, and the --point images. */
int calc_transforms(const calc_args *a);

#endif
