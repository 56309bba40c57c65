/* Chapter 4 of the notes: complex numbers. One case per worked example and
 * tutorial answer, checked to the printed precision (half a unit of the last
 * printed digit; exact answers to 1e-12). */
#include "check.h"

#include "rast/complex.h"

#include <math.h>

#define EXACT 1e-12

static void assert_complex(rast_complex z, double re, double im, double tol, const char *file,
                           int line)
{
    check_near(z.re, re, tol, "re", file, line);
    check_near(z.im, im, tol, "im", file, line);
}
#define assert_complex_near(z, re, im, tol)                                                        \
    assert_complex((z), (re), (im), (tol), __FILE__, __LINE__)

static rast_complex C(double re, double im)
{
    return rast_complex_make(re, im);
}

static rast_complex div_ok(rast_complex a, rast_complex b)
{
    rast_complex q = C(NAN, NAN);
    assert_ok(rast_complex_div(a, b, &q));
    return q;
}

static rast_complex inv_ok(rast_complex z)
{
    rast_complex q = C(NAN, NAN);
    assert_ok(rast_complex_inverse(z, &q));
    return q;
}

static rast_complex pow_ok(rast_complex z, int n)
{
    rast_complex p = C(NAN, NAN);
    assert_ok(rast_complex_pow(z, n, &p));
    return p;
}

static void polar_ok(rast_complex z, double *r, double *deg)
{
    assert_ok(rast_complex_to_polar(z, r, deg));
}

/* ---- §4.1 ---- */

static void ch4_quadratic(void **state)
{
    (void)state;
    /* The printed "c = -13" contradicts the equation; c = +13
     * (docs/errata.md#ch4-quadratic). */
    rast_complex roots[2];
    assert_ok(rast_complex_quadratic(1, -4, 13, roots));
    assert_complex_near(roots[0], 2, 3, EXACT);
    assert_complex_near(roots[1], 2, -3, EXACT);
    /* x² - 4 = 0 and x² + 1 = 0 from the same section. */
    assert_ok(rast_complex_quadratic(1, 0, -4, roots));
    assert_complex_near(roots[0], 2, 0, EXACT);
    assert_complex_near(roots[1], -2, 0, EXACT);
    assert_ok(rast_complex_quadratic(1, 0, 1, roots));
    assert_complex_near(roots[0], 0, 1, EXACT);
    assert_complex_near(roots[1], 0, -1, EXACT);
    /* Each root satisfies the equation. */
    assert_ok(rast_complex_quadratic(1, -4, 13, roots));
    for (int i = 0; i < 2; i++) {
        rast_complex x = roots[i];
        rast_complex v = rast_complex_add(
            rast_complex_add(rast_complex_mul(x, x), rast_complex_scale(x, -4)), C(13, 0));
        assert_complex_near(v, 0, 0, EXACT);
    }
}

/* ---- §4.2 ---- */

static void ch4_ex1(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_add(C(2, 3), C(4, 5)), 6, 8, 0.0);
}

static void ch4_ex2(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_sub(C(2, 3), C(4, 5)), -2, -2, 0.0);
}

static void ch4_ex3(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_mul(C(2, 3), C(4, 5)), -7, 22, 0.0);
    /* Multiplication commutes for complex numbers. */
    assert_complex_near(rast_complex_mul(C(4, 5), C(2, 3)), -7, 22, 0.0);
}

/* ---- §4.3 ---- */

static void ch4_powers_i(void **state)
{
    (void)state;
    rast_complex i = C(0, 1);
    assert_complex_near(pow_ok(i, 2), -1, 0, 0.0);
    assert_complex_near(pow_ok(i, 3), 0, -1, 0.0);
    assert_complex_near(pow_ok(i, 4), 1, 0, 0.0);
    assert_complex_near(pow_ok(i, 5), 0, 1, 0.0);
    assert_complex_near(pow_ok(i, 0), 1, 0, 0.0);
    assert_complex_near(pow_ok(i, -1), 0, -1, 0.0); /* 1/i = -i */
    /* The cycle repeats every four, also for negative powers. */
    for (int n = -8; n <= 8; n++) {
        rast_complex a = pow_ok(i, n);
        rast_complex b = pow_ok(i, n + 4);
        assert_complex_near(a, b.re, b.im, 0.0);
    }
}

