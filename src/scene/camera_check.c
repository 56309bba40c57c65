/*
 * The camera block as a whole (scene/camera.h): once every setting is read,
 * the frustum's depth range, or the view plane, direction, centre, window
 * and depth range of one of chapter 3's projections (§3.1-§3.2.3), and the
 * look-at frame. Each mistake is one located error.
 */
#include "scene/camera.h"

#include "rast/projection.h"
#include "rast/transform.h"

#include <math.h>

/* The token to blame for a bad setting: where it was given, else the
 * camera statement. */
static const scene_token *scene_blame(const scene_camera_ctx *c, int which,
                                      const scene_token *camera)
{
    return (c->seen[which].line != 0) ? &c->seen[which] : camera;
}

static bool given(const scene_camera_ctx *c, int which)
{
    return c->seen[which].line != 0;
}

/* The statements that choose a projection of chapter 3. */
static const int projection_rows[] = {CAM_ORTHOGRAPHIC, CAM_PARALLEL, CAM_OBLIQUE, CAM_CENTRE};
#define PROJECTION_ROWS (sizeof projection_rows / sizeof projection_rows[0])

/* The projection statement given (at most one), or -1. */
static rast_status projection_row(scene_parser *p, const scene_camera_ctx *c, int *row)
{
    *row = -1;
    for (size_t i = 0; i < PROJECTION_ROWS; i++) {
        int r = projection_rows[i];
        if (!given(c, r)) {
            continue;
        }
        if (*row >= 0) {
            const scene_token *a = &c->seen[*row], *b = &c->seen[r];
            const scene_token *later =
                (b->line > a->line || (b->line == a->line && b->col > a->col)) ? b : a;
            const scene_token *first = (later == b) ? a : b;
            return scene_fail_tok(p, later, RAST_EPARSE,
                                  "'%.*s' and '%.*s' (line %d) choose two projections: a camera "
                                  "has one of 'orthographic', 'parallel', 'oblique' and 'centre'",
                                  SCENE_TOK_ARGS(later), SCENE_TOK_ARGS(first), first->line);
        }
        *row = r;
    }
    return RAST_OK;
}

/* near and far of the standard frustum or a centre of projection:
 * distances in front of the eye, 0 < near < far. */
static rast_status check_positive_depths(scene_parser *p, const scene_camera_ctx *c)
{
    const rast_camera *cam = c->cam;
    if (given(c, CAM_NEAR) && !(cam->near_plane > 0)) {
        return scene_fail_tok(p, &c->near_arg, RAST_EINVAL, "near must be greater than 0, found %g",
                              cam->near_plane);
    }
    if (given(c, CAM_FAR) && !(cam->far_plane > 0)) {
        return scene_fail_tok(p, &c->far_arg, RAST_EINVAL, "far must be greater than 0, found %g",
                              cam->far_plane);
    }
    return RAST_OK;
}

static rast_status check_depth_order(scene_parser *p, const scene_camera_ctx *c,
                                     const scene_token *camera)
{
    const rast_camera *cam = c->cam;
    if (cam->far_plane > cam->near_plane && isfinite(cam->far_plane - cam->near_plane)) {
        return RAST_OK;
    }
    const scene_token *t = given(c, CAM_FAR) ? &c->seen[CAM_FAR] : scene_blame(c, CAM_NEAR, camera);
    return scene_fail_tok(p, t, RAST_EINVAL, "far (%g) must be greater than near (%g)",
                          cam->far_plane, cam->near_plane);
}

/* `oblique`: the direction that moves a point one unit behind the plane by
 * `length` along the angle, in the plane's axes: n + length (cos a right +
 * sin a up) (a cavalier projection keeps receding lengths, a cabinet one
 * halves them). */
