/* The clipper (notes §3.2.4): the six planes -w <= x, y, z <= w, Mesa's
 * Sutherland-Hodgman order and its watertight intersections. */
#include "check.h"

#include "pipeline/stages.h"
#include "rast/projection.h"

#include <math.h>
#include <string.h>

static rast_clip_vertex cv(double x, double y, double z, double w)
{
    rast_clip_vertex v;
    v.clip = rast_vec4_make(x, y, z, w);
    v.color = (rast_color){0.5, 0.25, 1.0, 1.0};
    return v;
}

static rast_clip_vertex cvc(double x, double y, double z, double w, double r)
{
    rast_clip_vertex v = cv(x, y, z, w);
    v.color.r = r;
    return v;
}

static bool inside_all(rast_vec4 c, double tol)
{
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        if (rast_clip_distance(c, (rast_clip_plane)p) < -tol) {
            return false;
        }
    }
    return c.w > 0;
}

static void codes_name_each_plane(void **state)
{
    (void)state;
    assert_int_equal(rast_clip_code(rast_vec4_make(0, 0, 0, 1)), 0);
    assert_int_equal(rast_clip_code(rast_vec4_make(2, 0, 0, 1)), 1u << RAST_PLANE_RIGHT);
    assert_int_equal(rast_clip_code(rast_vec4_make(-2, 0, 0, 1)), 1u << RAST_PLANE_LEFT);
    assert_int_equal(rast_clip_code(rast_vec4_make(0, 2, 0, 1)), 1u << RAST_PLANE_TOP);
    assert_int_equal(rast_clip_code(rast_vec4_make(0, -2, 0, 1)), 1u << RAST_PLANE_BOTTOM);
    /* N puts the near plane at z' = +w, the far plane at z' = -w. */
    assert_int_equal(rast_clip_code(rast_vec4_make(0, 0, 2, 1)), 1u << RAST_PLANE_NEAR);
    assert_int_equal(rast_clip_code(rast_vec4_make(0, 0, -2, 1)), 1u << RAST_PLANE_FAR);
    /* The boundary is inside. */
    assert_int_equal(rast_clip_code(rast_vec4_make(1, -1, 1, 1)), 0);
    assert_int_equal(rast_clip_code(rast_vec4_make(-3, 3, -3, 3)), 0);
}

static void codes_behind_the_eye_and_degenerate(void **state)
{
    (void)state;
    /* w < 0 always fails a plane of each pair. */
    unsigned c = rast_clip_code(rast_vec4_make(0, 0, 0, -1));
    assert_true((c & 3u) != 0 && (c & 12u) != 0 && (c & 48u) != 0);
    /* The clip-space origin passes every plane test but cannot be divided. */
    assert_int_equal(rast_clip_code(rast_vec4_make(0, 0, 0, 0)), RAST_CLIP_DEGENERATE);
    assert_true(rast_clip_code(rast_vec4_make(NAN, 0, 0, 1)) & RAST_CLIP_DEGENERATE);
    assert_true(rast_clip_code(rast_vec4_make(0, INFINITY, 0, 1)) & RAST_CLIP_DEGENERATE);
    assert_true(rast_clip_code(rast_vec4_make(0, 0, NAN, 1)) & RAST_CLIP_DEGENERATE);
    assert_true(rast_clip_code(rast_vec4_make(0, 0, 0, INFINITY)) & RAST_CLIP_DEGENERATE);
    assert_true(rast_clip_code(rast_vec4_make(0, 0, 0, NAN)) & RAST_CLIP_DEGENERATE);
    /* The eye itself: eye (0, 0, 0) . N = (0, 0, 2fn/(f-n), 0), outside near. */
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1, 10, &n));
    rast_vec4 eye = rast_vec4_mul_mat4(rast_vec4_make(0, 0, 0, 1), n);
    assert_true(rast_clip_code(eye) & (1u << RAST_PLANE_NEAR));
}

