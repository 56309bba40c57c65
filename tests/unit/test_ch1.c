/*
 * Chapter 1 of the notes: two-dimensional viewing transformations (§1.1-§1.3),
 * its worked examples and its tutorial answers, checked against rast/viewing2d.h.
 *
 * Every decimal the chapter prints is exact (the true value terminates at the
 * printed digit), so decimals are checked as tightly as fractions, to TOL.
 */
#include "check.h"

#include "rast/mat.h"
#include "rast/viewing2d.h"

#include <math.h>

#define TOL 1e-9

static rast_vec2 map(rast_mat3 m, double x, double y)
{
    rast_vec2 p;
    assert_ok(rast_mat3_apply_point(m, rast_vec2_make(x, y), &p));
    return p;
}

/* The product and the closed form agree, and both equal `expected`. */
static void check_normalisation(rast_rect2 w, rast_rect2 v, rast_mat3 expected)
{
    rast_mat3 product, closed;
    assert_ok(rast_mat3_window_to_viewport(w, v, &product));
    assert_ok(rast_mat3_window_to_viewport_closed(w, v, &closed));
    assert_mat3_near(product, expected, TOL);
    assert_mat3_near(closed, expected, TOL);
}

static void ch1_ex1a(void **state)
{
    (void)state;
    rast_rect2 w = rast_rect2_make(1, 1, 3, 5);
    rast_rect2 v = rast_rect2_unit();
    rast_mat3 tw, s, tv;
    assert_ok(rast_mat3_window_tw(w, &tw));
    assert_ok(rast_mat3_window_scale(w, v, &s));
    assert_ok(rast_mat3_viewport_tv(v, &tv));
    assert_mat3_near(tw, MAT3(1, 0, 0, 0, 1, 0, -1, -1, 1), TOL);
    assert_mat3_near(s, MAT3(0.5, 0, 0, 0, 0.25, 0, 0, 0, 1), TOL);
    assert_mat3_near(tv, rast_mat3_identity(), TOL);
    check_normalisation(w, v, MAT3(0.5, 0, 0, 0, 0.25, 0, -0.5, -0.25, 1));
}

static void ch1_ex1b(void **state)
{
    (void)state;
    rast_rect2 w = rast_rect2_make(1, 1, 3, 5);
    rast_rect2 v = rast_rect2_make(0.2, 0.4, 0.5, 0.9);
    rast_mat3 s, tv;
    assert_ok(rast_mat3_window_scale(w, v, &s));
    assert_ok(rast_mat3_viewport_tv(v, &tv));
    assert_mat3_near(tv, MAT3(1, 0, 0, 0, 1, 0, 0.2, 0.4, 1), TOL);
    assert_mat3_near(s, MAT3(0.15, 0, 0, 0, 0.125, 0, 0, 0, 1), TOL);
    check_normalisation(w, v, MAT3(0.15, 0, 0, 0, 0.125, 0, 0.05, 0.275, 1));
}

/* Example 2's window and viewport are drawn, not written. The printed stages
 * fix the window's lower left (1, 3), the viewport's lower left (0.2, 0.5) and
 * S = diag(0.3, 0.2), but not the sizes: two windows of different size with
 * those ratios must give the same stages, product and image of P. */
static void ch1_ex2(void **state)
{
    (void)state;
    rast_rect2 windows[2] = {rast_rect2_make(1, 3, 3, 5), rast_rect2_make(1, 3, 2, 4)};
    rast_rect2 viewports[2] = {rast_rect2_make(0.2, 0.5, 0.8, 0.9),
                               rast_rect2_make(0.2, 0.5, 0.5, 0.7)};
    for (int i = 0; i < 2; i++) {
        rast_mat3 tw, s, tv;
        assert_ok(rast_mat3_window_tw(windows[i], &tw));
        assert_ok(rast_mat3_window_scale(windows[i], viewports[i], &s));
        assert_ok(rast_mat3_viewport_tv(viewports[i], &tv));
        assert_mat3_near(tw, MAT3(1, 0, 0, 0, 1, 0, -1, -3, 1), TOL);
        assert_mat3_near(s, MAT3(0.3, 0, 0, 0, 0.2, 0, 0, 0, 1), TOL);
        assert_mat3_near(tv, MAT3(1, 0, 0, 0, 1, 0, 0.2, 0.5, 1), TOL);
        assert_mat3_near(rast_mat3_mul(tw, s), MAT3(0.3, 0, 0, 0, 0.2, 0, -0.3, -0.6, 1), TOL);
        rast_mat3 t = MAT3(0.3, 0, 0, 0, 0.2, 0, -0.1, -0.1, 1);
        check_normalisation(windows[i], viewports[i], t);
        assert_vec2_near(map(t, 2.5, 3.5), rast_vec2_make(0.65, 0.6), TOL);
    }
}