static void oblique_direction(scene_camera_ctx *c, rast_vec3 right, rast_vec3 up, rast_vec3 n)
{
    double a = rast_deg_to_rad(c->oblique_deg);
    rast_vec3 along = rast_vec3_add(rast_vec3_scale(right, cos(a)), rast_vec3_scale(up, sin(a)));
    c->cam->direction = rast_vec3_add(n, rast_vec3_scale(along, c->oblique_length));
}

/* The view plane, and the direction or centre against it. */
static rast_status check_projection_geometry(scene_parser *p, scene_camera_ctx *c, int row,
                                             const scene_token *camera)
{
    rast_camera *cam = c->cam;
    rast_vec3 right, up, n;
    if (rast_plane_axes(cam->plane, &right, &up, &n) != RAST_OK) {
        return scene_fail_tok(p, scene_blame(c, CAM_PLANE, camera), RAST_EDEGENERATE,
                              "the view plane's normal (%g %g %g) is the zero vector", cam->plane.a,
                              cam->plane.b, cam->plane.c);
    }
    if (row == CAM_OBLIQUE) {
        oblique_direction(c, right, up, n);
    }
    rast_mat4 m;
    if (cam->projection == RAST_PROJECT_PARALLEL &&
        rast_mat4_par_plane(cam->plane, cam->direction, &m) != RAST_OK) {
        return scene_fail_tok(p, &c->seen[row], RAST_EDEGENERATE,
                              "the direction of projection (%g %g %g) is zero or runs along the "
                              "view plane, so it never reaches the plane",
                              cam->direction.x, cam->direction.y, cam->direction.z);
    }
    if (cam->projection == RAST_PROJECT_PERSPECTIVE &&
        rast_mat4_perspective(cam->centre, cam->plane, &m) != RAST_OK) {
        return scene_fail_tok(p, &c->seen[row], RAST_EDEGENERATE,
                              "the centre of projection (%g %g %g) lies on the view plane, so "
                              "nothing can be projected from it",
                              cam->centre.x, cam->centre.y, cam->centre.z);
    }
    return RAST_OK;
}

/* A camera of chapter 3: one projection, no field of view, a window with
 * area, the depth range of its kind. */
static rast_status check_projection(scene_parser *p, scene_camera_ctx *c, int row,
                                    const scene_token *camera)
{
    rast_camera *cam = c->cam;
    if (given(c, CAM_FOV) || given(c, CAM_ASPECT)) {
        const scene_token *t = given(c, CAM_FOV) ? &c->seen[CAM_FOV] : &c->seen[CAM_ASPECT];
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "'%.*s' belongs to the standard frustum; a camera with '%.*s' "
                              "shows the part of its view plane given by 'window'",
                              SCENE_TOK_ARGS(t), SCENE_TOK_ARGS(&c->seen[row]));
    }
    const double *w = cam->window;
    if (!(w[2] > w[0]) || !(w[3] > w[1]) || !isfinite(w[2] - w[0]) || !isfinite(w[3] - w[1])) {
        return scene_fail_tok(p, &c->seen[CAM_WINDOW], RAST_EINVAL,
                              "the window needs XMIN < XMAX and YMIN < YMAX, found %g %g %g %g",
                              w[0], w[1], w[2], w[3]);
    }
    rast_status s = RAST_OK;
    if (cam->projection == RAST_PROJECT_PERSPECTIVE) {
        s = check_positive_depths(p, c);
    } else {
        /* A parallel camera's slab reaches 10 either side of its plane
         * unless the block says otherwise. */
        cam->near_plane = given(c, CAM_NEAR) ? cam->near_plane : -RAST_PARALLEL_DEPTH_DEFAULT;
        cam->far_plane = given(c, CAM_FAR) ? cam->far_plane : RAST_PARALLEL_DEPTH_DEFAULT;
    }
    if (s == RAST_OK) {
        s = check_depth_order(p, c, camera);
    }
    if (s == RAST_OK) {
        s = check_projection_geometry(p, c, row, camera);
    }
    return s;
}

/* The standard frustum: positive near < far; plane and window need a
 * projection; aspect needs fov. */
