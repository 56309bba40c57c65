/* Triangle setup and rasterisation: snapping to 1/256 pixel, the fill rule
 * on exact pixel centres, culling, and perspective-correct interpolation,
 * checked against llvmpipe's rules as docs/pipeline.md states them. */
#include "check.h"
#include "raster_canvas.h"

#include "pipeline/block.h"
#include "pipeline/color.h"
#include "pipeline/fixed.h"
#include "pipeline/stages.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static rast_setup_result draw_in(canvas *c, rast_window_vertex a, rast_window_vertex b,
                                 rast_window_vertex d, rast_cull cull, rast_shading shading,
                                 rast_rect region)
{
    const rast_window_vertex *v[3] = {&a, &b, &d};
    rast_setup_prim p;
    rast_setup_result r = rast_setup_triangle(v, cull, shading, &p);
    if (r == RAST_SETUP_OK) {
        rast_raster_prim(&p, &c->t, region);
    }
    return r;
}

static rast_setup_result draw(canvas *c, rast_window_vertex a, rast_window_vertex b,
                              rast_window_vertex d)
{
    rast_rect all = {0, 0, c->fb.width, c->fb.height};
    return draw_in(c, a, b, d, RAST_CULL_NONE, RAST_SHADE_SMOOTH, all);
}

/* Pixels with coverage, as a count. */
static size_t covered(const canvas *c)
{
    size_t n = 0;
    for (int i = 0; i < c->fb.width * c->fb.height; i++) {
        n += c->cov[i] != 0;
    }
    return n;
}

static void snap_rounds_to_nearest_even(void **state)
{
    (void)state;
    const double u = 1.0 / 256;
    assert_int_equal(rast_snap(0.5), 0); /* the centre of pixel 0 */
    assert_int_equal(rast_snap(1.5), 256);
    assert_int_equal(rast_snap(0.0), -128);
    assert_int_equal(rast_snap(0.5 + 0.49 * u), 0);
    assert_int_equal(rast_snap(0.5 + 0.51 * u), 1);
    /* Ties (1/512 pixel) go to the even neighbour, as cvtps2dq does. */
    assert_int_equal(rast_snap(0.5 + 0.5 * u), 0);
    assert_int_equal(rast_snap(0.5 + 1.5 * u), 2);
    assert_int_equal(rast_snap(0.5 + 2.5 * u), 2);
    assert_int_equal(rast_snap(0.5 - 0.5 * u), 0);
    assert_int_equal(rast_snap(0.5 - 1.5 * u), -2);
    assert_int_equal(rast_snap(100.5 + 3.5 * u), 25604);
}

/* A rectangle from two triangles whose edges all run through pixel centres:
 * left column and bottom row in, right column and top row out, the shared
 * diagonal drawn once. */
static void fill_rule_on_centres_rectangle(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 10, 8);
    assert_int_equal(draw(&c, wv(2.5, 1.5), wv(6.5, 1.5), wv(6.5, 5.5)), RAST_SETUP_OK);
    assert_int_equal(draw(&c, wv(2.5, 1.5), wv(6.5, 5.5), wv(2.5, 5.5)), RAST_SETUP_OK);
    for (int y = 0; y < 8; y++) {
        for (int x = 0; x < 10; x++) {
            uint32_t want = (x >= 2 && x < 6 && y >= 1 && y < 5) ? 1 : 0;
            assert_int_equal(cov(&c, x, y), want);
        }
    }
    canvas_free(&c);
}

static void fill_rule_diagonals(void **state)
{
    (void)state;
    /* Square [0.5, 4.5]^2 cut along y = x. The lower-right triangle walks
     * the diagonal downwards (a left edge), so it owns the centres on it. */
    canvas a, b;
    canvas_init(&a, 6, 6);
    canvas_init(&b, 6, 6);
    draw(&a, wv(0.5, 0.5), wv(4.5, 0.5), wv(4.5, 4.5));
    draw(&b, wv(0.5, 0.5), wv(4.5, 4.5), wv(0.5, 4.5));
    for (int y = 0; y < 6; y++) {
        for (int x = 0; x < 6; x++) {
            bool in = x < 4 && y < 4;
            assert_int_equal(cov(&a, x, y), in && y <= x);
            assert_int_equal(cov(&b, x, y), in && y > x);
        }
    }
    canvas_free(&a);
    canvas_free(&b);
    /* Cut along x + y = 5 instead: that diagonal goes up-left for the
     * lower-left triangle (a right/top edge), so it keeps none of it. */
    canvas_init(&a, 6, 6);
    canvas_init(&b, 6, 6);
    draw(&a, wv(0.5, 0.5), wv(4.5, 0.5), wv(0.5, 4.5));
    draw(&b, wv(4.5, 0.5), wv(4.5, 4.5), wv(0.5, 4.5));
    for (int y = 0; y < 6; y++) {
        for (int x = 0; x < 6; x++) {
            bool in = x < 4 && y < 4;
            assert_int_equal(cov(&a, x, y), in && x + y < 4);
            assert_int_equal(cov(&b, x, y), in && x + y >= 4);
        }
    }
    canvas_free(&a);
    canvas_free(&b);
}

