/* rast_render end to end: known pixels of small scenes, the statistics, and
 * the teaching trace of the notes' §3.2.4 example. */
#include "check.h"
#include "scene_build.h"
#include "scene_render.h"

#include "rast/pipeline.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const uint8_t *px(const rast_framebuffer *fb, int x, int y)
{
    return fb->rgba + 4 * ((size_t)y * (size_t)fb->width + (size_t)x);
}

static void expect_rgb(const rast_framebuffer *fb, int x, int y, int r, int g, int b)
{
    const uint8_t *p = px(fb, x, y);
    if (p[0] != r || p[1] != g || p[2] != b) {
        fail_msg("pixel (%d, %d) is (%d, %d, %d), expected (%d, %d, %d)", x, y, p[0], p[1], p[2], r,
                 g, b);
    }
}

/* A square of side 2 at distance d in front of the default camera. */
static rast_object *add_square(rast_scene *s, double d, double half, rast_color c)
{
    rast_vec3 pos[4] = {{-half, -half, -d}, {half, -half, -d}, {half, half, -d}, {-half, half, -d}};
    rast_color col[4] = {c, c, c, c};
    uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    return scene_build_add(s, RAST_TRIANGLES, 4, pos, col, 6, idx);
}

/* Many primitives pass through several chunks of the tiler, drawn by
 * several threads, and must still land in the scene's order: 40 000
 * squares over the whole 16 x 16 image, each of its own colour, with the
 * depth test off, so every pixel shows the last one drawn, whatever the
 * threads. */
static void the_last_of_many_triangles_wins(void **state)
{
    (void)state;
    enum { SQUARES = 40000 };
    rast_vec3 *pos = malloc(4 * SQUARES * sizeof *pos);
    rast_color *col = malloc(4 * SQUARES * sizeof *col);
    uint32_t *idx = malloc(6 * SQUARES * sizeof *idx);
    assert_non_null(pos);
    assert_non_null(col);
    assert_non_null(idx);
    for (uint32_t k = 0; k < SQUARES; k++) {
        const rast_vec3 corner[4] = {{-2, -2, -2}, {2, -2, -2}, {2, 2, -2}, {-2, 2, -2}};
        rast_color c = {(double)(k % 256) / 255, (double)(k / 256 % 256) / 255, 0.5, 1};
        for (uint32_t i = 0; i < 4; i++) {
            pos[4 * k + i] = corner[i];
            col[4 * k + i] = c;
        }
        const uint32_t tri[6] = {0, 1, 2, 0, 2, 3};
        for (uint32_t i = 0; i < 6; i++) {
            idx[6 * k + i] = 4 * k + tri[i];
        }
    }
    rast_scene s;
    scene_build_init(&s, 16, 16);
    rast_object *o = scene_build_add(&s, RAST_TRIANGLES, 4 * SQUARES, pos, col, 6 * SQUARES, idx);
    o->depth_test = false;
    rast_framebuffer fb;
    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, 16, 16, &err));
    for (int threads = 1; threads <= 3; threads++) {
        rast_render_options opt = {.threads = threads};
        rast_render_stats st;
        assert_ok(rast_render(&s, &fb, &opt, &st, &err));
        assert_int_equal(st.triangles_drawn, 2 * SQUARES);
        const uint32_t last = SQUARES - 1;
        for (int y = 0; y < 16; y++) {
            for (int x = 0; x < 16; x++) {
                expect_rgb(&fb, x, y, (int)(last % 256), (int)(last / 256 % 256), 128);
            }
        }
    }
    rast_framebuffer_free(&fb);
    scene_build_free(&s);
    free(pos);
    free(col);
    free(idx);
}

/* A long run of triangles is set up by parallel tasks, a short one by the
 * calling thread alone: the same triangles as one object of 40 000 and as
 * objects of 500 must give the same bytes and counts. They are random,
 * many crossing the near and side planes (so a triangle's pieces can
 * straddle two tasks), every 97th with no area, back faces culled, the
 * depth test off (so any change of order shows), at 1 to 3 threads. */
enum { ORDER_TRIS = 40000, ORDER_SMALL = 500, ORDER_W = 97, ORDER_H = 61 };

