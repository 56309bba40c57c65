/*
 * The camera block and its table (scene/statements.h): a look-at frame (eye, at, up), explicit
 * view transforms (world -> eye, in order), a placement (eye -> world, which
 * the parser undoes into view transforms), and the notes' standard frustum
 * (§3.2.4) between z = -near and z = -far, with an optional field of view,
 * or one of chapter 3's projections onto a view plane (§3.1-§3.2.3). What
 * the whole block must satisfy is checked by camera_check.c.
 */
#include "scene/camera.h"

#include "rast/transform.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* view { ... } or placement { ... }: each transform goes straight onto the
 * camera's view list, or onto the placement's own list. */
static rast_status scene_view_xform(scene_parser *p, const scene_call *call)
{
    scene_camera_ctx *c = call->ctx;
    const scene_token *w = &call->st->tok[0];
    rast_xform xf;
    rast_status s = scene_parse_xform(p, call, &xf);
    if (s != RAST_OK) {
        return s;
    }
    if (c->is_placement) {
        return scene_xform_push(p, w, &c->list, &c->count, &c->cap, &xf);
    }
    return scene_xform_push(p, w, &c->cam->view, &c->cam->view_count, &p->view_cap, &xf);
}

static const scene_block scene_view_block = {
    "view", "in a view block", "a view block", {NULL, NULL}, scene_view_xform, NULL, NULL,
};
static const scene_block scene_placement_block = {
    "placement", "in a placement block", "a placement block", {NULL, NULL}, scene_view_xform, NULL,
    NULL,
};

/* placement { M1 M2 ... Mk } puts the camera in the world; the view is its
 * inverse, Mk^-1 ... M2^-1 M1^-1. */
static rast_status scene_undo_placement(scene_parser *p, scene_camera_ctx *c)
{
    for (size_t i = c->count; i-- > 0;) {
        rast_xform inv;
        scene_token at = {SCENE_TOK_WORD, "", 0, c->list[i].loc.line, c->list[i].loc.col};
        rast_status s = scene_xform_inverse(p, &at, &c->list[i], &inv);
        if (s == RAST_OK) {
            s = scene_xform_push(p, &at, &c->cam->view, &c->cam->view_count, &p->view_cap, &inv);
        }
        if (s != RAST_OK) {
            return s;
        }
    }
    return RAST_OK;
}

static rast_status scene_camera_view(scene_parser *p, const scene_call *call)
{
    scene_camera_ctx *c = call->ctx;
    scene_token open = call->st->tok[0];
    c->is_placement = scene_row_index(&scene_camera_table, call->row) == CAM_PLACEMENT;
    c->count = 0;
    rast_status s = scene_parse_block(
        p, call->lx, &open, c->is_placement ? &scene_placement_block : &scene_view_block, c);
    if (s == RAST_OK && c->is_placement) {
        s = scene_undo_placement(p, c);
    }
    free(c->list);
    c->list = NULL;
    c->count = c->cap = 0;
    c->is_placement = false;
    return s;
}

/* ---- the settings ---- */

static rast_status scene_camera_eye(scene_parser *p, const scene_call *c)
{
    return scene_arg_vec3(p, &c->st->tok[1], &((scene_camera_ctx *)c->ctx)->cam->eye);
}

static rast_status scene_camera_at(scene_parser *p, const scene_call *c)
{
    return scene_arg_vec3(p, &c->st->tok[1], &((scene_camera_ctx *)c->ctx)->cam->at);
}

static rast_status scene_camera_up(scene_parser *p, const scene_call *c)
{
    return scene_arg_vec3(p, &c->st->tok[1], &((scene_camera_ctx *)c->ctx)->cam->up);
}

/* near and far: a parallel camera takes any numbers (distances from its
 * view plane), the others positive ones, which camera_check.c checks once
 * the block says which camera it is. */
static rast_status scene_camera_near(scene_parser *p, const scene_call *c)
{
    scene_camera_ctx *ctx = c->ctx;
    ctx->near_arg = c->st->tok[1];
    return scene_arg_number(p, &c->st->tok[1], &ctx->cam->near_plane);
}

