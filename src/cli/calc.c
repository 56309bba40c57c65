/*
 * `rast calc`: the options every form shares (--digits, --point, --inverse,
 * --help) and the choice of form (calc.h).
 */
#include "cli/calc.h"

#include "cli.h"

#include "args/args.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* The help, in parts (one string literal would pass the length C11 promises). */
static const char *const calc_usage_text[] = {
    "usage: rast calc [options] TRANSFORM [TRANSFORM ...]\n"
    "       rast calc [options] quat A [times|plus|minus B | power N | sqrt]\n"
    "       rast calc [options] rotation ROTATION [ROTATION ...] --point X Y Z\n"
    "       rast calc [options] mirror-plane X1 Y1 Z1 X2 Y2 Z2 | quadratic A B C\n"
    "       rast calc [options] complex EXPRESSION\n"
    "       rast calc [options] window|workstation|circle|rotated|complete|clip ...\n"
    "       rast calc [options] projection PROJECTION [PROJECTION ...] --point X Y Z\n"
    "\n",
    "The notes' constructions from the command line. Row vectors: a point is the\n"
    "row (x, y, z, 1) and P' = P . M; matrices are printed row by row. Quote each\n"
    "transform, rotation or quaternion as one argument.\n"
    "\n",
    "  rast calc window XMIN YMIN XMAX YMAX [to XMIN YMIN XMAX YMAX]\n"
    "                   [aspect low|centre|high]                (chapter 1)\n"
    "      T_w, S, T_v and T = T_w . S . T_v from the window onto the viewport (the\n"
    "      unit square when not given); with aspect, onto the largest\n"
    "      subviewport with the window's aspect ratio, placed low, centred or high.\n"
    "  rast calc workstation XMIN YMIN XMAX YMAX  the unit square onto a device\n"
    "  rast calc circle CX CY R to CX CY R       a circular window onto a circle\n"
    "  rast calc rotated AX AY BX BY CX CY DX DY [lower-left K] [along-x K]\n"
    "                   [to XMIN YMIN XMAX YMAX]\n"
    "      The rectangle ABCD as a window: T_w, R, S, T_v; K is a corner, A to D\n"
    "      (lower-left A, along-x B when not given).\n"
    "  rast calc complete W to V then W2 to V2    (each four numbers) the two\n"
    "      stages, normalisation then workstation, and their product.\n"
    "  Points for these are --point X Y, rows (x, y, 1).\n"
    "  rast calc clip XMIN YMIN XMAX YMAX segment X0 Y0 X1 Y1\n"
    "      The segment clipped (t0, t1 and the piece inside) and shielded.\n"
    "  rast calc clip XMIN YMIN XMAX YMAX polygon X Y X Y X Y ...\n"
    "      The polygon clipped to the window, its corners in order.\n"
    "\n"
    "  rast calc 'TRANSFORM' ['TRANSFORM' ...]                  (chapter 2)\n"
    "      Any transform statement of the scene language:\n"
    "      translate X Y Z | scale S | scale SX SY SZ [about PX PY PZ]\n"
    "      | rotate x|y|z DEG | rotate DEG about AX AY AZ [through PX PY PZ]\n"
    "      | reflect normal NX NY NZ [through PX PY PZ] | align VX VY VZ to UX UY UZ\n"
    "      | quaternion W X Y Z | quaternion DEG about AX AY AZ | matrix M00 ... M33\n"
    "      (DEG in degrees, or radians with the suffix rad: 15rad). Each is printed\n"
    "      as the notes build it (rotate about an axis through a point:\n"
    "      T_-p . R_{theta,v} . T_p, each factor with its matrix), then its own\n"
    "      matrix M1, M2, ...; with more than one, their product M = M1 . M2 ... in\n"
    "      the order they apply. When the 3x3 block of the result is a rotation,\n"
    "      its angle and axis follow (from the trace and the off-diagonal\n"
    "      differences).\n"
    "\n",
    "  rast calc projection 'PROJECTION' ['PROJECTION' ...]     (chapter 3)\n"
    "      Each PROJECTION is one of: par-i | par-j | par-k (Par); orth A B C D\n"
    "      (T_orth onto a x + b y + c z = d); par A B C D along VX VY VZ (T_par);\n"
    "      per-k D | per-j D | per-i D (Per_k, from (0, 0, -D) onto z = 0, ...);\n"
    "      from CX CY CZ onto A B C D (Per_n for C = 0, else the general Per, with\n"
    "      the projectability test D_C, D_P of each point); clip-volume N F (the\n"
    "      matrix N); viewport W H ZR X0 Y0 (T). Prints each matrix, the product\n"
    "      in the order given, each point's homogeneous row and its divide by w,\n"
    "      whether it is in the cube after N, and for two points the image\n"
    "      segment P1' + u (P2' - P1').\n"
    "\n",
    "  rast calc quat A                                         (chapter 5)\n"
    "      A quaternion as the notes write it: '2 - i + 2j - 3k', '(2 - 3i + j)/7',\n"
    "      '1/2 + i/3 - 2j/3 + k/4', '3(4i + 2j)'. Prints S(a), V(a), the\n"
    "      conjugate, |a|, a^-1 and the polar form r(cos theta + I sin theta).\n"
    "  rast calc quat A times B     ab by the matrix method (a0 a1 a2 a3) . M(b)\n"
    "  rast calc quat A plus B      a + b (and minus: a - b)\n"
    "  rast calc quat A power N     a^N for a whole N (negative too), its polar form\n"
    "  rast calc quat A sqrt        the two square roots\n"
    "\n",
    "  rast calc rotation 'ROTATION' ['ROTATION' ...] --point X Y Z   (chapter 6)\n"
    "      Rotation by quaternions: each ROTATION is rotate DEG about AX AY AZ\n"
    "      [through PX PY PZ], rotate x|y|z DEG or quaternion ...; it becomes\n"
    "      q = cos theta + I sin theta with theta half the angle. Several compose as\n"
    "      q = q2 q1 (the latest on the left) with the single rotation that is;\n"
    "      each point p goes through q p q^-1 (moved by -c first and back by +c\n"
    "      after, for an axis through c).\n"
    "\n",
    "  rast calc mirror-plane X1 Y1 Z1 X2 Y2 Z2                 (chapter 2)\n"
    "      The plane in which the two points are mirror images (normal P2 - P1\n"
    "      through their midpoint), also in small whole numbers.\n"
    "  rast calc complex 'EXPRESSION'                           (chapter 4)\n"
    "      A complex number from an expression: + - * / and whole powers ^N,\n"
    "      brackets ( ) { }, products side by side ('3(-1 + 4i)', '(2 + i)(3 - 2i)'),\n"
    "      i, conj(z), re(z), im(z), sqrt(x) for real x >= 0. Prints Re, Im, the\n"
    "      conjugate, the modulus, the principal argument and the polar form.\n"
    "  rast calc quadratic A B C                                (chapter 4)\n"
    "      The roots of a x^2 + b x + c = 0, complex when b^2 < 4ac.\n"
    "\n",
    "options:\n"
    "  --point X Y [Z] a point to map (repeatable, up to 64): X Y for chapter 1's\n"
    "                  forms, X Y Z for the others; a matrix that leaves w != 1\n"
    "                  is followed by the divide by w\n"
    "  --inverse       transforms: also print M^-1 and map the points back with it\n"
    "  --digits N      decimals in every number printed (0..12, default 4;\n"
    "                  trailing zeros are dropped)\n"
    "  -h, --help      show this help and exit\n"
    "\n",
    "Errors in a transform, rotation or quaternion are located as calc:K:COL, K\n"
    "the argument's place among the words that are not options, as if each were\n"
    "line K of a file. Exit codes: 0 ok, 1 such an error (or a singular matrix\n"
    "for --inverse), 2 usage (an unknown option, an option value that is not a\n"
    "finite number).\n",
};

