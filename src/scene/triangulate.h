/*
 * scene/triangulate.h - an OBJ face cut into triangles as its shape asks.
 *
 * A face is a loop of corners in 3D, front side counter-clockwise (as the
 * scene model's triangles are, rast/scene.h). It is looked at in its
 * best-fit plane: the plane whose normal is the face's Newell normal (the
 * sum, over its edges, of the cross products that make up twice its area),
 * seen from the side that normal points to, where the loop turns
 * counter-clockwise. Then:
 *
 * - three corners are the triangle itself, whatever its shape;
 * - a convex face (every turn to the left, one turn around in all) is the
 *   fan 0 1 2, 0 2 3, ..., 0 n-2 n-1, as it always was;
 * - any other face is cut by ear clipping, trying corners from the second
 *   on, and after each cut the corner before it (its triangle has just
 *   changed, and is often an ear now). A corner is an ear when it turns
 *   left and no other corner of what is left lies in or on its triangle,
 *   corners at the very same place as one of the triangle's own excepted
 *   (a hole joined to the outline by a zero-width slit repeats the slit's
 *   two ends). A corner with no turn at all (on the line through its
 *   neighbours, or at the same place as one) is dropped without a
 *   triangle, as it adds no area.
 *
 * A face that cannot be cut fails: SCENE_TRI_FLAT when it has no area (its
 * corners lie on one line, or its loops cancel out), SCENE_TRI_STUCK when no
 * ear is left (its edges cross). Not part of the public API.
 */
#ifndef RAST_SCENE_TRIANGULATE_H
#define RAST_SCENE_TRIANGULATE_H

#include "scene/context.h"

#include "rast/vec.h"

#include <stddef.h>
#include <stdint.h>

typedef enum scene_tri_result {
    SCENE_TRI_OK,
    SCENE_TRI_FLAT,  /* no area: collinear corners, or loops that cancel */
    SCENE_TRI_STUCK, /* no ear left: the face crosses itself */
    SCENE_TRI_NOMEM
} scene_tri_result;

/* Room the ear clipper works in, kept from one face to the next; start it
 * as {0} and free it with scene_tri_work_free. */
typedef struct scene_tri_work {
    struct scene_tri_corner *corner;
    size_t cap;
} scene_tri_work;

void scene_tri_work_free(scene_tri_work *w);

/* Cut the face whose corners are pos[corner[0]], ..., pos[corner[n-1]]
 * (n >= 3) into *count triangles, written to tri as corner numbers (0 to
 * n-1), three each, counter-clockwise. tri has room for 3 (n - 2). */
scene_tri_result scene_triangulate(scene_tri_work *w, scene_mem *mem, const rast_vec3 *pos,
                                   const uint32_t *corner, size_t n, uint32_t *tri, size_t *count);

#endif
