/*
 * rast calc mirror-plane X1 Y1 Z1 X2 Y2 Z2 (calc.h): the plane in which
 * the two points are mirror images (chapter 2 tutorial 9), with normal
 * P2 - P1 through their midpoint, as a x + b y + c z = d and in the
 * smallest whole numbers the notes give it in.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/transform.h"

#include <math.h>

static void say_plane(rast_plane pl, int digits)
{
    const double k[3] = {pl.a, pl.b, pl.c};
    const char *const names[3] = {"x", "y", "z"};
    char b[64];
    for (int i = 0; i < 3; i++) {
        const char *s = notation_number(k[i], digits, b, sizeof b);
        bool minus = s[0] == '-';
        if (i == 0) {
            printf("%s%s", s, names[i]);
        } else {
            printf(" %c %s%s", minus ? '-' : '+', minus ? s + 1 : s, names[i]);
        }
    }
    printf(" = %s\n", notation_number(pl.d, digits, b, sizeof b));
}

int calc_mirror_plane(const calc_args *a)
{
    if (a->word_count != 7) {
        return calc_usage_error("mirror-plane wants two points, X1 Y1 Z1 X2 Y2 Z2");
    }
    double v[6];
    for (int i = 0; i < 6; i++) {
        if (!calc_number(a->words[1 + i], "mirror-plane", &v[i])) {
            return EXIT_USAGE;
        }
    }
    rast_plane pl;
    if (rast_plane_mirror(rast_vec3_make(v[0], v[1], v[2]), rast_vec3_make(v[3], v[4], v[5]),
                          &pl) != RAST_OK) {
        fprintf(stderr, "rast calc: the two points are the same: no plane mirrors one onto the "
                        "other\n");
        return EXIT_RENDER;
    }
    printf("normal P2 - P1 through the midpoint: ");
    say_plane(pl, a->digits);
    rast_vec3 n = rast_plane_normal(pl);
    rast_vec3 small = notation_small_numbers(n);
    double k = fabs(n.x) > 0 ? small.x / n.x : fabs(n.y) > 0 ? small.y / n.y : small.z / n.z;
    printf("in small numbers: ");
    say_plane(rast_plane_make(small.x, small.y, small.z, pl.d * k), a->digits);
    return EXIT_OK;
}
