/*
 * scene/numbers.h - reading numbers the way scene and OBJ files write them:
 * plain decimal, optionally signed, with an optional exponent (12, -0.5,
 * .25, 3e-2). Not "nan", "inf", hex floats or anything strtod would take
 * beyond that; a value too large for a double (1e999) is out of range. Not
 * part of the public API.
 */
#ifndef RAST_SCENE_NUMBERS_H
#define RAST_SCENE_NUMBERS_H

#include <stdbool.h>
#include <stddef.h>

typedef enum scene_num {
    SCENE_NUM_OK,
    SCENE_NUM_BAD,  /* not a number */
    SCENE_NUM_RANGE /* a number, but not a finite double */
} scene_num;

/* Read the decimal number at the start of s[0..n); *used says how many
 * characters it took (the caller decides what may follow). */
scene_num scene_parse_double(const char *s, size_t n, double *out, size_t *used);

/* A whole number, optionally signed, all of s[0..n): *out within
 * [-limit, limit] or SCENE_NUM_RANGE. */
scene_num scene_parse_long(const char *s, size_t n, long limit, long *out);

/* #rrggbb or #rrggbbaa (with the '#') to components in [0, 1]. */
bool scene_parse_hex_color(const char *s, size_t n, double rgba[4]);

#endif
