/*
 * notes_example - one worked example of the notes, computed by the library.
 *
 * Notes §1.4 example 2: the window with lower left corner (1, 3) mapped to a
 * viewport at (0.2, 0.5) by T_w . S . T_v; the point (2.5, 3.5) lands at
 * (0.65, 0.6).
 */
#include "rast/mat.h"

#include <stdio.h>

static void print_mat3(const char *name, rast_mat3 m)
{
    printf("%s =\n", name);
    for (int r = 0; r < 3; r++) {
        printf("  ( %8.4g %8.4g %8.4g )\n", m.m[r][0], m.m[r][1], m.m[r][2]);
    }
}

int main(void)
{
    rast_mat3 tw = rast_mat3_make(1, 0, 0, 0, 1, 0, -1, -3, 1);
    rast_mat3 s = rast_mat3_make(0.3, 0, 0, 0, 0.2, 0, 0, 0, 1);
    rast_mat3 tv = rast_mat3_make(1, 0, 0, 0, 1, 0, 0.2, 0.5, 1);
    rast_mat3 m = rast_mat3_mul(rast_mat3_mul(tw, s), tv);
    rast_vec2 p;
    printf("notes §1.4 example 2: window to viewport, P'' = P . T_w . S . T_v\n");
    print_mat3("T_w . S . T_v", m);
    if (rast_mat3_apply_point(m, rast_vec2_make(2.5, 3.5), &p) != RAST_OK) {
        return 1;
    }
    printf("(2.5, 3.5) -> (%.4g, %.4g)\n", p.x, p.y);
    return 0;
}