static void order_triangles(rast_vec3 *pos, rast_color *col, uint32_t *idx)
{
    rast_test_rng rng = rast_test_rng_seed(11);
    for (uint32_t k = 0; k < 3 * ORDER_TRIS; k++) {
        double z = rast_test_rng_uniform(&rng, -6, 0.5);
        double reach = 1.3 * (z < -1 ? -z : 1);
        pos[k] = (rast_vec3){rast_test_rng_uniform(&rng, -reach, reach),
                             rast_test_rng_uniform(&rng, -reach, reach), z};
        col[k] = (rast_color){rast_test_rng_uniform(&rng, 0, 1), rast_test_rng_uniform(&rng, 0, 1),
                              rast_test_rng_uniform(&rng, 0, 1), 1};
        idx[k] = k;
        if (k % 3 == 2 && k / 3 % 97 == 0) {
            pos[k] = pos[k - 1]; /* no area */
        }
    }
}

static void order_render(size_t per_object, int threads, rast_framebuffer *fb,
                         rast_render_stats *st)
{
    static rast_vec3 pos[3 * ORDER_TRIS];
    static rast_color col[3 * ORDER_TRIS];
    static uint32_t idx[3 * ORDER_TRIS];
    order_triangles(pos, col, idx);
    rast_scene s;
    scene_build_init(&s, ORDER_W, ORDER_H);
    for (size_t first = 0; first < ORDER_TRIS; first += per_object) {
        size_t n = ORDER_TRIS - first < per_object ? ORDER_TRIS - first : per_object;
        uint32_t *own = malloc(3 * n * sizeof *own);
        assert_non_null(own);
        for (size_t i = 0; i < 3 * n; i++) {
            own[i] = (uint32_t)i;
        }
        rast_object *o = scene_build_add(&s, RAST_TRIANGLES, 3 * n, pos + 3 * first,
                                         col + 3 * first, 3 * n, own);
        o->depth_test = false;
        o->cull = RAST_CULL_BACK;
        free(own);
    }
    rast_error err;
    assert_ok(rast_framebuffer_init(fb, ORDER_W, ORDER_H, &err));
    rast_render_options opt = {.threads = threads};
    assert_ok(rast_render(&s, fb, &opt, st, &err));
    scene_build_free(&s);
}

static void setup_tasks_keep_the_order(void **state)
{
    (void)state;
    for (int threads = 1; threads <= 3; threads++) {
        rast_framebuffer fb[2];
        rast_render_stats st[2];
        order_render(ORDER_TRIS, threads, &fb[0], &st[0]);
        order_render(ORDER_SMALL, threads, &fb[1], &st[1]);
        assert_int_equal(st[0].triangles_in, ORDER_TRIS);
        assert_true(st[0].triangles_clipped > 1000);
        assert_true(st[0].triangles_culled > 1000);
        assert_true(st[0].triangles_empty > 100);
        assert_int_equal(st[0].triangles_drawn, st[1].triangles_drawn);
        assert_int_equal(st[0].triangles_culled, st[1].triangles_culled);
        assert_int_equal(st[0].triangles_empty, st[1].triangles_empty);
        assert_int_equal(st[0].triangles_outside, st[1].triangles_outside);
        assert_int_equal(st[0].pixels_tested, st[1].pixels_tested);
        assert_memory_equal(fb[0].rgba, fb[1].rgba, 4u * ORDER_W * ORDER_H);
        assert_memory_equal(fb[0].depth, fb[1].depth, sizeof *fb[0].depth * ORDER_W * ORDER_H);
        rast_framebuffer_free(&fb[0]);
        rast_framebuffer_free(&fb[1]);
    }
}

