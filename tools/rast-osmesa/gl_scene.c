/*
 * gl_scene.c - a rast scene as OpenGL 1.x calls (gl_scene.h).
 *
 * How each piece of the notes' pipeline maps to GL is written out in
 * docs/validation.md; the comments here say why each call sits where it does.
 *
 * The order of the calls, once and for all. GL keeps a current matrix C and
 * each call multiplies it on the right: glFoo(...) makes C = C . Foo. A vertex
 * v (a column) is drawn at C v = (... (Foo_1 (Foo_2 (... Foo_n v)))): the
 * call issued last acts first. The notes write P' = P . M1 . M2 ... Mk with P
 * a row, applying M1 first, and GL's matrix for the notes' M is its
 * transpose, so (P . M1 ... Mk)^T = Mk^T ... M1^T P^T: the calls for
 * M1 ... Mk are issued Mk first, M1 last. The whole chain of one object,
 *     P . M1 ... Mk . L . V1 ... Vm . S_fov . N . T
 * (model, look-at, view transforms, field of view, the notes' N, viewport),
 * becomes: T as glViewport/glDepthRange; S_fov . N as the projection matrix;
 * and the modelview matrix issued as Vm ... V1, L, Mk ... M1.
 */
#include "gl_scene.h"

#include "math/transform_internal.h"

/* glGenBuffers and friends (GL 1.5) for gl_scene_upload: libOSMesa exports
 * them, <GL/glext.h> declares them only when asked. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Buffer objects per object: positions, colours, indices, normals. */
#define GL_SCENE_BUFFERS 4

/* The largest value of a 24-bit depth buffer: the notes' ZR that fills it. */
#define GL_SCENE_DEPTH_MAX 16777215.0

/* GL_ARB_viewport_array (core in GL 4.1), for a viewport with fractional
 * corners; <GL/gl.h> alone does not name it. */
#ifndef GL_VIEWPORT_BOUNDS_RANGE
#define GL_VIEWPORT_BOUNDS_RANGE 0x825D
#endif

/* Two directions count as parallel below this |v x u| of unit vectors: the
 * scene format's rule for `align` (the same threshold rast uses). */
#define GL_SCENE_PARALLEL_SIN 1e-12

/* glVertexPointer and glColorPointer read the model's arrays directly. */
_Static_assert(sizeof(rast_vec3) == 3 * sizeof(double), "rast_vec3 is three packed doubles");
_Static_assert(sizeof(rast_color) == 4 * sizeof(double), "rast_color is four packed doubles");

static const double rad_to_deg = 180.0 / 3.14159265358979323846;

/* ---- small vector helpers, kept local so that nothing here leans on
 * rast's own mathematics ---- */

static rast_vec3 v3(double x, double y, double z)
{
    return (rast_vec3){x, y, z};
}

static double v3_dot(rast_vec3 a, rast_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static rast_vec3 v3_cross(rast_vec3 a, rast_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static double v3_len(rast_vec3 a)
{
    return sqrt(v3_dot(a, a));
}

static rast_vec3 v3_scale(rast_vec3 a, double s)
{
    return v3(a.x * s, a.y * s, a.z * s);
}

static rast_vec3 v3_neg(rast_vec3 a)
{
    return v3(-a.x, -a.y, -a.z);
}

/* a / |a|; false when a is zero or not finite. */
static bool v3_unit(rast_vec3 a, rast_vec3 *out)
{
    double n = v3_len(a);
    if (!(n > 0.0) || !isfinite(n)) {
        return false;
    }
    *out = v3_scale(a, 1.0 / n);
    return true;
}

/* ---- errors (located at the statement by rast_error_at_loc) ---- */

/* A pending GL error, reported at loc when there is one. */
static rast_status check_gl(const char *what, const rast_source_loc *loc, rast_error *err)
{
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) {
        return RAST_OK;
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    if (loc != NULL) {
        return rast_error_at_loc(err, RAST_EINVAL, *loc, "OpenGL error 0x%04x while %s",
                                 (unsigned)e, what);
    }
    return rast_error_set(err, RAST_EINVAL, "OpenGL error 0x%04x while %s", (unsigned)e, what);
}

/* ---- logged GL calls ---- */

static void say(FILE *log, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void say(FILE *log, const char *fmt, ...)
{
    if (log == NULL) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    vfprintf(log, fmt, ap);
    va_end(ap);
}

static void gl_translate(FILE *log, rast_vec3 t)
{
    say(log, "    glTranslated(%.9g, %.9g, %.9g)\n", t.x, t.y, t.z);
    glTranslated(t.x, t.y, t.z);
}

static void gl_scale(FILE *log, rast_vec3 s)
{
    say(log, "    glScaled(%.9g, %.9g, %.9g)\n", s.x, s.y, s.z);
    glScaled(s.x, s.y, s.z);
}

/* glRotated turns by the right-hand rule about the axis (which it
 * normalises), exactly the sense of the notes' positive angles (§2.4, §2.6):
 * GL's matrix is the transpose of the notes' R, as it is for every matrix. */
static void gl_rotate(FILE *log, double deg, rast_vec3 axis)
{
    say(log, "    glRotated(%.9g, %.9g, %.9g, %.9g)\n", deg, axis.x, axis.y, axis.z);
    glRotated(deg, axis.x, axis.y, axis.z);
}

static void gl_mult(FILE *log, const double m[16], const char *what)
{
    say(log,
        "    glMultMatrixd(%s: %.9g %.9g %.9g %.9g | %.9g %.9g %.9g %.9g | %.9g %.9g %.9g %.9g "
        "| %.9g %.9g %.9g %.9g)\n",
        what, m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], m[12],
        m[13], m[14], m[15]);
    glMultMatrixd(m);
}

/* ---- one scene transform ---- */

/* A transform about a point: move the point to the origin, apply, move it
 * back. The notes' row form is T_-p . X . T_p (T_-p first); in GL's order that
 * is glTranslated(p), X, glTranslated(-p), the last call acting first. */
static bool is_origin(rast_vec3 p)
{
    return p.x == 0.0 && p.y == 0.0 && p.z == 0.0;
}

/* Reflection in the plane through the origin with unit normal n: the
 * Householder matrix I - 2 n n^T (a point loses twice its component along n).
 * It is symmetric, so GL's column-major reading of the array does not
 * matter. GL has no reflection call. */
static void gl_reflect(FILE *log, rast_vec3 n)
{
    const double k[3] = {n.x, n.y, n.z};
    double m[16] = {0};
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            m[c * 4 + r] = (r == c ? 1.0 : 0.0) - 2.0 * k[r] * k[c];
        }
    }
    m[15] = 1.0;
    gl_mult(log, m, "reflection I - 2nn^T");
}

