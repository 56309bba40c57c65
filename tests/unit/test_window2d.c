/* Chapter 1's 2D scenes (docs/scene-format.md, "2D scenes"): the window2d
 * camera gives the notes' T_w . S . T_v (§1.2), the rotated window of
 * example 3 and tutorial 7, the subviewport of tutorial 4 (§1.3); the
 * pipeline puts a point where the notes' matrix says; the 2D clipping
 * (§1.4) leaves what the notes' algorithms leave, and draws the same
 * picture the cube's clipping draws; tutorial 6's circular window gives the
 * notes' matrix; bad 2D statements are located errors. */
#include "check.h"
#include "scene_render.h"

#include "pipeline/stages.h"
#include "rast/scene.h"
#include "rast/window2d.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Notes ch. 1 example 2: window (1, 3) - (3, 5) onto (0.2, 0.5) - (0.8, 0.9). */
static const char example_2[] = "size 256 256\n"
                                "camera {\n window2d 1 3 3 5\n viewport2d 0.2 0.5 0.8 0.9\n}\n"
                                "object polygon2d {\n vertex 0.5 2.5 1 0 0\n vertex 3.5 3.2 0 1 0\n"
                                " vertex 1.8 5.6 0 0 1\n}\n"
                                "object polyline2d {\n vertex 0 4.6\n vertex 4 3.4\n}\n"
                                "object points2d {\n vertex 2.5 3.5\n vertex 0.5 4.5\n}\n";

/* A scene of the camera body and one 2D point. */
static void load_camera(const char *camera, rast_scene *s)
{
    char text[1024];
    snprintf(text, sizeof text, "size 100 100\ncamera {\n%s}\nobject points2d {\n vertex 0 0\n}\n",
             camera);
    scene_from_text(text, s);
}

static rast_window2d_matrix matrix_of(const rast_scene *s)
{
    rast_window2d_matrix wm;
    rast_error err = {0};
    assert_ok(rast_window2d_matrix_of(s, &wm, &err));
    return wm;
}

static void example_1b(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d 1 1 3 5\nviewport2d 0.2 0.4 0.5 0.9\n", &s);
    assert_int_equal(s.camera.projection, RAST_PROJECT_WINDOW2D);
    rast_window2d_matrix wm = matrix_of(&s);
    assert_mat3_near(wm.s, rast_mat3_make(0.15, 0, 0, 0, 0.125, 0, 0, 0, 1), 1e-15);
    assert_mat3_near(wm.product, rast_mat3_make(0.15, 0, 0, 0, 0.125, 0, 0.05, 0.275, 1), 1e-15);
    rast_scene_free(&s);
}

static void example_3_rotated(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d 1 1 5 3 4 5 0 3\n", &s);
    rast_window2d_matrix wm = matrix_of(&s);
    assert_true(wm.rotated);
    assert_mat3_near(wm.product, rast_mat3_make(0.2, -0.2, 0, 0.1, 0.4, 0, -0.3, -0.2, 1), 1e-15);
    rast_scene_free(&s);
}

static void tutorial_7_rotated(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d 0 5 2 7 0 9 -2 7\n", &s);
    rast_window2d_matrix wm = matrix_of(&s);
    assert_mat3_near(wm.product, rast_mat3_make(0.25, -0.25, 0, 0.25, 0.25, 0, -1.25, -1.25, 1),
                     1e-15);
    rast_scene_free(&s);
}

/* Tutorial 8 on a device 0..10 that is the whole image: the answer's
 * matrix divided by 10 in normalised coordinates, A at (0.5, 0.5). */
static void tutorial_8_rotated(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d 1 3 4 0 6 2 3 5\nviewport2d 0.5 0.5 1 1\n", &s);
    rast_window2d_matrix wm = matrix_of(&s);
    rast_mat3 answer = rast_mat3_make(5.0 / 6, 5.0 / 4, 0, -5.0 / 6, 5.0 / 4, 0, 20.0 / 3, 0, 10);
    assert_mat3_near(wm.product, rast_mat3_scale_by(answer, 0.1), 1e-14);
    rast_scene_free(&s);
}