static void fill_rule_top_and_right_edges(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    /* Horizontal top edge at y = 5.5 and vertical right edge at x = 5.5. */
    draw(&c, wv(1.5, 1.5), wv(5.5, 1.5), wv(5.5, 5.5));
    assert_int_equal(cov(&c, 5, 1), 0); /* on the right edge */
    assert_int_equal(cov(&c, 4, 1), 1); /* on the bottom edge */
    assert_int_equal(cov(&c, 1, 1), 1); /* the lower-left corner */
    canvas_free(&c);
    canvas_init(&c, 8, 8);
    draw(&c, wv(1.5, 1.5), wv(5.5, 5.5), wv(1.5, 5.5));
    assert_int_equal(cov(&c, 1, 5), 0); /* on the top edge */
    assert_int_equal(cov(&c, 1, 4), 1); /* on the left edge */
    canvas_free(&c);
}

static void fan_around_a_pixel_centre(void **state)
{
    (void)state;
    /* 64 triangles around the centre of pixel (16, 16), which every one of
     * them has as a vertex. */
    canvas c;
    canvas_init(&c, 33, 33);
    const double cx = 16.5, cy = 16.5, r = 12.3;
    const int n = 64;
    for (int i = 0; i < n; i++) {
        double a0 = 2 * RAST_PI * i / n, a1 = 2 * RAST_PI * (i + 1) / n;
        draw(&c, wv(cx, cy), wv(cx + r * cos(a0), cy + r * sin(a0)),
             wv(cx + r * cos(a1), cy + r * sin(a1)));
    }
    double inner = r * cos(RAST_PI / n); /* the polygon's inscribed circle */
    for (int y = 0; y < 33; y++) {
        for (int x = 0; x < 33; x++) {
            double d = hypot(x + 0.5 - cx, y + 0.5 - cy);
            assert_true(cov(&c, x, y) <= 1);
            if (d < inner - 0.01) {
                assert_int_equal(cov(&c, x, y), 1);
            }
            if (d > r + 0.01) {
                assert_int_equal(cov(&c, x, y), 0);
            }
        }
    }
    assert_int_equal(cov(&c, 16, 16), 1);
    canvas_free(&c);
}

static void fan_on_the_pixel_grid(void **state)
{
    (void)state;
    /* Eight triangles with every vertex on a pixel centre fill the square
     * [4.5, 12.5)^2 exactly: pixels 4..11 in x and y, once each. */
    canvas c;
    canvas_init(&c, 16, 16);
    double ring[8][2] = {{12.5, 8.5}, {12.5, 12.5}, {8.5, 12.5}, {4.5, 12.5},
                         {4.5, 8.5},  {4.5, 4.5},   {8.5, 4.5},  {12.5, 4.5}};
    for (int i = 0; i < 8; i++) {
        int j = (i + 1) % 8;
        draw(&c, wv(8.5, 8.5), wv(ring[i][0], ring[i][1]), wv(ring[j][0], ring[j][1]));
    }
    for (int y = 0; y < 16; y++) {
        for (int x = 0; x < 16; x++) {
            assert_int_equal(cov(&c, x, y), (x >= 4 && x < 12 && y >= 4 && y < 12) ? 1 : 0);
        }
    }
    canvas_free(&c);
}

