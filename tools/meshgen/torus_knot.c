/* meshgen torus-knot: a (P, Q) torus knot swept by a circle (meshgen.c). */
#include "meshgen.h"

#include <math.h>
#include <stdio.h>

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

static void write_vertices(const mg_torus_knot_args *a)
{
    for (int i = 0; i < a->segments; i++) {
        double t = 2.0 * PI * i / a->segments;
        v3 c = knot(a->p, a->q, a->radius, t);
        v3 ahead = knot(a->p, a->q, a->radius, t + 1e-4);
        v3 tangent = unit(sub(ahead, c));
        v3 normal = unit(cross(tangent, (v3){0, 0, 1}));
        v3 binormal = cross(tangent, normal);
        for (int j = 0; j < a->sides; j++) {
            double ang = 2.0 * PI * j / a->sides;
            double cu = cos(ang) * a->tube, su = sin(ang) * a->tube;
            printf("v %.6f %.6f %.6f\n", c.x + normal.x * cu + binormal.x * su,
                   c.y + normal.y * cu + binormal.y * su, c.z + normal.z * cu + binormal.z * su);
        }
    }
}

static void write_faces(const mg_torus_knot_args *a)
{
    for (int i = 0; i < a->segments; i++) {
        int i1 = (i + 1) % a->segments;
        for (int j = 0; j < a->sides; j++) {
            int j1 = (j + 1) % a->sides;
            int v0 = i * a->sides + j + 1, v1 = i1 * a->sides + j + 1;
            int v2 = i1 * a->sides + j1 + 1, v3i = i * a->sides + j1 + 1;
            /* (v3 - v0) x (v2 - v0) is roughly (round the tube) x (along
             * the knot), which points out of the tube: v0, v3, v2 is
             * counter-clockwise seen from outside. */
            printf("f %d %d %d\nf %d %d %d\n", v0, v3i, v2, v0, v2, v1);
        }
    }
}

int mg_torus_knot(const mg_torus_knot_args *a)
{
    printf("# (%d,%d) torus knot, %d segments x %d sides, %d triangles\n", a->p, a->q, a->segments,
           a->sides, 2 * a->segments * a->sides);
    printf("# written by tools/meshgen; MIT licence like the rest of rast\n");
    printf("o torus_knot\n");
    write_vertices(a);
    write_faces(a);
    return mg_finish_output();
}
