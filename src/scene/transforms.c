/*
 * Transform statements -> rast_xform: the transforms table
 * (scene/statements.h), each row's handler filling the rast_xform it is given.
 *
 * Each statement becomes one rast_xform exactly as written: the model keeps
 * the list, never a product, so the OSMesa reference can rebuild each step
 * with GL's own calls. Degenerate input is refused here, at its statement:
 * a zero rotation axis, reflection normal, alignment vector or quaternion.
 */
#include "scene/statements.h"

#include "rast/quaternion.h"

#include <math.h>
#include <string.h>

/* The word `want` at argument position i (tokens from 1). */
static rast_status scene_expect_word(scene_parser *p, const scene_stmt *st, size_t i,
                                     const char *want, const char *usage)
{
    const scene_token *t = &st->tok[i];
    if (!scene_tok_is(t, want)) {
        return scene_fail_tok(p, t, RAST_EPARSE, "expected '%s', found '%.*s' (usage: %s)", want,
                              SCENE_TOK_ARGS(t), usage);
    }
    return RAST_OK;
}

/* A direction that must not be the zero vector. */
static rast_status scene_direction(scene_parser *p, const scene_token *t, const char *what,
                                   rast_vec3 *out)
{
    rast_status st = scene_arg_vec3(p, t, out);
    if (st != RAST_OK) {
        return st;
    }
    rast_vec3 unit;
    if (rast_vec3_normalize(*out, &unit) != RAST_OK) {
        bool zero = out->x == 0 && out->y == 0 && out->z == 0;
        return scene_fail_tok(p, t, RAST_EDEGENERATE, "%s %s", what,
                              zero ? "is the zero vector"
                                   : "is too small or too large to normalise");
    }
    return RAST_OK;
}

/* Each handler fills the rast_xform c->ctx from a statement whose argument
 * count is within its row's (the forms in between are checked here). */

static rast_status scene_xf_translate(scene_parser *p, const scene_call *c)
{
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_TRANSLATE;
    return scene_arg_vec3(p, &c->st->tok[1], &xf->v);
}

static rast_status scene_xf_scale(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    size_t argc = c->argc;
    const char *usage = c->row->usage;
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_SCALE;
    size_t factors = (argc == 1 || argc == 5) ? 1 : 3;
    if (argc != 1 && argc != 3 && argc != 5 && argc != 7) {
        return scene_arg_count(p, st, argc, argc < 3 ? 3 : 0, argc < 7 ? 3 : 7, usage);
    }
    rast_status s;
    if (factors == 1) {
        double k = 0;
        s = scene_arg_number(p, &st->tok[1], &k);
        xf->v = rast_vec3_make(k, k, k);
    } else {
        s = scene_arg_vec3(p, &st->tok[1], &xf->v);
    }
    if (s != RAST_OK || argc == factors) {
        return s;
    }
    s = scene_expect_word(p, st, 1 + factors, "about", usage);
    return (s != RAST_OK) ? s : scene_arg_vec3(p, &st->tok[2 + factors], &xf->p);
}

static rast_status scene_xf_rotate(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    size_t argc = c->argc;
    const char *usage = c->row->usage;
    rast_xform *xf = c->ctx;
    static const char *const axes[] = {"x", "y", "z", NULL};
    if (argc >= 1 && !scene_tok_numeric(&st->tok[1])) {
        int axis = 0;
        rast_status s = scene_arg_choice(p, &st->tok[1], axes, "the axis of 'rotate'", &axis);
        if (s == RAST_OK) {
            s = scene_arg_count(p, st, argc, 2, 2, usage);
        }
        if (s != RAST_OK) {
            return s;
        }
        xf->kind = (axis == 0)   ? RAST_XF_ROTATE_X
                   : (axis == 1) ? RAST_XF_ROTATE_Y
                                 : RAST_XF_ROTATE_Z;
        return scene_arg_angle(p, &st->tok[2], &xf->angle_deg);
    }
    xf->kind = RAST_XF_ROTATE_AXIS;
    if (argc != 5 && argc != 9) {
        return scene_arg_count(p, st, argc, argc < 5 ? 5 : 0, argc < 9 ? 5 : 9, usage);
    }
    rast_status s = scene_arg_angle(p, &st->tok[1], &xf->angle_deg);
    if (s == RAST_OK) {
        s = scene_expect_word(p, st, 2, "about", usage);
    }
    if (s == RAST_OK) {
        s = scene_direction(p, &st->tok[3], "the rotation axis", &xf->v);
    }
    if (s == RAST_OK && argc == 9) {
        s = scene_expect_word(p, st, 6, "through", usage);
        if (s == RAST_OK) {
            s = scene_arg_vec3(p, &st->tok[7], &xf->p);
        }
    }
    return s;
}