static void tutorial_4_subviewport(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d 0 0 4 3\nsubviewport\n", &s);
    rast_window2d_matrix wm = matrix_of(&s);
    assert_mat3_near(wm.product, rast_mat3_make(0.25, 0, 0, 0, 0.25, 0, 0, 0, 1), 1e-15);
    assert_near(wm.viewport.ymax, 0.75, 1e-15);
    /* The pixels: the lower three quarters of the 100 x 100 image. */
    assert_near(wm.pixels.xmax, 100, 1e-12);
    assert_near(wm.pixels.ymax, 75, 1e-12);
    rast_scene_free(&s);
}

/* Tutorial 6: the circle (1, 1) radius 5 onto the circle (0.5, 0.5)
 * radius 0.5 is the bounding squares' T_w . S . T_v with S = 0.5 / 5 on
 * both axes: the notes' answer, and rast_mat3_circle_window_to_viewport's
 * (what `rast calc circle 1 1 5 to 0.5 0.5 0.5` prints). */
static void ch1_tut6_circle(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d circle 1 1 5\nviewport2d circle 0.5 0.5 0.5\n", &s);
    assert_true(s.camera.view2d.circular);
    rast_window2d_matrix wm = matrix_of(&s);
    rast_mat3 answer = rast_mat3_make(0.1, 0, 0, 0, 0.1, 0, 0.4, 0.4, 1);
    assert_mat3_near(wm.t_w, rast_mat3_make(1, 0, 0, 0, 1, 0, 4, 4, 1), 0);
    assert_mat3_near(wm.s, rast_mat3_make(0.1, 0, 0, 0, 0.1, 0, 0, 0, 1), 1e-15);
    assert_mat3_near(wm.product, answer, 1e-15);
    rast_mat3 calc;
    assert_ok(rast_mat3_circle_window_to_viewport(rast_circle2_make(1, 1, 5),
                                                  rast_circle2_make(0.5, 0.5, 0.5), &calc));
    assert_mat3_near(wm.product, calc, 0);
    /* The geometry is clipped against the window circle's bounding square. */
    assert_near(wm.frame_window.xmin, -4, 0);
    assert_near(wm.frame_window.ymax, 6, 0);
    rast_scene_free(&s);
}

/* Without viewport2d a circular window goes onto the circle inscribed in
 * the screen, which is tutorial 6's viewport. */
static void circle_default_viewport(void **state)
{
    (void)state;
    rast_scene s;
    load_camera("window2d circle -2 3 0.25\n", &s);
    const rast_circle2 *v = &s.camera.view2d.circle_viewport;
    assert_true(v->cx == 0.5 && v->cy == 0.5 && v->r == 0.5);
    rast_window2d_matrix wm = matrix_of(&s);
    assert_mat3_near(wm.product, rast_mat3_make(2, 0, 0, 0, 2, 0, 4.5, -5.5, 1), 1e-15);
    rast_scene_free(&s);
}

/* The labelled point P = (2.5, 3.5) of example 2 lands at (0.65, 0.6) of
 * the screen: pixel (166.4, 153.6) through the pipeline's own matrices. */
static void example_2_point_in_pixels(void **state)
{
    (void)state;
    rast_scene s;
    scene_from_text(example_2, &s);
    rast_object_matrices m;
    rast_error err = {0};
    assert_ok(rast_object_matrices_of(&s, 2, &m, &err));
    rast_vec4 c = rast_vec4_mul_mat4(rast_vec4_point(rast_vec3_make(2.5, 3.5, 0)),
                                     rast_object_clip_matrix(&m));
    rast_vec4 w = rast_vec4_mul_mat4(rast_vec4_make(c.x / c.w, c.y / c.w, c.z / c.w, 1), m.t);
    assert_near(w.x, 0.65 * 256, 1e-9);
    assert_near(w.y, 0.6 * 256, 1e-9);
    rast_scene_free(&s);
}

