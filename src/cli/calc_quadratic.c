/*
 * rast calc quadratic A B C (calc.h): the roots of a x^2 + b x + c = 0 by
 * the formula of §4.1, complex when the discriminant is negative.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/complex.h"

static void say_root(const char *name, rast_complex z, int digits)
{
    printf("%s = ", name);
    notation_complex(stdout, z.re, z.im, digits);
    printf("\n");
}

int calc_quadratic(const calc_args *a)
{
    if (a->word_count != 4) {
        return calc_usage_error("quadratic wants the coefficients A B C of a x^2 + b x + c = 0");
    }
    double k[3];
    for (int i = 0; i < 3; i++) {
        if (!calc_number(a->words[1 + i], "quadratic", &k[i])) {
            return EXIT_USAGE;
        }
    }
    rast_complex roots[2];
    if (rast_complex_quadratic(k[0], k[1], k[2], roots) != RAST_OK) {
        fprintf(stderr, "rast calc: a = 0: not a quadratic\n");
        return EXIT_RENDER;
    }
    char b[64];
    printf("discriminant b^2 - 4ac = %s\n",
           notation_number(k[1] * k[1] - 4 * k[0] * k[2], a->digits, b, sizeof b));
    say_root("x1", roots[0], a->digits);
    say_root("x2", roots[1], a->digits);
    return EXIT_OK;
}
