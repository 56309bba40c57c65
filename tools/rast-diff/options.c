/* Parsing rast-diff's command line: "--name VALUE" or "--name=VALUE". */
#include "options.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char diff_usage[] =
    "usage: rast-diff EXPECTED.png ACTUAL.png [options]\n"
    "Either file may be '-', standard input (not both). Images are compared at\n"
    "their own depth: T and E are in LSB of it (0..255 for 8-bit, 0..65535 for\n"
    "16-bit PNGs). Coordinates: IMAGE coordinates have the origin at the PNG's\n"
    "top-left pixel, y down; WINDOW coordinates at the bottom-left, y up, as\n"
    "rast's --trace prints pixels.\n"
    "  --tolerance T          per-channel tolerance in LSB, alpha included (default 1)\n"
    "  --tolerance-float F    the tolerance as a fraction 0..1 of full scale, for any\n"
    "                         depth: T = floor(F * 255) or floor(F * 65535)\n"
    "  --radius R             shift search radius in pixels (default 1)\n"
    "  --edge-threshold E     a pixel is on an edge when a neighbour differs by more\n"
    "                         than E LSB (default: the tolerance)\n"
    "  --shift-budget N|P%    most shift-accepted pixels, a count or a percentage of\n"
    "                         the compared pixels (default 0.1%)\n"
    "  --shift-window S       side of the sliding square that limits shift-accepted\n"
    "                         pixels, in pixels; no coordinates (default 8)\n"
    "  --shift-window-max K   most shift-accepted pixels in any such square (default 4)\n"
    "  --antialiasing         accept pixels that are anti-aliased in either image\n"
    "  --fail-empty           fail when exactly one image is all one colour\n"
    "  --allow-depth-mismatch compare an 8-bit with a 16-bit PNG, at 8 bits\n"
    "  --mask X,Y,W,H         ignore a rectangle in IMAGE coordinates: X,Y is its\n"
    "                         top-left pixel (repeatable)\n"
    "  --mask-window X,Y,W,H  ignore a rectangle in WINDOW coordinates: X,Y is its\n"
    "                         bottom-left pixel (repeatable)\n"
    "  --mask-outside-ellipse X,Y,RX,RY\n"
    "                         ignore every pixel whose centre lies outside the\n"
    "                         ellipse of centre X,Y and radii RX, RY (a circle when\n"
    "                         equal) in WINDOW coordinates, pixel centres at +1/2\n"
    "                         (rast render --circle-mask writes it)\n"
    "  --diff OUT.png         write expected | differences | actual (as the PNGs show)\n"
    "  --json                 print a JSON report instead of the summary line; both\n"
    "                         give positions in IMAGE coordinates\n"
    "  --quiet                print nothing; the exit code tells\n"
    "  --help, --version\n"
    "exit: 0 pass, 1 differ, 2 error, 3 size mismatch\n";

/* A whole decimal integer in lo..hi. */
static int parse_int(const char *s, long lo, long hi, long *out)
{
    if (s == NULL || *s == '\0') {
        return -1;
    }
    char *end = NULL;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) {
        return -1;
    }
    *out = v;
    return 0;
}

/* "P%" with up to four decimals, into parts per million. */
static int parse_percent(const char *s, int64_t *ppm)
{
    int64_t whole = 0, frac = 0;
    int digits = 0, places = 0;
    const char *c = s;
    for (; *c >= '0' && *c <= '9'; c++, digits++) {
        whole = whole * 10 + (*c - '0');
        if (whole > 100) {
            return -1;
        }
    }
    if (*c == '.') {
        for (c++; *c >= '0' && *c <= '9'; c++, places++, digits++) {
            if (places == 4) {
                return -1; /* finer than 1 ppm */
            }
            frac = frac * 10 + (*c - '0');
        }
    }
    if (digits == 0 || strcmp(c, "%") != 0) {
        return -1;
    }
    for (; places < 4; places++) {
        frac *= 10;
    }
    *ppm = whole * 10000 + frac;
    return *ppm <= 1000000 ? 0 : -1;
}

