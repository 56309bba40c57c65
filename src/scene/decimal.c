/* Decimal text to double, correctly rounded (scene/decimal.h). */
#include "scene/decimal.h"

#include <float.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* The fast path needs each operation rounded once, to double. */
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#define DECIMAL_FAST_PATH 0
#else
#define DECIMAL_FAST_PATH 1
#endif

/* An exponent beyond this (either way) gives 0 or infinity whatever the
 * fewer than SCENE_DECIMAL_MAX digits say, so larger ones are clamped. */
#define EXPONENT_CLAMP 100000

#define TWO_TO_53 ((uint64_t)1 << 53)

/* The number as m * 10^e with its sign; `inexact` when digits after the
 * first 19 significant ones were not zero and m lost them. */
typedef struct decimal {
    bool negative, inexact;
    uint64_t m;
    int digits; /* significant digits held in m */
    long e;
} decimal;

static bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* One digit of the significand; `fraction` when it is after the point. */
static void take_digit(decimal *d, int digit, bool fraction)
{
    if (d->digits < 19) {
        d->m = d->m * 10 + (uint64_t)digit;
        d->digits += (d->m != 0);
        d->e -= fraction;
    } else {
        d->e += !fraction;
        d->inexact |= (digit != 0);
    }
}

/* The written exponent at s[i..n), clamped. */
static long read_exponent(const char *s, size_t i, size_t n)
{
    bool negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        negative = (s[i] == '-');
        i++;
    }
    long v = 0;
    for (; i < n && is_digit(s[i]); i++) {
        if (v < EXPONENT_CLAMP) {
            v = v * 10 + (s[i] - '0');
        }
    }
    return negative ? -v : v;
}

/* Split s[0..n) into sign, significand and exponent. */
static decimal scan(const char *s, size_t n)
{
    decimal d = {false, false, 0, 0, 0};
    size_t i = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        d.negative = (s[i] == '-');
        i++;
    }
    for (; i < n && is_digit(s[i]); i++) {
        take_digit(&d, s[i] - '0', false);
    }
    if (i < n && s[i] == '.') {
        for (i++; i < n && is_digit(s[i]); i++) {
            take_digit(&d, s[i] - '0', true);
        }
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        d.e += read_exponent(s, i + 1, n);
    }
    return d;
}

/* m * 10^e when that is one correctly rounded operation on exact doubles. */
static bool fast_path(const decimal *d, double *out)
{
    static const double pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    uint64_t m = d->m;
    long e = d->e;
    if (!DECIMAL_FAST_PATH || d->inexact) {
        return false;
    }
    while (m > TWO_TO_53 && m % 10 == 0) { /* trailing zeros */
        m /= 10;
        e++;
    }
    while (e > 22 && m <= TWO_TO_53 / 10) { /* 10^e beyond the table */
        m *= 10;
        e--;
    }
    if (m > TWO_TO_53 || e < -22 || e > 22) {
        return false;
    }
    double v = (double)m;
    v = (e >= 0) ? v * pow10[e] : v / pow10[-e];
    *out = v;
    return true;
}

/* strtod on the significant digits of s and an exponent: "DDDDeX", no
 * decimal point, so that the locale cannot change the reading. */
static double slow_path(const char *s, size_t n)
{
    char buf[SCENE_DECIMAL_MAX + 32];
    size_t k = 0, i = 0;
    long fraction_digits = 0;
    bool fraction = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        buf[k++] = s[i++];
    }
    for (; i < n && (is_digit(s[i]) || s[i] == '.'); i++) {
        if (s[i] == '.') {
            fraction = true;
        } else if (k < SCENE_DECIMAL_MAX) {
            buf[k++] = s[i];
            fraction_digits += fraction;
        }
    }
    long e = (i < n) ? read_exponent(s, i + 1, n) : 0;
    snprintf(buf + k, sizeof buf - k, "e%ld", e - fraction_digits);
    return strtod(buf, NULL);
}

double scene_decimal_to_double(const char *s, size_t n)
{
    decimal d = scan(s, n);
    double v = 0.0;
    if (d.m == 0) {
        v = 0.0; /* every digit is 0, whatever the exponent */
    } else if (!fast_path(&d, &v)) {
        return slow_path(s, n);
    }
    return d.negative ? -v : v;
}
