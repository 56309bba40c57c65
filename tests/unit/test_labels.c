/* Labels (rast/labels.h): the statement read into the scene model, each
 * label's box beside its point's pixel and kept inside the image, the box,
 * outline and glyph pixels written over the picture, nothing for a point
 * outside the clipping volume, and the font and contrast rule. */
#include "check.h"

#include "rast/labels.h"
#include "rast/pipeline.h"

#include <math.h>
#include <string.h>

/* 64 x 48, no camera: the eye at the origin looking down -z with a 90° view,
 * so (0, 0, -2) lands at window (32, 24) and its pixel is image (32, 23). */
#define HEAD "size 64 48\nbackground 1 1 1\n"

static void load(const char *text, rast_scene *s)
{
    rast_error err = {0};
    if (rast_scene_load_string(text, "t.scene", s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
}

/* Image pixel (x, y), y down, as 0xRRGGBB. */
static unsigned pixel(const rast_framebuffer *fb, int x, int y)
{
    const uint8_t *p =
        fb->rgba + 4 * ((size_t)(fb->height - 1 - y) * (size_t)fb->width + (size_t)x);
    return (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
}

static void render(const rast_scene *s, rast_framebuffer *fb)
{
    rast_error err = {0};
    assert_ok(rast_framebuffer_init(fb, s->width, s->height, &err));
    if (rast_render(s, fb, NULL, NULL, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
}

static void the_statement_fills_the_model(void **state)
{
    (void)state;
    rast_scene s;
    load(HEAD "label \"O\" at 0 0 -2\nlabel \"x'\" at 1 2 3 1 0.45 0.45\n"
              "label \"P (1, 2)\" at 0 1 0 #8cb4ff\n",
         &s);
    assert_int_equal(s.label_count, 3);
    assert_string_equal(s.labels[0].text, "O");
    assert_vec3_near(s.labels[0].at, rast_vec3_make(0, 0, -2), 0.0);
    assert_true(s.labels[0].color.r == 1 && s.labels[0].color.g == 1 && s.labels[0].color.b == 1);
    assert_string_equal(s.labels[1].text, "x'");
    assert_near(s.labels[1].color.g, 0.45, 0.0);
    assert_string_equal(s.labels[2].text, "P (1, 2)");
    assert_near(s.labels[2].color.r, 0x8c / 255.0, 1e-12);
    assert_int_equal(s.labels[2].loc.line, 5);
    rast_scene_free(&s);
}

static void the_box_sits_beside_the_point(void **state)
{
    (void)state;
    rast_scene s;
    load(HEAD "label \"Ag\" at 0 0 -2\n", &s);
    rast_label_box b;
    rast_error err = {0};
    assert_ok(rast_label_boxes(&s, &b, &err));
    assert_true(b.shown);
    /* Two glyphs: 2 x 6 - 1 wide, padding 2 and outline 1 each side. */
    assert_int_equal(b.w, 2 * RAST_LABEL_ADVANCE - 1 + 2 * RAST_LABEL_PAD + 2);
    assert_int_equal(b.h, RAST_LABEL_GLYPH_H + 2 * RAST_LABEL_PAD + 2);
    assert_int_equal(b.x, 32 + RAST_LABEL_OFFSET);
    assert_int_equal(b.y + b.h - 1, 23 - RAST_LABEL_OFFSET);
    rast_scene_free(&s);
}

static void the_box_stays_inside_the_image(void **state)
{
    (void)state;
    rast_scene s;
    /* (1.9, 1.9, -2) is at window (62.4, 46.8), near the top right corner. */
    load(HEAD "label \"edge\" at 1.9 1.9 -2\n", &s);
    rast_label_box b;
    rast_error err = {0};
    assert_ok(rast_label_boxes(&s, &b, &err));
    assert_true(b.shown);
    assert_int_equal(b.x + b.w, 64);
    assert_int_equal(b.y, 0);
    rast_scene_free(&s);
}

static void the_label_is_drawn_over_the_picture(void **state)
{
    (void)state;
    rast_scene s;
    /* A white quad under the label: the label covers it, whatever depth. */
    load(HEAD "object quad {\n color 1 1 1\n scale 4\n translate -2 -2 -1.5\n}\n"
              "label \"A\" at 0 0 -2 1 1 0\n",
         &s);
    rast_framebuffer fb;
    render(&s, &fb);
    int x = 32 + RAST_LABEL_OFFSET, bottom = 23 - RAST_LABEL_OFFSET;
    int top = bottom - (RAST_LABEL_GLYPH_H + 2 * RAST_LABEL_PAD + 2) + 1;
    assert_int_equal(pixel(&fb, x, top), 0xd8d8d8);    /* outline */
    assert_int_equal(pixel(&fb, x, bottom), 0xd8d8d8); /* outline */
    assert_int_equal(pixel(&fb, x + 1, top + 1), 0x141414);
    /* 'A' row 0 is .###. from the text's corner (x + 3, top + 3). */
    int gx = x + 1 + RAST_LABEL_PAD, gy = top + 1 + RAST_LABEL_PAD;
    assert_int_equal(pixel(&fb, gx, gy), 0x141414);
    assert_int_equal(pixel(&fb, gx + 1, gy), 0xffff00);
    assert_int_equal(pixel(&fb, gx + 3, gy), 0xffff00);
    assert_int_equal(pixel(&fb, gx + 4, gy), 0x141414);
    /* Row 3 is #####. */
    for (int k = 0; k < 5; k++) {
        assert_int_equal(pixel(&fb, gx + k, gy + 3), 0xffff00);
    }
    /* Outside the box the picture is the scene's. */
    assert_int_equal(pixel(&fb, x - 1, top), 0xffffff);
    assert_int_equal(pixel(&fb, 0, 0), 0xffffff);
    rast_framebuffer_free(&fb);
    rast_scene_free(&s);
}

static void a_point_outside_the_volume_has_no_label(void **state)
{
    (void)state;
    rast_scene s;
    load(HEAD "label \"behind\" at 0 0 2\nlabel \"beyond far\" at 0 0 -20\n", &s);
    rast_label_box b[2];
    rast_error err = {0};
    assert_ok(rast_label_boxes(&s, b, &err));
    assert_false(b[0].shown);
    assert_false(b[1].shown);
    rast_framebuffer fb;
    render(&s, &fb);
    for (int y = 0; y < 48; y++) {
        for (int x = 0; x < 64; x++) {
            assert_int_equal(pixel(&fb, x, y), 0xffffff);
        }
    }
    rast_framebuffer_free(&fb);
    rast_scene_free(&s);
}

static void the_font_and_the_contrast_rule(void **state)
{
    (void)state;
    for (int c = 32; c < 127; c++) {
        assert_true(rast_label_glyph_known((char)c));
    }
    assert_false(rast_label_glyph_known('\t'));
    assert_false(rast_label_glyph_known((char)0xc3));
    assert_int_equal(rast_label_glyph_row(' ', 3), 0);
    assert_int_equal(rast_label_glyph_row('I', 0), 0x0e); /* .###. */
    assert_int_equal(rast_label_glyph_row('g', 8), 0x0e); /* its descender */
    assert_int_equal(rast_label_glyph_row('I', 8), 0);
    unsigned any = 0;
    for (int c = 33; c < 127; c++) {
        unsigned glyph = 0;
        for (int r = 0; r < RAST_LABEL_GLYPH_H; r++) {
            glyph |= rast_label_glyph_row((char)c, r);
        }
        assert_true(glyph != 0 && glyph < 32); /* every glyph has ink, 5 columns */
        any |= glyph;
    }
    assert_int_equal(any, 0x1f);
    /* Grey 20 decodes to (20 / 255 + 0.055) / 1.055 to the power 2.4. */
    double fill = pow((20 / 255.0 + 0.055) / 1.055, 2.4);
    assert_near(rast_label_luminance((rast_color){1, 1, 1, 1}), 1.0, 1e-12);
    assert_near(rast_label_luminance((rast_color){0.02, 0.02, 0.02, 1}), 0.02 / 12.92, 1e-15);
    assert_near(rast_label_contrast((rast_color){1, 1, 1, 1}), 1.05 / (fill + 0.05), 1e-12);
    assert_true(rast_label_contrast((rast_color){0, 0, 1, 1}) < RAST_LABEL_MIN_CONTRAST);
    assert_true(rast_label_contrast((rast_color){1, 0.45, 0.45, 1}) >= RAST_LABEL_MIN_CONTRAST);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_statement_fills_the_model),
        cmocka_unit_test(the_box_sits_beside_the_point),
        cmocka_unit_test(the_box_stays_inside_the_image),
        cmocka_unit_test(the_label_is_drawn_over_the_picture),
        cmocka_unit_test(a_point_outside_the_volume_has_no_label),
        cmocka_unit_test(the_font_and_the_contrast_rule),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