/* ---- §4.6 ---- */

static void ch4_conj(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_conj(C(2, -3)), 2, 3, 0.0);
    assert_complex_near(rast_complex_conj(C(0, 5)), 0, -5, 0.0);
    /* z z̄ = a² + b², a real number. */
    rast_complex z = C(2, -3);
    assert_complex_near(rast_complex_mul(z, rast_complex_conj(z)), 13, 0, 0.0);
}

/* ---- §4.7 ---- */

static void ch4_div(void **state)
{
    (void)state;
    assert_complex_near(div_ok(C(3, 2), C(1, 2)), 7.0 / 5, -4.0 / 5, EXACT);
    rast_complex q = C(7, 7);
    assert_int_equal(rast_complex_div(C(3, 2), C(0, 0), &q), RAST_EDEGENERATE);
    assert_complex_near(q, 7, 7, 0.0); /* untouched on failure */
    assert_int_equal(rast_complex_div(C(NAN, 2), C(1, 2), &q), RAST_EDEGENERATE);
    assert_int_equal(rast_complex_inverse(C(0, 0), &q), RAST_EDEGENERATE);
}

/* ---- §4.8-§4.9 ---- */

static void ch4_polar_ex1(void **state)
{
    (void)state;
    double r = 0, deg = 0, rad = 0;
    polar_ok(C(2, 2), &r, &deg);
    assert_near(r, 2 * sqrt(2), EXACT);
    assert_near(deg, 45, EXACT);
    assert_ok(rast_complex_to_polar_rad(C(2, 2), &r, &rad));
    assert_near(rad, RAST_PI / 4, EXACT);
    assert_complex_near(rast_complex_from_polar(2 * sqrt(2), 45), 2, 2, EXACT);
    assert_complex_near(rast_complex_from_polar_rad(2 * sqrt(2), RAST_PI / 4), 2, 2, EXACT);
}

static void ch4_polar_ex2(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(-3, sqrt(3)), &r, &deg);
    assert_near(r, 2 * sqrt(3), EXACT);
    assert_near(r, 3.46, 0.005); /* the calculator's display */
    assert_near(deg, 150, EXACT);
    assert_complex_near(rast_complex_from_polar(2 * sqrt(3), 150), -3, sqrt(3), EXACT);
}

static void ch4_principal_argument_range(void **state)
{
    (void)state;
    double deg = 0;
    /* The negative real axis is +180°, whatever the sign of the zero. */
    assert_ok(rast_complex_arg(C(-1, 0), &deg));
    assert_near(deg, 180, 0.0);
    assert_ok(rast_complex_arg(C(-1, -0.0), &deg));
    assert_near(deg, 180, 0.0);
    assert_ok(rast_complex_arg(C(-1, -1e-300), &deg));
    assert_true(deg > -180.0 && deg <= 180.0);
    assert_ok(rast_complex_arg(C(0, -2), &deg));
    assert_near(deg, -90, EXACT);
    assert_ok(rast_complex_arg(C(1, 0), &deg));
    assert_near(deg, 0, 0.0);
    /* Zero has no argument. */
    double r = 5;
    deg = 5;
    assert_int_equal(rast_complex_arg(C(0, 0), &deg), RAST_EDEGENERATE);
    assert_int_equal(rast_complex_to_polar(C(0, 0), &r, &deg), RAST_EDEGENERATE);
    assert_int_equal(rast_complex_arg(C(INFINITY, 1), &deg), RAST_EDEGENERATE);
    assert_near(deg, 5, 0.0);
}

/* ---- integer powers ---- */

