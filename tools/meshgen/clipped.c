/*
 * meshgen clipped: triangles that cross the near plane, and many of them a
 * side plane too, for the camera of scenes/bench/clipped.scene (meshgen.c
 * says what the numbers mean).
 *
 * Every triangle lies in a plane y = TILT z + c of its own: the planes are
 * parallel, so no two triangles meet, and along any ray from the eye two of
 * them are well apart in depth (at least (c_i - c_j) / (TILT + 1) in eye z:
 * a ray has |y| <= -z). The depth test then never compares two nearly equal
 * depths, which a renderer in float and one in double might order
 * differently. Each corner of each clipped polygon is also kept away from
 * the snapping ties (mg_tie_distance): where the generator finds one too
 * close, it draws the triangle again. A plane meets the near plane z = -1
 * along the line y = c - 2, one row of the image for all its triangles'
 * cut corners, so c is chosen to put that row on the snapping grid (window
 * y = G / 256), G at least PLANE_STEP grid steps from the next plane's.
 */
#include "meshgen.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

/* The camera of clipped.scene: eye = world, the standard frustum. */
#define NEAR 1.0
#define FAR  100.0
/* The planes y = TILT z + c, c from C_LO to C_HI: at z = -1 they cross the
 * near plane's rectangle from its bottom (c = 1) to its top (c = 3). Below
 * c = 1 a plane is under the bottom plane (y >= z needs z >= -c) wherever it
 * is beyond the near plane; near c = 1 and c = 3 its triangles cross the
 * bottom or top plane too. */
#define TILT 2.0
#define C_LO 1.02
#define C_HI 3.04
/* Kept: a visible part of AREA_LO to AREA_HI of the image (104 to 2592
 * pixels of 1920 x 1080), every corner at least MARGIN pixel from a snapping
 * tie, every given corner at least PLANE_GAP (in clip units, times w) from
 * every clip plane. */
#define AREA_LO    (1.0 / 20000.0)
#define AREA_HI    (1.0 / 800.0)
#define MARGIN     (1.0 / 2048.0)
#define PLANE_GAP  1e-3
#define TRIES      100000
#define PLANE_STEP 2.0

typedef struct {
    double x, y, z, w;
} vec4;

/* Planes 0 to 5, as plane_distance numbers them. */
#define PLANE_BITS_LR  0x03u
#define PLANE_BITS_TB  0x0cu
#define PLANE_BIT_NEAR 0x20u

typedef struct {
    double x[3], y[3], z[3];
    const char *colour[3];
    int side;         /* placed to cross the left or right plane too */
    unsigned crossed; /* bit p: some corner is outside plane p */
} clip_tri;

/* The notes' N(n, f) on an eye point (row vectors, notes §3.2.4). */
static vec4 to_clip(double x, double y, double z)
{
    vec4 c = {x, y, (FAR + NEAR) / (FAR - NEAR) * z + 2.0 * FAR * NEAR / (FAR - NEAR), -z};
    return c;
}

/* The six planes in Mesa's order: right, left, top, bottom, far, near;
 * inside where the value is >= 0. */
static double plane_distance(vec4 c, int plane)
{
    switch (plane) {
    case 0:
        return c.w - c.x;
    case 1:
        return c.w + c.x;
    case 2:
        return c.w - c.y;
    case 3:
        return c.w + c.y;
    case 4:
        return c.w + c.z;
    default:
        return c.w - c.z;
    }
}

/* Clips the polygon in[0..n) against one plane into out; returns the count. */
static int clip_plane(const vec4 *in, int n, int plane, vec4 *out)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        vec4 a = in[i], b = in[(i + 1) % n];
        double da = plane_distance(a, plane), db = plane_distance(b, plane);
        if (da >= 0.0) {
            out[m++] = a;
        }
        if ((da >= 0.0) != (db >= 0.0)) {
            double t = da / (da - db);
            vec4 p = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
                      a.w + t * (b.w - a.w)};
            out[m++] = p;
        }
    }
    return m;
}

/* The visible part's area in pixels, or -1 when one of its corners lies
 * within MARGIN of a snapping tie. */
static double visible_area(const clip_tri *t, const mg_clipped_args *a)
{
    vec4 poly[2][12];
    int n = 3;
    for (int i = 0; i < 3; i++) {
        poly[0][i] = to_clip(t->x[i], t->y[i], t->z[i]);
    }
    for (int plane = 0; plane < 6 && n > 0; plane++) {
        n = clip_plane(poly[plane % 2], n, plane, poly[(plane + 1) % 2]);
    }
    double wx[12], wy[12], area = 0.0;
    for (int i = 0; i < n; i++) {
        vec4 c = poly[0][i];
        wx[i] = (c.x / c.w + 1.0) * 0.5 * (double)a->width;
        wy[i] = (c.y / c.w + 1.0) * 0.5 * (double)a->height;
        if (mg_tie_distance(wx[i]) < MARGIN || mg_tie_distance(wy[i]) < MARGIN) {
            return -1.0;
        }
    }
    for (int i = 0; i < n; i++) {
        area += wx[i] * wy[(i + 1) % n] - wx[(i + 1) % n] * wy[i];
    }
    return 0.5 * fabs(area);
}

/* Whether the given corners cross the near plane (and the left or right
 * plane, for a side triangle) with no corner close to any plane; records
 * the planes crossed. */
