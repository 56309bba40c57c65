/* Appendix A.4 of the notes: q p q⁻¹ is the rotation R_{2θ,I}. The notes'
 * symbolic result is written out here and checked numerically, against the
 * quaternion product, against the §2.6 matrix R_{θ,v}, and against
 * rast_mat4_rotate_axis; then the way back, matrix -> quaternion. */
#include "check.h"

#include "rast/quaternion.h"
#include "rast/transform.h"

#include <math.h>

#define EXACT 1e-12

/* Axes and half angles θ (degrees) to try: q = cos θ + I sin θ. */
static const double AXES[][3] = {{1, 0, 0},  {0, 1, 0}, {0, 0, 1}, {1, 2, -1},
                                 {-3, 1, 2}, {0, 1, 1}, {1, 1, 1}, {0.2, -0.9, 0.4}};
static const double HALF_ANGLES[] = {0, 15, 30, 45, 60, 90, 120, 170, -35};
#define N_AXES   (sizeof AXES / sizeof AXES[0])
#define N_ANGLES (sizeof HALF_ANGLES / sizeof HALF_ANGLES[0])

static rast_vec3 unit_axis(size_t n)
{
    rast_vec3 u = {NAN, NAN, NAN};
    assert_ok(rast_vec3_normalize(rast_vec3_make(AXES[n][0], AXES[n][1], AXES[n][2]), &u));
    return u;
}

static double rad(double deg)
{
    return deg * RAST_PI / 180;
}

/* The notes' A.4 result before the double-angle identities: the 3x3 block in
 * sin²θ and sin θ cos θ, transposed into row-vector form, with 1 in the
 * corner. */
static rast_mat4 notes_a4_unsimplified(rast_vec3 I, double theta_deg)
{
    double a = I.x, b = I.y, g = I.z;
    double s = sin(rad(theta_deg)), c = cos(rad(theta_deg));
    double s2 = s * s, c2 = c * c, sc = s * c;
    /* Column form as printed (rows 2-4 of the product), then transposed. */
    rast_mat4 col = MAT4((a * a - b * b - g * g) * s2 + c2, 2 * a * b * s2 - 2 * g * sc,
                         2 * a * g * s2 + 2 * b * sc, 0, 2 * a * b * s2 + 2 * g * sc,
                         (b * b - a * a - g * g) * s2 + c2, 2 * b * g * s2 - 2 * a * sc, 0,
                         2 * a * g * s2 - 2 * b * sc, 2 * b * g * s2 + 2 * a * sc,
                         (g * g - a * a - b * b) * s2 + c2, 0, 0, 0, 0, 1);
    return rast_mat4_transpose(col);
}

/* R_{θ,v} of notes §2.6 (and A.1), row-vector form, for a unit axis. */
static rast_mat4 notes_r_theta_v(rast_vec3 v, double theta_deg)
{
    double a = v.x, b = v.y, g = v.z;
    double s = sin(rad(theta_deg)), c = cos(rad(theta_deg)), k = 1 - c;
    return MAT4(a * a * k + c, a * b * k + g * s, a * g * k - b * s, 0, a * b * k - g * s,
                b * b * k + c, b * g * k + a * s, 0, a * g * k + b * s, b * g * k - a * s,
                g * g * k + c, 0, 0, 0, 0, 1);
}

static rast_quat half_angle_quat(rast_vec3 I, double theta_deg)
{
    double s = sin(rad(theta_deg));
    return rast_quat_make(cos(rad(theta_deg)), I.x * s, I.y * s, I.z * s);
}

static void appA_4(void **state)
{
    (void)state;
    const rast_vec3 points[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 3, 1}, {-1.5, 0.25, 4}};
    for (size_t n = 0; n < N_AXES; n++) {
        rast_vec3 I = unit_axis(n);
        for (size_t t = 0; t < N_ANGLES; t++) {
            double theta = HALF_ANGLES[t];
            rast_quat q = half_angle_quat(I, theta);
            rast_mat4 m;
            assert_ok(rast_quat_to_mat4(q, &m));
            /* The matrix is the notes' R_{2θ,I}, before and after the
             * double-angle identities (the latter is R_{φ,v} of §2.6, φ = 2θ). */
            assert_mat4_near(m, notes_a4_unsimplified(I, theta), 1e-14);
            assert_mat4_near(m, notes_r_theta_v(I, 2 * theta), 1e-14);
            /* q p q⁻¹ = p . R_{2θ,I}, and it is pure (first row of A.4 is 0). */
            rast_quat qinv;
            assert_ok(rast_quat_inverse(q, &qinv));
            for (size_t k = 0; k < sizeof points / sizeof points[0]; k++) {
                rast_vec3 p = points[k], by_q, by_m;
                rast_quat full = rast_quat_mul(rast_quat_mul(q, rast_quat_pure(p)), qinv);
                assert_near(full.w, 0, 1e-14);
                assert_ok(rast_quat_rotate_point(q, p, &by_q));
                assert_ok(rast_mat4_apply_point(m, p, &by_m));
                assert_vec3_near(by_q, by_m, 1e-14);
            }
        }
    }
}

