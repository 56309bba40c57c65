/* Cutting OBJ faces into triangles (scene/triangulate.h), checked with
 * geometry of the test's own: for every polygon the triangles' areas add up
 * to the polygon's shoelace area, and every triangle lies inside the
 * polygon (its centroid is inside, no polygon edge crosses its edges, no
 * polygon corner lies within it). Convex faces must stay today's fan,
 * index for index. Each polygon is drawn in the xy plane and then placed
 * in a random plane in space, sometimes bent a little out of it. */
#include "check.h"

#include "scene/triangulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_CORNERS 512
#define PI          3.14159265358979323846

typedef struct polygon {
    rast_vec2 q[MAX_CORNERS];
    size_t n;
} polygon;

static void add(polygon *p, double x, double y)
{
    assert_true(p->n < MAX_CORNERS);
    p->q[p->n++] = rast_vec2_make(x, y);
}

/* ---- the test's own geometry ---- */

static double cross3(rast_vec2 a, rast_vec2 b, rast_vec2 c)
{
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

static double shoelace(const polygon *p)
{
    double sum = 0;
    for (size_t i = 0; i < p->n; i++) {
        rast_vec2 a = p->q[i], b = p->q[(i + 1) % p->n];
        sum += a.x * b.y - b.x * a.y;
    }
    return sum / 2;
}

/* How many times the polygon winds around c (c on no edge). */
static int winding(const polygon *p, rast_vec2 c)
{
    int w = 0;
    for (size_t i = 0; i < p->n; i++) {
        rast_vec2 a = p->q[i], b = p->q[(i + 1) % p->n];
        if (a.y <= c.y && b.y > c.y && cross3(a, b, c) > 0) {
            w++;
        } else if (a.y > c.y && b.y <= c.y && cross3(a, b, c) < 0) {
            w--;
        }
    }
    return w;
}

/* Segments ab and cd cross at a point inside both. */
static bool cross_properly(rast_vec2 a, rast_vec2 b, rast_vec2 c, rast_vec2 d, double eps)
{
    double d1 = cross3(a, b, c), d2 = cross3(a, b, d), d3 = cross3(c, d, a), d4 = cross3(c, d, b);
    return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
           ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

static void check_inside(const polygon *p, rast_vec2 a, rast_vec2 b, rast_vec2 c, size_t t)
{
    double eps = 1e-9;
    rast_vec2 mid = rast_vec2_make((a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3);
    if (winding(p, mid) != 1) {
        fail_msg("triangle %zu's centroid (%g, %g) is outside the polygon", t, mid.x, mid.y);
    }
    rast_vec2 tv[3] = {a, b, c};
    for (size_t i = 0; i < p->n; i++) {
        rast_vec2 e0 = p->q[i], e1 = p->q[(i + 1) % p->n];
        for (int k = 0; k < 3; k++) {
            if (cross_properly(e0, e1, tv[k], tv[(k + 1) % 3], eps)) {
                fail_msg("polygon edge %zu crosses triangle %zu", i, t);
            }
        }
        if (cross3(a, b, e0) > eps && cross3(b, c, e0) > eps && cross3(c, a, e0) > eps) {
            fail_msg("polygon corner %zu lies inside triangle %zu", i, t);
        }
    }
}

/* ---- placing a polygon in space ---- */

typedef struct placement {
    rast_vec3 origin, u, v, n;
    double bend; /* how far corners move off the plane, at most */
} placement;

static placement flat_xy(void)
{
    placement pl = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0};
    return pl;
}

static placement random_plane(rast_test_rng *rng, double bend)
{
    placement pl;
    rast_vec3 n;
    assert_ok(rast_vec3_normalize(rast_test_rng_direction(rng), &n));
    rast_vec3 other = fabs(n.x) < 0.9 ? rast_vec3_make(1, 0, 0) : rast_vec3_make(0, 1, 0);
    assert_ok(rast_vec3_normalize(rast_vec3_cross(n, other), &pl.u));
    pl.v = rast_vec3_cross(n, pl.u); /* u x v = n: counter-clockwise stays so */
    pl.n = n;
    pl.origin = rast_test_rng_vec3(rng, -50, 50);
    pl.bend = bend;
    return pl;
}

/* The bend depends on the corner's place alone, so a corner written twice
 * stays one point. */
static void place(const polygon *p, const placement *pl, rast_vec3 *out)
{
    for (size_t i = 0; i < p->n; i++) {
        double off = pl->bend * sin(12.9898 * p->q[i].x + 78.233 * p->q[i].y);
        out[i] = rast_vec3_add(pl->origin,
                               rast_vec3_add(rast_vec3_add(rast_vec3_scale(pl->u, p->q[i].x),
                                                           rast_vec3_scale(pl->v, p->q[i].y)),
                                             rast_vec3_scale(pl->n, off)));
    }
}

/* ---- cutting ---- */

typedef struct cut {
    scene_tri_result result;
    uint32_t tri[3 * MAX_CORNERS];
    size_t count;
} cut;

/* The corners reach the triangulator through an index list, as an OBJ
 * face's do: the positions are stored backwards. */
static void cut_polygon(const polygon *p, const placement *pl, cut *out)
{
    static rast_vec3 pos[MAX_CORNERS], placed[MAX_CORNERS];
    uint32_t corner[MAX_CORNERS];
    place(p, pl, placed);
    for (size_t i = 0; i < p->n; i++) {
        pos[p->n - 1 - i] = placed[i];
        corner[i] = (uint32_t)(p->n - 1 - i);
    }
    scene_tri_work w = {0};
    out->result = scene_triangulate(&w, NULL, pos, corner, p->n, out->tri, &out->count);
    scene_tri_work_free(&w);
}

/* The cut must cover exactly the polygon, with triangles inside it. */
static void check_cut(const polygon *p, const cut *c, const char *what)
{
    if (c->result != SCENE_TRI_OK) {
        fail_msg("%s: not cut (result %d)", what, (int)c->result);
    }
    assert_true(c->count >= 1 && c->count <= p->n - 2);
    double area = shoelace(p), sum = 0;
    for (size_t t = 0; t < c->count; t++) {
        for (int k = 0; k < 3; k++) {
            assert_true(c->tri[3 * t + k] < p->n);
        }
        rast_vec2 a = p->q[c->tri[3 * t]], b = p->q[c->tri[3 * t + 1]], d = p->q[c->tri[3 * t + 2]];
        double at = cross3(a, b, d) / 2;
        if (at < -1e-9 * fabs(area)) {
            fail_msg("%s: triangle %zu turns clockwise (area %g)", what, t, at);
        }
        if (at > 1e-9 * fabs(area)) {
            check_inside(p, a, b, d, t);
        }
        sum += at;
    }
    if (fabs(sum - area) > 1e-9 * fabs(area)) {
        fail_msg("%s: the triangles cover %.12g, the polygon %.12g", what, sum, area);
    }
}

static void check_fan(const polygon *p, const cut *c, const char *what)
{
    if (c->result != SCENE_TRI_OK || c->count != p->n - 2) {
        fail_msg("%s: not the fan (result %d, %zu triangles)", what, (int)c->result, c->count);
    }
    for (size_t t = 0; t < c->count; t++) {
        if (c->tri[3 * t] != 0 || c->tri[3 * t + 1] != t + 1 || c->tri[3 * t + 2] != t + 2) {
            fail_msg("%s: triangle %zu is %u %u %u, not the fan's 0 %zu %zu", what, t,
                     c->tri[3 * t], c->tri[3 * t + 1], c->tri[3 * t + 2], t + 1, t + 2);
        }
    }
}

/* What a polygon's cut must be besides a cover: the fan, or the fan only
 * while it is flat (bent, corners on a line no longer are). */
typedef enum expect { CUT, FAN, FAN_UNBENT } expect;

/* Cut p flat in the xy plane, then in 20 random planes (some bent). */
static void check_everywhere(const polygon *p, const char *what, expect fan)
{
    rast_test_rng rng = rast_test_rng_seed(0x7a1 + p->n);
    static cut c;
    for (int k = 0; k <= 20; k++) {
        placement pl = (k == 0) ? flat_xy() : random_plane(&rng, k % 3 == 0 ? 1e-3 : 0);
        cut_polygon(p, &pl, &c);
        check_cut(p, &c, what);
        if (fan == FAN || (fan == FAN_UNBENT && pl.bend == 0)) {
            check_fan(p, &c, what);
        }
    }
}

/* ---- polygons ---- */

static void regular(polygon *p, size_t n, double r, double phase)
{
    for (size_t i = 0; i < n; i++) {
        double t = phase + 2 * PI * (double)i / (double)n;
        add(p, r * cos(t), r * sin(t));
    }
}

/* A ring (outer radius 1, inner r) as one face: round the outline from
 * the slit, across the slit, round the hole the other way, and back
 * across the slit, so the slit's two ends appear twice each. */
static void keyhole(polygon *p, size_t k, double r, double slit)
{
    for (size_t i = 0; i <= k; i++) {
        double t = slit + 2 * PI * (double)(i % k) / (double)k;
        add(p, cos(t), sin(t));
    }
    for (size_t i = 0; i <= k; i++) {
        double t = slit - 2 * PI * (double)(i % k) / (double)k;
        add(p, r * cos(t), r * sin(t));
    }
}

/* The same loop started at another corner. */
static void rotate_start(const polygon *p, size_t by, polygon *out)
{
    out->n = 0;
    for (size_t i = 0; i < p->n; i++) {
        add(out, p->q[(i + by) % p->n].x, p->q[(i + by) % p->n].y);
    }
}

/* ---- tests ---- */

static void convex_faces_keep_the_fan(void **state)
{
    (void)state;
    polygon p = {.n = 0};
    add(&p, 0, 0), add(&p, 2, 0), add(&p, 2, 1), add(&p, 0, 1);
    check_everywhere(&p, "rectangle", FAN);
    p.n = 0;
    regular(&p, 7, 3, 0.3);
    check_everywhere(&p, "heptagon", FAN);
    p.n = 0;
    regular(&p, 200, 1, 0);
    check_everywhere(&p, "200-gon", FAN);
    /* Corners on the line between their neighbours, and a corner repeated. */
    p.n = 0;
    add(&p, 0, 0), add(&p, 1, 0), add(&p, 2, 0), add(&p, 2, 2), add(&p, 2, 2), add(&p, 0, 2);
    check_everywhere(&p, "square with extra corners", FAN_UNBENT);
    p.n = 0;
    add(&p, 0, 0), add(&p, 1, 0), add(&p, 2, 0), add(&p, 1, 1);
    check_everywhere(&p, "triangle written as four corners", FAN_UNBENT);
}

/* A quad twisted out of its plane is still drawn as the fan 0 1 2, 0 2 3. */
static void twisted_quad_keeps_the_fan(void **state)
{
    (void)state;
    rast_vec3 pos[4] = {{0, 0, 0}, {1, 0, 0.2}, {1, 1, 0}, {0, 1, 0.2}};
    uint32_t corner[4] = {0, 1, 2, 3}, tri[6];
    size_t count = 0;
    scene_tri_work w = {0};
    assert_int_equal(scene_triangulate(&w, NULL, pos, corner, 4, tri, &count), SCENE_TRI_OK);
    static const uint32_t fan[6] = {0, 1, 2, 0, 2, 3};
    assert_int_equal(count, 2);
    assert_memory_equal(tri, fan, sizeof fan);
    scene_tri_work_free(&w);
}

static void triangles_are_kept_as_they_are(void **state)
{
    (void)state;
    /* Three corners on one line are still the triangle the file gave. */
    rast_vec3 pos[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    uint32_t corner[3] = {2, 0, 1}, tri[3];
    size_t count = 0;
    scene_tri_work w = {0};
    assert_int_equal(scene_triangulate(&w, NULL, pos, corner, 3, tri, &count), SCENE_TRI_OK);
    assert_int_equal(count, 1);
    assert_int_equal(tri[0], 0);
    assert_int_equal(tri[1], 1);
    assert_int_equal(tri[2], 2);
    scene_tri_work_free(&w);
}

static void concave_faces_are_ear_clipped(void **state)
{
    (void)state;
    polygon p = {.n = 0};
    add(&p, 0, 0), add(&p, 2, 0), add(&p, 2, 1), add(&p, 1, 1), add(&p, 1, 2), add(&p, 0, 2);
    check_everywhere(&p, "L", CUT);
    /* An arrow head: the fan from its first corner would cover the notch. */
    p.n = 0;
    add(&p, -1, -1), add(&p, 0, 0), add(&p, 1, -1), add(&p, 0, 2);
    check_everywhere(&p, "arrow head", CUT);
    p.n = 0;
    add(&p, 0, 0), add(&p, 3, 0), add(&p, 3, 3), add(&p, 2, 3), add(&p, 2, 1), add(&p, 1, 1),
        add(&p, 1, 3), add(&p, 0, 3);
    check_everywhere(&p, "U", CUT);
    /* A comb of 40 teeth. */
    p.n = 0;
    add(&p, 0, 0);
    add(&p, 80, 0);
    for (int t = 40; t > 0; t--) {
        add(&p, 2.0 * t, 5), add(&p, 2.0 * t - 1, 1);
    }
    add(&p, 0, 5);
    check_everywhere(&p, "comb", CUT);
    /* A spiral strip: an outer and an inner arm joined at both ends. */
    p.n = 0;
    for (int i = 0; i <= 60; i++) {
        double t = i * 0.15;
        add(&p, (2 + t) * cos(t), (2 + t) * sin(t));
    }
    for (int i = 60; i >= 0; i--) {
        double t = i * 0.15;
        add(&p, (1.4 + t) * cos(t), (1.4 + t) * sin(t));
    }
    check_everywhere(&p, "spiral", CUT);
    /* A star whose points are long thin spikes. */
    p.n = 0;
    for (int i = 0; i < 24; i++) {
        double t = 2 * PI * i / 24;
        double r = (i % 2) ? 0.05 : 1;
        add(&p, r * cos(t), r * sin(t));
    }
    check_everywhere(&p, "star", CUT);
}

static void random_star_shaped_polygons(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(0x57a2);
    static polygon p;
    for (int k = 0; k < 300; k++) {
        p.n = 0;
        size_t n = 4 + (size_t)rast_test_rng_uniform(&rng, 0, 60);
        /* Angles in order, no two more than half a turn apart, make the
         * loop simple. */
        double t[MAX_CORNERS];
        for (size_t i = 0; i < n; i++) {
            t[i] = 2 * PI * ((double)i + rast_test_rng_uniform(&rng, 0, 0.9)) / (double)n;
        }
        for (size_t i = 0; i < n; i++) {
            double r = rast_test_rng_uniform(&rng, 0.1, 1);
            add(&p, r * cos(t[i]), r * sin(t[i]));
        }
        char what[64];
        snprintf(what, sizeof what, "random polygon %d (%zu corners)", k, n);
        check_everywhere(&p, what, CUT);
    }
}

/* A hole joined to the outline by a zero-width slit, whichever corner the
 * loop starts at; one of them as assimp's concave_polygon.obj has it (32
 * corners round, 66 in the loop). */
static void keyhole_faces(void **state)
{
    (void)state;
    static polygon ring, p;
    static const struct {
        size_t k;
        double r, slit;
    } rings[] = {{32, 0.86, PI / 2}, {4, 0.5, 0}, {16, 0.3, 1.0}, {7, 0.9, 2.5}};
    for (size_t i = 0; i < sizeof rings / sizeof rings[0]; i++) {
        ring.n = 0;
        keyhole(&ring, rings[i].k, rings[i].r, rings[i].slit);
        assert_int_equal(ring.n, 2 * rings[i].k + 2);
        for (size_t by = 0; by < ring.n; by++) {
            rotate_start(&ring, by, &p);
            char what[64];
            snprintf(what, sizeof what, "keyhole %zu started at corner %zu", i, by);
            check_everywhere(&p, what, CUT);
        }
    }
}

static void faces_that_cannot_be_cut(void **state)
{
    (void)state;
    static const struct {
        const char *what;
        size_t n;
        rast_vec3 pos[6];
        scene_tri_result want;
    } cases[] = {
        {"corners on one line", 4, {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}, {2, 2, 2}}, SCENE_TRI_FLAT},
        {"one point", 4, {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, SCENE_TRI_FLAT},
        {"a bow tie whose loops cancel",
         4,
         {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}},
         SCENE_TRI_FLAT},
        {"a loop that crosses itself",
         6,
         {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {1, -1, 0}, {2, 2, 0}, {0, 2, 0}},
         SCENE_TRI_STUCK},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        uint32_t corner[6] = {0, 1, 2, 3, 4, 5}, tri[12];
        size_t count = 99;
        scene_tri_work w = {0};
        scene_tri_result got =
            scene_triangulate(&w, NULL, cases[i].pos, corner, cases[i].n, tri, &count);
        scene_tri_work_free(&w);
        if (got != cases[i].want) {
            fail_msg("%s: result %d, want %d", cases[i].what, (int)got, (int)cases[i].want);
        }
    }
}

/* Out of memory for the work room is a result of its own. */
static void work_room_allocation_is_checked(void **state)
{
    (void)state;
    rast_vec3 pos[4] = {{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {2, 2, 0}};
    uint32_t corner[4] = {0, 1, 2, 3}, tri[6];
    size_t count = 0;
    scene_tri_work w = {0};
    scene_mem mem = {1, 0};
    assert_int_equal(scene_triangulate(&w, &mem, pos, corner, 4, tri, &count), SCENE_TRI_NOMEM);
    assert_int_equal(count, 0);
    scene_tri_work_free(&w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(convex_faces_keep_the_fan),
        cmocka_unit_test(twisted_quad_keeps_the_fan),
        cmocka_unit_test(triangles_are_kept_as_they_are),
        cmocka_unit_test(concave_faces_are_ear_clipped),
        cmocka_unit_test(random_star_shaped_polygons),
        cmocka_unit_test(keyhole_faces),
        cmocka_unit_test(faces_that_cannot_be_cut),
        cmocka_unit_test(work_room_allocation_is_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
