/* The divide by w and the viewport matrix T (notes §3.2.4). */
#include "check.h"

#include "pipeline/stages.h"
#include "rast/projection.h"

#include <math.h>
#include <string.h>

static rast_clip_vertex cv(double x, double y, double z, double w)
{
    rast_clip_vertex v = {rast_vec4_make(x, y, z, w), {1, 1, 1, 1}};
    return v;
}

static void ch3_notes_example_divide(void **state)
{
    (void)state;
    /* Notes §3.2.4, n = 2, f = 4: (3, -2, -3) . N = (3, -2, -1, 3). */
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(2, 4, &n));
    rast_vec4 c = rast_vec4_mul_mat4(rast_vec4_make(3, -2, -3, 1), n);
    assert_near(c.x, 3, 1e-15);
    assert_near(c.z, -1, 1e-15);
    assert_near(c.w, 3, 1e-15);
    rast_vec3 cube;
    assert_ok(rast_perspective_divide(c, &cube));
    assert_vec3_near(cube, rast_vec3_make(1, -2.0 / 3.0, -1.0 / 3.0), 1e-15);
    c = rast_vec4_mul_mat4(rast_vec4_make(-2.4, 0.5, -2.6, 1), n);
    assert_ok(rast_perspective_divide(c, &cube));
    assert_vec3_near(cube, rast_vec3_make(-0.923, 0.192, 0.077), 0.0005);
}

static void t_maps_the_cube_onto_the_viewport(void **state)
{
    (void)state;
    const double zr = 16777215.0;
    rast_mat4 t = rast_mat4_viewport(200, 100, zr, 110, 60); /* centre (110, 60) */
    rast_window_vertex w;
    /* The cube's corners: lower left near (-1, -1, +1) and upper right far. */
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(-2, -2, 2, 2), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 10, 1e-12);
    assert_near(w.y, 10, 1e-12);
    assert_near(w.z, zr, 1e-6); /* near -> ZR */
    assert_near(w.oow, 0.5, 0);
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(1, 1, -1, 1), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 210, 1e-12);
    assert_near(w.y, 110, 1e-12); /* y up: +1 is the top */
    assert_near(w.z, 0, 1e-6);    /* far -> 0 */
    /* The centre. */
    assert_ok(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0, 0, 4), {0, 0, 0, 0}}, &t, &w));
    assert_near(w.x, 110, 1e-12);
    assert_near(w.y, 60, 1e-12);
    assert_near(w.z, zr / 2, 1e-6);
}

static void t_is_the_general_matrix(void **state)
{
    (void)state;
    /* The stage multiplies by whatever T is, so a T that is not the notes'
     * plain scale-and-translate is honoured (no shortcut formula). */
    rast_mat4 t = rast_mat4_viewport(100, 100, 1000, 50, 50);
    t.m[1][0] = 10; /* a shear: x' gains 10 y */
    rast_window_vertex w;
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0.5, 0, 1), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 55, 1e-12);
}

static void no_division_by_zero(void **state)
{
    (void)state;
    rast_mat4 t = rast_mat4_viewport(100, 100, 1000, 50, 50);
    rast_window_vertex w = {7, 7, 7, 7, {0, 0, 0, 0}};
    assert_int_equal(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0, 0, 0), {0, 0, 0, 0}}, &t, &w),
        RAST_EDEGENERATE);
    assert_int_equal(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(1, 1, 1, -2), {0, 0, 0, 0}}, &t, &w),
        RAST_EDEGENERATE);
    assert_int_equal(rast_viewport_stage(
                         &(rast_clip_vertex){rast_vec4_make(NAN, 1, 1, 2), {0, 0, 0, 0}}, &t, &w),
                     RAST_EDEGENERATE);
    assert_near(w.x, 7, 0); /* untouched */
    rast_vec3 cube;
    assert_int_equal(rast_perspective_divide(rast_vec4_make(1, 2, 3, 1e-320), &cube),
                     RAST_EDEGENERATE); /* the quotient overflows */
}

static void colour_passes_through(void **state)
{
    (void)state;
    rast_mat4 t = rast_mat4_viewport(8, 8, 1, 4, 4);
    rast_clip_vertex v = cv(0, 0, 0, 2);
    v.color = (rast_color){0.25, 0.5, 0.75, 1};
    rast_window_vertex w;
    assert_ok(rast_viewport_stage(&v, &t, &w));
    assert_near(w.color.g, 0.5, 0);
    assert_near(w.oow, 0.5, 0);
}

/* A clip coordinate for the paired window stage: mostly inside the volume
 * (|c| <= w), now and then on its boundary, outside it, or not finite. */