static void ch4_powers_negative_and_zero(void **state)
{
    (void)state;
    /* (1 + i)^-2 = 1 / (2i) = -i/2. */
    assert_complex_near(pow_ok(C(1, 1), -2), 0, -0.5, EXACT);
    /* (2 + i)^3 = 2 + 11i. */
    assert_complex_near(pow_ok(C(2, 1), 3), 2, 11, 0.0);
    assert_complex_near(pow_ok(C(0, 0), 3), 0, 0, 0.0);
    assert_complex_near(pow_ok(C(0, 0), 0), 1, 0, 0.0);
    rast_complex p = C(9, 9);
    assert_int_equal(rast_complex_pow(C(0, 0), -1, &p), RAST_EDEGENERATE);
    assert_int_equal(rast_complex_pow(C(10, 0), 400, &p), RAST_EDEGENERATE); /* overflow */
    assert_complex_near(p, 9, 9, 0.0);
    /* INT_MIN: |n| is formed without overflow; 1^n = 1. */
    assert_complex_near(pow_ok(C(1, 0), -2147483647 - 1), 1, 0, 0.0);
    /* De Moivre agrees with repeated multiplication. */
    rast_complex z = rast_complex_from_polar(1.5, 20);
    rast_complex w = pow_ok(z, 7);
    rast_complex dm = rast_complex_from_polar(pow(1.5, 7), 140);
    assert_complex_near(w, dm.re, dm.im, 1e-12);
}

/* ---- rotation by cos θ + i sin θ ---- */

static void ch4_rotate_about_origin(void **state)
{
    (void)state;
    rast_vec2 p;
    assert_ok(rast_vec2_rotate(rast_vec2_make(1, 0), 90, &p));
    assert_vec2_near(p, rast_vec2_make(0, 1), EXACT);
    assert_ok(rast_vec2_rotate(rast_vec2_make(3, 4), 180, &p));
    assert_vec2_near(p, rast_vec2_make(-3, -4), EXACT);
    /* 2 + 2i turned by 105° is 2√2[150°]. */
    assert_ok(rast_vec2_rotate(rast_vec2_make(2, 2), 105, &p));
    assert_vec2_near(p,
                     rast_vec2_make(2 * sqrt(2) * cos(150 * RAST_PI / 180),
                                    2 * sqrt(2) * sin(150 * RAST_PI / 180)),
                     EXACT);
    assert_ok(rast_vec2_rotate_rad(rast_vec2_make(0, 2), -RAST_PI / 2, &p));
    assert_vec2_near(p, rast_vec2_make(2, 0), EXACT);
    assert_int_equal(rast_vec2_rotate(rast_vec2_make(NAN, 0), 90, &p), RAST_EDEGENERATE);
    assert_int_equal(rast_vec2_rotate(rast_vec2_make(1, 0), INFINITY, &p), RAST_EDEGENERATE);
}

static void ch4_rotate_about_centre(void **state)
{
    (void)state;
    rast_vec2 p;
    /* (3, 1) a quarter turn about (1, 1) lands at (1, 3). */
    assert_ok(rast_vec2_rotate_about(rast_vec2_make(3, 1), rast_vec2_make(1, 1), 90, &p));
    assert_vec2_near(p, rast_vec2_make(1, 3), EXACT);
    /* The centre itself does not move. */
    assert_ok(rast_vec2_rotate_about(rast_vec2_make(-2, 5), rast_vec2_make(-2, 5), 33, &p));
    assert_vec2_near(p, rast_vec2_make(-2, 5), 0.0);
    assert_int_equal(rast_vec2_rotate_about(rast_vec2_make(1, 1), rast_vec2_make(NAN, 0), 10, &p),
                     RAST_EDEGENERATE);
}

/* ---- tutorial 1 ---- */

static void ch4_tut1a(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_add(C(4, -3), C(-8, 2)), -4, -1, 0.0);
}

static void ch4_tut1b(void **state)
{
    (void)state;
    rast_complex z =
        rast_complex_sub(rast_complex_scale(C(-1, 4), 3), rast_complex_scale(C(7, -1), 2));
    assert_complex_near(z, -17, 14, 0.0);
}

static void ch4_tut1c(void **state)
{
    (void)state;
    assert_complex_near(rast_complex_mul(C(3, 2), C(2, -1)), 8, 1, 0.0);
}

static void ch4_tut1d(void **state)
{
    (void)state;
    rast_complex brace =
        rast_complex_sub(rast_complex_scale(C(1, 1), 2), rast_complex_scale(C(-1, 1), 3));
    assert_complex_near(rast_complex_mul(C(-2, 1), brace), -9, 7, 0.0);
}

static void ch4_tut1e(void **state)
{
    (void)state;
    assert_complex_near(div_ok(C(2, -3), C(4, -1)), 11.0 / 17, -10.0 / 17, EXACT);
}

