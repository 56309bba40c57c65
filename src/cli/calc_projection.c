/*
 * rast calc projection 'KIND ...' ['KIND ...'] --point X Y Z (calc.h): the
 * projections of chapter 3 as matrices, their product in the order given,
 * and the points through it with the divide by w. Each KIND is one of
 *
 *   par-i | par-j | par-k          Par onto x = 0, y = 0, z = 0 (§3.1)
 *   orth A B C D                   T_orth onto a x + b y + c z = d (§3.1.1)
 *   par A B C D along VX VY VZ     T_par along v onto the plane (tutorial 13)
 *   per-k D | per-j D | per-i D    Per_k from (0, 0, -D) onto z = 0 ... (§3.2.1)
 *   from CX CY CZ onto A B C D     Per from the centre C onto the plane
 *                                  (Per_n for C = 0, §3.2.2; §3.2.3), with the
 *                                  projectability test of each point
 *   clip-volume N F                N(n, f) of the clipped volume (§3.2.4)
 *   viewport W H ZR X0 Y0          T(w, h, ZR, X0, Y0) (§3.2.4)
 *
 * With two points, the image segment P1' + u (P2' - P1') follows.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/projection.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One KIND read: its matrix, its name in the notes, and for a perspective
 * from a centre the centre and plane (for the test). */
typedef struct projection {
    rast_mat4 m;
    char name[16];
    bool has_centre;
    rast_vec3 centre;
    rast_plane plane;
} projection;

typedef struct spec {
    char *word[16];
    size_t count;
    size_t arg;       /* the argument's place, for messages */
    const char *text; /* the argument, which the words point into */
} spec;

static bool spec_fail(const spec *s, const char *msg)
{
    calc_error_at(s->arg, 1, "%s", msg);
    return false;
}

/* The numbers word[from .. from + n - 1]. */
static bool spec_numbers(const spec *s, size_t from, size_t n, double *out)
{
    if (from + n > s->count) {
        return spec_fail(s, "too few numbers (rast calc --help lists each projection's)");
    }
    for (size_t i = 0; i < n; i++) {
        char *end = NULL;
        out[i] = strtod(s->word[from + i], &end);
        if (*s->word[from + i] == '\0' || *end != '\0' || !isfinite(out[i])) {
            calc_error_at(s->arg, (int)(s->word[from + i] - s->text) + 1,
                          "'%s' is not a finite number", s->word[from + i]);
            return false;
        }
    }
    return true;
}

static bool spec_ends(const spec *s, size_t n)
{
    return s->count == n ? true : spec_fail(s, "too many words for this projection");
}

static bool is(const spec *s, size_t i, const char *w)
{
    return i < s->count && strcmp(s->word[i], w) == 0;
}

static bool read_par(const spec *s, projection *p)
{
    const char *k = s->word[0];
    p->m = strcmp(k, "par-i") == 0   ? rast_mat4_par_i()
           : strcmp(k, "par-j") == 0 ? rast_mat4_par_j()
                                     : rast_mat4_par_k();
    snprintf(p->name, sizeof p->name, "Par_%c", k[4]);
    return spec_ends(s, 1);
}

static bool read_per_axis(const spec *s, projection *p)
{
    double d = 0;
    const char *k = s->word[0];
    if (!spec_numbers(s, 1, 1, &d) || !spec_ends(s, 2)) {
        return false;
    }
    rast_status st = k[4] == 'k'   ? rast_mat4_per_k(d, &p->m)
                     : k[4] == 'j' ? rast_mat4_per_j(d, &p->m)
                                   : rast_mat4_per_i(d, &p->m);
    snprintf(p->name, sizeof p->name, "Per_%c", k[4]);
    return st == RAST_OK ? true : spec_fail(s, "D = 0: the centre is on the plane");
}

