/*
 * meshgen - writes the test meshes of scenes/models/ as Wavefront OBJ.
 *
 *     meshgen torus-knot P Q SEGMENTS SIDES RADIUS TUBE > knot.obj
 *
 * A (P, Q) torus knot: the curve that winds P times round the axis of a torus
 * and Q times through its hole, swept by a circle of radius TUBE. Each of the
 * SEGMENTS x SIDES quads becomes two triangles, counter-clockwise seen from
 * outside, so the mesh has 2 x SEGMENTS x SIDES triangles. The output depends
 * only on the arguments: the same command always writes the same bytes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct {
    double x, y, z;
} v3;

static v3 sub(v3 a, v3 b)
{
    v3 r = {a.x - b.x, a.y - b.y, a.z - b.z};
    return r;
}

static v3 cross(v3 a, v3 b)
{
    v3 r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return r;
}

static v3 unit(v3 a)
{
    double l = sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    v3 r = {a.x / l, a.y / l, a.z / l};
    return r;
}

/* The knot's centre line at parameter t in [0, 2 pi). */
static v3 knot(int p, int q, double radius, double t)
{
    double r = radius * (2.0 + cos(q * t)) / 3.0;
    v3 c = {r * cos(p * t), r * sin(p * t), -radius * sin(q * t) / 3.0};
    return c;
}

static int torus_knot(int p, int q, int segments, int sides, double radius, double tube)
{
    printf("# (%d,%d) torus knot, %d segments x %d sides, %d triangles\n", p, q, segments, sides,
           2 * segments * sides);
    printf("# written by tools/meshgen; MIT licence like the rest of rast\n");
    printf("o torus_knot\n");
    for (int i = 0; i < segments; i++) {
        double t = 2.0 * PI * i / segments;
        v3 c = knot(p, q, radius, t);
        v3 ahead = knot(p, q, radius, t + 1e-4);
        v3 tangent = unit(sub(ahead, c));
        v3 normal = unit(cross(tangent, (v3){0, 0, 1}));
        v3 binormal = cross(tangent, normal);
        for (int j = 0; j < sides; j++) {
            double a = 2.0 * PI * j / sides;
            double cu = cos(a) * tube, su = sin(a) * tube;
            printf("v %.6f %.6f %.6f\n", c.x + normal.x * cu + binormal.x * su,
                   c.y + normal.y * cu + binormal.y * su, c.z + normal.z * cu + binormal.z * su);
        }
    }
    for (int i = 0; i < segments; i++) {
        int i1 = (i + 1) % segments;
        for (int j = 0; j < sides; j++) {
            int j1 = (j + 1) % sides;
            int a = i * sides + j + 1, b = i1 * sides + j + 1;
            int c = i1 * sides + j1 + 1, d = i * sides + j1 + 1;
            /* (d - a) x (c - a) is roughly (round the tube) x (along the
             * knot), which points out of the tube: a, d, c is
             * counter-clockwise seen from outside. */
            printf("f %d %d %d\nf %d %d %d\n", a, d, c, a, c, b);
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 8 && strcmp(argv[1], "torus-knot") == 0) {
        int p = atoi(argv[2]), q = atoi(argv[3]);
        int segments = atoi(argv[4]), sides = atoi(argv[5]);
        double radius = atof(argv[6]), tube = atof(argv[7]);
        if (p > 0 && q > 0 && segments >= 3 && sides >= 3 && radius > 0 && tube > 0) {
            return torus_knot(p, q, segments, sides, radius, tube);
        }
    }
    fprintf(stderr, "usage: meshgen torus-knot P Q SEGMENTS SIDES RADIUS TUBE > out.obj\n");
    return 2;
}
