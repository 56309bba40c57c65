/*
 * rast calc complex 'EXPRESSION' (calc.h): a complex number worked out from
 * an expression written as chapter 4 writes them, then its real and
 * imaginary parts, conjugate, modulus, principal argument and polar form
 * (§4.2-§4.9). The expression has + - * / and whole powers ^N, brackets
 * ( ) and { }, multiplication by juxtaposition ("3(-1 + 4i)",
 * "(2 + i)(3 - 2i)"), the unit i ("2 - 3i", "i"), and conj(z), re(z),
 * im(z) and sqrt(x) for a real x >= 0. Every step is the maths library's
 * (rast/complex.h); an error is located in the argument, calc:K:COL.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/complex.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

typedef struct parser {
    const char *text, *at;
    size_t arg;
    int depth;
    bool failed;
} parser;

/* Brackets inside brackets: a bound, so that no text can exhaust the stack. */
#define COMPLEX_MAX_DEPTH 64

static rast_complex fail(parser *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static rast_complex fail(parser *p, const char *fmt, ...)
{
    if (!p->failed) {
        va_list ap;
        va_start(ap, fmt);
        calc_error_at_v(p->arg, (int)(p->at - p->text) + 1, fmt, ap);
        va_end(ap);
        p->failed = true;
    }
    return rast_complex_make(0, 0);
}

static void blanks(parser *p)
{
    while (*p->at == ' ' || *p->at == '\t') {
        p->at++;
    }
}

static bool word_is(parser *p, const char *w)
{
    size_t n = strlen(w);
    return strncmp(p->at, w, n) == 0 && p->at[n] == '(';
}

static rast_complex expr(parser *p);

/* ( expr ) or { expr }, p->at on the opening bracket. */
static rast_complex bracketed(parser *p)
{
    char close = (*p->at == '{') ? '}' : ')';
    if (++p->depth > COMPLEX_MAX_DEPTH) {
        return fail(p, "brackets are nested more than %d deep", COMPLEX_MAX_DEPTH);
    }
    p->at++;
    rast_complex z = expr(p);
    blanks(p);
    if (!p->failed && *p->at != close) {
        return fail(p, "expected '%c'", close);
    }
    p->at++;
    p->depth--;
    return z;
}

static rast_complex function(parser *p)
{
    static const char *const names[] = {"conj", "re", "im", "sqrt"};
    int which = 0;
    while (!word_is(p, names[which])) {
        which++;
    }
    p->at += strlen(names[which]);
    const char *arg_at = p->at;
    rast_complex z = bracketed(p);
    switch (which) {
    case 0:
        return rast_complex_conj(z);
    case 1:
        return rast_complex_make(z.re, 0);
    case 2:
        return rast_complex_make(z.im, 0);
    default:
        if (z.im != 0 || z.re < 0) {
            p->at = arg_at;
            return fail(p, "sqrt takes a real number >= 0 here");
        }
        return rast_complex_make(sqrt(z.re), 0);
    }
}

static bool starts_primary(parser *p)
{
    char c = *p->at;
    return isdigit((unsigned char)c) || c == '.' || c == 'i' || c == '(' || c == '{' ||
           word_is(p, "conj") || word_is(p, "re") || word_is(p, "im") || word_is(p, "sqrt");
}

/* A number (and i after it), i, a bracket or a function. */
static rast_complex primary(parser *p)
{
    blanks(p);
    if (*p->at == '(' || *p->at == '{') {
        return bracketed(p);
    }
    if (word_is(p, "conj") || word_is(p, "re") || word_is(p, "im") || word_is(p, "sqrt")) {
        return function(p);
    }
    if (*p->at == 'i') {
        p->at++;
        return rast_complex_make(0, 1);
    }
    if (!isdigit((unsigned char)*p->at) && *p->at != '.') {
        return fail(p, "expected a number, i, a bracket or conj/re/im/sqrt, found '%s'",
                    *p->at ? p->at : "the end");
    }
    char *end = NULL;
    double v = strtod(p->at, &end);
    if (end == p->at || !isfinite(v)) {
        return fail(p, "this number is not finite");
    }
    p->at = end;
    if (*p->at == 'i' && !isalpha((unsigned char)p->at[1])) {
        p->at++;
        return rast_complex_make(0, v);
    }
    return rast_complex_make(v, 0);
}

/* primary [^ N], N a whole number (negative too). */
static rast_complex power(parser *p)
{
    rast_complex z = primary(p);
    blanks(p);
    if (p->failed || *p->at != '^') {
        return z;
    }
    p->at++;
    blanks(p);
    char *end = NULL;
    long n = strtol(p->at, &end, 10);
    if (end == p->at || n < -1000 || n > 1000) {
        return fail(p, "'^' wants a whole number from -1000 to 1000");
    }
    rast_complex out;
    if (rast_complex_pow(z, (int)n, &out) != RAST_OK) {
        return fail(p, "this power has no value (0 to a negative power, or too large)");
    }
    p->at = end;
    return out;
}

static rast_complex unary(parser *p)
{
    blanks(p);
    if (*p->at == '-' || *p->at == '+') {
        bool minus = *p->at++ == '-';
        rast_complex z = unary(p);
        return minus ? rast_complex_scale(z, -1) : z;
    }
    return power(p);
}

/* Products and quotients, '*', '/' or side by side. */
static rast_complex term(parser *p)
{
    rast_complex z = unary(p);
    for (;;) {
        blanks(p);
        if (p->failed) {
            return z;
        }
        char op = *p->at;
        if (op == '*' || op == '/') {
            p->at++;
        } else if (!starts_primary(p)) {
            return z;
        }
        const char *at = p->at;
        rast_complex w = (op == '*' || op == '/') ? unary(p) : power(p);
        if (op == '/') {
            rast_complex q;
            if (!p->failed && rast_complex_div(z, w, &q) != RAST_OK) {
                p->at = at;
                return fail(p, "division by zero");
            }
            z = q;
        } else {
            z = rast_complex_mul(z, w);
        }
    }
}

static rast_complex expr(parser *p)
{
    rast_complex z = term(p);
    for (;;) {
        blanks(p);
        if (p->failed || (*p->at != '+' && *p->at != '-')) {
            return z;
        }
        bool minus = *p->at++ == '-';
        rast_complex w = term(p);
        z = minus ? rast_complex_sub(z, w) : rast_complex_add(z, w);
    }
}

static void say(const char *name, rast_complex z, int digits)
{
    printf("%s = ", name);
    notation_complex(stdout, z.re, z.im, digits);
    printf("\n");
}

static void describe(rast_complex z, int digits)
{
    char b[3][64];
    say("z", z, digits);
    printf("Re z = %s, Im z = %s\n", notation_number(z.re, digits, b[0], sizeof b[0]),
           notation_number(z.im, digits, b[1], sizeof b[1]));
    say("conjugate", rast_complex_conj(z), digits);
    double r = 0, angle = 0;
    if (rast_complex_to_polar(z, &r, &angle) != RAST_OK) {
        printf("|z| = 0: z = 0 has no argument\n");
        return;
    }
    const char *rs = notation_number(r, digits, b[0], sizeof b[0]);
    const char *as = notation_number(angle, digits, b[1], sizeof b[1]);
    printf("|z| = %s, arg z = %s (the principal argument, in (-180, 180])\n", rs, as);
    printf("z = %s(cos %s + i sin %s) = %s[%s]\n", rs, as, as, rs, as);
    printf("in radians: arg z = %s\n",
           notation_number(rast_deg_to_rad(angle), digits, b[2], sizeof b[2]));
}

int calc_complex(const calc_args *a)
{
    if (a->word_count != 2) {
        return calc_usage_error("complex wants one expression, e.g. '(2 + 3i)(4 + 5i)'");
    }
    parser p = {a->words[1], a->words[1], 2, 0, false};
    rast_complex z = expr(&p);
    blanks(&p);
    if (!p.failed && *p.at != '\0') {
        fail(&p, "unexpected '%s'", p.at);
    }
    if (p.failed) {
        return EXIT_RENDER;
    }
    if (!rast_complex_is_finite(z)) {
        fprintf(stderr, "rast calc: the value is too large to represent\n");
        return EXIT_RENDER;
    }
    describe(z, a->digits);
    return EXIT_OK;
}
