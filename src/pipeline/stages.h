/*
 * pipeline/stages.h - the stages of the pipeline, one module each, for the
 * renderer (render.c) and for the tests that drive a stage on its own.
 *
 *   vertex.c    object -> world -> eye -> clip: P . (M_model M_view S_fov N)
 *   camera_matrix.c  a camera of chapter 3: S_fov N become K W (keep, window)
 *   lighting.c  a lit object's vertex colours, in eye coordinates (GL 2.1 §2.14.1)
 *   clip.c      the six planes -w <= x, y, z <= w (notes §3.2.4)
 *   viewport.c  the divide by w, then T: window pixels (y up), z in [0, ZR]
 *   window_vertices.c  clip codes, window and snapped positions of a run
 *   setup.c     snap to 1/256 pixel, area, culling, edge functions, planes
 *   line.c      a line as llvmpipe draws it: a 1-pixel-wide quad
 *   point.c     a point as llvmpipe draws it: the pixel holding it
 *   raster.c    walk the pixels of one primitive in one rectangle, in blocks
 *   depth.c     depth quantisation and the test (larger is nearer)
 *   color.c     colour to 8 bits per channel
 *
 * Data flows one way: clip vertices -> window vertices -> a set-up primitive
 * -> pixels. docs/pipeline.md gives each stage's rules and the OpenGL /
 * llvmpipe facts behind them.
 */
#ifndef RAST_PIPELINE_STAGES_H
#define RAST_PIPELINE_STAGES_H

#include "rast/image.h"
#include "rast/mat.h"
#include "rast/pipeline.h"
#include "rast/scene.h"
#include "rast/status.h"
#include "rast/vec.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* ---- vertex.c -------------------------------------------------------- */

/* A vertex in clip coordinates, with its colour (clamped to [0, 1] as GL
 * clamps vertex colours). */
typedef struct rast_clip_vertex {
    rast_vec4 clip;
    rast_color color;
} rast_clip_vertex;

/* M_model . M_view . S_fov . N: object coordinates straight to clip. */
rast_mat4 rast_object_clip_matrix(const rast_object_matrices *m);
/* Every component clamped to [0, 1]; NaN becomes 0. */
rast_color rast_color_clamp(rast_color c);
/* out[i] = (positions[i], 1) . clip_matrix with the clamped colour, for every
 * vertex of the mesh. */
void rast_vertex_stage(const rast_mesh *mesh, const rast_mat4 *clip_matrix, rast_clip_vertex *out);
/* The same for vertices first .. end - 1 only (the renderer splits the
 * vertices among its threads). */
void rast_vertex_stage_range(const rast_mesh *mesh, const rast_mat4 *clip_matrix,
                             rast_clip_vertex *out, size_t first, size_t end);

/* ---- camera_matrix.c ------------------------------------------------- */

/* A camera of chapter 3 as the pipeline draws it (docs/pipeline.md,
 * "Cameras"): clip = eye . keep . window, where keep is the notes' matrix
 * read in the view plane's axes, signed so that w > 0 in front, with its
 * third column replaced by the depth column. */
typedef struct rast_camera_matrix {
    const char *name; /* the notes' name: "Par_k", "T_orth", "T_par", "Per_k", "Per_n", "Per" */
    rast_mat4 notes;  /* the notes' projection matrix, as the notes write it */
    rast_mat4 axes;   /* A: the image point to the plane's axes (right, up) */
    bool axes_are_xy; /* A keeps x and y: the image's own x, y are drawn */
    rast_mat4 keep;   /* K = ±(notes . A), its third column the depth */
    rast_mat4 window; /* W: the window of the plane's axes onto the cube's x, y */
} rast_camera_matrix;

/* The matrices of a camera whose projection is not the frustum; a located
 * error for one that has none (the scene reader refuses those first). */
rast_status rast_camera_matrix_of(const rast_camera *cam, rast_camera_matrix *out, rast_error *err);

/* ---- lighting.c ------------------------------------------------------ */

/* One object's lighting, ready for its vertices (OpenGL 2.1 §2.14.1 with
 * the local viewer off, no spotlights, one-sided): everything in eye
 * coordinates. */
typedef struct rast_vertex_lighting {
    rast_mat4 model_view; /* M_model . M_view: object -> eye */
    /* The normal matrix: ((M_model . M_view)_3x3)^-T, the inverse transpose
     * of the upper-left 3x3, so that a row normal n goes to n . normal. */
    double normal[3][3];
    /* The scene's lights with v in eye coordinates: a directional light's
     * unit direction towards it, a point light's position. */
    rast_light lights[RAST_SCENE_MAX_LIGHTS];
    size_t light_count;
    rast_color scene_ambient;
    rast_material material;
    bool colors_material;
} rast_vertex_lighting;

