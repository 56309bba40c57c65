/* Properties every chapter 2 transform must have, checked on seeded random
 * inputs (PROPERTY_CASES each): rotations are orthonormal with det +1,
 * reflections are their own inverse with det -1, the trace method inverts
 * R_{θ,v}, fixed points stay fixed, align and look_at do what they say, and
 * degenerate input is refused. */
#include "check.h"

#include "rast/transform.h"

#include <math.h>

#define TIGHT 1e-9

static rast_vec3 v3(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

static rast_vec3 unit(rast_vec3 v)
{
    return rast_vec3_scale(v, 1.0 / rast_vec3_length(v));
}

/* r r^T = I and det r = +1 for the linear block of m, and m is affine with
 * no translation. */
static void assert_rotation(rast_mat4 m)
{
    rast_mat3 r = rast_mat4_linear(m);
    assert_mat3_near(rast_mat3_mul(r, rast_mat3_transpose(r)), rast_mat3_identity(), 1e-12);
    assert_near(rast_mat3_det(r), 1.0, 1e-12);
    assert_mat4_near(m, rast_mat4_from_mat3(r), 0.0);
}

static void rotations_are_orthonormal_with_det_plus_one(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(201);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 axis = rast_test_rng_direction(&rng);
        double deg = rast_test_rng_uniform(&rng, -720, 720);
        rast_mat4 r, r_rad;
        assert_ok(rast_mat4_rotate_axis(axis, deg, &r));
        assert_ok(rast_mat4_rotate_axis_rad(axis, rast_deg_to_rad(deg), &r_rad));
        assert_rotation(r);
        assert_mat4_near(r, r_rad, 1e-12);
        assert_rotation(rast_mat4_rotate_x(deg));
        assert_rotation(rast_mat4_rotate_y(deg));
        assert_rotation(rast_mat4_rotate_z(deg));
        assert_rotation(rast_mat4_tilt(deg, -0.5 * deg));
        /* R_{θ,v} about a coordinate axis is the canonical rotation (§2.4). */
        assert_ok(rast_mat4_rotate_axis(v3(0, 0, 2), deg, &r));
        assert_mat4_near(r, rast_mat4_rotate_z(deg), 1e-12);
        assert_mat4_near(r, rast_mat4_rotate_z_rad(rast_deg_to_rad(deg)), 1e-12);
        assert_ok(rast_mat4_rotate_axis(v3(0, 3, 0), deg, &r));
        assert_mat4_near(r, rast_mat4_rotate_y_rad(rast_deg_to_rad(deg)), 1e-12);
        assert_ok(rast_mat4_rotate_axis(v3(0.5, 0, 0), deg, &r));
        assert_mat4_near(r, rast_mat4_rotate_x(deg), 1e-12);
    }
}

static void reflections_are_involutions_with_det_minus_one(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(207);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 n = rast_vec3_scale(rast_test_rng_direction(&rng), 4.0);
        rast_vec3 p = rast_test_rng_vec3(&rng, -5, 5);
        rast_mat4 raw, m, m_unit;
        assert_ok(rast_mat4_reflect_origin(n, &raw));
        double k = rast_vec3_dot(n, n);
        assert_near(raw.m[3][3], k, 1e-12 * k);
        /* after dividing by the corner: det -1 and its own inverse */
        rast_mat4 scaled = rast_mat4_scale_by(raw, 1.0 / raw.m[3][3]);
        assert_near(rast_mat3_det(rast_mat4_linear(scaled)), -1.0, 1e-12);
        assert_mat4_near(rast_mat4_mul(scaled, scaled), rast_mat4_identity(), 1e-12);

        assert_ok(rast_mat4_reflect_plane(n, p, &m));
        assert_ok(rast_mat4_reflect_plane_unit(n, p, &m_unit));
        assert_mat4_near(rast_mat4_scale_by(m, 1.0 / m.m[3][3]), m_unit, 1e-12);
        assert_near(rast_mat3_det(rast_mat4_linear(m_unit)), -1.0, 1e-12);
        assert_mat4_near(rast_mat4_mul(m_unit, m_unit), rast_mat4_identity(), 1e-10);
        /* points of the plane stay put; the unnormalised form after w */
        rast_vec3 on = rast_vec3_add(p, rast_vec3_cross(n, rast_test_rng_vec3(&rng, -1, 1)));
        rast_vec3 got;
        assert_ok(rast_mat4_apply_point(m, on, &got));
        assert_vec3_near(got, on, TIGHT);
    }
}

