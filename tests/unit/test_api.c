/* The maths API's own rules (docs/api.md) on the notes' numbers: each
 * degree function agrees with its _rad twin, an inverse gives back what its
 * forward function takes in the same order, and the two meanings of θ (the
 * whole turn and the polar form's half of it) meet where the notes say. */
#include "check.h"

#include "rast/projection.h"
#include "rast/quaternion.h"
#include "rast/transform.h"
#include "rast/vec.h"

#include <math.h>

#define V3(x, y, z) rast_vec3_make((x), (y), (z))
#define TOL         1e-12

static rast_vec3 apply(rast_mat4 m, rast_vec3 p)
{
    rast_vec3 out = V3(NAN, NAN, NAN);
    assert_ok(rast_mat4_apply_point(m, p, &out));
    return out;
}

static void ch2_tut13_in_degrees_per_second(void **state)
{
    (void)state;
    /* 3 rad/s about i - 2j + 2k; (1, 0, -1) after 5 s and 10 s is
     * (-0.52, 1.04, 0.80) and (-0.60, -0.80, -1.00). 3 rad/s is 540/π °/s. */
    const double omega_deg = 3 * 180 / RAST_PI;
    const double t[] = {5, 10};
    const rast_vec3 printed[] = {V3(-0.52, 1.04, 0.80), V3(-0.60, -0.80, -1.00)};
    for (int i = 0; i < 2; i++) {
        rast_mat4 deg, rad;
        assert_ok(rast_mat4_rigid_rotation(V3(1, -2, 2), omega_deg, t[i], &deg));
        assert_ok(rast_mat4_rigid_rotation_rad(V3(1, -2, 2), 3, t[i], &rad));
        assert_mat4_near(deg, rad, 1e-12);
        assert_vec3_near(apply(deg, V3(1, 0, -1)), printed[i], 0.005);
    }
    /* Degrees per second, not radians: a quarter turn a second, for 2 s. */
    rast_mat4 half;
    assert_ok(rast_mat4_rigid_rotation(V3(0, 0, 1), 90, 2, &half));
    assert_vec3_near(apply(half, V3(1, 0, 0)), V3(-1, 0, 0), 0.0);
}

static void ch2_tut11_axis_angle_round_trip(void **state)
{
    (void)state;
    /* R = (1/9)(4 4 7; -8 1 4; 1 -8 4): 90° about 2i - j + 2k. The outputs
     * come in the order rast_mat3_rotate_axis takes them, so they go
     * straight back in. */
    rast_mat3 r = rast_mat3_scale_by(MAT3(4, 4, 7, -8, 1, 4, 1, -8, 4), 1.0 / 9);
    rast_vec3 axis;
    double angle = 0, angle_rad = 0;
    assert_ok(rast_mat3_to_axis_angle(r, &axis, &angle));
    assert_near(angle, 90, TOL);
    assert_vec3_near(axis, V3(2.0 / 3, -1.0 / 3, 2.0 / 3), TOL);
    rast_mat3 back;
    assert_ok(rast_mat3_rotate_axis(axis, angle, &back));
    assert_mat3_near(back, r, TOL);
    assert_ok(rast_mat3_to_axis_angle_rad(r, &axis, &angle_rad));
    assert_near(angle_rad, RAST_PI / 2, TOL);
    /* The quaternion of the same rotation reads back the same way. */
    rast_quat q;
    assert_ok(rast_quat_from_mat3(r, &q));
    assert_ok(rast_quat_to_axis_angle(q, &axis, &angle));
    assert_near(angle, 90, TOL);
    assert_vec3_near(axis, V3(2.0 / 3, -1.0 / 3, 2.0 / 3), TOL);
}