static void plane_names_for_the_trace(void **state)
{
    (void)state;
    assert_string_equal(rast_clip_plane_name(RAST_PLANE_LEFT), "left (x < -w)");
    assert_string_equal(rast_clip_plane_name(RAST_PLANE_NEAR), "near (z > w)");
    assert_string_equal(rast_clip_plane_name(RAST_PLANE_FAR), "far (z < -w)");
}

/* A triangle with one corner across plane p becomes a quadrilateral whose
 * two new corners lie on p. */
static void each_plane_cuts_one_corner(void **state)
{
    (void)state;
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        /* Push vertex 0 out through plane p. */
        double out[6][3] = {{3, 0, 0}, {-3, 0, 0}, {0, 3, 0}, {0, -3, 0}, {0, 0, -3}, {0, 0, 3}};
        rast_clip_vertex in[3] = {cv(out[p][0], out[p][1], out[p][2], 1), cv(0.2, 0.1, 0.1, 1),
                                  cv(-0.1, 0.3, -0.2, 1)};
        unsigned code = rast_clip_code(in[0].clip);
        assert_int_equal(code, 1u << p);
        rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
        size_t n = rast_clip_polygon(in, code, poly);
        assert_int_equal(n, 4);
        int on_plane = 0;
        for (size_t i = 0; i < n; i++) {
            assert_true(inside_all(poly[i].clip, 1e-12));
            if (fabs(rast_clip_distance(poly[i].clip, (rast_clip_plane)p)) < 1e-12) {
                on_plane++;
            }
        }
        assert_int_equal(on_plane, 2);
    }
}

static void all_six_planes_at_once(void **state)
{
    (void)state;
    /* A huge triangle in the plane x + y + z = 0, around the centre of the
     * cube: it crosses every plane, and what is left is the cube's
     * hexagonal cross-section. */
    rast_clip_vertex in[3] = {cv(30, -10, -20, 1), cv(-20, 30, -10, 1), cv(-10, -20, 30, 1)};
    unsigned any = 0;
    for (int i = 0; i < 3; i++) {
        any |= rast_clip_code(in[i].clip);
    }
    assert_int_equal(any, RAST_CLIP_PLANES_MASK);
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    size_t n = rast_clip_polygon(in, any, poly);
    assert_int_equal(n, 6);
    for (size_t i = 0; i < n; i++) {
        assert_true(inside_all(poly[i].clip, 1e-9));
        /* Each corner of the hexagon is the middle of a cube edge: one
         * coordinate 0, the others +1 and -1. */
        double m = fabs(poly[i].clip.x) + fabs(poly[i].clip.y) + fabs(poly[i].clip.z);
        assert_near(m, 2.0, 1e-12);
    }
    /* Same winding as the input: the normal of the fan keeps its sign. */
    rast_vec3 a = {poly[0].clip.x, poly[0].clip.y, poly[0].clip.z};
    rast_vec3 b = {poly[1].clip.x, poly[1].clip.y, poly[1].clip.z};
    rast_vec3 c = {poly[2].clip.x, poly[2].clip.y, poly[2].clip.z};
    rast_vec3 nin =
        rast_vec3_cross(rast_vec3_sub(rast_vec3_make(50, -20, 20), rast_vec3_make(-40, -30, -35)),
                        rast_vec3_sub(rast_vec3_make(-10, 60, 5), rast_vec3_make(-40, -30, -35)));
    rast_vec3 nout = rast_vec3_cross(rast_vec3_sub(b, a), rast_vec3_sub(c, a));
    assert_true(rast_vec3_dot(nin, nout) > 0);
}

static void wholly_outside_or_inside(void **state)
{
    (void)state;
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    /* Inside: unchanged, in order. */
    rast_clip_vertex in[3] = {cv(0, 0, 0, 1), cv(1, 0, 0, 1), cv(0, 1, 0, 1)};
    assert_int_equal(rast_clip_polygon(in, 0, poly), 3);
    assert_memory_equal(poly, in, sizeof in);
    /* Beyond the right plane: nothing. */
    rast_clip_vertex right[3] = {cv(2, 0, 0, 1), cv(3, 0, 0, 1), cv(2, 1, 0, 1)};
    assert_int_equal(rast_clip_polygon(right, 1u << RAST_PLANE_RIGHT, poly), 0);
}

