/*
 * The matrix of a camera of chapter 3 (docs/pipeline.md, "Cameras"): the
 * notes' projection onto a view plane (T_orth §3.1.1 with Par_i, Par_j,
 * Par_k of §3.1; T_par, tutorial 3.13; Per_k, Per_n, Per of §3.2.1-§3.2.3),
 * drawn in the plane's axes, with depth kept for the z-buffer.
 *
 * The notes' matrices flatten: every image point lies on the plane, so its
 * depth is gone. The pipeline needs clip coordinates whose x/w, y/w are the
 * image's and whose z/w orders the points along each projector. So
 *     K = s (P . A) with its third column replaced by the depth column D,
 * where P is the notes' matrix, A reads the image point in the plane's axes
 * (for z = const with normal +z, A keeps x and y as they are), and s = ±1
 * makes w > 0 for the points in view. W then maps the window of the plane's
 * axes onto the cube's x and y, so clip = eye . K . W.
 */
#include "pipeline/stages.h"

#include "rast/projection.h"

#include <math.h>

/* A: the homogeneous image point (x', y', z', w') to (right . p', up . p',
 * 0, w'). right and up are perpendicular to the normal, so the point of the
 * plane they are measured from drops out. */
static rast_mat4 axes_matrix(const rast_vec3 *right, const rast_vec3 *up)
{
    rast_mat4 a = {{
        {right->x, up->x, 0.0, 0.0},
        {right->y, up->y, 0.0, 0.0},
        {right->z, up->z, 0.0, 0.0},
        {0.0, 0.0, 0.0, 1.0},
    }};
    return a;
}

/* W: [xmin, xmax] x [ymin, ymax] onto [-1, 1]^2, z and w unchanged. */
static rast_mat4 window_matrix(const double w[4])
{
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = 2.0 / (w[2] - w[0]);
    m.m[1][1] = 2.0 / (w[3] - w[1]);
    m.m[3][0] = -(w[2] + w[0]) / (w[2] - w[0]);
    m.m[3][1] = -(w[3] + w[1]) / (w[3] - w[1]);
    return m;
}

static bool is_unit_z_plane(rast_plane pl)
{
    return pl.a == 0.0 && pl.b == 0.0 && pl.c == 1.0;
}

/* The notes' matrix of the camera, and its name. */
static rast_status notes_matrix(const rast_camera *cam, rast_mat4 *out, const char **name)
{
    rast_plane pl = cam->plane;
    bool axis_plane =
        pl.d == 0.0 && ((pl.a == 1.0 && pl.b == 0.0 && pl.c == 0.0) ||
                        (pl.a == 0.0 && pl.b == 1.0 && pl.c == 0.0) || is_unit_z_plane(pl));
    switch (cam->projection) {
    case RAST_PROJECT_ORTHOGRAPHIC:
        *name = !axis_plane ? "T_orth" : pl.a == 1.0 ? "Par_i" : pl.b == 1.0 ? "Par_j" : "Par_k";
        return rast_mat4_orth_plane(pl, out);
    case RAST_PROJECT_PARALLEL:
        *name = "T_par";
        return rast_mat4_par_plane(pl, cam->direction, out);
    case RAST_PROJECT_PERSPECTIVE: {
        rast_vec3 c = cam->centre;
        bool per_k = is_unit_z_plane(pl) && pl.d == 0.0 && c.x == 0.0 && c.y == 0.0;
        bool per_n = c.x == 0.0 && c.y == 0.0 && c.z == 0.0;
        *name = per_k ? "Per_k" : per_n ? "Per_n" : "Per";
        return rast_mat4_perspective(c, pl, out);
    }
    case RAST_PROJECT_FRUSTUM:
    case RAST_PROJECT_WINDOW2D:
        break;
    }
    return RAST_EINVAL;
}

/* The depth column for a parallel camera. The distance along the viewing
 * direction -n from the plane is e = (d - n . P)/|n|; w is the constant k,
 * and z/w = (far + near - 2e)/(far - near) puts e = near at +1, far at -1. */