/* Chapter 2 tutorial 10: turn the direction v onto u, a rotation about
 * v x u by the angle between them, done with glRotated. */
static rast_status gl_align(FILE *log, const rast_xform *xf, rast_error *err)
{
    rast_vec3 v, u;
    if (!v3_unit(xf->v, &v) || !v3_unit(xf->u, &u)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, xf->loc,
                                 "%s: a zero or non-finite direction",
                                 rast_xform_statement(xf->kind));
    }
    rast_vec3 axis = v3_cross(v, u);
    double s = v3_len(axis), c = v3_dot(v, u);
    if (s < GL_SCENE_PARALLEL_SIN) {
        if (c > 0.0) {
            say(log, "    (align: the directions are parallel, no call)\n");
            return RAST_OK;
        }
        gl_rotate(log, 180.0, rast_unit_perpendicular_(v));
        return RAST_OK;
    }
    gl_rotate(log, atan2(s, c) * rad_to_deg, axis);
    return RAST_OK;
}

/* Notes §6.1: p -> q p q^-1 with q = cos θ + I sin θ turns by 2θ about I.
 * GL needs only the angle and the axis: 2 atan2(|(x, y, z)|, w), (x, y, z). */
static rast_status gl_quaternion(FILE *log, const rast_xform *xf, rast_error *err)
{
    rast_quat q = xf->q;
    double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 0.0) || !isfinite(n)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, xf->loc, "%s: zero or not finite",
                                 rast_xform_statement(xf->kind));
    }
    rast_vec3 axis = v3(q.x, q.y, q.z);
    double s = v3_len(axis);
    if (s == 0.0) {
        say(log, "    (quaternion: a real quaternion, the identity, no call)\n");
        return RAST_OK;
    }
    gl_rotate(log, 2.0 * atan2(s, q.w) * rad_to_deg, axis);
    return RAST_OK;
}

/* The notes' row-vector matrix M, rows as written, is the transpose of the
 * column-vector matrix GL wants, and glMultMatrixd reads its 16 numbers
 * column by column. Reading the rows of M as columns IS the transpose, so
 * M's entries go in row by row, a[4r + c] = M[r][c], exactly as written. */
static rast_status gl_matrix(FILE *log, const rast_mat4 *m)
{
    double a[16];
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            a[4 * r + c] = m->m[r][c];
        }
    }
    gl_mult(log, a, "the scene's matrix, its rows as GL's columns");
    return RAST_OK;
}

/* The about-point sandwich T_-p . X . T_p (see is_origin): the call
 * before X and the call after it, none for the origin. */
static void gl_about_begin(FILE *log, rast_vec3 p)
{
    if (!is_origin(p)) {
        gl_translate(log, p);
    }
}

static void gl_about_end(FILE *log, rast_vec3 p)
{
    if (!is_origin(p)) {
        gl_translate(log, v3_neg(p));
    }
}

static rast_status gl_xf_translate(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    gl_translate(log, xf->v);
    return RAST_OK;
}

static rast_status gl_xf_scale(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    gl_about_begin(log, xf->p);
    gl_scale(log, xf->v);
    gl_about_end(log, xf->p);
    return RAST_OK;
}

static rast_status gl_xf_rotate_x(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    gl_rotate(log, xf->angle_deg, v3(1, 0, 0));
    return RAST_OK;
}

static rast_status gl_xf_rotate_y(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    gl_rotate(log, xf->angle_deg, v3(0, 1, 0));
    return RAST_OK;
}

static rast_status gl_xf_rotate_z(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    gl_rotate(log, xf->angle_deg, v3(0, 0, 1));
    return RAST_OK;
}

/* glRotate's axis runs through the origin: an axis through p is
 * glTranslated(p) glRotated glTranslated(-p) (notes §2.6 (ii)). */
static rast_status gl_xf_rotate_axis(FILE *log, const rast_xform *xf, rast_error *err)
{
    rast_vec3 unit;
    if (!v3_unit(xf->v, &unit)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, xf->loc, "%s: the axis is the zero vector",
                                 rast_xform_statement(xf->kind));
    }
    gl_about_begin(log, xf->p);
    gl_rotate(log, xf->angle_deg, xf->v);
    gl_about_end(log, xf->p);
    return RAST_OK;
}

static rast_status gl_xf_reflect(FILE *log, const rast_xform *xf, rast_error *err)
{
    rast_vec3 unit;
    if (!v3_unit(xf->v, &unit)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, xf->loc,
                                 "%s: the normal is the zero vector",
                                 rast_xform_statement(xf->kind));
    }
    gl_about_begin(log, xf->p);
    gl_reflect(log, unit);
    gl_about_end(log, xf->p);
    return RAST_OK;
}

static rast_status gl_xf_matrix(FILE *log, const rast_xform *xf, rast_error *err)
{
    (void)err;
    return gl_matrix(log, &xf->m);
}

/* The GL calls for each kind of transform the scene model holds, indexed
 * by kind. The scene's transform table (src/scene/statements.h) names the
 * kinds each statement writes; a test checks that every one of them is
 * here, so a new transform statement cannot be left out of the reference. */
typedef rast_status (*gl_xform_fn)(FILE *log, const rast_xform *xf, rast_error *err);
static const gl_xform_fn gl_xforms[] = {
    [RAST_XF_TRANSLATE] = gl_xf_translate, [RAST_XF_SCALE] = gl_xf_scale,
    [RAST_XF_ROTATE_X] = gl_xf_rotate_x,   [RAST_XF_ROTATE_Y] = gl_xf_rotate_y,
    [RAST_XF_ROTATE_Z] = gl_xf_rotate_z,   [RAST_XF_ROTATE_AXIS] = gl_xf_rotate_axis,
    [RAST_XF_REFLECT] = gl_xf_reflect,     [RAST_XF_ALIGN] = gl_align,
    [RAST_XF_QUATERNION] = gl_quaternion,  [RAST_XF_MATRIX] = gl_xf_matrix,
};

