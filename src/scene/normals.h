/*
 * scene/normals.h - the normals of a lit scene's triangle meshes
 * (normals.c), given once the whole scene is read, since a light may come
 * after the objects it lights.
 *
 * Each corner of each triangle gets a normal, in object coordinates:
 *   sphere                 the exact one, the direction from the centre;
 *   cube, pyramid, quad,   the exact one, the face's own (their faces are
 *   grid                   flat);
 *   obj, corners with vn   the file's;
 *   any other corner       computed: with `shading flat` the face's normal;
 *                          with `shading smooth` the sum of the normals
 *                          (each as long as twice its face's area) of the
 *                          faces meeting at that place (vertices at the very
 *                          same position count as one place) whose normal
 *                          lies within SCENE_CREASE_DEG of this face's, so
 *                          an edge sharper than that stays sharp.
 * The face parts of one OBJ file (one per material, scene/obj.h) count as
 * one mesh here, so a material seam is as smooth as the mesh around it.
 * A vertex whose corners got different normals is then split into one
 * vertex per normal (same position and colour), since OpenGL gives a vertex
 * one normal. Not part of the public API.
 */
#ifndef RAST_SCENE_NORMALS_H
#define RAST_SCENE_NORMALS_H

#include "scene/parser.h"

#include "rast/scene.h"

/* Faces meeting at more than this angle keep their own normals. */
#define SCENE_CREASE_DEG 60.0

/* Normals for objects first .. first + count - 1 of the scene (triangle
 * meshes: the face parts of one OBJ file, or one object), computed as for
 * one mesh, so that faces of different parts meeting at a place smooth
 * across the seam as faces of one part do: corners[j] holds one normal per
 * index of object first + j from the file (x NaN: none), or is NULL.
 * Splitting vertices counts against RAST_SCENE_MAX_VERTICES (RAST_ELIMIT,
 * located at the object). */
rast_status scene_object_normals(scene_parser *p, size_t first, size_t count,
                                 rast_vec3 *const *corners);

#endif
