/* Numbers, tuples, quaternions and matrices in the notes' notation
 * (notation/notation.h). */
#include "notation/notation.h"

#include <math.h>
#include <string.h>

static int clamp_digits(int digits)
{
    return digits < 0 ? 0 : digits > NOTATION_MAX_DIGITS ? NOTATION_MAX_DIGITS : digits;
}

const char *notation_number(double v, int digits, char *buf, size_t size)
{
    if (!isfinite(v)) {
        snprintf(buf, size, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
        return buf;
    }
    snprintf(buf, size, "%.*f", clamp_digits(digits), v);
    char *dot = strchr(buf, '.');
    if (dot != NULL) {
        char *end = buf + strlen(buf) - 1;
        while (end > dot && *end == '0') {
            *end-- = '\0';
        }
        if (end == dot) {
            *end = '\0';
        }
    }
    if (strcmp(buf, "-0") == 0) {
        snprintf(buf, size, "0");
    }
    return buf;
}

void notation_tuple(FILE *out, const double *v, size_t n, int digits)
{
    char b[64];
    fputc('(', out);
    for (size_t i = 0; i < n; i++) {
        fprintf(out, "%s%s", i ? ", " : "", notation_number(v[i], digits, b, sizeof b));
    }
    fputc(')', out);
}

/* The real part, then each unit's part with its sign apart: "2 - 3i + 0j". */
static void hypercomplex(FILE *out, const double *part, const char *units, int digits)
{
    char b[64];
    fprintf(out, "%s", notation_number(part[0], digits, b, sizeof b));
    for (size_t i = 0; units[i] != '\0'; i++) {
        const char *s = notation_number(part[1 + i], digits, b, sizeof b);
        bool minus = s[0] == '-';
        fprintf(out, " %c %s%c", minus ? '-' : '+', minus ? s + 1 : s, units[i]);
    }
}

void notation_complex(FILE *out, double re, double im, int digits)
{
    const double part[2] = {re, im};
    hypercomplex(out, part, "i", digits);
}

void notation_quat(FILE *out, rast_quat q, int digits)
{
    const double part[4] = {q.w, q.x, q.y, q.z};
    hypercomplex(out, part, "ijk", digits);
}

/* One row of a matrix; the columns are as wide as the longest number the
 * digits allow, so the rows line up. */
static void matrix_row(FILE *out, const double *row, int n, int digits)
{
    char b[64];
    int width = 5 + clamp_digits(digits);
    fprintf(out, "  (");
    for (int c = 0; c < n; c++) {
        fprintf(out, " %*s", width, notation_number(row[c], digits, b, sizeof b));
    }
    fprintf(out, " )\n");
}

void notation_matrix4(FILE *out, const char *name, const rast_mat4 *m, int digits)
{
    fprintf(out, "%s =\n", name);
    for (int r = 0; r < 4; r++) {
        matrix_row(out, m->m[r], 4, digits);
    }
}

void notation_matrix3(FILE *out, const char *name, const rast_mat3 *m, int digits)
{
    fprintf(out, "%s =\n", name);
    for (int r = 0; r < 3; r++) {
        matrix_row(out, m->m[r], 3, digits);
    }
}

rast_vec3 notation_small_numbers(rast_vec3 v)
{
    const double c[3] = {fabs(v.x), fabs(v.y), fabs(v.z)};
    double least = 0;
    for (int i = 0; i < 3; i++) {
        if (c[i] > 1e-9 && (least == 0 || c[i] < least)) {
            least = c[i];
        }
    }
    return least > 0 ? rast_vec3_scale(v, 1.0 / least) : v;
}