bool gl_scene_maps_xform(rast_xform_kind kind)
{
    return (size_t)kind < sizeof gl_xforms / sizeof gl_xforms[0] && gl_xforms[kind] != NULL;
}

static rast_status gl_xform(FILE *log, const rast_xform *xf, rast_error *err)
{
    if (!gl_scene_maps_xform(xf->kind)) {
        return rast_error_at_loc(err, RAST_EINVAL, xf->loc, "unknown transform kind %d",
                                 (int)xf->kind);
    }
    return gl_xforms[xf->kind](log, xf, err);
}

/* ---- the camera ---- */

/*
 * World -> a frame with the axes r, up' = b x r and b (unit, right-handed)
 * about `origin`, from GL calls: its rotation C (columns r, up', b)
 * factors as C = Ry(α) Rx(β) Rz(γ):
 *   C e_z = b  gives  α = atan2(b.x, b.z), β = atan2(-b.y, hypot(b.x, b.z));
 *   C e_x = r = cos γ Ry(α) e_x + sin γ Ry(α) Rx(β) e_y  gives γ.
 * World -> frame is C^-1 . (translate by -origin) = Rz(-γ) Rx(-β) Ry(-α)
 * T(-origin), issued in that order (the translation, issued last, acts
 * first). Looking straight up or down (b.x = b.z = 0) leaves α = 0 and γ
 * takes the whole turn about the view axis, so no direction is special.
 */
static void gl_frame(FILE *log, rast_vec3 origin, rast_vec3 b, rast_vec3 r)
{
    double alpha = atan2(b.x, b.z);
    double beta = atan2(-b.y, hypot(b.x, b.z));
    rast_vec3 ex = v3(cos(alpha), 0.0, -sin(alpha));
    rast_vec3 ey = v3(sin(beta) * sin(alpha), cos(beta), sin(beta) * cos(alpha));
    double gamma = atan2(v3_dot(r, ey), v3_dot(r, ex));
    gl_rotate(log, -gamma * rad_to_deg, v3(0, 0, 1));
    gl_rotate(log, -beta * rad_to_deg, v3(1, 0, 0));
    gl_rotate(log, -alpha * rad_to_deg, v3(0, 1, 0));
    gl_translate(log, v3_neg(origin));
}

/* World -> eye for an eye at `eye` looking at `at`: the frame about the eye
 * with backward b = (eye - at)/|...| and right r = up x b normalised; the
 * eye looks down its -z axis. */
static rast_status gl_look_at(FILE *log, const rast_camera *cam, rast_error *err)
{
    rast_vec3 b, r;
    if (!v3_unit(v3(cam->eye.x - cam->at.x, cam->eye.y - cam->at.y, cam->eye.z - cam->at.z), &b)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, cam->loc,
                                 "camera: the eye is at the target");
    }
    rast_vec3 side = v3_cross(cam->up, b);
    double up_len = v3_len(cam->up);
    if (!(up_len > 0.0) || v3_len(side) < 1e-9 * up_len || !v3_unit(side, &r)) {
        return rast_error_at_loc(err, RAST_EDEGENERATE, cam->loc,
                                 "camera: 'up' is zero or along the view direction");
    }
    say(log, "    (look-at eye (%.9g, %.9g, %.9g) at (%.9g, %.9g, %.9g) up (%.9g, %.9g, %.9g))\n",
        cam->eye.x, cam->eye.y, cam->eye.z, cam->at.x, cam->at.y, cam->at.z, cam->up.x, cam->up.y,
        cam->up.z);
    gl_frame(log, cam->eye, b, r);
    return RAST_OK;
}

/* The modelview matrix of one object: Vm ... V1, L, Mk ... M1 (see the top). */
static rast_status gl_modelview(FILE *log, const rast_scene *sc, const rast_object *obj,
                                rast_error *err)
{
    const rast_camera *cam = &sc->camera;
    say(log, "  glMatrixMode(GL_MODELVIEW)\n    glLoadIdentity()\n");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    rast_status st = RAST_OK;
    for (size_t i = cam->view_count; i-- > 0 && st == RAST_OK;) {
        st = gl_xform(log, &cam->view[i], err);
    }
    if (st == RAST_OK && cam->has_look_at) {
        st = gl_look_at(log, cam, err);
    }
    for (size_t i = obj->xform_count; i-- > 0 && st == RAST_OK;) {
        st = gl_xform(log, &obj->xforms[i], err);
    }
    return st;
}

/*
 * The projection: the notes' S_fov . N (§3.2.4) with glFrustum and one flip.
 *
 * glFrustum(l, r, b, t, n, f) gives x_c = 2n/(r-l) x, y_c = 2n/(t-b) y,
 * w_c = -z, like the notes' N after S_fov when l = -r = -n a tan(fov/2) and
 * b = -t = -n tan(fov/2) (just -n and n for the standard frustum x = ±z,
 * y = ±z). But GL's z_c is -((f+n)/(f-n) z + 2fn/(f-n)), the negative of the
 * notes' N: GL sends the near plane to z_ndc = -1, the notes to +1.
 * glScaled(1, 1, -1) turns GL's z_c into the notes'. It must act AFTER the
 * frustum, on clip coordinates, so it is issued BEFORE glFrustum; issued
 * after, it would mirror the eye's z instead and show what is behind the
 * camera. The clip test -w <= z_c <= w is symmetric, so the flip clips the
 * same volume. With the notes' z, a larger depth is nearer: the depth test is
 * GL_GREATER, the buffer is cleared to 0 (the far limit), exactly rast's
 * z-buffer (rast/image.h).
 */
static void gl_notes_projection(FILE *log, const rast_camera *cam);
static void gl_window2d_projection(FILE *log, const rast_camera *cam);

static void gl_projection(FILE *log, const rast_scene *sc)
{
    const rast_camera *cam = &sc->camera;
    if (cam->projection == RAST_PROJECT_WINDOW2D) {
        gl_window2d_projection(log, cam);
        return;
    }
    if (cam->projection != RAST_PROJECT_FRUSTUM) {
        gl_notes_projection(log, cam);
        return;
    }
    double n = cam->near_plane, f = cam->far_plane;
    double sx = n, sy = n; /* the frustum's half-extents on the near plane */
    if (cam->fov_deg > 0.0) {
        double t = tan(cam->fov_deg / rad_to_deg / 2.0);
        double aspect = cam->aspect > 0.0 ? cam->aspect : sc->viewport.w / sc->viewport.h;
        sx = n * aspect * t;
        sy = n * t;
    }
    say(log, "  glMatrixMode(GL_PROJECTION)\n    glLoadIdentity()\n");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gl_scale(log, v3(1.0, 1.0, -1.0));
    say(log, "    glFrustum(%.9g, %.9g, %.9g, %.9g, %.9g, %.9g)\n", -sx, sx, -sy, sy, n, f);
    glFrustum(-sx, sx, -sy, sy, n, f);
}

