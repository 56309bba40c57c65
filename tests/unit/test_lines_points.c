/* Lines and points of width / size 1 as llvmpipe draws them: lines by the
 * diamond-exit approximation of lp_setup_line.c, points as the pixel that
 * holds them (lp_setup_point.c, legacy points). */
#include "check.h"
#include "raster_canvas.h"
#include "scene_build.h"
#include "scene_render.h"

#include "pipeline/color.h"
#include "pipeline/stages.h"

#include <stdlib.h>
#include <string.h>

static void line(canvas *c, rast_window_vertex a, rast_window_vertex b, rast_shading shading)
{
    rast_setup_prim p;
    rast_rect all = {0, 0, c->fb.width, c->fb.height};
    if (rast_setup_line(&a, &b, shading, c->fb.height, &p) == RAST_SETUP_OK) {
        rast_raster_prim(&p, &c->t, all);
    }
}

static void point(canvas *c, double x, double y)
{
    rast_setup_prim p;
    rast_rect all = {0, 0, c->fb.width, c->fb.height};
    rast_window_vertex v = wv(x, y);
    assert_int_equal(rast_setup_point(&v, c->fb.height, &p), RAST_SETUP_OK);
    rast_raster_prim(&p, &c->t, all);
}

/* The pixels covered, as a set of (x, y) pairs in a string "x,y x,y ...". */
static void expect_pixels(const canvas *c, const int (*px)[2], size_t n)
{
    size_t total = 0;
    for (int y = 0; y < c->fb.height; y++) {
        for (int x = 0; x < c->fb.width; x++) {
            total += cov(c, x, y);
        }
    }
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(cov(c, px[i][0], px[i][1]), 1);
    }
    assert_int_equal(total, n);
}

static void horizontal_line_drops_its_last_pixel(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    line(&c, wv(0.5, 2.5), wv(5.5, 2.5), RAST_SHADE_SMOOTH);
    const int want[5][2] = {{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}};
    expect_pixels(&c, want, 5);
    canvas_free(&c);
    /* Drawn the other way it keeps its (new) first pixel instead. */
    canvas_init(&c, 8, 8);
    line(&c, wv(5.5, 2.5), wv(0.5, 2.5), RAST_SHADE_SMOOTH);
    const int back[5][2] = {{1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}};
    expect_pixels(&c, back, 5);
    canvas_free(&c);
}

static void vertical_line(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    line(&c, wv(2.5, 0.5), wv(2.5, 5.5), RAST_SHADE_SMOOTH);
    const int want[5][2] = {{2, 0}, {2, 1}, {2, 2}, {2, 3}, {2, 4}};
    expect_pixels(&c, want, 5);
    canvas_free(&c);
}

static void diagonal_line(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    line(&c, wv(0.5, 0.5), wv(4.5, 4.5), RAST_SHADE_SMOOTH);
    const int want[4][2] = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
    expect_pixels(&c, want, 4);
    canvas_free(&c);
}

/* llvmpipe computes its line set-up in float. On these two segments (as
 * OSMesa drew them) one corner of the quad, v + offset - 1/2, lies within
 * float rounding of a 1/512 step: the float sum snaps to the step above, the
 * exact one to the step below, and a pixel moves to its neighbour. */
static void line_setup_is_float(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 512, 512);
    line(&c, wv(424.4765625, 212.7421875), wv(427.62890625, 213.53515625), RAST_SHADE_SMOOTH);
    const int a[3][2] = {{424, 212}, {425, 212}, {426, 213}};
    expect_pixels(&c, a, 3);
    canvas_free(&c);
    canvas_init(&c, 512, 512);
    line(&c, wv(297.1904296875, 186.662109375), wv(299.6572265625, 182.353515625),
         RAST_SHADE_SMOOTH);
    const int b[4][2] = {{297, 185}, {297, 186}, {298, 184}, {299, 183}};
    expect_pixels(&c, b, 4);
    canvas_free(&c);
}

/* llvmpipe's window coordinates are floats: a tie written with more digits
 * than a float holds is the tie. The line's last end, 1e-12 right of a
 * pixel centre, is that centre (the pixel is not drawn); the point, 1e-12
 * inside two 1/512 snapping ties, sits on both (and they go up in x and
 * down in y). In double the line would draw pixel 1 and the point would be
 * pixel (2, 2). */
static void ties_finer_than_a_float_are_ties(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    line(&c, wv(5.5, 3.5), wv(1.5 + 1e-12, 3.5), RAST_SHADE_SMOOTH);
    const int want[4][2] = {{2, 3}, {3, 3}, {4, 3}, {5, 3}};
    expect_pixels(&c, want, 4);
    canvas_free(&c);
    canvas_init(&c, 8, 8);
    point(&c, 3.0 - 1.0 / 512 - 1e-12, 2.0 - 1.0 / 512 + 1e-12);
    const int one[1][2] = {{3, 1}};
    expect_pixels(&c, one, 1);
    canvas_free(&c);
}