static int crosses_as_asked(clip_tri *t)
{
    unsigned outside = 0, inside = 0;
    for (int i = 0; i < 3; i++) {
        vec4 c = to_clip(t->x[i], t->y[i], t->z[i]);
        for (int p = 0; p < 6; p++) {
            double d = plane_distance(c, p);
            if (fabs(d) < PLANE_GAP * fabs(c.w)) {
                return 0;
            }
            outside |= (d < 0.0 ? 1u : 0u) << p;
            inside |= (d >= 0.0 ? 1u : 0u) << p;
        }
    }
    t->crossed = outside;
    return (outside & inside & PLANE_BIT_NEAR) && (!t->side || (outside & PLANE_BITS_LR));
}

/* Rounds a number as it is written, and reads it back. */
static double as_written(double v, int decimals)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return strtod(buf, NULL);
}

/* One try at a triangle in the plane y = TILT z + c round (x0, -1). */
static void draw_triangle(mg_rng *r, double c, clip_tri *t)
{
    t->side = mg_rng_below(r, 2) == 1;
    double x0;
    if (t->side) {
        double sign = mg_rng_below(r, 2) == 1 ? 1.0 : -1.0;
        x0 = sign + mg_rng_range(r, -0.02, 0.02);
    } else {
        x0 = mg_rng_range(r, -0.95, 0.95);
    }
    double size = mg_rng_range(r, 0.015, 0.035);
    double turn = mg_rng_range(r, 0.0, 2.0 * PI);
    for (int i = 0; i < 3; i++) {
        double ang = turn + 2.0 * PI * i / 3.0 + mg_rng_range(r, -0.4, 0.4);
        double rad = size * mg_rng_range(r, 0.75, 1.25);
        t->x[i] = as_written(x0 + rad * cos(ang), 4);
        t->z[i] = as_written(-1.0 + rad * sin(ang), 4);
        t->y[i] = as_written(TILT * t->z[i] + c, 6);
        t->colour[i] = mg_palette_colour(r);
    }
}

static int make_triangle(mg_rng *r, const mg_clipped_args *a, double c, clip_tri *t)
{
    for (int tries = 0; tries < TRIES; tries++) {
        draw_triangle(r, c, t);
        if (crosses_as_asked(t)) {
            double area = visible_area(t, a) / ((double)a->width * (double)a->height);
            if (area >= AREA_LO && area <= AREA_HI) {
                return 1;
            }
        }
    }
    return 0;
}

static void clipped_write(const mg_clipped_args *a, const clip_tri *tri)
{
    long lr = 0, tb = 0;
    for (long k = 0; k < a->count; k++) {
        lr += (tri[k].crossed & PLANE_BITS_LR) != 0;
        tb += (tri[k].crossed & PLANE_BITS_TB) != 0;
    }
    printf("# %ld triangles crossing the near plane, %ld of them the left or right plane\n",
           a->count, lr);
    printf("# too and %ld the top or bottom, for a %ld x %ld image seen by the camera\n", tb,
           a->width, a->height);
    printf("# { near %g far %g } (eye = world, the standard frustum), written by\n", NEAR, FAR);
    printf("#     meshgen clipped %llu %ld %ld %ld\n", (unsigned long long)a->seed, a->count,
           a->width, a->height);
    printf("# (tools/meshgen; MIT licence like the rest of rast). Each lies in a plane\n");
    printf("# y = %g z + c of its own; colours are corners of the RGB cube.\n", TILT);
    for (long k = 0; k < a->count; k++) {
        const clip_tri *t = &tri[k];
        for (int i = 0; i < 3; i++) {
            printf("v %.4f %.6f %.4f %s\n", t->x[i], t->y[i], t->z[i], t->colour[i]);
        }
        printf("f -3 -2 -1\n");
    }
}

/* The grid row (window y times 256) of the near-plane line of the plane
 * c = C_LO, and the step from one plane's row to the next one's (rounded,
 * the rows of two planes are still at least PLANE_STEP apart). */
static double plane_grid_low(const mg_clipped_args *a)
{
    return ceil((C_LO - 1.0) * 128.0 * (double)a->height);
}

static double plane_grid_step(const mg_clipped_args *a)
{
    double g_hi = floor((C_HI - 1.0) * 128.0 * (double)a->height);
    return (g_hi - plane_grid_low(a)) / (double)a->count;
}

int mg_clipped(const mg_clipped_args *a)
{
    if (plane_grid_step(a) < PLANE_STEP) {
        return mg_fail("%ld triangles need an image at least %.0f pixels high", a->count,
                       ceil(PLANE_STEP * (double)a->count / (128.0 * (C_HI - C_LO))) + 1.0);
    }
    mg_rng r;
    mg_rng_seed(&r, a->seed);
    long *level = mg_permutation(&r, a->count);
    clip_tri *tri = malloc((size_t)a->count * sizeof *tri);
    if (level == NULL || tri == NULL) {
        free(level);
        free(tri);
        return mg_fail("out of memory for %ld triangles", a->count);
    }
    double g_lo = plane_grid_low(a), step = plane_grid_step(a);
    for (long k = 0; k < a->count; k++) {
        /* At z = -1: y = c - 2, window y = (c - 1) H / 2 = G / 256. */
        double g = g_lo + round(step * (double)level[k]);
        double c = 1.0 + g / (128.0 * (double)a->height);
        if (!make_triangle(&r, a, c, &tri[k])) {
            free(level);
            free(tri);
            return mg_fail("no triangle in %d tries met the conditions for a %ld x %ld image",
                           TRIES, a->width, a->height);
        }
    }
    clipped_write(a, tri);
    free(level);
    free(tri);
    return mg_finish_output();
}
