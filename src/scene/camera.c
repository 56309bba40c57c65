/*
 * The camera block (scene/parser.h): a look-at frame (eye, at, up), explicit
 * view transforms (world -> eye, in order), a placement (eye -> world, which
 * the parser undoes into view transforms), and the notes' standard frustum
 * (§3.2.4) between z = -near and z = -far, with an optional field of view.
 */
#include "scene/parser.h"

#include "rast/transform.h"

#include <stdlib.h>
#include <string.h>

enum { CAM_EYE, CAM_AT, CAM_UP, CAM_NEAR, CAM_FAR, CAM_FOV, CAM_ASPECT, CAM_SETTINGS };

static const char *const camera_settings[] = {"eye", "at",  "up",     "near",
                                              "far", "fov", "aspect", NULL};

typedef struct scene_camera_ctx {
    rast_camera *cam;
    scene_token seen[CAM_SETTINGS]; /* where each was given (line 0: not) */
    bool is_placement;              /* inside `placement {` */
    rast_xform *list;               /* the placement's transforms, as written */
    size_t count, cap;
} scene_camera_ctx;

/* view { ... }: each transform goes straight onto the camera's view list. */
static rast_status scene_view_stmt(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                   size_t argc, bool opens, void *vctx)
{
    (void)lx;
    scene_camera_ctx *c = vctx;
    const scene_token *w = &st->tok[0];
    if (!scene_is_xform_word(w)) {
        return scene_misplaced(p, w, c->is_placement ? "in a placement block" : "in a view block");
    }
    rast_status s = scene_check_opens(p, st, opens, false);
    rast_xform xf;
    if (s == RAST_OK) {
        s = scene_parse_xform(p, st, argc, &xf);
    }
    if (s != RAST_OK) {
        return s;
    }
    if (c->is_placement) {
        return scene_xform_push(p, w, &c->list, &c->count, &c->cap, &xf);
    }
    return scene_xform_push(p, w, &c->cam->view, &c->cam->view_count, &p->view_cap, &xf);
}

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

static rast_status scene_camera_block(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                      size_t argc, bool opens, scene_camera_ctx *c)
{
    rast_status s = scene_check_opens(p, st, opens, true);
    if (s == RAST_OK) {
        s = scene_arg_count(p, st, argc, 0, 0, c->is_placement ? "placement {" : "view {");
    }
    if (s != RAST_OK) {
        return s;
    }
    scene_token open = st->tok[0];
    c->count = 0;
    s = scene_parse_block(p, lx, &open, c->is_placement ? "placement" : "view", scene_view_stmt, c);
    if (s == RAST_OK && c->is_placement) {
        s = scene_undo_placement(p, c);
    }
    free(c->list);
    c->list = NULL;
    c->count = c->cap = 0;
    c->is_placement = false;
    return s;
}

static rast_status scene_camera_setting(scene_parser *p, const scene_stmt *st, size_t argc,
                                        int which, scene_camera_ctx *c)
{
    static const char *const usage[] = {"eye X Y Z", "at X Y Z",    "up X Y Z", "near N",
                                        "far F",     "fov DEGREES", "aspect A"};
    const scene_token *w = &st->tok[0];
    if (c->seen[which].line != 0) {
        return scene_fail_tok(p, w, RAST_EPARSE, "'%.*s' is given twice (first at line %d)",
                              SCENE_TOK_ARGS(w), c->seen[which].line);
    }
    c->seen[which] = *w;
    size_t n = (which <= CAM_UP) ? 3 : 1;
    rast_status s = scene_arg_count(p, st, argc, n, n, usage[which]);
    if (s != RAST_OK) {
        return s;
    }
    rast_camera *cam = c->cam;
    const scene_token *a = &st->tok[1];
    switch (which) {
    case CAM_EYE:
        return scene_arg_vec3(p, a, &cam->eye);
    case CAM_AT:
        return scene_arg_vec3(p, a, &cam->at);
    case CAM_UP:
        return scene_arg_vec3(p, a, &cam->up);
    case CAM_NEAR:
        return scene_arg_positive(p, a, "near", &cam->near_plane);
    case CAM_FAR:
        return scene_arg_positive(p, a, "far", &cam->far_plane);
    case CAM_FOV:
        s = scene_arg_angle(p, a, &cam->fov_deg);
        if (s == RAST_OK && !(cam->fov_deg > 0 && cam->fov_deg < 180)) {
            s = scene_fail_tok(p, a, RAST_EINVAL,
                               "the field of view must lie strictly between 0 and 180 degrees");
        }
        return s;
    default:
        return scene_arg_positive(p, a, "the aspect", &cam->aspect);
    }
}

static rast_status scene_camera_stmt(scene_parser *p, scene_lexer *lx, const scene_stmt *st,
                                     size_t argc, bool opens, void *vctx)
{
    scene_camera_ctx *c = vctx;
    const scene_token *w = &st->tok[0];
    if (scene_tok_is(w, "view") || scene_tok_is(w, "placement")) {
        c->is_placement = scene_tok_is(w, "placement");
        return scene_camera_block(p, lx, st, argc, opens, c);
    }
    for (int i = 0; camera_settings[i] != NULL; i++) {
        if (scene_tok_is(w, camera_settings[i])) {
            rast_status s = scene_check_opens(p, st, opens, false);
            return (s != RAST_OK) ? s : scene_camera_setting(p, st, argc, i, c);
        }
    }
    if (scene_is_xform_word(w)) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "a camera transform goes in a 'view { }' block (world to eye) or "
                              "a 'placement { }' block (where the camera stands)");
    }
    return scene_misplaced(p, w, "in the camera block");
}

/* The token to blame for a bad setting: where it was given, else the
 * camera statement. */
static const scene_token *scene_blame(const scene_camera_ctx *c, int which,
                                      const scene_token *camera)
{
    return (c->seen[which].line != 0) ? &c->seen[which] : camera;
}

/* The frustum and the look-at frame, once the whole block is read. */
static rast_status scene_check_camera(scene_parser *p, const scene_camera_ctx *c,
                                      const scene_token *camera)
{
    const rast_camera *cam = c->cam;
    if (!(cam->far_plane > cam->near_plane)) {
        const scene_token *t =
            (c->seen[CAM_FAR].line != 0) ? &c->seen[CAM_FAR] : scene_blame(c, CAM_NEAR, camera);
        return scene_fail_tok(p, t, RAST_EINVAL, "far (%g) must be greater than near (%g)",
                              cam->far_plane, cam->near_plane);
    }
    if (c->seen[CAM_ASPECT].line != 0 && c->seen[CAM_FOV].line == 0) {
        return scene_fail_tok(p, &c->seen[CAM_ASPECT], RAST_EINVAL,
                              "'aspect' needs 'fov' (the standard frustum has aspect 1)");
    }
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

rast_status scene_parse_camera(scene_parser *p, scene_lexer *lx, const scene_stmt *st, size_t argc,
                               bool opens)
{
    (void)opens;
    rast_status s = scene_arg_count(p, st, argc, 0, 0, "camera {");
    if (s != RAST_OK) {
        return s;
    }
    scene_token open = st->tok[0];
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
    s = scene_parse_block(p, lx, &open, "camera", scene_camera_stmt, &c);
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
