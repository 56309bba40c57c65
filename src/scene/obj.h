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
 * faces, lines and points after it (an unknown name is a warning, and they
 * then have none, as before any usemtl). Read and ignored: vt (counted, for the indices), o, g, s.
 * Skipped with one warning per kind and file: the display and render attributes (usemap, maplib,
 * lod, bevel, c_interp, d_interp, shadow_obj, trace_obj, ctech, stech) and the free-form geometry
 * (vp, cstype, deg, bmat, step, curv, curv2, surf, parm, trim, hole, scrv, sp, end, con, mg).
 * Anything else is an error.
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
#include <stdint.h>

/* One part of what an OBJ file draws: the faces (as triangles), the `l`
 * lines (as segments) or the `p` points drawn with one material, as
 * indices into the file's vertices. */
typedef struct scene_obj_part {
    rast_primitive primitive;
    uint32_t *indices;
    size_t index_count;
    /* Faces: the normals from `vn`, one per index (x NaN where the corner
     * named none), or NULL when no corner of the part named one. */
    rast_vec3 *corner_normals;
    /* The MTL material the part is drawn with (has_material false: the
     * primitives came before any usemtl, or after one naming no material
     * read). */
    bool has_material;
    rast_material material;
} scene_obj_part;

/* What an OBJ file draws: all its vertices, and its parts, one for each
 * kind (faces, lines, points, in that order) and material (in the order
 * each is first used within its kind). Vertices are shared between parts
 * until scene_obj_part_mesh gives a part its own. */
typedef struct scene_obj {
    rast_vec3 *positions;
    rast_color *colors; /* the file's when every vertex gave one, else all white */
    size_t vertex_count;
    bool has_colors;
    scene_obj_part *parts;
    size_t part_count;
    scene_mtl_list mtls; /* every MTL file read (mtls.inputs), for the scene's inputs */
} scene_obj;

/* Parse OBJ text. The vertices are at most max_vertices, the indices of
 * all parts together at most max_indices (RAST_ELIMIT beyond).
 * Errors are located in file; warnings go to warn (may be NULL). On
 * failure *out is empty. */
rast_status scene_obj_parse(const char *text, size_t len, const scene_file *file,
                            size_t max_vertices, size_t max_indices, scene_mem *mem,
                            scene_warnings *warn, rast_error *err, scene_obj *out);
void scene_obj_free(scene_obj *obj);

/* The mesh of one part (obj_part.c) over `all`, a mesh of the file's
 * vertices without indices (their colours may have been changed since):
 * the vertices the part uses, in the file's order, with its indices
 * renumbered to match (so its corner normals still match them). With take,
 * a part that uses every vertex takes all's arrays (all's are then NULL)
 * rather than copies. RAST_ENOMEM (*out empty) when out of memory. */
rast_status scene_obj_part_mesh(scene_mem *mem, rast_mesh *all, const scene_obj_part *part,
                                bool take, rast_mesh *out);

#endif