static void joined_lines_share_no_pixel(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 12, 8);
    line(&c, wv(0.5, 2.5), wv(3.5, 2.5), RAST_SHADE_SMOOTH);
    line(&c, wv(3.5, 2.5), wv(6.5, 2.5), RAST_SHADE_SMOOTH);
    line(&c, wv(6.5, 2.5), wv(9.5, 5.5), RAST_SHADE_SMOOTH);
    for (int i = 0; i < 12 * 8; i++) {
        assert_true(c.cov[i] <= 1);
    }
    canvas_free(&c);
}

static void zero_length_line_draws_nothing(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    rast_setup_prim p;
    rast_window_vertex a = wv(3.2, 3.7);
    assert_int_equal(rast_setup_line(&a, &a, RAST_SHADE_SMOOTH, 8, &p), RAST_SETUP_EMPTY);
    canvas_free(&c);
}

static void line_colour_along_the_major_axis(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 12, 4);
    rast_window_vertex a = wv(0.5, 1.5), b = wv(8.5, 1.5);
    a.color = (rast_color){0, 0, 0, 1};
    b.color = (rast_color){1, 0, 0, 1};
    line(&c, a, b, RAST_SHADE_SMOOTH);
    for (int x = 0; x < 8; x++) {
        assert_int_equal(cov(&c, x, 1), 1);
        assert_int_equal(c.fb.rgba[4 * (12 + x)], rast_unorm8(x / 8.0));
    }
    canvas_free(&c);
    /* Flat: the last vertex's colour. */
    canvas_init(&c, 12, 4);
    line(&c, a, b, RAST_SHADE_FLAT);
    for (int x = 0; x < 8; x++) {
        assert_int_equal(c.fb.rgba[4 * (12 + x)], 255);
    }
    canvas_free(&c);
}

static void points_take_the_pixel_holding_them(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    point(&c, 3.5, 2.5);
    const int one[1][2] = {{3, 2}};
    expect_pixels(&c, one, 1);
    canvas_free(&c);

    canvas_init(&c, 8, 8);
    point(&c, 3.0, 2.0); /* on the corner: the pixel above and to the right */
    expect_pixels(&c, one, 1);
    canvas_free(&c);

    canvas_init(&c, 8, 8);
    point(&c, 2.999, 1.999); /* within 1/512 of the corner: snapped onto it */
    expect_pixels(&c, one, 1);
    canvas_free(&c);

    canvas_init(&c, 8, 8);
    point(&c, 2.99, 1.99);
    const int below[1][2] = {{2, 1}};
    expect_pixels(&c, below, 1);
    canvas_free(&c);

    canvas_init(&c, 8, 8);
    point(&c, 8.0, 3.5); /* on the image's right border: pixel 8 is outside */
    assert_int_equal(c.t.pixels_tested, 0);
    canvas_free(&c);
}

static void render_clips_lines_and_rejects_points(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    /* Eye coordinates: the default camera looks down -z. */
    rast_vec3 pts[3] = {{0, 0.1, -2}, {5, 0.1, -2}, {0, 0, -20}};
    uint32_t pidx[3] = {0, 1, 2};
    assert_non_null(scene_build_add(&s, RAST_POINTS, 3, pts, NULL, 3, pidx));
    rast_vec3 seg[2] = {{0, 0.1, -2}, {10, 0.1, -2}};
    uint32_t lidx[2] = {0, 1};
    assert_non_null(scene_build_add(&s, RAST_LINES, 2, seg, NULL, 2, lidx));
    rast_framebuffer fb;
    rast_render_stats st;
    scene_render(&s, &fb, &st);
    assert_int_equal(st.points_in, 3);
    assert_int_equal(st.points_drawn, 1); /* right of x = w, beyond far: gone */
    assert_int_equal(st.lines_in, 1);
    assert_int_equal(st.lines_drawn, 1);
    /* The line runs along row 8 from the centre to the right border. */
    for (int x = 8; x < 15; x++) {
        assert_int_equal(fb.rgba[4 * (8 * 16 + x)], 255);
    }
    for (int y = 0; y < 16; y++) {
        for (int x = 0; x < 16; x++) {
            if (y != 8) {
                assert_int_equal(fb.rgba[4 * (y * 16 + x)], 0);
            }
        }
    }
    scene_render_free(&s, &fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(horizontal_line_drops_its_last_pixel),
        cmocka_unit_test(vertical_line),
        cmocka_unit_test(diagonal_line),
        cmocka_unit_test(line_setup_is_float),
        cmocka_unit_test(ties_finer_than_a_float_are_ties),
        cmocka_unit_test(joined_lines_share_no_pixel),
        cmocka_unit_test(zero_length_line_draws_nothing),
        cmocka_unit_test(line_colour_along_the_major_axis),
        cmocka_unit_test(points_take_the_pixel_holding_them),
        cmocka_unit_test(render_clips_lines_and_rejects_points),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