static rast_status scene_camera_far(scene_parser *p, const scene_call *c)
{
    scene_camera_ctx *ctx = c->ctx;
    ctx->far_arg = c->st->tok[1];
    return scene_arg_number(p, &c->st->tok[1], &ctx->cam->far_plane);
}

static rast_status scene_camera_fov(scene_parser *p, const scene_call *c)
{
    rast_camera *cam = ((scene_camera_ctx *)c->ctx)->cam;
    const scene_token *a = &c->st->tok[1];
    rast_status s = scene_arg_angle(p, a, &cam->fov_deg);
    if (s == RAST_OK && !(cam->fov_deg > 0 && cam->fov_deg < 180)) {
        s = scene_fail_tok(p, a, RAST_EINVAL,
                           "the field of view must lie strictly between 0 and 180 degrees");
    }
    return s;
}

static rast_status scene_camera_aspect(scene_parser *p, const scene_call *c)
{
    rast_camera *cam = ((scene_camera_ctx *)c->ctx)->cam;
    return scene_arg_positive(p, &c->st->tok[1], "the aspect", &cam->aspect);
}

/* ---- chapter 3's projections ---- */

/* The statement's four numbers. */
static rast_status scene_four_numbers(scene_parser *p, const scene_call *c, double v[4])
{
    rast_status s = RAST_OK;
    for (int i = 0; i < 4 && s == RAST_OK; i++) {
        s = scene_arg_number(p, &c->st->tok[1 + i], &v[i]);
    }
    return s;
}

static rast_status scene_camera_plane(scene_parser *p, const scene_call *c)
{
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    rast_status s = scene_four_numbers(p, c, v);
    ((scene_camera_ctx *)c->ctx)->cam->plane = (rast_plane){v[0], v[1], v[2], v[3]};
    return s;
}

static rast_status scene_camera_orthographic(scene_parser *p, const scene_call *c)
{
    (void)p;
    ((scene_camera_ctx *)c->ctx)->cam->projection = RAST_PROJECT_ORTHOGRAPHIC;
    return RAST_OK;
}

static rast_status scene_camera_parallel(scene_parser *p, const scene_call *c)
{
    rast_camera *cam = ((scene_camera_ctx *)c->ctx)->cam;
    cam->projection = RAST_PROJECT_PARALLEL;
    return scene_arg_vec3(p, &c->st->tok[1], &cam->direction);
}

/* oblique cavalier|cabinet [DEG]: the receding lengths (1 or 1/2) and
 * their angle, kept until the plane is known (camera_check.c). */
static rast_status scene_camera_oblique(scene_parser *p, const scene_call *c)
{
    static const char *const styles[] = {"cavalier", "cabinet", NULL};
    scene_camera_ctx *ctx = c->ctx;
    int style = 0;
    rast_status s = scene_arg_choice(p, &c->st->tok[1], styles, "the oblique projection", &style);
    ctx->oblique_length = (style == 1) ? 0.5 : 1.0;
    ctx->oblique_deg = 45.0;
    if (s == RAST_OK && c->argc == 2) {
        s = scene_arg_angle(p, &c->st->tok[2], &ctx->oblique_deg);
    }
    ctx->cam->projection = RAST_PROJECT_PARALLEL;
    return s;
}

static rast_status scene_camera_centre(scene_parser *p, const scene_call *c)
{
    rast_camera *cam = ((scene_camera_ctx *)c->ctx)->cam;
    cam->projection = RAST_PROJECT_PERSPECTIVE;
    return scene_arg_vec3(p, &c->st->tok[1], &cam->centre);
}

static rast_status scene_camera_window(scene_parser *p, const scene_call *c)
{
    return scene_four_numbers(p, c, ((scene_camera_ctx *)c->ctx)->cam->window);
}

/* ---- chapter 1's 2D viewing ---- */