/* What one light gives one vertex, term by term (for the trace). */
typedef struct rast_light_terms {
    rast_vec3 l, h;                        /* unit: towards the light, the half vector */
    double n_dot_l, n_dot_h;               /* n . l and n . h */
    double attenuation;                    /* 1 for a directional light */
    rast_color ambient, diffuse, specular; /* before attenuation */
} rast_light_terms;

typedef struct rast_lit_vertex {
    rast_vec3 eye;                      /* the vertex in eye coordinates */
    rast_vec3 normal;                   /* n . normal matrix, before normalising */
    rast_vec3 unit;                     /* normalised (GL_NORMALIZE): the n of the equation */
    rast_color emission, scene_ambient; /* e_cm and a_cs * a_cm */
    rast_light_terms light[RAST_SCENE_MAX_LIGHTS];
    rast_color sum;   /* before clamping */
    rast_color color; /* clamped to [0, 1]: the vertex's colour */
} rast_lit_vertex;

/* Prepare object obj (with matrices m) for lighting; false when it is not
 * lit (the scene has no light, or its mesh has no normals). */
bool rast_lighting_prepare(const rast_scene *scene, const rast_object *obj,
                           const rast_object_matrices *m, rast_vertex_lighting *out);
/* Light one vertex: position p, normal n (object coordinates), vertex colour
 * c (the ambient and diffuse colour when the object's colours are its
 * material). */
void rast_light_vertex(const rast_vertex_lighting *lit, rast_vec3 p, rast_vec3 n, rast_color c,
                       rast_lit_vertex *out);
/* The lit colour of vertices first .. end - 1 of the mesh into out[i].color:
 * what the vertex stage hands on when the object is lit. */
void rast_light_vertices(const rast_vertex_lighting *lit, const rast_mesh *mesh,
                         rast_clip_vertex *out, size_t first, size_t end);
/* Two-sided lighting: the colours of the same vertices lit with their
 * normals reversed (GL_LIGHT_MODEL_TWO_SIDE's back colour), into out[i]. */
void rast_light_vertices_back(const rast_vertex_lighting *lit, const rast_mesh *mesh,
                              rast_color *out, size_t first, size_t end);

/* ---- window2d_matrix.c ---------------------------------------------- */

/* A 2D camera of chapter 1 as the pipeline draws it (docs/pipeline.md,
 * "2D scenes"): the notes' stages, their product M = T_w . R . S . T_v
 * (R the identity for an axis-aligned window) onto the viewport in NDC, and
 * clip = P . keep . onto_cube, window = clip . t. */
typedef struct rast_window2d_matrix {
    bool rotated;
    rast_mat3 t_w, r, s, t_v; /* §1.2, example 3 */
    rast_mat3 product;        /* t_w . r . s . t_v */
    rast_rect2 viewport;      /* the (sub)viewport in NDC */
    rast_rect2 pixels;        /* the same in window pixels */
    rast_mat3 to_frame;       /* world -> the window's frame (identity, or t_w . r) */
    rast_rect2 frame_window;  /* the window in that frame: what clip2d clips against */
    rast_mat4 keep;           /* product on (x, y, z, 1), z kept */
    rast_mat4 onto_cube;      /* V: the NDC viewport onto the cube's x, y */
    rast_mat4 t;              /* T of the viewport's pixels */
} rast_window2d_matrix;

/* The matrices of the scene's 2D camera; a located error at the camera
 * when the window or viewport has none. */
rast_status rast_window2d_matrix_of(const rast_scene *scene, rast_window2d_matrix *out,
                                    rast_error *err);

/* ---- clip.c ---------------------------------------------------------- */

/* The six planes, in the order the clipper visits them (Mesa's order, so
 * that a polygon clipped by several planes comes out with the same vertices
 * in the same order). With the notes' N the near plane z = -n lands on
 * z' = +w and the far plane on z' = -w. */
typedef enum rast_clip_plane {
    RAST_PLANE_RIGHT,  /* inside: w - x >= 0 */
    RAST_PLANE_LEFT,   /* inside: w + x >= 0 */
    RAST_PLANE_TOP,    /* inside: w - y >= 0 */
    RAST_PLANE_BOTTOM, /* inside: w + y >= 0 */
    RAST_PLANE_FAR,    /* inside: w + z >= 0 */
    RAST_PLANE_NEAR,   /* inside: w - z >= 0 */
    RAST_PLANE_COUNT
} rast_clip_plane;

