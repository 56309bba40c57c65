/*
 * rast/scene.h - the scene model: WHAT to draw, never HOW.
 *
 * A scene file (docs/scene-format.md) is parsed into this model. Both
 * renderers read it: rast's own pipeline, and the OSMesa reference renderer in
 * tools/, which rebuilds every transform with OpenGL's own calls. So the model
 * keeps each object's transforms as the list the user wrote, in reading order,
 * which is the order they apply (the notes' P . M1 . M2 ..., §2.5), and never
 * a pre-multiplied matrix.
 *
 * Geometry is already expanded into vertices and indices (a cube, a sphere
 * and an OBJ file all arrive as triangles), with one colour per vertex.
 * Colours are linear values in [0, 1]. Angles are degrees, as in the file.
 *
 *     rast_scene s;
 *     rast_error err;
 *     if (rast_scene_load_string("object pyramid {\n rotate 45 about 0 1 1\n}\n",
 *                                "demo.scene", &s, &err) != RAST_OK) {
 *         fprintf(stderr, "%s\n", err.message);  // demo.scene:LINE:COL: error: ...
 *     }
 *     // s.objects[0].xforms[0]: RAST_XF_ROTATE_AXIS, angle_deg 45, v (0, 1, 1)
 *     rast_scene_free(&s);
 */
#ifndef RAST_SCENE_H
#define RAST_SCENE_H

#include "rast/image.h"
#include "rast/mat.h"
#include "rast/quaternion.h"
#include "rast/status.h"
#include "rast/vec.h"
#include "rast/viewing2d.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* The largest image rast renders, in either direction, is
 * RAST_IMAGE_MAX_SIZE (rast/image.h). */

/* Limits that keep the memory and the time a scene takes to read bounded,
 * whatever the input (docs/scene-format.md, "Limits"). Going past one is an
 * error (RAST_ELIMIT) located at the statement that did it. */
#define RAST_SCENE_MAX_VERTICES        10000000 /* all objects together */
#define RAST_SCENE_MAX_INDICES         30000000 /* all objects together */
#define RAST_SCENE_MAX_OBJECTS         100000
#define RAST_SCENE_MAX_XFORMS          1000000 /* all objects' transforms together */
#define RAST_SCENE_MAX_SUBDIVISIONS    4096    /* sphere slices/stacks, grid divisions */
#define RAST_SCENE_MAX_DEPTH           64      /* blocks inside blocks, across includes */
#define RAST_SCENE_MAX_INCLUDE_DEPTH   16      /* includes inside includes */
#define RAST_SCENE_MAX_INCLUDES        256     /* include statements run, per scene */
#define RAST_SCENE_MAX_LINE            8192    /* characters in one line (scene or OBJ) */
#define RAST_SCENE_MAX_FILE_BYTES      (256L * 1024L * 1024L)
#define RAST_SCENE_MAX_STATEMENT_WORDS 1000000 /* words and numbers in one statement */
#define RAST_SCENE_MAX_WARNINGS        100     /* kept; later ones are dropped */
#define RAST_SCENE_MAX_LIGHTS          8       /* OpenGL's GL_MAX_LIGHTS minimum */
#define RAST_SCENE_MAX_LABELS          1000    /* label statements */
#define RAST_LABEL_MAX_TEXT            48      /* characters in one label */
/* A viewport may reach at most this many pixels from the origin (|X0| + W/2,
 * |Y0| + H/2), so that window coordinates fit setup's integers; its depth
 * range ZR at most this (a 32-bit depth buffer). */
#define RAST_SCENE_MAX_VIEWPORT_REACH 2097152.0    /* 2^21 */
#define RAST_SCENE_MAX_DEPTH_RANGE    4294967295.0 /* 2^32 - 1 */

typedef struct rast_color {
    double r, g, b, a;
} rast_color;

typedef enum rast_xform_kind {
    RAST_XF_TRANSLATE,   /* by v */
    RAST_XF_SCALE,       /* by factors v about the point p (origin by default) */
    RAST_XF_ROTATE_X,    /* by angle_deg about the x axis */
    RAST_XF_ROTATE_Y,    /* ... y axis */
    RAST_XF_ROTATE_Z,    /* ... z axis */
    RAST_XF_ROTATE_AXIS, /* by angle_deg about the axis v through the point p */
    RAST_XF_REFLECT,     /* in the plane with normal v through the point p */
    RAST_XF_ALIGN,       /* turn the direction v onto the direction u */
    RAST_XF_QUATERNION,  /* p -> q p q^-1 with the unit quaternion q */
    RAST_XF_MATRIX       /* the raw 4x4 matrix m, rows as written */
} rast_xform_kind;