static rast_status scene_xf_reflect(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    size_t argc = c->argc;
    const char *usage = c->row->usage;
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_REFLECT;
    if (argc != 4 && argc != 8) {
        return scene_arg_count(p, st, argc, argc < 4 ? 4 : 0, argc < 8 ? 4 : 8, usage);
    }
    rast_status s = scene_expect_word(p, st, 1, "normal", usage);
    if (s == RAST_OK) {
        s = scene_direction(p, &st->tok[2], "the reflection normal", &xf->v);
    }
    if (s == RAST_OK && argc == 8) {
        s = scene_expect_word(p, st, 5, "through", usage);
        if (s == RAST_OK) {
            s = scene_arg_vec3(p, &st->tok[6], &xf->p);
        }
    }
    return s;
}

static rast_status scene_xf_align(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    const char *usage = c->row->usage;
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_ALIGN;
    rast_status s = scene_direction(p, &st->tok[1], "the direction to align", &xf->v);
    if (s == RAST_OK) {
        s = scene_expect_word(p, st, 4, "to", usage);
    }
    if (s == RAST_OK) {
        s = scene_direction(p, &st->tok[5], "the direction to align to", &xf->u);
    }
    return s;
}

/* quaternion W X Y Z (normalised here) or quaternion DEG about AX AY AZ. */
static rast_status scene_xf_quaternion(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    size_t argc = c->argc;
    const char *usage = c->row->usage;
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_QUATERNION;
    if (argc == 5 && !scene_tok_is(&st->tok[2], "about") && scene_tok_numeric(&st->tok[2])) {
        /* Five numbers: one too many for W X Y Z, not the DEG about form. */
        return scene_fail_tok(p, &st->tok[5], RAST_EPARSE,
                              "'quaternion' takes four numbers W X Y Z, or DEG about AX AY AZ: "
                              "this one has 5 numbers (usage: %s)",
                              usage);
    }
    if (argc == 5) {
        double deg = 0;
        rast_vec3 axis;
        rast_status s = scene_arg_angle(p, &st->tok[1], &deg);
        if (s == RAST_OK) {
            s = scene_expect_word(p, st, 2, "about", usage);
        }
        if (s == RAST_OK) {
            s = scene_direction(p, &st->tok[3], "the rotation axis", &axis);
        }
        if (s == RAST_OK && rast_quat_from_axis_angle(axis, deg, &xf->q) != RAST_OK) {
            s = scene_fail_tok(p, &st->tok[3], RAST_EDEGENERATE,
                               "this axis and angle make no rotation");
        }
        return s;
    }
    rast_status s = scene_arg_count(p, st, argc, 4, 4, usage);
    double w[4] = {0, 0, 0, 0};
    for (size_t i = 0; s == RAST_OK && i < 4; i++) {
        s = scene_arg_number(p, &st->tok[1 + i], &w[i]);
    }
    if (s != RAST_OK) {
        return s;
    }
    double norm = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
    if (!(norm > 0) || !isfinite(norm)) {
        return scene_fail_tok(p, &st->tok[1], RAST_EDEGENERATE, "%s",
                              norm == 0 ? "the zero quaternion is not a rotation"
                                        : "this quaternion is too small or too large to normalise");
    }
    xf->q = rast_quat_make(w[0] / norm, w[1] / norm, w[2] / norm, w[3] / norm);
    return RAST_OK;
}

static rast_status scene_xf_matrix(scene_parser *p, const scene_call *c)
{
    rast_xform *xf = c->ctx;
    xf->kind = RAST_XF_MATRIX;
    rast_status s = RAST_OK;
    double rows[16];
    for (size_t i = 0; s == RAST_OK && i < 16; i++) {
        s = scene_arg_number(p, &c->st->tok[1 + i], &rows[i]);
    }
    if (s == RAST_OK) {
        xf->m = rast_mat4_make(rows);
    }
    return s;
}

static const scene_part scale_parts[] = {{"about", "a point", "PX PY PZ"}, {NULL, NULL, NULL}};
static const scene_part rotate_parts[] = {
    {"about", "an axis", "AX AY AZ"}, {"through", "a point", "PX PY PZ"}, {NULL, NULL, NULL}};
static const scene_part reflect_parts[] = {
    {"normal", "a direction", "NX NY NZ"}, {"through", "a point", "PX PY PZ"}, {NULL, NULL, NULL}};
static const scene_part align_parts[] = {{"to", "a direction", "UX UY UZ"}, {NULL, NULL, NULL}};
static const scene_part quaternion_parts[] = {{"about", "an axis", "AX AY AZ"}, {NULL, NULL, NULL}};