static void angle_axis_round_trip(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(211);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 axis = unit(rast_test_rng_direction(&rng));
        double deg = rast_test_rng_uniform(&rng, 0.001, 179.999);
        rast_mat3 r;
        assert_ok(rast_mat3_rotate_axis(axis, deg, &r));
        double got_deg = -1;
        rast_vec3 got_axis;
        assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &got_deg));
        assert_near(got_deg, deg, 1e-9);
        assert_vec3_near(got_axis, axis, 1e-9);
        double got_rad = -1;
        assert_ok(rast_mat3_to_axis_angle_rad(r, &got_axis, &got_rad));
        assert_near(got_rad, rast_deg_to_rad(deg), 1e-11);
    }
}

/* The ends of the range, where one of sin θ and 1 - cos θ vanishes. */
static void angle_axis_near_0_and_180(void **state)
{
    (void)state;
    rast_vec3 axis = unit(v3(1, -2, 2)), got_axis;
    double deg = -1;
    rast_mat3 r;

    assert_ok(rast_mat3_to_axis_angle(rast_mat3_identity(), &got_axis, &deg));
    assert_near(deg, 0.0, 0.0);
    assert_vec3_near(got_axis, v3(0, 0, 0), 0.0);

    assert_ok(rast_mat3_rotate_axis(axis, 1e-6, &r));
    assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &deg));
    assert_near(deg, 1e-6, 1e-12);
    assert_vec3_near(got_axis, axis, 1e-6);

    /* Just short of 180°, sin θ still gives the sense. */
    const double near_half[] = {179.0, 179.9999, 179.9999999};
    for (size_t i = 0; i < sizeof near_half / sizeof near_half[0]; i++) {
        assert_ok(rast_mat3_rotate_axis(axis, near_half[i], &r));
        assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &deg));
        assert_near(deg, near_half[i], 1e-9);
        assert_vec3_near(got_axis, axis, 1e-9);
        assert_ok(rast_mat3_rotate_axis(rast_vec3_neg(axis), near_half[i], &r));
        assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &deg));
        assert_vec3_near(got_axis, rast_vec3_neg(axis), 1e-9);
    }
    /* At 180° exactly both senses are the same rotation; the component
     * largest in magnitude (here y) comes out positive. */
    rast_vec3 want = unit(v3(-1, 3, -2));
    assert_ok(rast_mat3_rotate_axis(want, 180, &r));
    assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &deg));
    assert_near(deg, 180.0, 1e-12);
    assert_vec3_near(got_axis, want, 1e-12);
    assert_ok(rast_mat3_rotate_axis(rast_vec3_neg(want), 180, &r));
    assert_ok(rast_mat3_to_axis_angle(r, &got_axis, &deg));
    assert_near(deg, 180.0, 1e-12);
    assert_vec3_near(got_axis, want, 1e-12);
}

static void rotation_through_point_fixes_its_axis(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(223);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 axis = rast_test_rng_direction(&rng);
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        double deg = rast_test_rng_uniform(&rng, -360, 360);
        rast_mat4 m;
        assert_ok(rast_mat4_rotate_axis_through(axis, p, deg, &m));
        rast_vec3 on = rast_vec3_add(p, rast_vec3_scale(axis, rast_test_rng_uniform(&rng, -5, 5)));
        rast_vec3 got;
        assert_ok(rast_mat4_apply_point(m, on, &got));
        assert_vec3_near(got, on, TIGHT);
        /* an off-axis point keeps its distance from the axis point, and the
         * direct form of A.2 agrees */
        rast_vec3 q = rast_test_rng_vec3(&rng, -10, 10), direct;
        assert_ok(rast_mat4_apply_point(m, q, &got));
        assert_near(rast_vec3_length(rast_vec3_sub(got, p)), rast_vec3_length(rast_vec3_sub(q, p)),
                    TIGHT);
        assert_ok(rast_vec3_rotate_axis_through(q, axis, p, deg, &direct));
        assert_vec3_near(direct, got, TIGHT);
        rast_mat4 m_rad;
        assert_ok(rast_mat4_rotate_axis_through_rad(axis, p, rast_deg_to_rad(deg), &m_rad));
        assert_mat4_near(m_rad, m, 1e-10);
    }
}

