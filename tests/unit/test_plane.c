/* Planes a x + b y + c z = d (rast/vec.h): the constructor, the notes'
 * "distance", normalisation, and the crossing of a line or a segment with a
 * plane, on the numbers of notes §3.2.1 and §3.2.3. */
#include "check.h"

#include "rast/vec.h"

#include <math.h>

#define V3(x, y, z) rast_vec3_make((x), (y), (z))

static void assert_plane_near(rast_plane p, double a, double b, double c, double d, double tol)
{
    assert_near(p.a, a, tol);
    assert_near(p.b, b, tol);
    assert_near(p.c, c, tol);
    assert_near(p.d, d, tol);
}

static void plane_make_and_eval(void **state)
{
    (void)state;
    /* §3.2.3 example 1: x - 2y - 3z = 4, C(1, 2, 1), P(2, -3, 4):
     * D_C = -10, D_P = -8. */
    rast_plane pl = rast_plane_make(1, -2, -3, 4);
    assert_plane_near(pl, 1, -2, -3, 4, 0.0);
    assert_near(rast_plane_eval(pl, V3(1, 2, 1)), -10.0, 0.0);
    assert_near(rast_plane_eval(pl, V3(2, -3, 4)), -8.0, 0.0);
    assert_vec3_near(rast_plane_normal(pl), V3(1, -2, -3), 0.0);
    /* The same plane through its image point (6, -23, 16). */
    rast_plane through = rast_plane_through(V3(1, -2, -3), V3(6, -23, 16));
    assert_plane_near(through, 1, -2, -3, 4, 0.0);
}

static void ch3_general_distance(void **state)
{
    (void)state;
    /* The notes' distance D = (a x + b y + c z - d) / √(a² + b² + c²): for
     * example 1 the centre is 10/√14 from the plane, P 8/√14, on one side. */
    rast_plane pl = rast_plane_make(1, -2, -3, 4);
    double d = 0;
    assert_ok(rast_plane_distance(pl, V3(1, 2, 1), &d));
    assert_near(d, -10 / sqrt(14), 1e-15);
    assert_ok(rast_plane_distance(pl, V3(2, -3, 4), &d));
    assert_near(d, -8 / sqrt(14), 1e-15);
    /* Example 2: 3x - y + z = 5, centre (2, 3, 4): D_C = 2, so 2/√11. */
    assert_ok(rast_plane_distance(rast_plane_make(3, -1, 1, 5), V3(2, 3, 4), &d));
    assert_near(d, 2 / sqrt(11), 1e-15);
    d = 7;
    assert_int_equal(rast_plane_distance(rast_plane_make(0, 0, 0, 1), V3(1, 1, 1), &d),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_plane_distance(pl, V3(NAN, 0, 0), &d), RAST_EINVAL);
    assert_near(d, 7.0, 0.0);
}

static void plane_normalize(void **state)
{
    (void)state;
    /* Ch. 2 tutorial 9's answer x + y - 2z = 7, scaled to a unit normal:
     * divided by √6. Any multiple of it normalises to the same plane. */
    rast_plane u, v;
    assert_ok(rast_plane_normalize(rast_plane_make(1, 1, -2, 7), &u));
    assert_plane_near(u, 1 / sqrt(6), 1 / sqrt(6), -2 / sqrt(6), 7 / sqrt(6), 1e-15);
    assert_ok(rast_plane_normalize(rast_plane_make(2, 2, -4, 14), &v));
    assert_plane_near(v, u.a, u.b, u.c, u.d, 1e-15);
    /* Then eval is the distance: the origin is d = 7/√6 behind the plane. */
    assert_near(rast_plane_eval(u, V3(0, 0, 0)), -7 / sqrt(6), 1e-15);
    /* A negative multiple flips the normal (and the sides). */
    assert_ok(rast_plane_normalize(rast_plane_make(-1, -1, 2, -7), &v));
    assert_plane_near(v, -u.a, -u.b, -u.c, -u.d, 1e-15);
    /* Huge normals do not overflow to a zero plane. */
    assert_ok(rast_plane_normalize(rast_plane_make(3e200, 0, 4e200, 5e200), &v));
    assert_plane_near(v, 0.6, 0, 0.8, 1, 1e-15);
    v = rast_plane_make(9, 9, 9, 9);
    assert_int_equal(rast_plane_normalize(rast_plane_make(0, 0, 0, 1), &v), RAST_EDEGENERATE);
    assert_int_equal(rast_plane_normalize(rast_plane_make(NAN, 0, 1, 1), &v), RAST_EDEGENERATE);
    assert_int_equal(rast_plane_normalize(rast_plane_make(0, 0, 1, INFINITY), &v), RAST_EINVAL);
    assert_plane_near(v, 9, 9, 9, 9, 0.0);
}

