/*
 * The guides a figure is read by (scene/shapes.h): coordinate axes with
 * arrow heads, and a grid of lines. Both are line meshes, so they are drawn,
 * depth-tested, clipped and validated like any `lines` object.
 */
#include "scene/shapes.h"

#include <math.h>

/* Arrow heads reach back this share of the axis, and open this wide. */
#define ARROW_LENGTH 0.08
#define ARROW_WIDTH  0.04

void scene_axes_size(size_t *vertices, size_t *indices)
{
    *vertices = SCENE_AXES_VERTICES;
    *indices = SCENE_AXES_VERTICES;
}

/* Component k of a vector (0: x, 1: y, 2: z) set to value. */
static rast_vec3 with(rast_vec3 v, int k, double value)
{
    if (k == 0) {
        v.x = value;
    } else if (k == 1) {
        v.y = value;
    } else {
        v.z = value;
    }
    return v;
}

rast_status scene_shape_axes(scene_mem *mem, double length, rast_mesh *out)
{
    if (!(length > 0) || !isfinite(length)) {
        return RAST_EINVAL;
    }
    rast_status st =
        scene_mesh_alloc(mem, RAST_LINES, SCENE_AXES_VERTICES, SCENE_AXES_VERTICES, out);
    if (st != RAST_OK) {
        return st;
    }
    const rast_vec3 zero = rast_vec3_make(0, 0, 0);
    size_t n = 0;
    for (int k = 0; k < 3; k++) {
        rast_color c = {k == 0, k == 1, k == 2, 1};
        rast_vec3 tip = with(zero, k, length);
        rast_vec3 back = with(zero, k, length * (1 - ARROW_LENGTH));
        /* The shaft, then four strokes from the tip back to the head's
         * corners, in the two planes that hold the axis. */
        rast_vec3 ends[10] = {zero, tip};
        for (int side = 0; side < 4; side++) {
            int across = (k + 1 + side / 2) % 3;
            double w = (side % 2 == 0 ? 1 : -1) * length * ARROW_WIDTH;
            ends[2 + 2 * side] = tip;
            ends[3 + 2 * side] = with(back, across, w);
        }
        for (size_t i = 0; i < 10; i++, n++) {
            out->positions[n] = ends[i];
            out->colors[n] = c;
            out->indices[n] = (uint32_t)n;
        }
    }
    return RAST_OK;
}

void scene_gridlines_size(long divisions, size_t *vertices, size_t *indices)
{
    size_t lines = 2 * ((size_t)divisions + 1);
    *vertices = 2 * lines;
    *indices = 2 * lines;
}

rast_status scene_shape_gridlines(scene_mem *mem, double size, long divisions, rast_mesh *out)
{
    size_t nv = 0, ni = 0;
    if (scene_grid_args_ok(size, divisions)) {
        scene_gridlines_size(divisions, &nv, &ni);
    }
    rast_status st = (nv == 0) ? RAST_EINVAL : scene_mesh_alloc(mem, RAST_LINES, nv, ni, out);
    if (st != RAST_OK) {
        return st;
    }
    double h = size / 2;
    size_t n = 0;
    /* Lines along z at each x step, then along x at each z step. */
    for (int along = 0; along < 2; along++) {
        for (long i = 0; i <= divisions; i++) {
            double s = size * ((double)i / (double)divisions) - h;
            out->positions[n] = along == 0 ? rast_vec3_make(s, 0, -h) : rast_vec3_make(-h, 0, s);
            out->positions[n + 1] = along == 0 ? rast_vec3_make(s, 0, h) : rast_vec3_make(h, 0, s);
            out->indices[n] = (uint32_t)n;
            out->indices[n + 1] = (uint32_t)(n + 1);
            n += 2;
        }
    }
    return RAST_OK;
}