static void appA_4_pq_inverse(void **state)
{
    (void)state;
    /* The first step of A.4: p q⁻¹ for p = p1 i + p2 j + p3 k and
     * q⁻¹ = cos θ - I sin θ, as the notes expand it. */
    rast_vec3 I = unit_axis(3);
    double theta = 30, s = sin(rad(theta)), c = cos(rad(theta));
    double a = I.x, b = I.y, g = I.z, p1 = 2, p2 = -1, p3 = 0.5;
    rast_quat q = half_angle_quat(I, theta), qinv;
    assert_ok(rast_quat_inverse(q, &qinv));
    assert_quat_near(qinv, rast_quat_make(c, -a * s, -b * s, -g * s), EXACT);
    rast_quat pq = rast_quat_mul(rast_quat_make(0, p1, p2, p3), qinv);
    rast_quat want =
        rast_quat_make(p1 * a * s + p2 * b * s + p3 * g * s, p1 * c + p3 * b * s - p2 * g * s,
                       p2 * c - p3 * a * s + p1 * g * s, p3 * c + p2 * a * s - p1 * b * s);
    assert_quat_near(pq, want, EXACT);
}

static void appA_4_matches_transform(void **state)
{
    (void)state;
    /* The quaternion matrix and chapter 2's R_{θ,v} are the same rotation;
     * rast_mat4_rotate_axis takes the full angle φ = 2θ, any axis length. */
    for (size_t n = 0; n < N_AXES; n++) {
        rast_vec3 axis = rast_vec3_make(AXES[n][0], AXES[n][1], AXES[n][2]);
        for (size_t t = 0; t < N_ANGLES; t++) {
            double phi = 2 * HALF_ANGLES[t];
            rast_quat q;
            rast_mat4 from_q, from_r;
            assert_ok(rast_quat_from_axis_angle(axis, phi, &q));
            assert_ok(rast_quat_to_mat4(q, &from_q));
            assert_ok(rast_mat4_rotate_axis(axis, phi, &from_r));
            assert_mat4_near(from_q, from_r, 1e-14);
        }
    }
}

static void appA_4_pyramid(void **state)
{
    (void)state;
    /* Notes §2.6 example and A.2: 45° about j + k, through the origin and
     * through C(0, 1, 0), by quaternion instead of matrix. */
    rast_quat q;
    rast_vec3 p;
    assert_ok(rast_quat_from_axis_angle(rast_vec3_make(0, 1, 1), 45, &q));
    assert_ok(rast_quat_rotate_point(q, rast_vec3_make(1, 0, 0), &p));
    assert_vec3_near(p, rast_vec3_make(0.707, 0.5, -0.5), 0.0005);
    assert_ok(rast_quat_rotate_point(q, rast_vec3_make(0, 1, 0), &p));
    assert_vec3_near(p, rast_vec3_make(-0.5, 0.854, 0.146), 0.0005);
    assert_ok(rast_quat_rotate_point(q, rast_vec3_make(0, 0, 1), &p));
    assert_vec3_near(p, rast_vec3_make(0.5, 0.146, 0.854), 0.0005);
    assert_ok(
        rast_quat_rotate_point_through(q, rast_vec3_make(0, 0, 0), rast_vec3_make(0, 1, 0), &p));
    assert_vec3_near(p, rast_vec3_make(0.5, 0.5 * (1 - 1 / sqrt(2)), -0.5 * (1 - 1 / sqrt(2))),
                     EXACT);
    rast_mat4 m;
    assert_ok(rast_quat_to_mat4(q, &m));
    double h = 0.5 * (1 + 1 / sqrt(2)), l = 0.5 * (1 - 1 / sqrt(2));
    assert_mat4_near(m, MAT4(1 / sqrt(2), 0.5, -0.5, 0, -0.5, h, l, 0, 0.5, l, h, 0, 0, 0, 0, 1),
                     EXACT);
}

