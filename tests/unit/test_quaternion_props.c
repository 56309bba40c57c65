/* Properties of quaternions and quaternion rotation (notes ch.5, ch.6, A.4)
 * checked on PROPERTY_CASES seeded random inputs each. */
#include "check.h"

#include "rast/quaternion.h"
#include "rast/transform.h"

#include <math.h>

/* Components uniform in [-2, 2), norm at least 0.1. */
static rast_quat random_quat(rast_test_rng *rng)
{
    for (;;) {
        rast_quat q =
            rast_quat_make(rast_test_rng_uniform(rng, -2, 2), rast_test_rng_uniform(rng, -2, 2),
                           rast_test_rng_uniform(rng, -2, 2), rast_test_rng_uniform(rng, -2, 2));
        if (rast_quat_norm(q) >= 0.1) {
            return q;
        }
    }
}

static rast_quat random_unit(rast_test_rng *rng)
{
    rast_quat u;
    assert_ok(rast_quat_normalize(random_quat(rng), &u));
    return u;
}

/* The angle between two unit quaternions as 4-vectors, the shorter way
 * (q ~ -q): in [0, π/2]. */
static double quat_angle(rast_quat a, rast_quat b)
{
    double d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (d < 0) {
        b = rast_quat_neg(b);
    }
    return 2 * atan2(rast_quat_norm(rast_quat_sub(a, b)), rast_quat_norm(rast_quat_add(a, b)));
}

static void props_norm_is_multiplicative(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(501);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat a = random_quat(&rng), b = random_quat(&rng);
        double want = rast_quat_norm(a) * rast_quat_norm(b);
        assert_near(rast_quat_norm(rast_quat_mul(a, b)), want, 1e-14 * (1 + want));
    }
}

static void props_inverse(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(502);
    rast_quat one = rast_quat_make(1, 0, 0, 0);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat a = random_quat(&rng), inv;
        assert_ok(rast_quat_inverse(a, &inv));
        assert_quat_near(rast_quat_mul(a, inv), one, 1e-14);
        assert_quat_near(rast_quat_mul(inv, a), one, 1e-14);
    }
}

static void props_product_matrix_is_product(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(503);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat a = random_quat(&rng), b = random_quat(&rng);
        rast_quat by_m = rast_quat_from_row(
            rast_quat_row_mul_mat4(rast_quat_to_row(a), rast_quat_product_matrix(b)));
        assert_quat_near(by_m, rast_quat_mul(a, b), 1e-14);
    }
}

static void props_rotation_equals_matrix(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(504);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_vec3 axis = rast_test_rng_direction(&rng);
        double deg = rast_test_rng_uniform(&rng, -360, 360);
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        rast_quat q;
        rast_mat4 r, mq;
        rast_vec3 by_q, by_r, by_mq;
        assert_ok(rast_quat_from_axis_angle(axis, deg, &q));
        assert_ok(rast_quat_rotate_point(q, p, &by_q));
        /* chapter 2's R_{θ,v} and the quaternion's own R_{2θ,I} */
        assert_ok(rast_mat4_rotate_axis(axis, deg, &r));
        assert_ok(rast_mat4_apply_point(r, p, &by_r));
        assert_ok(rast_quat_to_mat4(q, &mq));
        assert_ok(rast_mat4_apply_point(mq, p, &by_mq));
        assert_vec3_near(by_q, by_r, 1e-12);
        assert_vec3_near(by_q, by_mq, 1e-12);
        /* Lengths are kept. */
        assert_near(rast_vec3_length(by_q), rast_vec3_length(p), 1e-12);
    }
}

static void props_composition_order(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(505);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat q1 = random_unit(&rng), q2 = random_unit(&rng);
        rast_mat4 m1, m2, m21;
        assert_ok(rast_quat_to_mat4(q1, &m1));
        assert_ok(rast_quat_to_mat4(q2, &m2));
        /* first q1, then q2: the quaternion q2 q1, the matrix M1 . M2 */
        assert_ok(rast_quat_to_mat4(rast_quat_compose(q1, q2), &m21));
        assert_mat4_near(m21, rast_mat4_mul(m1, m2), 1e-14);
        rast_vec3 p = rast_test_rng_vec3(&rng, -5, 5), once, twice, step;
        assert_ok(rast_quat_rotate_point(rast_quat_compose(q1, q2), p, &once));
        assert_ok(rast_quat_rotate_point(q1, p, &step));
        assert_ok(rast_quat_rotate_point(q2, step, &twice));
        assert_vec3_near(once, twice, 1e-13);
    }
}

static void props_matrix_round_trip(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(506);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat q = random_unit(&rng), back;
        rast_mat4 m;
        assert_ok(rast_quat_to_mat4(q, &m));
        assert_ok(rast_quat_from_mat4(m, &back));
        /* up to sign: the result has w >= 0 */
        assert_true(back.w >= 0);
        rast_quat want = q.w < 0 ? rast_quat_neg(q) : q;
        assert_quat_near(back, want, 1e-13);
    }
}

static void props_slerp(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(507);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat a = random_unit(&rng), b = random_unit(&rng), s0, s1, sa, sb;
        /* endpoints: a, and b up to sign */
        assert_ok(rast_quat_slerp(a, b, 0, &s0));
        assert_ok(rast_quat_slerp(a, b, 1, &s1));
        assert_quat_near(s0, a, 1e-14);
        assert_near(quat_angle(s1, b), 0, 1e-14);
        double omega = quat_angle(a, b);
        double t1 = rast_test_rng_uniform(&rng, 0, 1), t2 = rast_test_rng_uniform(&rng, 0, 1);
        assert_ok(rast_quat_slerp(a, b, t1, &sa));
        assert_ok(rast_quat_slerp(a, b, t2, &sb));
        assert_true(rast_quat_is_unit(sa, 1e-14));
        /* constant angular speed: the arc from t1 to t2 is |t1 - t2| Ω, and
         * from a to t1 is t1 Ω */
        assert_near(quat_angle(sa, sb), fabs(t1 - t2) * omega, 1e-13);
        assert_near(quat_angle(a, sa), t1 * omega, 1e-13);
    }
}

static void props_sqrt(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(508);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_quat a = random_quat(&rng), s[2];
        assert_ok(rast_quat_sqrt(a, s));
        assert_quat_near(rast_quat_mul(s[0], s[0]), a, 1e-14);
        assert_quat_near(rast_quat_mul(s[1], s[1]), a, 1e-14);
        assert_true(s[0].w >= 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(props_norm_is_multiplicative),
        cmocka_unit_test(props_inverse),
        cmocka_unit_test(props_product_matrix_is_product),
        cmocka_unit_test(props_rotation_equals_matrix),
        cmocka_unit_test(props_composition_order),
        cmocka_unit_test(props_matrix_round_trip),
        cmocka_unit_test(props_slerp),
        cmocka_unit_test(props_sqrt),
    };
    return cmocka_run_group_tests_name("quaternion_props", tests, NULL, NULL);
}
