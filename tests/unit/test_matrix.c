/* Vectors and 3x3/4x4 matrices: the algebra every chapter of the notes uses. */
#include "check.h"

#include "rast/mat.h"
#include "rast/vec.h"

#include <math.h>

static void vec3_cross_follows_right_hand_rule(void **state)
{
    (void)state;
    rast_vec3 k = rast_vec3_cross(rast_vec3_make(1, 0, 0), rast_vec3_make(0, 1, 0));
    assert_vec3_near(k, rast_vec3_make(0, 0, 1), 0.0);
    assert_near(rast_vec3_dot(rast_vec3_make(1, 2, 3), rast_vec3_make(4, -5, 6)), 12.0, 0.0);
}

static void vec3_normalize_rejects_zero(void **state)
{
    (void)state;
    rast_vec3 out = rast_vec3_make(7, 7, 7);
    assert_int_equal(rast_vec3_normalize(rast_vec3_make(0, 0, 0), &out), RAST_EDEGENERATE);
    assert_vec3_near(out, rast_vec3_make(7, 7, 7), 0.0);
    assert_int_equal(rast_vec3_normalize(rast_vec3_make(NAN, 0, 1), &out), RAST_EDEGENERATE);
    assert_ok(rast_vec3_normalize(rast_vec3_make(3, 0, 4), &out));
    assert_vec3_near(out, rast_vec3_make(0.6, 0, 0.8), 1e-15);
}

static void vec3_angle_between(void **state)
{
    (void)state;
    double deg = 0;
    assert_ok(rast_vec3_angle(rast_vec3_make(1, 0, 0), rast_vec3_make(1, 1, 0), &deg));
    assert_near(deg, 45.0, 1e-12);
    assert_int_equal(rast_vec3_angle(rast_vec3_make(0, 0, 0), rast_vec3_make(1, 0, 0), &deg),
                     RAST_EDEGENERATE);
}

static void mat4_product_applies_left_first(void **state)
{
    (void)state;
    /* Translate by (1,0,0), then scale x by 2: (0,0,0) -> (1,0,0) -> (2,0,0). */
    rast_mat4 t = MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1);
    rast_mat4 s = MAT4(2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    rast_vec3 p;
    assert_ok(rast_mat4_apply_point(rast_mat4_mul(t, s), rast_vec3_make(0, 0, 0), &p));
    assert_vec3_near(p, rast_vec3_make(2, 0, 0), 0.0);
    assert_ok(rast_mat4_apply_point(rast_mat4_mul(s, t), rast_vec3_make(0, 0, 0), &p));
    assert_vec3_near(p, rast_vec3_make(1, 0, 0), 0.0);
    rast_mat4 chain[2] = {t, s};
    assert_mat4_near(rast_mat4_chain(chain, 2), rast_mat4_mul(t, s), 0.0);
}

static void mat4_transpose_and_det(void **state)
{
    (void)state;
    rast_mat4 a = MAT4(2, 0, 1, 3, 1, 1, 0, 2, 0, 4, 1, 1, 3, 0, 2, 1);
    assert_mat4_near(rast_mat4_transpose(rast_mat4_transpose(a)), a, 0.0);
    assert_near(rast_mat4_det(a), rast_mat4_det(rast_mat4_transpose(a)), 1e-12);
    /* by hand along the first row: 2(15) + 1(-17) - 3(11) = -20 */
    assert_near(rast_mat4_det(a), -20.0, 1e-12);
    assert_near(rast_mat4_det(rast_mat4_identity()), 1.0, 0.0);
}

static void mat4_inverse_times_matrix_is_identity(void **state)
{
    (void)state;
    rast_mat4 a = MAT4(2, 0, 1, 3, 1, 1, 0, 2, 0, 4, 1, 1, 3, 0, 2, 1);
    rast_mat4 inv;
    assert_ok(rast_mat4_inverse(a, &inv));
    assert_mat4_near(rast_mat4_mul(a, inv), rast_mat4_identity(), 1e-12);
    assert_mat4_near(rast_mat4_mul(inv, a), rast_mat4_identity(), 1e-12);
}

static void mat4_inverse_rejects_singular(void **state)
{
    (void)state;
    /* The notes' Par_k (§3.1) flattens z: no inverse exists. */
    rast_mat4 par_k = MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1);
    rast_mat4 out = rast_mat4_identity();
    assert_int_equal(rast_mat4_inverse(par_k, &out), RAST_EDEGENERATE);
    assert_mat4_near(out, rast_mat4_identity(), 0.0);
    rast_mat4 nan = rast_mat4_identity();
    nan.m[2][1] = NAN;
    assert_int_equal(rast_mat4_inverse(nan, &out), RAST_EDEGENERATE);
}

