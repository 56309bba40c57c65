/* Chapter 6 of the notes: rotation by quaternions, and slerp. One case per
 * worked example and tutorial answer, checked to the printed precision (half
 * a unit of the last printed digit; exact answers to 1e-12). */
#include "check.h"

#include "rast/quaternion.h"

#include <math.h>

#define EXACT 1e-12

static rast_vec3 V(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

static rast_quat axis_angle(rast_vec3 axis, double degrees)
{
    rast_quat q = {NAN, NAN, NAN, NAN};
    assert_ok(rast_quat_from_axis_angle(axis, degrees, &q));
    return q;
}

static rast_vec3 rotate(rast_quat q, rast_vec3 p)
{
    rast_vec3 r = {NAN, NAN, NAN};
    assert_ok(rast_quat_rotate_point(q, p, &r));
    return r;
}

static rast_vec3 rotate_about(rast_quat q, rast_vec3 c, rast_vec3 p)
{
    rast_vec3 r = {NAN, NAN, NAN};
    assert_ok(rast_quat_rotate_point_through(q, p, c, &r));
    return r;
}

static double rad(double deg)
{
    return deg * RAST_PI / 180;
}

/* ---- §6.1 ---- */

static void ch6_ex1(void **state)
{
    (void)state;
    rast_quat q = axis_angle(V(1, 0, 0), 90);
    assert_quat_near(q, rast_quat_make(1 / sqrt(2), 1 / sqrt(2), 0, 0), EXACT);
    assert_vec3_near(rotate(q, V(2, 3, 1)), V(2, -1, 3), EXACT);
}

static void ch6_ex2(void **state)
{
    (void)state;
    rast_quat q = axis_angle(V(1, 2, -1), 60);
    /* q = (3√2 + i + 2j - k) / (2√6) */
    assert_quat_near(q, rast_quat_scale(rast_quat_make(3 * sqrt(2), 1, 2, -1), 1 / (2 * sqrt(6))),
                     EXACT);
    rast_vec3 p = rotate(q, V(1, 0, -2));
    assert_vec3_near(
        p, V((18 - 24 * sqrt(2)) / 24, (12 + 6 * sqrt(2)) / 24, -(30 + 12 * sqrt(2)) / 24), EXACT);
    /* The print has -0.644i once; (18 - 24√2)/24 = -0.664
     * (docs/errata.md#ch6-ex2). */
    assert_vec3_near(p, V(-0.664, 0.854, -1.957), 0.0005);
}

static void ch6_ex3(void **state)
{
    (void)state;
    rast_quat q = axis_angle(V(1, 0, 0), 90);
    assert_vec3_near(rotate_about(q, V(-1, 2, 1), V(2, 3, 1)), V(2, 2, 2), EXACT);
}

static void ch6_ex4(void **state)
{
    (void)state;
    /* The printed working has prefactor 1/20 for 1/24, a term 3√2 dropped,
     * and translates back by (2, 3, 3) for (2, 1, 3); the boxed image is
     * right (docs/errata.md#ch6-ex4). */
    rast_quat q = axis_angle(V(1, 2, -1), 60);
    assert_vec3_near(rotate_about(q, V(2, 1, 3), V(1, 0, -2)), V(-2.222, 2.955, 0.687), 0.0005);
}

/* ---- §6.2 ---- */

static void ch6_composition(void **state)
{
    (void)state;
    rast_quat q1 = axis_angle(V(0, 0, 1), 120);
    rast_quat q2 = axis_angle(V(1, 0, -1), -90);
    assert_quat_near(q1, rast_quat_make(0.5, 0, 0, sqrt(3) / 2), EXACT);
    assert_quat_near(q2, rast_quat_make(sqrt(2) / 2, -0.5, 0, 0.5), EXACT);
    rast_quat q = rast_quat_compose(q1, q2);
    assert_quat_near(
        q, rast_quat_scale(rast_quat_make(sqrt(2) - sqrt(3), -1, sqrt(3), 1 + sqrt(6)), 0.25),
        EXACT);
    /* The printed working inverts q1 q2; the inverse is (q2 q1)⁻¹
     * (docs/errata.md#ch6-composition). */
    rast_vec3 p = rotate(q, V(-1, 0, 1));
    assert_vec3_near(p, V(0.36, 1.06, 0.86), 0.005);
    /* The same as rotating twice. */
    assert_vec3_near(p, rotate(q2, rotate(q1, V(-1, 0, 1))), EXACT);
}

/* ---- tutorial 1 ---- */

static void ch6_tut1i(void **state)
{
    (void)state;
    assert_quat_near(axis_angle(V(0, 0, 1), 60), rast_quat_make(cos(rad(30)), 0, 0, sin(rad(30))),
                     EXACT);
}

static void ch6_tut1ii(void **state)
{
    (void)state;
    assert_quat_near(axis_angle(V(1, 0, 0), -30), rast_quat_make(cos(rad(15)), -sin(rad(15)), 0, 0),
                     EXACT);
}

static void ch6_tut1iii(void **state)
{
    (void)state;
    assert_quat_near(axis_angle(V(0, 1, 0), 45),
                     rast_quat_make(cos(rad(22.5)), 0, sin(rad(22.5)), 0), EXACT);
}

static void ch6_tut1iv(void **state)
{
    (void)state;
    rast_quat q = rast_quat_compose(axis_angle(V(0, 1, 0), 90), axis_angle(V(1, 0, 0), 180));
    /* cos 90° + (i + k)/√2 sin 90° */
    assert_quat_near(q, rast_quat_make(0, 1 / sqrt(2), 0, 1 / sqrt(2)), EXACT);
}

/* ---- tutorial 2 ---- */

static void ch6_tut2(void **state)
{
    (void)state;
    rast_quat q = rast_quat_compose(axis_angle(V(0, 1, 0), 60), axis_angle(V(0, 0, 1), 90));
    rast_vec3 axis;
    double deg = 0;
    assert_ok(rast_quat_to_axis_angle(q, &axis, &deg));
    assert_near(deg, 104.48, 0.005);
    assert_vec3_near(axis, rast_vec3_scale(V(-1, 1, sqrt(3)), 1 / sqrt(5)), EXACT);
    /* The single rotation gives the same image as the two. */
    rast_quat single = axis_angle(axis, deg);
    rast_vec3 p = V(0.3, -1.2, 2);
    assert_vec3_near(rotate(single, p),
                     rotate(axis_angle(V(0, 0, 1), 90), rotate(axis_angle(V(0, 1, 0), 60), p)),
                     1e-12);
}

static void ch6_axis_angle_conventions(void **state)
{
    (void)state;
    rast_vec3 axis;
    double deg = 0, r = 0;
    /* -q is the same rotation: the angle is reported in [0°, 180°]. */
    rast_quat q = rast_quat_neg(axis_angle(V(0, 0, 1), 40));
    assert_ok(rast_quat_to_axis_angle(q, &axis, &deg));
    assert_near(deg, 40, EXACT);
    assert_vec3_near(axis, V(0, 0, 1), EXACT);
    /* 300° about z is 60° about -z. */
    assert_ok(rast_quat_to_axis_angle(axis_angle(V(0, 0, 2), 300), &axis, &deg));
    assert_near(deg, 60, 1e-9);
    assert_vec3_near(axis, V(0, 0, -1), EXACT);
    /* A non-unit multiple has the same axis and angle. */
    assert_ok(
        rast_quat_to_axis_angle_rad(rast_quat_scale(axis_angle(V(1, 1, 0), 90), 3), &axis, &r));
    assert_near(r, RAST_PI / 2, EXACT);
    /* The identity: axis i by convention, angle 0. */
    assert_ok(rast_quat_to_axis_angle(rast_quat_make(1, 0, 0, 0), &axis, &deg));
    assert_near(deg, 0, 0.0);
    assert_vec3_near(axis, V(1, 0, 0), 0.0);
    assert_int_equal(rast_quat_to_axis_angle(rast_quat_make(0, 0, 0, 0), &axis, &deg),
                     RAST_EDEGENERATE);
    rast_quat out;
    assert_ok(rast_quat_from_axis_angle_rad(V(0, 3, 0), RAST_PI, &out));
    assert_quat_near(out, rast_quat_make(0, 0, 1, 0), EXACT);
}

static void ch6_rejects_degenerate(void **state)
{
    (void)state;
    rast_quat q = {7, 7, 7, 7};
    rast_vec3 p = V(7, 7, 7);
    assert_int_equal(rast_quat_from_axis_angle(V(0, 0, 0), 30, &q), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_axis_angle(V(NAN, 0, 1), 30, &q), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_axis_angle(V(0, 0, 1), NAN, &q), RAST_EDEGENERATE);
    assert_quat_near(q, rast_quat_make(7, 7, 7, 7), 0.0);
    assert_int_equal(rast_quat_rotate_point(rast_quat_make(0, 0, 0, 0), V(1, 2, 3), &p),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_quat_rotate_point(rast_quat_make(1, 0, 0, 0), V(1, NAN, 3), &p),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_quat_rotate_point_through(rast_quat_make(1, 0, 0, 0), V(1, 2, 3),
                                                    V(INFINITY, 0, 0), &p),
                     RAST_EDEGENERATE);
    assert_vec3_near(p, V(7, 7, 7), 0.0);
    /* A non-unit quaternion rotates like its unit multiple (q p q⁻¹). */
    rast_quat u = axis_angle(V(1, 0, 0), 90);
    assert_vec3_near(rotate(rast_quat_scale(u, 5), V(2, 3, 1)), V(2, -1, 3), EXACT);
}

/* ---- tutorial 3: the point (2, 1, 0) ---- */

static void ch6_tut3i(void **state)
{
    (void)state;
    rast_vec3 p = rotate(axis_angle(V(0, 1, 1), 50), V(2, 1, 0));
    assert_vec3_near(p, V(0.744, 1.905, -0.905), 0.0005);
}

static void ch6_tut3ii(void **state)
{
    (void)state;
    rast_quat q = rast_quat_compose(axis_angle(V(0, 1, 1), 50), axis_angle(V(0, 0, 1), 60));
    assert_vec3_near(rotate(q, V(2, 1, 0)), V(-1.278, 1.597, -0.905), 0.0005);
}

static void ch6_tut3iii(void **state)
{
    (void)state;
    /* The line r = k + t(j - k): through (0, 0, 1), direction j - k. */
    rast_vec3 p = rotate_about(axis_angle(V(0, 1, -1), -120), V(0, 0, 1), V(2, 1, 0));
    assert_vec3_near(p, V(-1, 2.225, 1.225), 0.0005);
}

static void ch6_tut3iv(void **state)
{
    (void)state;
    /* The print gives z = 0.224; the rotation gives 0.244
     * (docs/errata.md#ch6-tut3iv). */
    rast_vec3 p = rotate_about(axis_angle(V(1, 1, 1), 90), V(2, 0, -1), V(2, 1, 0));
    assert_vec3_near(p, V(2.667, 0.089, 0.244), 0.0005);
}

/* ---- slerp ---- */

static void ch6_slerp_endpoints_and_midpoint(void **state)
{
    (void)state;
    rast_quat a = rast_quat_make(1, 0, 0, 0), b = axis_angle(V(0, 0, 1), 90), s;
    assert_ok(rast_quat_slerp(a, b, 0, &s));
    assert_quat_near(s, a, EXACT);
    assert_ok(rast_quat_slerp(a, b, 1, &s));
    assert_quat_near(s, b, EXACT);
    /* Halfway from no turn to 90° about z is 45° about z. */
    assert_ok(rast_quat_slerp(a, b, 0.5, &s));
    assert_quat_near(s, axis_angle(V(0, 0, 1), 45), EXACT);
    assert_ok(rast_quat_slerp(a, b, 0.25, &s));
    assert_quat_near(s, axis_angle(V(0, 0, 1), 22.5), EXACT);
    /* Non-unit inputs are normalised first. */
    assert_ok(rast_quat_slerp(rast_quat_scale(a, 4), rast_quat_scale(b, 0.5), 0.5, &s));
    assert_quat_near(s, axis_angle(V(0, 0, 1), 45), EXACT);
}

static void ch6_slerp_shortest_path(void **state)
{
    (void)state;
    /* -b is the same rotation as b: slerp still turns the short way. */
    rast_quat a = rast_quat_make(1, 0, 0, 0), b = axis_angle(V(0, 0, 1), 90), s;
    assert_ok(rast_quat_slerp(a, rast_quat_neg(b), 0.5, &s));
    assert_quat_near(s, axis_angle(V(0, 0, 1), 45), EXACT);
    /* 350° about z is -10°: halfway is -5°, not 175°. */
    assert_ok(rast_quat_slerp(a, axis_angle(V(0, 0, 1), 350), 0.5, &s));
    rast_vec3 p = rotate(s, V(1, 0, 0));
    assert_vec3_near(p, V(cos(rad(-5)), sin(rad(-5)), 0), EXACT);
}

static void ch6_slerp_nearly_parallel(void **state)
{
    (void)state;
    rast_quat a = axis_angle(V(1, 2, 3), 30), b = axis_angle(V(1, 2, 3), 30 + 1e-8), s;
    assert_ok(rast_quat_slerp(a, b, 0.5, &s));
    assert_true(rast_quat_is_finite(s));
    assert_true(rast_quat_is_unit(s, 1e-15));
    assert_quat_near(s, axis_angle(V(1, 2, 3), 30 + 0.5e-8), 1e-15);
    assert_ok(rast_quat_slerp(a, a, 0.3, &s));
    assert_quat_near(s, a, 1e-15);
}

static void ch6_slerp_rejects(void **state)
{
    (void)state;
    rast_quat a = rast_quat_make(1, 0, 0, 0), s = {7, 7, 7, 7};
    assert_int_equal(rast_quat_slerp(a, rast_quat_make(0, 0, 0, 0), 0.5, &s), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_slerp(rast_quat_make(NAN, 0, 0, 0), a, 0.5, &s), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_slerp(a, a, NAN, &s), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_slerp(a, a, 1.5, &s), RAST_EINVAL);
    assert_int_equal(rast_quat_slerp(a, a, -0.1, &s), RAST_EINVAL);
    assert_quat_near(s, rast_quat_make(7, 7, 7, 7), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch6_ex1),
        cmocka_unit_test(ch6_ex2),
        cmocka_unit_test(ch6_ex3),
        cmocka_unit_test(ch6_ex4),
        cmocka_unit_test(ch6_composition),
        cmocka_unit_test(ch6_tut1i),
        cmocka_unit_test(ch6_tut1ii),
        cmocka_unit_test(ch6_tut1iii),
        cmocka_unit_test(ch6_tut1iv),
        cmocka_unit_test(ch6_tut2),
        cmocka_unit_test(ch6_axis_angle_conventions),
        cmocka_unit_test(ch6_rejects_degenerate),
        cmocka_unit_test(ch6_tut3i),
        cmocka_unit_test(ch6_tut3ii),
        cmocka_unit_test(ch6_tut3iii),
        cmocka_unit_test(ch6_tut3iv),
        cmocka_unit_test(ch6_slerp_endpoints_and_midpoint),
        cmocka_unit_test(ch6_slerp_shortest_path),
        cmocka_unit_test(ch6_slerp_nearly_parallel),
        cmocka_unit_test(ch6_slerp_rejects),
    };
    return cmocka_run_group_tests_name("ch6", tests, NULL, NULL);
}