/* Not a plane: a vertex no divide can handle (a non-finite coordinate, or
 * w <= 0 while inside all six planes, which only x = y = z = w = 0 is). */
#define RAST_CLIP_DEGENERATE  (1u << RAST_PLANE_COUNT)
#define RAST_CLIP_PLANES_MASK ((1u << RAST_PLANE_COUNT) - 1u)

/* Room for a triangle clipped by six planes (each adds at most one vertex). */
#define RAST_CLIP_MAX_VERTICES 16

/* The signed distance-like value of the plane at c; inside when >= 0. */
double rast_clip_distance(rast_vec4 c, rast_clip_plane plane);
/* Bit p set for each plane p the point fails, plus RAST_CLIP_DEGENERATE. */
unsigned rast_clip_code(rast_vec4 c);
/* "left (x < -w)", ... for the trace. */
const char *rast_clip_plane_name(rast_clip_plane plane);

/* Sutherland-Hodgman against each plane in `planes` (a mask of plane bits),
 * in plane order. Returns the number of polygon vertices in out (0 when
 * nothing is left); the polygon is convex and keeps the triangle's winding.
 * Triangulate it as the fan (out[i-1], out[i], out[0]), i = 2 .. n-1. */
size_t rast_clip_polygon(const rast_clip_vertex in[3], unsigned planes,
                         rast_clip_vertex out[RAST_CLIP_MAX_VERTICES]);

/* rast_clip_polygon for a triangle shaded `flat`: then the fan's shared
 * vertex out[0], the provoking vertex of every piece, takes the colour of
 * the triangle's own provoking vertex in[2], so that each piece is drawn
 * in the one colour GL gives the whole triangle. */
size_t rast_clip_triangle(const rast_clip_vertex in[3], unsigned planes, bool flat,
                          rast_clip_vertex out[RAST_CLIP_MAX_VERTICES]);

/* Where a vertex of a clipped polygon came from, for the trace: the
 * polygon before the plane had the edge from vertex `from` to the next one,
 * and the new vertex lies at from + t (next - from); t < 0 for a vertex kept
 * as it was. */
typedef struct rast_clip_origin {
    size_t from;
    double t;
} rast_clip_origin;

/* One of rast_clip_polygon's passes on its own: the convex polygon in[0..n-1]
 * against one plane, with where each vertex came from. Returns the number
 * of vertices left (0 when a value is not finite); rast_clip_polygon is
 * these passes in plane order, so the trace shows the same vertices. */
size_t rast_clip_polygon_plane(rast_clip_plane plane, const rast_clip_vertex *in, size_t n,
                               rast_clip_vertex out[RAST_CLIP_MAX_VERTICES],
                               rast_clip_origin origin[RAST_CLIP_MAX_VERTICES]);

/* Clip the segment a-b (with clip codes code_a, code_b) against every plane
 * either fails. Returns false when nothing is left; otherwise out[0], out[1]
 * are the ends (an end inside the volume is copied unchanged). */
bool rast_clip_segment(const rast_clip_vertex *a, const rast_clip_vertex *b, unsigned code_a,
                       unsigned code_b, rast_clip_vertex out[2]);

/* ---- viewport.c ------------------------------------------------------ */

/* A vertex in window coordinates: pixels with y up and the origin at the
 * lower left of the image, depth z in [0, ZR] (T's z), and 1/w for
 * perspective-correct interpolation. */
typedef struct rast_window_vertex {
    double x, y, z;
    double oow;
    rast_color color;
} rast_window_vertex;

/* (x/w, y/w, z/w): the point in the notes' cube. RAST_EDEGENERATE unless
 * w > 0 and the result is finite (no division by zero, ever). */
rast_status rast_perspective_divide(rast_vec4 clip, rast_vec3 *cube);
/* The divide, then (cube, 1) . T. RAST_EDEGENERATE as above. */
rast_status rast_viewport_stage(const rast_clip_vertex *v, const rast_mat4 *t,
                                rast_window_vertex *out);

/* ---- window_vertices.c ----------------------------------------------- */

/* rast_viewport_stage, then v's position snapped (rast_snap_vertex) into
 * snap[0], snap[1], or snap[0] = no_snap when it cannot be. */
rast_status rast_window_vertex_snapped(const rast_clip_vertex *v, const rast_mat4 *t,
                                       rast_window_vertex *out, int64_t snap[2], int64_t no_snap);