/* `... circle CX CY R` (tutorial 6): a centre and a positive radius whose
 * bounding square is a true square of finite size. */
static bool scene_is_circle(const scene_call *c)
{
    return c->argc == 4 && scene_tok_is(&c->st->tok[1], "circle");
}

static rast_status scene_circle_args(scene_parser *p, const scene_call *c, rast_circle2 *out)
{
    double v[2] = {0.0, 0.0}, r = 0.0;
    rast_status s = scene_arg_number(p, &c->st->tok[2], &v[0]);
    if (s == RAST_OK) {
        s = scene_arg_number(p, &c->st->tok[3], &v[1]);
    }
    if (s == RAST_OK) {
        s = scene_arg_positive(p, &c->st->tok[4], "the radius of a circle", &r);
    }
    *out = rast_circle2_make(v[0], v[1], r);
    rast_rect2 b = rast_circle2_bounding_square(*out);
    if (s == RAST_OK &&
        !(isfinite(b.xmin) && isfinite(b.ymin) && isfinite(b.xmax) && isfinite(b.ymax))) {
        s = scene_fail_tok(p, &c->st->tok[4], RAST_EINVAL,
                           "the circle's bounding square (CX - R, CY - R) to (CX + R, CY + R) "
                           "overflows: a radius of %g is too large about (%g, %g)",
                           r, v[0], v[1]);
    } else if (s == RAST_OK && !rast_rect2_is_valid(b)) {
        s = scene_fail_tok(p, &c->st->tok[4], RAST_EINVAL,
                           "the circle's bounding square has no size: a radius of %g is too "
                           "small to tell CX - R from CX + R (or CY - R from CY + R) about "
                           "(%g, %g)",
                           r, v[0], v[1]);
    }
    return s;
}

/* window2d XMIN YMIN XMAX YMAX, window2d AX AY BX BY CX CY DX DY (a
 * rectangle at any angle, corners in order round it), or window2d circle
 * CX CY R (tutorial 6: the bounding square is the window of T_w . S . T_v). */
static rast_status scene_camera_window2d(scene_parser *p, const scene_call *c)
{
    rast_camera *cam = ((scene_camera_ctx *)c->ctx)->cam;
    rast_window2d *w = &cam->view2d;
    cam->projection = RAST_PROJECT_WINDOW2D;
    if (scene_is_circle(c)) {
        w->circular = true;
        rast_status s = scene_circle_args(p, c, &w->circle_window);
        w->window = rast_circle2_bounding_square(w->circle_window);
        return s;
    }
    double v[8] = {0};
    if (c->argc != 4 && c->argc != 8) {
        return scene_fail_tok(p, &c->st->tok[c->argc < 4 ? 0 : 5], RAST_EPARSE,
                              "'window2d' takes XMIN YMIN XMAX YMAX, the four corners "
                              "AX AY BX BY CX CY DX DY, or circle CX CY R: 4 or 8 numbers, or "
                              "'circle' and 3, and this one has %zu arguments",
                              c->argc);
    }
    rast_status s = RAST_OK;
    for (size_t i = 0; i < c->argc && s == RAST_OK; i++) {
        s = scene_arg_number(p, &c->st->tok[1 + i], &v[i]);
    }
    w->rotated = c->argc == 8;
    if (w->rotated) {
        for (int k = 0; k < 4; k++) {
            w->corner[k] = rast_vec2_make(v[2 * k], v[2 * k + 1]);
        }
    } else {
        w->window = rast_rect2_make(v[0], v[1], v[2], v[3]);
    }
    return s;
}

/* viewport2d XMIN YMIN XMAX YMAX, or viewport2d circle CX CY R (the
 * bounding square is the viewport; camera_check.c pairs it with a
 * circular window). */