typedef struct rast_xform {
    rast_xform_kind kind;
    rast_vec3 v, u, p;
    double angle_deg;
    rast_quat q;
    rast_mat4 m;
    rast_source_loc loc;
} rast_xform;

typedef enum rast_primitive { RAST_TRIANGLES, RAST_LINES, RAST_POINTS } rast_primitive;
typedef enum rast_shading { RAST_SHADE_SMOOTH, RAST_SHADE_FLAT } rast_shading;
typedef enum rast_cull { RAST_CULL_NONE, RAST_CULL_BACK, RAST_CULL_FRONT } rast_cull;

/* Vertices and the indices that join them: 3 per triangle (counter-clockwise
 * seen from the front, as in OpenGL), 2 per line, 1 per point. */
typedef struct rast_mesh {
    rast_primitive primitive;
    size_t vertex_count;
    rast_vec3 *positions;
    rast_color *colors; /* one per vertex */
    size_t index_count;
    uint32_t *indices;
    /* One normal per vertex in object coordinates (not necessarily of unit
     * length), or NULL. The loader gives every triangle mesh its normals
     * when the scene has a light, and only then (docs/scene-format.md,
     * "Lighting"); lines and points are never lit. */
    rast_vec3 *normals;
} rast_mesh;

/* A material as OpenGL's glMaterial takes it (OpenGL 2.1 §2.14.1). */
typedef struct rast_material {
    rast_color ambient, diffuse, specular, emission;
    double shininess; /* 0 .. 128 */
} rast_material;

typedef struct rast_object {
    char kind[16]; /* "cube", "pyramid", "sphere", "obj", "triangles", ... */
    rast_mesh mesh;
    /* The object's own transforms, then those of each enclosing group from
     * the innermost out: the order in which they apply. */
    rast_xform *xforms;
    size_t xform_count;
    rast_shading shading; /* flat: each triangle takes its last vertex's colour, as GL does */
    rast_cull cull;       /* which faces to discard; the front is counter-clockwise */
    bool depth_test;
    /* How a lit object reflects light. With colors_material the vertex
     * colours stand for the ambient and the diffuse colour (OpenGL's
     * GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE); the rest comes from
     * material. Without a `material` block material is OpenGL's default
     * and colors_material is true. */
    rast_material material;
    bool colors_material;
    rast_source_loc loc;
} rast_object;

/* How the camera projects eye coordinates (docs/pipeline.md, "Cameras"):
 * the notes' standard frustum (§3.2.4) with its optional field of view, or
 * one of chapter 3's projections onto the view plane `plane`, each kept
 * with depth for the z-buffer. */
typedef enum rast_projection_kind {
    RAST_PROJECT_FRUSTUM,      /* N(near, far), after S_fov */
    RAST_PROJECT_ORTHOGRAPHIC, /* T_orth onto the plane (§3.1, §3.1.1): Par_i, Par_j, Par_k */
    RAST_PROJECT_PARALLEL,     /* T_par along `direction` onto the plane (tutorial 3.13) */
    RAST_PROJECT_PERSPECTIVE, /* from `centre` onto the plane (§3.2.1-§3.2.3): Per_k, Per_n, Per */
    RAST_PROJECT_WINDOW2D     /* chapter 1: a world window onto a viewport, T_w . S . T_v */
} rast_projection_kind;

/* Chapter 1's viewing transformation (§1.1-§1.4; docs/scene-format.md,
 * "2D scenes"): the part of the plane z = 0 inside the world window goes
 * onto the viewport, which is given in normalised device coordinates of the
 * scene's viewport (0 0 1 1 is all of it). The window is axis-aligned, or a
 * rectangle at any angle (example 3): corners A B C D in order round it, A
 * going to the viewport's lower left corner and the edge AB along its
 * bottom. With `subviewport` the window goes onto the largest part of the
 * viewport with the window's aspect ratio (§1.3), placed by align_x and
 * align_y (0 low, 0.5 centred, 1 high). */
typedef struct rast_window2d {
    bool rotated;
    rast_rect2 window;   /* axis-aligned: xmin ymin xmax ymax */
    rast_vec2 corner[4]; /* rotated: A B C D */
    rast_rect2 viewport; /* in NDC, default the unit square */
    bool subviewport;
    double align_x, align_y;
    /* Tutorial 6's circular window onto a circular viewport: `window` and
     * `viewport` then hold the circles' bounding squares (the loader sets
     * them), which the viewing transformation and the clipping use as for
     * any axis-aligned window; the picture keeps only the pixels whose
     * centres lie inside the viewport circle (rast/window2d.h). */
    bool circular;
    rast_circle2 circle_window, circle_viewport;
} rast_window2d;

