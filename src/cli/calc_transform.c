/*
 * rast calc TRANSFORM [TRANSFORM ...] (calc.h): each transform statement
 * read by the scene language's own parser and written as its factors in
 * the notes' form, then the product in the order they apply (notes §2.5),
 * its inverse, and the points it moves as row vectors.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/pipeline.h"
#include "rast/scene.h"

#include "rast/transform.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The k-th transform (from 1) read as line k of a file called "calc", so
 * that its errors say calc:K:COL: the text is preceded by k - 1 empty lines. */
rast_status calc_parse_transform(const char *word, size_t k, rast_xform *out, rast_error *err)
{
    size_t len = strlen(word);
    char *text = malloc(len + k);
    if (text == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "rast calc: out of memory");
    }
    memset(text, '\n', k - 1);
    memcpy(text + k - 1, word, len + 1);
    rast_status s = rast_xform_parse(text, "calc", out, err);
    free(text);
    return s;
}

void calc_map_point(rast_vec3 p, const char *name, const rast_mat4 *m, int digits)
{
    rast_vec4 h = rast_vec4_point(p);
    rast_vec4 q = rast_vec4_mul_mat4(h, *m);
    const double in[4] = {h.x, h.y, h.z, h.w}, row[4] = {q.x, q.y, q.z, q.w};
    notation_tuple(stdout, in, 4, digits);
    printf(" . %s = ", name);
    notation_tuple(stdout, row, 4, digits);
    if (q.w != 1) {
        rast_vec3 d;
        if (rast_vec4_divide(q, &d) == RAST_OK) {
            const double c[3] = {d.x, d.y, d.z};
            printf(" -> ");
            notation_tuple(stdout, c, 3, digits);
        } else {
            printf(" (w' = 0: no point)");
        }
    }
    printf("\n");
}

/* Every transform read and checked, and the product into *m, before
 * anything is printed, so that a wrong one prints nothing but its error. */
static int read_transforms(const calc_args *a, rast_xform *xf, rast_mat4 *m)
{
    *m = rast_mat4_identity();
    for (size_t k = 0; k < a->word_count; k++) {
        rast_error err;
        rast_mat4 own;
        if (calc_parse_transform(a->words[k], k + 1, &xf[k], &err) != RAST_OK ||
            rast_xform_matrix(&xf[k], &own, &err) != RAST_OK) {
            fprintf(stderr, "%s\n", err.message);
            return EXIT_RENDER;
        }
        xf[k].loc.file = NULL; /* the statement is printed; where it was is plain */
        *m = rast_mat4_mul(*m, own);
    }
    return EXIT_OK;
}

/* Each transform's factors and matrix, then the product's name and rows
 * when there is more than one. */
static void write_transforms(const calc_args *a, const rast_xform *xf, const rast_mat4 *m)
{
    for (size_t k = 0; k < a->word_count; k++) {
        char name[32];
        snprintf(name, sizeof name, "M%zu", k + 1);
        rast_error err;
        (void)notation_xform(stdout, &xf[k], name, a->digits, NULL, &err);
    }
    if (a->word_count > 1) {
        printf("M = M1");
        for (size_t k = 1; k < a->word_count; k++) {
            printf(" . M%zu", k + 1);
        }
        printf("\n");
        notation_matrix4(stdout, "M", m, a->digits);
    }
}

/* When the top-left 3x3 block of m is a rotation, its angle and axis
 * (chapter 2 tutorials 11-12: the trace and the off-diagonal differences). */
static void write_rotation(const char *name, const rast_mat4 *m, int digits)
{
    rast_vec3 axis;
    double angle = 0;
    rast_mat3 r = rast_mat4_linear(*m);
    if (rast_mat3_det(r) <= 0 || rast_mat3_to_axis_angle(r, &axis, &angle) != RAST_OK) {
        return;
    }
    char b[64];
    printf("the 3x3 block of %s is a rotation by %s", name,
           notation_number(angle, digits, b, sizeof b));
    if (angle != 0) {
        const rast_vec3 w = notation_small_numbers(axis);
        const double unit[3] = {axis.x, axis.y, axis.z}, small[3] = {w.x, w.y, w.z};
        printf(" about the unit axis ");
        notation_tuple(stdout, unit, 3, digits);
        printf(", parallel to ");
        notation_tuple(stdout, small, 3, digits);
    }
    printf(" (trace %s)\n", notation_number(rast_mat3_trace(r), digits, b, sizeof b));
}

static int run(const calc_args *a, const rast_xform *xf, const rast_mat4 *m)
{
    const char *name = a->word_count > 1 ? "M" : "M1";
    char inv_name[8];
    snprintf(inv_name, sizeof inv_name, "%s^-1", name);
    rast_mat4 inv;
    if (a->inverse && (rast_mat4_inverse(*m, &inv) != RAST_OK || !rast_mat4_is_finite(inv))) {
        fprintf(stderr, "rast calc: %s is singular: it has no inverse\n", name);
        return EXIT_RENDER;
    }
    write_transforms(a, xf, m);
    write_rotation(name, m, a->digits);
    if (a->inverse) {
        notation_matrix4(stdout, inv_name, &inv, a->digits);
    }
    for (size_t i = 0; i < a->point_count; i++) {
        calc_map_point(a->points[i], name, m, a->digits);
        if (a->inverse) {
            calc_map_point(a->points[i], inv_name, &inv, a->digits);
        }
    }
    return EXIT_OK;
}

int calc_transforms(const calc_args *a)
{
    if (!calc_points_are(a, 3, "transforms")) {
        return EXIT_USAGE;
    }
    rast_xform *xf = calloc(a->word_count, sizeof *xf);
    if (xf == NULL) {
        fprintf(stderr, "rast calc: out of memory\n");
        return EXIT_RENDER;
    }
    rast_mat4 m;
    int rc = read_transforms(a, xf, &m);
    if (rc == EXIT_OK) {
        rc = run(a, xf, &m);
    }
    free(xf);
    return rc;
}
