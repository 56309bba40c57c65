/*
 * scene/mtl.h - Wavefront MTL files, the materials an OBJ file's `mtllib`
 * names and its `usemtl` picks (mtl.c).
 *
 * Read: `newmtl NAME`, then for that material `Ka R G B` (ambient), `Kd R G B`
 * (diffuse), `Ks R G B` (specular), `Ns S` (the specular exponent, 0 to
 * 1000 in MTL, clamped to OpenGL's 128) and `d D` (opacity, 0 to 1, kept as
 * the diffuse colour's alpha). Every other statement (illum, Ni, Tr, Ke,
 * map_Kd, ...) is skipped with a warning, once for each word and file; so
 * are the forms rast does not read (`Ka spectral ...`, `d -halo ...`).
 * What a material does not give is OpenGL's default material's. Not part of
 * the public API.
 */
#ifndef RAST_SCENE_MTL_H
#define RAST_SCENE_MTL_H

#include "scene/context.h"

#include "rast/scene.h"

typedef struct scene_mtl {
    char *name;
    rast_material m;
} scene_mtl;

/* An MTL file that was read, for the scene's list of inputs. */
typedef struct scene_mtl_input {
    char *path;
    scene_file_id id;
} scene_mtl_input;

typedef struct scene_mtl_list {
    scene_mtl *items;
    size_t count, cap;
    scene_mtl_input *inputs;
    size_t input_count, input_cap;
} scene_mtl_list;

/* Read the MTL file `path` (as the OBJ file `obj` names it on line
 * line, column col) into list, and add it to list->inputs. A file that cannot be read is a warning
 * at that place, not an error; a malformed statement is an error located in the MTL file. */
rast_status scene_mtl_read(scene_mtl_list *list, const char *path, const scene_file *obj, int line,
                           int col, scene_mem *mem, scene_warnings *warn, rast_error *err);
/* The material called name[0..n), or NULL. */
const scene_mtl *scene_mtl_find(const scene_mtl_list *list, const char *name, size_t n);
void scene_mtl_free(scene_mtl_list *list);

#endif
