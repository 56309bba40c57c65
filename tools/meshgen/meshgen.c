/*
 * meshgen - writes the generated meshes of scenes/models/. The output
 * depends only on the arguments: the same command always writes the same
 * bytes (a seeded splitmix64 sequence, no clock, no rand()). Each file
 * names the command that wrote it in its first lines.
 *
 *     meshgen torus-knot P Q SEGMENTS SIDES RADIUS TUBE > knot.obj
 *
 * A (P, Q) torus knot: the curve that winds P times round the axis of a torus
 * and Q times through its hole, swept by a circle of radius TUBE. Each of the
 * SEGMENTS x SIDES quads becomes two triangles, counter-clockwise seen from
 * outside, so the mesh has 2 x SEGMENTS x SIDES triangles.
 *
 *     meshgen soup SEED COUNT AREA WIDTH HEIGHT > soup.obj
 *
 * COUNT triangles of AREA pixels (within 10 %) scattered over a WIDTH x
 * HEIGHT image, given in window coordinates: x and y in pixels, every corner
 * on a whole pixel (so no corner is near a snapping tie) and at least one
 * pixel inside the image; z is the triangle's depth level, 0 to COUNT - 1,
 * one level per triangle, in random order (so no two triangles share a
 * depth, and the depth test rejects about as much as it keeps). Shapes are
 * jittered equilateral triangles, either winding; each corner has one of
 * the seven RGB-cube corners other than black as its colour. The scene maps
 * these coordinates to clip space with a matrix (scenes/bench/overdraw.scene).
 *
 *     meshgen lines SEED COUNT LENGTH WIDTH HEIGHT > lines.scene
 *
 * COUNT line segments of LENGTH pixels (0.5 to 1.5 times) in random
 * directions, with the same coordinates as soup (whole-pixel ends, one depth
 * level per segment, a palette colour per end), written as a scene fragment:
 * one `object lines` to include (scenes/bench/lines.scene). OBJ files carry
 * no lines that rast reads.
 *
 *     meshgen clipped SEED COUNT WIDTH HEIGHT > clipped.obj
 *
 * COUNT triangles in eye coordinates for the camera { near 1 far 100 } with
 * eye = world and the standard frustum (scenes/bench/clipped.scene), each
 * crossing the near plane, and about half of them the left or right plane
 * too (some the top or bottom). Each keeps 1/20000 to 1/800 of a WIDTH x
 * HEIGHT image after clipping; the corners of the clipped polygons stay
 * away from snapping ties, and the triangles lie in parallel planes, so no
 * two meet (clipped.c says why both matter).
 */
#include "meshgen.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: meshgen torus-knot P Q SEGMENTS SIDES RADIUS TUBE\n"
    "       meshgen soup SEED COUNT AREA WIDTH HEIGHT\n"
    "       meshgen lines SEED COUNT LENGTH WIDTH HEIGHT\n"
    "       meshgen clipped SEED COUNT WIDTH HEIGHT\n"
    "writes the mesh to standard output (tools/meshgen/meshgen.c says what each is)\n";

/* A usage error: one line, exit status 2. */
static int bad_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static int bad_usage(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int status = mg_vfail(2, fmt, ap);
    va_end(ap);
    return status;
}

/* A whole number from lo to hi, digits only (a leading '-' for negatives). */
static int arg_long(const char *name, const char *text, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    int digits = text[0] != '\0' && text[0] != '+' && text[0] != ' ';
    if (!digits || *end != '\0' || errno != 0 || v < lo || v > hi) {
        fprintf(stderr, "meshgen: error: %s must be a whole number from %ld to %ld, not '%s'\n",
                name, lo, hi, text);
        return 0;
    }
    *out = v;
    return 1;
}

/* A finite decimal number above lo and at most hi. */
static int arg_double(const char *name, const char *text, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (text[0] == '\0' || text[0] == ' ' || *end != '\0' || errno != 0 || !isfinite(v) ||
        v <= lo || v > hi) {
        fprintf(stderr, "meshgen: error: %s must be a number above %g and at most %g, not '%s'\n",
                name, lo, hi, text);
        return 0;
    }
    *out = v;
    return 1;
}

