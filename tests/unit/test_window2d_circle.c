/* Tutorial 6's circular window (notes §1.2, ch. 1 tutorial 6;
 * docs/pipeline.md "2D scenes") checked on its own, since OpenGL has no
 * circular clip to compare it with: each scene is drawn once with its
 * circle and once with the circle's bounding square as an ordinary
 * rectangular window, and every pixel is judged by this file's own inside
 * test of the pixel centre. Outside the viewport circle a pixel must be
 * exactly the background (and the cleared depth); inside, exactly what the
 * square drew. A centre on the circle is inside. */
#include "check.h"
#include "scene_render.h"

#include "pipeline/color.h"
#include "rast/pipeline.h"
#include "rast/scene.h"
#include "rast/window2d.h"

#include <stdio.h>
#include <string.h>

/* The viewport circle in window coordinates, worked out here from the
 * scene's viewport and the circle's NDC centre and radius. */
typedef struct pixel_circle {
    double cx, cy, rx, ry;
} pixel_circle;

static pixel_circle circle_of(const rast_scene *s)
{
    const rast_viewport *vp = &s->viewport;
    const rast_circle2 *c = &s->camera.view2d.circle_viewport;
    pixel_circle p = {vp->x0 - vp->w / 2 + c->cx * vp->w, vp->y0 - vp->h / 2 + c->cy * vp->h,
                      c->r * vp->w, c->r * vp->h};
    return p;
}

/* Pixel (x, y), counted from the bottom row, has its centre at
 * (x + 1/2, y + 1/2): inside when (dx/rx)^2 + (dy/ry)^2 <= 1, written
 * without a division so that centres exactly on the circle stay exact. */
static bool centre_inside(const pixel_circle *c, int x, int y)
{
    double dx = x + 0.5 - c->cx, dy = y + 0.5 - c->cy;
    return dx * dx * c->ry * c->ry + dy * dy * c->rx * c->rx <= c->rx * c->rx * c->ry * c->ry;
}

/* The picture as `rast render` makes it: the 2D clipping, then the
 * pipeline. */
static void draw(const rast_scene *s, rast_framebuffer *fb)
{
    rast_error err = {0};
    rast_scene clipped;
    assert_ok(rast_framebuffer_init(fb, s->width, s->height, &err));
    assert_ok(rast_window2d_clip(s, NULL, &clipped, &err));
    assert_ok(rast_render(&clipped, fb, NULL, NULL, &err));
    rast_window2d_clipped_free(&clipped);
}

/* The same scene with the circles' bounding squares as a rectangular
 * window and viewport, made here from the circles themselves. */
static rast_scene as_square(const rast_scene *s)
{
    rast_scene q = *s; /* shares everything: never freed */
    rast_window2d *w = &q.camera.view2d;
    const rast_circle2 *a = &w->circle_window, *b = &w->circle_viewport;
    w->circular = false;
    w->window = rast_rect2_make(a->cx - a->r, a->cy - a->r, a->cx + a->r, a->cy + a->r);
    w->viewport = rast_rect2_make(b->cx - b->r, b->cy - b->r, b->cx + b->r, b->cy + b->r);
    return q;
}

typedef struct tally {
    size_t inside_drawn;  /* inside, and not the background */
    size_t outside_taken; /* outside, where the square drew something */
} tally;

static void assert_pixel(const rast_framebuffer *round, const rast_framebuffer *square, size_t i,
                         bool inside, const uint8_t bg[4], tally *t)
{
    const uint8_t *p = round->rgba + 4 * i, *q = square->rgba + 4 * i;
    if (inside) {
        assert_memory_equal(p, q, 4);
        assert_int_equal(round->depth[i], square->depth[i]);
        t->inside_drawn += memcmp(p, bg, 4) != 0;
    } else {
        assert_memory_equal(p, bg, 4);
        assert_int_equal(round->depth[i], 0);
        t->outside_taken += memcmp(q, bg, 4) != 0;
    }
}

/* Every pixel of the scene against the square's picture; labels are left
 * out, since they are drawn over the picture after the mask. */
static tally check_scene(rast_scene *s)
{
    assert_true(s->camera.view2d.circular);
    s->label_count = 0;
    rast_scene q = as_square(s);
    rast_framebuffer round, square;
    draw(s, &round);
    draw(&q, &square);
    pixel_circle c = circle_of(s);
    uint8_t bg[4];
    rast_color_to_rgba8(s->background, bg);
    tally t = {0, 0};
    for (int y = 0; y < round.height; y++) {
        for (int x = 0; x < round.width; x++) {
            size_t i = (size_t)y * (size_t)round.width + (size_t)x;
            assert_pixel(&round, &square, i, centre_inside(&c, x, y), bg, &t);
        }
    }
    rast_framebuffer_free(&square);
    rast_framebuffer_free(&round);
    return t;
}

/* The shipped picture of the tutorial: the mask both keeps drawn pixels
 * and takes away pixels the square drew. */
