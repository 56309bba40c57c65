/*
 * meshgen.h - what the generators of tools/meshgen share: a seeded random
 * sequence, the colour palette, and the distance of a window coordinate from
 * a snapping tie. Every generator writes to standard output and returns 0,
 * or 1 after printing one "meshgen: error: ..." line.
 */
#ifndef MESHGEN_H
#define MESHGEN_H

#include <stdarg.h>
#include <stdint.h>

/* splitmix64: the sequence depends on the seed alone, on every platform. */
typedef struct mg_rng {
    uint64_t state;
} mg_rng;

void mg_rng_seed(mg_rng *r, uint64_t seed);
uint64_t mg_rng_next(mg_rng *r);
/* Uniform in [0, 1), from the top 53 bits. */
double mg_rng_unit(mg_rng *r);
/* Uniform in [lo, hi). */
double mg_rng_range(mg_rng *r, double lo, double hi);
/* Uniform in 0 .. n - 1 (n > 0). */
long mg_rng_below(mg_rng *r, long n);
/* 0 .. n - 1 in a random order (Fisher-Yates), or NULL when memory runs
 * out. The caller frees it. */
long *mg_permutation(mg_rng *r, long n);

/* How the generators that scatter primitives over an image (soup, lines)
 * begin. The image must have room for a margin of `margin` pixels on every
 * side; when not, "WHAT of SIZE pixels do not fit in W x H" is printed
 * (mg_fail). Otherwise r is seeded with seed and the depth levels
 * 0 .. count - 1 come back in a random order (mg_permutation), one per
 * primitive; NULL after an out-of-memory error. The caller frees them. */
typedef struct mg_scatter {
    uint64_t seed;
    long count;
    long width, height;
    double margin;
    const char *what; /* "segments", for the message */
    double size;      /* the primitives' size, for the message */
} mg_scatter;
long *mg_scatter_begin(mg_rng *r, const mg_scatter *s);

/* One of the seven corners of the RGB cube other than black, as OBJ or
 * scene text ("1 0 1"): blends between them show the smooth shading. */
const char *mg_palette_colour(mg_rng *r);

/* How far a window coordinate (pixels) lies from the nearest tie of the
 * 1/256-pixel snapping grid, the odd multiples of 1/512: at most 1/512, on
 * a grid point.
 * Near a tie, a renderer computing in float and one computing in double may
 * round the vertex to different grid points. */
double mg_tie_distance(double window);

/* Prints "meshgen: error: MESSAGE" on stderr; returns 1, the exit code. */
int mg_fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* The same with the exit code `status` to return, from a va_list. */
int mg_vfail(int status, const char *fmt, va_list ap) __attribute__((format(printf, 2, 0)));
/* Flushes standard output: 0, or mg_fail's 1 when it could not be written. */
int mg_finish_output(void);

typedef struct mg_torus_knot_args {
    int p, q, segments, sides;
    double radius, tube;
} mg_torus_knot_args;

typedef struct mg_soup_args {
    uint64_t seed;
    long count;
    double area;
    long width, height;
} mg_soup_args;

typedef struct mg_lines_args {
    uint64_t seed;
    long count;
    double length;
    long width, height;
} mg_lines_args;

typedef struct mg_clipped_args {
    uint64_t seed;
    long count;
    long width, height;
} mg_clipped_args;

int mg_torus_knot(const mg_torus_knot_args *a);
int mg_soup(const mg_soup_args *a);
int mg_lines(const mg_lines_args *a);
int mg_clipped(const mg_clipped_args *a);

#endif