/*
 * A camera of chapter 3 (docs/validation.md, the camera rows), with GL's calls.
 * Its view plane a x + b y + c z = d has the axes right, up (rast draws the
 * image in these) and the unit normal n; the frame (right, up, n) about a
 * point is gl_frame's. In that frame:
 *   - orthographic, T_orth: the frame about the plane's point (d/|N|) n
 *     puts the plane at z = 0 facing +z, and glOrtho(window, near, far)
 *     projects along -z with near and far as distances along -n;
 *   - parallel, T_par along v: the same, with the shear that moves each
 *     point along v onto z = 0, x += kx z, y += ky z with
 *     kx = -(right . v)/(n . v), ky = -(up . v)/(n . v): GL has no shear,
 *     so it is glMultMatrixd;
 *   - a centre C: the frame about C, mirrored in z when the plane lies on
 *     the +n side (GL looks down -z); the plane is then at distance
 *     D0 = |d - N . C|/|N| ahead, so the window seen on it is the frustum
 *     glFrustum(near (xmin - right . C)/D0, ...) on the near plane.
 * glScaled(1, 1, -1) first, as for the standard frustum: near at +1.
 */
static void gl_plane_axes(const rast_camera *cam, rast_vec3 *right, rast_vec3 *up, rast_vec3 *n,
                          double *len)
{
    rast_vec3 normal = v3(cam->plane.a, cam->plane.b, cam->plane.c);
    *len = v3_len(normal);
    *n = v3_scale(normal, 1.0 / *len);
    rast_vec3 ref = v3(0.0, 1.0, 0.0);
    if (v3_len(v3_cross(ref, *n)) < 1e-9) {
        ref = v3(0.0, 0.0, -1.0);
    }
    rast_vec3 side = v3_cross(ref, *n);
    *right = v3_scale(side, 1.0 / v3_len(side));
    *up = v3_cross(*n, *right);
}

static void gl_shear(FILE *log, double kx, double ky)
{
    /* Column-major: x_e' = x_e + kx z_e, y_e' = y_e + ky z_e. */
    double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, kx, ky, 1, 0, 0, 0, 0, 1};
    gl_mult(log, m, "the oblique shear along the direction of projection");
}

static void gl_notes_projection(FILE *log, const rast_camera *cam)
{
    rast_vec3 right, up, n;
    double len;
    gl_plane_axes(cam, &right, &up, &n, &len);
    const double *w = cam->window;
    double near = cam->near_plane, far = cam->far_plane;
    say(log, "  glMatrixMode(GL_PROJECTION)\n    glLoadIdentity()\n");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gl_scale(log, v3(1.0, 1.0, -1.0));
    if (cam->projection != RAST_PROJECT_PERSPECTIVE) {
        say(log, "    glOrtho(%.9g, %.9g, %.9g, %.9g, %.9g, %.9g)\n", w[0], w[2], w[1], w[3], near,
            far);
        glOrtho(w[0], w[2], w[1], w[3], near, far);
        if (cam->projection == RAST_PROJECT_PARALLEL) {
            double nv = v3_dot(n, cam->direction);
            gl_shear(log, -v3_dot(right, cam->direction) / nv, -v3_dot(up, cam->direction) / nv);
        }
        gl_frame(log, v3_scale(n, cam->plane.d / len), n, right);
        return;
    }
    rast_vec3 c = cam->centre;
    double d0 = cam->plane.d - (cam->plane.a * c.x + cam->plane.b * c.y + cam->plane.c * c.z);
    double dist = fabs(d0) / len, k = near / dist;
    double rc = v3_dot(right, c), uc = v3_dot(up, c);
    say(log, "    glFrustum(%.9g, %.9g, %.9g, %.9g, %.9g, %.9g)\n", k * (w[0] - rc),
        k * (w[2] - rc), k * (w[1] - uc), k * (w[3] - uc), near, far);
    glFrustum(k * (w[0] - rc), k * (w[2] - rc), k * (w[1] - uc), k * (w[3] - uc), near, far);
    if (d0 > 0.0) {
        gl_scale(log, v3(1.0, 1.0, -1.0));
    }
    gl_frame(log, c, n, right);
}

/*
 * Chapter 1's 2D camera. The window becomes glOrtho's left, right, bottom
 * and top, so GL's own clipping is the clipping against the window; near
 * -1 and far 1 keep the plane z = 0 (at z_ndc = 0, as in rast). A turned
 * window is first brought to the axes: glTranslated(-A), then glRotated by
 * minus the angle of AB, issued in the reverse order (the last call acts
 * first); the window is then [0, |AB|] x [0, |AD|], or [0, |AB|] x
 * [-|AD|, 0] when D lands below AB, which glOrtho(0, |AB|, 0, -|AD|)
 * mirrors as the notes' S does. The viewport is glViewport's (below). A
 * circular window (tutorial 6) is its bounding square here, as the loader
 * gives it: GL cannot clip to a circle, so the comparison masks the pixels
 * outside the viewport circle instead (tests/compare/compare_scene.sh).
 */
static void gl_window2d_projection(FILE *log, const rast_camera *cam)
{
    const rast_window2d *w = &cam->view2d;
    say(log, "  glMatrixMode(GL_PROJECTION)\n    glLoadIdentity()\n");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w->circular) {
        say(log, "    (a circular window: GL has no circular clip, so this is the glOrtho of its "
                 "bounding square and the picture is left unmasked)\n");
    }
    if (!w->rotated) {
        say(log, "    glOrtho(%.17g, %.17g, %.17g, %.17g, -1, 1)\n", w->window.xmin, w->window.xmax,
            w->window.ymin, w->window.ymax);
        glOrtho(w->window.xmin, w->window.xmax, w->window.ymin, w->window.ymax, -1.0, 1.0);
        return;
    }
    rast_vec2 a = w->corner[0], b = w->corner[1], d = w->corner[3];
    double abx = b.x - a.x, aby = b.y - a.y, adx = d.x - a.x, ady = d.y - a.y;
    double ab = hypot(abx, aby), ad = hypot(adx, ady);
    double top = (abx * ady - aby * adx) > 0.0 ? ad : -ad;
    say(log, "    glOrtho(0, %.17g, 0, %.17g, -1, 1)\n", ab, top);
    glOrtho(0.0, ab, 0.0, top, -1.0, 1.0);
    gl_rotate(log, -atan2(aby, abx) * rad_to_deg, v3(0.0, 0.0, 1.0));
    gl_translate(log, v3(-a.x, -a.y, 0.0));
}