static const scene_statement transform_rows[] = {
    {"translate",
     3,
     3,
     SCENE_LINE,
     "translate X Y Z",
     scene_xf_translate,
     false,
     NULL,
     {RAST_XF_TRANSLATE},
     1,
     NULL},
    {"scale",
     1,
     7,
     SCENE_LINE,
     "scale S | scale SX SY SZ [about PX PY PZ] | scale S about PX PY PZ",
     scene_xf_scale,
     false,
     NULL,
     {RAST_XF_SCALE},
     1,
     scale_parts},
    {"rotate",
     2,
     9,
     SCENE_LINE,
     "rotate x|y|z DEG | rotate DEG about AX AY AZ [through PX PY PZ]",
     scene_xf_rotate,
     false,
     NULL,
     {RAST_XF_ROTATE_X, RAST_XF_ROTATE_Y, RAST_XF_ROTATE_Z, RAST_XF_ROTATE_AXIS},
     4,
     rotate_parts},
    {"reflect",
     4,
     8,
     SCENE_LINE,
     "reflect normal NX NY NZ [through PX PY PZ]",
     scene_xf_reflect,
     false,
     NULL,
     {RAST_XF_REFLECT},
     1,
     reflect_parts},
    {"align",
     7,
     7,
     SCENE_LINE,
     "align VX VY VZ to UX UY UZ",
     scene_xf_align,
     false,
     NULL,
     {RAST_XF_ALIGN},
     1,
     align_parts},
    {"quaternion",
     4,
     5,
     SCENE_LINE,
     "quaternion W X Y Z | quaternion DEG about AX AY AZ",
     scene_xf_quaternion,
     false,
     NULL,
     {RAST_XF_QUATERNION},
     1,
     quaternion_parts},
    {"matrix",
     16,
     16,
     SCENE_LINE,
     "matrix M00 M01 M02 M03 ... M33 (16 numbers, row by row)",
     scene_xf_matrix,
     false,
     NULL,
     {RAST_XF_MATRIX},
     1,
     NULL},
};
const scene_table scene_transform_table =
    SCENE_TABLE("Transforms, in an object, a group, or the camera's view or placement block",
                "in an object, a group, or the camera's view or placement block", transform_rows);

const char *rast_xform_statement(rast_xform_kind kind)
{
    for (size_t i = 0; i < scene_transform_table.count; i++) {
        const scene_statement *row = &scene_transform_table.rows[i];
        for (size_t k = 0; k < row->make_count; k++) {
            if (row->makes[k] == kind) {
                return row->word;
            }
        }
    }
    return NULL;
}

static rast_status scene_not_invertible(scene_parser *p, const scene_token *at, const char *why)
{
    return scene_fail_tok(p, at, RAST_EDEGENERATE,
                          "%s: a camera placement must be undone to give the view, so each of "
                          "its transforms must be invertible",
                          why);
}

rast_status scene_xform_inverse(scene_parser *p, const scene_token *at, const rast_xform *xf,
                                rast_xform *out)
{
    rast_xform inv = *xf;
    switch (xf->kind) {
    case RAST_XF_TRANSLATE:
        inv.v = rast_vec3_neg(xf->v);
        break;
    case RAST_XF_SCALE:
        inv.v = rast_vec3_make(1.0 / xf->v.x, 1.0 / xf->v.y, 1.0 / xf->v.z);
        if (xf->v.x == 0 || xf->v.y == 0 || xf->v.z == 0 || !rast_vec3_is_finite(inv.v)) {
            return scene_not_invertible(p, at, "a scale by 0 cannot be undone");
        }
        break;
    case RAST_XF_ROTATE_X:
    case RAST_XF_ROTATE_Y:
    case RAST_XF_ROTATE_Z:
    case RAST_XF_ROTATE_AXIS:
        inv.angle_deg = -xf->angle_deg;
        break;
    case RAST_XF_REFLECT:
        break; /* a reflection undoes itself */
    case RAST_XF_ALIGN:
        inv.v = xf->u;
        inv.u = xf->v;
        break;
    case RAST_XF_QUATERNION:
        inv.q = rast_quat_make(xf->q.w, -xf->q.x, -xf->q.y, -xf->q.z);
        break;
    case RAST_XF_MATRIX:
        if (rast_mat4_inverse(xf->m, &inv.m) != RAST_OK || !rast_mat4_is_finite(inv.m)) {
            return scene_not_invertible(p, at, "this matrix is singular");
        }
        break;
    }
    *out = inv;
    return RAST_OK;
}

rast_status scene_xform_push(scene_parser *p, const scene_token *at, rast_xform **list,
                             size_t *count, size_t *cap, const rast_xform *xf)
{
    if (p->xforms >= RAST_SCENE_MAX_XFORMS) {
        return scene_fail_tok(p, at, RAST_ELIMIT, "the scene has more than %d transforms",
                              RAST_SCENE_MAX_XFORMS);
    }
    if (!scene_reserve(p->mem, (void **)list, cap, *count + 1, sizeof **list)) {
        return scene_nomem(p, at);
    }
    (*list)[(*count)++] = *xf;
    p->xforms++;
    return RAST_OK;
}