static void ch4_tut1f(void **state)
{
    (void)state;
    rast_complex z = rast_complex_mul(rast_complex_mul(C(4, 1), C(3, 2)), C(1, -1));
    assert_complex_near(z, 21, 1, 0.0);
}

static void ch4_tut1g(void **state)
{
    (void)state;
    rast_complex top = rast_complex_mul(rast_complex_mul(C(2, 1), C(3, -2)), C(1, 2));
    assert_complex_near(div_ok(top, pow_ok(C(1, -1), 2)), -15.0 / 2, 5, EXACT);
}

static void ch4_tut1h(void **state)
{
    (void)state;
    rast_complex brace = rast_complex_add(div_ok(C(4, 0), C(1, -1)), div_ok(C(2, -1), C(1, 1)));
    rast_complex z = rast_complex_mul(pow_ok(C(-1, 2), 2), brace);
    assert_complex_near(z, -11.0 / 2, -23.0 / 2, EXACT);
}

/* ---- tutorial 2: z1 = 2 + i, z2 = -3 + 2i, z3 = 1 - 2i ---- */

static void ch4_tut2a(void **state)
{
    (void)state;
    rast_complex z = rast_complex_add(inv_ok(C(2, 1)), inv_ok(C(-3, 2)));
    assert_complex_near(z, 11.0 / 65, -23.0 / 65, EXACT);
}

static void ch4_tut2b(void **state)
{
    (void)state;
    rast_complex z =
        rast_complex_add(rast_complex_add(inv_ok(C(2, 1)), inv_ok(C(-3, 2))), inv_ok(C(1, -2)));
    assert_complex_near(z, 24.0 / 65, 3.0 / 65, EXACT);
}

/* ---- tutorial 3: z1 = 1 - i, z2 = -2 + 4i, z3 = √3 - 2i ---- */

static rast_complex z1_3(void)
{
    return C(1, -1);
}

static rast_complex z2_3(void)
{
    return C(-2, 4);
}

static rast_complex z3_3(void)
{
    return C(sqrt(3), -2);
}

static void ch4_tut3a(void **state)
{
    (void)state;
    rast_complex z1 = z1_3();
    rast_complex z =
        rast_complex_add(rast_complex_add(pow_ok(z1, 2), rast_complex_scale(z1, 2)), C(-3, 0));
    assert_complex_near(z, -1, -4, 0.0);
}

static void ch4_tut3b(void **state)
{
    (void)state;
    rast_complex z3 = z3_3();
    /* z3 - z̄3 = -4i, and (-4i)^5 = -1024i exactly. */
    assert_complex_near(pow_ok(rast_complex_sub(z3, rast_complex_conj(z3)), 5), 0, -1024, 0.0);
}

static void ch4_tut3c(void **state)
{
    (void)state;
    rast_complex z = rast_complex_add(rast_complex_add(rast_complex_scale(pow_ok(z1_3(), 3), -2),
                                                       rast_complex_scale(pow_ok(z2_3(), 2), 3)),
                                      rast_complex_scale(pow_ok(z3_3(), 2), -5));
    assert_near(z.re, -27, EXACT);
}

static void ch4_tut3d(void **state)
{
    (void)state;
    rast_complex z = div_ok(rast_complex_mul(z1_3(), z2_3()), z3_3());
    assert_near(z.im, (6 * sqrt(3) + 4) / 7, EXACT);
}

static void ch4_tut3e(void **state)
{
    (void)state;
    rast_complex z = rast_complex_conj(
        rast_complex_mul(rast_complex_add(z2_3(), z3_3()), rast_complex_sub(z1_3(), z3_3())));
    assert_complex_near(z, -7 + 3 * sqrt(3), sqrt(3), EXACT);
}

static void ch4_tut3f(void **state)
{
    (void)state;
    rast_complex z3 = z3_3();
    rast_complex zb = rast_complex_conj(z3);
    rast_complex z = rast_complex_scale(rast_complex_add(div_ok(z3, zb), div_ok(zb, z3)), 0.5);
    assert_complex_near(z, -1.0 / 7, 0, EXACT);
}

/* ---- tutorial 4: modulus and principal argument ---- */