static void random_fans_cover_once(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(64);
    for (int iter = 0; iter < 20; iter++) {
        canvas c;
        canvas_init(&c, 40, 40);
        double cx = rast_test_rng_uniform(&rng, 15, 25), cy = rast_test_rng_uniform(&rng, 15, 25);
        const int n = 64;
        double rmin = 1e9, radius[64];
        for (int i = 0; i < n; i++) {
            radius[i] = rast_test_rng_uniform(&rng, 8, 14);
            rmin = radius[i] < rmin ? radius[i] : rmin;
        }
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double a0 = 2 * RAST_PI * i / n, a1 = 2 * RAST_PI * j / n;
            draw(&c, wv(cx, cy), wv(cx + radius[i] * cos(a0), cy + radius[i] * sin(a0)),
                 wv(cx + radius[j] * cos(a1), cy + radius[j] * sin(a1)));
        }
        for (int y = 0; y < 40; y++) {
            for (int x = 0; x < 40; x++) {
                assert_true(cov(&c, x, y) <= 1);
                if (hypot(x + 0.5 - cx, y + 0.5 - cy) < rmin * cos(RAST_PI / n) - 0.01) {
                    assert_int_equal(cov(&c, x, y), 1);
                }
            }
        }
        canvas_free(&c);
    }
}

static void zero_area_draws_nothing(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    assert_int_equal(draw(&c, wv(1.5, 1.5), wv(3.5, 3.5), wv(5.5, 5.5)), RAST_SETUP_EMPTY);
    /* Three distinct points that snap to one. */
    assert_int_equal(draw(&c, wv(2.5, 2.5), wv(2.501, 2.5), wv(2.5, 2.5009)), RAST_SETUP_EMPTY);
    assert_int_equal(covered(&c), 0);
    canvas_free(&c);
}

/* Triangles with corners on the 1/256 grid, and the same corners moved by
 * less than 1/512 pixel, cover exactly the same pixels. */
static void snapping_to_a_256th(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(256);
    const double u = 1.0 / 256;
    for (int iter = 0; iter < 200; iter++) {
        double p[3][2];
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 2; k++) {
                p[i][k] = 0.5 + floor(rast_test_rng_uniform(&rng, 0, 24 * 256)) * u;
            }
        }
        canvas a, b;
        canvas_init(&a, 26, 26);
        canvas_init(&b, 26, 26);
        rast_window_vertex v[3], w[3];
        for (int i = 0; i < 3; i++) {
            v[i] = wv(p[i][0], p[i][1]);
            w[i] = wv(p[i][0] + rast_test_rng_uniform(&rng, -0.99, 0.99) * u / 2,
                      p[i][1] + rast_test_rng_uniform(&rng, -0.99, 0.99) * u / 2);
        }
        rast_setup_result ra = draw(&a, v[0], v[1], v[2]);
        rast_setup_result rb = draw(&b, w[0], w[1], w[2]);
        assert_int_equal(ra, rb);
        assert_memory_equal(a.cov, b.cov, 26 * 26 * sizeof *a.cov);
        canvas_free(&a);
        canvas_free(&b);
    }
    /* Past the tie the vertex moves to the next 256th, and an edge through
     * a centre moves off it. */
    canvas a, b;
    canvas_init(&a, 8, 8);
    canvas_init(&b, 8, 8);
    draw(&a, wv(2.5, 1.5), wv(6.5, 1.5), wv(2.5, 5.5));
    draw(&b, wv(2.5 + 0.6 * u, 1.5), wv(6.5, 1.5), wv(2.5 + 0.6 * u, 5.5));
    assert_int_equal(cov(&a, 2, 3), 1);
    assert_int_equal(cov(&b, 2, 3), 0);
    canvas_free(&a);
    canvas_free(&b);
}

static void culling_both_windings(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    rast_rect all = {0, 0, 8, 8};
    rast_window_vertex a = wv(1.5, 1.5), b = wv(6.5, 1.5), d = wv(1.5, 6.5);
    /* a, b, d is counter-clockwise with y up: the front. */
    assert_int_equal(draw_in(&c, a, b, d, RAST_CULL_BACK, RAST_SHADE_SMOOTH, all), RAST_SETUP_OK);
    assert_int_equal(draw_in(&c, a, b, d, RAST_CULL_FRONT, RAST_SHADE_SMOOTH, all),
                     RAST_SETUP_CULLED);
    assert_int_equal(draw_in(&c, a, d, b, RAST_CULL_BACK, RAST_SHADE_SMOOTH, all),
                     RAST_SETUP_CULLED);
    assert_int_equal(draw_in(&c, a, d, b, RAST_CULL_FRONT, RAST_SHADE_SMOOTH, all), RAST_SETUP_OK);
    canvas_free(&c);
    /* Without culling both windings cover the same pixels. */
    canvas p, q;
    canvas_init(&p, 8, 8);
    canvas_init(&q, 8, 8);
    draw(&p, a, b, d);
    draw(&q, d, b, a);
    assert_true(covered(&p) > 10);
    assert_memory_equal(p.cov, q.cov, 64 * sizeof *p.cov);
    canvas_free(&p);
    canvas_free(&q);
}