static void scale_about_fixes_its_centre(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(227);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 s = rast_test_rng_vec3(&rng, -3, 3);
        rast_vec3 c = rast_test_rng_vec3(&rng, -10, 10);
        rast_mat4 m = rast_mat4_scale_about(s, c);
        rast_mat4 chain[3] = {rast_mat4_translate(rast_vec3_neg(c)), rast_mat4_scale(s),
                              rast_mat4_translate(c)};
        assert_mat4_near(m, rast_mat4_chain(chain, 3), 1e-12);
        rast_vec3 got;
        assert_ok(rast_mat4_apply_point(m, c, &got));
        assert_vec3_near(got, c, 1e-12);
    }
}

static void align_maps_v_onto_u(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(229);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 v = rast_test_rng_direction(&rng);
        rast_vec3 u = rast_test_rng_direction(&rng);
        /* every tenth case parallel, every tenth opposite */
        if (i % 10 == 3) {
            u = rast_vec3_scale(v, 2.5);
        } else if (i % 10 == 7) {
            u = rast_vec3_scale(v, -0.5);
        }
        rast_mat4 m;
        assert_ok(rast_mat4_align(v, u, &m));
        assert_rotation(m);
        rast_vec3 got;
        assert_ok(rast_mat4_apply_point(m, unit(v), &got));
        assert_vec3_near(got, unit(u), 1e-12);
    }
}

static void look_at_canonical(void **state)
{
    (void)state;
    /* Eye on +z looking at the origin, y up: only a shift by -5 in z. */
    rast_mat4 m;
    assert_ok(rast_mat4_look_at(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), &m));
    assert_mat4_near(m, rast_mat4_translate(v3(0, 0, -5)), 1e-15);
    /* Eye on +x looking back at the origin: world -z is then to the right. */
    assert_ok(rast_mat4_look_at(v3(3, 0, 0), v3(0, 0, 0), v3(0, 2, 0), &m));
    rast_vec3 got;
    assert_ok(rast_mat4_apply_point(m, v3(0, 0, -1), &got));
    assert_vec3_near(got, v3(1, 0, -3), 1e-15);
}

static void look_at_maps_eye_to_origin_and_at_down_minus_z(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(233);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_vec3 eye = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 at = rast_vec3_add(eye, rast_vec3_scale(rast_test_rng_direction(&rng), 5));
        rast_vec3 up = rast_test_rng_direction(&rng);
        rast_vec3 f = rast_vec3_sub(at, eye);
        if (rast_vec3_length(rast_vec3_cross(unit(f), unit(up))) < 1e-3) {
            continue; /* too close to parallel for a meaningful check */
        }
        rast_mat4 m;
        assert_ok(rast_mat4_look_at(eye, at, up, &m));
        assert_rotation(rast_mat4_from_mat3(rast_mat4_linear(m)));
        rast_vec3 got;
        assert_ok(rast_mat4_apply_point(m, eye, &got));
        assert_vec3_near(got, v3(0, 0, 0), TIGHT);
        assert_ok(rast_mat4_apply_point(m, at, &got));
        assert_vec3_near(got, v3(0, 0, -rast_vec3_length(f)), TIGHT);
        /* up lands in the upper half of the eye's yz plane */
        rast_vec3 up_eye = rast_vec3_mul_mat3(up, rast_mat4_linear(m));
        assert_near(up_eye.x, 0.0, 1e-12);
        assert_true(up_eye.y > 0.0);
    }
}