static void ch6_ex3_three_ways_through_a_point(void **state)
{
    (void)state;
    /* (2, 3, 1) turned 90° about the parallel to the x axis through
     * (-1, 2, 1) lands at (2, 2, 2): by the quaternion, by A.2's direct
     * form and by the matrix T_-p R T_p, all with the point after what it
     * places. */
    rast_vec3 p = V3(2, 3, 1), c = V3(-1, 2, 1), i = V3(1, 0, 0);
    rast_quat q;
    rast_vec3 by_q, direct;
    assert_ok(rast_quat_from_axis_angle(i, 90, &q));
    assert_ok(rast_quat_rotate_point_through(q, p, c, &by_q));
    assert_vec3_near(by_q, V3(2, 2, 2), TOL);
    assert_ok(rast_vec3_rotate_axis_through(p, i, c, 90, &direct));
    assert_vec3_near(direct, V3(2, 2, 2), TOL);
    rast_mat4 m;
    assert_ok(rast_mat4_rotate_axis_through(i, c, 90, &m));
    assert_vec3_near(apply(m, p), V3(2, 2, 2), TOL);
    /* The axis point itself stays where it is. */
    assert_ok(rast_quat_rotate_point_through(q, c, c, &by_q));
    assert_vec3_near(by_q, c, TOL);
}

static void ch6_ex1_half_angle_and_angle(void **state)
{
    (void)state;
    /* A 90° turn about x needs θ = 45°: q = cos 45° + i sin 45° = (1 + i)/√2.
     * The axis-angle form takes the turn, the polar form its half. */
    rast_quat by_turn, by_polar, by_polar_rad;
    assert_ok(rast_quat_from_axis_angle(V3(1, 0, 0), 90, &by_turn));
    assert_ok(rast_quat_from_polar(rast_quat_polar_make(1, 45, V3(1, 0, 0)), &by_polar));
    assert_ok(rast_quat_from_polar_rad(rast_quat_polar_rad_make(1, RAST_PI / 4, V3(1, 0, 0)),
                                       &by_polar_rad));
    rast_quat expect = rast_quat_make(1 / sqrt(2), 1 / sqrt(2), 0, 0);
    assert_quat_near(by_turn, expect, TOL);
    assert_quat_near(by_polar, expect, TOL);
    assert_quat_near(by_polar_rad, expect, TOL);
    rast_quat_polar p;
    rast_quat_polar_rad pr;
    assert_ok(rast_quat_to_polar(by_turn, &p));
    assert_near(p.half_angle_deg, 45, TOL);
    assert_ok(rast_quat_to_polar_rad(by_turn, &pr));
    assert_near(pr.half_angle_rad, RAST_PI / 4, TOL);
    assert_near(pr.r, 1, TOL);
    assert_vec3_near(pr.axis, V3(1, 0, 0), TOL);
    rast_vec3 axis;
    double turn = 0;
    assert_ok(rast_quat_to_axis_angle(by_polar, &axis, &turn));
    assert_near(turn, 2 * p.half_angle_deg, TOL);
}

static void ch5_polar_twins_agree(void **state)
{
    (void)state;
    /* §5.5 example 1: 1 + i - 2j + k = √7 (cos 67.79° + I sin 67.79°). */
    rast_quat a = rast_quat_make(1, 1, -2, 1);
    rast_quat_polar p;
    rast_quat_polar_rad pr;
    assert_ok(rast_quat_to_polar(a, &p));
    assert_ok(rast_quat_to_polar_rad(a, &pr));
    assert_near(p.r, sqrt(7), TOL);
    assert_near(pr.r, p.r, 0.0);
    assert_near(p.half_angle_deg, 67.79, 0.005);
    assert_near(rast_rad_to_deg(pr.half_angle_rad), p.half_angle_deg, TOL);
    assert_vec3_near(pr.axis, p.axis, 0.0);
    rast_quat back;
    assert_ok(rast_quat_from_polar_rad(pr, &back));
    assert_quat_near(back, a, TOL);
    /* Tutorial 4: the square by de Moivre, twice the angle. */
    rast_quat_polar sq;
    rast_quat_polar_rad sqr;
    assert_ok(rast_quat_pow_polar(a, 2, &sq));
    assert_ok(rast_quat_pow_polar_rad(a, 2, &sqr));
    assert_near(sqr.r, 7, TOL);
    assert_near(sqr.half_angle_rad, 2 * pr.half_angle_rad, TOL);
    assert_near(rast_rad_to_deg(sqr.half_angle_rad), sq.half_angle_deg, TOL);
    rast_quat_polar_rad bad = rast_quat_polar_rad_make(9, 9, V3(9, 9, 9));
    assert_int_equal(rast_quat_to_polar_rad(rast_quat_make(0, 0, 0, 0), &bad), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_pow_polar_rad(rast_quat_make(NAN, 0, 0, 0), 2, &bad),
                     RAST_EDEGENERATE);
    assert_near(bad.r, 9, 0.0);
    assert_int_equal(rast_quat_from_polar_rad(rast_quat_polar_rad_make(1, NAN, V3(1, 0, 0)), &back),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_quat_from_polar_rad(rast_quat_polar_rad_make(1, 1, V3(0, 0, 0)), &back),
                     RAST_EDEGENERATE);
}