static void ch3_general_ex1_line_meets_plane(void **state)
{
    (void)state;
    /* The line from C(1, 2, 1) through P(2, -3, 4) meets x - 2y - 3z = 4 at
     * t* = D_C / (D_C - D_P) = -10 / -2 = 5, at the printed image
     * (6, -23, 16): beyond P, so C and P are on one side and |D_C| > |D_P|. */
    rast_plane pl = rast_plane_make(1, -2, -3, 4);
    double t = 0;
    rast_vec3 x;
    assert_ok(rast_plane_intersect_line(pl, V3(1, 2, 1), V3(2, -3, 4), &t, &x));
    assert_near(t, 5.0, 0.0);
    assert_vec3_near(x, V3(6, -23, 16), 1e-12);
    /* Either output may be left out. */
    assert_ok(rast_plane_intersect_line(pl, V3(1, 2, 1), V3(2, -3, 4), NULL, &x));
    assert_ok(rast_plane_intersect_line(pl, V3(1, 2, 1), V3(2, -3, 4), &t, NULL));
    /* As a segment from C to P it does not reach the plane. */
    bool hit = true;
    t = 7;
    assert_ok(rast_plane_intersect_segment(pl, V3(1, 2, 1), V3(2, -3, 4), &hit, &t, &x));
    assert_false(hit);
    assert_near(t, 7.0, 0.0);
}

static void ch3_general_ex2_segment_meets_plane(void **state)
{
    (void)state;
    /* Example 2: from the centre (2, 3, 4), D_C = 2, to (2, 4, -1), D_P = -4,
     * onto 3x - y + z = 5: opposite sides, t = 2/6 = 1/3, at the printed
     * image (2, 10/3, 7/3). */
    rast_plane pl = rast_plane_make(3, -1, 1, 5);
    bool hit = false;
    double t = 0;
    rast_vec3 x;
    assert_ok(rast_plane_intersect_segment(pl, V3(2, 3, 4), V3(2, 4, -1), &hit, &t, &x));
    assert_true(hit);
    assert_near(t, 1.0 / 3.0, 1e-15);
    assert_vec3_near(x, V3(2, 10.0 / 3.0, 7.0 / 3.0), 1e-12);
    /* The other point, (-3, 6, 4) with D_P = -16: t = 2/18 = 1/9, at
     * (13/9, 10/3, 4). */
    assert_ok(rast_plane_intersect_segment(pl, V3(2, 3, 4), V3(-3, 6, 4), &hit, &t, &x));
    assert_true(hit);
    assert_near(t, 1.0 / 9.0, 1e-15);
    assert_vec3_near(x, V3(13.0 / 9.0, 10.0 / 3.0, 4), 1e-12);
}

static void ch3_persp_ex2b_segment_crosses_the_centre_plane(void **state)
{
    (void)state;
    /* §3.2.1 example 2(b) with D = 1 (docs/errata.md#ch3-per-ex2b): the
     * segment from P1(-1, 1, -2) to P2(2, -2, 0) crosses z = -D, the plane
     * of the centre of projection, half way, at (0.5, -0.5, -1): so no
     * single image segment joins the two images. */
    rast_plane centre_plane = rast_plane_make(0, 0, 1, -1);
    bool hit = false;
    double t = 0;
    rast_vec3 x;
    assert_ok(
        rast_plane_intersect_segment(centre_plane, V3(-1, 1, -2), V3(2, -2, 0), &hit, &t, &x));
    assert_true(hit);
    assert_near(t, 0.5, 0.0);
    assert_vec3_near(x, V3(0.5, -0.5, -1), 0.0);
}