/* For clip vertices first .. end - 1: code[i] = rast_clip_code(clip[i].clip)
 * and, when that is 0, win[i] and snap[2 i], snap[2 i + 1] from
 * rast_window_vertex_snapped (code[i] becomes RAST_CLIP_DEGENERATE when
 * it fails). Two vertices at a time, with the same bits as one by one. */
void rast_window_vertices(const rast_clip_vertex *clip, const rast_mat4 *t, size_t first,
                          size_t end, unsigned *code, rast_window_vertex *win, int64_t *snap,
                          int64_t no_snap);

/* ---- setup.c --------------------------------------------------------- */

/* Vertices are snapped to 1/2^8 of a pixel, as llvmpipe does. */
#define RAST_SUBPIXEL_BITS 8
#define RAST_SUBPIXEL_ONE  (1 << RAST_SUBPIXEL_BITS)
/* Window coordinates beyond this many pixels are refused by setup, which
 * keeps every edge function inside 64-bit integers. */
#define RAST_MAX_WINDOW_COORD RAST_SCENE_MAX_VIEWPORT_REACH /* 2^21 */

/* E(px, py) = c + a px + b py at the centre of pixel (px, py); the pixel is
 * inside the edge when E > 0 (the fill rule lives in c). The steps are the
 * edge's snapped deltas (a = -dy, b = dx, in 1/256 pixel) and c is the
 * exact cross product at the first corner divided by 256, rounded up: since
 * a pixel centre is 256 px away, cross(B - A, P - A) + bias > 0 holds
 * exactly when 256 (a px + b py) > -(cross at the origin + bias), i.e. when
 * c + a px + b py > 0 with c = ceil((cross at the origin + bias) / 256). */
typedef struct rast_edge {
    int64_t c, a, b;
} rast_edge;

/* An attribute affine in screen space: value = a0 + dadx px + dady py at the
 * centre of pixel (px, py). */
typedef struct rast_attr_plane {
    double a0, dadx, dady;
} rast_attr_plane;

/* What a covered pixel gets. Colours are perspective-correct: cw[i] holds
 * colour / w and oow holds 1 / w, both affine in screen space; the pixel's
 * colour is cw / oow. Channels that cannot vary (flat shading, or the same
 * value at every vertex) are precomputed in `constant`. */
typedef struct rast_shade_setup {
    rast_attr_plane z;
    rast_attr_plane oow;
    rast_attr_plane cw[4];
    unsigned constant_mask; /* bit i: channel i (r, g, b, a) is constant */
    uint8_t constant[4];
} rast_shade_setup;

/* Make channel `channel` of s constant: `value` at every pixel. */
void rast_shade_constant(rast_shade_setup *s, int channel, double value);

/* A primitive ready for the rasteriser: the pixels whose centres are inside
 * all edges, within the bounding box [x0, x1) x [y0, y1). */
typedef struct rast_setup_prim {
    /* 3 for a triangle, 4 for a line, 0 for a point; 0 also for a
     * triangle whose box is empty (nothing is drawn, no edge is set up). */
    int edge_count;
    /* At least the largest |a| + |b| of the edges (the width plus the
     * height of the corners' box): how far one pixel's step can move an
     * edge function (the rasteriser picks its arithmetic by it). */
    int64_t max_step;
    rast_edge edge[4];
    int64_t x0, y0, x1, y1;
    /* A box of at most RAST_COVER_SIZE x RAST_COVER_SIZE pixels (most
     * triangles of a dense mesh) has its pixels found at setup
     * (rast_setup_cover), with the rasteriser's own exact test: then
     * `covered` is set and bit RAST_COVER_SIZE dy + dx of `cover` says
     * whether the centre of pixel (x0 + dx, y0 + dy) is inside. */
    bool covered;
    uint16_t cover;
    rast_shade_setup shade;
} rast_setup_prim;

typedef enum rast_setup_result {
    RAST_SETUP_OK,
    RAST_SETUP_CULLED,      /* the face culling removed it */
    RAST_SETUP_EMPTY,       /* zero area after snapping: nothing to draw */
    RAST_SETUP_OUT_OF_RANGE /* a coordinate beyond RAST_MAX_WINDOW_COORD or not finite */
} rast_setup_result;

/* round(256 (coord - 1/2)) with ties to even: the window coordinate in
 * 1/256 pixel, measured from the centre of pixel 0. */
int64_t rast_snap(double coord);
/* The counter-clockwise test and the face: positive area (y up) is
 * counter-clockwise, GL's default front face. */