static rast_rotated_window ex3_window(int along_x)
{
    rast_rotated_window w = {{{1, 1}, {5, 3}, {4, 5}, {0, 3}}, 0, along_x};
    return w;
}

static void ch1_ex3(void **state)
{
    (void)state;
    const double r5 = sqrt(5.0);
    rast_rotated_window w = ex3_window(1); /* A to the origin, AB along the x axis */
    rast_rotated_window_stages st;
    assert_ok(rast_rotated_window_stages_make(&w, rast_rect2_unit(), &st));
    assert_mat3_near(st.t_w, MAT3(1, 0, 0, 0, 1, 0, -1, -1, 1), TOL);
    assert_mat3_near(st.r, MAT3(2 / r5, -1 / r5, 0, 1 / r5, 2 / r5, 0, 0, 0, 1), TOL);
    assert_mat3_near(rast_mat3_mul(st.t_w, st.r),
                     MAT3(2 / r5, -1 / r5, 0, 1 / r5, 2 / r5, 0, -3 / r5, -1 / r5, 1), TOL);
    /* The displayed scale reads diag(1/√5, 1/√5), a misprint: S_x = 1/|AB|
     * (docs/errata.md#ch1-ex3). */
    assert_mat3_near(st.s, MAT3(1 / (2 * r5), 0, 0, 0, 1 / r5, 0, 0, 0, 1), TOL);
    assert_mat3_near(st.t_v, rast_mat3_identity(), TOL);
    rast_mat3 m;
    assert_ok(rast_mat3_rotated_window_to_viewport(&w, rast_rect2_unit(), &m));
    assert_mat3_near(m, MAT3(0.2, -0.2, 0, 0.1, 0.4, 0, -0.3, -0.2, 1), TOL);
    assert_vec2_near(map(m, 1, 1), rast_vec2_make(0, 0), TOL);
    assert_vec2_near(map(m, 5, 3), rast_vec2_make(1, 0), TOL);
    assert_vec2_near(map(m, 4, 5), rast_vec2_make(1, 1), TOL);
    assert_vec2_near(map(m, 0, 3), rast_vec2_make(0, 1), TOL);
}

static void ch1_tut1a(void **state)
{
    (void)state;
    check_normalisation(rast_rect2_make(2, 3, 4, 7), rast_rect2_unit(),
                        MAT3(0.5, 0, 0, 0, 0.25, 0, -1, -0.75, 1));
}

static void ch1_tut1b(void **state)
{
    (void)state;
    check_normalisation(rast_rect2_make(2, 3, 4, 7), rast_rect2_make(0.1, 0.3, 0.4, 0.5),
                        MAT3(0.15, 0, 0, 0, 0.05, 0, -0.2, 0.15, 1));
}

/* Tutorial 2's window, viewport and point are only in a figure. What can be
 * checked: the printed T is a window-to-viewport matrix (rebuilt from a
 * window and its image under T), and T sends (2.5, 3.5), example 2's labelled
 * point, to the printed (0.6, 0.575). */
static void ch1_tut2(void **state)
{
    (void)state;
    rast_mat3 t = MAT3(0.2, 0, 0, 0, 0.25, 0, 0.1, -0.3, 1);
    rast_rect2 w = rast_rect2_make(1, 3, 3, 5);
    rast_vec2 lo = map(t, w.xmin, w.ymin);
    rast_vec2 hi = map(t, w.xmax, w.ymax);
    check_normalisation(w, rast_rect2_make(lo.x, lo.y, hi.x, hi.y), t);
    assert_vec2_near(map(t, 2.5, 3.5), rast_vec2_make(0.6, 0.575), TOL);
}