static bool read_planar(const spec *s, projection *p)
{
    double k[7];
    bool along = is(s, 0, "par");
    if (!spec_numbers(s, 1, 4, k)) {
        return false;
    }
    rast_plane plane = rast_plane_make(k[0], k[1], k[2], k[3]);
    if (!along) {
        snprintf(p->name, sizeof p->name, "T_orth");
        return spec_ends(s, 5) && (rast_mat4_orth_plane(plane, &p->m) == RAST_OK ||
                                   spec_fail(s, "the plane's normal is zero"));
    }
    if (!is(s, 5, "along")) {
        return spec_fail(s, "par takes A B C D along VX VY VZ");
    }
    snprintf(p->name, sizeof p->name, "T_par");
    return spec_numbers(s, 6, 3, k + 4) && spec_ends(s, 9) &&
           (rast_mat4_par_plane(plane, rast_vec3_make(k[4], k[5], k[6]), &p->m) == RAST_OK ||
            spec_fail(s, "the direction is zero or parallel to the plane, or the normal is zero"));
}

static bool read_from(const spec *s, projection *p)
{
    double k[7];
    if (!spec_numbers(s, 1, 3, k) || !is(s, 4, "onto")) {
        return s->count > 4 && !is(s, 4, "onto") ? spec_fail(s, "from takes CX CY CZ onto A B C D")
                                                 : false;
    }
    if (!spec_numbers(s, 5, 4, k + 3) || !spec_ends(s, 9)) {
        return false;
    }
    p->has_centre = true;
    p->centre = rast_vec3_make(k[0], k[1], k[2]);
    p->plane = rast_plane_make(k[3], k[4], k[5], k[6]);
    bool origin = k[0] == 0 && k[1] == 0 && k[2] == 0;
    snprintf(p->name, sizeof p->name, "%s", origin ? "Per_n" : "Per");
    rast_status st = origin ? rast_mat4_per_origin(p->plane, &p->m)
                            : rast_mat4_perspective(p->centre, p->plane, &p->m);
    return st == RAST_OK ||
           spec_fail(s, "the centre is on the plane, or the plane's normal is zero");
}

static bool read_screen(const spec *s, projection *p)
{
    double k[5];
    if (is(s, 0, "clip-volume")) {
        snprintf(p->name, sizeof p->name, "N");
        return spec_numbers(s, 1, 2, k) && spec_ends(s, 3) &&
               (rast_mat4_clip_volume(k[0], k[1], &p->m) == RAST_OK ||
                spec_fail(s, "clip-volume wants 0 < N < F"));
    }
    snprintf(p->name, sizeof p->name, "T");
    if (!spec_numbers(s, 1, 5, k) || !spec_ends(s, 6)) {
        return false;
    }
    p->m = rast_mat4_viewport(k[0], k[1], k[2], k[3], k[4]);
    return true;
}

static bool read_projection(const spec *s, projection *p)
{
    memset(p, 0, sizeof *p);
    const char *k = s->count > 0 ? s->word[0] : "";
    if (strcmp(k, "par-i") == 0 || strcmp(k, "par-j") == 0 || strcmp(k, "par-k") == 0) {
        return read_par(s, p);
    }
    if (strcmp(k, "per-i") == 0 || strcmp(k, "per-j") == 0 || strcmp(k, "per-k") == 0) {
        return read_per_axis(s, p);
    }
    if (strcmp(k, "orth") == 0 || strcmp(k, "par") == 0) {
        return read_planar(s, p);
    }
    if (strcmp(k, "from") == 0) {
        return read_from(s, p);
    }
    if (strcmp(k, "clip-volume") == 0 || strcmp(k, "viewport") == 0) {
        return read_screen(s, p);
    }
    return spec_fail(s, "unknown projection (par-i, par-j, par-k, orth, par, per-i, per-j, "
                        "per-k, from, clip-volume or viewport)");
}

/* Split one argument into its words (at most 16). */
static bool split(char *text, size_t arg, spec *s)
{
    s->count = 0;
    s->arg = arg;
    s->text = text;
    for (char *w = strtok(text, " \t"); w != NULL; w = strtok(NULL, " \t")) {
        if (s->count == 16) {
            return spec_fail(s, "too many words for a projection");
        }
        s->word[s->count++] = w;
    }
    return true;
}

/* §3.2.3: whether the point can be projected from the centre: D_C and D_P
 * of opposite signs, or of one sign with |D_C| > |D_P| (the plane met in
 * front of the centre, t* = D_C / (D_C - D_P) > 0). */