/* A seed: a whole number from 0 to 2^64 - 1. */
static int arg_seed(const char *text, uint64_t *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (text[0] < '0' || text[0] > '9' || *end != '\0' || errno != 0) {
        fprintf(stderr, "meshgen: error: SEED must be a whole number from 0 to %llu, not '%s'\n",
                (unsigned long long)UINT64_MAX, text);
        return 0;
    }
    *out = (uint64_t)v;
    return 1;
}

static int arg_size(char **argv, long *width, long *height)
{
    return arg_long("WIDTH", argv[0], 1, 16384, width) &&
           arg_long("HEIGHT", argv[1], 1, 16384, height);
}

static int run_torus_knot(char **argv)
{
    long p, q, segments, sides;
    mg_torus_knot_args a;
    if (!arg_long("P", argv[0], 1, 1000, &p) || !arg_long("Q", argv[1], 1, 1000, &q) ||
        !arg_long("SEGMENTS", argv[2], 3, 100000, &segments) ||
        !arg_long("SIDES", argv[3], 3, 100000, &sides) ||
        !arg_double("RADIUS", argv[4], 0.0, 1e6, &a.radius) ||
        !arg_double("TUBE", argv[5], 0.0, 1e6, &a.tube)) {
        return 2;
    }
    if (segments * sides > 5000000) {
        return bad_usage("%s x %s is more than 5000000 quads", argv[2], argv[3]);
    }
    a.p = (int)p;
    a.q = (int)q;
    a.segments = (int)segments;
    a.sides = (int)sides;
    return mg_torus_knot(&a);
}

static int run_soup(char **argv)
{
    mg_soup_args a;
    if (!arg_seed(argv[0], &a.seed) || !arg_long("COUNT", argv[1], 1, 3000000, &a.count) ||
        !arg_double("AREA", argv[2], 0.0, 1e8, &a.area) ||
        !arg_size(argv + 3, &a.width, &a.height)) {
        return 2;
    }
    return mg_soup(&a);
}

static int run_lines(char **argv)
{
    mg_lines_args a;
    if (!arg_seed(argv[0], &a.seed) || !arg_long("COUNT", argv[1], 1, 5000000, &a.count) ||
        !arg_double("LENGTH", argv[2], 2.0, 1e5, &a.length) ||
        !arg_size(argv + 3, &a.width, &a.height)) {
        return 2;
    }
    return mg_lines(&a);
}

static int run_clipped(char **argv)
{
    mg_clipped_args a;
    if (!arg_seed(argv[0], &a.seed) || !arg_long("COUNT", argv[1], 1, 3000000, &a.count) ||
        !arg_size(argv + 2, &a.width, &a.height)) {
        return 2;
    }
    return mg_clipped(&a);
}

typedef struct {
    const char *name;
    int args;
    int (*run)(char **argv);
} generator;

static const generator generators[] = {
    {"torus-knot", 6, run_torus_knot},
    {"soup", 5, run_soup},
    {"lines", 5, run_lines},
    {"clipped", 4, run_clipped},
};

int main(int argc, char **argv)
{
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        fputs(usage, stdout);
        return 0;
    }
    if (argc < 2) {
        return bad_usage("name a generator: torus-knot, soup, lines or clipped (meshgen --help)");
    }
    for (size_t i = 0; i < sizeof generators / sizeof generators[0]; i++) {
        const generator *g = &generators[i];
        if (strcmp(argv[1], g->name) == 0) {
            if (argc - 2 != g->args) {
                return bad_usage("'%s' takes %d arguments, not %d (meshgen --help)", g->name,
                                 g->args, argc - 2);
            }
            return g->run(argv + 2);
        }
    }
    return bad_usage("unknown generator '%s': torus-knot, soup, lines or clipped", argv[1]);
}