/* A parallel camera keeps the slab -10 <= distance <= 10 about its view
 * plane unless near or far say otherwise. */
#define RAST_PARALLEL_DEPTH_DEFAULT 10.0

/* A light (OpenGL 2.1 §2.14.1), in world coordinates as the scene gives it.
 * It reaches eye coordinates through M_view alone: a point light's position
 * as the point (v, 1) . M_view, a directional light's direction as the
 * direction (v, 0) . M_view, which is what OpenGL does with a position given
 * to glLightfv while the modelview matrix holds the view alone. */
typedef enum rast_light_kind {
    RAST_LIGHT_DIRECTIONAL, /* v: the direction towards the light (GL's w = 0) */
    RAST_LIGHT_POINT        /* v: where the light is (GL's w = 1) */
} rast_light_kind;

typedef struct rast_light {
    rast_light_kind kind;
    rast_vec3 v;
    rast_color ambient, diffuse, specular;
    /* The attenuation 1 / (constant + linear d + quadratic d^2) of a point
     * light at distance d; a directional light is never attenuated. */
    double constant, linear, quadratic;
    rast_source_loc loc;
} rast_light;

/* The scene's lights. Without one nothing is lit and every object keeps its
 * vertex colours. */
typedef struct rast_lighting {
    rast_light lights[RAST_SCENE_MAX_LIGHTS];
    size_t light_count;
    rast_color ambient; /* the global ambient light (GL_LIGHT_MODEL_AMBIENT) */
    /* GL_LIGHT_MODEL_TWO_SIDE: a triangle seen from behind (clockwise in
     * window coordinates) takes the colours lit with its normals reversed. */
    bool two_sided;
} rast_lighting;

typedef struct rast_camera {
    /* World -> eye: the look-at frame if has_look_at, then the explicit view
     * transforms in order. With neither, the eye is the world origin looking
     * down -z. */
    bool has_look_at;
    rast_vec3 eye, at, up;
    rast_xform *view;
    size_t view_count;
    /* The notes' standard frustum (§3.2.4) between z = -near and z = -far,
     * bounded by x = ±z and y = ±z: a 90° field of view with aspect 1. */
    double near_plane, far_plane;
    /* An optional field of view (degrees, vertical) and aspect (width /
     * height). When fov_deg > 0 the pipeline scales eye coordinates by
     * S_fov = diag(1 / (aspect tan(fov/2)), 1 / tan(fov/2), 1) before N, which
     * maps that frustum onto the standard one. aspect = 0 means the
     * viewport's width / height. */
    double fov_deg;
    double aspect;
    /* A projection of chapter 3 instead of the frustum. It acts on eye
     * coordinates (world coordinates when the camera has no look-at and no
     * view). The image lies on the view plane, a x + b y + c z = d; it is
     * drawn in the plane's own axes (right, up: for a plane z = const with
     * its normal along +z, the image's x and y), and the window
     * [xmin, xmax] x [ymin, ymax] of those axes fills the viewport. Depth
     * is kept between near and far: for a perspective camera distances from
     * the centre towards the plane (0 < near < far); for a parallel one
     * signed distances from the plane along the viewing direction -(a, b, c)
     * (near < far, either may be negative). */
    rast_projection_kind projection;
    rast_plane plane;     /* default z = 0, normal +z */
    rast_vec3 direction;  /* RAST_PROJECT_PARALLEL: the direction of projection */
    rast_vec3 centre;     /* RAST_PROJECT_PERSPECTIVE: the centre of projection */
    double window[4];     /* xmin, ymin, xmax, ymax; default -1 -1 1 1 */
    rast_window2d view2d; /* RAST_PROJECT_WINDOW2D */
    rast_source_loc loc;
} rast_camera;

/* The notes' viewport matrix T (§3.2.4): centre (x0, y0) in pixels, width w,
 * height h, depth range zr. Window coordinates have y up and the origin at the
 * lower left of the image. */
typedef struct rast_viewport {
    double x0, y0, w, h, zr;
} rast_viewport;

/* A name written next to a point (`label "TEXT" at X Y Z [colour]`): text
 * in the built-in font (rast/labels.h), the point in world coordinates, the
 * text's colour (white by default). */
typedef struct rast_label {
    char text[RAST_LABEL_MAX_TEXT + 1];
    rast_vec3 at;
    rast_color color;
    rast_source_loc loc;
} rast_label;

