/* Warnings that teach: an object that draws nothing, or a picture of the
 * background only, said on stderr with the reason in the notes' terms
 * (the clipped volume -w <= x, y, z <= w of §3.2.4, with the notes' N) and
 * what to change. The render still succeeds. */
#include "cli.h"

#include <inttypes.h>

typedef struct reason {
    const char *why, *change;
} reason;

/* Why the outside primitives are outside, by the plane the most of them
 * lie beyond (rast_object_outcome.outside's order). */
static const reason beyond_plane[6] = {
    {"it lies outside the right plane of the view volume (x > w)",
     "move it left, or widen the camera's fov"},
    {"it lies outside the left plane of the view volume (x < -w)",
     "move it right, or widen the camera's fov"},
    {"it lies outside the top plane of the view volume (y > w)",
     "move it down, or widen the camera's fov"},
    {"it lies outside the bottom plane of the view volume (y < -w)",
     "move it up, or widen the camera's fov"},
    {"it lies beyond the far plane z = -f", "raise the camera's far, or bring it nearer"},
    {"it lies between the eye and the near plane z = -n",
     "lower the camera's near, or move it away from the eye"},
};

/* The same for a camera of chapter 3, whose volume is its window swept
 * along the projectors between near and far (docs/pipeline.md). */
static const reason beyond_window[6] = {
    {"it lies beyond the right edge of the camera's window (x > w)",
     "move it left, or widen the camera's window"},
    {"it lies beyond the left edge of the camera's window (x < -w)",
     "move it right, or widen the camera's window"},
    {"it lies beyond the top edge of the camera's window (y > w)",
     "move it down, or widen the camera's window"},
    {"it lies beyond the bottom edge of the camera's window (y < -w)",
     "move it up, or widen the camera's window"},
    {"it lies farther than the camera's far", "raise the camera's far, or bring it nearer"},
    {"it lies nearer than the camera's near", "lower the camera's near, or move it away"},
};

static reason why_nothing(const rast_camera *cam, const rast_object_outcome *o)
{
    uint64_t outside = 0;
    int most = 0;
    for (int p = 0; p < 6; p++) {
        outside += o->outside[p];
        most = o->outside[p] > o->outside[most] ? p : most;
    }
    bool notes_camera = cam->projection != RAST_PROJECT_FRUSTUM;
    if (o->behind_eye && notes_camera) {
        return (reason){"it lies behind the centre of projection (w <= 0 at every vertex)",
                        "move it to the view plane's side of the centre"};
    }
    if (o->behind_eye) {
        return (reason){"it lies behind the eye (w <= 0 at every vertex)",
                        "turn the camera towards it ('at' in the camera block) or move it "
                        "in front of the eye"};
    }
    if (outside == o->primitives) {
        return notes_camera ? beyond_window[most] : beyond_plane[most];
    }
    if (o->culled == o->primitives) {
        return (reason){"every triangle is culled as a back face (clockwise in window "
                        "coordinates)",
                        "give it 'cull none', or reverse the order of its vertices"};
    }
    if (o->empty == o->primitives) {
        return (reason){"every triangle has no area once snapped to 1/256 pixel",
                        "make it larger, or bring it nearer"};
    }
    return (reason){"its primitives lie outside the view volume, are culled or have no area",
                    "run with --trace to see each one"};
}

void cli_warn_nothing_drawn(FILE *out, const rast_scene *scene, const rast_object_outcome *o,
                            const rast_render_stats *s)
{
    for (size_t i = 0; i < scene->object_count; i++) {
        const rast_object *obj = &scene->objects[i];
        if (o[i].primitives == 0 || o[i].drawn > 0) {
            continue;
        }
        reason r = why_nothing(&scene->camera, &o[i]);
        if (obj->loc.file != NULL) {
            fprintf(out, "%s:%d:%d: ", obj->loc.file, obj->loc.line, obj->loc.col);
        } else {
            fprintf(out, "rast: ");
        }
        fprintf(out, "warning: object %zu (%.16s) draws nothing: %s; %s\n", i, obj->kind, r.why,
                r.change);
    }
    if (scene->object_count > 0 && s->pixels_written == 0) {
        fprintf(out, "rast: warning: no pixel was drawn: the picture is the background alone\n");
    }
}