/* The 2D camera's viewport in pixels: its NDC rectangle (or the
 * subviewport with the window's aspect, §1.3) inside the scene's viewport. */
static rast_viewport window2d_viewport(const rast_scene *sc)
{
    const rast_window2d *w = &sc->camera.view2d;
    rast_rect2 v = w->viewport;
    if (w->subviewport) {
        double aw = (w->window.xmax - w->window.xmin) / (w->window.ymax - w->window.ymin);
        if (w->rotated) {
            rast_vec2 a = w->corner[0], b = w->corner[1], d = w->corner[3];
            aw = hypot(b.x - a.x, b.y - a.y) / hypot(d.x - a.x, d.y - a.y);
        }
        double vw = v.xmax - v.xmin, vh = v.ymax - v.ymin;
        double sw = vw < vh * aw ? vw : vh * aw, sh = vw < vh * aw ? vw / aw : vh;
        double x = v.xmin + w->align_x * (vw - sw), y = v.ymin + w->align_y * (vh - sh);
        v = rast_rect2_make(x, y, x + sw, y + sh);
    }
    const rast_viewport *vp = &sc->viewport;
    double left = vp->x0 - vp->w / 2.0, bottom = vp->y0 - vp->h / 2.0;
    double pw = vp->w * (v.xmax - v.xmin), ph = vp->h * (v.ymax - v.ymin);
    rast_viewport out = {left + vp->w * v.xmin + pw / 2.0, bottom + vp->h * v.ymin + ph / 2.0, pw,
                         ph, vp->zr};
    return out;
}

/* ---- the viewport (the notes' T) ---- */

typedef void (*viewport_indexed_fn)(GLuint, GLfloat, GLfloat, GLfloat, GLfloat);

static bool is_integer(double v)
{
    return v == floor(v) && fabs(v) < 1e9;
}

/*
 * T(w, h, ZR, X0, Y0) scales by (w/2, h/2, ZR/2) and moves by
 * (X0, Y0, ZR/2). GL's viewport maps x_ndc to x + (x_ndc + 1) w/2, so its
 * corner is (X0 - w/2, Y0 - h/2). glViewport takes integers: when the corner
 * and the size are whole numbers it is used as it is; otherwise the float
 * viewport of GL_ARB_viewport_array (glViewportIndexedf), which llvmpipe
 * honours to the subpixel (docs/llvmpipe-facts.md §7). Those floats are
 * exact for values with at most 24 significant bits.
 *
 * Depth: the window z is near + (z_ndc + 1)/2 (far - near) for
 * glDepthRange(near, far), stored times 2^24 - 1. glDepthRange(0,
 * ZR/(2^24 - 1)) therefore stores T's z' = (z_ndc + 1) ZR/2. A ZR above
 * 2^24 - 1 does not fit: the range is then the whole buffer, the order of
 * depths (all that the test sees) stays the same, but the stored values
 * are scaled by (2^24 - 1)/ZR.
 */
static rast_status gl_viewport(FILE *log, const rast_scene *sc, rast_error *err)
{
    rast_viewport v2 =
        sc->camera.projection == RAST_PROJECT_WINDOW2D ? window2d_viewport(sc) : sc->viewport;
    const rast_viewport *vp = &v2;
    double x = vp->x0 - vp->w / 2.0, y = vp->y0 - vp->h / 2.0;
    GLint dims[2] = {0, 0};
    GLfloat bounds[2] = {0.0f, 0.0f};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    glGetFloatv(GL_VIEWPORT_BOUNDS_RANGE, bounds);
    if (!(vp->w > 0.0) || !(vp->h > 0.0) || vp->w > dims[0] || vp->h > dims[1]) {
        return rast_error_set(err, RAST_ELIMIT,
                              "the viewport's size %gx%g is outside what OpenGL takes (1..%d)",
                              vp->w, vp->h, dims[0]);
    }
    if (bounds[1] > bounds[0] &&
        (x < bounds[0] || y < bounds[0] || x > bounds[1] || y > bounds[1])) {
        return rast_error_set(err, RAST_ELIMIT,
                              "the viewport's corner (%g, %g) is outside what OpenGL takes "
                              "(%g..%g)",
                              x, y, (double)bounds[0], (double)bounds[1]);
    }
    if (is_integer(x) && is_integer(y) && is_integer(vp->w) && is_integer(vp->h)) {
        say(log, "  glViewport(%d, %d, %d, %d)\n", (int)x, (int)y, (int)vp->w, (int)vp->h);
        glViewport((GLint)x, (GLint)y, (GLsizei)vp->w, (GLsizei)vp->h);
    } else {
        OSMESAproc proc = OSMesaGetProcAddress("glViewportIndexedf");
        if (proc == NULL) {
            return rast_error_set(err, RAST_EINVAL,
                                  "the viewport (%g, %g, %g, %g) is not in whole pixels and this "
                                  "OpenGL has no glViewportIndexedf",
                                  x, y, vp->w, vp->h);
        }
        viewport_indexed_fn viewport_indexed;
        memcpy(&viewport_indexed, &proc, sizeof viewport_indexed);
        say(log, "  glViewportIndexedf(0, %.9g, %.9g, %.9g, %.9g)\n", x, y, vp->w, vp->h);
        viewport_indexed(0, (GLfloat)x, (GLfloat)y, (GLfloat)vp->w, (GLfloat)vp->h);
    }
    double far_range = vp->zr <= GL_SCENE_DEPTH_MAX ? vp->zr / GL_SCENE_DEPTH_MAX : 1.0;
    say(log, "  glDepthRange(0, %.17g)%s\n", far_range,
        vp->zr <= GL_SCENE_DEPTH_MAX ? "" : "   (ZR is above 2^24 - 1: depths scaled to fit)");
    glDepthRange(0.0, far_range);
    return check_gl("setting the viewport", NULL, err);
}

