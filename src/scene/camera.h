/*
 * scene/camera.h - the camera block's state while it is read (camera.c)
 * and the checks of the whole block once it is (camera_check.c). Not part
 * of the public API.
 */
#ifndef RAST_SCENE_CAMERA_H
#define RAST_SCENE_CAMERA_H

#include "scene/statements.h"

#include <stdbool.h>
#include <stddef.h>

/* The camera table's rows, in order (scene_row_index gives these). */
enum {
    CAM_EYE,
    CAM_AT,
    CAM_UP,
    CAM_NEAR,
    CAM_FAR,
    CAM_FOV,
    CAM_ASPECT,
    CAM_VIEW,
    CAM_PLACEMENT,
    CAM_PLANE,
    CAM_ORTHOGRAPHIC,
    CAM_PARALLEL,
    CAM_OBLIQUE,
    CAM_CENTRE,
    CAM_WINDOW,
    CAM_WINDOW2D,
    CAM_VIEWPORT2D,
    CAM_SUBVIEWPORT,
    CAM_ROWS
};

typedef struct scene_camera_ctx {
    rast_camera *cam;
    scene_token seen[CAM_ROWS];         /* where each setting was given (line 0: not) */
    scene_token near_arg, far_arg;      /* the numbers of near and far */
    double oblique_length, oblique_deg; /* `oblique`: receding length and angle */
    bool is_placement;                  /* inside `placement {` */
    bool viewport2d_circle;             /* `viewport2d circle CX CY R` was given */
    rast_xform *list;                   /* the placement's transforms, as written */
    size_t count, cap;
} scene_camera_ctx;

/* Everything the block must satisfy as a whole: the frustum's near and
 * far, or the projection's plane, direction, centre, window and depth
 * range; the look-at frame. Each error is located at the setting to blame,
 * else at `camera`. */
rast_status scene_check_camera(scene_parser *p, scene_camera_ctx *c, const scene_token *camera);

#endif