static void square_in_front_of_the_camera(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    s.background = (rast_color){0, 0, 1, 1};
    /* At distance 2 the view is 4 wide (x = ±z): a square of side 2 covers
     * the middle half of the image, pixels 4..11. */
    add_square(&s, 2, 1, (rast_color){1, 0, 0, 1});
    rast_framebuffer fb;
    rast_render_stats st;
    scene_render(&s, &fb, &st);
    for (int y = 0; y < 16; y++) {
        for (int x = 0; x < 16; x++) {
            bool in = x >= 4 && x < 12 && y >= 4 && y < 12;
            expect_rgb(&fb, x, y, in ? 255 : 0, 0, in ? 0 : 255);
        }
    }
    assert_int_equal(px(&fb, 0, 0)[3], 255);
    assert_int_equal(st.triangles_in, 2);
    assert_int_equal(st.triangles_clipped, 0);
    assert_int_equal(st.triangles_culled, 0);
    assert_int_equal(st.triangles_drawn, 2);
    assert_int_equal(st.pixels_tested, 64);
    assert_int_equal(st.pixels_written, 64);
    assert_true(st.ms_total >= 0 && st.ms_raster >= 0);
    /* Depth: z = -2 with n = 1, f = 10 is z' = ((f+n)z + 2fn)/(f-n)/(-z). */
    double zc = ((11.0 * -2 + 20.0) / 9.0) / 2.0;
    uint32_t want = (uint32_t)(zc * SCENE_BUILD_ZR / 2 + SCENE_BUILD_ZR / 2 + 0.5);
    assert_true(abs((int)fb.depth[8 * 16 + 8] - (int)want) <= 1);
    assert_int_equal(fb.depth[0], 0);
    scene_render_free(&s, &fb);
}

/* Tiles no primitive reaches are cleared too, background and depth, over
 * whatever the framebuffer held: an image of several tiles whose width is
 * no multiple of the tile (nor of 4, so that its rows start at every
 * alignment), a square in the middle, at 1 to 3 threads. */
static void untouched_tiles_are_cleared(void **state)
{
    (void)state;
    enum { WIDTH = 203, HEIGHT = 141 };
    rast_scene s;
    scene_build_init(&s, WIDTH, HEIGHT);
    s.background = (rast_color){0, 0, 1, 1};
    add_square(&s, 2, 0.1, (rast_color){1, 0, 0, 1});
    rast_framebuffer fb;
    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, WIDTH, HEIGHT, &err));
    size_t pixels = (size_t)WIDTH * HEIGHT;
    for (int threads = 1; threads <= 3; threads++) {
        memset(fb.rgba, 0xab, 4 * pixels);
        memset(fb.depth, 0xab, sizeof *fb.depth * pixels);
        rast_render_options opt = {.threads = threads};
        assert_ok(rast_render(&s, &fb, &opt, NULL, &err));
        size_t drawn = 0;
        for (int y = 0; y < HEIGHT; y++) {
            for (int x = 0; x < WIDTH; x++) {
                const uint8_t *p = px(&fb, x, y);
                if (p[0] == 255) {
                    drawn++;
                    continue;
                }
                expect_rgb(&fb, x, y, 0, 0, 255);
                assert_int_equal(p[3], 255);
                assert_int_equal(fb.depth[(size_t)y * WIDTH + (size_t)x], 0);
            }
        }
        assert_true(drawn > 0 && drawn < 200);
    }
    rast_framebuffer_free(&fb);
    scene_build_free(&s);
}

static void nearer_square_wins_in_any_order(void **state)
{
    (void)state;
    for (int order = 0; order < 2; order++) {
        rast_scene s;
        scene_build_init(&s, 16, 16);
        if (order == 0) {
            add_square(&s, 3, 1, (rast_color){1, 0, 0, 1}); /* far, small on screen */
            add_square(&s, 2, 0.5, (rast_color){0, 1, 0, 1});
        } else {
            add_square(&s, 2, 0.5, (rast_color){0, 1, 0, 1});
            add_square(&s, 3, 1, (rast_color){1, 0, 0, 1});
        }
        rast_framebuffer fb;
        scene_render(&s, &fb, NULL);
        expect_rgb(&fb, 8, 8, 0, 255, 0); /* the nearer green one */
        expect_rgb(&fb, 5, 8, 255, 0, 0); /* red shows around it */
        scene_render_free(&s, &fb);
    }
}

static void back_faces_culled(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    rast_object *o = add_square(&s, 2, 1, (rast_color){1, 1, 1, 1});
    o->cull = RAST_CULL_BACK;
    /* Seen from behind (turned half a turn about y) both triangles are back
     * faces. */
    scene_build_xform(o, scene_build_translate(0, 0, 2));
    scene_build_xform(o, scene_build_rotate_y(180));
    scene_build_xform(o, scene_build_translate(0, 0, -2));
    rast_framebuffer fb;
    rast_render_stats st;
    scene_render(&s, &fb, &st);
    assert_int_equal(st.triangles_culled, 2);
    assert_int_equal(st.triangles_drawn, 0);
    expect_rgb(&fb, 8, 8, 0, 0, 0);
    s.objects[0].cull = RAST_CULL_FRONT;
    rast_error err;
    assert_ok(rast_render(&s, &fb, NULL, &st, &err));
    assert_int_equal(st.triangles_drawn, 2);
    expect_rgb(&fb, 8, 8, 255, 255, 255);
    scene_render_free(&s, &fb);
}

