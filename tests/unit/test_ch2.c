/* Chapter 2 of the notes, 3D transformations: the worked examples of §2.5-
 * §2.7 and the tutorial answers, each checked to the precision the notes
 * print (half a unit of the last printed digit; surds and fractions to 1e-9).
 * Where docs/errata.md lists a misprint the correct value is pinned. */
#include "check.h"

#include "rast/transform.h"

#include <math.h>

#define TIGHT 1e-9
#define SQ2   1.41421356237309504880 /* √2 */

/* P . M for one point, divided by w. */
static rast_vec3 apply(rast_mat4 m, double x, double y, double z)
{
    rast_vec3 out = rast_vec3_make(NAN, NAN, NAN);
    assert_ok(rast_mat4_apply_point(m, rast_vec3_make(x, y, z), &out));
    return out;
}

static rast_vec3 v3(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

/* §2.5 example: the tilt R_x R_y, in general and with the order swapped. */
static void ch2_tilt(void **state)
{
    (void)state;
    const double angles[][2] = {{20, 50}, {-35, 110}, {72, -15}};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        double tx = rast_deg_to_rad(angles[i][0]), ty = rast_deg_to_rad(angles[i][1]);
        double cx = cos(tx), sx = sin(tx), cy = cos(ty), sy = sin(ty);
        /* Entry (2,3) is sinθx·cosθy; the print has sinθx·sinθy
         * (docs/errata.md#ch2-tilt). */
        rast_mat4 expected = MAT4(cy, 0, -sy, 0,           /* */
                                  sx * sy, cx, sx * cy, 0, /* */
                                  cx * sy, -sx, cx * cy, 0, 0, 0, 0, 1);
        rast_mat4 tilt = rast_mat4_tilt(angles[i][0], angles[i][1]);
        assert_mat4_near(tilt, expected, 1e-12);
        assert_mat4_near(rast_mat4_tilt_rad(tx, ty), expected, 1e-12);
        assert_mat4_near(
            rast_mat4_mul(rast_mat4_rotate_x(angles[i][0]), rast_mat4_rotate_y(angles[i][1])),
            expected, 1e-12);
        assert_true(fabs(tilt.m[1][2] - sx * sy) > 0.01);
        /* The order matters: R_y R_x is a different matrix. */
        rast_mat4 swapped =
            rast_mat4_mul(rast_mat4_rotate_y(angles[i][1]), rast_mat4_rotate_x(angles[i][0]));
        assert_true(rast_mat4_max_diff(tilt, swapped) > 0.1);
    }
}

/* §2.6 example (i): the pyramid OBCD turned 45° about j + k through O. */
static void ch2_ex_pyramid_i(void **state)
{
    (void)state;
    rast_mat4 r;
    assert_ok(rast_mat4_rotate_axis(v3(0, 1, 1), 45, &r));
    double h = 0.5, p = 0.5 * (1 + 1 / SQ2), q = 0.5 * (1 - 1 / SQ2);
    assert_mat4_near(r, MAT4(1 / SQ2, h, -h, 0, -h, p, q, 0, h, q, p, 0, 0, 0, 0, 1), TIGHT);

    assert_vec3_near(apply(r, 0, 0, 0), v3(0, 0, 0), TIGHT);
    assert_vec3_near(apply(r, 1, 0, 0), v3(1 / SQ2, h, -h), TIGHT);
    assert_vec3_near(apply(r, 0, 1, 0), v3(-h, p, q), TIGHT);
    assert_vec3_near(apply(r, 0, 0, 1), v3(h, q, p), TIGHT);
    /* as printed: O'(0,0,0), B'(0.707,0.5,-0.5), C'(-0.5,0.854,0.146), D'(0.5,0.146,0.854) */
    assert_vec3_near(apply(r, 1, 0, 0), v3(0.707, 0.5, -0.5), 0.0005);
    assert_vec3_near(apply(r, 0, 1, 0), v3(-0.5, 0.854, 0.146), 0.0005);
    assert_vec3_near(apply(r, 0, 0, 1), v3(0.5, 0.146, 0.854), 0.0005);
}

