/*
 * The matrices of the pipeline (notes §2, §3.2.4): each scene transform in
 * the notes' form, and for one object M_model, M_view, S_fov, N and T (for
 * a camera of chapter 3, its K and W in place of S_fov and N:
 * camera_matrix.c).
 *
 * Row vectors: a point goes object -> world -> eye -> clip as
 * P . M_model . M_view . S_fov . N, and window = (clip / w) . T.
 */
#include "pipeline/stages.h"

#include "rast/pipeline.h"
#include "rast/projection.h"
#include "rast/quaternion.h"
#include "rast/transform.h"

#include <math.h>
#include <stdio.h>

/* A located message when the statement has a location, a plain one when it
 * was built in code. */
static const char *xform_name(rast_xform_kind kind)
{
    switch (kind) {
    case RAST_XF_TRANSLATE:
        return "translate";
    case RAST_XF_SCALE:
        return "scale";
    case RAST_XF_ROTATE_X:
        return "rotate x";
    case RAST_XF_ROTATE_Y:
        return "rotate y";
    case RAST_XF_ROTATE_Z:
        return "rotate z";
    case RAST_XF_ROTATE_AXIS:
        return "rotate about an axis";
    case RAST_XF_REFLECT:
        return "reflect";
    case RAST_XF_ALIGN:
        return "align";
    case RAST_XF_QUATERNION:
        return "quaternion";
    case RAST_XF_MATRIX:
        return "matrix";
    }
    return "transform";
}

rast_status rast_xform_matrix(const rast_xform *xf, rast_mat4 *out, rast_error *err)
{
    rast_status st = RAST_OK;
    rast_mat4 m = rast_mat4_identity();
    switch (xf->kind) {
    case RAST_XF_TRANSLATE:
        m = rast_mat4_translate(xf->v); /* §2.2 */
        break;
    case RAST_XF_SCALE:
        m = rast_mat4_scale_about(xf->v, xf->p); /* §2.3, about p */
        break;
    case RAST_XF_ROTATE_X:
        m = rast_mat4_rotate_x(xf->angle_deg); /* §2.4 */
        break;
    case RAST_XF_ROTATE_Y:
        m = rast_mat4_rotate_y(xf->angle_deg);
        break;
    case RAST_XF_ROTATE_Z:
        m = rast_mat4_rotate_z(xf->angle_deg);
        break;
    case RAST_XF_ROTATE_AXIS:
        st = rast_mat4_rotate_axis_through(xf->v, xf->p, xf->angle_deg, &m); /* §2.6 */
        break;
    case RAST_XF_REFLECT:
        st = rast_mat4_reflect_plane(xf->v, xf->p, &m); /* §2.7 */
        break;
    case RAST_XF_ALIGN:
        st = rast_mat4_align(xf->v, xf->u, &m); /* ch.2 tutorial 10 */
        break;
    case RAST_XF_QUATERNION:
        st = rast_quat_to_mat4(xf->q, &m); /* §6.1, A.4 */
        break;
    case RAST_XF_MATRIX:
        m = xf->m; /* rows as written */
        break;
    default:
        st = RAST_EINVAL;
        break;
    }
    if (st == RAST_OK && !rast_mat4_is_finite(m)) {
        st = RAST_EINVAL;
    }
    if (st != RAST_OK) {
        return rast_error_at_loc(err, st, xf->loc, "%s: %s", xform_name(xf->kind),
                                 st == RAST_EDEGENERATE ? "degenerate (zero axis, normal or vector)"
                                                        : "not a finite transform");
    }
    *out = m;
    return RAST_OK;
}

/* The product of the transforms in the order they apply. */
static rast_status chain(const rast_xform *xf, size_t n, rast_mat4 *out, rast_error *err)
{
    rast_mat4 m = rast_mat4_identity();
    for (size_t i = 0; i < n; i++) {
        rast_mat4 x;
        rast_status st = rast_xform_matrix(&xf[i], &x, err);
        if (st != RAST_OK) {
            return st;
        }
        m = rast_mat4_mul(m, x);
    }
    *out = m;
    return RAST_OK;
}

