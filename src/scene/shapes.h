/*
 * scene/shapes.h - the built-in objects as meshes (object coordinates).
 *
 *   cube     the notes' unit cube A..H (§3.2.1 example 1): A(0,0,0) B(1,0,0)
 *            C(1,1,0) D(0,1,0) E(0,1,1) F(0,0,1) G(1,0,1) H(1,1,1); 8
 *            vertices in that order, 12 triangles
 *   pyramid  the notes' pyramid OBCD (§2.6): O(0,0,0) B(1,0,0) C(0,1,0)
 *            D(0,0,1); 4 vertices, 4 triangles
 *   quad     the unit square (0,0,0) (1,0,0) (1,1,0) (0,1,0) facing +z; 2
 *            triangles
 *   sphere   a UV sphere about the origin, poles on the y axis: one vertex
 *            per pole and `slices` per ring, stacks - 1 rings; the caps are
 *            single triangles, so no triangle is degenerate
 *   grid     a square floor of side `size` in the plane y = 0, centred on
 *            the origin and facing +y, divided into divisions x divisions
 *            squares of two triangles
 *   axes     (shapes_guides.c) the x, y and z axes from the origin to
 *            `length`, red, green and blue, each with an arrow head of four
 *            strokes; lines
 *   gridlines (shapes_guides.c) the lines of a grid: the same square as
 *            `grid`, its divisions + 1 lines each way; lines
 *
 * Every triangle is counter-clockwise seen from outside (from its front).
 * Colours start white. Not part of the public API.
 */
#ifndef RAST_SCENE_SHAPES_H
#define RAST_SCENE_SHAPES_H

#include "scene/context.h"

#include "rast/scene.h"

/* A mesh with room for nv vertices (all white) and ni indices. */
rast_status scene_mesh_alloc(scene_mem *mem, rast_primitive prim, size_t nv, size_t ni,
                             rast_mesh *out);
void scene_mesh_free(rast_mesh *mesh);

rast_status scene_shape_cube(scene_mem *mem, rast_mesh *out);
rast_status scene_shape_pyramid(scene_mem *mem, rast_mesh *out);
rast_status scene_shape_quad(scene_mem *mem, rast_mesh *out);

/* Vertex and index counts of a sphere or grid, before making one. */
void scene_sphere_size(long slices, long stacks, size_t *vertices, size_t *indices);
void scene_grid_size(long divisions, size_t *vertices, size_t *indices);

/* RAST_EINVAL unless radius > 0, 3 <= slices and 2 <= stacks (both at most
 * RAST_SCENE_MAX_SUBDIVISIONS). */
rast_status scene_shape_sphere(scene_mem *mem, double radius, long slices, long stacks,
                               rast_mesh *out);
/* Whether size > 0 (finite) and 1 <= divisions <= RAST_SCENE_MAX_SUBDIVISIONS. */
bool scene_grid_args_ok(double size, long divisions);
/* RAST_EINVAL unless scene_grid_args_ok. */
rast_status scene_shape_grid(scene_mem *mem, double size, long divisions, rast_mesh *out);

/* Each axis is a shaft and four arrow strokes: 5 lines, 10 vertices. */
#define SCENE_AXES_VERTICES 30
void scene_axes_size(size_t *vertices, size_t *indices);
void scene_gridlines_size(long divisions, size_t *vertices, size_t *indices);
/* RAST_EINVAL unless length > 0 and finite. */
rast_status scene_shape_axes(scene_mem *mem, double length, rast_mesh *out);
/* RAST_EINVAL as for scene_shape_grid. */
rast_status scene_shape_gridlines(scene_mem *mem, double size, long divisions, rast_mesh *out);

#endif