static rast_status check_frustum(scene_parser *p, const scene_camera_ctx *c,
                                 const scene_token *camera)
{
    if (given(c, CAM_PLANE) || given(c, CAM_WINDOW)) {
        const scene_token *t = given(c, CAM_PLANE) ? &c->seen[CAM_PLANE] : &c->seen[CAM_WINDOW];
        return scene_fail_tok(p, t, RAST_EPARSE,
                              "'%.*s' needs a projection: 'orthographic', 'parallel', 'oblique' or "
                              "'centre' (the standard frustum has neither a view plane nor a "
                              "window)",
                              SCENE_TOK_ARGS(t));
    }
    rast_status s = check_positive_depths(p, c);
    if (s == RAST_OK) {
        s = check_depth_order(p, c, camera);
    }
    if (s == RAST_OK && given(c, CAM_ASPECT) && !given(c, CAM_FOV)) {
        s = scene_fail_tok(p, &c->seen[CAM_ASPECT], RAST_EINVAL,
                           "'aspect' needs 'fov' (the standard frustum has aspect 1)");
    }
    return s;
}

/* The look-at frame. */
static rast_status check_look_at(scene_parser *p, const scene_camera_ctx *c,
                                 const scene_token *camera)
{
    const rast_camera *cam = c->cam;
    if (!cam->has_look_at) {
        return RAST_OK;
    }
    rast_vec3 d = rast_vec3_sub(cam->at, cam->eye);
    if (d.x == 0 && d.y == 0 && d.z == 0) {
        const scene_token *t =
            (c->seen[CAM_AT].line != 0) ? &c->seen[CAM_AT] : scene_blame(c, CAM_EYE, camera);
        return scene_fail_tok(p, t, RAST_EDEGENERATE,
                              "eye and at are the same point, so the camera looks nowhere (give "
                              "both 'eye' and 'at')");
    }
    if (!rast_vec3_is_finite(d)) {
        const scene_token *t =
            (c->seen[CAM_AT].line != 0) ? &c->seen[CAM_AT] : scene_blame(c, CAM_EYE, camera);
        return scene_fail_tok(p, t, RAST_EINVAL,
                              "eye and at are so far apart that the distance between them "
                              "overflows");
    }
    rast_mat4 m;
    if (rast_mat4_look_at(cam->eye, cam->at, cam->up, &m) != RAST_OK) {
        return scene_fail_tok(p, scene_blame(c, CAM_UP, camera), RAST_EDEGENERATE,
                              "up (%g %g %g) is zero or parallel to the direction from eye to at",
                              cam->up.x, cam->up.y, cam->up.z);
    }
    return RAST_OK;
}

/* Chapter 1's 2D camera: a window with area (a true rectangle when it is
 * turned), a viewport with area, and nothing of the 3D cameras. */
static const int not_2d_rows[] = {CAM_EYE,       CAM_AT,     CAM_UP,           CAM_NEAR,
                                  CAM_FAR,       CAM_FOV,    CAM_ASPECT,       CAM_VIEW,
                                  CAM_PLACEMENT, CAM_PLANE,  CAM_ORTHOGRAPHIC, CAM_PARALLEL,
                                  CAM_OBLIQUE,   CAM_CENTRE, CAM_WINDOW};

/* Tutorial 6: a circular window goes onto a circular viewport, by default
 * the circle inscribed in the screen, and has no aspect to keep. */