static void clipped_and_behind_the_eye(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    /* One triangle through the near plane, one behind the eye. */
    rast_vec3 pos[6] = {{-1, -1, -3}, {1, -1, -3}, {0, 1, 2}, {-1, -1, 1}, {1, -1, 1}, {0, 1, 3}};
    uint32_t idx[6] = {0, 1, 2, 3, 4, 5};
    scene_build_add(&s, RAST_TRIANGLES, 6, pos, NULL, 6, idx);
    rast_framebuffer fb;
    rast_render_stats st;
    scene_render(&s, &fb, &st);
    expect_rgb(&fb, 8, 5, 255, 255, 255); /* between y 5.33 and the near cut at 6.4 */
    assert_true(st.pixels_written > 0);
    /* The first is cut (and its pieces drawn); the second, wholly behind
     * the eye, is outside the volume and never reaches the clipper. */
    assert_int_equal(st.triangles_in, 2);
    assert_int_equal(st.triangles_clipped, 1);
    assert_int_equal(st.triangles_outside, 1);
    assert_int_equal(st.triangles_drawn, 1);
    scene_render_free(&s, &fb);
}

/* Every triangle is counted once, however many pieces the clipper cuts it
 * into: in = outside + culled + empty + drawn. A square whose diagonal runs
 * exactly through two corners of the frustum (as in scenes/bench/fill.scene)
 * is clipped into pieces of which some have no area; that must not count as
 * culled, nor the triangle twice. */
static void stats_count_each_triangle_once(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    add_square(&s, 2, 3, (rast_color){1, 0, 0, 1}); /* 6 wide at distance 2: 4 wide visible */
    rast_vec3 flat[3] = {{0, 0, -2}, {0.5, 0, -2}, {1, 0, -2}}; /* zero area */
    uint32_t tri[3] = {0, 1, 2};
    scene_build_add(&s, RAST_TRIANGLES, 3, flat, NULL, 3, tri);
    rast_vec3 away[3] = {{10, 0, -2}, {11, 0, -2}, {10, 1, -2}}; /* right of x = -z */
    scene_build_add(&s, RAST_TRIANGLES, 3, away, NULL, 3, tri);
    rast_object *back = add_square(&s, 3, 1, (rast_color){0, 1, 0, 1});
    back->cull = RAST_CULL_FRONT;
    rast_framebuffer fb;
    rast_render_stats st;
    scene_render(&s, &fb, &st);
    assert_int_equal(st.triangles_in, 2 + 1 + 1 + 2);
    assert_int_equal(st.triangles_clipped, 2);
    assert_int_equal(st.triangles_drawn, 2);
    assert_int_equal(st.triangles_empty, 1);
    assert_int_equal(st.triangles_outside, 1);
    assert_int_equal(st.triangles_culled, 2);
    assert_int_equal(st.pixels_written, 16 * 16);
    scene_render_free(&s, &fb);
}

/* A mesh whose every vertex lies inside the volume skips the clip pass and
 * is drawn from its own indices; one vertex outside (used by no triangle)
 * sends the same triangles through the clip pass. Both give the same
 * pixels, depths and counts. */