static rast_status scene_camera_viewport2d(scene_parser *p, const scene_call *c)
{
    scene_camera_ctx *ctx = c->ctx;
    rast_window2d *w = &ctx->cam->view2d;
    if (scene_is_circle(c)) {
        ctx->viewport2d_circle = true;
        rast_status s = scene_circle_args(p, c, &w->circle_viewport);
        w->viewport = rast_circle2_bounding_square(w->circle_viewport);
        return s;
    }
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    rast_status s = scene_four_numbers(p, c, v);
    w->viewport = rast_rect2_make(v[0], v[1], v[2], v[3]);
    return s;
}

/* subviewport [ALIGNX ALIGNY]: keep the window's aspect (§1.3), at the
 * lower left unless told. */
static rast_status scene_camera_subviewport(scene_parser *p, const scene_call *c)
{
    rast_window2d *w = &((scene_camera_ctx *)c->ctx)->cam->view2d;
    w->subviewport = true;
    w->align_x = w->align_y = RAST_ALIGN_LOW;
    if (c->argc == 1) {
        return scene_fail_tok(p, &c->st->tok[1], RAST_EPARSE,
                              "'subviewport' takes no numbers, or ALIGNX ALIGNY (each 0 to 1)");
    }
    rast_status s = RAST_OK;
    double *a[2] = {&w->align_x, &w->align_y};
    for (size_t i = 0; i < c->argc && s == RAST_OK; i++) {
        s = scene_arg_number(p, &c->st->tok[1 + i], a[i]);
        if (s == RAST_OK && !(*a[i] >= 0.0 && *a[i] <= 1.0)) {
            s = scene_fail_tok(p, &c->st->tok[1 + i], RAST_EINVAL,
                               "a subviewport's alignment lies from 0 (low) to 1 (high)");
        }
    }
    return s;
}

static const scene_statement camera_rows[] = {
    [CAM_EYE] = {"eye", 3, 3, SCENE_LINE, "eye X Y Z", scene_camera_eye, true, NULL, {0}, 0, NULL},
    [CAM_AT] = {"at", 3, 3, SCENE_LINE, "at X Y Z", scene_camera_at, true, NULL, {0}, 0, NULL},
    [CAM_UP] = {"up", 3, 3, SCENE_LINE, "up X Y Z", scene_camera_up, true, NULL, {0}, 0, NULL},
    [CAM_NEAR] = {"near", 1, 1, SCENE_LINE, "near N", scene_camera_near, true, NULL, {0}, 0, NULL},
    [CAM_FAR] = {"far", 1, 1, SCENE_LINE, "far F", scene_camera_far, true, NULL, {0}, 0, NULL},
    [CAM_FOV] =
        {"fov", 1, 1, SCENE_LINE, "fov DEGREES", scene_camera_fov, true, NULL, {0}, 0, NULL},
    [CAM_ASPECT] =
        {"aspect", 1, 1, SCENE_LINE, "aspect A", scene_camera_aspect, true, NULL, {0}, 0, NULL},
    [CAM_VIEW] =
        {"view", 0, 0, SCENE_BLOCK, "view {", scene_camera_view, false, NULL, {0}, 0, NULL},
    [CAM_PLACEMENT] = {"placement",
                       0,
                       0,
                       SCENE_BLOCK,
                       "placement {",
                       scene_camera_view,
                       false,
                       NULL,
                       {0},
                       0,
                       NULL},
    [CAM_PLANE] =
        {"plane", 4, 4, SCENE_LINE, "plane A B C D", scene_camera_plane, true, NULL, {0}, 0, NULL},
    [CAM_ORTHOGRAPHIC] = {"orthographic",
                          0,
                          0,
                          SCENE_LINE,
                          "orthographic",
                          scene_camera_orthographic,
                          true,
                          NULL,
                          {0},
                          0,
                          NULL},
    [CAM_PARALLEL] = {"parallel",
                      3,
                      3,
                      SCENE_LINE,
                      "parallel VX VY VZ",
                      scene_camera_parallel,
                      true,
                      NULL,
                      {0},
                      0,
                      NULL},
    [CAM_OBLIQUE] = {"oblique",
                     1,
                     2,
                     SCENE_LINE,
                     "oblique cavalier|cabinet [DEG]",
                     scene_camera_oblique,
                     true,
                     NULL,
                     {0},
                     0,
                     NULL},
    [CAM_CENTRE] =
        {"centre", 3, 3, SCENE_LINE, "centre X Y Z", scene_camera_centre, true, NULL, {0}, 0, NULL},
    [CAM_WINDOW] = {"window",
                    4,
                    4,
                    SCENE_LINE,
                    "window XMIN YMIN XMAX YMAX",
                    scene_camera_window,
                    true,
                    NULL,
                    {0},
                    0,
                    NULL},
    [CAM_WINDOW2D] = {"window2d",
                      4,
                      8,
                      SCENE_LINE,
                      "window2d XMIN YMIN XMAX YMAX | window2d AX AY BX BY CX CY DX DY | "
                      "window2d circle CX CY R",
                      scene_camera_window2d,
                      true,
                      NULL,
                      {0},
                      0,
                      NULL},
    [CAM_VIEWPORT2D] = {"viewport2d",
                        4,
                        4,
                        SCENE_LINE,
                        "viewport2d XMIN YMIN XMAX YMAX | viewport2d circle CX CY R",
                        scene_camera_viewport2d,
                        true,
                        NULL,
                        {0},
                        0,
                        NULL},
    [CAM_SUBVIEWPORT] = {"subviewport",
                         0,
                         2,
                         SCENE_LINE,
                         "subviewport [ALIGNX ALIGNY]",
                         scene_camera_subviewport,
                         true,
                         NULL,
                         {0},
                         0,
                         NULL},
};
const scene_table scene_camera_table =
    SCENE_TABLE("In the camera block", "in the camera block", camera_rows);