void cli_calc_usage(FILE *out)
{
    for (size_t i = 0; i < sizeof calc_usage_text / sizeof calc_usage_text[0]; i++) {
        fputs(calc_usage_text[i], out);
    }
}

int calc_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "rast calc: ");
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(rast calc --help lists the forms and options)\n");
    return EXIT_USAGE;
}

void calc_error_at_v(size_t arg, int col, const char *fmt, va_list ap)
{
    fprintf(stderr, "calc:%zu:%d: error: ", arg, col);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
}

void calc_error_at(size_t arg, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    calc_error_at_v(arg, col, fmt, ap);
    va_end(ap);
}

bool calc_number(const char *s, const char *what, double *out)
{
    char *end = NULL;
    double v = (s != NULL && *s != '\0') ? strtod(s, &end) : NAN;
    if (end == NULL || *end != '\0' || !isfinite(v)) {
        calc_usage_error("%s wants a finite number, not '%s'", what, s != NULL ? s : "");
        return false;
    }
    *out = v;
    return true;
}

/* Whether s is the whole of a number (a word that may follow --point). */
static bool is_number(const char *s)
{
    char *end = NULL;
    (void)strtod(s, &end);
    return *s != '\0' && *end == '\0';
}

/* --point X Y [Z]: two numbers, and a third when the next word is one. */
static int point_option(int argc, char **argv, int *i, calc_args *a)
{
    if (*i + 2 >= argc) {
        return calc_usage_error("--point wants two or three numbers, X Y [Z]");
    }
    if (a->point_count == CALC_MAX_POINTS) {
        return calc_usage_error("at most %d --point options", CALC_MAX_POINTS);
    }
    int dims = (*i + 3 < argc && is_number(argv[*i + 3])) ? 3 : 2;
    double v[3] = {0, 0, 0};
    for (int k = 0; k < dims; k++) {
        if (!calc_number(argv[*i + 1 + k], "--point", &v[k])) {
            return EXIT_USAGE;
        }
    }
    a->point_dims[a->point_count] = dims;
    a->points[a->point_count++] = rast_vec3_make(v[0], v[1], v[2]);
    *i += dims;
    return EXIT_OK;
}