static void assert_inside(rast_vec3 p, double x0, double y0, double x1, double y1)
{
    assert_true(p.x >= x0 - 1e-12 && p.x <= x1 + 1e-12);
    assert_true(p.y >= y0 - 1e-12 && p.y <= y1 + 1e-12);
}

/* What Liang-Barsky, Sutherland-Hodgman and the inside test leave. */
static void example_2_clipped(void **state)
{
    (void)state;
    rast_scene s, c;
    rast_error err = {0};
    scene_from_text(example_2, &s);
    assert_ok(rast_window2d_clip(&s, NULL, &c, &err));
    const rast_mesh *tri = &c.objects[0].mesh, *seg = &c.objects[1].mesh, *pts = &c.objects[2].mesh;
    /* The triangle leaves a heptagon: a fan of five triangles, inside. */
    assert_int_equal(tri->vertex_count, 15);
    for (size_t i = 0; i < tri->vertex_count; i++) {
        assert_inside(tri->positions[i], 1, 3, 3, 5);
    }
    /* The segment from (0, 4.6) to (4, 3.4) keeps t in [1/4, 3/4]. */
    assert_int_equal(seg->vertex_count, 2);
    assert_vec3_near(seg->positions[0], rast_vec3_make(1, 4.3, 0), 1e-12);
    assert_vec3_near(seg->positions[1], rast_vec3_make(3, 3.7, 0), 1e-12);
    /* P is inside, (0.5, 4.5) is not. */
    assert_int_equal(pts->vertex_count, 1);
    assert_vec3_near(pts->positions[0], rast_vec3_make(2.5, 3.5, 0), 0);
    rast_window2d_clipped_free(&c);
    rast_scene_free(&s);
}

/* The 2D clipping and the cube's clipping draw the same picture, and
 * nothing lands outside the viewport's pixels. */
static void clipped_draws_as_the_cube_clips(void **state)
{
    (void)state;
    rast_scene s, c;
    rast_error err = {0};
    scene_from_text(example_2, &s);
    assert_ok(rast_window2d_clip(&s, NULL, &c, &err));
    rast_framebuffer a, b;
    scene_render(&s, &a, NULL);
    scene_render(&c, &b, NULL);
    assert_memory_equal(a.rgba, b.rgba, (size_t)a.width * (size_t)a.height * 4);
    size_t drawn = 0;
    for (int y = 0; y < a.height; y++) {
        for (int x = 0; x < a.width; x++) {
            const uint8_t *px = &a.rgba[4 * ((size_t)y * (size_t)a.width + (size_t)x)];
            bool lit = px[0] != 0 || px[1] != 0 || px[2] != 0;
            bool in_viewport = x >= 51 && x < 205 && y >= 128 && y < 231;
            assert_true(!lit || in_viewport);
            drawn += lit;
        }
    }
    assert_true(drawn > 1000);
    rast_framebuffer_free(&b);
    rast_framebuffer_free(&a);
    rast_window2d_clipped_free(&c);
    rast_scene_free(&s);
}

static void expect_error(const char *text, const char *where, const char *words)
{
    rast_scene s;
    rast_error err = {0};
    assert_int_not_equal(rast_scene_load_string(text, "t.scene", &s, &err), RAST_OK);
    if (strstr(err.message, where) == NULL || strstr(err.message, words) == NULL) {
        print_error("got: %s\n", err.message);
        fail();
    }
}

