/*
 * Each scene transform as the notes build it (notation/notation.h): a
 * translation T_v (§2.2); a scaling about a point T_-p . S . T_p (§2.3); the
 * rotations R_x, R_y, R_z (§2.4); a rotation about an axis, R_{theta,v}
 * with its unit axis (alpha, beta, gamma), and through a point
 * T_-p . R_{theta,v} . T_p (§2.6 example (ii)); a reflection in a plane
 * through the origin or T_-p . Ref_n . T_p (§2.7); the alignment of v with
 * u as a rotation about v x u (chapter 2 tutorial 10); a quaternion with
 * its polar form, angle and axis (§6.1). Every matrix comes from the maths
 * library; the statement's own matrix is rast_xform_matrix's, the one the
 * pipeline multiplies.
 */
#include "notation/notation.h"

#include "rast/pipeline.h"
#include "rast/transform.h"

#include <math.h>

typedef struct factor_out {
    FILE *out;
    int digits;
} factor_out;

static void say_vec3(const factor_out *f, const char *before, rast_vec3 v)
{
    const double a[3] = {v.x, v.y, v.z};
    fprintf(f->out, "%s", before);
    notation_tuple(f->out, a, 3, f->digits);
}

static const char *num(const factor_out *f, double v, char *buf, size_t size)
{
    return notation_number(v, f->digits, buf, size);
}

static bool at_origin(rast_vec3 p)
{
    return p.x == 0 && p.y == 0 && p.z == 0;
}

/* The factors T_-p, middle, T_p of a transform placed at the point p;
 * only `middle` when p is the origin. */
static void placed(const factor_out *f, const char *middle_name, const rast_mat4 *middle,
                   rast_vec3 p)
{
    if (at_origin(p)) {
        notation_matrix4(f->out, middle_name, middle, f->digits);
        return;
    }
    rast_mat4 to = rast_mat4_translate(rast_vec3_neg(p)), back = rast_mat4_translate(p);
    notation_matrix4(f->out, "T_-p", &to, f->digits);
    notation_matrix4(f->out, middle_name, middle, f->digits);
    notation_matrix4(f->out, "T_p", &back, f->digits);
}

static void form_placed(const factor_out *f, const char *middle, rast_vec3 p)
{
    if (at_origin(p)) {
        fprintf(f->out, "  = %s\n", middle);
    } else {
        fprintf(f->out, "  = T_-p . %s . T_p", middle);
        say_vec3(f, " with p = ", p);
        fprintf(f->out, "\n");
    }
}

static void factors_scale(const factor_out *f, const rast_xform *xf)
{
    rast_mat4 s = rast_mat4_scale(xf->v);
    form_placed(f, "S", xf->p);
    placed(f, "S", &s, xf->p);
}

static void factors_rotate_axis(const factor_out *f, const rast_xform *xf)
{
    char b[64];
    rast_vec3 unit = xf->v;
    rast_mat4 r = rast_mat4_identity();
    if (rast_vec3_normalize(xf->v, &unit) != RAST_OK ||
        rast_mat4_rotate_axis(xf->v, xf->angle_deg, &r) != RAST_OK) {
        return; /* refused by rast_xform_matrix before this is reached */
    }
    form_placed(f, "R_{theta,v}", xf->p);
    fprintf(f->out, "  theta = %s,", num(f, xf->angle_deg, b, sizeof b));
    say_vec3(f, " v = ", xf->v);
    say_vec3(f, ", unit (alpha, beta, gamma) = ", unit);
    fprintf(f->out, "\n");
    placed(f, "R_{theta,v}", &r, xf->p);
}

static void factors_reflect(const factor_out *f, const rast_xform *xf)
{
    rast_mat4 r = rast_mat4_identity();
    if (rast_mat4_reflect_origin(xf->v, &r) != RAST_OK) {
        return;
    }
    char b[64];
    form_placed(f, "Ref_n", xf->p);
    say_vec3(f, "  n = ", xf->v);
    fprintf(f->out, ", unnormalised: every entry carries a^2 + b^2 + c^2 = %s, w' too\n",
            num(f, rast_vec3_dot(xf->v, xf->v), b, sizeof b));
    placed(f, "Ref_n", &r, xf->p);
}

