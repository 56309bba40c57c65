/* Appendix A.1-A.3 of the notes: the derivations behind R_{θ,v} and the
 * reflection matrix, checked against the matrices rast builds, and the A.2
 * example of rotating without homogeneous coordinates. */
#include "check.h"

#include "rast/transform.h"

#include <math.h>

#define TIGHT 1e-9
#define SQ2   1.41421356237309504880

static rast_vec3 v3(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

static const rast_vec3 some_points[] = {
    {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 5, 2}, {3, 0, -4}, {0.25, -7.5, 2.125},
};
#define N_POINTS (sizeof some_points / sizeof some_points[0])

/* Equation (A.2): p' = (p.v̂)v̂ + (p - (p.v̂)v̂) cos θ + (v̂ x p) sin θ. */
static rast_vec3 a1_formula(rast_vec3 p, rast_vec3 v, double degrees)
{
    rast_vec3 vh = rast_vec3_scale(v, 1.0 / rast_vec3_length(v));
    double t = rast_deg_to_rad(degrees);
    rast_vec3 c = rast_vec3_scale(vh, rast_vec3_dot(p, vh));
    rast_vec3 along = rast_vec3_scale(rast_vec3_sub(p, c), cos(t));
    rast_vec3 across = rast_vec3_scale(rast_vec3_cross(vh, p), sin(t));
    return rast_vec3_add(c, rast_vec3_add(along, across));
}

/* A.1: the vector derivation agrees with P . R_{θ,v}. */
static void appA_1(void **state)
{
    (void)state;
    const rast_vec3 axes[] = {{0, 1, 1}, {1, 2, -2}, {-1, 3, 2}, {0, 0, 1}, {0.3, -0.2, 5}};
    const double angles[] = {45, 90, 50, -130, 179, 200};
    for (size_t a = 0; a < sizeof axes / sizeof axes[0]; a++) {
        for (size_t t = 0; t < sizeof angles / sizeof angles[0]; t++) {
            rast_mat4 r;
            rast_mat3 r3;
            assert_ok(rast_mat4_rotate_axis(axes[a], angles[t], &r));
            assert_ok(rast_mat3_rotate_axis(axes[a], angles[t], &r3));
            assert_mat4_near(r, rast_mat4_from_mat3(r3), 0.0);
            for (size_t i = 0; i < N_POINTS; i++) {
                rast_vec3 got;
                assert_ok(rast_mat4_apply_point(r, some_points[i], &got));
                assert_vec3_near(got, a1_formula(some_points[i], axes[a], angles[t]), TIGHT);
            }
        }
    }
}

/* A.2: O turned 45° about j + k through C(0,1,0), without 4x4 matrices. */
static void appA_2(void **state)
{
    (void)state;
    rast_vec3 axis = v3(0, 1, 1), c = v3(0, 1, 0), o;
    assert_ok(rast_vec3_rotate_axis_through(v3(0, 0, 0), axis, c, 45, &o));
    double q = 0.5 * (1 - 1 / SQ2);
    assert_vec3_near(o, v3(0.5, q, -q), TIGHT);
    assert_vec3_near(o, v3(0.5, 0.146, -0.146), 0.0005);

    /* A.2 prints the column-form matrix: the transpose of the row block. */
    rast_mat3 r3;
    double p = 0.5 * (1 + 1 / SQ2);
    assert_ok(rast_mat3_rotate_axis(axis, 45, &r3));
    assert_mat3_near(rast_mat3_transpose(r3), MAT3(1 / SQ2, -0.5, 0.5, 0.5, p, q, -0.5, q, p),
                     TIGHT);

    /* The direct form and T_-p . R . T_p agree on every pyramid vertex. */
    rast_mat4 m;
    assert_ok(rast_mat4_rotate_axis_through(axis, c, 45, &m));
    for (size_t i = 0; i < 4; i++) {
        rast_vec3 direct, homog, direct_rad;
        assert_ok(rast_vec3_rotate_axis_through(some_points[i], axis, c, 45, &direct));
        assert_ok(
            rast_vec3_rotate_axis_through_rad(some_points[i], axis, c, RAST_PI / 4, &direct_rad));
        assert_ok(rast_mat4_apply_point(m, some_points[i], &homog));
        assert_vec3_near(direct, homog, TIGHT);
        assert_vec3_near(direct_rad, homog, TIGHT);
    }
}

/* A.3: p - 2(p.n̂)n̂ agrees with the reflection matrix. */
static void appA_3(void **state)
{
    (void)state;
    const rast_vec3 normals[] = {{1, 1, 1}, {0, 1, -2}, {2, 1, -3}, {8, 6, 24}, {0, 0, 1}};
    for (size_t n = 0; n < sizeof normals / sizeof normals[0]; n++) {
        rast_vec3 nh = rast_vec3_scale(normals[n], 1.0 / rast_vec3_length(normals[n]));
        rast_mat4 m;
        assert_ok(rast_mat4_reflect_origin(normals[n], &m));
        assert_near(m.m[3][3], rast_vec3_dot(normals[n], normals[n]), TIGHT);
        for (size_t i = 0; i < N_POINTS; i++) {
            rast_vec3 p = some_points[i], got;
            rast_vec3 want = rast_vec3_sub(p, rast_vec3_scale(nh, 2 * rast_vec3_dot(p, nh)));
            assert_ok(rast_mat4_apply_point(m, p, &got));
            assert_vec3_near(got, want, TIGHT);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(appA_1),
        cmocka_unit_test(appA_2),
        cmocka_unit_test(appA_3),
    };
    return cmocka_run_group_tests_name("appA", tests, NULL, NULL);
}
