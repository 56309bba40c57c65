/* The z-buffer in the notes' convention (§3.2.4): depth is T's z in
 * [0, ZR], larger is nearer, the buffer starts at 0 and keeps the larger. */
#include "check.h"

#include "pipeline/color.h"
#include "pipeline/depth.h"
#include "pipeline/stages.h"

#include <math.h>
#include <string.h>

static const double ZR = 16777215.0;

static void quantize_rounds_and_clamps(void **state)
{
    (void)state;
    assert_int_equal(rast_depth_quantize(0.0, ZR), 0);
    assert_int_equal(rast_depth_quantize(ZR, ZR), 16777215u);
    assert_int_equal(rast_depth_quantize(ZR + 100, ZR), 16777215u);
    assert_int_equal(rast_depth_quantize(-3.0, ZR), 0);
    assert_int_equal(rast_depth_quantize(NAN, ZR), 0);
    assert_int_equal(rast_depth_quantize(10.49, ZR), 10);
    assert_int_equal(rast_depth_quantize(10.51, ZR), 11);
    /* Halves to even, as lp_build_iround does. */
    assert_int_equal(rast_depth_quantize(2.5, ZR), 2);
    assert_int_equal(rast_depth_quantize(3.5, ZR), 4);
    /* As llvmpipe stores GL's z_w: rint(fl32(fl32(z_w) * (2^24 - 1)))
     * (docs/llvmpipe-facts.md §4), not the rounding of the exact product. */
    assert_int_equal(rast_depth_quantize((double)0.25000006f * ZR, ZR), 4194304u);
    assert_int_equal(rast_depth_quantize((double)0.49999994f * ZR, ZR), 8388606u);
    assert_int_equal(rast_depth_quantize((double)0.50000006f * ZR, ZR), 8388608u);
    assert_int_equal(rast_depth_quantize(0.5 * ZR, ZR), 8388608u);
    /* z_w = 1/3 exactly: fl32(1/3) (2^24 - 1) = 5592405.17. (llvmpipe's own
     * z_w for a vertex at 1/3 has been through float arithmetic first.) */
    assert_int_equal(rast_depth_quantize(ZR / 3, ZR), 5592405u);
    assert_int_equal(rast_depth_quantize(0.9 * ZR, ZR), 15099493u);
    /* A smaller ZR is GL's glDepthRange(0, ZR / (2^24 - 1)): the same rule. */
    assert_int_equal(rast_depth_quantize(7.5, 10), 8);
    /* A 32-bit range. */
    assert_int_equal(rast_depth_quantize(4294967295.0, 4294967295.0), 4294967295u);
    assert_true(rast_depth_range_valid(ZR));
    assert_false(rast_depth_range_valid(0));
    assert_false(rast_depth_range_valid(-1));
    assert_false(rast_depth_range_valid(INFINITY));
    assert_false(rast_depth_range_valid(1e10));
}

static void test_keeps_the_larger(void **state)
{
    (void)state;
    assert_true(rast_depth_test(5, 4));
    assert_false(rast_depth_test(4, 4)); /* GL_GREATER: a tie keeps the first */
    assert_false(rast_depth_test(3, 4));
    assert_int_equal(RAST_DEPTH_CLEAR, 0);
}

typedef struct canvas {
    rast_framebuffer fb;
    rast_raster_target t;
} canvas;

static void canvas_init(canvas *c, int w, int h, bool depth_test)
{
    rast_error err;
    assert_ok(rast_framebuffer_init(&c->fb, w, h, &err));
    memset(&c->t, 0, sizeof c->t);
    c->t.fb = &c->fb;
    c->t.zr = ZR;
    c->t.depth_test = depth_test;
}

static rast_window_vertex wv(double x, double y, double z, rast_color col)
{
    rast_window_vertex v = {x, y, z, 1.0, col};
    return v;
}

static void quad(canvas *c, double z_left, double z_right, rast_color col)
{
    /* A rectangle over the whole 16 x 8 image, depth varying along x. */
    rast_window_vertex a = wv(0, 0, z_left, col), b = wv(16, 0, z_right, col),
                       d = wv(16, 8, z_right, col), e = wv(0, 8, z_left, col);
    const rast_window_vertex *t1[3] = {&a, &b, &d}, *t2[3] = {&a, &d, &e};
    rast_setup_prim p;
    rast_rect all = {0, 0, 16, 8};
    assert_int_equal(rast_setup_triangle(t1, RAST_CULL_NONE, RAST_SHADE_SMOOTH, &p), RAST_SETUP_OK);
    rast_raster_prim(&p, &c->t, all);
    assert_int_equal(rast_setup_triangle(t2, RAST_CULL_NONE, RAST_SHADE_SMOOTH, &p), RAST_SETUP_OK);
    rast_raster_prim(&p, &c->t, all);
}

