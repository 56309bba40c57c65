/*
 * Complex numbers and quaternions as the notes write them (calc.h):
 * "2 - i + 2j - 3k", "3 + 4i", "(2 - 3i + j)/7", "3(4i + 2j)". A term is a
 * number, a unit (i, or i, j, k for a quaternion), or a number and a unit;
 * a unit given twice adds up. Errors are located in the argument
 * (calc:K:COL, K the argument's place among the words).
 */
#include "cli/calc.h"

#include "cli.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader {
    const char *text, *at;
    const char *units; /* "i" or "ijk" */
    size_t arg;        /* the argument's place, from 1 */
} reader;

static bool fail(const reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool fail(const reader *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    calc_error_at_v(r->arg, (int)(r->at - r->text) + 1, fmt, ap);
    va_end(ap);
    return false;
}

static void skip_blanks(reader *r)
{
    while (*r->at == ' ' || *r->at == '\t') {
        r->at++;
    }
}

/* A number at r->at, if one starts there. */
static bool number(reader *r, double *out, bool *got)
{
    *got = false;
    if (!isdigit((unsigned char)*r->at) && *r->at != '.') {
        return true;
    }
    char *end = NULL;
    double v = strtod(r->at, &end);
    if (end == r->at || !isfinite(v)) {
        return fail(r, "this number is not finite or not a number");
    }
    r->at = end;
    *out = v;
    *got = true;
    return true;
}

/* The number after a '/', not 0. */
static bool divisor(reader *r, double *out)
{
    bool got = false;
    skip_blanks(r);
    if (!number(r, out, &got)) {
        return false;
    }
    return (got && *out != 0) ? true : fail(r, "expected a number other than 0 after '/'");
}

/* "/ N" after a term, if there is one: *v is divided by N. */
static bool term_divisor(reader *r, double *v)
{
    skip_blanks(r);
    if (*r->at != '/' || r->at[1] == '\0') {
        return true;
    }
    const char *slash = r->at++;
    double d = 1;
    skip_blanks(r);
    if (!isdigit((unsigned char)*r->at) && *r->at != '.') {
        r->at = slash; /* not a term's divisor */
        return true;
    }
    if (!divisor(r, &d)) {
        return false;
    }
    *v /= d;
    return true;
}

/* One signed term into part[0] (the real part) or part[1..]. */
static bool term(reader *r, double sign, double *part)
{
    double v = 1;
    bool got = false;
    skip_blanks(r);
    if (!number(r, &v, &got)) {
        return false;
    }
    skip_blanks(r);
    const char *u = (*r->at != '\0') ? strchr(r->units, *r->at) : NULL;
    if (u == NULL && !got) {
        return fail(r, "expected a number or %s, found '%s'",
                    strlen(r->units) == 1 ? "i" : "i, j, k", *r->at ? r->at : "the end");
    }
    r->at += (u != NULL);
    if (!term_divisor(r, &v)) {
        return false;
    }
    part[u != NULL ? 1 + (u - r->units) : 0] += sign * v;
    return true;
}

/* A sum of terms up to the end or a ')'. */
static bool sum(reader *r, double *part)
{
    double sign = 1;
    skip_blanks(r);
    if (*r->at == '+' || *r->at == '-') {
        sign = (*r->at++ == '-') ? -1 : 1;
    }
    for (;;) {
        if (!term(r, sign, part)) {
            return false;
        }
        skip_blanks(r);
        if (*r->at != '+' && *r->at != '-') {
            return true;
        }
        sign = (*r->at++ == '-') ? -1 : 1;
    }
}

/* K( sum ) / N, either factor optional, or a plain sum. */
bool calc_written(const char *text, const char *units, size_t arg, double *part)
{
    reader r = {text, text, units, arg};
    size_t n = 1 + strlen(units);
    for (size_t i = 0; i < n; i++) {
        part[i] = 0;
    }
    double scale = 1;
    bool got = false;
    skip_blanks(&r);
    const char *start = r.at;
    if (!number(&r, &scale, &got)) {
        return false;
    }
    skip_blanks(&r);
    if (got && *r.at != '(') {
        r.at = start; /* the number was the first term */
        scale = 1;
    }
    bool bracket = *r.at == '(';
    r.at += bracket;
    if (!sum(&r, part)) {
        return false;
    }
    if (bracket && *r.at++ != ')') {
        r.at--;
        return fail(&r, "expected ')'");
    }
    skip_blanks(&r);
    if (*r.at == '/') {
        r.at++;
        skip_blanks(&r);
        double d = 0;
        if (!divisor(&r, &d)) {
            return false;
        }
        scale /= d;
    }
    skip_blanks(&r);
    if (*r.at != '\0') {
        return fail(&r, "unexpected '%s'", r.at);
    }
    for (size_t i = 0; i < n; i++) {
        part[i] *= scale;
    }
    return true;
}
