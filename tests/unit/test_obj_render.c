/* Concave OBJ faces drawn as their shape is: a ring written as one face (a
 * hole joined to its outline by a zero-width slit) is rendered by rast and
 * compared with a picture of the same polygon made another way, an
 * even-odd scanline fill in this test from the file's own numbers. Pixels
 * whose centre lies within a pixel of an edge may go either way; every
 * other pixel must agree, the hole included (a fan would fill it).
 *
 * Two rings: one this test writes, and assimp's concave_polygon.obj (one
 * 66-corner face of 64 vertices) when Debian's assimp-testmodels is
 * installed (tools/quickstart.sh installs it for the tests). */
#include "check.h"

#include "rast/image.h"
#include "rast/pipeline.h"
#include "rast/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define WORK     RAST_BINARY_DIR "/tests/scene-work/obj-render"
#define ASSIMP   "/usr/share/assimp/models/OBJ/concave_polygon.obj"
#define SIZE     160
#define MAX_FACE 256

/* ---- the polygon, read with this test's own reader ---- */

typedef struct face {
    double v[MAX_FACE][3]; /* the file's vertices */
    size_t nv;
    double x[MAX_FACE], y[MAX_FACE]; /* the corners on screen, in pixels */
    size_t n;
} face;

/* The vertices and the one face of a small OBJ file. */
static void read_face(const char *path, face *f, uint32_t *corner)
{
    FILE *in = fopen(path, "r");
    assert_non_null(in);
    char line[4096];
    f->nv = 0;
    f->n = 0;
    while (fgets(line, sizeof line, in) != NULL) {
        if (line[0] == 'v' && line[1] == ' ') {
            assert_true(f->nv < MAX_FACE);
            double *p = f->v[f->nv++];
            assert_int_equal(sscanf(line + 2, "%lf %lf %lf", &p[0], &p[1], &p[2]), 3);
        } else if (line[0] == 'f' && line[1] == ' ') {
            char *s = line + 2;
            char *end;
            long i;
            while ((i = strtol(s, &end, 10)) > 0) {
                assert_true(f->n < MAX_FACE && (size_t)i <= f->nv);
                corner[f->n++] = (uint32_t)(i - 1);
                s = end;
                while (*s != '\0' && *s != ' ') {
                    s++;
                }
            }
        }
    }
    fclose(in);
}

/* ---- the picture made another way ---- */

/* Distance from (px, py) to the segment a b. */
static double segment_distance(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(px - (ax + t * dx), py - (ay + t * dy));
}

static bool near_an_edge(const face *f, double px, double py)
{
    for (size_t i = 0; i < f->n; i++) {
        size_t j = (i + 1) % f->n;
        if (segment_distance(px, py, f->x[i], f->y[i], f->x[j], f->y[j]) < 1.0) {
            return true;
        }
    }
    return false;
}

/* Even-odd scanline fill of the polygon at pixel centres, row by row. */
static void scanline_fill(const face *f, bool *inside)
{
    for (int row = 0; row < SIZE; row++) {
        double yc = row + 0.5, xs[MAX_FACE];
        size_t k = 0;
        for (size_t i = 0; i < f->n; i++) {
            size_t j = (i + 1) % f->n;
            if ((f->y[i] <= yc) != (f->y[j] <= yc)) {
                xs[k++] = f->x[i] + (yc - f->y[i]) * (f->x[j] - f->x[i]) / (f->y[j] - f->y[i]);
            }
        }
        for (size_t a = 1; a < k; a++) { /* insertion sort */
            for (size_t b = a; b > 0 && xs[b - 1] > xs[b]; b--) {
                double t = xs[b];
                xs[b] = xs[b - 1];
                xs[b - 1] = t;
            }
        }
        for (int col = 0; col < SIZE; col++) {
            double xc = col + 0.5;
            size_t crossed = 0;
            while (crossed < k && xs[crossed] <= xc) {
                crossed++;
            }
            inside[row * SIZE + col] = (crossed % 2) == 1;
        }
    }
}

/* ---- rast's picture ---- */