static void parallel_depth(const rast_camera *cam, double k, rast_mat4 *m)
{
    rast_plane pl = cam->plane;
    double len = sqrt(pl.a * pl.a + pl.b * pl.b + pl.c * pl.c);
    double n = cam->near_plane, f = cam->far_plane;
    double g = 2.0 * k / (len * (f - n));
    m->m[0][2] = g * pl.a;
    m->m[1][2] = g * pl.b;
    m->m[2][2] = g * pl.c;
    m->m[3][2] = k * (f + n - 2.0 * pl.d / len) / (f - n);
}

/* The depth column for a centre of projection. w = |n| e, e the distance
 * from the centre towards the plane; z = -(f+n)/(f-n) w + 2fn|n|/(f-n)
 * gives z/w = +1 at e = near and -1 at e = far, the notes' N (§3.2.4) along
 * the plane's normal. */
static void perspective_depth(const rast_camera *cam, rast_mat4 *m)
{
    rast_plane pl = cam->plane;
    double len = sqrt(pl.a * pl.a + pl.b * pl.b + pl.c * pl.c);
    double n = cam->near_plane, f = cam->far_plane;
    double alpha = -(f + n) / (f - n), beta = 2.0 * f * n * len / (f - n);
    for (int r = 0; r < 4; r++) {
        m->m[r][2] = alpha * m->m[r][3];
    }
    m->m[3][2] += beta;
}

/* Which side of the centre's projectors the view plane lies, as the sign
 * that makes w > 0 in front: d0 = d - n . C of §3.2.3, or the parallel
 * matrix's constant w. */
static double front_sign(const rast_camera *cam, const rast_mat4 *p)
{
    if (cam->projection == RAST_PROJECT_PERSPECTIVE) {
        rast_plane pl = cam->plane;
        double d0 = pl.d - (pl.a * cam->centre.x + pl.b * cam->centre.y + pl.c * cam->centre.z);
        return d0 > 0.0 ? 1.0 : -1.0;
    }
    return p->m[3][3] > 0.0 ? 1.0 : -1.0;
}

static bool depths_ok(const rast_camera *cam)
{
    double n = cam->near_plane, f = cam->far_plane;
    bool ordered = isfinite(n) && isfinite(f) && f > n;
    return ordered && (cam->projection != RAST_PROJECT_PERSPECTIVE || n > 0.0);
}

static bool window_ok(const double w[4])
{
    return isfinite(w[0]) && isfinite(w[1]) && isfinite(w[2] - w[0]) && isfinite(w[3] - w[1]) &&
           w[2] > w[0] && w[3] > w[1];
}

rast_status rast_camera_matrix_of(const rast_camera *cam, rast_camera_matrix *out, rast_error *err)
{
    rast_camera_matrix c;
    rast_vec3 right, up, normal;
    rast_status st = notes_matrix(cam, &c.notes, &c.name);
    if (st == RAST_OK) {
        st = rast_plane_axes(cam->plane, &right, &up, &normal);
    }
    if (st != RAST_OK || !depths_ok(cam) || !window_ok(cam->window)) {
        return rast_error_at_loc(err, st == RAST_OK ? RAST_EINVAL : st, cam->loc,
                                 "camera: no projection onto the plane %gx + %gy + %gz = %g with "
                                 "near %g, far %g (a degenerate direction, centre, plane, window "
                                 "or depth range)",
                                 cam->plane.a, cam->plane.b, cam->plane.c, cam->plane.d,
                                 cam->near_plane, cam->far_plane);
    }
    c.axes = axes_matrix(&right, &up);
    c.axes_are_xy = right.x == 1.0 && right.y == 0.0 && right.z == 0.0 && up.x == 0.0 &&
                    up.y == 1.0 && up.z == 0.0;
    double s = front_sign(cam, &c.notes);
    c.keep = rast_mat4_scale_by(rast_mat4_mul(c.notes, c.axes), s);
    if (cam->projection == RAST_PROJECT_PERSPECTIVE) {
        perspective_depth(cam, &c.keep);
    } else {
        parallel_depth(cam, c.keep.m[3][3], &c.keep);
    }
    c.window = window_matrix(cam->window);
    if (!rast_mat4_is_finite(c.keep) || !rast_mat4_is_finite(c.window)) {
        return rast_error_at_loc(err, RAST_EINVAL, cam->loc,
                                 "camera: the projection's matrix is not finite");
    }
    *out = c;
    return RAST_OK;
}