static void triangle_behind_the_eye(void **state)
{
    (void)state;
    /* Eye z = +1, +2, +3 (behind the camera looking down -z) through N. */
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1, 10, &n));
    rast_clip_vertex in[3];
    double pts[3][3] = {{0, 0, 1}, {1, 0, 2}, {0, 1, 3}};
    unsigned all = ~0u, any = 0;
    for (int i = 0; i < 3; i++) {
        in[i].clip = rast_vec4_mul_mat4(rast_vec4_make(pts[i][0], pts[i][1], pts[i][2], 1), n);
        in[i].color = (rast_color){1, 1, 1, 1};
        assert_true(in[i].clip.w < 0);
        unsigned code = rast_clip_code(in[i].clip);
        all &= code;
        any |= code;
    }
    /* Trivially rejected: all three fail the near plane. */
    assert_true(all & (1u << RAST_PLANE_NEAR));
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    assert_int_equal(rast_clip_polygon(in, any, poly), 0);
}

static void vertex_at_w_zero(void **state)
{
    (void)state;
    /* One vertex in the eye's plane z = 0 (w = 0), two in front. */
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1, 10, &n));
    double pts[3][3] = {{0.5, 0.5, 0}, {-0.5, 0, -5}, {0.5, -0.5, -5}};
    rast_clip_vertex in[3];
    unsigned any = 0;
    for (int i = 0; i < 3; i++) {
        in[i].clip = rast_vec4_mul_mat4(rast_vec4_make(pts[i][0], pts[i][1], pts[i][2], 1), n);
        in[i].color = (rast_color){1, 0, 0, 1};
        any |= rast_clip_code(in[i].clip);
    }
    assert_true(in[0].clip.w == 0.0);
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    size_t k = rast_clip_polygon(in, any, poly);
    assert_true(k >= 3);
    rast_mat4 t = rast_mat4_viewport(64, 64, 16777215.0, 32, 32);
    for (size_t i = 0; i < k; i++) {
        assert_true(poly[i].clip.w > 0);
        rast_window_vertex wv;
        assert_ok(rast_viewport_stage(&poly[i], &t, &wv));
        assert_true(isfinite(wv.x) && isfinite(wv.y) && isfinite(wv.z) && isfinite(wv.oow));
    }
    /* And the divide itself refuses w = 0 rather than making infinities. */
    rast_window_vertex wv;
    assert_int_equal(rast_viewport_stage(&in[0], &t, &wv), RAST_EDEGENERATE);
}

/* Find the polygon vertex lying on the segment a-b strictly between them. */
static const rast_clip_vertex *on_edge(const rast_clip_vertex *poly, size_t n, rast_vec4 a,
                                       rast_vec4 b)
{
    for (size_t i = 0; i < n; i++) {
        rast_vec4 p = poly[i].clip;
        double t = (fabs(b.x - a.x) > fabs(b.w - a.w)) ? (p.x - a.x) / (b.x - a.x)
                                                       : (p.w - a.w) / (b.w - a.w);
        if (!(t > 1e-9 && t < 1 - 1e-9)) {
            continue;
        }
        if (fabs(a.x + t * (b.x - a.x) - p.x) < 1e-9 && fabs(a.y + t * (b.y - a.y) - p.y) < 1e-9 &&
            fabs(a.z + t * (b.z - a.z) - p.z) < 1e-9 && fabs(a.w + t * (b.w - a.w) - p.w) < 1e-9) {
            return &poly[i];
        }
    }
    return NULL;
}

