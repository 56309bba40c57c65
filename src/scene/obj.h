/*
 * scene/obj.h - Wavefront OBJ files, as exporters write them.
 *
 * Drawn:
 * - `v x y z [w]`, and the common `v x y z r g b` with vertex colours;
 * - `f` with three or more corners, cut into triangles as its shape asks
 *   (scene/triangulate.h: a convex face is the fan v0 v1 v2, v0 v2 v3, ...,
 *   any other is ear-clipped in its best-fit plane);
 * - `l` with two or more vertices, a polyline: a line from each vertex to
 *   the next;
 * - `p` with one or more vertices, a point at each.
 * A corner is v, v/vt, v//vn or v/vt/vn, with indices from 1 or negative
 * (relative: -1 is the latest written), naming only what is written above.
 *
 * Read: vn, the normals a face corner v//vn or v/vt/vn names (used when
 * the scene is lit); mtllib FILE..., each an MTL file (scene/mtl.h; one
 * that cannot be read is a warning), and usemtl NAME, the material of the
 * faces after it (an unknown name is a warning): the object takes the first
 * material a face is drawn with, and a face drawn with another is a
 * warning, once. Read and ignored: vt (counted, for the indices), o, g, s. Skipped with one warning
 * per kind and file: the display and render attributes (usemap, maplib, lod, bevel, c_interp,
 * d_interp, shadow_obj, trace_obj, ctech, stech) and the free-form geometry (vp, cstype, deg, bmat,
 * step, curv, curv2, surf, parm, trim, hole, scrv, sp, end, con, mg). Anything else is an error.
 *
 * Text: lines end in LF or CRLF, the last may have no line end, a UTF-8
 * byte-order mark at the start is skipped, `#` starts a comment, and a
 * line whose last character (blanks after it aside) is a backslash, not in
 * a comment, goes on in the next line. Not part of the public API.
 */
#ifndef RAST_SCENE_OBJ_H
#define RAST_SCENE_OBJ_H

#include "scene/context.h"
#include "scene/mtl.h"

#include "rast/scene.h"

#include <stdbool.h>

/* What an OBJ file draws: its faces as triangles, its `l` lines as line
 * segments and its `p` points, each kind a mesh of its own (indexed by
 * rast_primitive) over its own copy of all the file's vertices. A kind the
 * file lacks is an empty mesh (no arrays, index_count 0). */
typedef struct scene_obj {
    rast_mesh part[3];
    bool has_colors; /* every vertex gave a colour; else all are white */
    /* The faces' normals from `vn`: one per index of part[RAST_TRIANGLES]
     * (x NaN where the corner named none), or NULL when no corner named
     * one. */
    rast_vec3 *corner_normals;
    /* The material of the faces (scene/mtl.h): the first one a face was
     * drawn with, when any was. */
    bool has_material;
    rast_material material;
    scene_mtl_list mtls; /* every MTL file read (mtls.inputs), for the scene's inputs */
} scene_obj;

/* Parse OBJ text. The vertex copies of all kinds together are at most
 * max_vertices, the indices at most max_indices (RAST_ELIMIT beyond).
 * Errors are located in file; warnings go to warn (may be NULL). On
 * failure *out is empty. */
rast_status scene_obj_parse(const char *text, size_t len, const scene_file *file,
                            size_t max_vertices, size_t max_indices, scene_mem *mem,
                            scene_warnings *warn, rast_error *err, scene_obj *out);
void scene_obj_free(scene_obj *obj);

#endif