/* §2.6 example (ii): the same turn about the parallel axis through C(0,1,0). */
static void ch2_ex_pyramid_ii(void **state)
{
    (void)state;
    rast_mat4 r;
    assert_ok(rast_mat4_rotate_axis_through(v3(0, 1, 1), v3(0, 1, 0), 45, &r));
    double q = 0.5 * (1 - 1 / SQ2), e = 1 / (2 * SQ2);
    assert_vec3_near(apply(r, 0, 0, 0), v3(0.5, q, -q), TIGHT);
    assert_vec3_near(apply(r, 1, 0, 0), v3(1 / SQ2 + 0.5, 1 - e, -1 + e), TIGHT);
    assert_vec3_near(apply(r, 0, 1, 0), v3(0, 1, 0), TIGHT);
    assert_vec3_near(apply(r, 0, 0, 1), v3(1, 1 - 1 / SQ2, 1 / SQ2), TIGHT);
    /* as printed */
    assert_vec3_near(apply(r, 0, 0, 0), v3(0.5, 0.146, -0.146), 0.0005);
    assert_vec3_near(apply(r, 1, 0, 0), v3(1.207, 0.646, -0.646), 0.0005);
    assert_vec3_near(apply(r, 0, 1, 0), v3(0, 1, 0), 0.0005);
    assert_vec3_near(apply(r, 0, 0, 1), v3(1, 0.293, 0.707), 0.0005);
    /* T_-p . R . T_p, the chain the notes multiply out. */
    rast_mat4 rot,
        chain[3] = {rast_mat4_translate(v3(0, -1, 0)), {{{0}}}, rast_mat4_translate(v3(0, 1, 0))};
    assert_ok(rast_mat4_rotate_axis(v3(0, 1, 1), 45, &rot));
    chain[1] = rot;
    assert_mat4_near(r, rast_mat4_chain(chain, 3), TIGHT);
}

/* §2.7 example 1: the plane through O with normal i + j + k. */
static void ch2_reflect_ex1(void **state)
{
    (void)state;
    rast_mat4 t;
    assert_ok(rast_mat4_reflect_origin(v3(1, 1, 1), &t));
    assert_mat4_near(t, MAT4(1, -2, -2, 0, -2, 1, -2, 0, -2, -2, 1, 0, 0, 0, 0, 3), 0.0);
}

/* §2.7 example 2: (3,2,1) and (-1,0,1) reflected in 2x + y - 3z = 4. */
static void ch2_reflect_ex2(void **state)
{
    (void)state;
    rast_mat4 m;
    assert_ok(rast_mat4_reflect_plane(v3(2, 1, -3), v3(1, 2, 0), &m));
    /* Bottom row (16, 8, -24, 14): the print's -26 is a slip
     * (docs/errata.md#ch2-reflect-ex2). */
    assert_mat4_near(m, MAT4(6, -4, 12, 0, -4, 12, 6, 0, 12, 6, -4, 0, 16, 8, -24, 14), TIGHT);
    /* Any point of the plane gives the same matrix, e.g. (2, 0, 0). */
    rast_mat4 m2;
    assert_ok(rast_mat4_reflect_plane(v3(2, 1, -3), v3(2, 0, 0), &m2));
    assert_mat4_near(m2, m, TIGHT);

    rast_vec4 h1 = rast_vec4_mul_mat4(rast_vec4_make(3, 2, 1, 1), m);
    rast_vec4 h2 = rast_vec4_mul_mat4(rast_vec4_make(-1, 0, 1, 1), m);
    assert_vec3_near(v3(h1.x, h1.y, h1.z), v3(38, 26, 20), TIGHT);
    assert_near(h1.w, 14, TIGHT);
    assert_vec3_near(v3(h2.x, h2.y, h2.z), v3(22, 18, -40), TIGHT);
    assert_near(h2.w, 14, TIGHT);
    /* printed after the divide by 14 */
    assert_vec3_near(apply(m, 3, 2, 1), v3(2.71, 1.86, 1.429), 0.005);
    assert_near(apply(m, 3, 2, 1).z, 1.429, 0.0005);
    assert_vec3_near(apply(m, -1, 0, 1), v3(1.57, 1.29, -2.86), 0.005);
}

