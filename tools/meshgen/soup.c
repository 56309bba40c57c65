/*
 * meshgen soup: triangles of one size scattered over an image, each at a
 * depth of its own (meshgen.c says what the numbers mean).
 */
#include "meshgen.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

/* The shape: corners at angles 2 pi / 3 apart, each jittered by up to
 * JITTER radians, at RAD_LO to RAD_HI from the centre, then scaled. */
#define JITTER 0.4
#define RAD_LO 0.75
#define RAD_HI 1.25
/* Tries per triangle to land within 10 % of the area after rounding. */
#define SOUP_TRIES 1000

/* The farthest a corner can lie from the centre, in pixels, for any shape
 * (the image must have room for it). Unscaled, each of the three fans
 * (centre, corner, next corner) has at least the area
 * RAD_LO^2 sin(2 pi / 3 + 2 JITTER) / 2, so the scale is at most
 * sqrt(area / (three of those)). */
static double soup_reach(double area)
{
    double smallest = 1.5 * RAD_LO * RAD_LO * sin(2.0 * PI / 3.0 + 2.0 * JITTER);
    return RAD_HI * sqrt(area / smallest);
}

typedef struct {
    long x, y;
} pixel;

/* Twice the signed area of a, b, c. */
static long twice_area(pixel a, pixel b, pixel c)
{
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

/* A triangle of about `area` pixels with its corners on whole pixels, inside
 * the image by at least one pixel: a jittered equilateral triangle, scaled,
 * turned, moved to a centre at which it fits, and rounded. False when
 * rounding took it more than 10 % off the area. */
static int soup_triangle(mg_rng *r, const mg_soup_args *a, pixel out[3])
{
    double px[3], py[3], turn = mg_rng_range(r, 0.0, 2.0 * PI);
    for (int i = 0; i < 3; i++) {
        double ang = turn + 2.0 * PI * i / 3.0 + mg_rng_range(r, -JITTER, JITTER);
        double rad = mg_rng_range(r, RAD_LO, RAD_HI);
        px[i] = rad * cos(ang);
        py[i] = rad * sin(ang);
    }
    double unit = 0.5 * fabs((px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]));
    double scale = sqrt(a->area / unit), reach = 0.0;
    for (int i = 0; i < 3; i++) {
        reach = fmax(reach, scale * hypot(px[i], py[i]));
    }
    double margin = ceil(reach) + 1.0;
    double cx = mg_rng_range(r, margin, (double)a->width - margin);
    double cy = mg_rng_range(r, margin, (double)a->height - margin);
    for (int i = 0; i < 3; i++) {
        out[i].x = lround(cx + scale * px[i]);
        out[i].y = lround(cy + scale * py[i]);
    }
    double got = 0.5 * fabs((double)twice_area(out[0], out[1], out[2]));
    return fabs(got - a->area) <= 0.1 * a->area;
}

static void soup_header(const mg_soup_args *a)
{
    printf("# %ld triangles of about %g pixels for a %ld x %ld image, written by\n", a->count,
           a->area, a->width, a->height);
    printf("#     meshgen soup %llu %ld %.15g %ld %ld\n", (unsigned long long)a->seed, a->count,
           a->area, a->width, a->height);
    printf("# (tools/meshgen; MIT licence like the rest of rast). x and y are window\n");
    printf("# pixels, every corner on a whole pixel; z is the triangle's depth level,\n");
    printf("# 0 to %ld, each level used by one triangle, in random order; colours are\n",
           a->count - 1);
    printf("# corners of the RGB cube. The scene's matrix turns x, y, z into clip space.\n");
}

int mg_soup(const mg_soup_args *a)
{
    /* Every corner at least one whole pixel inside the image. */
    const mg_scatter s = {
        a->seed,     a->count, a->width, a->height, ceil(soup_reach(a->area)) + 1.0,
        "triangles", a->area};
    mg_rng r;
    long *level = mg_scatter_begin(&r, &s);
    if (level == NULL) {
        return 1;
    }
    soup_header(a);
    for (long t = 0; t < a->count; t++) {
        pixel p[3];
        int tries = 0;
        while (!soup_triangle(&r, a, p)) {
            if (++tries == SOUP_TRIES) {
                free(level);
                return mg_fail("no triangle came within 10 %% of %g pixels in %d tries", a->area,
                               SOUP_TRIES);
            }
        }
        int flip = mg_rng_below(&r, 2) == 1; /* either winding */
        for (int i = 0; i < 3; i++) {
            pixel v = p[flip && i > 0 ? 3 - i : i];
            printf("v %ld %ld %ld %s\n", v.x, v.y, level[t], mg_palette_colour(&r));
        }
        printf("f -3 -2 -1\n");
    }
    free(level);
    return mg_finish_output();
}
