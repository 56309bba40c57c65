/* Rotation in the plane (rast/viewing2d.h): the matrix of a turn by an
 * angle, the angle back from a rotated window, and the constructors of the
 * windows chapter 1 builds, on the numbers of ch. 1 example 3 and tutorials
 * 6 to 8. */
#include "check.h"

#include "rast/vec.h"
#include "rast/viewing2d.h"

#include <math.h>

#define V2(x, y) rast_vec2_make((x), (y))
#define TOL      1e-12

static rast_vec2 map(rast_mat3 m, rast_vec2 p)
{
    rast_vec2 out = V2(NAN, NAN);
    assert_ok(rast_mat3_apply_point(m, p, &out));
    return out;
}

/* Example 3: A(1,1), B(5,3), C(4,5), D(0,3), A to the lower left. */
static rast_rotated_window ex3(int along_x)
{
    return rast_rotated_window_make(V2(1, 1), V2(5, 3), V2(4, 5), V2(0, 3), 0, along_x);
}

static void rotate2_is_the_notes_r_b(void **state)
{
    (void)state;
    /* Example 3 rotates by -θ with tan θ = 1/2: R_B = (2/√5, -1/√5; 1/√5, 2/√5). */
    const double r5 = sqrt(5.0);
    rast_mat3 r_b = MAT3(2 / r5, -1 / r5, 0, 1 / r5, 2 / r5, 0, 0, 0, 1);
    assert_mat3_near(rast_mat3_rotate2_rad(-atan(0.5)), r_b, TOL);
    assert_mat3_near(rast_mat3_rotate2(-rast_rad_to_deg(atan(0.5))), r_b, TOL);
    /* It is the stage r of the rotated-window map, and R_B of the edge AB. */
    rast_rotated_window w = ex3(1);
    rast_rotated_window_stages st;
    assert_ok(rast_rotated_window_stages_make(&w, rast_rect2_unit(), &st));
    assert_mat3_near(st.r, r_b, TOL);
    rast_mat3 onto;
    assert_ok(rast_mat3_rotate2_onto_x(V2(4, 2), &onto));
    assert_mat3_near(onto, r_b, TOL);
}

static void rotate2_turns_anticlockwise(void **state)
{
    (void)state;
    /* Whole quarter turns are exact in degrees, as R_z(90) is. */
    assert_mat3_near(rast_mat3_rotate2(90), MAT3(0, 1, 0, -1, 0, 0, 0, 0, 1), 0.0);
    assert_mat3_near(rast_mat3_rotate2(-180), MAT3(-1, 0, 0, 0, -1, 0, 0, 0, 1), 0.0);
    assert_vec2_near(map(rast_mat3_rotate2(90), V2(1, 0)), V2(0, 1), 0.0);
    assert_mat3_near(rast_mat3_rotate2(30), rast_mat3_rotate2_rad(RAST_PI / 6), 1e-15);
    /* The same turn as rast_vec2_rotate, the complex multiplication. */
    const double angles[] = {-200, -45, 12.5, 105, 359};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        rast_vec2 p = V2(2.5, -1.25), q;
        assert_ok(rast_vec2_rotate(p, angles[i], &q));
        assert_vec2_near(map(rast_mat3_rotate2(angles[i]), p), q, TOL);
    }
    /* Composed turns add. */
    assert_mat3_near(rast_mat3_mul(rast_mat3_rotate2(20), rast_mat3_rotate2(50)),
                     rast_mat3_rotate2(70), TOL);
}

static void rotated_window_angle_of_the_notes_windows(void **state)
{
    (void)state;
    double deg = 0, rad = 0;
    /* Example 3: AB = (4, 2), tan θ = 1/2, θ ≈ 26.57°. */
    rast_rotated_window w = ex3(1);
    assert_ok(rast_rotated_window_angle(&w, &deg));
    assert_near(deg, 26.57, 0.005);
    assert_ok(rast_rotated_window_angle_rad(&w, &rad));
    assert_near(rad, atan(0.5), 1e-15);
    /* With AD = (-1, 2) along the x axis instead: 180° - atan 2. */
    w = ex3(3);
    assert_ok(rast_rotated_window_angle(&w, &deg));
    assert_near(deg, 180 - rast_rad_to_deg(atan(2.0)), 1e-12);
    /* Tutorial 7: A(0,5), B(2,7), AB along x: 45°. */
    rast_rotated_window t7 =
        rast_rotated_window_make(V2(0, 5), V2(2, 7), V2(0, 9), V2(-2, 7), 0, 1);
    assert_ok(rast_rotated_window_angle(&t7, &deg));
    assert_near(deg, 45.0, 1e-12);
    /* Tutorial 8: A(1,3), D(4,0), AD along x: -45°. */
    rast_rotated_window t8 = rast_rotated_window_make(V2(1, 3), V2(3, 5), V2(6, 2), V2(4, 0), 0, 3);
    assert_ok(rast_rotated_window_angle(&t8, &deg));
    assert_near(deg, -45.0, 1e-12);
}