/* Tutorial 1: the separate 4x4 matrices. */
static void ch2_tut1a(void **state)
{
    (void)state;
    assert_mat4_near(rast_mat4_translate(v3(0.5, 0, -0.2)),
                     MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, -0.2, 1), 0.0);
}

static void ch2_tut1b(void **state)
{
    (void)state;
    assert_mat4_near(rast_mat4_scale(v3(1, 1, 0.5)),
                     MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1), 0.0);
}

static void ch2_tut1c(void **state)
{
    (void)state;
    assert_mat4_near(rast_mat4_scale(v3(2, 2, 1)),
                     MAT4(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 0.0);
}

static void ch2_tut1d(void **state)
{
    (void)state;
    rast_mat4 r = rast_mat4_rotate_x(45);
    assert_mat4_near(r, MAT4(1, 0, 0, 0, 0, 0.71, 0.71, 0, 0, -0.71, 0.71, 0, 0, 0, 0, 1), 0.005);
    assert_mat4_near(
        r, MAT4(1, 0, 0, 0, 0, 1 / SQ2, 1 / SQ2, 0, 0, -1 / SQ2, 1 / SQ2, 0, 0, 0, 0, 1), TIGHT);
    assert_mat4_near(rast_mat4_rotate_x_rad(RAST_PI / 4), r, TIGHT);
}

static void ch2_tut1e(void **state)
{
    (void)state;
    rast_mat4 r = rast_mat4_rotate_y(60);
    assert_mat4_near(r, MAT4(0.5, 0, -0.87, 0, 0, 1, 0, 0, 0.87, 0, 0.5, 0, 0, 0, 0, 1), 0.005);
    double s = sqrt(3.0) / 2;
    assert_mat4_near(r, MAT4(0.5, 0, -s, 0, 0, 1, 0, 0, s, 0, 0.5, 0, 0, 0, 0, 1), TIGHT);
    assert_mat4_near(rast_mat4_rotate_y_rad(RAST_PI / 3), r, TIGHT);
}

static void ch2_tut1f(void **state)
{
    (void)state;
    /* The xy plane has normal k; then scale by 3 overall. */
    rast_mat4 refl;
    assert_ok(rast_mat4_reflect_origin(v3(0, 0, 1), &refl));
    rast_mat4 m = rast_mat4_mul(refl, rast_mat4_scale(v3(3, 3, 3)));
    assert_mat4_near(m, MAT4(3, 0, 0, 0, 0, 3, 0, 0, 0, 0, -3, 0, 0, 0, 0, 1), 0.0);
}

static void ch2_tut1g(void **state)
{
    (void)state;
    /* 180° about the line through (0,0,0) and (1,0,1). */
    rast_mat4 r;
    assert_ok(rast_mat4_rotate_axis_through(v3(1, 0, 1), v3(0, 0, 0), 180, &r));
    assert_mat4_near(r, MAT4(0, 0, 1, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1), TIGHT);
}

/* Tutorial 2: the tilt with θ = φ = 45°, and whether order matters. */
static void ch2_tut2a(void **state)
{
    (void)state;
    rast_mat4 m = rast_mat4_tilt(45, 45);
    double r = 1 / SQ2;
    assert_mat4_near(m, MAT4(r, 0, -r, 0, 0.5, r, 0.5, 0, 0.5, -r, 0.5, 0, 0, 0, 0, 1), TIGHT);
}

static void ch2_tut2b(void **state)
{
    (void)state;
    /* "Yes": rotating about y first gives another matrix, and moves points
     * elsewhere. */
    rast_mat4 xy = rast_mat4_tilt(45, 45);
    rast_mat4 yx = rast_mat4_mul(rast_mat4_rotate_y(45), rast_mat4_rotate_x(45));
    assert_true(rast_mat4_max_diff(xy, yx) > 0.1);
    rast_vec3 a = apply(xy, 1, 0, 0), b = apply(yx, 1, 0, 0);
    assert_true(rast_vec3_length(rast_vec3_sub(a, b)) > 0.5);
}

/* Tutorial 3: T(-1,-1,-1), then R_x(30), then R_y(45), on four vertices. */
static void ch2_tut3(void **state)
{
    (void)state;
    rast_mat4 chain[3] = {rast_mat4_translate(v3(-1, -1, -1)), rast_mat4_rotate_x(30),
                          rast_mat4_rotate_y(45)};
    rast_mat4 m = rast_mat4_chain(chain, 3);
    assert_mat4_near(
        m,
        MAT4(0.71, 0, -0.71, 0, 0.35, 0.87, 0.35, 0, 0.61, -0.5, 0.61, 0, -1.67, -0.37, -0.26, 1),
        0.005);
    assert_vec3_near(apply(m, 0, 0, 0), v3(-1.67, -0.37, -0.26), 0.005);
    /* x = -0.9659 rounds to -0.97; the print's -0.96 is a slip
     * (docs/errata.md#ch2-tut3). */
    assert_vec3_near(apply(m, 1, 0, 0), v3(-0.97, -0.37, -0.97), 0.005);
    assert_vec3_near(apply(m, 0, 1, 0), v3(-1.32, 0.5, 0.09), 0.005);
    assert_vec3_near(apply(m, 0, 0, 1), v3(-1.06, -0.87, 0.35), 0.005);
}

/* Tutorial 4: (-1,5,2) turned 90° about i + 2j - 2k. */
static void ch2_tut4(void **state)
{
    (void)state;
    rast_mat4 r;
    assert_ok(rast_mat4_rotate_axis(v3(1, 2, -2), 90, &r));
    rast_vec3 p = apply(r, -1, 5, 2);
    assert_vec3_near(p, v3(5.222, 1.111, 1.222), 0.0005);
    assert_vec3_near(p, v3(47.0 / 9, 10.0 / 9, 11.0 / 9), TIGHT);
}

/* Tutorial 5: (3,0,-4) turned 50° about -i + 3j + 2k. */
static void ch2_tut5(void **state)
{
    (void)state;
    rast_mat4 r;
    assert_ok(rast_mat4_rotate_axis(v3(-1, 3, 2), 50, &r));
    assert_vec3_near(apply(r, 3, 0, -4), v3(-0.248, -0.433, -4.975), 0.0005);
}

/* Tutorial 6: the plane y = 2z, normal j - 2k; the image of (6,2,5). */
static void ch2_tut6(void **state)
{
    (void)state;
    rast_mat4 raw, unit;
    assert_ok(rast_mat4_reflect_origin(v3(0, 1, -2), &raw));
    assert_mat4_near(raw, MAT4(5, 0, 0, 0, 0, 3, 4, 0, 0, 4, -3, 0, 0, 0, 0, 5), TIGHT);
    assert_ok(rast_mat4_reflect_origin_unit(v3(0, 1, -2), &unit));
    assert_mat4_near(unit, MAT4(1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, 0.8, -0.6, 0, 0, 0, 0, 1), TIGHT);
    assert_vec3_near(apply(raw, 6, 2, 5), v3(6, 5.2, -1.4), TIGHT);
    assert_vec3_near(apply(unit, 6, 2, 5), v3(6, 5.2, -1.4), TIGHT);
}

/* Tutorial 7: the plane through (5,6,0) with normal 8i + 6j + 24k. */
static void ch2_tut7(void **state)
{
    (void)state;
    rast_mat4 m;
    assert_ok(rast_mat4_reflect_plane_unit(v3(8, 6, 24), v3(5, 6, 0), &m));
    assert_mat4_near(m,
                     MAT4(0.81, -0.14, -0.57, 0, -0.14, 0.89, -0.43, 0, -0.57, -0.43, -0.70, 0,
                          1.80, 1.35, 5.40, 1),
                     0.005);
    /* Exactly: each entry over 676 = 8² + 6² + 24². */
    assert_near(m.m[3][2] * 676, 3648, TIGHT);
}

/* Tutorial 8 (i): 60° about the line through (1,0,2) along i - j + √2 k. */
static void ch2_tut8i(void **state)
{
    (void)state;
    rast_mat4 m;
    assert_ok(rast_mat4_rotate_axis_through(v3(1, -1, SQ2), v3(1, 0, 2), 60, &m));
    assert_mat4_near(m,
                     MAT4(0.625, 0.487, 0.610, 0, -0.737, 0.625, 0.256, 0, -0.256, -0.610, 0.750, 0,
                          0.887, 0.732, -0.110, 1),
                     0.0005);
}

/* Tutorial 8 (ii): 24° about the line r = 5i + 6j + t(8i + 6j + 24k). */
static void ch2_tut8ii(void **state)
{
    (void)state;
    rast_mat4 m;
    assert_ok(rast_mat4_rotate_axis_through(v3(8, 6, 24), v3(5, 6, 0), 24, &m));
    assert_mat4_near(m,
                     MAT4(0.92, 0.38, -0.07, 0, -0.37, 0.92, 0.14, 0, 0.12, -0.11, 0.99, 0, 2.61,
                          -1.42, -0.51, 1),
                     0.005);
}

/* Tutorial 9: the plane in which (2,-1,0) and (4,1,-4) are mirror images. */
static void ch2_tut9(void **state)
{
    (void)state;
    rast_plane pl;
    assert_ok(rast_plane_mirror(v3(2, -1, 0), v3(4, 1, -4), &pl));
    /* normal (2, 2, -4), d = 14: twice x + y - 2z = 7 */
    assert_near(pl.a / 2, 1, TIGHT);
    assert_near(pl.b / 2, 1, TIGHT);
    assert_near(pl.c / 2, -2, TIGHT);
    assert_near(pl.d / 2, 7, TIGHT);
    /* and reflecting in it does swap the two points */
    rast_mat4 m;
    assert_ok(rast_mat4_reflect_plane(rast_plane_normal(pl), v3(7, 0, 0), &m));
    assert_vec3_near(apply(m, 2, -1, 0), v3(4, 1, -4), TIGHT);
}

/* Tutorial 10: align v = 2i - j + 2k with u = -i + k. */
static void ch2_tut10(void **state)
{
    (void)state;
    rast_mat4 m;
    assert_ok(rast_mat4_align(v3(2, -1, 2), v3(-1, 0, 1), &m));
    assert_mat4_near(
        m,
        MAT4(0.056, -0.013, 0.998, 0, 0.458, 0.889, -0.013, 0, -0.887, 0.458, 0.056, 0, 0, 0, 0, 1),
        0.0005);
    /* v lands along u, keeping its length 3: 3 (-1, 0, 1)/√2 */
    assert_vec3_near(apply(m, 2, -1, 2), v3(-3 / SQ2, 0, 3 / SQ2), TIGHT);
}

/* Tutorial 11: angle and axis of R = (1/9)[[4,4,7],[-8,1,4],[1,-8,4]]. */
static void ch2_tut11(void **state)
{
    (void)state;
    rast_mat3 r = rast_mat3_scale_by(MAT3(4, 4, 7, -8, 1, 4, 1, -8, 4), 1.0 / 9);
    double deg = 0;
    rast_vec3 axis;
    assert_ok(rast_mat3_to_axis_angle(r, &axis, &deg));
    assert_near(deg, 90, TIGHT);
    assert_vec3_near(axis, v3(2.0 / 3, -1.0 / 3, 2.0 / 3), TIGHT); /* along 2i - j + 2k */
}

/* Tutorial 12: tutorial 11's R, then 90° about 3j - 4k. */
static void ch2_tut12(void **state)
{
    (void)state;
    rast_mat3 r11 = rast_mat3_scale_by(MAT3(4, 4, 7, -8, 1, 4, 1, -8, 4), 1.0 / 9);
    rast_mat3 r2;
    assert_ok(rast_mat3_rotate_axis(v3(0, 3, -4), 90, &r2));
    rast_mat3 r = rast_mat3_mul(r11, r2);
    assert_near(rast_mat3_trace(r), 18.04 / 9, TIGHT);
    double deg = 0;
    rast_vec3 axis;
    assert_ok(rast_mat3_to_axis_angle(r, &axis, &deg));
    /* 59.85° (trace 18.04/9); the print's 59.86 is a rounding slip
     * (docs/errata.md#ch2-tut12). */
    assert_near(deg, 59.85, 0.005);
    /* +(3,-1,-2) under the row convention of tutorial 11; the print's
     * -3i + j + 2k is the same line with the opposite sense
     * (docs/errata.md#ch2-tut12-axis). */
    double s14 = sqrt(14.0);
    assert_vec3_near(axis, v3(3 / s14, -1 / s14, -2 / s14), TIGHT);
    /* This sense is the one that rebuilds r. */
    rast_mat3 back;
    assert_ok(rast_mat3_rotate_axis(axis, deg, &back));
    assert_mat3_near(back, r, TIGHT);
}

/* Tutorial 13: (1,0,-1) on a body turning at 3 rad/s about i - 2j + 2k. */
static void ch2_tut13(void **state)
{
    (void)state;
    rast_mat4 m5, m10;
    assert_ok(rast_mat4_rigid_rotation_rad(v3(1, -2, 2), 3, 5, &m5));   /* ωt = 15 rad */
    assert_ok(rast_mat4_rigid_rotation_rad(v3(1, -2, 2), 3, 10, &m10)); /* ωt = 30 rad */
    assert_vec3_near(apply(m5, 1, 0, -1), v3(-0.52, 1.04, 0.80), 0.005);
    assert_vec3_near(apply(m10, 1, 0, -1), v3(-0.60, -0.80, -1.00), 0.005);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch2_tilt),          cmocka_unit_test(ch2_ex_pyramid_i),
        cmocka_unit_test(ch2_ex_pyramid_ii), cmocka_unit_test(ch2_reflect_ex1),
        cmocka_unit_test(ch2_reflect_ex2),   cmocka_unit_test(ch2_tut1a),
        cmocka_unit_test(ch2_tut1b),         cmocka_unit_test(ch2_tut1c),
        cmocka_unit_test(ch2_tut1d),         cmocka_unit_test(ch2_tut1e),
        cmocka_unit_test(ch2_tut1f),         cmocka_unit_test(ch2_tut1g),
        cmocka_unit_test(ch2_tut2a),         cmocka_unit_test(ch2_tut2b),
        cmocka_unit_test(ch2_tut3),          cmocka_unit_test(ch2_tut4),
        cmocka_unit_test(ch2_tut5),          cmocka_unit_test(ch2_tut6),
        cmocka_unit_test(ch2_tut7),          cmocka_unit_test(ch2_tut8i),
        cmocka_unit_test(ch2_tut8ii),        cmocka_unit_test(ch2_tut9),
        cmocka_unit_test(ch2_tut10),         cmocka_unit_test(ch2_tut11),
        cmocka_unit_test(ch2_tut12),         cmocka_unit_test(ch2_tut13),
    };
    return cmocka_run_group_tests_name("ch2", tests, NULL, NULL);
}