static void mat3_inverse_and_det(void **state)
{
    (void)state;
    rast_mat3 a = MAT3(4, 4, 7, -8, 1, 4, 1, -8, 4);
    assert_near(rast_mat3_det(a), 729.0, 1e-9);
    rast_mat3 inv;
    assert_ok(rast_mat3_inverse(a, &inv));
    assert_mat3_near(rast_mat3_mul(a, inv), rast_mat3_identity(), 1e-12);
    assert_int_equal(rast_mat3_inverse(MAT3(1, 2, 3, 2, 4, 6, 0, 0, 1), &inv), RAST_EDEGENERATE);
}

static void mat4_apply_points_divides_by_w(void **state)
{
    (void)state;
    /* The notes' Per_k with D = 1 (§3.2.1 example 1): E(0,1,1) lands at (0, 1/2, 0). */
    rast_mat4 per = MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1);
    rast_vec3 in[2] = {{0, 1, 1}, {1, 1, 0}};
    rast_vec3 out[2];
    assert_ok(rast_mat4_apply_points(per, in, out, 2));
    assert_vec3_near(out[0], rast_vec3_make(0, 0.5, 0), 0.0);
    assert_vec3_near(out[1], rast_vec3_make(1, 1, 0), 0.0);
    /* A point in the plane z = -D goes to infinity: w = 0 is reported. */
    rast_vec3 far = {1, 1, -1};
    assert_int_equal(rast_mat4_apply_point(per, far, &out[0]), RAST_EDEGENERATE);
}

static void mat3_apply_point_2d(void **state)
{
    (void)state;
    rast_mat3 m = MAT3(0.3, 0, 0, 0, 0.2, 0, -0.1, -0.1, 1);
    rast_vec2 p;
    assert_ok(rast_mat3_apply_point(m, rast_vec2_make(2.5, 3.5), &p));
    assert_vec2_near(p, rast_vec2_make(0.65, 0.6), 1e-12);
}

/* A list of 2D points, each divided by its own w; w = 0 is reported. */
static void mat3_apply_points_divides_by_w(void **state)
{
    (void)state;
    /* w' = x + 1: (1, 2) -> (2, 4, 2) -> (1, 2); (3, 1) -> (6, 2, 4) -> (1.5, 0.5). */
    rast_mat3 m = MAT3(2, 0, 1, 0, 2, 0, 0, 0, 1);
    rast_vec2 in[3] = {{1, 2}, {3, 1}, {-1, 5}};
    rast_vec2 out[3];
    assert_ok(rast_mat3_apply_points(m, in, out, 2));
    assert_vec2_near(out[0], rast_vec2_make(1, 2), 0.0);
    assert_vec2_near(out[1], rast_vec2_make(1.5, 0.5), 0.0);
    assert_int_equal(rast_mat3_apply_points(m, in, out, 3), RAST_EDEGENERATE); /* x = -1 */
    assert_vec2_near(out[0], rast_vec2_make(1, 2), 0.0); /* a failure writes nothing */
    rast_vec2 mixed[2] = {{3, 1}, {-1, 0}};
    assert_int_equal(rast_mat3_apply_points(m, mixed, out, 2), RAST_EDEGENERATE);
    assert_vec2_near(out[0], rast_vec2_make(1, 2), 0.0);
    assert_ok(rast_mat3_apply_points(m, in, out, 0));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vec3_cross_follows_right_hand_rule),
        cmocka_unit_test(vec3_normalize_rejects_zero),
        cmocka_unit_test(vec3_angle_between),
        cmocka_unit_test(mat4_product_applies_left_first),
        cmocka_unit_test(mat4_transpose_and_det),
        cmocka_unit_test(mat4_inverse_times_matrix_is_identity),
        cmocka_unit_test(mat4_inverse_rejects_singular),
        cmocka_unit_test(mat3_inverse_and_det),
        cmocka_unit_test(mat4_apply_points_divides_by_w),
        cmocka_unit_test(mat3_apply_point_2d),
        cmocka_unit_test(mat3_apply_points_divides_by_w),
    };
    return cmocka_run_group_tests_name("matrix", tests, NULL, NULL);
}