static void shared_edge_is_watertight(void **state)
{
    (void)state;
    /* Triangles ABC and BAD share the edge AB, which crosses the right and
     * the near planes. Each clips the edge walking it the other way round;
     * the new vertices must be bit-identical. */
    rast_test_rng rng = rast_test_rng_seed(502);
    for (int iter = 0; iter < 200; iter++) {
        rast_clip_vertex A =
            cvc(rast_test_rng_uniform(&rng, -0.5, 0.5), rast_test_rng_uniform(&rng, -0.5, 0.5),
                rast_test_rng_uniform(&rng, -0.5, 0.5), 1.0, 0.1);
        rast_clip_vertex B =
            cvc(rast_test_rng_uniform(&rng, 1.5, 4.0), rast_test_rng_uniform(&rng, -0.5, 0.5),
                rast_test_rng_uniform(&rng, 1.5, 3.0), rast_test_rng_uniform(&rng, 0.5, 1.2), 0.9);
        rast_clip_vertex C = cv(rast_test_rng_uniform(&rng, -0.5, 0.5), 0.9, 0.0, 1.0);
        rast_clip_vertex D = cv(rast_test_rng_uniform(&rng, -0.5, 0.5), -0.9, 0.0, 1.0);
        rast_clip_vertex t1[3] = {A, B, C}, t2[3] = {B, A, D};
        unsigned m1 = 0, m2 = 0;
        for (int i = 0; i < 3; i++) {
            m1 |= rast_clip_code(t1[i].clip);
            m2 |= rast_clip_code(t2[i].clip);
        }
        rast_clip_vertex p1[RAST_CLIP_MAX_VERTICES], p2[RAST_CLIP_MAX_VERTICES];
        size_t n1 = rast_clip_polygon(t1, m1, p1), n2 = rast_clip_polygon(t2, m2, p2);
        assert_true(n1 >= 3 && n2 >= 3);
        const rast_clip_vertex *e1 = on_edge(p1, n1, A.clip, B.clip);
        const rast_clip_vertex *e2 = on_edge(p2, n2, A.clip, B.clip);
        assert_non_null(e1);
        assert_non_null(e2);
        assert_memory_equal(&e1->clip, &e2->clip, sizeof e1->clip);
        assert_memory_equal(&e1->color, &e2->color, sizeof e1->color);
    }
}

static void colours_interpolate_in_clip_space(void **state)
{
    (void)state;
    /* Edge from (0, 0, 0, 1) red 0 to (3, 0, 0, 1) red 1 meets x = w at
     * t = 1/3: red 1/3 there. */
    rast_clip_vertex in[3] = {cvc(0, 0, 0, 1, 0.0), cvc(3, 0, 0, 1, 1.0), cvc(0, 0.5, 0, 1, 0.0)};
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    size_t n = rast_clip_polygon(in, 1u << RAST_PLANE_RIGHT, poly);
    assert_int_equal(n, 4);
    const rast_clip_vertex *v = on_edge(poly, n, in[0].clip, in[1].clip);
    assert_non_null(v);
    assert_near(v->clip.x, 1.0, 1e-15);
    assert_near(v->color.r, 1.0 / 3.0, 1e-15);
}

static void segments(void **state)
{
    (void)state;
    rast_clip_vertex out[2];
    /* Crossing the right plane: the outside end moves onto x = w. */
    rast_clip_vertex a = cvc(0, 0, 0, 1, 0), b = cvc(3, 0, 0, 1, 1);
    assert_true(rast_clip_segment(&a, &b, rast_clip_code(a.clip), rast_clip_code(b.clip), out));
    assert_memory_equal(&out[0], &a, sizeof a);
    assert_near(out[1].clip.x, 1.0, 1e-15);
    assert_near(out[1].color.r, 1.0 / 3.0, 1e-15);
    /* Both ends beyond the same plane: nothing. */
    rast_clip_vertex c = cv(2, 0, 0, 1), d = cv(5, 1, 0, 1);
    assert_false(rast_clip_segment(&c, &d, rast_clip_code(c.clip), rast_clip_code(d.clip), out));
    /* Outside two different planes and missing the volume: nothing. */
    rast_clip_vertex e = cv(-3, 0.9, 0, 1), f = cv(0.9, 3, 0, 1);
    assert_false(rast_clip_segment(&e, &f, rast_clip_code(e.clip), rast_clip_code(f.clip), out));
    /* Through the volume from left to right: both ends cut. */
    rast_clip_vertex g = cv(-3, 0, 0, 1), h = cv(3, 0, 0, 1);
    assert_true(rast_clip_segment(&g, &h, rast_clip_code(g.clip), rast_clip_code(h.clip), out));
    assert_near(out[0].clip.x, -1.0, 1e-15);
    assert_near(out[1].clip.x, 1.0, 1e-15);
    /* A non-finite end: dropped. */
    rast_clip_vertex bad = cv(NAN, 0, 0, 1);
    assert_false(
        rast_clip_segment(&a, &bad, rast_clip_code(a.clip), rast_clip_code(bad.clip), out));
}

