/* The divide by w and the viewport matrix T (notes §3.2.4). */
#include "check.h"

#include "pipeline/stages.h"
#include "rast/projection.h"

#include <math.h>

static rast_clip_vertex cv(double x, double y, double z, double w)
{
    rast_clip_vertex v = {rast_vec4_make(x, y, z, w), {1, 1, 1, 1}};
    return v;
}

static void ch3_notes_example_divide(void **state)
{
    (void)state;
    /* Notes §3.2.4, n = 2, f = 4: (3, -2, -3) . N = (3, -2, -1, 3). */
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(2, 4, &n));
    rast_vec4 c = rast_vec4_mul_mat4(rast_vec4_make(3, -2, -3, 1), n);
    assert_near(c.x, 3, 1e-15);
    assert_near(c.z, -1, 1e-15);
    assert_near(c.w, 3, 1e-15);
    rast_vec3 cube;
    assert_ok(rast_perspective_divide(c, &cube));
    assert_vec3_near(cube, rast_vec3_make(1, -2.0 / 3.0, -1.0 / 3.0), 1e-15);
    c = rast_vec4_mul_mat4(rast_vec4_make(-2.4, 0.5, -2.6, 1), n);
    assert_ok(rast_perspective_divide(c, &cube));
    assert_vec3_near(cube, rast_vec3_make(-0.923, 0.192, 0.077), 0.0005);
}

static void t_maps_the_cube_onto_the_viewport(void **state)
{
    (void)state;
    const double zr = 16777215.0;
    rast_mat4 t = rast_mat4_viewport(200, 100, zr, 110, 60); /* centre (110, 60) */
    rast_window_vertex w;
    /* The cube's corners: lower left near (-1, -1, +1) and upper right far. */
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(-2, -2, 2, 2), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 10, 1e-12);
    assert_near(w.y, 10, 1e-12);
    assert_near(w.z, zr, 1e-6); /* near -> ZR */
    assert_near(w.oow, 0.5, 0);
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(1, 1, -1, 1), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 210, 1e-12);
    assert_near(w.y, 110, 1e-12); /* y up: +1 is the top */
    assert_near(w.z, 0, 1e-6);    /* far -> 0 */
    /* The centre. */
    assert_ok(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0, 0, 4), {0, 0, 0, 0}}, &t, &w));
    assert_near(w.x, 110, 1e-12);
    assert_near(w.y, 60, 1e-12);
    assert_near(w.z, zr / 2, 1e-6);
}

static void t_is_the_general_matrix(void **state)
{
    (void)state;
    /* The stage multiplies by whatever T is, so a T that is not the notes'
     * plain scale-and-translate is honoured (no shortcut formula). */
    rast_mat4 t = rast_mat4_viewport(100, 100, 1000, 50, 50);
    t.m[1][0] = 10; /* a shear: x' gains 10 y */
    rast_window_vertex w;
    assert_ok(rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0.5, 0, 1), {0, 0, 0, 0}},
                                  &t, &w));
    assert_near(w.x, 55, 1e-12);
}

static void no_division_by_zero(void **state)
{
    (void)state;
    rast_mat4 t = rast_mat4_viewport(100, 100, 1000, 50, 50);
    rast_window_vertex w = {7, 7, 7, 7, {0, 0, 0, 0}};
    assert_int_equal(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(0, 0, 0, 0), {0, 0, 0, 0}}, &t, &w),
        RAST_EDEGENERATE);
    assert_int_equal(
        rast_viewport_stage(&(rast_clip_vertex){rast_vec4_make(1, 1, 1, -2), {0, 0, 0, 0}}, &t, &w),
        RAST_EDEGENERATE);
    assert_int_equal(rast_viewport_stage(
                         &(rast_clip_vertex){rast_vec4_make(NAN, 1, 1, 2), {0, 0, 0, 0}}, &t, &w),
                     RAST_EDEGENERATE);
    assert_near(w.x, 7, 0); /* untouched */
    rast_vec3 cube;
    assert_int_equal(rast_perspective_divide(rast_vec4_make(1, 2, 3, 1e-320), &cube),
                     RAST_EDEGENERATE); /* the quotient overflows */
}

static void colour_passes_through(void **state)
{
    (void)state;
    rast_mat4 t = rast_mat4_viewport(8, 8, 1, 4, 4);
    rast_clip_vertex v = cv(0, 0, 0, 2);
    v.color = (rast_color){0.25, 0.5, 0.75, 1};
    rast_window_vertex w;
    assert_ok(rast_viewport_stage(&v, &t, &w));
    assert_near(w.color.g, 0.5, 0);
    assert_near(w.oow, 0.5, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch3_notes_example_divide),
        cmocka_unit_test(t_maps_the_cube_onto_the_viewport),
        cmocka_unit_test(t_is_the_general_matrix),
        cmocka_unit_test(no_division_by_zero),
        cmocka_unit_test(colour_passes_through),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
