/*
 * rast calc clip XMIN YMIN XMAX YMAX segment X0 Y0 X1 Y1
 * rast calc clip XMIN YMIN XMAX YMAX polygon X Y X Y ...   (calc.h, §1.4)
 * A segment is clipped (its entry and exit parameters t0, t1 on
 * X(t) = P0 + t (P1 - P0), and the piece inside) and shielded (the pieces
 * outside); a polygon is clipped to the window, its corners in order.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/clip2d.h"

#include <stdlib.h>
#include <string.h>

static void say_segment(const char *label, rast_segment2 s, int digits)
{
    const double p[2] = {s.p0.x, s.p0.y}, q[2] = {s.p1.x, s.p1.y};
    printf("%s ", label);
    notation_tuple(stdout, p, 2, digits);
    printf(" to ");
    notation_tuple(stdout, q, 2, digits);
    printf("\n");
}

static int segment(const calc_args *a, rast_rect2 win, const double *k)
{
    char b[2][64];
    rast_segment2 seg = rast_segment2_make(rast_vec2_make(k[0], k[1]), rast_vec2_make(k[2], k[3]));
    bool visible = false;
    double t0 = 0, t1 = 0;
    rast_segment2 in, out[2];
    size_t n = 0;
    if (rast_clip2d_line_params(win, seg, &visible, &t0, &t1) != RAST_OK ||
        rast_clip2d_line(win, seg, &visible, &in) != RAST_OK ||
        rast_shield2d_line(win, seg, out, &n) != RAST_OK) {
        fprintf(stderr, "rast calc: the window has no width or no height\n");
        return EXIT_RENDER;
    }
    if (visible) {
        printf("clipped: t0 = %s, t1 = %s\n", notation_number(t0, a->digits, b[0], sizeof b[0]),
               notation_number(t1, a->digits, b[1], sizeof b[1]));
        say_segment("  inside:", in, a->digits);
    } else {
        printf("clipped: nothing of the segment is inside the window\n");
    }
    printf("shielded: %zu piece%s outside\n", n, n == 1 ? "" : "s");
    for (size_t i = 0; i < n; i++) {
        say_segment("  outside:", out[i], a->digits);
    }
    return EXIT_OK;
}

static int polygon(const calc_args *a, rast_rect2 win, const double *k, size_t n)
{
    rast_vec2 *in = calloc(n, sizeof *in);
    rast_vec2 *out = calloc(RAST_CLIP2D_POLYGON_MAX(n), sizeof *out);
    int rc = (in != NULL && out != NULL) ? EXIT_OK : EXIT_RENDER;
    size_t got = 0;
    for (size_t i = 0; rc == EXIT_OK && i < n; i++) {
        in[i] = rast_vec2_make(k[2 * i], k[2 * i + 1]);
    }
    if (rc == EXIT_OK &&
        rast_clip2d_polygon(win, in, n, out, RAST_CLIP2D_POLYGON_MAX(n), &got) != RAST_OK) {
        fprintf(stderr, "rast calc: the window has no width or no height\n");
        rc = EXIT_RENDER;
    }
    if (rc == EXIT_OK) {
        printf("clipped polygon: %zu corners\n", got);
        for (size_t i = 0; i < got; i++) {
            const double p[2] = {out[i].x, out[i].y};
            printf("  ");
            notation_tuple(stdout, p, 2, a->digits);
            printf("\n");
        }
    }
    free(in);
    free(out);
    return rc;
}

int calc_clip(const calc_args *a)
{
    size_t count = a->word_count;
    bool is_segment = count >= 6 && strcmp(a->words[5], "segment") == 0;
    bool is_polygon = count >= 6 && strcmp(a->words[5], "polygon") == 0;
    size_t values = count > 6 ? count - 6 : 0;
    if ((!is_segment && !is_polygon) || (is_segment && values != 4) ||
        (is_polygon && (values < 6 || values % 2 != 0))) {
        return calc_usage_error("clip takes XMIN YMIN XMAX YMAX, then segment X0 Y0 X1 Y1 or "
                                "polygon X Y X Y X Y ... (three corners or more)");
    }
    double w[4];
    double *k = calloc(values, sizeof *k);
    if (k == NULL) {
        return EXIT_RENDER;
    }
    bool ok = true;
    for (size_t i = 0; ok && i < 4; i++) {
        ok = calc_number(a->words[1 + i], "clip", &w[i]);
    }
    for (size_t i = 0; ok && i < values; i++) {
        ok = calc_number(a->words[6 + i], "clip", &k[i]);
    }
    rast_rect2 win = rast_rect2_make(w[0], w[1], w[2], w[3]);
    int rc = !ok ? EXIT_USAGE : is_segment ? segment(a, win, k) : polygon(a, win, k, values / 2);
    free(k);
    return rc;
}