static void ch5_matrix_method_row(void **state)
{
    (void)state;
    /* §5.4: a = 2 + 3i - j + 2k as the row (a0 a1 a2 a3) = (2 3 -1 2),
     * times M(b) for b = -1 + 2i + j - 3k, is ab = -1 + 2i + 16j - 3k. */
    rast_quat a = rast_quat_make(2, 3, -1, 2), b = rast_quat_make(-1, 2, 1, -3);
    rast_quat_row row = rast_quat_to_row(a);
    assert_near(row.a[0], 2, 0.0); /* a0, the scalar part w */
    assert_near(row.a[1], 3, 0.0);
    assert_near(row.a[2], -1, 0.0);
    assert_near(row.a[3], 2, 0.0);
    rast_quat_row made = rast_quat_row_make(2, 3, -1, 2);
    for (int k = 0; k < 4; k++) {
        assert_near(made.a[k], row.a[k], 0.0);
    }
    rast_quat ab = rast_quat_from_row(rast_quat_row_mul_mat4(row, rast_quat_product_matrix(b)));
    assert_quat_near(ab, rast_quat_make(-1, 2, 16, -3), 0.0);
    assert_quat_near(rast_quat_from_row(row), a, 0.0);
}

static void ch3_tut6_projection_then_crossing(void **state)
{
    (void)state;
    /* Tutorial 6: (5, 4, -6) from the origin onto 2x + 3y - z = 3. The
     * check, the image and the crossing of the line from the centre through
     * the point all take the centre and the plane first. */
    rast_vec3 c = V3(0, 0, 0), p = V3(5, 4, -6);
    rast_plane pl = rast_plane_make(2, 3, -1, 3);
    rast_projection_check k = rast_projection_possible(c, pl, p);
    assert_true(k.possible);
    assert_near(k.d_c, -3, 0.0);
    assert_near(k.d_p, 25, 0.0);
    rast_vec3 image, crossing;
    double t = 0;
    assert_ok(rast_project_point(c, pl, p, &image));
    assert_vec3_near(image, V3(15.0 / 28, 12.0 / 28, -18.0 / 28), TOL);
    assert_ok(rast_plane_intersect_line(pl, c, p, &t, &crossing));
    assert_near(t, k.d_c / (k.d_c - k.d_p), 0.0);
    assert_vec3_near(crossing, image, TOL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch2_tut13_in_degrees_per_second),
        cmocka_unit_test(ch2_tut11_axis_angle_round_trip),
        cmocka_unit_test(ch6_ex3_three_ways_through_a_point),
        cmocka_unit_test(ch6_ex1_half_angle_and_angle),
        cmocka_unit_test(ch5_polar_twins_agree),
        cmocka_unit_test(ch5_matrix_method_row),
        cmocka_unit_test(ch3_tut6_projection_then_crossing),
    };
    return cmocka_run_group_tests_name("api", tests, NULL, NULL);
}
