/* Scenes built in code for the pipeline tests (see scene_build.h). */
#include "scene_build.h"

#include <stdlib.h>
#include <string.h>

void scene_build_init(rast_scene *s, int width, int height)
{
    memset(s, 0, sizeof *s);
    s->width = width;
    s->height = height;
    s->background = (rast_color){0, 0, 0, 1};
    s->camera.near_plane = 1.0;
    s->camera.far_plane = 10.0;
    s->viewport = (rast_viewport){width / 2.0, height / 2.0, width, height, SCENE_BUILD_ZR};
}

static void *copy(const void *src, size_t n, size_t size)
{
    if (src == NULL || n == 0) {
        return NULL;
    }
    void *p = malloc(n * size);
    if (p != NULL) {
        memcpy(p, src, n * size);
    }
    return p;
}

rast_object *scene_build_add(rast_scene *s, rast_primitive primitive, size_t vertex_count,
                             const rast_vec3 *positions, const rast_color *colors,
                             size_t index_count, const uint32_t *indices)
{
    rast_object *objs = realloc(s->objects, (s->object_count + 1) * sizeof *objs);
    if (objs == NULL) {
        return NULL;
    }
    s->objects = objs;
    rast_object *o = &objs[s->object_count++];
    memset(o, 0, sizeof *o);
    strcpy(o->kind, "triangles");
    o->mesh.primitive = primitive;
    o->mesh.vertex_count = vertex_count;
    o->mesh.positions = copy(positions, vertex_count, sizeof *positions);
    o->mesh.colors = copy(colors, vertex_count, sizeof *colors);
    o->mesh.index_count = index_count;
    o->mesh.indices = copy(indices, index_count, sizeof *indices);
    o->shading = RAST_SHADE_SMOOTH;
    o->cull = RAST_CULL_NONE;
    o->depth_test = true;
    return o;
}

void scene_build_xform(rast_object *o, rast_xform xf)
{
    rast_xform *x = realloc(o->xforms, (o->xform_count + 1) * sizeof *x);
    if (x != NULL) {
        o->xforms = x;
        o->xforms[o->xform_count++] = xf;
    }
}

void scene_build_free(rast_scene *s)
{
    for (size_t i = 0; i < s->object_count; i++) {
        free(s->objects[i].mesh.positions);
        free(s->objects[i].mesh.colors);
        free(s->objects[i].mesh.indices);
        free(s->objects[i].xforms);
    }
    free(s->objects);
    free(s->camera.view);
    memset(s, 0, sizeof *s);
}

rast_xform scene_build_translate(double x, double y, double z)
{
    rast_xform xf;
    memset(&xf, 0, sizeof xf);
    xf.kind = RAST_XF_TRANSLATE;
    xf.v = (rast_vec3){x, y, z};
    return xf;
}

rast_xform scene_build_rotate_y(double degrees)
{
    rast_xform xf;
    memset(&xf, 0, sizeof xf);
    xf.kind = RAST_XF_ROTATE_Y;
    xf.angle_deg = degrees;
    return xf;
}

rast_color scene_build_rgb(double r, double g, double b)
{
    return (rast_color){r, g, b, 1.0};
}
