/* Chapter 5 of the notes: quaternions. One case per worked example and
 * tutorial answer, checked to the printed precision (half a unit of the last
 * printed digit; exact answers to 1e-12). */
#include "check.h"

#include "rast/complex.h"
#include "rast/quaternion.h"

#include <math.h>

#define EXACT 1e-12

static rast_quat Q(double w, double x, double y, double z)
{
    return rast_quat_make(w, x, y, z);
}

static rast_quat mul(rast_quat a, rast_quat b)
{
    return rast_quat_mul(a, b);
}

static rast_quat inv_ok(rast_quat a)
{
    rast_quat r = Q(NAN, NAN, NAN, NAN);
    assert_ok(rast_quat_inverse(a, &r));
    return r;
}

static rast_quat_polar polar_ok(rast_quat a)
{
    rast_quat_polar p = {NAN, NAN, {NAN, NAN, NAN}};
    assert_ok(rast_quat_to_polar(a, &p));
    return p;
}

static rast_vec3 unit(double x, double y, double z)
{
    rast_vec3 u = {NAN, NAN, NAN};
    assert_ok(rast_vec3_normalize(rast_vec3_make(x, y, z), &u));
    return u;
}

/* ---- Hamilton's rules ---- */

static void ch5_hamilton_rules(void **state)
{
    (void)state;
    rast_quat one = Q(1, 0, 0, 0), i = Q(0, 1, 0, 0), j = Q(0, 0, 1, 0), k = Q(0, 0, 0, 1);
    rast_quat minus_one = rast_quat_neg(one);
    assert_quat_near(mul(i, i), minus_one, 0.0);
    assert_quat_near(mul(j, j), minus_one, 0.0);
    assert_quat_near(mul(k, k), minus_one, 0.0);
    assert_quat_near(mul(mul(i, j), k), minus_one, 0.0);
    assert_quat_near(mul(i, j), k, 0.0);
    assert_quat_near(mul(j, i), rast_quat_neg(k), 0.0);
    assert_quat_near(mul(j, k), i, 0.0);
    assert_quat_near(mul(k, j), rast_quat_neg(i), 0.0);
    assert_quat_near(mul(k, i), j, 0.0);
    assert_quat_near(mul(i, k), rast_quat_neg(j), 0.0);
    assert_quat_near(mul(one, i), i, 0.0);
}

/* ---- chapter introduction ---- */

static void ch5_ex1(void **state)
{
    (void)state;
    rast_quat v = Q(0, 4, 2, 0);
    assert_quat_near(rast_quat_scale(v, 3), Q(0, 12, 6, 0), 0.0);
    /* A real factor commutes: 3v = v.3. */
    assert_quat_near(mul(rast_quat_real(3), v), Q(0, 12, 6, 0), 0.0);
    assert_quat_near(mul(v, rast_quat_real(3)), Q(0, 12, 6, 0), 0.0);
}

static void ch5_ex2(void **state)
{
    (void)state;
    rast_quat j = Q(0, 0, 1, 0), a = Q(4, 2, 0, 0);
    assert_quat_near(mul(j, a), Q(0, 0, 4, -2), 0.0);
    assert_quat_near(mul(a, j), Q(0, 0, 4, 2), 0.0);
}

static void ch5_ex3(void **state)
{
    (void)state;
    rast_quat a = Q(0, 3, 4, 0);
    assert_quat_near(mul(a, a), Q(-25, 0, 0, 0), 0.0);
}

static void ch5_ex4i(void **state)
{
    (void)state;
    /* (a i + b j)² = -a² - b² for any a, b. */
    const double ab[][2] = {{1, 1}, {2, -5}, {-0.5, 3}, {0, 7}};
    for (size_t n = 0; n < sizeof ab / sizeof ab[0]; n++) {
        double a = ab[n][0], b = ab[n][1];
        rast_quat q = Q(0, a, b, 0);
        assert_quat_near(mul(q, q), Q(-a * a - b * b, 0, 0, 0), EXACT);
    }
}

static void ch5_ex4ii(void **state)
{
    (void)state;
    assert_quat_near(mul(Q(3, 2, 0, 0), Q(1, 0, 1, 1)), Q(3, 2, 1, 5), 0.0);
}

static void ch5_ex4iii(void **state)
{
    (void)state;
    assert_quat_near(mul(Q(1, 1, 1, 1), Q(1, -1, 0, 0)), Q(2, 0, 0, 2), 0.0);
}