static void degenerate_inputs_are_refused(void **state)
{
    (void)state;
    const rast_vec3 bad[] = {{0, 0, 0}, {NAN, 1, 0}, {1, INFINITY, 0}};
    rast_mat4 sentinel = rast_mat4_scale(v3(7, 7, 7)), m = sentinel;
    rast_mat3 r3 = rast_mat3_identity();
    rast_vec3 p = v3(7, 7, 7), ok_v = v3(1, 2, 3);
    rast_plane pl;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(rast_mat4_rotate_axis(bad[i], 30, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_rotate_axis_rad(bad[i], 0.5, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat3_rotate_axis(bad[i], 30, &r3), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_rotate_axis_through(bad[i], ok_v, 30, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_vec3_rotate_axis_through(ok_v, bad[i], ok_v, 30, &p),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_rigid_rotation_rad(bad[i], 3, 5, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_reflect_origin(bad[i], &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_reflect_plane(bad[i], ok_v, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_reflect_plane_unit(bad[i], ok_v, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_align(bad[i], ok_v, &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_align(ok_v, bad[i], &m), RAST_EDEGENERATE);
        assert_int_equal(rast_mat4_look_at(ok_v, v3(0, 0, 0), bad[i], &m), RAST_EDEGENERATE);
    }
    /* a NaN angle or point is an invalid argument rather than a degenerate axis */
    assert_int_equal(rast_mat4_rotate_axis(ok_v, NAN, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_rotate_axis_through(ok_v, v3(NAN, 0, 0), 10, &m), RAST_EINVAL);
    /* look_at: eye = at, and up along the view direction */
    assert_int_equal(rast_mat4_look_at(ok_v, ok_v, v3(0, 1, 0), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_look_at(v3(0, 0, 0), v3(0, 5, 0), v3(0, -2, 0), &m),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_plane_mirror(ok_v, ok_v, &pl), RAST_EDEGENERATE);
    /* nothing above wrote to its output */
    assert_mat4_near(m, sentinel, 0.0);
    assert_mat3_near(r3, rast_mat3_identity(), 0.0);
    assert_vec3_near(p, v3(7, 7, 7), 0.0);

    /* not rotations: a scale, a reflection (det -1), a NaN entry */
    double deg = -1;
    rast_vec3 axis = v3(7, 7, 7);
    rast_mat4 refl;
    assert_ok(rast_mat4_reflect_origin_unit(v3(0, 0, 1), &refl));
    rast_mat3 not_rot[3] = {rast_mat3_scale_by(rast_mat3_identity(), 2.0), rast_mat4_linear(refl),
                            rast_mat3_identity()};
    not_rot[2].m[1][0] = NAN;
    for (size_t i = 0; i < 3; i++) {
        assert_int_equal(rast_mat3_to_axis_angle(not_rot[i], &axis, &deg), RAST_EDEGENERATE);
    }
    assert_near(deg, -1, 0.0);
    assert_vec3_near(axis, v3(7, 7, 7), 0.0);
}

/* Finite inputs whose products overflow give RAST_EINVAL, never an
 * infinity or a NaN, and leave the output as it was. */
static void overflowing_inputs_are_refused(void **state)
{
    (void)state;
    rast_vec3 far = v3(1e308, 1e308, 1e308), axis = v3(1, 2, 3);
    rast_mat4 sentinel = rast_mat4_identity(), m = sentinel;
    assert_int_equal(rast_mat4_reflect_plane(axis, far, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_reflect_plane_unit(axis, v3(1e308, 0, 0), &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_look_at(v3(1e308, 0, 0), v3(-1e308, 1e308, 0), v3(0, 0, 1), &m),
                     RAST_EDEGENERATE); /* eye - at overflows: no direction */
    assert_mat4_near(m, sentinel, 0.0);
    rast_vec3 p = v3(7, 7, 7);
    assert_int_equal(rast_vec3_rotate_axis_through(far, axis, rast_vec3_neg(far), 30, &p),
                     RAST_EINVAL);
    assert_vec3_near(p, v3(7, 7, 7), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rotations_are_orthonormal_with_det_plus_one),
        cmocka_unit_test(reflections_are_involutions_with_det_minus_one),
        cmocka_unit_test(angle_axis_round_trip),
        cmocka_unit_test(angle_axis_near_0_and_180),
        cmocka_unit_test(rotation_through_point_fixes_its_axis),
        cmocka_unit_test(scale_about_fixes_its_centre),
        cmocka_unit_test(align_maps_v_onto_u),
        cmocka_unit_test(look_at_canonical),
        cmocka_unit_test(look_at_maps_eye_to_origin_and_at_down_minus_z),
        cmocka_unit_test(degenerate_inputs_are_refused),
        cmocka_unit_test(overflowing_inputs_are_refused),
    };
    return cmocka_run_group_tests_name("transform_props", tests, NULL, NULL);
}
