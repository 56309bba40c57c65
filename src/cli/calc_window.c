/*
 * The viewing transformations of chapter 1 (calc.h), each printed as its
 * stages and their product, then the --point X Y images (rows (x, y, 1)):
 *
 *   window XMIN YMIN XMAX YMAX [to XMIN YMIN XMAX YMAX] [aspect low|centre|high]
 *       T_w, S_{sx,sy}, T_v and T = T_w . S . T_v (§1.2; the viewport is the
 *       unit square when not given); with aspect, onto the largest
 *       subviewport with the window's aspect ratio, placed low, centred or
 *       high along the axis it does not fill (§1.3)
 *   workstation XMIN YMIN XMAX YMAX   the unit square onto the device
 *   circle CX CY R to CX CY R         a circular window onto a circular viewport
 *   rotated AX AY BX BY CX CY DX DY [lower-left K along-x K] [to XMIN YMIN XMAX YMAX]
 *       a rectangle ABCD as the window: T_w, R, S, T_v (example 3); K names
 *       a corner, A to D (lower-left A along-x B by default)
 *   complete W to V then W2 to V2     the two stages, normalisation then
 *                                     workstation, and the product
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/viewing2d.h"

#include <string.h>

typedef struct words {
    const calc_args *a;
    size_t at; /* the next word */
} words;

static bool more(const words *w)
{
    return w->at < w->a->word_count;
}

static bool next_is(const words *w, const char *word)
{
    return more(w) && strcmp(w->a->words[w->at], word) == 0;
}

static bool numbers(words *w, size_t n, double *out)
{
    for (size_t i = 0; i < n; i++) {
        if (!more(w)) {
            calc_usage_error("%s: too few numbers (rast calc --help)", w->a->words[0]);
            return false;
        }
        if (!calc_number(w->a->words[w->at++], w->a->words[0], &out[i])) {
            return false;
        }
    }
    return true;
}

static bool rect(words *w, rast_rect2 *out)
{
    double k[4];
    if (!numbers(w, 4, k)) {
        return false;
    }
    *out = rast_rect2_make(k[0], k[1], k[2], k[3]);
    return true;
}

static bool done(const words *w)
{
    if (more(w)) {
        calc_usage_error("%s: unexpected '%s' (rast calc --help)", w->a->words[0],
                         w->a->words[w->at]);
        return false;
    }
    return true;
}

static int degenerate(const char *what)
{
    fprintf(stderr, "rast calc: %s\n", what);
    return EXIT_RENDER;
}

/* The product's name and rows, then each point through it. */
static int finish(const calc_args *a, const char *name, const rast_mat3 *m)
{
    notation_matrix3(stdout, name, m, a->digits);
    for (size_t i = 0; i < a->point_count; i++) {
        rast_vec2 p = rast_vec2_make(a->points[i].x, a->points[i].y), q;
        const double in[3] = {p.x, p.y, 1};
        notation_tuple(stdout, in, 3, a->digits);
        printf(" . %s = ", name);
        if (rast_mat3_apply_point(*m, p, &q) != RAST_OK) {
            printf("no point (w = 0)\n");
            continue;
        }
        const double out[2] = {q.x, q.y};
        notation_tuple(stdout, out, 2, a->digits);
        printf("\n");
    }
    return EXIT_OK;
}

static int window(const calc_args *a, words *w)
{
    rast_rect2 win, view = rast_rect2_unit();
    if (!rect(w, &win) || (next_is(w, "to") && (w->at++, !rect(w, &view)))) {
        return EXIT_USAGE;
    }
    double align = -1;
    if (next_is(w, "aspect")) {
        w->at++;
        const char *place = more(w) ? a->words[w->at++] : "";
        align = strcmp(place, "low") == 0      ? RAST_ALIGN_LOW
                : strcmp(place, "centre") == 0 ? RAST_ALIGN_CENTRE
                : strcmp(place, "high") == 0   ? RAST_ALIGN_HIGH
                                               : -1;
        if (align < 0) {
            return calc_usage_error("aspect wants low, centre or high, not '%s'", place);
        }
    }
    if (!done(w)) {
        return EXIT_USAGE;
    }
    if (align >= 0) {
        rast_rect2 sub;
        double ratio = 0;
        if (rast_rect2_aspect(win, &ratio) != RAST_OK ||
            rast_rect2_subviewport(win, view, align, align, &sub) != RAST_OK) {
            return degenerate("the window or the viewport has no width or no height");
        }
        const double r[4] = {sub.xmin, sub.ymin, sub.xmax, sub.ymax};
        char b[64];
        printf("aspect ratio a = %s; subviewport (xmin, ymin, xmax, ymax) = ",
               notation_number(ratio, a->digits, b, sizeof b));
        notation_tuple(stdout, r, 4, a->digits);
        printf("\n");
        view = sub;
    }
    rast_mat3 tw, s, tv;
    if (rast_mat3_window_tw(win, &tw) != RAST_OK ||
        rast_mat3_window_scale(win, view, &s) != RAST_OK ||
        rast_mat3_viewport_tv(view, &tv) != RAST_OK) {
        return degenerate("the window or the viewport has no width or no height");
    }
    notation_matrix3(stdout, "T_w", &tw, a->digits);
    notation_matrix3(stdout, "S", &s, a->digits);
    notation_matrix3(stdout, "T_v", &tv, a->digits);
    rast_mat3 t = rast_mat3_mul(rast_mat3_mul(tw, s), tv);
    printf("T = T_w . S . T_v\n");
    return finish(a, "T", &t);
}