bool calc_points_are(const calc_args *a, int dims, const char *form)
{
    for (size_t i = 0; i < a->point_count; i++) {
        if (a->point_dims[i] != dims) {
            calc_usage_error("%s takes points of %d numbers (--point X Y%s)", form, dims,
                             dims == 3 ? " Z" : "");
            return false;
        }
    }
    return true;
}

/* An option at argv[*i], or -1 when argv[*i] is not one (a word). */
static int calc_option(int argc, char **argv, int *i, calc_args *a)
{
    const char *arg = argv[*i];
    const char *v = NULL;
    if (strcmp(arg, "--inverse") == 0) {
        a->inverse = true;
        return EXIT_OK;
    }
    if (strcmp(arg, "--point") == 0) {
        return point_option(argc, argv, i, a);
    }
    if (rast_args_option(argc, argv, i, "--digits", &v)) {
        if (v == NULL || !rast_args_int(v, 0, 12, &a->digits)) {
            return calc_usage_error("--digits wants a whole number from 0 to 12, not '%s'",
                                    v != NULL ? v : "");
        }
        return EXIT_OK;
    }
    if (arg[0] == '-' && arg[1] == '-') {
        return calc_usage_error("unknown option '%s'", arg);
    }
    return -1;
}

/* The form the first word names, else transform statements. */
static int calc_form(const calc_args *a)
{
    const char *first = a->words[0];
    if (strcmp(first, "quat") == 0) {
        return calc_quat(a);
    }
    if (strcmp(first, "rotation") == 0) {
        return calc_rotation(a);
    }
    if (strcmp(first, "mirror-plane") == 0) {
        return calc_mirror_plane(a);
    }
    if (strcmp(first, "projection") == 0) {
        return calc_projection(a);
    }
    if (strcmp(first, "window") == 0 || strcmp(first, "workstation") == 0 ||
        strcmp(first, "circle") == 0 || strcmp(first, "rotated") == 0 ||
        strcmp(first, "complete") == 0) {
        return calc_window(a);
    }
    if (strcmp(first, "clip") == 0) {
        return calc_clip(a);
    }
    if (strcmp(first, "complex") == 0) {
        return calc_complex(a);
    }
    if (strcmp(first, "quadratic") == 0) {
        return calc_quadratic(a);
    }
    return calc_transforms(a);
}

int cli_calc(int argc, char **argv)
{
    calc_args a;
    memset(&a, 0, sizeof a);
    a.digits = 4;
    char **words = calloc((size_t)argc, sizeof *words);
    if (words == NULL) {
        fprintf(stderr, "rast calc: out of memory\n");
        return EXIT_RENDER;
    }
    a.words = words;
    int rc = EXIT_OK;
    for (int i = 1; i < argc && rc == EXIT_OK; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            cli_calc_usage(stdout);
            free(words);
            return EXIT_OK;
        }
        int r = calc_option(argc, argv, &i, &a);
        if (r < 0) {
            words[a.word_count++] = argv[i];
        } else {
            rc = r;
        }
    }
    if (rc == EXIT_OK && a.word_count == 0) {
        rc = calc_usage_error(
            "nothing to calculate: give a transform, e.g. 'rotate 45 about 1 1 1'");
    }
    if (rc == EXIT_OK) {
        rc = calc_form(&a);
    }
    free(words);
    return rc;
}