static const rast_rect2 tut3_window = {1, 1, 10, 10};
static const rast_rect2 tut3_ndc_viewport = {0.25, 0, 0.75, 0.5};
static const rast_rect2 tut3_ndc_window = {0.25, 0.25, 0.5, 0.5};
static const rast_rect2 tut3_device = {1, 1, 10, 10};

static void ch1_tut3a(void **state)
{
    (void)state;
    check_normalisation(tut3_window, tut3_ndc_viewport,
                        MAT3(1.0 / 18, 0, 0, 0, 1.0 / 18, 0, 7.0 / 36, -1.0 / 18, 1));
}

static void ch1_tut3b(void **state)
{
    (void)state;
    rast_mat3 overall, t1, t2;
    assert_ok(rast_mat3_viewing_complete(tut3_window, tut3_ndc_viewport, tut3_ndc_window,
                                         tut3_device, &overall));
    assert_mat3_near(overall, MAT3(2, 0, 0, 0, 2, 0, -1, -10, 1), TOL);
    /* The complete transformation is the normalisation, then the workstation stage. */
    assert_ok(rast_mat3_window_to_viewport(tut3_window, tut3_ndc_viewport, &t1));
    assert_ok(rast_mat3_window_to_viewport(tut3_ndc_window, tut3_device, &t2));
    assert_mat3_near(rast_mat3_mul(t1, t2), overall, TOL);
}

static void ch1_tut4(void **state)
{
    (void)state;
    rast_rect2 w = rast_rect2_make(0, 0, 4, 3);
    rast_rect2 v = rast_rect2_unit();
    double aw, av;
    assert_ok(rast_rect2_aspect(w, &aw));
    assert_ok(rast_rect2_aspect(v, &av));
    assert_near(aw, 4.0 / 3.0, TOL);
    assert_near(av, 1.0, TOL);
    /* The printed answer has no translation: the subviewport sits at the lower left. */
    rast_rect2 sub;
    assert_ok(rast_rect2_subviewport(w, v, RAST_ALIGN_LOW, RAST_ALIGN_LOW, &sub));
    assert_near(sub.xmin, 0, TOL);
    assert_near(sub.ymin, 0, TOL);
    assert_near(sub.xmax, 1, TOL);
    assert_near(sub.ymax, 0.75, TOL);
    rast_mat3 m;
    assert_ok(rast_mat3_window_to_subviewport(w, v, RAST_ALIGN_LOW, RAST_ALIGN_LOW, &m));
    assert_mat3_near(m, MAT3(0.25, 0, 0, 0, 0.25, 0, 0, 0, 1), TOL);
    double sub_aspect;
    assert_ok(rast_rect2_aspect(sub, &sub_aspect));
    assert_near(sub_aspect, aw, TOL);
}

static void ch1_tut5(void **state)
{
    (void)state;
    rast_mat3 m;
    assert_ok(rast_mat3_workstation(rast_rect2_make(0, 0, 199, 639), &m));
    assert_mat3_near(m, MAT3(199, 0, 0, 0, 639, 0, 0, 0, 1), TOL);
}

static void ch1_tut6(void **state)
{
    (void)state;
    rast_circle2 w = {1, 1, 5};
    rast_circle2 v = {0.5, 0.5, 0.5};
    rast_mat3 m;
    assert_ok(rast_mat3_circle_window_to_viewport(w, v, &m));
    assert_mat3_near(m, MAT3(0.1, 0, 0, 0, 0.1, 0, 0.4, 0.4, 1), TOL);
    /* The centre and a point of the rim land on the viewport circle's. */
    assert_vec2_near(map(m, 1, 1), rast_vec2_make(0.5, 0.5), TOL);
    assert_vec2_near(map(m, 4, 5), rast_vec2_make(0.8, 0.9), TOL); /* 3-4-5: on the rim */
}

static void ch1_tut7(void **state)
{
    (void)state;
    rast_rotated_window w = {{{0, 5}, {2, 7}, {0, 9}, {-2, 7}}, 0, 1};
    rast_mat3 m;
    assert_ok(rast_mat3_rotated_window_to_viewport(&w, rast_rect2_unit(), &m));
    assert_mat3_near(m, MAT3(0.25, -0.25, 0, 0.25, 0.25, 0, -1.25, -1.25, 1), TOL);
    assert_vec2_near(map(m, 0, 5), rast_vec2_make(0, 0), TOL);
    assert_vec2_near(map(m, 2, 7), rast_vec2_make(1, 0), TOL);
    assert_vec2_near(map(m, 0, 9), rast_vec2_make(1, 1), TOL);
    assert_vec2_near(map(m, -2, 7), rast_vec2_make(0, 1), TOL);
}