static rast_status check_circle(scene_parser *p, const scene_camera_ctx *c)
{
    rast_window2d *w = &c->cam->view2d;
    const scene_token *vp = &c->seen[CAM_VIEWPORT2D];
    if (!w->circular) {
        return scene_fail_tok(
            p, vp, RAST_EPARSE,
            "'viewport2d circle' needs a circular window: a rectangle cannot "
            "go onto a circle by T_w . S . T_v (write 'window2d circle CX CY R')");
    }
    if (given(c, CAM_VIEWPORT2D) && !c->viewport2d_circle) {
        return scene_fail_tok(p, vp, RAST_EPARSE,
                              "a circular window goes onto a circular viewport: write "
                              "'viewport2d circle CX CY R', or leave it out for the circle 0.5 "
                              "0.5 0.5 inscribed in the screen");
    }
    if (given(c, CAM_SUBVIEWPORT)) {
        return scene_fail_tok(p, &c->seen[CAM_SUBVIEWPORT], RAST_EPARSE,
                              "'subviewport' has nothing to keep for a circular window: a circle "
                              "goes onto a circle with S_x = S_y already");
    }
    if (!given(c, CAM_VIEWPORT2D)) {
        w->circle_viewport = rast_circle2_make(0.5, 0.5, 0.5);
        w->viewport = rast_circle2_bounding_square(w->circle_viewport);
    }
    return RAST_OK;
}

static rast_status check_window2d(scene_parser *p, const scene_camera_ctx *c)
{
    const rast_window2d *w = &c->cam->view2d;
    const scene_token *at = &c->seen[CAM_WINDOW2D];
    for (size_t i = 0; i < sizeof not_2d_rows / sizeof not_2d_rows[0]; i++) {
        if (given(c, not_2d_rows[i])) {
            const scene_token *t = &c->seen[not_2d_rows[i]];
            return scene_fail_tok(p, t, RAST_EPARSE,
                                  "'%.*s' belongs to a 3D camera; a camera with 'window2d' takes "
                                  "only 'viewport2d' and 'subviewport'",
                                  SCENE_TOK_ARGS(t));
        }
    }
    if (w->circular || c->viewport2d_circle) {
        return check_circle(p, c);
    }
    if (w->rotated) {
        rast_rotated_window rw =
            rast_rotated_window_make(w->corner[0], w->corner[1], w->corner[2], w->corner[3], 0, 1);
        if (rast_rotated_window_check(&rw) != RAST_OK) {
            return scene_fail_tok(p, at, RAST_EDEGENERATE,
                                  "the corners A B C D of 'window2d' must make a rectangle of "
                                  "non-zero size, taken in order round it");
        }
    } else if (!rast_rect2_is_valid(w->window)) {
        return scene_fail_tok(p, at, RAST_EINVAL,
                              "the 2D window needs XMIN < XMAX and YMIN < YMAX, found %g %g %g %g",
                              w->window.xmin, w->window.ymin, w->window.xmax, w->window.ymax);
    }
    if (!rast_rect2_is_valid(w->viewport)) {
        return scene_fail_tok(p, &c->seen[CAM_VIEWPORT2D], RAST_EINVAL,
                              "the 2D viewport needs XMIN < XMAX and YMIN < YMAX, found %g %g %g "
                              "%g",
                              w->viewport.xmin, w->viewport.ymin, w->viewport.xmax,
                              w->viewport.ymax);
    }
    return RAST_OK;
}

rast_status scene_check_camera(scene_parser *p, scene_camera_ctx *c, const scene_token *camera)
{
    if (given(c, CAM_WINDOW2D)) {
        return check_window2d(p, c);
    }
    if (given(c, CAM_VIEWPORT2D) || given(c, CAM_SUBVIEWPORT)) {
        const scene_token *t =
            given(c, CAM_VIEWPORT2D) ? &c->seen[CAM_VIEWPORT2D] : &c->seen[CAM_SUBVIEWPORT];
        return scene_fail_tok(p, t, RAST_EPARSE, "'%.*s' needs a 'window2d' in the camera block",
                              SCENE_TOK_ARGS(t));
    }
    int row = -1;
    rast_status s = projection_row(p, c, &row);
    if (s == RAST_OK) {
        s = (row < 0) ? check_frustum(p, c, camera) : check_projection(p, c, row, camera);
    }
    if (s == RAST_OK) {
        s = check_look_at(p, c, camera);
    }
    return s;
}