static void mesh_inside_needs_no_clip_pass(void **state)
{
    (void)state;
    enum { N = 40 };
    rast_vec3 pos[N + 1];
    rast_color col[N + 1];
    uint32_t idx[3 * (N - 2)];
    rast_test_rng rng = rast_test_rng_seed(7);
    for (int i = 0; i < N; i++) {
        pos[i] = (rast_vec3){rast_test_rng_uniform(&rng, -0.8, 0.8),
                             rast_test_rng_uniform(&rng, -0.8, 0.8),
                             rast_test_rng_uniform(&rng, -4, -2)};
        col[i] = (rast_color){rast_test_rng_uniform(&rng, 0, 1), rast_test_rng_uniform(&rng, 0, 1),
                              rast_test_rng_uniform(&rng, 0, 1), 1};
    }
    for (int i = 0; i < N - 2; i++) {
        idx[3 * i] = (uint32_t)i;
        idx[3 * i + 1] = (uint32_t)(i + 1);
        idx[3 * i + 2] = (uint32_t)(i + 2);
    }
    pos[N] = (rast_vec3){50, 0, -2}; /* far right of the volume */
    col[N] = (rast_color){1, 1, 1, 1};
    rast_framebuffer fb[2];
    rast_render_stats st[2];
    for (int k = 0; k < 2; k++) {
        rast_scene s;
        scene_build_init(&s, 48, 40);
        scene_build_add(&s, RAST_TRIANGLES, k == 0 ? N : N + 1, pos, col, 3 * (N - 2), idx);
        scene_render(&s, &fb[k], &st[k]);
        scene_build_free(&s);
    }
    assert_true(st[0].ms_clip == 0.0); /* no clip pass: the pieces are the mesh's */
    assert_int_equal(st[0].triangles_in, N - 2);
    assert_int_equal(st[1].triangles_in, N - 2);
    assert_int_equal(st[0].triangles_drawn, st[1].triangles_drawn);
    assert_int_equal(st[0].triangles_empty, st[1].triangles_empty);
    assert_int_equal(st[0].pixels_tested, st[1].pixels_tested);
    assert_int_equal(st[0].pixels_written, st[1].pixels_written);
    assert_true(st[0].pixels_written > 200);
    assert_memory_equal(fb[0].rgba, fb[1].rgba, 4u * 48u * 40u);
    assert_memory_equal(fb[0].depth, fb[1].depth, sizeof *fb[0].depth * 48u * 40u);
    rast_framebuffer_free(&fb[0]);
    rast_framebuffer_free(&fb[1]);
}

static void errors_are_reported(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    uint32_t idx[3] = {0, 1, 7}; /* 7 is past the last vertex */
    rast_vec3 pos[3] = {{0, 0, -2}, {1, 0, -2}, {0, 1, -2}};
    rast_object *o = scene_build_add(&s, RAST_TRIANGLES, 3, pos, NULL, 3, idx);
    o->loc = (rast_source_loc){"x.scene", 4, 1};
    rast_framebuffer fb;
    rast_error err = {0};
    assert_ok(rast_framebuffer_init(&fb, 8, 8, &err));
    assert_int_equal(rast_render(&s, &fb, NULL, NULL, &err), RAST_EINVAL); /* size */
    rast_framebuffer_free(&fb);
    assert_ok(rast_framebuffer_init(&fb, 16, 16, &err));
    assert_int_equal(rast_render(&s, &fb, NULL, NULL, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "x.scene:4:1: error: index 7"));
    s.objects[0].mesh.indices[2] = 2;
    s.camera.near_plane = -1;
    assert_int_equal(rast_render(&s, &fb, NULL, NULL, &err), RAST_EINVAL);
    s.camera.near_plane = 1;
    s.viewport.zr = 0;
    assert_int_equal(rast_render(&s, &fb, NULL, NULL, &err), RAST_EINVAL);
    s.viewport.zr = SCENE_BUILD_ZR;
    s.viewport.w = 1e9;
    assert_int_equal(rast_render(&s, &fb, NULL, NULL, &err), RAST_ELIMIT);
    s.viewport.w = 16;
    assert_ok(rast_render(&s, &fb, NULL, NULL, &err));
    rast_framebuffer_free(&fb);
    scene_build_free(&s);
}

static void progress(void *ctx, size_t done, size_t total)
{
    size_t *calls = ctx;
    calls[0]++;
    calls[1] = done;
    calls[2] = total;
}

static void progress_is_reported(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 8, 8);
    add_square(&s, 2, 1, (rast_color){1, 1, 1, 1});
    add_square(&s, 3, 1, (rast_color){1, 1, 1, 1});
    rast_framebuffer fb;
    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, 8, 8, &err));
    size_t calls[3] = {0, 0, 0};
    rast_render_options opt = {0};
    opt.progress = progress;
    opt.progress_context = calls;
    assert_ok(rast_render(&s, &fb, &opt, NULL, &err));
    assert_int_equal(calls[0], 2);
    assert_int_equal(calls[1], 2);
    assert_int_equal(calls[2], 2);
    rast_framebuffer_free(&fb);
    scene_build_free(&s);
}