static void bad_statements(void **state)
{
    (void)state;
    expect_error("camera {\n window2d 1 1 3 5 7\n}\n", "t.scene:2:", "4 or 8 numbers");
    expect_error("camera {\n window2d 1 1 1 5\n}\n", "t.scene:2:2:", "XMIN < XMAX");
    expect_error("camera {\n window2d 0 0 2 0 2 1 0 2\n}\n", "t.scene:2:2:", "rectangle");
    expect_error("camera {\n viewport2d 0 0 1 1\n}\n", "t.scene:2:2:", "needs a 'window2d'");
    expect_error("camera {\n window2d 0 0 1 1\n eye 0 0 1\n}\n",
                 "t.scene:3:2:", "belongs to a 3D camera");
    expect_error("camera {\n window2d 0 0 1 1\n viewport2d 0 0 0 1\n}\n",
                 "t.scene:3:2:", "2D viewport");
    expect_error("camera {\n window2d 0 0 1 1\n subviewport 2 0\n}\n", "t.scene:3:", "alignment");
    expect_error("object polygon2d {\n vertex 0 0 0\n vertex 1 0\n vertex 0 1\n}\n",
                 "t.scene:2:", "X Y");
    expect_error("object polygon2d {\n vertex 0 0\n vertex 1 0\n}\n",
                 "t.scene:1:", "at least 3 vertices");
    expect_error("object polyline2d {\n vertex 0 0\n}\n", "t.scene:1:", "at least 2 vertices");
}

/* Tutorial 6's statements: a radius that is not positive and finite, a
 * bounding square that overflows or has no size, and the pairing rule. */
static void bad_circles(void **state)
{
    (void)state;
    expect_error("camera {\n window2d circle 1 1 0\n}\n",
                 "t.scene:2:22:", "the radius of a circle must be greater than 0");
    expect_error("camera {\n window2d circle 1 1 -5\n}\n", "t.scene:2:22:", "greater than 0");
    expect_error("camera {\n window2d circle 1 1 nan\n}\n", "t.scene:2:22:", "finite");
    expect_error("camera {\n window2d circle 1 1 inf\n}\n", "t.scene:2:22:", "finite");
    expect_error("camera {\n window2d circle 1e308 0 1e308\n}\n", "t.scene:2:26:", "too large");
    expect_error("camera {\n window2d circle 1e20 0 1e-10\n}\n",
                 "t.scene:2:25:", "too small to tell");
    expect_error("camera {\n window2d circle 1 1\n}\n", "t.scene:2:2:", "too few arguments");
    expect_error("camera {\n window2d 1 1 5 6 7\n}\n", "t.scene:2:", "or circle CX CY R");
    expect_error("camera {\n window2d circle 1 1 5\n viewport2d circle 0.5 0.5 0\n}\n",
                 "t.scene:3:28:", "greater than 0");
    expect_error("camera {\n window2d circle 1 1 5\n viewport2d 0 0 1 1\n}\n",
                 "t.scene:3:2:", "a circular window goes onto a circular viewport");
    expect_error("camera {\n window2d 0 0 1 1\n viewport2d circle 0.5 0.5 0.5\n}\n",
                 "t.scene:3:2:", "needs a circular window");
    expect_error("camera {\n window2d 0 0 2 0 2 1 0 1\n viewport2d circle 0.5 0.5 0.5\n}\n",
                 "t.scene:3:2:", "needs a circular window");
    expect_error("camera {\n window2d circle 1 1 5\n subviewport\n}\n",
                 "t.scene:3:2:", "nothing to keep for a circular window");
    expect_error("camera {\n viewport2d circle 0.5 0.5 0.5\n}\n",
                 "t.scene:2:2:", "needs a 'window2d'");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(example_1b),
        cmocka_unit_test(example_3_rotated),
        cmocka_unit_test(tutorial_7_rotated),
        cmocka_unit_test(tutorial_8_rotated),
        cmocka_unit_test(tutorial_4_subviewport),
        cmocka_unit_test(example_2_point_in_pixels),
        cmocka_unit_test(example_2_clipped),
        cmocka_unit_test(clipped_draws_as_the_cube_clips),
        cmocka_unit_test(bad_statements),
        cmocka_unit_test(ch1_tut6_circle),
        cmocka_unit_test(circle_default_viewport),
        cmocka_unit_test(bad_circles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
