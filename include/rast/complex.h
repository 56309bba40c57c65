/*
 * rast/complex.h - complex numbers: chapter 4 of the notes.
 *
 * A complex number z = a + bi is the pair {re = a, im = b} (notes §4.1,
 * §4.5). Arithmetic follows §4.2 (i² = -1); the conjugate is §4.6, division
 * by the conjugate of the denominator §4.7, and the polar form r[θ] =
 * r(cos θ + i sin θ) with modulus and argument §4.8-§4.9.
 *
 * Conventions (docs/api.md gives the ones every maths header shares):
 * - Angles are degrees at the API; each function taking or giving an angle
 *   has a _rad twin.
 * - The principal argument lies in (-180°, 180°]: the negative real axis has
 *   argument +180°, never -180° (notes §4.9, and the tutorials' range).
 * - Plane points are the notes' row vectors (x, y) = x + yi; multiplying by
 *   cos θ + i sin θ turns a point through θ anticlockwise about the origin:
 *   that is rast_vec2_rotate and rast_vec2_rotate_about in rast/vec.h.
 * - Functions that cannot fail return the value. Functions that can fail
 *   return a rast_status: RAST_EDEGENERATE for a zero divisor, an argument of
 *   zero, a zero base raised to a negative power, or non-finite input; the
 *   output is left untouched on failure.
 *
 *     rast_complex q;
 *     rast_complex_div(rast_complex_make(3, 2), rast_complex_make(1, 2), &q);
 *     // q = 7/5 - 4/5 i  (notes §4.7)
 *     double r, deg;
 *     rast_complex_to_polar(rast_complex_make(-3, sqrt(3)), &r, &deg);
 *     // r = 2√3, deg = 150  (notes §4.9)
 */
#ifndef RAST_COMPLEX_H
#define RAST_COMPLEX_H

#include "rast/status.h"
#include "rast/vec.h"

#include <stdbool.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

typedef struct rast_complex {
    double re, im;
} rast_complex;

rast_complex rast_complex_make(double re, double im);
bool rast_complex_is_finite(rast_complex z);

/* §4.2: componentwise sum and difference, and (ac - bd) + (ad + bc)i. */
rast_complex rast_complex_add(rast_complex a, rast_complex b);
rast_complex rast_complex_sub(rast_complex a, rast_complex b);
rast_complex rast_complex_mul(rast_complex a, rast_complex b);
/* s z for a real s. */
rast_complex rast_complex_scale(rast_complex z, double s);

/* §4.6: z̄ = a - bi. */
rast_complex rast_complex_conj(rast_complex z);

/* §4.7: a / b = a b̄ / |b|². RAST_EDEGENERATE when b = 0 or an input is not
 * finite. */
rast_status rast_complex_div(rast_complex a, rast_complex b, rast_complex *out);
/* 1 / z, the same rule. */
rast_status rast_complex_inverse(rast_complex z, rast_complex *out);

/* §4.9: |z| = √(a² + b²) (computed without overflow). */
double rast_complex_modulus(rast_complex z);

/* §4.9: the principal argument, in (-180°, 180°] (radians: (-π, π]).
 * RAST_EDEGENERATE for z = 0 (no argument) or non-finite z. */
rast_status rast_complex_arg(rast_complex z, double *angle_deg);
rast_status rast_complex_arg_rad(rast_complex z, double *angle_rad);

/* §4.8: z = r[θ], with r = |z| and θ the principal argument. RAST_EDEGENERATE
 * for z = 0 or non-finite z. */
rast_status rast_complex_to_polar(rast_complex z, double *r, double *angle_deg);
rast_status rast_complex_to_polar_rad(rast_complex z, double *r, double *angle_rad);
/* r(cos θ + i sin θ). */
rast_complex rast_complex_from_polar(double r, double angle_deg);
rast_complex rast_complex_from_polar_rad(double r, double angle_rad);

/* §4.3 and tutorial 3: z^n for any integer n, by repeated squaring (so small
 * Gaussian integers stay exact: i^4 = 1, (-4i)^5 = -1024i). z^0 = 1, also for
 * z = 0. A negative n gives 1 / z^|n|: RAST_EDEGENERATE when z = 0. */
rast_status rast_complex_pow(rast_complex z, int n, rast_complex *out);

/* §4.1: the roots of a x² + b x + c = 0 for real a, b, c by
 * x = (-b ± √(b² - 4ac)) / 2a. roots[0] takes the + sign, roots[1] the -
 * sign; a negative discriminant gives the conjugate pair -b/2a ± i√(4ac-b²)/2a.
 * RAST_EDEGENERATE when a = 0 (not a quadratic) or a coefficient is not
 * finite. */
rast_status rast_complex_quadratic(double a, double b, double c, rast_complex roots[2]);

#pragma GCC visibility pop

#endif