static char *trace_of(rast_scene *s, size_t limit, bool all)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    rast_framebuffer fb;
    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, s->width, s->height, &err));
    rast_render_options opt = {0};
    opt.trace = f;
    opt.trace_limit = limit;
    opt.trace_all = all;
    assert_ok(rast_render(s, &fb, &opt, NULL, &err));
    fclose(f);
    rast_framebuffer_free(&fb);
    return text;
}

static void expect_text(const char *text, const char *want)
{
    if (strstr(text, want) == NULL) {
        fail_msg("trace lacks \"%s\" in:\n%s", want, text);
    }
}

static void ch3_notes_example_trace(void **state)
{
    (void)state;
    /* Notes §3.2.4: the frustum z = -2 .. -4, identity camera. */
    rast_scene s;
    scene_build_init(&s, 100, 100);
    s.camera.near_plane = 2;
    s.camera.far_plane = 4;
    rast_vec3 pts[3] = {{3, -2, -3}, {-2.4, 0.5, -2.6}, {1, 3.5, 0.5}};
    uint32_t idx[3] = {0, 1, 2};
    scene_build_add(&s, RAST_POINTS, 3, pts, NULL, 3, idx);
    char *t = trace_of(&s, 0, false);
    expect_text(t, "N =\n  (         1         0         0         0 )\n"
                   "  (         0         1         0         0 )\n"
                   "  (         0         0         3        -1 )\n"
                   "  (         0         0         8         0 )\n");
    /* (i): clip (3, -2, -1, 3), on the right boundary, inside. */
    expect_text(t, "vertex 0\n  object  (3, -2, -3, 1)\n  world   (3, -2, -3, 1)\n"
                   "  eye     (3, -2, -3, 1)\n  clip    (3, -2, -1, 3)\n"
                   "  inside all six planes -w <= x, y, z <= w\n"
                   "  cube    (1, -0.6667, -0.3333)\n  window  (100, 16.6667, 5592405)\n");
    expect_text(t, "pixel   (100, 16), depth 5592405 (outside the image)");
    /* (ii): the notes' (-0.923, 0.192, 0.077). */
    expect_text(t, "clip    (-2.4, 0.5, 0.2, 2.6)");
    expect_text(t, "cube    (-0.9231, 0.1923, 0.0769)");
    expect_text(t, "pixel   (3, 59), depth ");
    /* (iii): behind the eye, outside. */
    expect_text(t, "clip    (1, 3.5, 9.5, -0.5)\n"
                   "  fails   right (x > w), top (y > w), near (z > w)\n"
                   "  cube    (-2, -7, -19)\n"
                   "  outside the volume");
    free(t);
    scene_build_free(&s);
}

static void trace_stops_at_its_limit(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 8, 8);
    add_square(&s, 2, 1, (rast_color){1, 1, 1, 1});
    add_square(&s, 3, 1, (rast_color){1, 1, 1, 1});
    char *t = trace_of(&s, 3, false);
    expect_text(t, "vertex 2\n");
    assert_null(strstr(t, "vertex 3\n"));
    assert_null(strstr(t, "object 1"));
    expect_text(t, "trace: the scene has 8 vertices, more than the trace shows (3)");
    expect_text(t, "trace: stopped after 3 of 8 vertices");
    assert_true(strstr(t, "the scene has 8") < strstr(t, "object 0")); /* said first */
    free(t);
    t = trace_of(&s, 3, true);
    expect_text(t, "object 1");
    assert_null(strstr(t, "stopped"));
    assert_null(strstr(t, "trace:"));
    free(t);
    scene_build_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(square_in_front_of_the_camera),
        cmocka_unit_test(untouched_tiles_are_cleared),
        cmocka_unit_test(the_last_of_many_triangles_wins),
        cmocka_unit_test(setup_tasks_keep_the_order),
        cmocka_unit_test(nearer_square_wins_in_any_order),
        cmocka_unit_test(back_faces_culled),
        cmocka_unit_test(clipped_and_behind_the_eye),
        cmocka_unit_test(stats_count_each_triangle_once),
        cmocka_unit_test(mesh_inside_needs_no_clip_pass),
        cmocka_unit_test(errors_are_reported),
        cmocka_unit_test(progress_is_reported),
        cmocka_unit_test(ch3_notes_example_trace),
        cmocka_unit_test(trace_stops_at_its_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