static void ch1_tut8(void **state)
{
    (void)state;
    /* A goes to the lower left and AD (A's neighbour corner[3]) along the x axis. */
    rast_rotated_window w = {{{1, 3}, {3, 5}, {6, 2}, {4, 0}}, 0, 3};
    rast_mat3 m;
    assert_ok(rast_mat3_rotated_window_to_viewport(&w, rast_rect2_make(5, 5, 10, 10), &m));
    assert_mat3_near(m, MAT3(5.0 / 6, 5.0 / 4, 0, -5.0 / 6, 5.0 / 4, 0, 20.0 / 3, 0, 1), TOL);
    rast_vec2 a = map(m, 1, 3), b = map(m, 3, 5), c = map(m, 6, 2), d = map(m, 4, 0);
    assert_vec2_near(a, rast_vec2_make(5, 5), TOL);
    assert_vec2_near(c, rast_vec2_make(10, 10), TOL);
    assert_vec2_near(d, rast_vec2_make(10, 5), TOL);
    assert_vec2_near(b, rast_vec2_make(5, 10), TOL);
    assert_near(d.y - a.y, 0, TOL); /* AD and BC horizontal */
    assert_near(c.y - b.y, 0, TOL);
}

/* §1.2: the closed form equals T_w . S . T_v for any window and viewport. */
static void ch1_closed_form_equals_product(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(102);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double x0 = rast_test_rng_uniform(&rng, -50, 50);
        double y0 = rast_test_rng_uniform(&rng, -50, 50);
        rast_rect2 w = rast_rect2_make(x0, y0, x0 + rast_test_rng_uniform(&rng, 0.01, 40),
                                       y0 + rast_test_rng_uniform(&rng, 0.01, 40));
        double u0 = rast_test_rng_uniform(&rng, 0, 1);
        double v0 = rast_test_rng_uniform(&rng, 0, 1);
        rast_rect2 v = rast_rect2_make(u0, v0, u0 + rast_test_rng_uniform(&rng, 0.01, 1),
                                       v0 + rast_test_rng_uniform(&rng, 0.01, 1));
        rast_mat3 product, closed;
        assert_ok(rast_mat3_window_to_viewport(w, v, &product));
        assert_ok(rast_mat3_window_to_viewport_closed(w, v, &closed));
        assert_mat3_near(closed, product,
                         1e-9 * (1 + fabs(product.m[2][0]) + fabs(product.m[2][1])));
        /* and it does its job: the corners go to the corners */
        assert_vec2_near(map(product, w.xmin, w.ymin), rast_vec2_make(v.xmin, v.ymin), 1e-9);
        assert_vec2_near(map(closed, w.xmax, w.ymax), rast_vec2_make(v.xmax, v.ymax), 1e-9);
    }
}