static void intersecting_planes_nearer_wins(void **state)
{
    (void)state;
    /* Red runs from far on the left to near on the right, green the other
     * way; they cross at x = 8. Whatever the order, the nearer (larger
     * depth) one shows on each side. */
    rast_color red = {1, 0, 0, 1}, green = {0, 1, 0, 1};
    for (int order = 0; order < 2; order++) {
        canvas c;
        canvas_init(&c, 16, 8, true);
        if (order == 0) {
            quad(&c, 0.2 * ZR, 0.8 * ZR, red);
            quad(&c, 0.8 * ZR, 0.2 * ZR, green);
        } else {
            quad(&c, 0.8 * ZR, 0.2 * ZR, green);
            quad(&c, 0.2 * ZR, 0.8 * ZR, red);
        }
        for (int y = 0; y < 8; y++) {
            for (int x = 0; x < 16; x++) {
                const uint8_t *p = c.fb.rgba + 4 * (y * 16 + x);
                if (x < 8) {
                    assert_int_equal(p[1], 255); /* green is nearer on the left */
                    assert_int_equal(p[0], 0);
                } else {
                    assert_int_equal(p[0], 255);
                    assert_int_equal(p[1], 0);
                }
                /* The stored depth is the larger of the two. */
                double zr_ = (x + 0.5) / 16.0, zg = 1 - zr_;
                double want = (0.2 + 0.6 * (zr_ > zg ? zr_ : zg)) * ZR;
                /* Within two units: depth is interpolated in float, as
                 * llvmpipe does (the corner value, the row and the column
                 * term each round to a float, half a unit at most). */
                assert_true(fabs((double)c.fb.depth[y * 16 + x] - want) <= 2.0);
            }
        }
        assert_int_equal(c.t.pixels_tested, 256);
        assert_int_equal(c.t.pixels_written, 128 + 64);
        rast_framebuffer_free(&c.fb);
    }
}

static void a_tie_keeps_the_first(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 16, 8, true);
    quad(&c, 0.5 * ZR, 0.5 * ZR, (rast_color){1, 0, 0, 1});
    quad(&c, 0.5 * ZR, 0.5 * ZR, (rast_color){0, 0, 1, 1});
    assert_int_equal(c.fb.rgba[0], 255);
    assert_int_equal(c.fb.rgba[2], 0);
    rast_framebuffer_free(&c.fb);
}

static void nothing_passes_at_the_far_limit(void **state)
{
    (void)state;
    /* The buffer starts at 0, the far plane; a fragment exactly there is not
     * greater than it (GL: glClearDepth(0), GL_GREATER). */
    canvas c;
    canvas_init(&c, 16, 8, true);
    quad(&c, 0.0, 0.0, (rast_color){1, 1, 1, 1});
    assert_int_equal(c.t.pixels_tested, 128);
    assert_int_equal(c.t.pixels_written, 0);
    rast_framebuffer_free(&c.fb);
}

static void depth_off_always_draws_and_never_writes(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 16, 8, true);
    quad(&c, 0.9 * ZR, 0.9 * ZR, (rast_color){1, 0, 0, 1});
    c.t.depth_test = false;
    quad(&c, 0.1 * ZR, 0.1 * ZR, (rast_color){0, 0, 1, 1}); /* farther, drawn anyway */
    for (int i = 0; i < 128; i++) {
        assert_int_equal(c.fb.rgba[4 * i + 2], 255);
        assert_int_equal(c.fb.depth[i], rast_depth_quantize(0.9 * ZR, ZR));
    }
    rast_framebuffer_free(&c.fb);
}

/* The rounding every stage shares (snapping, depth, colours): the nearest
 * integer, ties to even, for halves, near-halves and large values of both
 * signs, against the FPU's own round-to-nearest-even (nearbyint in the
 * default mode). */
static void round_half_even_everywhere(void **state)
{
    (void)state;
    for (int k = -2000; k <= 2000; k++) {
        double half = (double)k + 0.5;
        assert_true(rast_round_half_even(half) == nearbyint(half));
        assert_true(rast_round_half_even(nextafter(half, 0.0)) == nearbyint(nextafter(half, 0.0)));
        assert_true(rast_round_half_even(nextafter(half, 1e9)) == nearbyint(nextafter(half, 1e9)));
        assert_true(rast_round_half_even((double)k) == (double)k);
    }
    unsigned seed = 7u;
    for (int i = 0; i < 100000; i++) {
        seed = seed * 1103515245u + 12345u;
        double v = ((double)seed / 4294967296.0 - 0.5) * 1e12;
        assert_true(rast_round_half_even(v) == nearbyint(v));
    }
    assert_true(rast_round_half_even(4503599627370495.5) == 4503599627370496.0);
    assert_true(rast_round_half_even(-2.5) == -2.0 && rast_round_half_even(-3.5) == -4.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(round_half_even_everywhere),
        cmocka_unit_test(quantize_rounds_and_clamps),
        cmocka_unit_test(test_keeps_the_larger),
        cmocka_unit_test(intersecting_planes_nearer_wins),
        cmocka_unit_test(a_tie_keeps_the_first),
        cmocka_unit_test(nothing_passes_at_the_far_limit),
        cmocka_unit_test(depth_off_always_draws_and_never_writes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