static void segment_ends_and_parallels(void **state)
{
    (void)state;
    rast_plane z0 = rast_plane_make(0, 0, 1, 0);
    bool hit = false;
    double t = 9;
    rast_vec3 x;
    /* An end on the plane is a hit, at exactly t = 0 or 1 and that end. */
    assert_ok(rast_plane_intersect_segment(z0, V3(1, 2, 3), V3(4, 5, 0), &hit, &t, &x));
    assert_true(hit);
    assert_near(t, 1.0, 0.0);
    assert_vec3_near(x, V3(4, 5, 0), 0.0);
    assert_ok(rast_plane_intersect_segment(z0, V3(1, 2, 0), V3(4, 5, 6), &hit, &t, &x));
    assert_true(hit);
    assert_near(t, 0.0, 0.0);
    assert_vec3_near(x, V3(1, 2, 0), 0.0);
    /* Parallel and off the plane: no hit; as a line: no single point. */
    assert_ok(rast_plane_intersect_segment(z0, V3(0, 0, 1), V3(5, 5, 1), &hit, &t, &x));
    assert_false(hit);
    assert_int_equal(rast_plane_intersect_line(z0, V3(0, 0, 1), V3(5, 5, 1), &t, &x),
                     RAST_EDEGENERATE);
    /* In the plane, or a point: no single crossing. */
    assert_int_equal(rast_plane_intersect_segment(z0, V3(0, 0, 0), V3(5, 5, 0), &hit, &t, &x),
                     RAST_EDEGENERATE);
    assert_int_equal(rast_plane_intersect_line(z0, V3(1, 1, 1), V3(1, 1, 1), &t, &x),
                     RAST_EDEGENERATE);
    /* A line meets the plane behind p0 too (t < 0). */
    assert_ok(rast_plane_intersect_line(z0, V3(0, 0, 1), V3(0, 1, 2), &t, &x));
    assert_near(t, -1.0, 0.0);
    assert_vec3_near(x, V3(0, -1, 0), 0.0);
}

static void intersection_rejects_bad_input(void **state)
{
    (void)state;
    rast_plane z0 = rast_plane_make(0, 0, 1, 0);
    bool hit = false;
    double t = 9;
    rast_vec3 x = V3(9, 9, 9);
    assert_int_equal(
        rast_plane_intersect_line(rast_plane_make(0, 0, 0, 1), V3(0, 0, 1), V3(0, 0, -1), &t, &x),
        RAST_EDEGENERATE);
    assert_int_equal(rast_plane_intersect_line(z0, V3(NAN, 0, 1), V3(0, 0, -1), &t, &x),
                     RAST_EINVAL);
    assert_int_equal(rast_plane_intersect_segment(rast_plane_make(0, 0, 1, INFINITY), V3(0, 0, 1),
                                                  V3(0, 0, -1), &hit, &t, &x),
                     RAST_EINVAL);
    /* A line nearly parallel to the plane meets it too far away. */
    assert_int_equal(rast_plane_intersect_line(z0, V3(0, 0, 1), V3(1e300, 0, 1 - 1e-16), &t, &x),
                     RAST_EINVAL);
    assert_near(t, 9.0, 0.0);
    assert_vec3_near(x, V3(9, 9, 9), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plane_make_and_eval),
        cmocka_unit_test(ch3_general_distance),
        cmocka_unit_test(plane_normalize),
        cmocka_unit_test(ch3_general_ex1_line_meets_plane),
        cmocka_unit_test(ch3_general_ex2_segment_meets_plane),
        cmocka_unit_test(ch3_persp_ex2b_segment_crosses_the_centre_plane),
        cmocka_unit_test(segment_ends_and_parallels),
        cmocka_unit_test(intersection_rejects_bad_input),
    };
    return cmocka_run_group_tests_name("plane", tests, NULL, NULL);
}