/* ---- lighting (OpenGL 2.1 §2.14.1) ---- */

static void gl_color4(GLfloat out[4], rast_color c)
{
    out[0] = (GLfloat)c.r;
    out[1] = (GLfloat)c.g;
    out[2] = (GLfloat)c.b;
    out[3] = (GLfloat)c.a;
}

static void say_color(FILE *log, const char *call, const char *what, rast_color c)
{
    say(log, "    %s(%s, %.9g %.9g %.9g %.9g)\n", call, what, c.r, c.g, c.b, c.a);
}

/* The scene's lights, given while the modelview matrix holds the view alone
 * (Vm ... V1, L): GL takes a light's position through the current
 * modelview matrix when glLightfv is called, which puts the scene's world
 * coordinates into eye coordinates once, as the scene format says. */
static rast_status gl_lights(FILE *log, const rast_scene *sc, rast_error *err)
{
    const rast_lighting *lit = &sc->lighting;
    if (lit->light_count == 0) {
        return RAST_OK;
    }
    rast_object none;
    memset(&none, 0, sizeof none);
    say(log, "lights (the modelview matrix holds the view alone):\n");
    rast_status st = gl_modelview(log, sc, &none, err);
    if (st != RAST_OK) {
        return st;
    }
    GLfloat c[4];
    gl_color4(c, lit->ambient);
    say_color(log, "glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", lit->ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c);
    const char *two = lit->two_sided ? "GL_TRUE" : "GL_FALSE";
    say(log,
        "    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE) "
        "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, %s)\n",
        two);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, lit->two_sided ? GL_TRUE : GL_FALSE);
    for (size_t i = 0; i < lit->light_count; i++) {
        const rast_light *l = &lit->lights[i];
        GLenum id = GL_LIGHT0 + (GLenum)i;
        bool point = l->kind == RAST_LIGHT_POINT;
        GLfloat pos[4] = {(GLfloat)l->v.x, (GLfloat)l->v.y, (GLfloat)l->v.z, point ? 1.0f : 0.0f};
        say(log,
            "    glEnable(GL_LIGHT%zu) glLightfv(GL_LIGHT%zu, GL_POSITION, %.9g %.9g %.9g %d)\n", i,
            i, l->v.x, l->v.y, l->v.z, point ? 1 : 0);
        glEnable(id);
        glLightfv(id, GL_POSITION, pos);
        gl_color4(c, l->ambient);
        say_color(log, "glLightfv", "GL_AMBIENT", l->ambient);
        glLightfv(id, GL_AMBIENT, c);
        gl_color4(c, l->diffuse);
        say_color(log, "glLightfv", "GL_DIFFUSE", l->diffuse);
        glLightfv(id, GL_DIFFUSE, c);
        gl_color4(c, l->specular);
        say_color(log, "glLightfv", "GL_SPECULAR", l->specular);
        glLightfv(id, GL_SPECULAR, c);
        say(log, "    glLightf(GL_LIGHT%zu, GL_*_ATTENUATION, %.9g %.9g %.9g)\n", i, l->constant,
            l->linear, l->quadratic);
        glLightf(id, GL_CONSTANT_ATTENUATION, (GLfloat)l->constant);
        glLightf(id, GL_LINEAR_ATTENUATION, (GLfloat)l->linear);
        glLightf(id, GL_QUADRATIC_ATTENUATION, (GLfloat)l->quadratic);
    }
    return check_gl("setting the lights", NULL, err);
}

/* Lighting for one object: on for a mesh with normals (the scene gives
 * them to every triangle mesh of a lit scene), with its material; the
 * vertex colours as the ambient and diffuse colour through
 * GL_COLOR_MATERIAL when the object says so. */
static bool gl_object_lighting(FILE *log, const rast_object *obj)
{
    if (obj->mesh.normals == NULL) {
        say(log, "  glDisable(GL_LIGHTING)\n");
        glDisable(GL_LIGHTING);
        return false;
    }
    const rast_material *m = &obj->material;
    GLfloat c[4];
    say(log, "  glEnable(GL_LIGHTING) glEnable(GL_NORMALIZE)\n");
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glDisable(GL_COLOR_MATERIAL);
    gl_color4(c, m->ambient);
    say_color(log, "glMaterialfv", "GL_FRONT_AND_BACK, GL_AMBIENT", m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, c);
    gl_color4(c, m->diffuse);
    say_color(log, "glMaterialfv", "GL_FRONT_AND_BACK, GL_DIFFUSE", m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c);
    gl_color4(c, m->specular);
    say_color(log, "glMaterialfv", "GL_FRONT_AND_BACK, GL_SPECULAR", m->specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
    gl_color4(c, m->emission);
    say_color(log, "glMaterialfv", "GL_FRONT_AND_BACK, GL_EMISSION", m->emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, c);
    say(log, "    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, %.9g)\n", m->shininess);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, (GLfloat)m->shininess);
    if (obj->colors_material) {
        say(log, "    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) "
                 "glEnable(GL_COLOR_MATERIAL)\n");
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    return true;
}

/* ---- per-object state and drawing ---- */

static void gl_object_state(FILE *log, const rast_object *obj)
{
    bool flat = obj->shading == RAST_SHADE_FLAT;
    say(log, "  glShadeModel(%s)\n", flat ? "GL_FLAT" : "GL_SMOOTH");
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    if (obj->cull == RAST_CULL_NONE) {
        say(log, "  glDisable(GL_CULL_FACE)\n");
        glDisable(GL_CULL_FACE);
    } else {
        bool back = obj->cull == RAST_CULL_BACK;
        say(log, "  glEnable(GL_CULL_FACE) glFrontFace(GL_CCW) glCullFace(%s)\n",
            back ? "GL_BACK" : "GL_FRONT");
        glEnable(GL_CULL_FACE);
        glFrontFace(GL_CCW);
        glCullFace(back ? GL_BACK : GL_FRONT);
    }
    if (obj->depth_test) {
        say(log, "  glEnable(GL_DEPTH_TEST) glDepthFunc(GL_GREATER)\n");
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_TRUE);
    } else {
        /* GL neither tests nor writes depth while the test is off. */
        say(log, "  glDisable(GL_DEPTH_TEST)\n");
        glDisable(GL_DEPTH_TEST);
    }
}