/* "F", a decimal fraction 0..1 with up to 9 decimals, into parts per 10^9. */
static int parse_fraction(const char *s, rast_diff_policy *p)
{
    const char *c = s;
    int64_t whole = 0, frac = 0;
    int digits = 0, places = 0;
    for (; *c >= '0' && *c <= '9' && digits < 2; c++, digits++) {
        whole = whole * 10 + (*c - '0');
    }
    if (*c == '.') {
        for (c++; *c >= '0' && *c <= '9'; c++, places++, digits++) {
            if (places == 9) {
                return -1; /* finer than 10^-9 */
            }
            frac = frac * 10 + (*c - '0');
        }
    }
    if (digits == 0 || *c != '\0') {
        return -1;
    }
    for (; places < 9; places++) {
        frac *= 10;
    }
    int64_t ppb = whole * RAST_DIFF_PPB + frac;
    if (ppb > RAST_DIFF_PPB) {
        return -1;
    }
    p->tolerance_is_fraction = true;
    p->tolerance_ppb = ppb;
    return 0;
}

static int parse_budget(const char *s, rast_diff_policy *p)
{
    if (s != NULL && strchr(s, '%') != NULL) {
        p->shift_budget_is_ratio = true;
        return parse_percent(s, &p->shift_budget_ppm);
    }
    long n = 0;
    if (parse_int(s, 0, LONG_MAX, &n) != 0) {
        return -1;
    }
    p->shift_budget_is_ratio = false;
    p->shift_budget_count = n;
    return 0;
}

static int parse_mask(const char *s, rast_diff_coords coords, rast_diff_policy *p)
{
    if (s == NULL || p->mask_count == RAST_DIFF_MAX_MASKS) {
        return -1;
    }
    long v[4];
    char buf[128];
    if (strlen(s) >= sizeof buf) {
        return -1;
    }
    strcpy(buf, s);
    char *field = buf;
    for (int i = 0; i < 4; i++) {
        char *comma = strchr(field, ',');
        if ((comma == NULL) != (i == 3)) {
            return -1;
        }
        if (comma != NULL) {
            *comma = '\0';
        }
        long lo = (i < 2) ? -RAST_IMAGE_MAX_SIZE : 1;
        if (parse_int(field, lo, RAST_IMAGE_MAX_SIZE, &v[i]) != 0) {
            return -1;
        }
        field = comma + 1;
    }
    rast_diff_rect r = {(int)v[0], (int)v[1], (int)v[2], (int)v[3]};
    return rast_diff_policy_add_mask(p, r, coords, NULL) == RAST_OK ? 0 : -1;
}

/* X,Y,RX,RY: four finite decimal numbers, the radii positive. */
static int parse_ellipse(const char *s, rast_diff_policy *p)
{
    double v[4];
    const char *at = s;
    for (int i = 0; i < 4; i++) {
        char *end = NULL;
        errno = 0;
        v[i] = strtod(at, &end);
        if (end == at || errno != 0 || !isfinite(v[i]) || *end != (i == 3 ? '\0' : ',')) {
            return -1;
        }
        at = end + 1;
    }
    if (!(v[2] > 0.0 && v[3] > 0.0)) {
        return -1;
    }
    p->mask_outside = true;
    p->inside = rast_ellipse2_make(v[0], v[1], v[2], v[3]);
    return 0;
}

/* An option taking an integer value in lo..hi. */
static int set_int(const char *value, long lo, long hi, int *field)
{
    long v = 0;
    if (parse_int(value, lo, hi, &v) != 0) {
        return -1;
    }
    *field = (int)v;
    return 0;
}

/* Apply the policy option `name` with `value`. Returns 0, or -1 for a bad
 * value. */
static int apply(const char *name, const char *value, rast_diff_policy *p)
{
    if (strcmp(name, "--tolerance") == 0) {
        p->tolerance_is_fraction = false; /* the later of the two tolerance options wins */
        return set_int(value, 0, 65535, &p->tolerance);
    }
    if (strcmp(name, "--tolerance-float") == 0) {
        return parse_fraction(value, p);
    }
    if (strcmp(name, "--radius") == 0) {
        return set_int(value, 0, 16, &p->radius);
    }
    if (strcmp(name, "--edge-threshold") == 0) {
        return set_int(value, 0, 65535, &p->edge_threshold);
    }
    if (strcmp(name, "--shift-budget") == 0) {
        return parse_budget(value, p);
    }
    if (strcmp(name, "--shift-window") == 0) {
        return set_int(value, 1, 64, &p->window);
    }
    if (strcmp(name, "--shift-window-max") == 0) {
        return set_int(value, 0, INT_MAX, &p->window_max);
    }
    if (strcmp(name, "--mask") == 0) {
        return parse_mask(value, RAST_DIFF_IMAGE_COORDS, p);
    }
    if (strcmp(name, "--mask-window") == 0) {
        return parse_mask(value, RAST_DIFF_WINDOW_COORDS, p);
    }
    if (strcmp(name, "--mask-outside-ellipse") == 0) {
        return value == NULL ? -1 : parse_ellipse(value, p);
    }
    return -1;
}