static void ch4_tut4a(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(-sqrt(3), 2), &r, &deg);
    assert_near(r, 2.65, 0.005);
    assert_near(deg, 130.89, 0.005);
}

static void ch4_tut4b(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(-3, -5), &r, &deg);
    assert_near(r, 5.83, 0.005);
    assert_near(deg, -120.96, 0.005);
}

static void ch4_tut4c(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(div_ok(C(2, 3), C(1, 2)), &r, &deg);
    assert_near(r, sqrt(13.0 / 5), EXACT);
    assert_near(r, 1.61, 0.005);
    assert_near(deg, -7.13, 0.005);
}

static void ch4_tut4d(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(div_ok(C(1, 1), rast_complex_mul(C(1, -1), C(2, 1))), &r, &deg);
    assert_near(r, 0.45, 0.005);
    assert_near(deg, 63.43, 0.005);
}

/* ---- tutorial 5: polar form with the principal argument ---- */

static void ch4_tut5a(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(-sqrt(3), -3), &r, &deg);
    assert_near(r, 2 * sqrt(3), EXACT);
    assert_near(deg, -120, EXACT);
}

static void ch4_tut5b(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(3, 4), &r, &deg);
    assert_near(r, 5, EXACT);
    assert_near(deg, 53.13, 0.005);
}

static void ch4_tut5c(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(2, -2), &r, &deg);
    assert_near(r, 2 * sqrt(2), EXACT);
    assert_near(deg, -45, EXACT);
}

static void ch4_tut5d(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(-1, sqrt(3)), &r, &deg);
    assert_near(r, 2, EXACT);
    assert_near(deg, 120, EXACT);
}

static void ch4_tut5e(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(2 * sqrt(2), 2 * sqrt(2)), &r, &deg);
    assert_near(r, 4, EXACT);
    assert_near(deg, 45, EXACT);
}

static void ch4_tut5f(void **state)
{
    (void)state;
    double r = 0, deg = 0;
    polar_ok(C(0, -1), &r, &deg);
    assert_near(r, 1, EXACT);
    assert_near(deg, -90, EXACT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch4_quadratic),
        cmocka_unit_test(ch4_ex1),
        cmocka_unit_test(ch4_ex2),
        cmocka_unit_test(ch4_ex3),
        cmocka_unit_test(ch4_powers_i),
        cmocka_unit_test(ch4_conj),
        cmocka_unit_test(ch4_div),
        cmocka_unit_test(ch4_polar_ex1),
        cmocka_unit_test(ch4_polar_ex2),
        cmocka_unit_test(ch4_principal_argument_range),
        cmocka_unit_test(ch4_powers_negative_and_zero),
        cmocka_unit_test(ch4_rotate_about_origin),
        cmocka_unit_test(ch4_rotate_about_centre),
        cmocka_unit_test(ch4_tut1a),
        cmocka_unit_test(ch4_tut1b),
        cmocka_unit_test(ch4_tut1c),
        cmocka_unit_test(ch4_tut1d),
        cmocka_unit_test(ch4_tut1e),
        cmocka_unit_test(ch4_tut1f),
        cmocka_unit_test(ch4_tut1g),
        cmocka_unit_test(ch4_tut1h),
        cmocka_unit_test(ch4_tut2a),
        cmocka_unit_test(ch4_tut2b),
        cmocka_unit_test(ch4_tut3a),
        cmocka_unit_test(ch4_tut3b),
        cmocka_unit_test(ch4_tut3c),
        cmocka_unit_test(ch4_tut3d),
        cmocka_unit_test(ch4_tut3e),
        cmocka_unit_test(ch4_tut3f),
        cmocka_unit_test(ch4_tut4a),
        cmocka_unit_test(ch4_tut4b),
        cmocka_unit_test(ch4_tut4c),
        cmocka_unit_test(ch4_tut4d),
        cmocka_unit_test(ch4_tut5a),
        cmocka_unit_test(ch4_tut5b),
        cmocka_unit_test(ch4_tut5c),
        cmocka_unit_test(ch4_tut5d),
        cmocka_unit_test(ch4_tut5e),
        cmocka_unit_test(ch4_tut5f),
    };
    return cmocka_run_group_tests_name("ch4", tests, NULL, NULL);
}
