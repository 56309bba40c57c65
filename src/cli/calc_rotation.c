/*
 * rast calc rotation 'ROTATION' ['ROTATION' ...] --point X Y Z (calc.h):
 * rotations by quaternions, chapter 6. Each ROTATION is a transform
 * statement that turns (rotate DEG about AX AY AZ [through PX PY PZ],
 * rotate x|y|z DEG, quaternion ...); it becomes the unit quaternion
 * q = cos theta + I sin theta with theta half its angle (§6.1). Several
 * compose as q = q_n ... q_1, the latest on the left (§6.2), with the single
 * rotation that q is; each point p, as the pure quaternion p, goes through
 * q p q^-1, moved first by -c and back by +c for an axis through c.
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/quaternion.h"

#include <stdlib.h>

typedef struct turn {
    rast_quat q;
    rast_vec3 centre;
} turn;

/* The quaternion of a rotation statement, or false when it is not one. */
static bool turn_of(const rast_xform *xf, turn *out)
{
    static const rast_vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    out->centre = rast_vec3_make(0, 0, 0);
    switch (xf->kind) {
    case RAST_XF_ROTATE_X:
    case RAST_XF_ROTATE_Y:
    case RAST_XF_ROTATE_Z:
        return rast_quat_from_axis_angle(axes[xf->kind - RAST_XF_ROTATE_X], xf->angle_deg,
                                         &out->q) == RAST_OK;
    case RAST_XF_ROTATE_AXIS:
        out->centre = xf->p;
        return rast_quat_from_axis_angle(xf->v, xf->angle_deg, &out->q) == RAST_OK;
    case RAST_XF_QUATERNION:
        out->q = xf->q;
        return true;
    default:
        return false;
    }
}

static void say_vec3(rast_vec3 v, int digits)
{
    const double c[3] = {v.x, v.y, v.z};
    notation_tuple(stdout, c, 3, digits);
}

/* "NAME = cos theta + I sin theta with theta = ..., I = ...: a rotation by
 * 2 theta", then NAME in components. */
static void say_turn(const char *name, rast_quat q, int digits)
{
    char b[2][64];
    rast_quat_polar polar;
    if (rast_quat_to_polar(q, &polar) == RAST_OK) {
        printf("%s = cos %s + I sin %s with I = ", name,
               notation_number(polar.half_angle_deg, digits, b[0], sizeof b[0]), b[0]);
        say_vec3(polar.axis, digits);
        printf(" (parallel to ");
        say_vec3(notation_small_numbers(polar.axis), digits);
        printf("): a rotation by 2 theta = %s about I\n",
               notation_number(2 * polar.half_angle_deg, digits, b[1], sizeof b[1]));
    }
    printf("%s = ", name);
    notation_quat(stdout, q, digits);
    printf("\n");
}

static bool at_origin(rast_vec3 c)
{
    return c.x == 0 && c.y == 0 && c.z == 0;
}

/* One point through every rotation in turn. */
static void move_point(rast_vec3 p, const turn *t, size_t n, int digits)
{
    printf("p = ");
    say_vec3(p, digits);
    printf("\n");
    for (size_t k = 0; k < n; k++) {
        rast_quat inv = rast_quat_conj(t[k].q); /* unit: the inverse is the conjugate */
        rast_vec3 moved = rast_vec3_sub(p, t[k].centre);
        if (!at_origin(t[k].centre)) {
            printf("  p_T = p - c = ");
            say_vec3(moved, digits);
            printf("\n");
        }
        rast_quat turned = rast_quat_mul(rast_quat_mul(t[k].q, rast_quat_pure(moved)), inv);
        printf("  q%zu p%s q%zu^-1 = ", k + 1, at_origin(t[k].centre) ? "" : "_T", k + 1);
        notation_quat(stdout, turned, digits);
        printf("\n");
        p = rast_vec3_add(rast_quat_vector(turned), t[k].centre);
        if (!at_origin(t[k].centre)) {
            printf("  + c = ");
            say_vec3(p, digits);
            printf("\n");
        }
    }
    printf("image ");
    say_vec3(p, digits);
    printf("\n");
}

static int read_turns(const calc_args *a, turn *t)
{
    for (size_t k = 1; k < a->word_count; k++) {
        rast_xform xf;
        rast_error err;
        if (calc_parse_transform(a->words[k], k + 1, &xf, &err) != RAST_OK) {
            fprintf(stderr, "%s\n", err.message);
            return EXIT_RENDER;
        }
        if (!turn_of(&xf, &t[k - 1])) {
            calc_error_at(k + 1, 1,
                          "'%s' is not a rotation: rotation takes rotate DEG about AX AY AZ "
                          "[through PX PY PZ], rotate x|y|z DEG or quaternion ...",
                          a->words[k]);
            return EXIT_RENDER;
        }
    }
    return EXIT_OK;
}

static void write_turns(const calc_args *a, const turn *t, size_t n)
{
    bool all_at_origin = true;
    rast_quat q = rast_quat_make(1, 0, 0, 0);
    for (size_t k = 0; k < n; k++) {
        char name[32];
        snprintf(name, sizeof name, "q%zu", k + 1);
        printf("%s: %s\n", name, a->words[k + 1]);
        say_turn(name, t[k].q, a->digits);
        if (!at_origin(t[k].centre)) {
            printf("  the axis passes through c = ");
            say_vec3(t[k].centre, a->digits);
            printf("\n");
            all_at_origin = false;
        }
        q = rast_quat_mul(t[k].q, q); /* the latest on the left */
    }
    if (n > 1 && all_at_origin) {
        printf("q = q%zu", n);
        for (size_t k = n - 1; k > 0; k--) {
            printf(" q%zu", k);
        }
        printf(" (the latest on the left)\n");
        say_turn("q", q, a->digits);
    }
    for (size_t i = 0; i < a->point_count; i++) {
        move_point(a->points[i], t, n, a->digits);
    }
}

int calc_rotation(const calc_args *a)
{
    if (!calc_points_are(a, 3, "rotation")) {
        return EXIT_USAGE;
    }
    size_t n = a->word_count - 1;
    if (n == 0) {
        return calc_usage_error("rotation wants one or more rotations, e.g. 'rotate 90 about 1 0 "
                                "0', and --point X Y Z");
    }
    turn *t = calloc(n, sizeof *t);
    if (t == NULL) {
        fprintf(stderr, "rast calc: out of memory\n");
        return EXIT_RENDER;
    }
    int rc = read_turns(a, t);
    if (rc == EXIT_OK) {
        write_turns(a, t, n);
    }
    free(t);
    return rc;
}