/* The same as llvmpipe computes it, written the way lp_setup_tri.c does:
 * y down from the top, bottom_edge_rule, c++ for dcdx < 0 and for dcdx == 0
 * with dcdy < 0, inside when c + dcdy py - dcdx px > 0. */
static bool llvmpipe_covers(const rast_window_vertex *v, int h, int px, int row)
{
    int64_t x[3], y[3];
    for (int i = 0; i < 3; i++) {
        x[i] = (int64_t)rast_round_half_even((v[i].x - 0.5) * 256);
        y[i] = (int64_t)rast_round_half_even((h - v[i].y - 0.5) * 256);
    }
    int64_t area = (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1]);
    if (area == 0) {
        return false;
    }
    if (area < 0) {
        int64_t t = x[0];
        x[0] = x[1];
        x[1] = t;
        t = y[0];
        y[0] = y[1];
        y[1] = t;
    }
    int py = h - 1 - row;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        int64_t dcdx = y[i] - y[j], dcdy = x[i] - x[j];
        int64_t c = dcdx * x[i] - dcdy * y[i];
        if (dcdx < 0 || (dcdx == 0 && dcdy < 0)) {
            c++;
        }
        if (c + dcdy * 256 * py - dcdx * 256 * px <= 0) {
            return false;
        }
    }
    return true;
}

static void same_pixels_as_llvmpipe_y_down(void **state)
{
    (void)state;
    /* Random triangles with corners on 1/512 ties and on pixel centres (the
     * hard cases), both windings. */
    rast_test_rng rng = rast_test_rng_seed(2203);
    const int w = 24, h = 20;
    for (int iter = 0; iter < 400; iter++) {
        rast_window_vertex v[3];
        for (int i = 0; i < 3; i++) {
            double gx = floor(rast_test_rng_uniform(&rng, -4, 28) * 2) / 2 + 0.5;
            double gy = floor(rast_test_rng_uniform(&rng, -4, 24) * 2) / 2 + 0.5;
            if (iter % 3 == 1) {
                gx += 1.0 / 512;
            } else if (iter % 3 == 2) {
                gy -= 3.0 / 512;
            }
            v[i] = wv(gx, gy);
        }
        canvas c;
        canvas_init(&c, w, h);
        draw(&c, v[0], v[1], v[2]);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                assert_int_equal(cov(&c, x, y), llvmpipe_covers(v, h, x, y) ? 1 : 0);
            }
        }
        canvas_free(&c);
    }
}

static void regions_tile_the_image(void **state)
{
    (void)state;
    /* Drawing into four rectangles gives what one draw over the whole image
     * gives: the rasteriser can be split into tiles. */
    canvas whole, tiles;
    canvas_init(&whole, 37, 29);
    canvas_init(&tiles, 37, 29);
    rast_window_vertex a = wv(1.2, 2.7), b = wv(35.9, 10.1), d = wv(12.3, 28.2);
    a.color = (rast_color){1, 0, 0, 1};
    b.color = (rast_color){0, 1, 0, 1};
    b.oow = 0.25;
    d.color = (rast_color){0, 0, 1, 1};
    rast_rect all = {0, 0, 37, 29};
    draw_in(&whole, a, b, d, RAST_CULL_NONE, RAST_SHADE_SMOOTH, all);
    rast_rect quads[4] = {{0, 0, 13, 11}, {13, 0, 37, 11}, {0, 11, 13, 29}, {13, 11, 37, 29}};
    for (int i = 0; i < 4; i++) {
        draw_in(&tiles, a, b, d, RAST_CULL_NONE, RAST_SHADE_SMOOTH, quads[i]);
    }
    assert_memory_equal(whole.cov, tiles.cov, 37 * 29 * sizeof *whole.cov);
    assert_memory_equal(whole.fb.rgba, tiles.fb.rgba, 37 * 29 * 4);
    assert_int_equal(whole.t.pixels_written, tiles.t.pixels_written);
    canvas_free(&whole);
    canvas_free(&tiles);
}

