/*
 * scene/object.h - an object block being read (object.c gathers its
 * statements) and then built (object_mesh.c makes its mesh, colours it and
 * adds it to the scene). Not part of the public API.
 */
#ifndef RAST_SCENE_OBJECT_H
#define RAST_SCENE_OBJECT_H

#include "scene/parser.h"

#include "rast/scene.h"

#include <stdbool.h>
#include <stddef.h>

enum { K_CUBE, K_PYRAMID, K_QUAD, K_SPHERE, K_GRID, K_TRIANGLES, K_LINES, K_POINTS, K_OBJ };
/* The kinds' names, in the order of the K_ values, NULL-terminated. */
extern const char *const scene_kind_words[];

/* Statements given at most once per object. */
enum {
    P_COLOR,
    P_COLORS,
    P_SHADING,
    P_CULL,
    P_DEPTH,
    P_RADIUS,
    P_SLICES,
    P_STACKS,
    P_SIZE,
    P_DIVISIONS,
    P_COUNT
};

typedef enum { COLOR_NONE, COLOR_SOLID, COLOR_POSITION, COLOR_DIRECTION } scene_color_mode;

typedef struct scene_vertex {
    rast_vec3 p;
    rast_color c;
    bool has_color;
} scene_vertex;

typedef struct scene_object_ctx {
    int kind;
    scene_token at; /* the `object` word */
    char *path;     /* an OBJ file, as written */
    rast_xform *xforms;
    size_t xform_count, xform_cap;
    int seen[P_COUNT]; /* line where each was given, 0: not */
    scene_color_mode mode;
    rast_color color;
    rast_color *colors; /* `colors` */
    size_t color_count, color_cap;
    scene_token colors_at;
    scene_vertex *verts; /* `vertex` lines */
    size_t vert_count, vert_cap;
    double radius, size;
    long slices, stacks, divisions;
    rast_object obj; /* what is being built */
} scene_object_ctx;

/* Make the object's mesh, colour it, and add it to the scene (which then
 * owns the mesh and the transforms). */
rast_status scene_object_build(scene_parser *p, scene_object_ctx *c);

#endif