static void ch1_tut6_scene(void **state)
{
    (void)state;
    rast_scene s;
    rast_error err = {0};
    const char *path = RAST_SOURCE_DIR "/scenes/window2d-1-2-tutorial-6-circle.scene";
    assert_ok(rast_scene_load_file(path, &s, &err));
    tally t = check_scene(&s);
    assert_true(t.inside_drawn > 30000);
    assert_true(t.outside_taken > 5000);
    rast_scene_free(&s);
}

/* A 64 x 64 picture whose viewport circle has its centre on the pixel
 * centre (32.5, 32.5) and radius 20 pixels: the centres 20 away along an
 * axis, and (12, 16) away, lie exactly on it. */
static const char on_the_circle[] = "size 64 64\nbackground 0 0 0\n"
                                    "camera {\n window2d circle 0 0 1\n"
                                    " viewport2d circle 0.5078125 0.5078125 0.3125\n}\n"
                                    "object polygon2d {\n color 1 1 1\n vertex -2 -2\n"
                                    " vertex 2 -2\n vertex 2 2\n vertex -2 2\n}\n";

static bool lit(const rast_framebuffer *fb, int x, int y)
{
    return fb->rgba[4 * ((size_t)y * (size_t)fb->width + (size_t)x)] != 0;
}

/* A centre on the circle is kept, the next one out is not. */
static void centre_on_the_circle_is_inside(void **state)
{
    (void)state;
    rast_scene s;
    scene_from_text(on_the_circle, &s);
    rast_ellipse2 e;
    assert_true(rast_window2d_circle_pixels(&s, &e));
    assert_true(e.cx == 32.5 && e.cy == 32.5 && e.rx == 20 && e.ry == 20);
    rast_framebuffer fb;
    draw(&s, &fb);
    assert_true(lit(&fb, 44, 48) && lit(&fb, 20, 16)); /* (12, 16) and (-12, -16) away */
    assert_false(lit(&fb, 45, 48) || lit(&fb, 44, 49) || lit(&fb, 19, 16));
    assert_true(lit(&fb, 32, 12) && lit(&fb, 12, 32)); /* 20 below, 20 left */
    assert_false(lit(&fb, 33, 12) || lit(&fb, 12, 33) || lit(&fb, 12, 31));
    assert_true(rast_ellipse2_contains(e, rast_vec2_make(52.5, 32.5)));
    assert_false(rast_ellipse2_contains(e, rast_vec2_make(52.5, 33.5)));
    rast_framebuffer_free(&fb);
    tally t = check_scene(&s);
    assert_true(t.inside_drawn > 1200 && t.outside_taken > 250);
    rast_scene_free(&s);
}

/* A scene viewport that is not square shows the circle as an ellipse; one
 * placed off the image's centre moves it. Depth on: the mask clears it. */
static void ellipse_and_offset_viewport(void **state)
{
    (void)state;
    const char *texts[] = {
        "size 96 64\ncamera {\n window2d circle 0 0 1\n}\n"
        "object polygon2d {\n depth on\n colors 1 0 0 0 1 0 0 0 1\n vertex -3 -1\n vertex 1.5 -2\n"
        " vertex 0 2\n}\n",
        "size 80 80\nviewport 30 50 40 40\ncamera {\n window2d circle 5 5 2\n"
        " viewport2d circle 0.5 0.5 0.25\n}\n"
        "object polygon2d {\n depth on\n color 0.2 0.6 0.9\n"
        " vertex 2 2\n vertex 8 3\n vertex 5 9\n}\n"
        "object polyline2d {\n color 1 1 0\n vertex 0 5\n vertex 10 5.1\n}\n",
    };
    for (size_t k = 0; k < sizeof texts / sizeof texts[0]; k++) {
        rast_scene s;
        scene_from_text(texts[k], &s);
        tally t = check_scene(&s);
        assert_true(t.inside_drawn > 100 && t.outside_taken > 20);
        rast_scene_free(&s);
    }
}

/* Any other scene is left as it was drawn. */
static void no_circle_no_mask(void **state)
{
    (void)state;
    rast_scene s;
    scene_from_text("size 8 8\ncamera {\n window2d 0 0 1 1\n}\nobject polygon2d {\n vertex -1 -1\n"
                    " vertex 2 -1\n vertex 2 2\n vertex -1 2\n}\n",
                    &s);
    rast_ellipse2 e = {1, 2, 3, 4};
    assert_false(rast_window2d_circle_pixels(&s, &e));
    assert_true(e.cx == 1 && e.ry == 4);
    rast_framebuffer fb;
    draw(&s, &fb);
    for (size_t i = 0; i < 64; i++) {
        assert_int_equal(fb.rgba[4 * i], 255);
    }
    rast_framebuffer_free(&fb);
    rast_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch1_tut6_scene),
        cmocka_unit_test(centre_on_the_circle_is_inside),
        cmocka_unit_test(ellipse_and_offset_viewport),
        cmocka_unit_test(no_circle_no_mask),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