static void huge_coordinates(void **state)
{
    (void)state;
    /* Corners a million pixels away still give exact coverage. */
    canvas c;
    canvas_init(&c, 16, 16);
    draw(&c, wv(-1e6, -1e6), wv(1e6, -1e6), wv(1e6, 1e6));
    draw(&c, wv(-1e6, -1e6), wv(1e6, 1e6), wv(-1e6, 1e6));
    for (int i = 0; i < 256; i++) {
        assert_int_equal(c.cov[i], 1);
    }
    /* Past the limit setup refuses instead of overflowing. */
    assert_int_equal(draw(&c, wv(-1e7, 0), wv(1e7, 0), wv(0, 1e7)), RAST_SETUP_OUT_OF_RANGE);
    assert_int_equal(draw(&c, wv(NAN, 0), wv(1, 0), wv(0, 1)), RAST_SETUP_OUT_OF_RANGE);
    canvas_free(&c);
}

static void colour_bytes_as_llvmpipe(void **state)
{
    (void)state;
    /* rint(fl32(fl32(c) * 255)) (docs/llvmpipe-facts.md §3). */
    assert_int_equal(rast_unorm8(0.0), 0);
    assert_int_equal(rast_unorm8(1.0), 255);
    assert_int_equal(rast_unorm8(0.5), 128);
    assert_int_equal(rast_unorm8(1.0 / 3.0), 85);
    assert_int_equal(rast_unorm8(-0.5), 0);
    assert_int_equal(rast_unorm8(1.5), 255);
    assert_int_equal(rast_unorm8(NAN), 0);
    assert_int_equal(rast_unorm8(0.00196078443), 0); /* fl32(255 c) = 0.5: to even */
    assert_int_equal(rast_unorm8(0.00980392192), 2);
    assert_int_equal(rast_unorm8(0.507843137), 130); /* exactly 129.49999988, in float 129.5 */
    assert_int_equal(rast_unorm8(0.998039246), 254);
}

static void constant_colour_is_exact(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 16, 16);
    rast_window_vertex a = wv(0.3, 0.2), b = wv(15.7, 1.1), d = wv(3.3, 15.9);
    a.oow = 1.0;
    b.oow = 0.5;
    d.oow = 0.125;
    a.color = b.color = d.color = (rast_color){0.2, 0.4, 0.6, 0.5};
    draw(&c, a, b, d);
    size_t n = 0;
    for (int i = 0; i < 256; i++) {
        if (c.cov[i]) {
            const uint8_t *p = c.fb.rgba + 4 * i;
            assert_int_equal(p[0], 51);
            assert_int_equal(p[1], 102);
            assert_int_equal(p[2], 153);
            assert_int_equal(p[3], 128); /* 127.5 rounds to even */
            n++;
        }
    }
    assert_true(n > 50);
    canvas_free(&c);
}

static void colour_is_perspective_correct(void **state)
{
    (void)state;
    /* Red 0 at A and C (w = 1), red 1 at B (w = 3). At the screen-space
     * midpoint of AB the colour is (1/3)/(1 + 1/3) / ... = 1/4, not 1/2. */
    canvas c;
    canvas_init(&c, 32, 32);
    rast_window_vertex a = wv(0.5, 0.5), b = wv(30.5, 0.5), d = wv(0.5, 30.5);
    b.oow = 1.0 / 3.0;
    a.color = d.color = (rast_color){0, 0, 0, 1};
    b.color = (rast_color){1, 0, 0, 1};
    draw(&c, a, b, d);
    /* Pixel (15, 0) has its centre at (15.5, 0.5): the midpoint of AB. */
    assert_int_equal(c.fb.rgba[4 * 15], 64); /* 0.25 * 255 = 63.75 */
    for (int y = 0; y < 30; y++) {
        for (int x = 0; x < 30 - y; x++) {
            if (!cov(&c, x, y)) {
                continue;
            }
            double l1 = x / 30.0, l2 = y / 30.0, l0 = 1 - l1 - l2;
            double want = (l1 / 3.0) / (l0 + l1 / 3.0 + l2);
            int got = c.fb.rgba[4 * (y * 32 + x)];
            assert_true(abs(got - (int)rast_unorm8(want)) <= 1);
        }
    }
    canvas_free(&c);
}