static rast_status view_matrix(const rast_camera *cam, rast_mat4 *out, rast_error *err)
{
    rast_mat4 look = rast_mat4_identity();
    if (cam->has_look_at && rast_mat4_look_at(cam->eye, cam->at, cam->up, &look) != RAST_OK) {
        return rast_error_at_loc(
            err, RAST_EDEGENERATE, cam->loc,
            "camera: the eye is at the target or up is along the view direction");
    }
    rast_mat4 rest;
    rast_status st = chain(cam->view, cam->view_count, &rest, err);
    if (st != RAST_OK) {
        return st;
    }
    *out = rast_mat4_mul(look, rest);
    return RAST_OK;
}

/* S_fov = diag(1 / (aspect tan(fov/2)), 1 / tan(fov/2), 1, 1): the frustum of
 * that field of view onto the notes' standard one (x = ±z, y = ±z). */
static rast_status fov_matrix(const rast_scene *scene, rast_mat4 *out, rast_error *err)
{
    const rast_camera *cam = &scene->camera;
    *out = rast_mat4_identity();
    if (!(cam->fov_deg > 0.0)) {
        return RAST_OK;
    }
    double aspect = cam->aspect;
    if (aspect == 0.0 && scene->viewport.h != 0.0) {
        aspect = scene->viewport.w / scene->viewport.h;
    }
    if (!(cam->fov_deg < 180.0) || !isfinite(aspect) || !(aspect > 0.0)) {
        return rast_error_at_loc(
            err, RAST_EINVAL, cam->loc,
            "camera: field of view %g must lie in (0, 180) and aspect %g be positive", cam->fov_deg,
            aspect);
    }
    double t = tan(rast_deg_to_rad(cam->fov_deg) / 2.0);
    out->m[0][0] = 1.0 / (aspect * t);
    out->m[1][1] = 1.0 / t;
    return RAST_OK;
}

rast_status rast_object_matrices_of(const rast_scene *scene, size_t index,
                                    rast_object_matrices *out, rast_error *err)
{
    if (scene == NULL || out == NULL || index >= scene->object_count) {
        return rast_error_set(err, RAST_EINVAL, "error: no object %zu in the scene", index);
    }
    const rast_object *obj = &scene->objects[index];
    rast_object_matrices m;
    rast_status st = chain(obj->xforms, obj->xform_count, &m.model, err);
    if (st == RAST_OK) {
        st = view_matrix(&scene->camera, &m.view, err);
    }
    const rast_camera *cam = &scene->camera;
    if (st == RAST_OK && cam->projection == RAST_PROJECT_WINDOW2D) {
        /* Chapter 1: T_w . S . T_v onto the viewport, V onto the cube, and
         * the viewport's own T (window2d_matrix.c). */
        rast_window2d_matrix wm;
        st = rast_window2d_matrix_of(scene, &wm, err);
        if (st == RAST_OK) {
            m.fov = wm.keep;
            m.n = wm.onto_cube;
            m.t = wm.t;
            *out = m;
        }
        return st;
    }
    if (st == RAST_OK && cam->projection != RAST_PROJECT_FRUSTUM) {
        /* A camera of chapter 3: its keep and window matrices stand where
         * S_fov and N stand for the frustum. */
        rast_camera_matrix cm;
        st = rast_camera_matrix_of(cam, &cm, err);
        m.fov = cm.keep;
        m.n = cm.window;
    } else if (st == RAST_OK) {
        st = fov_matrix(scene, &m.fov, err);
        if (st == RAST_OK &&
            rast_mat4_clip_volume(cam->near_plane, cam->far_plane, &m.n) != RAST_OK) {
            st = rast_error_at_loc(err, RAST_EINVAL, cam->loc,
                                   "camera: near %g and far %g need 0 < near < far, both finite",
                                   cam->near_plane, cam->far_plane);
        }
    }
    if (st != RAST_OK) {
        return st;
    }
    const rast_viewport *vp = &scene->viewport;
    m.t = rast_mat4_viewport(vp->w, vp->h, vp->zr, vp->x0, vp->y0);
    *out = m;
    return RAST_OK;
}