static void appA_4_from_matrix(void **state)
{
    (void)state;
    /* Each branch of Shepperd's method: the identity (w largest), and half
     * turns about x, y, z (x, y or z largest), then tilted versions. */
    const rast_quat qs[] = {
        {1, 0, 0, 0},
        {0, 1, 0, 0},
        {0, 0, 1, 0},
        {0, 0, 0, 1},
        {0.1, 0.9, 0.3, 0.2},
        {0.1, -0.2, 0.9, 0.3},
        {0.05, 0.3, -0.2, -0.9},
        {0.7, 0.1, -0.5, 0.4},
        {-0.6, 0.2, 0.3, 0.7},
    };
    for (size_t n = 0; n < sizeof qs / sizeof qs[0]; n++) {
        rast_quat u, back;
        assert_ok(rast_quat_normalize(qs[n], &u));
        if (u.w < 0) {
            u = rast_quat_neg(u); /* the canonical sign */
        }
        rast_mat4 m;
        rast_mat3 m3;
        assert_ok(rast_quat_to_mat4(u, &m));
        assert_ok(rast_quat_from_mat4(m, &back));
        assert_quat_near(back, u, 1e-14);
        assert_ok(rast_quat_to_mat3(u, &m3));
        assert_mat3_near(m3, rast_mat4_linear(m), 0.0);
        assert_ok(rast_quat_from_mat3(m3, &back));
        assert_quat_near(back, u, 1e-14);
        assert_true(back.w >= 0);
    }
    /* Chapter 2's R_z(90°) is 90° about k. */
    rast_quat q;
    assert_ok(rast_quat_from_mat4(MAT4(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), &q));
    assert_quat_near(q, rast_quat_make(1 / sqrt(2), 0, 0, 1 / sqrt(2)), EXACT);
}

static void appA_4_from_matrix_rejects(void **state)
{
    (void)state;
    rast_quat q = {7, 7, 7, 7};
    /* Reflection in the plane x = 0: orthonormal but determinant -1. */
    assert_int_equal(rast_quat_from_mat3(MAT3(-1, 0, 0, 0, 1, 0, 0, 0, 1), &q), RAST_EDEGENERATE);
    /* Scaling, shear, singular. */
    assert_int_equal(rast_quat_from_mat3(MAT3(2, 0, 0, 0, 2, 0, 0, 0, 2), &q), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_mat3(MAT3(1, 0.5, 0, 0, 1, 0, 0, 0, 1), &q), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_mat3(MAT3(0, 0, 0, 0, 0, 0, 0, 0, 0), &q), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_mat3(MAT3(NAN, 0, 0, 0, 1, 0, 0, 0, 1), &q), RAST_EDEGENERATE);
    /* A translation, a projective column, a corner other than 1. */
    assert_int_equal(rast_quat_from_mat4(MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1), &q),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_mat4(MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 1), &q),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_mat4(MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2), &q),
                     RAST_EDEGENERATE);
    assert_quat_near(q, rast_quat_make(7, 7, 7, 7), 0.0);
    rast_mat4 m = rast_mat4_identity();
    assert_int_equal(rast_quat_to_mat4(rast_quat_make(0, 0, 0, 0), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_to_mat4(rast_quat_make(1, NAN, 0, 0), &m), RAST_EDEGENERATE);
    assert_mat4_near(m, rast_mat4_identity(), 0.0);
    /* A slightly noisy rotation (1e-9 off) still counts. */
    assert_ok(rast_quat_from_mat3(MAT3(1 + 1e-9, 0, 0, 0, 1, 0, 0, 0, 1), &q));
    assert_quat_near(q, rast_quat_make(1, 0, 0, 0), 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(appA_4),
        cmocka_unit_test(appA_4_pq_inverse),
        cmocka_unit_test(appA_4_matches_transform),
        cmocka_unit_test(appA_4_pyramid),
        cmocka_unit_test(appA_4_from_matrix),
        cmocka_unit_test(appA_4_from_matrix_rejects),
    };
    return cmocka_run_group_tests_name("appA_4", tests, NULL, NULL);
}