_Static_assert(sizeof camera_rows / sizeof camera_rows[0] == CAM_ROWS, "a row for each CAM_");

/* Each setting at most once. */
static rast_status scene_camera_before(scene_parser *p, const scene_call *call)
{
    scene_camera_ctx *c = call->ctx;
    return scene_given_once(p, call, &scene_camera_table, c->seen, "");
}

/* A transform directly in the camera block: say which block it needs. */
static rast_status scene_camera_misplaced(scene_parser *p, const scene_call *c)
{
    const scene_token *w = &c->st->tok[0];
    if (scene_table_find(&scene_transform_table, w) == NULL) {
        return RAST_OK;
    }
    return scene_fail_tok(p, w, RAST_EPARSE,
                          "'%.*s' cannot appear directly in the camera block: a camera transform "
                          "goes in a 'view { }' block (world to eye) or a 'placement { }' block "
                          "(where the camera stands)",
                          SCENE_TOK_ARGS(w));
}

static const scene_block scene_camera_block = {
    "camera", "in the camera block", "the camera block",     {&scene_camera_table, NULL},
    NULL,     scene_camera_before,   scene_camera_misplaced,
};

rast_status scene_parse_camera(scene_parser *p, const scene_call *call)
{
    scene_token open = call->st->tok[0];
    rast_camera *cam = &p->scene->camera;
    cam->loc = scene_loc_of(p, &open);
    /* A look-at camera starts at the origin looking at the origin: give at
     * least one of eye and at. */
    cam->eye = rast_vec3_make(0, 0, 0);
    cam->at = rast_vec3_make(0, 0, 0);
    cam->up = rast_vec3_make(0, 1, 0);
    scene_camera_ctx c;
    memset(&c, 0, sizeof c);
    c.cam = cam;
    rast_status s = scene_parse_block(p, call->lx, &open, &scene_camera_block, &c);
    free(c.list);
    if (s != RAST_OK) {
        return s;
    }
    cam->has_look_at =
        c.seen[CAM_EYE].line != 0 || c.seen[CAM_AT].line != 0 || c.seen[CAM_UP].line != 0;
    if (!cam->has_look_at) {
        cam->at = rast_vec3_make(0, 0, -1); /* the eye frame itself: looking down -z */
    }
    return scene_check_camera(p, &c, &open);
}