/* ---- §5.1 ---- */

static void ch5_notation_ex1(void **state)
{
    (void)state;
    rast_quat a = Q(3, 4, 2, 5);
    assert_near(rast_quat_scalar(a), 3, 0.0);
    assert_vec3_near(rast_quat_vector(a), rast_vec3_make(4, 2, 5), 0.0);
    assert_quat_near(rast_quat_conj(a), Q(3, -4, -2, -5), 0.0);
    assert_quat_near(rast_quat_pure(rast_vec3_make(4, 2, 5)), Q(0, 4, 2, 5), 0.0);
}

static void ch5_notation_ex2(void **state)
{
    (void)state;
    /* (a')² = -(a1² + a2² + a3²), a real number. */
    const rast_quat as[] = {Q(3, 4, 2, 5), Q(-1, 0.5, -2, 7), Q(2, 1, 0, 0)};
    for (size_t n = 0; n < sizeof as / sizeof as[0]; n++) {
        rast_quat v = rast_quat_pure(rast_quat_vector(as[n]));
        double len2 = as[n].x * as[n].x + as[n].y * as[n].y + as[n].z * as[n].z;
        assert_quat_near(mul(v, v), Q(-len2, 0, 0, 0), EXACT);
    }
}

static void ch5_notation_ex3(void **state)
{
    (void)state;
    /* a ā = ā a = a0² - (a')², real. */
    const rast_quat as[] = {Q(3, 4, 2, 5), Q(-1, 0.5, -2, 7)};
    for (size_t n = 0; n < sizeof as / sizeof as[0]; n++) {
        rast_quat a = as[n];
        rast_quat left = mul(a, rast_quat_conj(a)), right = mul(rast_quat_conj(a), a);
        assert_quat_near(left, right, EXACT);
        assert_quat_near(left, Q(rast_quat_norm2(a), 0, 0, 0), EXACT);
    }
}

/* ---- §5.2 ---- */

static void ch5_norm_ex1(void **state)
{
    (void)state;
    rast_quat a = Q(2, -1, 2, -3);
    assert_near(rast_quat_norm(a), sqrt(18), EXACT);
    assert_false(rast_quat_is_unit(a, 1e-12));
    assert_true(rast_quat_is_unit(rast_quat_scale(a, 1 / sqrt(18)), 1e-12));
    rast_quat u;
    assert_ok(rast_quat_normalize(a, &u));
    assert_quat_near(u, rast_quat_scale(a, 1 / sqrt(18)), EXACT);
}

static void ch5_norm_ex2(void **state)
{
    (void)state;
    /* d = ±√7 makes (1 - i + 2j + k)/d unit. */
    rast_quat a = Q(1, -1, 2, 1);
    assert_near(rast_quat_norm(a), sqrt(7), EXACT);
    assert_true(rast_quat_is_unit(rast_quat_scale(a, 1 / sqrt(7)), 1e-12));
    assert_true(rast_quat_is_unit(rast_quat_scale(a, -1 / sqrt(7)), 1e-12));
}

static void ch5_norm_ex3(void **state)
{
    (void)state;
    /* |(-2 + ci - j + 2k)/(c + 1)| = 2 leads to 3c² + 8c - 5 = 0. */
    rast_complex c[2];
    assert_ok(rast_complex_quadratic(3, 8, -5, c));
    assert_near(c[0].im, 0, 0.0);
    assert_near(c[1].im, 0, 0.0);
    assert_near(c[0].re, 0.523, 0.0005);
    assert_near(c[1].re, -3.189, 0.0005);
    for (int n = 0; n < 2; n++) {
        double cc = c[n].re;
        assert_near(rast_quat_norm(rast_quat_scale(Q(-2, cc, -1, 2), 1 / (cc + 1))), 2, EXACT);
    }
}

/* ---- §5.3 ---- */

static void ch5_inverse_ex(void **state)
{
    (void)state;
    rast_quat a = Q(2, 0, 3, -2);
    rast_quat inv = inv_ok(a);
    assert_quat_near(inv, Q(2.0 / 17, 0, -3.0 / 17, 2.0 / 17), EXACT);
    assert_quat_near(mul(a, inv), Q(1, 0, 0, 0), EXACT);
    assert_quat_near(mul(inv, a), Q(1, 0, 0, 0), EXACT);
}