static rast_status check_mesh(const rast_object *obj, size_t per, rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    if (m->index_count % per != 0) {
        return rast_error_at_loc(err, RAST_EINVAL, obj->loc,
                                 "%s: %zu indices is not a multiple of %zu", obj->kind,
                                 m->index_count, per);
    }
    if (m->index_count > (size_t)INT_MAX || m->vertex_count > (size_t)INT_MAX) {
        return rast_error_at_loc(err, RAST_ELIMIT, obj->loc, "%s: too many vertices for OpenGL",
                                 obj->kind);
    }
    if (m->index_count > 0 && (m->positions == NULL || m->colors == NULL || m->indices == NULL)) {
        return rast_error_at_loc(err, RAST_EINVAL, obj->loc,
                                 "%s: the mesh has no vertices or colours", obj->kind);
    }
    for (size_t i = 0; i < m->index_count; i++) {
        if (m->indices[i] >= m->vertex_count) {
            return rast_error_at_loc(err, RAST_EINVAL, obj->loc,
                                     "%s: index %u is out of range (%zu vertices)", obj->kind,
                                     (unsigned)m->indices[i], m->vertex_count);
        }
    }
    return RAST_OK;
}

/* The GL primitive for a mesh, how many indices make one, and its name. */
static GLenum mesh_mode(const rast_mesh *m, size_t *per, const char **name)
{
    if (m->primitive == RAST_LINES) {
        *per = 2;
        *name = "GL_LINES";
        return GL_LINES;
    }
    if (m->primitive == RAST_POINTS) {
        *per = 1;
        *name = "GL_POINTS";
        return GL_POINTS;
    }
    *per = 3;
    *name = "GL_TRIANGLES";
    return GL_TRIANGLES;
}

/* The mesh through vertex arrays: each vertex's position and colour go to
 * GL as doubles (glVertex3d / glColor4d per vertex, in effect), the indices
 * in the model's order, so the last vertex of each triangle or line is GL's
 * provoking vertex for flat shading. With `names` (the buffer objects from
 * gl_scene_upload: positions, colours, indices, normals), the same arrays are read
 * from those buffers instead, already checked and in floats. */
static rast_status gl_draw_mesh(FILE *log, const rast_object *obj, const GLuint *names,
                                rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    size_t per = 3;
    const char *name = "";
    GLenum mode = mesh_mode(m, &per, &name);
    rast_status st = names != NULL ? RAST_OK : check_mesh(obj, per, err);
    if (st != RAST_OK || m->index_count == 0) {
        return st;
    }
    say(log, "  glDrawElements(%s, %zu indices, %zu vertices)%s\n", name, m->index_count,
        m->vertex_count, names != NULL ? " from buffer objects" : "");
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    bool normals = gl_object_lighting(log, obj);
    if (normals) {
        say(log, "  glNormalPointer(%s)\n", names != NULL ? "from a buffer object" : "GL_DOUBLE");
        glEnableClientState(GL_NORMAL_ARRAY);
    }
    if (names == NULL) {
        glVertexPointer(3, GL_DOUBLE, (GLsizei)sizeof(rast_vec3), m->positions);
        glColorPointer(4, GL_DOUBLE, (GLsizei)sizeof(rast_color), m->colors);
        if (normals) {
            glNormalPointer(GL_DOUBLE, (GLsizei)sizeof(rast_vec3), m->normals);
        }
        glDrawElements(mode, (GLsizei)m->index_count, GL_UNSIGNED_INT, m->indices);
    } else {
        glBindBuffer(GL_ARRAY_BUFFER, names[0]);
        glVertexPointer(3, GL_FLOAT, 0, NULL);
        glBindBuffer(GL_ARRAY_BUFFER, names[1]);
        glColorPointer(4, GL_FLOAT, 0, NULL);
        if (normals) {
            glBindBuffer(GL_ARRAY_BUFFER, names[3]);
            glNormalPointer(GL_FLOAT, 0, NULL);
        }
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, names[2]);
        glDrawElements(mode, (GLsizei)m->index_count, GL_UNSIGNED_INT, NULL);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    return RAST_OK;
}

rast_status gl_scene_load_matrices(const rast_scene *scene, size_t index, FILE *log,
                                   rast_error *err)
{
    if (scene == NULL || index >= scene->object_count) {
        return rast_error_set(err, RAST_EINVAL, "no object %zu in the scene", index + 1);
    }
    gl_projection(log, scene);
    return gl_modelview(log, scene, &scene->objects[index], err);
}

static rast_status gl_object(FILE *log, const rast_scene *sc, size_t index, const GLuint *names,
                             rast_error *err)
{
    const rast_object *obj = &sc->objects[index];
    say(log, "object %zu '%s' (%s:%d:%d)\n", index + 1, obj->kind,
        obj->loc.file != NULL ? obj->loc.file : "<scene>", obj->loc.line, obj->loc.col);
    rast_status st = gl_scene_load_matrices(sc, index, log, err);
    if (st == RAST_OK) {
        gl_object_state(log, obj);
        st = gl_draw_mesh(log, obj, names, err);
    }
    if (st == RAST_OK) {
        st = check_gl("drawing it", &obj->loc, err);
    }
    return st;
}

/* What every object shares (lighting is set per object): no blending, dithering, smoothing or
 * multisampling; points and lines one pixel wide; filled polygons. */
