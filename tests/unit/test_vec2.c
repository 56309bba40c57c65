/* 2D vectors: the plane points of chapter 1's windows and chapter 4's
 * rotations (rast/vec.h), checked on the notes' own numbers. */
#include "check.h"

#include "rast/vec.h"

#include <math.h>

#define V2(x, y) rast_vec2_make((x), (y))

/* Notes ch. 1 example 3: the window A(1,1), B(5,3), C(4,5), D(0,3). */
static const rast_vec2 A = {1, 1}, B = {5, 3}, C = {4, 5}, D = {0, 3};

static void vec2_arithmetic(void **state)
{
    (void)state;
    assert_vec2_near(rast_vec2_add(V2(1, 2), V2(3, -5)), V2(4, -3), 0.0);
    assert_vec2_near(rast_vec2_sub(B, A), V2(4, 2), 0.0);
    assert_vec2_near(rast_vec2_scale(V2(4, 2), 0.5), V2(2, 1), 0.0);
    assert_vec2_near(rast_vec2_neg(V2(4, -2)), V2(-4, 2), 0.0);
    /* The far corner closes the parallelogram: C = A + AB + AD. */
    rast_vec2 ab = rast_vec2_sub(B, A), ad = rast_vec2_sub(D, A);
    assert_vec2_near(rast_vec2_add(A, rast_vec2_add(ab, ad)), C, 0.0);
    assert_true(rast_vec2_is_finite(A));
    assert_false(rast_vec2_is_finite(V2(NAN, 0)));
    assert_false(rast_vec2_is_finite(V2(0, INFINITY)));
}

static void ch1_ex3_edges(void **state)
{
    (void)state;
    rast_vec2 ab = rast_vec2_sub(B, A), ad = rast_vec2_sub(D, A);
    /* The printed working: window width |B - A| = 2√5, height |D - A| = √5. */
    assert_near(rast_vec2_length(ab), 2 * sqrt(5), 1e-12);
    assert_near(rast_vec2_length(ad), sqrt(5), 1e-12);
    /* A rectangle: the edges are perpendicular, and the cross product is
     * the area 2√5 · √5 = 10, positive since AD is anticlockwise of AB. */
    assert_near(rast_vec2_dot(ab, ad), 0.0, 0.0);
    assert_near(rast_vec2_cross(ab, ad), 10.0, 0.0);
    assert_near(rast_vec2_cross(ad, ab), -10.0, 0.0);
    double deg = 0;
    assert_ok(rast_vec2_angle(ab, ad, &deg));
    assert_near(deg, 90.0, 1e-12);
    /* cos θ = 2/√5 and sin θ = 1/√5 from the unit edge. */
    rast_vec2 u;
    assert_ok(rast_vec2_normalize(ab, &u));
    assert_vec2_near(u, V2(2 / sqrt(5), 1 / sqrt(5)), 1e-15);
}

static void vec2_arg_is_the_principal_argument(void **state)
{
    (void)state;
    double deg = 0, rad = 0;
    /* Example 3: tan θ = 1/2 for AB = (4, 2), θ ≈ 26.565°. */
    assert_ok(rast_vec2_arg(rast_vec2_sub(B, A), &deg));
    assert_near(deg, 26.565, 0.0005);
    assert_ok(rast_vec2_arg_rad(rast_vec2_sub(B, A), &rad));
    assert_near(rad, atan(0.5), 1e-15);
    /* §4.9: 2 + 2i = 2√2[45°], -3 + i√3 = 2√3[150°]. */
    assert_ok(rast_vec2_arg(V2(2, 2), &deg));
    assert_near(deg, 45.0, 1e-12);
    assert_ok(rast_vec2_arg(V2(-3, sqrt(3)), &deg));
    assert_near(deg, 150.0, 1e-12);
    /* The range is (-180°, 180°]: the negative x axis is +180° from either
     * side of zero. */
    assert_ok(rast_vec2_arg(V2(-1, -0.0), &deg));
    assert_near(deg, 180.0, 0.0);
    assert_ok(rast_vec2_arg(V2(0, -2), &deg));
    assert_near(deg, -90.0, 0.0);
    deg = 7;
    assert_int_equal(rast_vec2_arg(V2(0, 0), &deg), RAST_EDEGENERATE);
    assert_int_equal(rast_vec2_arg(V2(NAN, 1), &deg), RAST_EDEGENERATE);
    assert_near(deg, 7.0, 0.0);
}

