/*
 * gl_scene.h - draw a rast scene with OpenGL 1.x fixed-function calls.
 *
 * This is the reference half of rast's validation (docs/validation.md): it
 * reads the same scene model as rast (rast/scene.h) but never uses rast's
 * matrices. Every transform is rebuilt with GL's own calls (glTranslated,
 * glRotated, glScaled, glFrustum, glOrtho, glViewport, glDepthRange), and only
 * what GL has no call for (a reflection, a raw matrix, an oblique shear) goes
 * through glMultMatrixd,
 * so the picture checks the notes' mathematics (§2.2-§2.7, §3.2.4) against an
 * independent implementation.
 *
 * Convention: GL multiplies column vectors, v' = M v, and each call
 * post-multiplies the current matrix, so the call issued LAST acts on the
 * vertex FIRST. The notes multiply row vectors, P' = P . M1 . M2 ..., and a
 * scene lists its transforms in that order (the order they apply). So the GL
 * calls for a chain come in the reverse of the scene's order: M_k first and
 * M_1 last.
 *
 *     // with a current OSMesa context of scene->width x scene->height:
 *     rast_error err;
 *     if (gl_scene_draw(&scene, NULL, &err) != RAST_OK) { ... err.message ... }
 *     glFinish();  // the colour buffer now holds the picture, bottom row first
 *
 * To draw one scene many times (a benchmark), upload its meshes once:
 *     gl_scene_buffers bufs;
 *     if (gl_scene_upload(&scene, &bufs, &err) == RAST_OK) {
 *         for (...) gl_scene_draw_buffers(&scene, &bufs, NULL, &err);
 *         gl_scene_buffers_free(&bufs);
 *     }
 */
#ifndef RAST_OSMESA_GL_SCENE_H
#define RAST_OSMESA_GL_SCENE_H

#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>
#include <stdio.h>

/* Draw the scene into the current GL context, which must be
 * scene->width x scene->height with a 24-bit depth buffer: clear to the
 * background (depth 0), then draw every object. When log is not NULL, every
 * matrix and state call is printed to it, one per line, as it is issued.
 * Errors (a degenerate transform, an index out of range, a viewport GL cannot
 * take, a GL error) are located at the scene statement when there is one. */
rast_status gl_scene_draw(const rast_scene *scene, FILE *log, rast_error *err);

/* The meshes of a scene in GL buffer objects, for drawing it many times
 * (rast-bench): four per object, its positions and its colours as floats,
 * its indices as they are, and its normals as floats (a lit mesh only). */
typedef struct gl_scene_buffers {
    size_t object_count;
    unsigned *names; /* 4 * object_count GL buffer names: positions, colours, indices, normals */
} gl_scene_buffers;

/* Check every mesh and copy it into new buffer objects of the current
 * context (once: nothing is uploaded per frame afterwards). Positions and
 * colours become floats, which is what GL's vertex stage computes with, so
 * the picture is the one gl_scene_draw makes; a value beyond a float's range
 * is an error. On failure *out is left empty. */
rast_status gl_scene_upload(const rast_scene *scene, gl_scene_buffers *out, rast_error *err);

/* gl_scene_draw, with every mesh read from the buffer objects made by
 * gl_scene_upload for this scene in the current context. */
rast_status gl_scene_draw_buffers(const rast_scene *scene, const gl_scene_buffers *buffers,
                                  FILE *log, rast_error *err);

/* Delete the buffer objects (the context that made them must be current)
 * and empty *buffers. Accepts an empty one. */
void gl_scene_buffers_free(gl_scene_buffers *buffers);

/* Whether gl_scene_draw has GL calls for a transform of this kind: true
 * for every kind a scene statement writes (rast_xform_statement), which a
 * test checks against the scene's transform table. */
bool gl_scene_maps_xform(rast_xform_kind kind);

/* Load the projection matrix (the notes' S_fov . N, z flipped for GL) and
 * the modelview matrix (view transforms, look-at, object transforms) of
 * object `index`, leaving GL_MODELVIEW current. gl_scene_draw does this for
 * every object; the tests read the matrices back with glGetDoublev. */
rast_status gl_scene_load_matrices(const rast_scene *scene, size_t index, FILE *log,
                                   rast_error *err);

#endif
