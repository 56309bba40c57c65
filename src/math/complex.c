/* Complex numbers (notes ch.4): see rast/complex.h. */
#include "rast/complex.h"

#include <math.h>

rast_complex rast_complex_make(double re, double im)
{
    rast_complex z = {re, im};
    return z;
}

bool rast_complex_is_finite(rast_complex z)
{
    return isfinite(z.re) && isfinite(z.im);
}

rast_complex rast_complex_add(rast_complex a, rast_complex b)
{
    return rast_complex_make(a.re + b.re, a.im + b.im);
}

rast_complex rast_complex_sub(rast_complex a, rast_complex b)
{
    return rast_complex_make(a.re - b.re, a.im - b.im);
}

rast_complex rast_complex_mul(rast_complex a, rast_complex b)
{
    /* (a + bi)(c + di) = (ac - bd) + (ad + bc)i, using i² = -1 (notes §4.2). */
    return rast_complex_make(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}

rast_complex rast_complex_scale(rast_complex z, double s)
{
    return rast_complex_make(z.re * s, z.im * s);
}

rast_complex rast_complex_conj(rast_complex z)
{
    return rast_complex_make(z.re, -z.im);
}

rast_status rast_complex_div(rast_complex a, rast_complex b, rast_complex *out)
{
    if (!rast_complex_is_finite(a) || !rast_complex_is_finite(b)) {
        return RAST_EDEGENERATE;
    }
    /* Multiply top and bottom by the conjugate of b: the bottom becomes the
     * real number |b|² (notes §4.6, §4.7). */
    double d = b.re * b.re + b.im * b.im;
    if (d == 0.0) {
        return RAST_EDEGENERATE;
    }
    rast_complex top = rast_complex_mul(a, rast_complex_conj(b));
    rast_complex q = rast_complex_make(top.re / d, top.im / d);
    if (!rast_complex_is_finite(q)) {
        return RAST_EDEGENERATE; /* |b|² underflowed or the quotient overflowed */
    }
    *out = q;
    return RAST_OK;
}

rast_status rast_complex_inverse(rast_complex z, rast_complex *out)
{
    return rast_complex_div(rast_complex_make(1.0, 0.0), z, out);
}

double rast_complex_modulus(rast_complex z)
{
    return hypot(z.re, z.im);
}

rast_status rast_complex_arg_rad(rast_complex z, double *angle_rad)
{
    /* The argument of a + bi is the direction of the plane point (a, b),
     * with the same principal range (-π, π]. */
    return rast_vec2_arg_rad(rast_vec2_make(z.re, z.im), angle_rad);
}

rast_status rast_complex_arg(rast_complex z, double *angle_deg)
{
    double t = 0.0;
    rast_status s = rast_complex_arg_rad(z, &t);
    if (s != RAST_OK) {
        return s;
    }
    *angle_deg = rast_rad_to_deg(t);
    return RAST_OK;
}

rast_status rast_complex_to_polar_rad(rast_complex z, double *r, double *angle_rad)
{
    double t = 0.0;
    rast_status s = rast_complex_arg_rad(z, &t);
    if (s != RAST_OK) {
        return s;
    }
    *r = rast_complex_modulus(z);
    *angle_rad = t;
    return RAST_OK;
}

rast_status rast_complex_to_polar(rast_complex z, double *r, double *angle_deg)
{
    double t = 0.0;
    rast_status s = rast_complex_to_polar_rad(z, r, &t);
    if (s == RAST_OK) {
        *angle_deg = rast_rad_to_deg(t);
    }
    return s;
}

rast_complex rast_complex_from_polar_rad(double r, double angle_rad)
{
    return rast_complex_make(r * cos(angle_rad), r * sin(angle_rad));
}

rast_complex rast_complex_from_polar(double r, double angle_deg)
{
    return rast_complex_from_polar_rad(r, rast_deg_to_rad(angle_deg));
}

/* z^m for m >= 0 by repeated squaring: exact while the parts stay small
 * integers. */
static rast_complex power_unsigned(rast_complex z, unsigned m)
{
    rast_complex result = rast_complex_make(1.0, 0.0);
    rast_complex base = z;
    while (m != 0u) {
        if (m & 1u) {
            result = rast_complex_mul(result, base);
        }
        m >>= 1u;
        if (m != 0u) {
            base = rast_complex_mul(base, base);
        }
    }
    return result;
}

rast_status rast_complex_pow(rast_complex z, int n, rast_complex *out)
{
    if (!rast_complex_is_finite(z)) {
        return RAST_EDEGENERATE;
    }
    /* |n| as unsigned, valid for INT_MIN too. */
    unsigned m = n < 0 ? 0u - (unsigned)n : (unsigned)n;
    rast_complex p = power_unsigned(z, m);
    if (!rast_complex_is_finite(p)) {
        return RAST_EDEGENERATE; /* overflow */
    }
    if (n < 0) {
        return rast_complex_inverse(p, out); /* zero base: no inverse */
    }
    *out = p;
    return RAST_OK;
}

rast_status rast_complex_quadratic(double a, double b, double c, rast_complex roots[2])
{
    if (!isfinite(a) || !isfinite(b) || !isfinite(c) || a == 0.0) {
        return RAST_EDEGENERATE;
    }
    double disc = b * b - 4.0 * a * c;
    double centre = -b / (2.0 * a);
    /* √disc is real for disc >= 0; otherwise √disc = i √(-disc) (notes §4.1). */
    double half = sqrt(fabs(disc)) / (2.0 * a);
    if (disc >= 0.0) {
        roots[0] = rast_complex_make(centre + half, 0.0);
        roots[1] = rast_complex_make(centre - half, 0.0);
    } else {
        roots[0] = rast_complex_make(centre, half);
        roots[1] = rast_complex_make(centre, -half);
    }
    return RAST_OK;
}