static void gl_fixed_state(FILE *log)
{
    say(log, "glDisable(GL_LIGHTING GL_BLEND GL_DITHER GL_MULTISAMPLE GL_ALPHA_TEST "
             "GL_SCISSOR_TEST GL_*_SMOOTH) glPointSize(1) glLineWidth(1)\n");
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_POLYGON_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
    glLineWidth(1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

/* Both ways of drawing: from the model's arrays (buffers NULL) or from the
 * buffer objects of gl_scene_upload. */
static rast_status draw_scene(const rast_scene *scene, const gl_scene_buffers *buffers, FILE *log,
                              rast_error *err)
{
    if (scene == NULL) {
        return rast_error_set(err, RAST_EINVAL, "no scene");
    }
    if (buffers != NULL && (buffers->object_count != scene->object_count ||
                            (scene->object_count > 0 && buffers->names == NULL))) {
        return rast_error_set(err, RAST_EINVAL, "the buffer objects are not this scene's");
    }
    gl_fixed_state(log);
    rast_status st = gl_viewport(log, scene, err);
    if (st == RAST_OK) {
        st = gl_lights(log, scene, err);
    }
    if (st != RAST_OK) {
        return st;
    }
    /* The clear ignores the viewport: the whole image gets the background,
     * and depth 0, the far limit of the notes' z (near is larger). */
    const rast_color *bg = &scene->background;
    say(log, "glClearColor(%.9g, %.9g, %.9g, %.9g) glClearDepth(0) glClear(COLOR | DEPTH)\n", bg->r,
        bg->g, bg->b, bg->a);
    glClearColor((GLfloat)bg->r, (GLfloat)bg->g, (GLfloat)bg->b, (GLfloat)bg->a);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < scene->object_count && st == RAST_OK; i++) {
        st = gl_object(log, scene, i,
                       buffers != NULL ? buffers->names + GL_SCENE_BUFFERS * i : NULL, err);
    }
    if (st == RAST_OK) {
        glFinish();
        st = check_gl("finishing the picture", NULL, err);
    }
    return st;
}

rast_status gl_scene_draw(const rast_scene *scene, FILE *log, rast_error *err)
{
    return draw_scene(scene, NULL, log, err);
}

rast_status gl_scene_draw_buffers(const rast_scene *scene, const gl_scene_buffers *buffers,
                                  FILE *log, rast_error *err)
{
    if (buffers == NULL) {
        return rast_error_set(err, RAST_EINVAL, "no buffer objects");
    }
    return draw_scene(scene, buffers, log, err);
}

/* ---- buffer objects ---- */

/* A mesh's positions (3 per vertex) or colours (4 per vertex) as floats, in
 * a new array: what GL's vertex stage reads, since it works in floats. */
typedef enum float_source { FLOATS_POSITIONS, FLOATS_COLORS, FLOATS_NORMALS } float_source;

/* v as a float in *out; false when it is beyond a float's range (it would
 * turn into an infinity) or not a number. */
static bool as_float(double v, float *out)
{
    if (!(fabs(v) <= FLT_MAX)) {
        return false;
    }
    *out = (float)v;
    return true;
}

static bool vertex_floats(const rast_mesh *m, size_t i, float_source what, float *f)
{
    if (what != FLOATS_COLORS) {
        const rast_vec3 *p = (what == FLOATS_POSITIONS) ? &m->positions[i] : &m->normals[i];
        return as_float(p->x, f) && as_float(p->y, f + 1) && as_float(p->z, f + 2);
    }
    const rast_color *c = &m->colors[i];
    return as_float(c->r, f) && as_float(c->g, f + 1) && as_float(c->b, f + 2) &&
           as_float(c->a, f + 3);
}

/* glBufferData of one of the mesh's arrays, made floats. */
static rast_status upload_floats(GLuint name, const rast_object *obj, float_source what,
                                 rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    size_t k = (what == FLOATS_COLORS) ? 4 : 3;
    if (m->vertex_count > SIZE_MAX / (k * sizeof(float))) {
        return rast_error_at_loc(err, RAST_ELIMIT, obj->loc, "%s: too many vertices", obj->kind);
    }
    size_t bytes = m->vertex_count * k * sizeof(float);
    float *f = malloc(bytes > 0 ? bytes : 1);
    if (f == NULL) {
        return rast_error_at_loc(err, RAST_ENOMEM, obj->loc, "%s: out of memory for its vertices",
                                 obj->kind);
    }
    for (size_t i = 0; i < m->vertex_count; i++) {
        if (!vertex_floats(m, i, what, f + i * k)) {
            free(f);
            return rast_error_at_loc(err, RAST_ELIMIT, obj->loc,
                                     "%s: vertex %zu has a %s that does not fit a float", obj->kind,
                                     i + 1,
                                     what == FLOATS_POSITIONS ? "coordinate"
                                     : what == FLOATS_COLORS  ? "colour"
                                                              : "normal");
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, name);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)bytes, f, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    free(f);
    return RAST_OK;
}

static rast_status upload_object(const rast_object *obj, const GLuint names[GL_SCENE_BUFFERS],
                                 rast_error *err)
{
    const rast_mesh *m = &obj->mesh;
    size_t per = 3;
    const char *name = "";
    (void)mesh_mode(m, &per, &name);
    rast_status st = check_mesh(obj, per, err);
    if (st != RAST_OK || m->index_count == 0) {
        return st;
    }
    st = upload_floats(names[0], obj, FLOATS_POSITIONS, err);
    if (st == RAST_OK) {
        st = upload_floats(names[1], obj, FLOATS_COLORS, err);
    }
    if (st == RAST_OK && m->normals != NULL) {
        st = upload_floats(names[3], obj, FLOATS_NORMALS, err);
    }
    if (st == RAST_OK) {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, names[2]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(m->index_count * sizeof *m->indices),
                     m->indices, GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        st = check_gl("filling its buffer objects", &obj->loc, err);
    }
    return st;
}

rast_status gl_scene_upload(const rast_scene *scene, gl_scene_buffers *out, rast_error *err)
{
    if (out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "nowhere to put the buffer objects");
    }
    memset(out, 0, sizeof *out);
    if (scene == NULL) {
        return rast_error_set(err, RAST_EINVAL, "no scene");
    }
    size_t n = scene->object_count;
    if (n > (size_t)INT_MAX / GL_SCENE_BUFFERS) {
        return rast_error_set(err, RAST_ELIMIT, "too many objects for OpenGL's buffer objects");
    }
    if (n == 0) {
        return RAST_OK;
    }
    out->names = calloc(GL_SCENE_BUFFERS * n, sizeof *out->names);
    if (out->names == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for the buffer objects");
    }
    out->object_count = n;
    glGenBuffers((GLsizei)(GL_SCENE_BUFFERS * n), out->names);
    rast_status st = check_gl("creating the buffer objects", NULL, err);
    for (size_t i = 0; i < n && st == RAST_OK; i++) {
        st = upload_object(&scene->objects[i], out->names + GL_SCENE_BUFFERS * i, err);
    }
    if (st != RAST_OK) {
        gl_scene_buffers_free(out);
    }
    return st;
}

void gl_scene_buffers_free(gl_scene_buffers *buffers)
{
    if (buffers == NULL) {
        return;
    }
    if (buffers->names != NULL && buffers->object_count > 0) {
        glDeleteBuffers((GLsizei)(GL_SCENE_BUFFERS * buffers->object_count), buffers->names);
    }
    free(buffers->names);
    memset(buffers, 0, sizeof *buffers);
}