static void nan_triangle_is_dropped(void **state)
{
    (void)state;
    rast_clip_vertex in[3] = {cv(0, 0, 0, 1), cv(NAN, 0, 0, 1), cv(0, 1, 0, 1)};
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    assert_int_equal(rast_clip_polygon(in, RAST_CLIP_PLANES_MASK, poly), 0);
}

/* The trace's one-plane passes, in plane order, give the clipper's polygon
 * bit for bit, and each new vertex lies at its t along the edge it names. */
static void plane_by_plane_is_the_clipper(void **state)
{
    (void)state;
    unsigned seed = 12345u;
    for (int trial = 0; trial < 2000; trial++) {
        rast_clip_vertex in[3];
        for (int i = 0; i < 3; i++) {
            double c[4];
            for (int k = 0; k < 4; k++) {
                seed = seed * 1103515245u + 12345u;
                c[k] = ((double)(seed >> 8) / (double)(1u << 24)) * 6.0 - 3.0;
            }
            in[i] = cvc(c[0], c[1], c[2], c[3] + 2.0, (double)i / 2.0);
        }
        unsigned planes =
            rast_clip_code(in[0].clip) | rast_clip_code(in[1].clip) | rast_clip_code(in[2].clip);
        planes &= RAST_CLIP_PLANES_MASK;
        rast_clip_vertex whole[RAST_CLIP_MAX_VERTICES];
        size_t n = rast_clip_polygon(in, planes, whole);

        rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES], next[RAST_CLIP_MAX_VERTICES];
        rast_clip_origin origin[RAST_CLIP_MAX_VERTICES];
        memcpy(poly, in, sizeof in);
        size_t m = 3;
        for (int p = 0; p < RAST_PLANE_COUNT && m >= 3; p++) {
            if ((planes & (1u << p)) == 0) {
                continue;
            }
            size_t k = rast_clip_polygon_plane((rast_clip_plane)p, poly, m, next, origin);
            for (size_t j = 0; j < k; j++) {
                const rast_clip_vertex *a = &poly[origin[j].from],
                                       *b = &poly[(origin[j].from + 1) % m];
                double t = origin[j].t < 0.0 ? 0.0 : origin[j].t;
                assert_near(next[j].clip.x, a->clip.x + t * (b->clip.x - a->clip.x), 1e-9);
                assert_near(next[j].clip.w, a->clip.w + t * (b->clip.w - a->clip.w), 1e-9);
            }
            memcpy(poly, next, k * sizeof *next);
            m = k;
        }
        if (m < 3) {
            m = 0;
        }
        assert_int_equal(m, n);
        assert_memory_equal(poly, whole, n * sizeof *whole);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(codes_name_each_plane),
        cmocka_unit_test(codes_behind_the_eye_and_degenerate),
        cmocka_unit_test(plane_names_for_the_trace),
        cmocka_unit_test(each_plane_cuts_one_corner),
        cmocka_unit_test(all_six_planes_at_once),
        cmocka_unit_test(wholly_outside_or_inside),
        cmocka_unit_test(triangle_behind_the_eye),
        cmocka_unit_test(vertex_at_w_zero),
        cmocka_unit_test(shared_edge_is_watertight),
        cmocka_unit_test(colours_interpolate_in_clip_space),
        cmocka_unit_test(segments),
        cmocka_unit_test(nan_triangle_is_dropped),
        cmocka_unit_test(plane_by_plane_is_the_clipper),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