static double random_clip(rast_test_rng *rng, double w)
{
    switch ((int)rast_test_rng_uniform(rng, 0, 12)) {
    case 0:
        return w; /* on a plane: inside */
    case 1:
        return rast_test_rng_uniform(rng, -3 * w, 3 * w);
    case 2:
        return NAN;
    case 3:
        return -INFINITY;
    default:
        return rast_test_rng_uniform(rng, -w, w);
    }
}

/* A window coordinate near `centre` whose snapped value lies on a tie
 * of the rounding ((k + 1/2) / 256 pixel past a snapped point) or a
 * hair beside one. */
static double near_tie(rast_test_rng *rng, double centre, double reach)
{
    double k = floor(rast_test_rng_uniform(rng, -reach, reach) * 256);
    double off = rast_test_rng_uniform(rng, 0, 4) < 3 ? 0 : rast_test_rng_uniform(rng, -1e-9, 1e-9);
    return centre + (k + 0.5) / 256 + 0.5 + off;
}

/* rast_window_vertices, two vertices at a time, gives the same bits as
 * rast_clip_code and rast_window_vertex_snapped one vertex at a time:
 * vertices inside and outside, not finite, behind the eye, beyond the
 * reach of snapping, and on ties of its rounding, through the notes' T
 * and through matrices whose w is not 1 or whose z overflows. */
static void paired_window_stage_matches_one_by_one(void **state)
{
    (void)state;
    enum { N = 4001, NO_SNAP = -7 }; /* odd: the last vertex goes alone */
    static rast_clip_vertex in[N];
    static rast_window_vertex win[N], win1[N];
    static unsigned code[N], code1[N];
    static int64_t snap[2 * N], snap1[2 * N];
    rast_test_rng rng = rast_test_rng_seed(20261218);
    for (int round = 0; round < 4; round++) {
        /* x' = 1024 x / w + 1024, y' = 512 y / w + 512: with w a power of
         * two, a window coordinate chosen on a tie comes out exactly. */
        rast_mat4 t = rast_mat4_viewport(2048, 1024, 1, 1024, 512);
        if (round == 1) {
            t.m[3][0] = 3e6; /* x beyond the snapping reach of 2^21 pixels */
        } else if (round == 2) {
            t.m[0][3] = 0.25; /* w' = 1 + x / 4: divided, but not where x = 0 */
        } else if (round == 3) {
            t.m[2][2] = t.m[3][2] = 1e308; /* z' overflows for z / w near 1 */
        }
        for (int i = 0; i < N; i++) {
            double w =
                rast_test_rng_uniform(&rng, 0, 8) < 1 ? -1.0 : rast_test_rng_uniform(&rng, 0.1, 9);
            if (i % 3 == 0) {
                w = ldexp(1.0, (int)rast_test_rng_uniform(&rng, 0, 4));
            }
            in[i].clip =
                rast_vec4_make(random_clip(&rng, w), random_clip(&rng, w), random_clip(&rng, w), w);
            if (i % 3 == 0) {
                in[i].clip.x = (near_tie(&rng, 1024, 1000) - 1024) / 1024 * w;
                in[i].clip.y = (near_tie(&rng, 512, 500) - 512) / 512 * w;
            }
            if (i % 7 == 0) {
                in[i].clip.x = 0.0;
            }
            in[i].color = (rast_color){rast_test_rng_uniform(&rng, 0, 1), 0.5, 0.25, 1};
        }
        memset(win, 0, sizeof win);
        memset(win1, 0, sizeof win1);
        memset(snap, 0, sizeof snap);
        memset(snap1, 0, sizeof snap1);
        rast_window_vertices(in, &t, 0, N, code, win, snap, NO_SNAP);
        size_t inside = 0, snapped = 0;
        for (int i = 0; i < N; i++) {
            code1[i] = rast_clip_code(in[i].clip);
            if (code1[i] == 0 && rast_window_vertex_snapped(&in[i], &t, &win1[i], &snap1[2 * i],
                                                            NO_SNAP) != RAST_OK) {
                code1[i] = RAST_CLIP_DEGENERATE;
            }
            inside += code1[i] == 0;
            snapped += code1[i] == 0 && snap1[2 * i] != NO_SNAP;
        }
        assert_memory_equal(code, code1, sizeof code);
        assert_memory_equal(win, win1, sizeof win);
        assert_memory_equal(snap, snap1, sizeof snap);
        /* Both paths taken: pairs wholly inside and pairs that are not. */
        assert_true(inside > N / 4 && inside < N);
        assert_true(round == 1 ? snapped == 0 : snapped == inside);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch3_notes_example_divide),
        cmocka_unit_test(t_maps_the_cube_onto_the_viewport),
        cmocka_unit_test(t_is_the_general_matrix),
        cmocka_unit_test(no_division_by_zero),
        cmocka_unit_test(colour_passes_through),
        cmocka_unit_test(paired_window_stage_matches_one_by_one),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
