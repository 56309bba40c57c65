/*
 * scene/obj.h - Wavefront OBJ meshes.
 *
 * Read: `v x y z [w]` (and the common `v x y z r g b` with vertex colours),
 * `f` with three or more corners, fan-triangulated (v0 v1 v2, v0 v2 v3, ...),
 * each corner in any of the forms v, v/vt, v//vn, v/vt/vn, with indices from
 * 1 or negative (relative: -1 is the latest vertex). A corner may only name
 * a vertex (and texture coordinate and normal) written above it.
 * Accepted and ignored: vn, vt, o, g, s, usemtl, mtllib. Anything else is
 * an error. Lines end in LF or CRLF; the last may have no line end; `#`
 * starts a comment. Not part of the public API.
 */
#ifndef RAST_SCENE_OBJ_H
#define RAST_SCENE_OBJ_H

#include "scene/context.h"

#include "rast/scene.h"

#include <stdbool.h>

/* Parse OBJ text into a triangle mesh (colours white unless every vertex
 * gave one: then *has_colors is true). At most max_vertices vertices and
 * max_indices indices (RAST_ELIMIT beyond). Errors are located in file. */
rast_status scene_obj_parse(const char *text, size_t len, const scene_file *file,
                            size_t max_vertices, size_t max_indices, scene_mem *mem,
                            rast_error *err, rast_mesh *out, bool *has_colors);

#endif