static void ch5_inverse_rejects_zero(void **state)
{
    (void)state;
    rast_quat r = Q(7, 7, 7, 7);
    assert_int_equal(rast_quat_inverse(Q(0, 0, 0, 0), &r), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_inverse(Q(NAN, 0, 0, 1), &r), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_normalize(Q(0, 0, 0, 0), &r), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_normalize(Q(1, INFINITY, 0, 0), &r), RAST_EDEGENERATE);
    assert_quat_near(r, Q(7, 7, 7, 7), 0.0);
}

/* ---- §5.4 ---- */

static void ch5_matrix_ex(void **state)
{
    (void)state;
    rast_quat a = Q(2, 3, -1, 2), b = Q(-1, 2, 1, -3);
    rast_mat4 m = rast_quat_product_matrix(b);
    assert_mat4_near(m, MAT4(-1, 2, 1, -3, -2, -1, 3, 1, -1, -3, -1, -2, 3, -1, 2, -1), 0.0);
    rast_quat ab = rast_quat_from_row(rast_quat_row_mul_mat4(rast_quat_to_row(a), m));
    assert_quat_near(ab, Q(-1, 2, 16, -3), 0.0);
    assert_quat_near(mul(a, b), Q(-1, 2, 16, -3), 0.0);
    /* The order matters: ba differs. */
    rast_quat ba = rast_quat_from_row(
        rast_quat_row_mul_mat4(rast_quat_to_row(b), rast_quat_product_matrix(a)));
    assert_quat_near(ba, mul(b, a), 0.0);
    assert_true(fabs(ba.y - ab.y) > 1);
}

/* ---- §5.5 ---- */

static void ch5_polar_ex1(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(1, 1, -2, 1));
    assert_near(p.r, sqrt(7), EXACT);
    assert_near(p.half_angle_deg, 67.79, 0.005);
    assert_vec3_near(p.axis, unit(1, -2, 1), EXACT);
    rast_quat back;
    assert_ok(rast_quat_from_polar(p, &back));
    assert_quat_near(back, Q(1, 1, -2, 1), EXACT);
}

static void ch5_polar_ex2(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(-1, 1, 2, -2));
    assert_near(p.r, sqrt(10), EXACT);
    assert_near(p.half_angle_deg, 108.43, 0.005);
    assert_vec3_near(p.axis, rast_vec3_make(1.0 / 3, 2.0 / 3, -2.0 / 3), EXACT);
}

static void ch5_polar_ex3(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(0, 1, -2, 0));
    assert_near(p.r, sqrt(5), EXACT);
    assert_near(p.half_angle_deg, 90, EXACT);
    assert_vec3_near(p.axis, unit(1, -2, 0), EXACT);
}

static void ch5_polar_ex4(void **state)
{
    (void)state;
    /* The printed working writes v = i - 2j (copied from example 3); the
     * answer √3 (cos 90° + I sin 90°), I = (i + j + k)/√3, is right
     * (docs/errata.md#ch5-polar-ex4). */
    rast_quat_polar p = polar_ok(Q(0, 1, 1, 1));
    assert_near(p.r, sqrt(3), EXACT);
    assert_near(p.half_angle_deg, 90, EXACT);
    assert_vec3_near(p.axis, unit(1, 1, 1), EXACT);
}

static void ch5_polar_real_quaternion(void **state)
{
    (void)state;
    /* No vector part: I is undefined and rast takes i. */
    rast_quat_polar p = polar_ok(Q(-4, 0, 0, 0));
    assert_near(p.r, 4, 0.0);
    assert_near(p.half_angle_deg, 180, EXACT);
    assert_vec3_near(p.axis, rast_vec3_make(1, 0, 0), 0.0);
    p = polar_ok(Q(2.5, 0, 0, 0));
    assert_near(p.half_angle_deg, 0, 0.0);
    assert_vec3_near(p.axis, rast_vec3_make(1, 0, 0), 0.0);
    /* Zero has no argument. */
    rast_quat_polar z = {9, 9, {9, 9, 9}};
    assert_int_equal(rast_quat_to_polar(Q(0, 0, 0, 0), &z), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_to_polar(Q(NAN, 1, 0, 0), &z), RAST_EDEGENERATE);
    assert_near(z.r, 9, 0.0);
    rast_quat q;
    rast_quat_polar bad = {1, 30, {0, 0, 0}};
    assert_int_equal(rast_quat_from_polar(bad, &q), RAST_EDEGENERATE);
}