static void flat_takes_the_last_vertex(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, 8, 8);
    rast_rect all = {0, 0, 8, 8};
    rast_window_vertex a = wv(0.5, 0.5), b = wv(7.5, 0.5), d = wv(0.5, 7.5);
    a.color = (rast_color){1, 0, 0, 1};
    b.color = (rast_color){0, 1, 0, 1};
    d.color = (rast_color){0, 0, 1, 1};
    /* Clockwise, so setup turns it round: the provoking vertex stays d. */
    draw_in(&c, b, a, d, RAST_CULL_NONE, RAST_SHADE_FLAT, all);
    for (int i = 0; i < 64; i++) {
        if (c.cov[i]) {
            assert_int_equal(c.fb.rgba[4 * i + 0], 0);
            assert_int_equal(c.fb.rgba[4 * i + 1], 0);
            assert_int_equal(c.fb.rgba[4 * i + 2], 255);
        }
    }
    canvas_free(&c);
}

/* floor and ceil of v / 256 as setup takes them, against the division
 * written out, for both signs, multiples of 256 and their neighbours, and
 * values up to the 2^61 setup can produce. */
static void subpixel_division_floors_and_ceils(void **state)
{
    (void)state;
    int64_t probes[] = {0,
                        1,
                        -1,
                        255,
                        256,
                        257,
                        -255,
                        -256,
                        -257,
                        511,
                        -511,
                        512,
                        -512,
                        (INT64_C(1) << 61) - 1,
                        -(INT64_C(1) << 61) + 1,
                        INT64_C(1) << 61,
                        -(INT64_C(1) << 61)};
    unsigned seed = 99u;
    for (int i = 0; i < 200000; i++) {
        int64_t v;
        if (i < (int)(sizeof probes / sizeof probes[0])) {
            v = probes[i];
        } else {
            seed = seed * 1103515245u + 12345u;
            int64_t hi = (int64_t)(seed >> 4) - (1 << 27);
            v = (i % 2) ? hi * 256 + (i % 7) - 3 : hi * (int64_t)(seed % 1000003u);
        }
        int64_t q = v / 256, r = v % 256;
        int64_t floor_q = (r != 0 && v < 0) ? q - 1 : q, ceil_q = (r != 0 && v > 0) ? q + 1 : q;
        assert_true(rast_floor_div_subpixel(v) == floor_q);
        assert_true(rast_ceil_div_subpixel(v) == ceil_q);
    }
}

/* The SIMD kernels merge a primitive's constant channels into the RGBA
 * word they store with rast_constant_bytes: every byte of a constant
 * channel and none of a varying one, for each of the 16 masks (and bits
 * past the fourth ignored). */
static void constant_bytes_are_the_constant_channels(void **state)
{
    (void)state;
    for (unsigned mask = 0; mask < 32; mask++) {
        uint32_t want = 0;
        for (int i = 0; i < 4; i++) {
            if ((mask >> i) & 1u) {
                want |= UINT32_C(0xff) << (8 * i);
            }
        }
        assert_int_equal(rast_constant_bytes(mask), want);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_bytes_are_the_constant_channels),
        cmocka_unit_test(subpixel_division_floors_and_ceils),
        cmocka_unit_test(snap_rounds_to_nearest_even),
        cmocka_unit_test(fill_rule_on_centres_rectangle),
        cmocka_unit_test(fill_rule_diagonals),
        cmocka_unit_test(fill_rule_top_and_right_edges),
        cmocka_unit_test(fan_around_a_pixel_centre),
        cmocka_unit_test(fan_on_the_pixel_grid),
        cmocka_unit_test(random_fans_cover_once),
        cmocka_unit_test(zero_area_draws_nothing),
        cmocka_unit_test(snapping_to_a_256th),
        cmocka_unit_test(culling_both_windings),
        cmocka_unit_test(same_pixels_as_llvmpipe_y_down),
        cmocka_unit_test(regions_tile_the_image),
        cmocka_unit_test(huge_coordinates),
        cmocka_unit_test(colour_bytes_as_llvmpipe),
        cmocka_unit_test(constant_colour_is_exact),
        cmocka_unit_test(colour_is_perspective_correct),
        cmocka_unit_test(flat_takes_the_last_vertex),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
