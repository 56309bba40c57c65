/*
 * scene/object.h - an object block being read (object.c gathers its
 * statements) and then built (object_mesh.c makes its mesh, colours it and
 * adds it to the scene). Not part of the public API.
 */
#ifndef RAST_SCENE_OBJECT_H
#define RAST_SCENE_OBJECT_H

#include "scene/statements.h"

#include "rast/scene.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct scene_object_ctx scene_object_ctx;

/* The kinds of object, the argument of `object` (object_mesh.c): each
 * kind's word and how its mesh is made. The kinds made of `vertex` lines
 * say their primitive and how many vertices make one. */
typedef struct scene_kind {
    const char *word;
    rast_status (*mesh)(scene_parser *p, scene_object_ctx *c);
    bool takes_path; /* `object obj "PATH"` */
    rast_primitive primitive;
    size_t per;
    int dims; /* 2: a 2D kind of chapter 1, `vertex X Y` at z = 0 */
} scene_kind;
extern const scene_kind scene_kinds[];
extern const size_t scene_kind_count;

/* Room for where each object statement was given. */
#define SCENE_OBJECT_ROWS_MAX 16

typedef enum { COLOR_NONE, COLOR_SOLID, COLOR_POSITION, COLOR_DIRECTION } scene_color_mode;

typedef struct scene_vertex {
    rast_vec3 p;
    rast_color c;
    bool has_color;
} scene_vertex;

struct scene_object_ctx {
    const scene_kind *kind;
    scene_token at; /* the `object` word */
    char *path;     /* an OBJ file, as written */
    /* While an OBJ file is read: its parts, each to become an object of
     * its own once the object is coloured (scene_object_build). */
    struct scene_obj *extra;
    /* An OBJ part's normals from the file, one per index of the mesh
     * (scene_obj_part), or NULL. */
    rast_vec3 *corner_normals;
    rast_xform *xforms;
    size_t xform_count, xform_cap;
    scene_token seen[SCENE_OBJECT_ROWS_MAX]; /* where each statement was given (line 0: not) */
    scene_color_mode mode;
    rast_color color;
    rast_color *colors; /* `colors` */
    size_t color_count, color_cap;
    scene_token colors_at; /* line 0: no `colors` */
    scene_vertex *verts;   /* `vertex` lines */
    size_t vert_count, vert_cap;
    double radius, size, length;
    long slices, stacks, divisions;
    bool material_given; /* a `material` block: it wins over an MTL file's */
    rast_object obj;     /* what is being built */
};

/* Make the object's mesh, colour it, and add it to the scene (which then
 * owns the mesh and the transforms). */
rast_status scene_object_build(scene_parser *p, scene_object_ctx *c);

#endif
