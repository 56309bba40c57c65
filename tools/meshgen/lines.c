/*
 * meshgen lines: line segments of about one length scattered over an image,
 * each at a depth of its own, as a scene fragment (meshgen.c says what the
 * numbers mean).
 */
#include "meshgen.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

/* Segments are LEN_LO to LEN_HI times the length asked for. */
#define LEN_LO 0.5
#define LEN_HI 1.5

/* How far from every side a centre keeps both ends of any segment at least
 * one pixel inside the image: the image must have room for it. */
static double lines_margin(double length)
{
    return ceil(0.5 * LEN_HI * length) + 1.0;
}

static void lines_header(const mg_lines_args *a)
{
    printf("# %ld line segments of about %g pixels for a %ld x %ld image, written by\n", a->count,
           a->length, a->width, a->height);
    printf("#     meshgen lines %llu %ld %.15g %ld %ld\n", (unsigned long long)a->seed, a->count,
           a->length, a->width, a->height);
    printf("# (tools/meshgen; MIT licence like the rest of rast). x and y are window\n");
    printf("# pixels, every end on a whole pixel; z is the segment's depth level, 0 to\n");
    printf("# %ld, each level used by one segment, in random order; colours are corners\n",
           a->count - 1);
    printf("# of the RGB cube. The including scene's matrix turns x, y, z into clip space.\n");
}

/* One segment: a random direction and length, then a centre at which both
 * ends, rounded to whole pixels, are at least one pixel inside the image.
 * A segment that rounds to a point is drawn again. */
static void lines_segment(mg_rng *r, const mg_lines_args *a, long out[4])
{
    do {
        double ang = mg_rng_range(r, 0.0, 2.0 * PI);
        double half = 0.5 * a->length * mg_rng_range(r, LEN_LO, LEN_HI);
        double dx = half * cos(ang), dy = half * sin(ang);
        double mx = ceil(fabs(dx)) + 1.0, my = ceil(fabs(dy)) + 1.0;
        double cx = mg_rng_range(r, mx, (double)a->width - mx);
        double cy = mg_rng_range(r, my, (double)a->height - my);
        out[0] = lround(cx - dx);
        out[1] = lround(cy - dy);
        out[2] = lround(cx + dx);
        out[3] = lround(cy + dy);
    } while (out[0] == out[2] && out[1] == out[3]);
}

int mg_lines(const mg_lines_args *a)
{
    const mg_scatter s = {a->seed,    a->count, a->width, a->height, lines_margin(a->length),
                          "segments", a->length};
    mg_rng r;
    long *level = mg_scatter_begin(&r, &s);
    if (level == NULL) {
        return 1;
    }
    lines_header(a);
    printf("object lines {\n");
    for (long i = 0; i < a->count; i++) {
        long e[4];
        lines_segment(&r, a, e);
        printf("vertex %ld %ld %ld %s\n", e[0], e[1], level[i], mg_palette_colour(&r));
        printf("vertex %ld %ld %ld %s\n", e[2], e[3], level[i], mg_palette_colour(&r));
    }
    printf("}\n");
    free(level);
    return mg_finish_output();
}