static void render(const char *scene, rast_framebuffer *fb)
{
    rast_scene s;
    rast_error err = {0};
    if (rast_scene_load_file(scene, &s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_ok(rast_framebuffer_init(fb, SIZE, SIZE, &err));
    assert_ok(rast_render(&s, fb, NULL, NULL, &err));
    rast_scene_free(&s);
}

/* Every pixel away from the edges agrees; the hole at the centre is
 * empty and the ring is drawn. */
static void compare(const face *f, const rast_framebuffer *fb, const char *what)
{
    static bool inside[SIZE * SIZE];
    scanline_fill(f, inside);
    size_t ring = 0, differ = 0;
    for (int row = 0; row < SIZE; row++) {
        for (int col = 0; col < SIZE; col++) {
            bool drawn = fb->rgba[4 * (row * SIZE + col)] > 127;
            bool want = inside[row * SIZE + col];
            ring += want;
            if (drawn != want && !near_an_edge(f, col + 0.5, row + 0.5)) {
                if (differ++ < 5) {
                    print_message("%s: pixel (%d, %d) is %s, the fill says %s\n", what, col, row,
                                  drawn ? "drawn" : "empty", want ? "inside" : "outside");
                }
            }
        }
    }
    assert_true(ring > 1000);
    assert_false(inside[(SIZE / 2) * SIZE + SIZE / 2]);
    if (differ > 0) {
        fail_msg("%s: %zu pixels away from the edges differ from the scanline fill", what, differ);
    }
}

static void write_file(const char *path, const char *text)
{
    test_make_dir(RAST_BINARY_DIR "/tests");
    test_make_dir(RAST_BINARY_DIR "/tests/scene-work");
    test_make_dir(WORK);
    test_write_file(path, text);
}

/* A ring of 40 corners round, radius 1.6 and 0.7, in the plane z = -2 in
 * front of the default camera, its slit on the left. */
static void ring_written_here(void **state)
{
    (void)state;
    char obj[8192];
    size_t used = 0, k = 40;
    for (size_t i = 0; i < k; i++) {
        double t = 3.14159265358979 + 2 * 3.14159265358979 * (double)i / (double)k;
        used += (size_t)snprintf(obj + used, sizeof obj - used, "v %.6f %.6f -2\n", 1.6 * cos(t),
                                 1.6 * sin(t));
    }
    for (size_t i = 0; i < k; i++) {
        double t = 3.14159265358979 + 2 * 3.14159265358979 * (double)i / (double)k;
        used += (size_t)snprintf(obj + used, sizeof obj - used, "v %.6f %.6f -2\n", 0.7 * cos(t),
                                 0.7 * sin(t));
    }
    /* Round the outline, across the slit, round the hole backwards, back. */
    used += (size_t)snprintf(obj + used, sizeof obj - used, "f");
    for (size_t i = 0; i <= k; i++) {
        used += (size_t)snprintf(obj + used, sizeof obj - used, " %zu", 1 + i % k);
    }
    for (size_t i = 0; i <= k; i++) {
        used += (size_t)snprintf(obj + used, sizeof obj - used, " %zu", 1 + k + (k - i) % k);
    }
    snprintf(obj + used, sizeof obj - used, "\n");
    write_file(WORK "/ring.obj", obj);
    write_file(WORK "/ring.scene", "size 160 160\nobject obj \"ring.obj\" {\n  color #ffffff\n}\n");

    static face f;
    uint32_t corner[MAX_FACE];
    read_face(WORK "/ring.obj", &f, corner);
    assert_int_equal(f.n, 2 * k + 2);
    for (size_t i = 0; i < f.n; i++) {
        /* The notes' standard frustum at depth 2: x / 2 spans the image. */
        const double *p = f.v[corner[i]];
        f.x[i] = SIZE / 2.0 + p[0] / -p[2] * SIZE / 2.0;
        f.y[i] = SIZE / 2.0 + p[1] / -p[2] * SIZE / 2.0;
    }
    rast_framebuffer fb;
    render(WORK "/ring.scene", &fb);
    compare(&f, &fb, "ring.obj");
    rast_framebuffer_free(&fb);
}

/* assimp's ring lies in the plane x = -1.146; the camera looks at it from
 * 0.8 along +x, so the eye sees -(z - cz) across and y - cy up. */
static void assimp_concave_polygon(void **state)
{
    (void)state;
    if (access(ASSIMP, R_OK) != 0) {
        print_message("skipped: %s is not installed (apt-get install assimp-testmodels)\n", ASSIMP);
        skip();
    }
    static face f;
    uint32_t corner[MAX_FACE];
    read_face(ASSIMP, &f, corner);
    assert_int_equal(f.nv, 64);
    assert_int_equal(f.n, 66);
    const double cx = -1.146, cy = 2.4, cz = 2.348, d = 0.8;
    char scene[512];
    snprintf(scene, sizeof scene,
             "size 160 160\ncamera {\n  eye %g %g %g\n  at %g %g %g\n  up 0 1 0\n  near 0.1\n}\n"
             "object obj \"%s\" {\n  color #ffffff\n}\n",
             cx + d, cy, cz, cx, cy, cz, ASSIMP);
    write_file(WORK "/assimp.scene", scene);
    for (size_t i = 0; i < f.n; i++) {
        const double *p = f.v[corner[i]];
        f.x[i] = SIZE / 2.0 + -(p[2] - cz) / d * SIZE / 2.0;
        f.y[i] = SIZE / 2.0 + (p[1] - cy) / d * SIZE / 2.0;
    }
    rast_framebuffer fb;
    render(WORK "/assimp.scene", &fb);
    compare(&f, &fb, "concave_polygon.obj");
    rast_framebuffer_free(&fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ring_written_here),
        cmocka_unit_test(assimp_concave_polygon),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