static void ch1_degenerate_window(void **state)
{
    (void)state;
    const rast_rect2 bad[] = {
        {1, 1, 1, 5},   /* zero width */
        {1, 1, 3, 1},   /* zero height */
        {3, 1, 1, 5},   /* xmax < xmin */
        {NAN, 1, 3, 5}, /* not a number */
        {1, 1, INFINITY, 5},
    };
    const rast_mat3 sentinel = MAT3(7, 7, 7, 7, 7, 7, 7, 7, 7);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        rast_mat3 m = sentinel;
        double a = 7, sx = 7, sy = 7;
        rast_rect2 sub = {7, 7, 7, 7};
        assert_int_equal(rast_mat3_window_tw(bad[i], &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_window_scale(bad[i], rast_rect2_unit(), &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_viewport_tv(bad[i], &m), RAST_EDEGENERATE);
        assert_int_equal(rast_rect2_scale_factors(rast_rect2_unit(), bad[i], &sx, &sy),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_window_to_viewport(bad[i], rast_rect2_unit(), &m),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_window_to_viewport(rast_rect2_unit(), bad[i], &m),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_window_to_viewport_closed(bad[i], rast_rect2_unit(), &m),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_rect2_aspect(bad[i], &a), RAST_EDEGENERATE);
        assert_int_equal(rast_rect2_subviewport(bad[i], rast_rect2_unit(), 0, 0, &sub),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_workstation(bad[i], &m), RAST_EDEGENERATE);
        assert_mat3_near(m, sentinel, 0);
        assert_near(a + sx + sy, 21, 0);
        assert_near(sub.xmin, 7, 0);
    }
}

static void ch1_degenerate_circle(void **state)
{
    (void)state;
    const rast_circle2 good = {1, 1, 5};
    const rast_circle2 bad[] = {{1, 1, 0}, {1, 1, -5}, {1, 1, NAN}, {NAN, 1, 5}, {1, 1, INFINITY}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        rast_mat3 m = rast_mat3_identity();
        assert_int_equal(rast_mat3_circle_window_to_viewport(bad[i], good, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_circle_window_to_viewport(good, bad[i], &m), RAST_EDEGENERATE);
        assert_mat3_near(m, rast_mat3_identity(), 0);
    }
}

static void ch1_degenerate_rotated_window(void **state)
{
    (void)state;
    rast_mat3 m = rast_mat3_identity();
    rast_rotated_window w = ex3_window(1);
    assert_ok(rast_rotated_window_check(&w));
    /* a parallelogram that is not a rectangle */
    rast_rotated_window skew = {{{0, 0}, {4, 0}, {5, 2}, {1, 2}}, 0, 1};
    assert_int_equal(rast_rotated_window_check(&skew), RAST_EDEGENERATE);
    /* a right angle at A but C not closing the rectangle */
    rast_rotated_window kite = {{{0, 0}, {4, 0}, {4, 3}, {0, 2}}, 0, 1};
    assert_int_equal(rast_rotated_window_check(&kite), RAST_EDEGENERATE);
    /* all four corners in one point; a NaN corner */
    rast_rotated_window point = {{{1, 1}, {1, 1}, {1, 1}, {1, 1}}, 0, 1};
    assert_int_equal(rast_rotated_window_check(&point), RAST_EDEGENERATE);
    rast_rotated_window nan = ex3_window(1);
    nan.corner[2].y = NAN;
    assert_int_equal(rast_rotated_window_check(&nan), RAST_EDEGENERATE);
    /* off by much less than the tolerance is still a rectangle */
    rast_rotated_window near = ex3_window(1);
    near.corner[2].x += 1e-12;
    assert_ok(rast_rotated_window_check(&near));
    /* along_x must be a neighbour of lower_left; indices in 0..3 */
    const int bad_idx[][2] = {{0, 2}, {0, 0}, {-1, 0}, {4, 1}, {1, 5}};
    for (size_t i = 0; i < sizeof bad_idx / sizeof bad_idx[0]; i++) {
        w.lower_left = bad_idx[i][0];
        w.along_x = bad_idx[i][1];
        assert_int_equal(rast_rotated_window_check(&w), RAST_EINVAL);
    }
    w = ex3_window(1);
    assert_int_equal(rast_mat3_rotated_window_to_viewport(&skew, rast_rect2_unit(), &m),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_mat3_rotated_window_to_viewport(&w, rast_rect2_make(0, 0, 0, 1), &m),
                     RAST_EDEGENERATE);
    assert_mat3_near(m, rast_mat3_identity(), 0);
    assert_int_equal(rast_mat3_rotate2_onto_x(rast_vec2_make(0, 0), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat3_rotate2_onto_x(rast_vec2_make(NAN, 1), &m), RAST_EDEGENERATE);
}

/* Example 3's rectangle with A at the lower left and AD along the x axis: B is
 * clockwise of D, so the map mirrors (S_y < 0) and still fills the viewport. */
static void ch1_ex3_other_edge_mirrors(void **state)
{
    (void)state;
    rast_rotated_window w = ex3_window(3);
    rast_rotated_window_stages st;
    assert_ok(rast_rotated_window_stages_make(&w, rast_rect2_unit(), &st));
    assert_true(st.s.m[1][1] < 0);
    rast_mat3 m;
    assert_ok(rast_mat3_rotated_window_to_viewport(&w, rast_rect2_unit(), &m));
    assert_true(rast_mat3_det(m) < 0);
    assert_vec2_near(map(m, 1, 1), rast_vec2_make(0, 0), TOL);
    assert_vec2_near(map(m, 0, 3), rast_vec2_make(1, 0), TOL);
    assert_vec2_near(map(m, 4, 5), rast_vec2_make(1, 1), TOL);
    assert_vec2_near(map(m, 5, 3), rast_vec2_make(0, 1), TOL);
    /* Starting from another corner works too: C to the lower left, CD along x. */
    rast_rotated_window from_c = {{{1, 1}, {5, 3}, {4, 5}, {0, 3}}, 2, 3};
    assert_ok(rast_mat3_rotated_window_to_viewport(&from_c, rast_rect2_unit(), &m));
    assert_vec2_near(map(m, 4, 5), rast_vec2_make(0, 0), TOL);
    assert_vec2_near(map(m, 0, 3), rast_vec2_make(1, 0), TOL);
    assert_vec2_near(map(m, 1, 1), rast_vec2_make(1, 1), TOL);
}

static void ch1_subviewport_placement(void **state)
{
    (void)state;
    rast_rect2 tall = rast_rect2_make(0, 0, 1, 4); /* a = 1/4: fills the height */
    rast_rect2 v = rast_rect2_make(2, 2, 4, 4);
    rast_rect2 sub;
    assert_ok(rast_rect2_subviewport(tall, v, RAST_ALIGN_CENTRE, RAST_ALIGN_CENTRE, &sub));
    assert_near(sub.xmin, 2.75, TOL);
    assert_near(sub.xmax, 3.25, TOL);
    assert_near(sub.ymin, 2, TOL);
    assert_near(sub.ymax, 4, TOL);
    assert_ok(rast_rect2_subviewport(tall, v, RAST_ALIGN_HIGH, RAST_ALIGN_LOW, &sub));
    assert_near(sub.xmin, 3.5, TOL);
    assert_near(sub.xmax, 4, TOL);
    /* Tutorial 4 centred instead of anchored: the same scale, shifted up by 0.125. */
    rast_mat3 m;
    assert_ok(rast_mat3_window_to_subviewport(rast_rect2_make(0, 0, 4, 3), rast_rect2_unit(),
                                              RAST_ALIGN_CENTRE, RAST_ALIGN_CENTRE, &m));
    assert_mat3_near(m, MAT3(0.25, 0, 0, 0, 0.25, 0, 0, 0.125, 1), TOL);
    /* Equal aspects: the subviewport is the viewport. */
    assert_ok(rast_rect2_subviewport(rast_rect2_make(0, 0, 2, 2), v, 0, 0, &sub));
    assert_near(sub.xmin + sub.ymin + sub.xmax + sub.ymax, 12, 0);
    assert_int_equal(rast_rect2_subviewport(tall, v, -0.1, 0, &sub), RAST_EINVAL);
    assert_int_equal(rast_rect2_subviewport(tall, v, 0, NAN, &sub), RAST_EINVAL);
    assert_int_equal(rast_rect2_subviewport(tall, v, 1.5, 0, &sub), RAST_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch1_ex1a),
        cmocka_unit_test(ch1_ex1b),
        cmocka_unit_test(ch1_ex2),
        cmocka_unit_test(ch1_ex3),
        cmocka_unit_test(ch1_tut1a),
        cmocka_unit_test(ch1_tut1b),
        cmocka_unit_test(ch1_tut2),
        cmocka_unit_test(ch1_tut3a),
        cmocka_unit_test(ch1_tut3b),
        cmocka_unit_test(ch1_tut4),
        cmocka_unit_test(ch1_tut5),
        cmocka_unit_test(ch1_tut6),
        cmocka_unit_test(ch1_tut7),
        cmocka_unit_test(ch1_tut8),
        cmocka_unit_test(ch1_closed_form_equals_product),
        cmocka_unit_test(ch1_degenerate_window),
        cmocka_unit_test(ch1_degenerate_circle),
        cmocka_unit_test(ch1_degenerate_rotated_window),
        cmocka_unit_test(ch1_ex3_other_edge_mirrors),
        cmocka_unit_test(ch1_subviewport_placement),
    };
    return cmocka_run_group_tests_name("ch1", tests, NULL, NULL);
}