static void rotated_window_angle_undoes_stage_r(void **state)
{
    (void)state;
    /* For every choice of corners, turning by -θ is the map's own stage r. */
    rast_rotated_window ws[] = {
        ex3(1), ex3(3), rast_rotated_window_make(V2(0, 5), V2(2, 7), V2(0, 9), V2(-2, 7), 2, 1),
        rast_rotated_window_make(V2(1, 3), V2(3, 5), V2(6, 2), V2(4, 0), 3, 2)};
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; i++) {
        double rad = 0;
        rast_rotated_window_stages st;
        assert_ok(rast_rotated_window_angle_rad(&ws[i], &rad));
        assert_ok(rast_rotated_window_stages_make(&ws[i], rast_rect2_unit(), &st));
        assert_mat3_near(rast_mat3_rotate2_rad(-rad), st.r, TOL);
    }
}

static void rotated_window_angle_rejects(void **state)
{
    (void)state;
    double deg = 7;
    rast_rotated_window bad_index = ex3(2); /* C is not A's neighbour */
    assert_int_equal(rast_rotated_window_angle(&bad_index, &deg), RAST_EINVAL);
    rast_rotated_window kite =
        rast_rotated_window_make(V2(0, 0), V2(4, 0), V2(4, 3), V2(0, 2), 0, 1);
    assert_int_equal(rast_rotated_window_angle(&kite, &deg), RAST_EDEGENERATE);
    rast_rotated_window point =
        rast_rotated_window_make(V2(1, 1), V2(1, 1), V2(1, 1), V2(1, 1), 0, 1);
    assert_int_equal(rast_rotated_window_angle_rad(&point, &deg), RAST_EDEGENERATE);
    assert_near(deg, 7.0, 0.0);
}

static void constructors_fill_every_field(void **state)
{
    (void)state;
    rast_rotated_window w = ex3(1);
    rast_rotated_window literal = {{{1, 1}, {5, 3}, {4, 5}, {0, 3}}, 0, 1};
    for (int i = 0; i < 4; i++) {
        assert_vec2_near(w.corner[i], literal.corner[i], 0.0);
    }
    assert_int_equal(w.lower_left, 0);
    assert_int_equal(w.along_x, 1);
    /* Tutorial 6: the circle (1, 1) r 5 onto (0.5, 0.5) r 0.5. */
    rast_circle2 c = rast_circle2_make(1, 1, 5);
    assert_near(c.cx, 1, 0.0);
    assert_near(c.cy, 1, 0.0);
    assert_near(c.r, 5, 0.0);
    rast_mat3 m;
    assert_ok(rast_mat3_circle_window_to_viewport(c, rast_circle2_make(0.5, 0.5, 0.5), &m));
    assert_mat3_near(m, MAT3(0.1, 0, 0, 0, 0.1, 0, 0.4, 0.4, 1), TOL);
    rast_rect2 b = rast_circle2_bounding_square(c);
    assert_true(b.xmin == -4 && b.ymin == -4 && b.xmax == 6 && b.ymax == 6);
    assert_false(rast_rect2_is_valid(rast_circle2_bounding_square(rast_circle2_make(0, 0, 0))));
    rast_ellipse2 e = rast_ellipse2_make(1, 2, 3, 4);
    assert_true(e.cx == 1 && e.cy == 2 && e.rx == 3 && e.ry == 4);
    /* On the curve is inside: (4, 2) and (1, 6) on e, (1, 6.01) not. */
    assert_true(rast_ellipse2_contains(e, rast_vec2_make(4, 2)));
    assert_true(rast_ellipse2_contains(e, rast_vec2_make(1, 6)));
    assert_false(rast_ellipse2_contains(e, rast_vec2_make(1, 6.01)));
    assert_false(rast_ellipse2_contains(e, rast_vec2_make(NAN, 2)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rotate2_is_the_notes_r_b),
        cmocka_unit_test(rotate2_turns_anticlockwise),
        cmocka_unit_test(rotated_window_angle_of_the_notes_windows),
        cmocka_unit_test(rotated_window_angle_undoes_stage_r),
        cmocka_unit_test(rotated_window_angle_rejects),
        cmocka_unit_test(constructors_fill_every_field),
    };
    return cmocka_run_group_tests_name("rotate2", tests, NULL, NULL);
}