int64_t rast_snapped_area(const int64_t x[3], const int64_t y[3]);
/* Edge functions for the polygon with snapped corners (x[i], y[i]) taken in
 * order, and its bounding box. Inside means E > 0 for every edge; a pixel
 * centre exactly on an edge belongs to it when the edge is a left edge
 * (going down) or a bottom edge (horizontal, going right). */
void rast_setup_edges(const int64_t *x, const int64_t *y, int n, rast_setup_prim *out);
/* The side of the boxes rast_setup_cover takes. */
#define RAST_COVER_SIZE 4

/* The pixels of p's box inside its edges, into p->cover with p->covered
 * set, when the box (not empty) is at most RAST_COVER_SIZE pixels each way;
 * otherwise p->covered is false and the rasteriser tests the edges. */
void rast_setup_cover(rast_setup_prim *p);
/* Triangle setup: snap, area, culling, edges, shading planes. v[2] is the
 * provoking vertex (flat shading takes its colour). A triangle whose box
 * holds no pixel centre (x0 >= x1 or y0 >= y1), or whose small box has
 * none inside (covered with cover 0), draws nothing, and its planes are
 * left unset. */
rast_setup_result rast_setup_triangle(const rast_window_vertex *const v[3], rast_cull cull,
                                      rast_shading shading, rast_setup_prim *out);
/* The snapped position of v (rast_snap of x and y); false when a coordinate
 * is beyond RAST_MAX_WINDOW_COORD or not finite. */
bool rast_snap_vertex(const rast_window_vertex *v, int64_t *x, int64_t *y);
/* rast_setup_triangle for vertices already snapped by rast_snap_vertex to
 * (snapped[i][0], snapped[i][1]): the renderer snaps each vertex once, not
 * once for every triangle that shares it. */
rast_setup_result rast_setup_triangle_snapped(const rast_window_vertex *const v[3],
                                              const int64_t *const snapped[3], rast_cull cull,
                                              rast_shading shading, rast_setup_prim *out);

/* ---- line.c / point.c ------------------------------------------------ */

/* A width-1 line as llvmpipe draws it (diamond-exit approximation). The
 * framebuffer height is needed because llvmpipe works with y down. b is the
 * provoking vertex. */
rast_setup_result rast_setup_line(const rast_window_vertex *a, const rast_window_vertex *b,
                                  rast_shading shading, int fb_height, rast_setup_prim *out);
/* A size-1 point: the one pixel holding it. */
rast_setup_result rast_setup_point(const rast_window_vertex *v, int fb_height,
                                   rast_setup_prim *out);

/* ---- raster.c -------------------------------------------------------- */

/* A rectangle of pixels [x0, x1) x [y0, y1). */
typedef struct rast_rect {
    int x0, y0, x1, y1;
} rast_rect;

/* Where fragments go, and what happened to them. */
typedef struct rast_raster_target {
    rast_framebuffer *fb;
    bool depth_test;
    double zr;
    /* Test hook: when not NULL, coverage[y * width + x] counts how many
     * primitives covered the pixel (before any depth test). */
    uint32_t *coverage;
    uint64_t pixels_tested;  /* covered pixels that reached the depth test */
    uint64_t pixels_written; /* those that passed and were written */
} rast_raster_target;

/* Shade every pixel of p inside `region` (clipped to the framebuffer). */
void rast_raster_prim(const rast_setup_prim *p, rast_raster_target *t, rast_rect region);

/* ---- trace.c --------------------------------------------------------- */

/* The teaching trace: per object its matrices, per vertex its coordinates
 * after every stage. At most `limit` vertices are printed (all of them when
 * limit is SIZE_MAX): a scene with more says so before its first object and
 * again where the trace stops. */
typedef struct rast_trace_state {
    FILE *out;
    size_t limit;
    size_t total; /* the scene's vertices */
    size_t printed;
    bool stopped;
} rast_trace_state;

/* Start the trace of a scene: count its vertices, and say at once when
 * they are more than the limit. */
void rast_trace_begin(rast_trace_state *ts, const rast_scene *scene);
void rast_trace_object(rast_trace_state *ts, const rast_scene *scene, size_t index,
                       const rast_object_matrices *m);
/* A 4x4 matrix as the notes print it, row by row. */
void rast_trace_matrix(FILE *out, const char *name, const rast_mat4 *m);
/* A number to at most four decimals, trailing zeros dropped ("-0.6667",
 * "1", "0.0769"); buf holds at least 32 characters. */
const char *rast_trace_number(double v, char *buf, size_t size);

#endif