/* ---- tutorial 1: conjugate and norm ---- */

static void conj_and_norm(rast_quat a, rast_quat conj, double norm, const char *file, int line)
{
    check_quat_near(rast_quat_conj(a), conj, EXACT, file, line);
    check_near(rast_quat_norm(a), norm, EXACT, "norm", file, line);
}
#define assert_conj_norm(a, c, n) conj_and_norm((a), (c), (n), __FILE__, __LINE__)

static void ch5_tut1i(void **state)
{
    (void)state;
    assert_conj_norm(Q(2, 5, 7, 4), Q(2, -5, -7, -4), sqrt(94));
}

static void ch5_tut1ii(void **state)
{
    (void)state;
    assert_conj_norm(Q(-3, 2, 2, 1), Q(-3, -2, -2, -1), 3 * sqrt(2));
}

static void ch5_tut1iii(void **state)
{
    (void)state;
    assert_conj_norm(Q(1, 2, -3, -3), Q(1, -2, 3, 3), sqrt(23));
}

static void ch5_tut1iv(void **state)
{
    (void)state;
    assert_conj_norm(Q(-1, 1, 0, 1), Q(-1, -1, 0, -1), sqrt(3));
}

static void ch5_tut1v(void **state)
{
    (void)state;
    assert_conj_norm(Q(2.0 / 7, -3.0 / 7, 1.0 / 7, 0), Q(2.0 / 7, 3.0 / 7, -1.0 / 7, 0),
                     sqrt(2.0 / 7));
}

static void ch5_tut1vi(void **state)
{
    (void)state;
    assert_conj_norm(Q(0.5, 1.0 / 3, -2.0 / 3, 0.25), Q(0.5, -1.0 / 3, 2.0 / 3, -0.25),
                     5 * sqrt(5) / 12);
}

/* ---- tutorial 2: a = 2 - i + 2j, b = 2 + 2i + j - 3k ---- */

static rast_quat tut2_a(void)
{
    return Q(2, -1, 2, 0);
}

static rast_quat tut2_b(void)
{
    return Q(2, 2, 1, -3);
}

static void ch5_tut2i(void **state)
{
    (void)state;
    rast_quat s = rast_quat_add(rast_quat_scale(tut2_a(), 2), rast_quat_scale(tut2_b(), 3));
    assert_quat_near(s, Q(10, 4, 7, -9), 0.0);
    assert_quat_near(rast_quat_sub(s, rast_quat_scale(tut2_b(), 3)), rast_quat_scale(tut2_a(), 2),
                     0.0);
}

static void ch5_tut2ii(void **state)
{
    (void)state;
    assert_quat_near(mul(tut2_a(), tut2_b()), Q(4, -4, 3, -11), 0.0);
}

static void ch5_tut2iii(void **state)
{
    (void)state;
    assert_quat_near(mul(tut2_b(), tut2_a()), Q(4, 8, 9, -1), 0.0);
}

static void ch5_tut2iv(void **state)
{
    (void)state;
    assert_quat_near(inv_ok(tut2_a()), Q(2.0 / 9, 1.0 / 9, -2.0 / 9, 0), EXACT);
}

static void ch5_tut2v(void **state)
{
    (void)state;
    rast_quat want = Q(-5.0 / 162, -4.0 / 162, -2.0 / 162, 6.0 / 162);
    rast_quat p;
    assert_ok(rast_quat_pow(tut2_b(), -2, &p));
    assert_quat_near(p, want, EXACT);
    rast_quat bi = inv_ok(tut2_b());
    assert_quat_near(mul(bi, bi), want, EXACT);
}

/* ---- tutorial 3: polar forms ---- */

static void ch5_tut3i(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(2, -1, 0, 1));
    assert_near(p.r, sqrt(6), EXACT);
    assert_near(p.half_angle_deg, 35.26, 0.005);
    assert_vec3_near(p.axis, unit(-1, 0, 1), EXACT);
}

static void ch5_tut3ii(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(0.5, 0.5, -0.5, -0.5));
    assert_near(p.r, 1, EXACT);
    assert_near(p.half_angle_deg, 60, EXACT);
    assert_vec3_near(p.axis, unit(1, -1, -1), EXACT);
}

static void ch5_tut3iii(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(0, 2, 1, -3));
    assert_near(p.r, sqrt(14), EXACT);
    assert_near(p.half_angle_deg, 90, EXACT);
    assert_vec3_near(p.axis, unit(2, 1, -3), EXACT);
}