static void vec2_angle_between(void **state)
{
    (void)state;
    double deg = 0, rad = 0;
    assert_ok(rast_vec2_angle(V2(1, 0), V2(-1, 1), &deg));
    assert_near(deg, 135.0, 1e-12);
    /* Unsigned: the same from either side. */
    assert_ok(rast_vec2_angle(V2(-1, 1), V2(1, 0), &deg));
    assert_near(deg, 135.0, 1e-12);
    assert_ok(rast_vec2_angle_rad(V2(3, 0), V2(-2, 0), &rad));
    assert_near(rad, RAST_PI, 0.0);
    /* Accurate near 0, where acos of the dot product is not. */
    assert_ok(rast_vec2_angle_rad(V2(1, 0), V2(1, 1e-9), &rad));
    assert_near(rad, 1e-9, 1e-20);
    deg = 7;
    assert_int_equal(rast_vec2_angle(V2(0, 0), V2(1, 0), &deg), RAST_EDEGENERATE);
    assert_int_equal(rast_vec2_angle(V2(1, 0), V2(INFINITY, 0), &deg), RAST_EDEGENERATE);
    assert_near(deg, 7.0, 0.0);
}

static void vec2_normalize_rejects_zero(void **state)
{
    (void)state;
    rast_vec2 out = V2(7, 7);
    assert_int_equal(rast_vec2_normalize(V2(0, 0), &out), RAST_EDEGENERATE);
    assert_int_equal(rast_vec2_normalize(V2(NAN, 1), &out), RAST_EDEGENERATE);
    assert_vec2_near(out, V2(7, 7), 0.0);
    assert_ok(rast_vec2_normalize(V2(-3, 4), &out));
    assert_vec2_near(out, V2(-0.6, 0.8), 1e-15);
    /* Long vectors do not overflow on the way (|v| is taken by hypot). */
    assert_ok(rast_vec2_normalize(V2(3e300, 4e300), &out));
    assert_vec2_near(out, V2(0.6, 0.8), 1e-15);
}

static void ch1_ex3_rotation_by_minus_theta(void **state)
{
    (void)state;
    /* Example 3 rotates by -θ, tan θ = 1/2, so that AB lies along the x
     * axis: (4, 2) goes to (2√5, 0), and B about A to (1 + 2√5, 1). */
    double theta = atan(0.5);
    rast_vec2 p;
    assert_ok(rast_vec2_rotate_rad(rast_vec2_sub(B, A), -theta, &p));
    assert_vec2_near(p, V2(2 * sqrt(5), 0), 1e-12);
    assert_ok(rast_vec2_rotate_about_rad(B, A, -theta, &p));
    assert_vec2_near(p, V2(1 + 2 * sqrt(5), 1), 1e-12);
    /* The degree form: a quarter turn about A takes B to A + (-2, 4). */
    assert_ok(rast_vec2_rotate_about(B, A, 90, &p));
    assert_vec2_near(p, V2(-1, 5), 1e-12);
    assert_ok(rast_vec2_rotate_about(B, A, rast_rad_to_deg(-theta), &p));
    assert_vec2_near(p, V2(1 + 2 * sqrt(5), 1), 1e-12);
    p = V2(7, 7);
    assert_int_equal(rast_vec2_rotate_about_rad(B, V2(NAN, 0), 1, &p), RAST_EDEGENERATE);
    assert_int_equal(rast_vec2_rotate_rad(B, INFINITY, &p), RAST_EDEGENERATE);
    assert_vec2_near(p, V2(7, 7), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vec2_arithmetic),
        cmocka_unit_test(ch1_ex3_edges),
        cmocka_unit_test(vec2_arg_is_the_principal_argument),
        cmocka_unit_test(vec2_angle_between),
        cmocka_unit_test(vec2_normalize_rejects_zero),
        cmocka_unit_test(ch1_ex3_rotation_by_minus_theta),
    };
    return cmocka_run_group_tests_name("vec2", tests, NULL, NULL);
}