static void factors_align(const factor_out *f, const rast_xform *xf)
{
    char b[64];
    double angle = 0;
    if (rast_vec3_angle(xf->v, xf->u, &angle) != RAST_OK) {
        return;
    }
    say_vec3(f, "  = R_{theta,w}: the turn about w = v x u = ", rast_vec3_cross(xf->v, xf->u));
    fprintf(f->out, " by theta = %s, the angle between v and u\n", num(f, angle, b, sizeof b));
}

static void factors_quaternion(const factor_out *f, const rast_xform *xf)
{
    char b[3][64];
    rast_quat_polar polar;
    fprintf(f->out, "  = p -> q p q^-1 with q = ");
    notation_quat(f->out, xf->q, f->digits);
    fprintf(f->out, ", |q| = %s\n", num(f, rast_quat_norm(xf->q), b[0], sizeof b[0]));
    if (rast_quat_to_polar(xf->q, &polar) == RAST_OK) {
        fprintf(f->out, "  q = %s(cos %s + I sin %s)", num(f, polar.r, b[0], sizeof b[0]),
                num(f, polar.half_angle_deg, b[1], sizeof b[1]),
                num(f, polar.half_angle_deg, b[2], sizeof b[2]));
        say_vec3(f, " with I = ", polar.axis);
        fprintf(f->out, ": a turn by 2 theta = %s about I\n",
                num(f, 2 * polar.half_angle_deg, b[0], sizeof b[0]));
    }
}

/* A reflection's matrix divided by its corner a^2 + b^2 + c^2, so that
 * w' = 1 (the second form of chapter 2 tutorials 6 and 7). */
static void reflect_unit(const factor_out *f, const rast_xform *xf, const char *name)
{
    rast_mat4 unit;
    if (xf->kind != RAST_XF_REFLECT ||
        rast_mat4_reflect_plane_unit(xf->v, xf->p, &unit) != RAST_OK) {
        return;
    }
    char label[64];
    snprintf(label, sizeof label, "%s / (a^2 + b^2 + c^2)", name);
    notation_matrix4(f->out, label, &unit, f->digits);
}

/* The statement's form and factors, before its own matrix. */
static void factors(const factor_out *f, const rast_xform *xf)
{
    char b[64];
    switch (xf->kind) {
    case RAST_XF_TRANSLATE:
        say_vec3(f, "  = T_v with v = ", xf->v);
        fprintf(f->out, "\n");
        break;
    case RAST_XF_SCALE:
        factors_scale(f, xf);
        break;
    case RAST_XF_ROTATE_X:
    case RAST_XF_ROTATE_Y:
    case RAST_XF_ROTATE_Z:
        fprintf(f->out, "  = R_%c(%s)\n", "xyz"[xf->kind - RAST_XF_ROTATE_X],
                num(f, xf->angle_deg, b, sizeof b));
        break;
    case RAST_XF_ROTATE_AXIS:
        factors_rotate_axis(f, xf);
        break;
    case RAST_XF_REFLECT:
        factors_reflect(f, xf);
        break;
    case RAST_XF_ALIGN:
        factors_align(f, xf);
        break;
    case RAST_XF_QUATERNION:
        factors_quaternion(f, xf);
        break;
    case RAST_XF_MATRIX:
        fprintf(f->out, "  = the matrix as written, row by row\n");
        break;
    }
}

rast_status notation_xform(FILE *out, const rast_xform *xf, const char *name, int digits,
                           rast_mat4 *m, rast_error *err)
{
    rast_mat4 own;
    rast_status st = rast_xform_matrix(xf, &own, err);
    if (st != RAST_OK) {
        return st;
    }
    char text[512];
    notation_statement(xf, digits, text, sizeof text);
    fprintf(out, "%s: %s", name, text);
    if (xf->loc.file != NULL && xf->loc.line > 0) {
        fprintf(out, " (%s:%d:%d)", xf->loc.file, xf->loc.line, xf->loc.col);
    }
    fprintf(out, "\n");
    const factor_out f = {out, digits};
    factors(&f, xf);
    notation_matrix4(out, name, &own, digits);
    reflect_unit(&f, xf, name);
    if (m != NULL) {
        *m = own;
    }
    return RAST_OK;
}