/* A file the scene was read from, and which file it is (device and inode,
 * as stat(2) gives them), so that a program can refuse to write over one of
 * its own inputs whatever name the output is given. */
typedef struct rast_scene_input {
    const char *name; /* as messages name it; points into rast_scene.files */
    unsigned long long dev, ino;
} rast_scene_input;

typedef struct rast_scene {
    int width, height;
    rast_color background;
    rast_camera camera;
    rast_viewport viewport; /* the whole image with ZR = 2^24 - 1 unless given */
    bool viewport_given;    /* false: follow the image size (rast render --size) */
    rast_lighting lighting;
    rast_object *objects;
    size_t object_count;
    /* Labels, drawn over the picture after the objects (rast/labels.h). */
    rast_label *labels;
    size_t label_count;
    /* Every file name the scene came from (the scene, its includes, its
     * OBJ and MTL files); rast_source_loc.file points into these. */
    char **files;
    size_t file_count;
    /* Every file the loader opened and read, once each: the scene file (and
     * standard input when it was redirected from a regular file), each
     * included file, each OBJ file and each MTL file. Text from rast_scene_load_string is
     * not among them (only the files it includes are); the default scene
     * has none. */
    rast_scene_input *inputs;
    size_t input_count;
    /* What the loader skipped and why, each a line in the compiler's form
     * (`FILE:LINE:COL: warning: ...`, then the include chain that first
     * reached it), in the order met, each place once, at most
     * RAST_SCENE_MAX_WARNINGS: today the
     * statements of an OBJ or MTL file that rast does not read, an MTL file
     * that cannot be read and a material that is not there
     * (docs/scene-format.md, "OBJ files"). A program shows them; rendering
     * does not depend on them. */
    char **warnings;
    size_t warning_count;
} rast_scene;

/* Parse a scene file. path "-" reads standard input. Only regular files are
 * read (the scene file, its includes, its OBJ files): a folder, FIFO, socket
 * or device is refused at once, without waiting on it; standard input may be
 * anything, a pipe too. On failure *out is left empty (nothing to free) and
 * err holds `FILE:LINE:COL: error: ...`. */
rast_status rast_scene_load_file(const char *path, rast_scene *out, rast_error *err);
/* Parse scene text; name is used in messages and to resolve includes
 * (relative to its folder). */
rast_status rast_scene_load_string(const char *text, const char *name, rast_scene *out,
                                   rast_error *err);
/* The embedded default scene: the notes' pyramid and cube in vertex colours. */
rast_status rast_scene_load_default(rast_scene *out, rast_error *err);
void rast_scene_free(rast_scene *scene);

/* OpenGL's default material: ambient (0.2, 0.2, 0.2, 1), diffuse
 * (0.8, 0.8, 0.8, 1), no specular, no emission, shininess 0. */
rast_material rast_material_default(void);
/* A light as a `light` block starts: directional from +z, no ambient,
 * white diffuse and specular, no attenuation (1 0 0). */
rast_light rast_light_default(void);

/* The word of the scene statement that writes a transform of this kind
 * ("translate", "rotate", ...; docs/scene-format.md, Transforms), for
 * messages about it; NULL for a kind no statement writes. */
const char *rast_xform_statement(rast_xform_kind kind);

/* Read one transform statement of the scene language (docs/scene-format.md,
 * Transforms) from text, exactly as an object block reads it:
 * "rotate 45 about 1 1 1 through 1 0 0" gives RAST_XF_ROTATE_AXIS. name is
 * the file name messages give (out->loc.file points to it, so it must
 * outlive *out). Text with no statement, a second statement or any other
 * word is a located error `NAME:LINE:COL: error: ...` (RAST_EPARSE;
 * RAST_EINVAL for a number that is not finite, RAST_EDEGENERATE for a zero
 * axis or normal), and *out is left untouched. */
rast_status rast_xform_parse(const char *text, const char *name, rast_xform *out, rast_error *err);

/* The defaults a scene starts with before any statement: 512 x 512, black,
 * near 1, far 10, the whole-image viewport, no light and OpenGL's global
 * ambient (0.2, 0.2, 0.2, 1). */
void rast_scene_init(rast_scene *scene);
/* The viewport the scene's statements leave for an image of w x h. */
rast_viewport rast_viewport_default(int width, int height);
/* Give the scene a new image size (as `--size WxH` does): a viewport the
 * scene did not set follows the new size; one it set stays as written. */
void rast_scene_resize(rast_scene *scene, int width, int height);

#pragma GCC visibility pop

#endif