static int workstation(const calc_args *a, words *w)
{
    rast_rect2 device;
    rast_mat3 m;
    if (!rect(w, &device) || !done(w)) {
        return EXIT_USAGE;
    }
    if (rast_mat3_workstation(device, &m) != RAST_OK) {
        return degenerate("the device has no width or no height");
    }
    return finish(a, "T", &m);
}

static int circle(const calc_args *a, words *w)
{
    double k[6];
    rast_mat3 m;
    if (!numbers(w, 3, k)) {
        return EXIT_USAGE;
    }
    if (!next_is(w, "to")) {
        return calc_usage_error("circle takes CX CY R to CX CY R");
    }
    w->at++;
    if (!numbers(w, 3, k + 3) || !done(w)) {
        return EXIT_USAGE;
    }
    if (rast_mat3_circle_window_to_viewport(rast_circle2_make(k[0], k[1], k[2]),
                                            rast_circle2_make(k[3], k[4], k[5]), &m) != RAST_OK) {
        return degenerate("a circle has no radius");
    }
    return finish(a, "T", &m);
}

/* lower-left K / along-x K: a corner letter, A to D. */
static bool corner(words *w, int *out)
{
    const char *k = more(w) ? w->a->words[w->at++] : "";
    if (strlen(k) != 1 || k[0] < 'A' || k[0] > 'D') {
        calc_usage_error("a corner is A, B, C or D, not '%s'", k);
        return false;
    }
    *out = k[0] - 'A';
    return true;
}

static int rotated(const calc_args *a, words *w)
{
    double k[8];
    int lower_left = 0, along_x = 1;
    rast_rect2 view = rast_rect2_unit();
    if (!numbers(w, 8, k)) {
        return EXIT_USAGE;
    }
    if (next_is(w, "lower-left") && (w->at++, !corner(w, &lower_left))) {
        return EXIT_USAGE;
    }
    if (next_is(w, "along-x") && (w->at++, !corner(w, &along_x))) {
        return EXIT_USAGE;
    }
    if ((next_is(w, "to") && (w->at++, !rect(w, &view))) || !done(w)) {
        return EXIT_USAGE;
    }
    rast_rotated_window rw = rast_rotated_window_make(
        rast_vec2_make(k[0], k[1]), rast_vec2_make(k[2], k[3]), rast_vec2_make(k[4], k[5]),
        rast_vec2_make(k[6], k[7]), lower_left, along_x);
    rast_rotated_window_stages st;
    double angle = 0;
    if (rast_rotated_window_angle(&rw, &angle) != RAST_OK ||
        rast_rotated_window_stages_make(&rw, view, &st) != RAST_OK) {
        return degenerate("the four points are not a rectangle with the corners named, or the "
                          "viewport has no width or height");
    }
    char b[64];
    printf("the window is turned by theta = %s: R turns it back by -theta\n",
           notation_number(angle, a->digits, b, sizeof b));
    notation_matrix3(stdout, "T_w", &st.t_w, a->digits);
    notation_matrix3(stdout, "R", &st.r, a->digits);
    notation_matrix3(stdout, "S", &st.s, a->digits);
    notation_matrix3(stdout, "T_v", &st.t_v, a->digits);
    rast_mat3 t = rast_mat3_mul(rast_mat3_mul(rast_mat3_mul(st.t_w, st.r), st.s), st.t_v);
    printf("T = T_w . R . S . T_v\n");
    return finish(a, "T", &t);
}

static int complete(const calc_args *a, words *w)
{
    rast_rect2 r[4];
    static const char *const joins[3] = {"to", "then", "to"};
    if (!rect(w, &r[0])) {
        return EXIT_USAGE;
    }
    for (int i = 0; i < 3; i++) {
        if (!next_is(w, joins[i])) {
            return calc_usage_error("complete takes W to V then W2 to V2, four rectangles");
        }
        w->at++;
        if (!rect(w, &r[i + 1])) {
            return EXIT_USAGE;
        }
    }
    if (!done(w)) {
        return EXIT_USAGE;
    }
    rast_mat3 t1, t2, t;
    if (rast_mat3_window_to_viewport(r[0], r[1], &t1) != RAST_OK ||
        rast_mat3_window_to_viewport(r[2], r[3], &t2) != RAST_OK ||
        rast_mat3_viewing_complete(r[0], r[1], r[2], r[3], &t) != RAST_OK) {
        return degenerate("a window or a viewport has no width or no height");
    }
    notation_matrix3(stdout, "T_1", &t1, a->digits);
    notation_matrix3(stdout, "T_2", &t2, a->digits);
    printf("T = T_1 . T_2\n");
    return finish(a, "T", &t);
}

int calc_window(const calc_args *a)
{
    if (!calc_points_are(a, 2, a->words[0])) {
        return EXIT_USAGE;
    }
    words w = {a, 1};
    const char *form = a->words[0];
    return strcmp(form, "window") == 0        ? window(a, &w)
           : strcmp(form, "workstation") == 0 ? workstation(a, &w)
           : strcmp(form, "circle") == 0      ? circle(a, &w)
           : strcmp(form, "rotated") == 0     ? rotated(a, &w)
                                              : complete(a, &w);
}
