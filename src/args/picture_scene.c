/* The scene of a program that draws one into a PNG (see args/picture.h). */
#include "args/outputs.h"
#include "args/picture.h"

#include <stdio.h>
#include <string.h>

static bool is_dash(const char *path)
{
    return path != NULL && strcmp(path, "-") == 0;
}

/* Whether the outputs differ from the scene's files and from each other;
 * when not, the clash is printed. */
static bool outputs_distinct(const rast_picture_args *pic, const char *name, bool dash_is_stdout,
                             const rast_scene *scene)
{
    rast_output outputs[2] = {
        {"-o", pic->output, dash_is_stdout && is_dash(pic->output)},
        {"--depth-out", pic->depth_out, dash_is_stdout && is_dash(pic->depth_out)}};
    char why[1024];
    if (!rast_outputs_distinct(outputs, 2, scene->inputs, scene->input_count, why, sizeof why)) {
        fprintf(stderr, "%s: error: %s; nothing was written\n", name, why);
        return false;
    }
    return true;
}

rast_status rast_picture_scene_load(const rast_picture_args *pic, const char *name, bool quiet,
                                    bool dash_is_stdout, rast_scene *scene, bool *clash,
                                    rast_error *err)
{
    *clash = false;
    rast_status st = pic->scene == NULL ? rast_scene_load_default(scene, err)
                                        : rast_scene_load_file(pic->scene, scene, err);
    if (st != RAST_OK) {
        return st;
    }
    for (size_t i = 0; !quiet && i < scene->warning_count; i++) {
        fprintf(stderr, "%s\n", scene->warnings[i]);
    }
    if (!outputs_distinct(pic, name, dash_is_stdout, scene)) {
        rast_scene_free(scene);
        *clash = true;
        return RAST_EINVAL;
    }
    if (pic->width > 0) {
        rast_scene_resize(scene, pic->width, pic->height);
    }
    return RAST_OK;
}
