/*
 * scene/decimal.h - decimal text to the nearest double, exactly as strtod
 * rounds it, without strtod's cost for the numbers scene and OBJ files
 * hold, and without its dependence on the locale. Not part of the public
 * API.
 *
 * Most numbers take Clinger's fast path: a significand of at most 19
 * digits that is at most 2^53 is a double exactly, and so is 10^k for
 * k <= 22, so m * 10^k or m / 10^k is a single IEEE operation, rounded once,
 * which is the correctly rounded result. A larger exponent is folded into
 * m while m stays at most 2^53. Anything else (more digits, or a power of
 * ten beyond 10^22 or below 10^-22) goes to strtod, rewritten as digits and
 * an exponent with no decimal point, which every locale reads the same.
 */
#ifndef RAST_SCENE_DECIMAL_H
#define RAST_SCENE_DECIMAL_H

#include <stddef.h>

/* The double nearest to the number s[0..n), rounded as strtod rounds (ties
 * to even), ±inf beyond the largest double, ±0 or a subnormal below the
 * smallest. s must be the whole of a number of the grammar
 * [+-]? (D+ ('.' D*)? | '.' D+) ([eE] [+-]? D+)? and shorter than
 * SCENE_DECIMAL_MAX characters. */
double scene_decimal_to_double(const char *s, size_t n);

/* The longest number scene_decimal_to_double takes, plus one. */
#define SCENE_DECIMAL_MAX 512

#endif