/* Flags without a value; returns 1 when name was one. */
static int apply_flag(const char *name, diff_options *o)
{
    bool *flag = strcmp(name, "--json") == 0                               ? &o->json
                 : strcmp(name, "--quiet") == 0 || strcmp(name, "-q") == 0 ? &o->quiet
                 : strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0  ? &o->help
                 : strcmp(name, "--version") == 0                          ? &o->version
                 : strcmp(name, "--antialiasing") == 0                     ? &o->policy.antialiasing
                 : strcmp(name, "--fail-empty") == 0                       ? &o->policy.fail_empty
                 : strcmp(name, "--allow-depth-mismatch") == 0 ? &o->policy.allow_depth_mismatch
                                                               : NULL;
    if (flag != NULL) {
        *flag = true;
    }
    return flag != NULL;
}

/* The options that take a value. */
static bool takes_value(const char *name)
{
    static const char *const names[] = {"--tolerance",
                                        "--tolerance-float",
                                        "--radius",
                                        "--edge-threshold",
                                        "--shift-budget",
                                        "--shift-window",
                                        "--shift-window-max",
                                        "--mask",
                                        "--mask-window",
                                        "--diff",
                                        "--mask-outside-ellipse"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (strcmp(name, names[i]) == 0) {
            return true;
        }
    }
    return false;
}

/* One option at argv[*i], with its value from "=VALUE" or the next word. */
static int parse_option(int argc, char **argv, int *i, diff_options *o, char *msg, size_t n)
{
    const char *arg = argv[*i];
    if (apply_flag(arg, o)) {
        return 0;
    }
    char name[64];
    const char *eq = strchr(arg, '=');
    size_t len = eq != NULL ? (size_t)(eq - arg) : strlen(arg);
    if (len >= sizeof name) {
        len = sizeof name - 1;
    }
    memcpy(name, arg, len);
    name[len] = '\0';
    if (!takes_value(name)) {
        snprintf(msg, n, "unknown option '%s'", arg);
        return -1;
    }
    const char *value = eq != NULL ? eq + 1 : (*i + 1 < argc ? argv[++*i] : NULL);
    if (value == NULL) {
        snprintf(msg, n, "%s needs a value", name);
        return -1;
    }
    if (strcmp(name, "--diff") == 0) {
        if (*value == '\0') {
            snprintf(msg, n, "--diff needs a file name");
            return -1;
        }
        o->diff_path = value;
        return 0;
    }
    if (apply(name, value, &o->policy) != 0) {
        snprintf(msg, n, "bad value '%s' for %s", value, name);
        return -1;
    }
    return 0;
}

int diff_options_parse(int argc, char **argv, diff_options *o, char *msg, size_t n)
{
    memset(o, 0, sizeof *o);
    rast_diff_policy_default(&o->policy);
    bool options_done = false;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (!options_done && strcmp(arg, "--") == 0) {
            options_done = true;
        } else if (!options_done && arg[0] == '-' && arg[1] != '\0') {
            if (parse_option(argc, argv, &i, o, msg, n) != 0) {
                return -1;
            }
        } else if (o->expected == NULL) {
            o->expected = arg;
        } else if (o->actual == NULL) {
            o->actual = arg;
        } else {
            snprintf(msg, n, "unexpected argument '%s'", arg);
            return -1;
        }
    }
    if (!o->help && !o->version && (o->actual == NULL)) {
        snprintf(msg, n, "two PNG files are needed");
        return -1;
    }
    if (o->actual != NULL && strcmp(o->expected, "-") == 0 && strcmp(o->actual, "-") == 0) {
        snprintf(msg, n, "only one of the two files can be '-' (standard input)");
        return -1;
    }
    return 0;
}