static void ch5_tut3iv(void **state)
{
    (void)state;
    rast_quat_polar p = polar_ok(Q(-1, 0, 1, 2));
    assert_near(p.r, sqrt(6), EXACT);
    assert_near(p.half_angle_deg, 114.09, 0.005);
    assert_vec3_near(p.axis, unit(0, 1, 2), EXACT);
}

/* ---- tutorial 4: (cos θ + I sin θ)² = cos 2θ + I sin 2θ ---- */

static void ch5_tut4(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(0x5454);
    for (int n = 0; n < PROPERTY_CASES; n++) {
        rast_vec3 axis;
        assert_ok(rast_vec3_normalize(rast_test_rng_direction(&rng), &axis));
        double theta = rast_test_rng_uniform(&rng, -360, 360);
        rast_quat_polar p1 = {1, theta, axis}, p2 = {1, 2 * theta, axis};
        rast_quat q, q2;
        assert_ok(rast_quat_from_polar(p1, &q));
        assert_ok(rast_quat_from_polar(p2, &q2));
        assert_quat_near(mul(q, q), q2, 1e-12);
        rast_quat sq;
        assert_ok(rast_quat_pow(q, 2, &sq));
        assert_quat_near(sq, q2, 1e-12);
    }
}

static void ch5_tut4i(void **state)
{
    (void)state;
    rast_quat a = Q(1, 1, 0, -1);
    rast_quat_polar p;
    assert_ok(rast_quat_pow_polar(a, 2, &p));
    assert_near(p.r, 3, EXACT);
    assert_near(p.half_angle_deg, 109.47, 0.005);
    assert_vec3_near(p.axis, unit(1, 0, -1), EXACT);
    /* The product itself, -1 + 2i - 2k, has the same polar form. */
    assert_quat_near(mul(a, a), Q(-1, 2, 0, -2), 0.0);
    rast_quat_polar direct = polar_ok(mul(a, a));
    assert_near(direct.r, 3, EXACT);
    assert_near(direct.half_angle_deg, p.half_angle_deg, 1e-12);
    assert_vec3_near(direct.axis, p.axis, EXACT);
}

static void ch5_tut4ii(void **state)
{
    (void)state;
    rast_quat a = rast_quat_scale(Q(0, 1, -1, 1), 1 / sqrt(3));
    rast_quat_polar p;
    assert_ok(rast_quat_pow_polar(a, 2, &p));
    assert_near(p.r, 1, EXACT);
    assert_near(p.half_angle_deg, 180, EXACT);
    assert_vec3_near(p.axis, unit(1, -1, 1), EXACT);
    /* cos 180° + I sin 180° = -1: a unit pure quaternion squares to -1. */
    rast_quat sq;
    assert_ok(rast_quat_pow(a, 2, &sq));
    assert_quat_near(sq, Q(-1, 0, 0, 0), EXACT);
}

static void ch5_powers(void **state)
{
    (void)state;
    rast_quat a = Q(2, 1, -2, 3), p;
    /* a^3 by de Moivre equals a a a. */
    assert_ok(rast_quat_pow(a, 3, &p));
    assert_quat_near(p, mul(mul(a, a), a), 1e-11);
    assert_ok(rast_quat_pow(a, -1, &p));
    assert_quat_near(p, inv_ok(a), EXACT);
    assert_ok(rast_quat_pow(a, 0, &p));
    assert_quat_near(p, Q(1, 0, 0, 0), 0.0);
    assert_ok(rast_quat_pow(Q(0, 0, 0, 0), 0, &p));
    assert_quat_near(p, Q(1, 0, 0, 0), 0.0);
    assert_ok(rast_quat_pow(Q(0, 0, 0, 0), 2, &p));
    assert_quat_near(p, Q(0, 0, 0, 0), 0.0);
    p = Q(7, 7, 7, 7);
    assert_int_equal(rast_quat_pow(Q(0, 0, 0, 0), -2, &p), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_pow(Q(NAN, 0, 0, 0), 2, &p), RAST_EDEGENERATE);
    assert_int_equal(rast_quat_pow(Q(1e10, 0, 0, 0), 100, &p), RAST_EDEGENERATE); /* overflow */
    assert_quat_near(p, Q(7, 7, 7, 7), 0.0);
    rast_quat_polar pp = {9, 9, {9, 9, 9}};
    assert_int_equal(rast_quat_pow_polar(Q(0, 0, 0, 0), 2, &pp), RAST_EDEGENERATE);
}

