/* The scene model's defaults and its release (rast/scene.h). */
#include "rast/scene.h"

#include <stdlib.h>
#include <string.h>

rast_viewport rast_viewport_default(int width, int height)
{
    /* The whole image, centred, with the 24-bit depth range ZR = 2^24 - 1
     * (notes §3.2.4's T). */
    rast_viewport v = {width / 2.0, height / 2.0, (double)width, (double)height, 16777215.0};
    return v;
}

void rast_scene_init(rast_scene *scene)
{
    memset(scene, 0, sizeof *scene);
    scene->width = 512;
    scene->height = 512;
    scene->background = (rast_color){0, 0, 0, 1};
    rast_camera *cam = &scene->camera;
    cam->eye = rast_vec3_make(0, 0, 0);
    cam->at = rast_vec3_make(0, 0, -1);
    cam->up = rast_vec3_make(0, 1, 0);
    cam->near_plane = 1.0;
    cam->far_plane = 10.0;
    cam->projection = RAST_PROJECT_FRUSTUM;
    cam->plane = (rast_plane){0.0, 0.0, 1.0, 0.0};
    cam->window[0] = cam->window[1] = -1.0;
    cam->window[2] = cam->window[3] = 1.0;
    cam->view2d.viewport = rast_rect2_unit();
    scene->viewport = rast_viewport_default(scene->width, scene->height);
    scene->lighting.ambient = (rast_color){0.2, 0.2, 0.2, 1.0};
}

rast_material rast_material_default(void)
{
    rast_material m = {
        {0.2, 0.2, 0.2, 1.0}, {0.8, 0.8, 0.8, 1.0}, {0, 0, 0, 1.0}, {0, 0, 0, 1.0}, 0.0};
    return m;
}

rast_light rast_light_default(void)
{
    rast_light l;
    memset(&l, 0, sizeof l);
    l.kind = RAST_LIGHT_DIRECTIONAL;
    l.v = rast_vec3_make(0, 0, 1);
    l.ambient = (rast_color){0, 0, 0, 1};
    l.diffuse = (rast_color){1, 1, 1, 1};
    l.specular = (rast_color){1, 1, 1, 1};
    l.constant = 1.0;
    return l;
}

void rast_scene_free(rast_scene *scene)
{
    if (scene == NULL) {
        return;
    }
    for (size_t i = 0; i < scene->object_count; i++) {
        rast_object *o = &scene->objects[i];
        free(o->mesh.positions);
        free(o->mesh.colors);
        free(o->mesh.indices);
        free(o->mesh.normals);
        free(o->xforms);
    }
    free(scene->objects);
    free(scene->labels);
    free(scene->camera.view);
    for (size_t i = 0; i < scene->file_count; i++) {
        free(scene->files[i]);
    }
    free(scene->files);
    free(scene->inputs);
    for (size_t i = 0; i < scene->warning_count; i++) {
        free(scene->warnings[i]);
    }
    free(scene->warnings);
    rast_scene_init(scene);
}

void rast_scene_resize(rast_scene *scene, int width, int height)
{
    scene->width = width;
    scene->height = height;
    if (!scene->viewport_given) {
        scene->viewport = rast_viewport_default(width, height);
    }
}