static void say_test(const projection *p, rast_vec3 pt, int digits)
{
    char b[3][64];
    rast_projection_check c = rast_projection_possible(p->centre, p->plane, pt);
    double denom = c.d_c - c.d_p;
    printf("  D_C = %s, D_P = %s", notation_number(c.d_c, digits, b[0], sizeof b[0]),
           notation_number(c.d_p, digits, b[1], sizeof b[1]));
    if (denom != 0) {
        printf(", t* = D_C / (D_C - D_P) = %s",
               notation_number(c.d_c / denom, digits, b[2], sizeof b[2]));
    }
    printf(": %s\n", c.possible ? "projection possible"
                                : "projection not possible (no t* > 0: the plane is not met in "
                                  "front of the centre)");
}

static bool image(const rast_mat4 *m, rast_vec3 p, rast_vec3 *out)
{
    return rast_vec4_divide(rast_vec4_mul_mat4(rast_vec4_point(p), *m), out) == RAST_OK;
}

/* After N (§3.2.4): whether the point lies in the cube, so on the screen. */
static void say_cube(const projection *p, size_t n, rast_vec3 pt)
{
    rast_mat4 upto = rast_mat4_identity();
    for (size_t k = 0; k < n; k++) {
        upto = rast_mat4_mul(upto, p[k].m);
        if (strcmp(p[k].name, "N") == 0) {
            rast_vec4 h = rast_vec4_mul_mat4(rast_vec4_point(pt), upto);
            rast_vec3 c;
            bool inside =
                h.w > 0 && rast_vec4_divide(h, &c) == RAST_OK && rast_clip_cube_contains(c);
            printf("  after N: %s\n", inside ? "inside the cube |x|, |y|, |z| <= 1: on the screen"
                                             : "outside the cube: not on the screen");
            return;
        }
    }
}

static void write_all(const calc_args *a, const projection *p, size_t n, const rast_mat4 *m)
{
    for (size_t k = 0; k < n; k++) {
        notation_matrix4(stdout, p[k].name, &p[k].m, a->digits);
    }
    const char *name = n > 1 ? "M" : p[0].name;
    if (n > 1) {
        printf("M = %s", p[0].name);
        for (size_t k = 1; k < n; k++) {
            printf(" . %s", p[k].name);
        }
        printf("\n");
        notation_matrix4(stdout, "M", m, a->digits);
    }
    for (size_t i = 0; i < a->point_count; i++) {
        calc_map_point(a->points[i], name, m, a->digits);
        for (size_t k = 0; k < n; k++) {
            if (p[k].has_centre) {
                say_test(&p[k], a->points[i], a->digits);
            }
        }
        say_cube(p, n, a->points[i]);
    }
    rast_vec3 i0, i1;
    if (a->point_count == 2 && image(m, a->points[0], &i0) && image(m, a->points[1], &i1)) {
        const double d[3] = {i1.x - i0.x, i1.y - i0.y, i1.z - i0.z};
        const double s[3] = {i0.x, i0.y, i0.z};
        printf("image segment P1' + u (P2' - P1') = ");
        notation_tuple(stdout, s, 3, a->digits);
        printf(" + u ");
        notation_tuple(stdout, d, 3, a->digits);
        printf(", 0 <= u <= 1\n");
    }
}

int calc_projection(const calc_args *a)
{
    if (!calc_points_are(a, 3, "projection")) {
        return EXIT_USAGE;
    }
    size_t n = a->word_count - 1;
    if (n == 0) {
        return calc_usage_error("projection wants one or more projections, e.g. 'orth 5 -2 3 2'");
    }
    projection *p = calloc(n, sizeof *p);
    char **copies = calloc(n, sizeof *copies);
    int rc = (p != NULL && copies != NULL) ? EXIT_OK : EXIT_RENDER;
    rast_mat4 m = rast_mat4_identity();
    for (size_t k = 0; rc == EXIT_OK && k < n; k++) {
        spec s;
        copies[k] = strdup(a->words[k + 1]);
        if (copies[k] == NULL || !split(copies[k], k + 2, &s) || !read_projection(&s, &p[k])) {
            rc = EXIT_RENDER;
        } else {
            m = rast_mat4_mul(m, p[k].m);
        }
    }
    if (rc == EXIT_OK) {
        write_all(a, p, n, &m);
    }
    for (size_t k = 0; copies != NULL && k < n; k++) {
        free(copies[k]);
    }
    free(copies);
    free(p);
    return rc;
}