/* ---- tutorial 5: square roots ---- */

static void ch5_tut5(void **state)
{
    (void)state;
    rast_quat a = Q(2, 1, -2, 3), s[2];
    assert_ok(rast_quat_sqrt(a, s));
    rast_vec3 I = unit(1, -2, 3);
    double c = sqrt((3 * sqrt(2) + 2) / 2), d = sqrt((3 * sqrt(2) - 2) / 2);
    rast_quat want = Q(c, I.x * d, I.y * d, I.z * d);
    assert_quat_near(s[0], want, EXACT);
    assert_quat_near(s[1], rast_quat_neg(want), EXACT);
    assert_quat_near(s[0], Q(1.7667, 0.2830, -0.5660, 0.8490), 0.00005);
    assert_quat_near(mul(s[0], s[0]), a, EXACT);
    assert_quat_near(mul(s[1], s[1]), a, EXACT);
}

static void ch5_sqrt_of_reals(void **state)
{
    (void)state;
    rast_quat s[2];
    assert_ok(rast_quat_sqrt(Q(9, 0, 0, 0), s));
    assert_quat_near(s[0], Q(3, 0, 0, 0), EXACT);
    assert_quat_near(s[1], Q(-3, 0, 0, 0), EXACT);
    /* -4 has infinitely many roots 2J; rast picks J = i. */
    assert_ok(rast_quat_sqrt(Q(-4, 0, 0, 0), s));
    assert_quat_near(s[0], Q(0, 2, 0, 0), EXACT);
    assert_quat_near(mul(s[1], s[1]), Q(-4, 0, 0, 0), EXACT);
    assert_ok(rast_quat_sqrt(Q(0, 0, 0, 0), s));
    assert_quat_near(s[0], Q(0, 0, 0, 0), 0.0);
    assert_int_equal(rast_quat_sqrt(Q(1, NAN, 0, 0), s), RAST_EDEGENERATE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch5_hamilton_rules),
        cmocka_unit_test(ch5_ex1),
        cmocka_unit_test(ch5_ex2),
        cmocka_unit_test(ch5_ex3),
        cmocka_unit_test(ch5_ex4i),
        cmocka_unit_test(ch5_ex4ii),
        cmocka_unit_test(ch5_ex4iii),
        cmocka_unit_test(ch5_notation_ex1),
        cmocka_unit_test(ch5_notation_ex2),
        cmocka_unit_test(ch5_notation_ex3),
        cmocka_unit_test(ch5_norm_ex1),
        cmocka_unit_test(ch5_norm_ex2),
        cmocka_unit_test(ch5_norm_ex3),
        cmocka_unit_test(ch5_inverse_ex),
        cmocka_unit_test(ch5_inverse_rejects_zero),
        cmocka_unit_test(ch5_matrix_ex),
        cmocka_unit_test(ch5_polar_ex1),
        cmocka_unit_test(ch5_polar_ex2),
        cmocka_unit_test(ch5_polar_ex3),
        cmocka_unit_test(ch5_polar_ex4),
        cmocka_unit_test(ch5_polar_real_quaternion),
        cmocka_unit_test(ch5_tut1i),
        cmocka_unit_test(ch5_tut1ii),
        cmocka_unit_test(ch5_tut1iii),
        cmocka_unit_test(ch5_tut1iv),
        cmocka_unit_test(ch5_tut1v),
        cmocka_unit_test(ch5_tut1vi),
        cmocka_unit_test(ch5_tut2i),
        cmocka_unit_test(ch5_tut2ii),
        cmocka_unit_test(ch5_tut2iii),
        cmocka_unit_test(ch5_tut2iv),
        cmocka_unit_test(ch5_tut2v),
        cmocka_unit_test(ch5_tut3i),
        cmocka_unit_test(ch5_tut3ii),
        cmocka_unit_test(ch5_tut3iii),
        cmocka_unit_test(ch5_tut3iv),
        cmocka_unit_test(ch5_tut4),
        cmocka_unit_test(ch5_tut4i),
        cmocka_unit_test(ch5_tut4ii),
        cmocka_unit_test(ch5_powers),
        cmocka_unit_test(ch5_tut5),
        cmocka_unit_test(ch5_sqrt_of_reals),
    };
    return cmocka_run_group_tests_name("ch5", tests, NULL, NULL);
}
