/*
 * The image comparison (rast/diff.h): each class, each limit, masks, the
 * statistics and reports, and the controls a judge of image tests must get
 * right. The negative controls are real rendering bugs in miniature and must
 * FAIL; the positive controls are harmless rounding and must PASS.
 */
#include "check.h"

#include "rast/diff.h"
#include "rast/image.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- drawing in PNG coordinates (top-left origin, y down) ------------------ */

static uint8_t *at(rast_image *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
}

static void set(rast_image *img, int x, int y, int r, int g, int b, int a)
{
    uint8_t *p = at(img, x, y);
    p[0] = (uint8_t)r;
    p[1] = (uint8_t)g;
    p[2] = (uint8_t)b;
    p[3] = (uint8_t)a;
}

static void rect(rast_image *img, int x0, int y0, int w, int h, int r, int g, int b, int a)
{
    for (int y = y0; y < y0 + h; y++) {
        for (int x = x0; x < x0 + w; x++) {
            set(img, x, y, r, g, b, a);
        }
    }
}

static rast_image flat(int w, int h, int v)
{
    rast_image img;
    assert_ok(rast_image_init(&img, w, h, NULL));
    rect(&img, 0, 0, w, h, v, v, v, 255);
    return img;
}

/* A flat grey picture with something drawn (a dark 3x3 square in the
 * bottom-right corner), so that it is not empty. */
static rast_image scene(int w, int h)
{
    rast_image img = flat(w, h, 100);
    rect(&img, w - 3, h - 3, 3, 3, 20, 20, 20, 255);
    return img;
}

/* Black left of column `edge`, white from it on: a vertical edge. */
static rast_image split(int w, int h, int edge)
{
    rast_image img = flat(w, h, 0);
    rect(&img, edge, 0, w - edge, h, 255, 255, 255, 255);
    return img;
}

static rast_image copy(const rast_image *src)
{
    rast_image img;
    assert_ok(rast_image_init(&img, src->width, src->height, NULL));
    memcpy(img.rgba, src->rgba, (size_t)src->width * (size_t)src->height * 4);
    return img;
}

static rast_diff_policy strict(void)
{
    rast_diff_policy p;
    rast_diff_policy_default(&p);
    return p;
}

static rast_diff_result compare(const rast_image *e, const rast_image *a, const rast_diff_policy *p)
{
    rast_diff_result r;
    rast_error err;
    rast_status st = rast_diff_compare(e, a, p, &r, &err);
    if (st != RAST_OK) {
        fail_msg("compare: %s", err.message);
    }
    return r;
}

static int class_at(const rast_diff_result *r, int x, int y)
{
    return r->classes[(size_t)y * (size_t)r->width + (size_t)x];
}

/* ---- positive controls --------------------------------------------------------- */

static void identical_images_pass(void **state)
{
    (void)state;
    rast_image e = split(16, 12, 5), a = copy(&e);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.reasons, 0);
    assert_int_equal(r.counts[RAST_DIFF_IDENTICAL], 16 * 12);
    assert_int_equal(r.compared, 16 * 12);
    assert_int_equal(r.max_delta, 0);
    assert_true(isinf(r.psnr));
    assert_near(r.mae, 0.0, 0.0);
    assert_int_equal(r.worst_count, 0);
    assert_int_equal(r.cluster_total, 0);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static void off_by_one_everywhere_passes(void **state)
{
    (void)state;
    rast_image e = split(24, 24, 9), a = copy(&e);
    for (int y = 0; y < 24; y++) {
        for (int x = 0; x < 24; x++) {
            uint8_t *q = at(&a, x, y);
            for (int k = 0; k < 4; k++) {
                q[k] = (uint8_t)(q[k] == 255 ? 254 : q[k] + 1); /* alpha too */
            }
        }
    }
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_WITHIN], 24 * 24);
    assert_int_equal(r.max_delta, 1);
    assert_near(r.mae, 1.0, 0.0);
    assert_near(r.psnr, 10.0 * log10(255.0 * 255.0), 1e-9);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* Moving the edge by one pixel in a few rows far apart: a rounding tie. */
static void scattered_edge_shifts_pass(void **state)
{
    (void)state;
    rast_image e = split(64, 64, 32), a = copy(&e);
    const int rows[3] = {5, 30, 55};
    for (int i = 0; i < 3; i++) {
        set(&a, 32, rows[i], 0, 0, 0, 255); /* the edge one pixel right here */
    }
    set(&a, 20, 20, 1, 1, 1, 255); /* and rounding in the flat part */
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_SHIFTED], 3);
    assert_int_equal(r.counts[RAST_DIFF_WITHIN], 1);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 0);
    assert_int_equal(r.worst_window_count, 1);
    assert_int_equal(r.shift_budget, 4); /* 0.1 % of 4096, rounded down */
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* ---- negative controls ----------------------------------------------------------- */

/* One pixel changed in a flat area. The changed pixel IS on an edge in the
 * actual image, and the expected colour is found next to it there; only the
 * check the other way (the actual colour near it in expected) rejects it. */
static void one_pixel_changed_in_flat_area_fails(void **state)
{
    (void)state;
    rast_image e = scene(32, 32), a = copy(&e);
    set(&a, 10, 7, 140, 100, 100, 255);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_PIXELS);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 1);
    assert_int_equal(class_at(&r, 10, 7), RAST_DIFF_FAILING);
    assert_int_equal(r.cluster_total, 1);
    assert_int_equal(r.clusters[0].x, 10);
    assert_int_equal(r.clusters[0].y, 7);
    assert_int_equal(r.clusters[0].w, 1);
    assert_int_equal(r.clusters[0].pixels, 1);
    assert_int_equal(r.worst[0].x, 10);
    assert_int_equal(r.worst[0].y, 7);
    assert_int_equal(r.worst[0].delta, 40);
    assert_int_equal(r.worst[0].actual[0], 140);
    assert_int_equal(r.worst[0].expected[0], 100);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* An edge moved by one pixel along its whole length: every moved pixel
 * alone looks like a shift, but 8 of them line up in every window. */
static void edge_moved_along_whole_length_fails(void **state)
{
    (void)state;
    rast_image e = split(64, 64, 32), a = split(64, 64, 33);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_SHIFTED], 64);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 0);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_BUDGET | RAST_DIFF_FAIL_WINDOW);
    assert_int_equal(r.worst_window_count, 8);
    assert_int_equal(r.worst_window.x, 25); /* the first window holding column 32 */
    assert_int_equal(r.worst_window.y, 0);
    rast_diff_result_free(&r);
    /* A budget large enough for all of them: the window still rejects it. */
    p.shift_budget_is_ratio = false;
    p.shift_budget_count = 1000;
    r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_WINDOW);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* A flat area off by 2 LSB: beyond t, and no edge to excuse it. */
static void flat_area_off_by_two_fails(void **state)
{
    (void)state;
    rast_image e = flat(32, 32, 100), a = flat(32, 32, 102);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 32 * 32);
    assert_int_equal(r.cluster_total, 1);
    assert_int_equal(r.clusters[0].w, 32);
    assert_int_equal(r.clusters[0].h, 32);
    rast_diff_result_free(&r);
    rast_image_free(&a);
    /* Only a patch: its border is an edge in actual, yet still fails. */
    a = copy(&e);
    rect(&a, 8, 8, 10, 10, 102, 102, 102, 255);
    r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 100);
    assert_int_equal(r.counts[RAST_DIFF_SHIFTED], 0);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static void alpha_only_change_fails(void **state)
{
    (void)state;
    rast_image e = scene(16, 16), a = copy(&e);
    rect(&a, 4, 4, 6, 6, 100, 100, 100, 200);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 36);
    assert_int_equal(r.max_delta, 55);
    rast_diff_result_free(&r);
    /* Alpha off by one is within tolerance, like any channel. */
    rect(&a, 4, 4, 6, 6, 100, 100, 100, 254);
    r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_WITHIN], 36);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* The empty-image rule is an option (fail_empty), off by default: a flat
 * grey reference against a copy with a few pixels 1 LSB off passes. With
 * the rule, an empty image against a drawn one fails, even when what was
 * drawn is so faint that every pixel is within tolerance. */
static void empty_image_rule_is_an_option(void **state)
{
    (void)state;
    rast_image grey = flat(32, 32, 128), lsb = copy(&grey);
    rect(&lsb, 4, 4, 2, 2, 129, 129, 129, 255);
    rast_diff_policy p = strict();
    p.tolerance = 5;
    rast_diff_result r = compare(&grey, &lsb, &p);
    assert_true(r.pass);
    assert_true(r.expected_empty); /* still reported */
    assert_false(r.actual_empty);
    rast_diff_result_free(&r);
    p.fail_empty = true;
    r = compare(&grey, &lsb, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_EMPTY);
    rast_diff_result_free(&r);
    rast_image_free(&grey);
    rast_image_free(&lsb);
}

static void empty_image_against_drawn_fails_with_the_rule(void **state)
{
    (void)state;
    rast_image empty = flat(32, 32, 0), drawn = copy(&empty);
    rect(&drawn, 10, 10, 8, 8, 1, 1, 1, 255);
    rast_diff_policy p = strict();
    p.fail_empty = true;
    rast_diff_result r = compare(&drawn, &empty, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_EMPTY);
    assert_false(r.expected_empty);
    assert_true(r.actual_empty);
    rast_diff_result_free(&r);
    r = compare(&empty, &drawn, &p); /* either way round */
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_EMPTY);
    rast_diff_result_free(&r);
    /* A bold drawing fails for its pixels too. */
    rect(&drawn, 10, 10, 8, 8, 200, 30, 30, 255);
    r = compare(&drawn, &empty, &p);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_EMPTY | RAST_DIFF_FAIL_PIXELS);
    rast_diff_result_free(&r);
    /* Two empty images of one colour pass. */
    rast_image empty2 = copy(&empty);
    r = compare(&empty, &empty2, &p);
    assert_true(r.pass);
    assert_true(r.expected_empty && r.actual_empty);
    rast_diff_result_free(&r);
    rast_image_free(&empty);
    rast_image_free(&empty2);
    rast_image_free(&drawn);
}

/* ---- 16-bit images ---------------------------------------------------------------- */

static uint16_t *at16(rast_image16 *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
}

static void set16(rast_image16 *img, int x, int y, int v)
{
    uint16_t *p = at16(img, x, y);
    p[0] = p[1] = p[2] = (uint16_t)v;
    p[3] = (uint16_t)((1 << img->bits) - 1);
}

/* Grey v everywhere, a square of 50000 (or 195 at 8 bits) in the corner. */
static rast_image16 flat16(int w, int h, int bits, int v)
{
    rast_image16 img;
    assert_ok(rast_image16_init(&img, w, h, bits, NULL));
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            set16(&img, x, y, (x < 3 && y < 3) ? (bits == 16 ? 50000 : 195) : v);
        }
    }
    return img;
}

static rast_diff_result compare16(const rast_image16 *e, const rast_image16 *a,
                                  const rast_diff_policy *p)
{
    rast_diff_result r;
    rast_error err;
    if (rast_diff_compare16(e, a, p, &r, &err) != RAST_OK) {
        fail_msg("compare16: %s", err.message);
    }
    return r;
}

/* Two depth pictures 200/65535 apart: 200 LSB at 16 bits, not "1". */
static void sixteen_bit_images_compare_at_16_bits(void **state)
{
    (void)state;
    rast_image16 e = flat16(16, 16, 16, 30000), a = flat16(16, 16, 16, 30000);
    set16(&a, 10, 10, 30200);
    rast_diff_policy p = strict();
    rast_diff_result r = compare16(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.bits, 16);
    assert_int_equal(r.max_value, 65535);
    assert_int_equal(r.max_delta, 200);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 1);
    assert_int_equal(r.worst[0].expected[0], 30000);
    assert_int_equal(r.worst[0].actual[0], 30200);
    assert_near(r.mae, 600.0 / (4.0 * 256.0), 1e-12); /* three channels of 200 */
    assert_near(r.psnr, 10.0 * log10(65535.0 * 65535.0 / (3.0 * 40000.0 / 1024.0)), 1e-9);
    rast_diff_result_free(&r);
    p.tolerance = 200; /* in LSB of 16 bits */
    r = compare16(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_WITHIN], 1);
    rast_diff_result_free(&r);
    p.tolerance = 199;
    r = compare16(&e, &a, &p);
    assert_false(r.pass);
    rast_diff_result_free(&r);
    rast_image16_free(&e);
    rast_image16_free(&a);
}

/* A fraction of full scale: t = floor(ppb * max / 10^9) at either depth. */
static void tolerance_fraction_of_full_scale(void **state)
{
    (void)state;
    rast_image16 e = flat16(8, 8, 16, 30000), a = flat16(8, 8, 16, 30000);
    set16(&a, 5, 5, 30262);
    rast_diff_policy p = strict();
    p.tolerance_is_fraction = true;
    p.tolerance_ppb = 4000000; /* 0.004 * 65535 = 262.14 */
    rast_diff_result r = compare16(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.tolerance, 262);
    assert_int_equal(r.edge_threshold, 262);
    rast_diff_result_free(&r);
    set16(&a, 5, 5, 30263);
    r = compare16(&e, &a, &p);
    assert_false(r.pass);
    rast_diff_result_free(&r);
    rast_image16_free(&e);
    rast_image16_free(&a);
    /* The same fraction at 8 bits: 0.004 * 255 = 1.02 -> 1. */
    rast_image e8 = flat(8, 8, 100), a8 = copy(&e8);
    set(&a8, 5, 5, 101, 100, 100, 255);
    r = compare(&e8, &a8, &p);
    assert_true(r.pass);
    assert_int_equal(r.tolerance, 1);
    rast_diff_result_free(&r);
    p.tolerance_ppb = RAST_DIFF_PPB; /* the whole scale */
    set(&a8, 5, 5, 0, 255, 0, 0);
    r = compare(&e8, &a8, &p);
    assert_true(r.pass);
    assert_int_equal(r.tolerance, 255);
    rast_diff_result_free(&r);
    rast_image_free(&e8);
    rast_image_free(&a8);
}

/* 8-bit against 16-bit is an error unless allowed; then the 16-bit image is
 * rounded to 8 bits and the comparison is at 8 bits. */
static void depth_mismatch_is_an_error_unless_allowed(void **state)
{
    (void)state;
    rast_image16 deep = flat16(8, 8, 16, 30000), shallow = flat16(8, 8, 8, 117);
    rast_diff_policy p = strict();
    rast_diff_result r;
    rast_error err;
    assert_int_equal(rast_diff_compare16(&deep, &shallow, &p, &r, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "16 bits per sample"));
    rast_diff_result_free(&r);
    p.allow_depth_mismatch = true;
    r = compare16(&deep, &shallow, &p);
    assert_true(r.pass); /* 30000 -> 117, 50000 -> 195 */
    assert_int_equal(r.bits, 8);
    assert_int_equal(r.expected_bits, 16);
    assert_int_equal(r.actual_bits, 8);
    assert_int_equal(r.counts[RAST_DIFF_IDENTICAL], 64);
    rast_diff_result_free(&r);
    set16(&shallow, 4, 4, 119); /* 2 LSB of 8 bits off */
    r = compare16(&shallow, &deep, &p);
    assert_false(r.pass);
    assert_int_equal(r.max_delta, 2);
    rast_diff_result_free(&r);
    rast_image16_free(&deep);
    rast_image16_free(&shallow);
}

/* A tolerance or threshold beyond the depth's largest sample is an error. */
static void tolerance_beyond_the_depth_is_an_error(void **state)
{
    (void)state;
    rast_image16 e = flat16(4, 4, 16, 0);
    rast_image e8 = flat(4, 4, 0);
    rast_diff_policy p = strict();
    rast_diff_result r;
    rast_error err;
    p.tolerance = 300;
    assert_int_equal(rast_diff_compare(&e8, &e8, &p, &r, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "tolerance 300 is beyond 255"));
    rast_diff_result_free(&r);
    r = compare16(&e, &e, &p); /* fine at 16 bits */
    assert_true(r.pass);
    rast_diff_result_free(&r);
    p = strict();
    p.edge_threshold = 256;
    assert_int_equal(rast_diff_compare(&e8, &e8, &p, &r, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "edge threshold 256"));
    rast_diff_result_free(&r);
    p = strict();
    p.tolerance = 65536;
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    p = strict();
    p.tolerance_is_fraction = true;
    p.tolerance_ppb = RAST_DIFF_PPB + 1;
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    rast_image16_free(&e);
    rast_image_free(&e8);
}

/* ---- anti-aliasing ---------------------------------------------------------------- */

/* Black left of x = 11, white right of it, a one-pixel ramp of grey `ramp`
 * at x = 11: an anti-aliased vertical edge. */
static rast_image ramp_edge(int ramp)
{
    rast_image img = split(24, 16, 12);
    rect(&img, 11, 0, 1, 16, ramp, ramp, ramp, 255);
    return img;
}

/* The ramp drawn in another grey: failing as it stands (no match within
 * t anywhere near), accepted as anti-aliased when asked, and then counted
 * against neither the budget nor the window. */
static void antialiased_ramp_is_accepted_when_asked(void **state)
{
    (void)state;
    rast_image e = ramp_edge(128), a = ramp_edge(100);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 16);
    rast_diff_result_free(&r);
    p.antialiasing = true;
    r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_ANTIALIASED], 16);
    assert_int_equal(class_at(&r, 11, 7), RAST_DIFF_ANTIALIASED);
    assert_int_equal(r.worst_window_count, 0);
    rast_image pic; /* green in the middle panel */
    assert_ok(rast_diff_image(&e, &a, &r, &pic, NULL));
    assert_memory_equal(at(&pic, 24 + 11, 7), ((const uint8_t[4]){96, 200, 96, 255}), 4);
    rast_image_free(&pic);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* Anti-aliased in either image: a hard edge in expected, a ramp pixel in
 * actual (which only the actual image shows as a ramp). */
static void antialiased_in_either_image(void **state)
{
    (void)state;
    rast_image e = split(24, 16, 12), a = copy(&e);
    set(&a, 11, 7, 128, 128, 128, 255); /* one ramp pixel on the hard edge */
    rast_diff_policy p = strict();
    p.antialiasing = true;
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 11, 7), RAST_DIFF_ANTIALIASED);
    rast_diff_result_free(&r);
    r = compare(&a, &e, &p); /* the other way round */
    assert_int_equal(class_at(&r, 11, 7), RAST_DIFF_ANTIALIASED);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* What the detector must not excuse: a stray pixel in a flat area (8 equal
 * neighbours in expected; in actual no neighbour brighter than it), a
 * hard edge moved by one pixel (5 equal neighbours either side), and a
 * ramp whose dark side is not flat (its darkest neighbour has no more than
 * 2 equal neighbours). */
static void antialiasing_rejects_what_is_not_a_ramp(void **state)
{
    (void)state;
    rast_diff_policy p = strict();
    p.antialiasing = true;
    rast_image e = scene(16, 16), a = copy(&e);
    set(&a, 5, 5, 200, 200, 200, 255);
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 5, 5), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);

    e = split(64, 64, 32);
    a = split(64, 64, 33);
    r = compare(&e, &a, &p);
    assert_int_equal(r.counts[RAST_DIFF_ANTIALIASED], 0);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_BUDGET | RAST_DIFF_FAIL_WINDOW);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);

    e = ramp_edge(128);
    a = ramp_edge(100);
    for (int y = 0; y < 16; y++) { /* the dark side becomes a checkerboard */
        for (int x = 0; x < 11; x++) {
            int v = ((x + y) & 1) ? 0 : 40;
            set(&e, x, y, v, v, v, 255);
            set(&a, x, y, v, v, v, 255);
        }
    }
    r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 11, 7), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* A ramp pixel has at most 2 equal neighbours: where the ramp is two pixels
 * wide in both images, (11, 7) has 3 and is not anti-aliased, while the
 * ramp further down still is. */
static void antialiased_pixel_has_at_most_two_equal_neighbours(void **state)
{
    (void)state;
    rast_image e = ramp_edge(128), a = ramp_edge(100);
    set(&e, 10, 7, 128, 128, 128, 255);
    set(&a, 10, 7, 100, 100, 100, 255);
    rast_diff_policy p = strict();
    p.antialiasing = true;
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 11, 7), RAST_DIFF_FAILING);
    assert_int_equal(class_at(&r, 11, 12), RAST_DIFF_ANTIALIASED);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* ---- the classes, one by one ------------------------------------------------------ */

static void every_class_in_one_comparison(void **state)
{
    (void)state;
    rast_image e = split(32, 32, 8), a = copy(&e);
    set(&a, 8, 5, 0, 0, 0, 255);         /* edge moved here: shift-accepted */
    set(&a, 20, 20, 254, 255, 255, 255); /* within tolerance */
    set(&a, 25, 25, 200, 255, 255, 255); /* flat, beyond t: failing */
    set(&a, 2, 28, 90, 90, 90, 255);     /* masked away */
    rast_diff_policy p = strict();
    p.mask_count = 1;
    p.masks[0] = (rast_diff_rect){0, 27, 4, 4};
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 8, 5), RAST_DIFF_SHIFTED);
    assert_int_equal(class_at(&r, 20, 20), RAST_DIFF_WITHIN);
    assert_int_equal(class_at(&r, 25, 25), RAST_DIFF_FAILING);
    assert_int_equal(class_at(&r, 2, 28), RAST_DIFF_MASKED);
    assert_int_equal(class_at(&r, 0, 0), RAST_DIFF_IDENTICAL);
    assert_int_equal(r.counts[RAST_DIFF_SHIFTED], 1);
    assert_int_equal(r.counts[RAST_DIFF_WITHIN], 1);
    assert_int_equal(r.counts[RAST_DIFF_FAILING], 1);
    assert_int_equal(r.counts[RAST_DIFF_MASKED], 16);
    assert_int_equal(r.counts[RAST_DIFF_IDENTICAL], 32 * 32 - 19);
    assert_int_equal(r.compared, 32 * 32 - 16);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_PIXELS);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* A pixel beyond t on an edge but with no match within r fails; a larger
 * radius finds the match. */
static void shift_needs_a_match_within_the_radius(void **state)
{
    (void)state;
    rast_image e = split(32, 16, 10), a = copy(&e);
    set(&a, 10, 4, 0, 0, 0, 255);
    set(&a, 11, 4, 0, 0, 0, 255); /* moved two pixels in this row */
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    /* (11,4): expected white, actual black; the nearest black in expected
     * is 2 away (x = 9). */
    assert_int_equal(class_at(&r, 10, 4), RAST_DIFF_SHIFTED);
    assert_int_equal(class_at(&r, 11, 4), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    p.radius = 2;
    r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 11, 4), RAST_DIFF_SHIFTED);
    rast_diff_result_free(&r);
    /* Radius 0 accepts no shift at all. */
    p.radius = 0;
    r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 10, 4), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* "On an edge" is measured against the edge threshold. */
static void edge_threshold_decides_what_is_an_edge(void **state)
{
    (void)state;
    /* A soft edge: 100 | 110, and in actual it moved by one at row 3. */
    rast_image e = flat(16, 8, 100), a;
    rect(&e, 8, 0, 8, 8, 110, 110, 110, 255);
    a = copy(&e);
    set(&a, 8, 3, 100, 100, 100, 255);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 8, 3), RAST_DIFF_SHIFTED);
    rast_diff_result_free(&r);
    p.edge_threshold = 10; /* a step of 10 is no longer an edge */
    r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 8, 3), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* ---- the limits ------------------------------------------------------------------- */

static rast_image edge_with_shifts(const int *rows, int n)
{
    rast_image a = split(64, 64, 32);
    for (int i = 0; i < n; i++) {
        set(&a, 32, rows[i], 0, 0, 0, 255);
    }
    return a;
}

static void shift_budget_is_exact(void **state)
{
    (void)state;
    rast_image e = split(64, 64, 32);
    const int rows[5] = {2, 15, 28, 41, 54};
    rast_image four = edge_with_shifts(rows, 4), five = edge_with_shifts(rows, 5);
    rast_diff_policy p = strict(); /* 0.1 % of 4096 = 4.096 */
    rast_diff_result r = compare(&e, &four, &p);
    assert_true(r.pass);
    rast_diff_result_free(&r);
    r = compare(&e, &five, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_BUDGET);
    rast_diff_result_free(&r);
    p.shift_budget_ppm = 1221; /* 5.001 pixels */
    r = compare(&e, &five, &p);
    assert_true(r.pass);
    rast_diff_result_free(&r);
    p.shift_budget_is_ratio = false;
    p.shift_budget_count = 4;
    r = compare(&e, &five, &p);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_BUDGET);
    rast_diff_result_free(&r);
    p.shift_budget_count = 5;
    r = compare(&e, &five, &p);
    assert_true(r.pass);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&four);
    rast_image_free(&five);
}

/* K shifts in one 8x8 window pass; K + 1 fail, wherever the window is
 * (sliding, not aligned tiles: rows 6..10 straddle two tiles). */
static void window_limit_slides(void **state)
{
    (void)state;
    rast_image e = split(64, 64, 32);
    const int rows[5] = {6, 7, 8, 9, 10};
    rast_image four = edge_with_shifts(rows, 4), five = edge_with_shifts(rows, 5);
    rast_diff_policy p = strict();
    p.shift_budget_is_ratio = false;
    p.shift_budget_count = 100;
    rast_diff_result r = compare(&e, &four, &p);
    assert_true(r.pass);
    assert_int_equal(r.worst_window_count, 4);
    rast_diff_result_free(&r);
    r = compare(&e, &five, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_WINDOW);
    assert_int_equal(r.worst_window_count, 5);
    assert_int_equal(r.worst_window.y, 3); /* rows 3..10 hold all five */
    assert_int_equal(r.worst_window.w, 8);
    rast_diff_result_free(&r);
    p.window_max = 5;
    r = compare(&e, &five, &p);
    assert_true(r.pass);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&four);
    rast_image_free(&five);
}

/* ---- masks --------------------------------------------------------------------------- */

/* Masks are in PNG coordinates: y = 0 is the top row. */
static void masks_use_the_png_top_left_origin(void **state)
{
    (void)state;
    rast_image e = flat(20, 10, 50), a = copy(&e);
    set(&a, 3, 1, 250, 50, 50, 255); /* near the top as a viewer shows it */
    rast_diff_policy p = strict();
    p.mask_count = 1;
    p.masks[0] = (rast_diff_rect){2, 0, 3, 3};
    rast_diff_result r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_MASKED], 9);
    rast_diff_result_free(&r);
    p.masks[0] = (rast_diff_rect){2, 7, 3, 3}; /* the same place counted from the bottom */
    r = compare(&e, &a, &p);
    assert_false(r.pass);
    rast_diff_result_free(&r);
    /* A mask reaching beyond the image is clipped; one covering it all
     * leaves nothing to compare, which fails. */
    p.masks[0] = (rast_diff_rect){-5, -5, 100, 100};
    r = compare(&e, &a, &p);
    assert_int_equal(r.counts[RAST_DIFF_MASKED], 200);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_NOTHING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* Masks in window coordinates: origin at the bottom-left pixel, y up. The
 * pixel at image (3, 1) of a 10-high image is window (3, 8). */
static void masks_in_window_coordinates(void **state)
{
    (void)state;
    rast_image e = flat(20, 10, 50), a = copy(&e);
    set(&a, 3, 1, 250, 50, 50, 255);
    rast_diff_policy p = strict();
    assert_ok(
        rast_diff_policy_add_mask(&p, (rast_diff_rect){2, 7, 3, 3}, RAST_DIFF_WINDOW_COORDS, NULL));
    rast_diff_result r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_MASKED], 9);
    assert_int_equal(class_at(&r, 2, 0), RAST_DIFF_MASKED); /* window rows 7..9 = image 2..0 */
    assert_int_equal(class_at(&r, 2, 2), RAST_DIFF_MASKED);
    assert_int_equal(class_at(&r, 2, 3), RAST_DIFF_IDENTICAL);
    rast_diff_result_free(&r);
    p.masks[0] = (rast_diff_rect){2, 0, 3, 3}; /* window rows 0..2: the bottom of the image */
    r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(class_at(&r, 2, 9), RAST_DIFF_MASKED);
    rast_diff_result_free(&r);
    /* Clipped like image masks: one reaching above the top. */
    p.masks[0] = (rast_diff_rect){0, 8, 5, 100};
    r = compare(&e, &a, &p);
    assert_true(r.pass);
    assert_int_equal(r.counts[RAST_DIFF_MASKED], 10);
    rast_diff_result_free(&r);
    /* No more than RAST_DIFF_MAX_MASKS. */
    for (int i = p.mask_count; i < RAST_DIFF_MAX_MASKS; i++) {
        assert_ok(rast_diff_policy_add_mask(&p, (rast_diff_rect){0, 0, 1, 1},
                                            RAST_DIFF_IMAGE_COORDS, NULL));
    }
    assert_int_equal(
        rast_diff_policy_add_mask(&p, (rast_diff_rect){0, 0, 1, 1}, RAST_DIFF_IMAGE_COORDS, NULL),
        RAST_ELIMIT);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* Masked pixels take no part: they neither make edges nor match. */
static void masked_pixels_are_not_neighbours(void **state)
{
    (void)state;
    rast_image e = flat(16, 16, 0), a = copy(&e);
    /* In expected a white pixel at (5,5) sits next to (6,5); in actual
     * (6,5) turned white. Unmasked, (6,5) is a shift of that pixel. */
    set(&e, 5, 5, 255, 255, 255, 255);
    set(&a, 5, 5, 255, 255, 255, 255);
    set(&a, 6, 5, 255, 255, 255, 255);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 6, 5), RAST_DIFF_SHIFTED);
    rast_diff_result_free(&r);
    p.mask_count = 1;
    p.masks[0] = (rast_diff_rect){5, 5, 1, 1};
    r = compare(&e, &a, &p);
    assert_int_equal(class_at(&r, 6, 5), RAST_DIFF_FAILING);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* ---- statistics, clusters, worst pixels ------------------------------------------------ */

static void psnr_and_mae_from_integer_sums(void **state)
{
    (void)state;
    rast_image e = flat(2, 2, 0), a = copy(&e);
    set(&a, 1, 1, 255, 0, 0, 255);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(r.sum_abs, 255);
    assert_int_equal(r.sum_sq, 255 * 255);
    assert_near(r.mae, 255.0 / 16.0, 1e-12);
    assert_near(r.psnr, 10.0 * log10(16.0), 1e-12);
    assert_int_equal(r.max_delta, 255);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static void clusters_are_8_connected_largest_first(void **state)
{
    (void)state;
    rast_image e = flat(20, 20, 0), a = copy(&e);
    set(&a, 2, 2, 90, 0, 0, 255);   /* a single pixel, found first */
    set(&a, 10, 10, 90, 0, 0, 255); /* three pixels joined corner to corner */
    set(&a, 11, 11, 90, 0, 0, 255);
    set(&a, 12, 12, 90, 0, 0, 255);
    set(&a, 15, 3, 90, 0, 0, 255); /* another single one */
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(r.cluster_total, 3);
    assert_int_equal(r.cluster_count, 3);
    assert_int_equal(r.clusters[0].pixels, 3);
    assert_int_equal(r.clusters[0].x, 10);
    assert_int_equal(r.clusters[0].y, 10);
    assert_int_equal(r.clusters[0].w, 3);
    assert_int_equal(r.clusters[0].h, 3);
    assert_int_equal(r.clusters[1].x, 2); /* ties keep the order found */
    assert_int_equal(r.clusters[2].x, 15);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static void clusters_and_worst_pixels_are_capped(void **state)
{
    (void)state;
    rast_image e = flat(64, 64, 0), a = copy(&e);
    int n = 0;
    for (int y = 1; y < 64; y += 3) {
        for (int x = 1; x < 64; x += 3) {
            set(&a, x, y, 10 + n % 200, 0, 0, 255);
            n++;
        }
    }
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_int_equal(r.cluster_total, n);
    assert_int_equal(r.cluster_count, RAST_DIFF_MAX_CLUSTERS);
    assert_int_equal(r.worst_count, RAST_DIFF_MAX_WORST);
    for (int i = 1; i < r.worst_count; i++) {
        assert_true(r.worst[i - 1].delta >= r.worst[i].delta);
    }
    assert_int_equal(r.worst[0].delta, 209);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* ---- errors and odd inputs ---------------------------------------------------------------- */

static void size_mismatch_is_a_result(void **state)
{
    (void)state;
    rast_image e = flat(8, 8, 0), a = flat(8, 9, 0);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    assert_false(r.pass);
    assert_int_equal(r.reasons, RAST_DIFF_FAIL_SIZE);
    assert_int_equal(r.actual_height, 9);
    assert_null(r.classes);
    rast_image pic;
    assert_ok(rast_diff_image(&e, &a, &r, &pic, NULL));
    assert_int_equal(pic.width, 24);
    assert_int_equal(pic.height, 9);
    rast_image_free(&pic);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static void bad_policy_and_images_are_errors(void **state)
{
    (void)state;
    rast_image e = flat(4, 4, 0);
    rast_diff_policy p = strict();
    rast_diff_result r;
    rast_error err;
    p.tolerance = 256;
    assert_int_equal(rast_diff_compare(&e, &e, &p, &r, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "tolerance"));
    p = strict();
    p.radius = -1;
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    p = strict();
    p.window = 0;
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    p = strict();
    p.shift_budget_ppm = 1000001;
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    p = strict();
    p.mask_count = 1;
    p.masks[0] = (rast_diff_rect){0, 0, 0, 5};
    assert_int_equal(rast_diff_policy_check(&p, &err), RAST_EINVAL);
    p = strict();
    rast_image none = {0};
    assert_int_equal(rast_diff_compare(&e, &none, &p, &r, &err), RAST_EINVAL);
    assert_null(r.classes);
    rast_diff_result_free(&r);
    assert_int_equal(rast_diff_policy_edge_threshold(&p), 1);
    rast_image_free(&e);
}

/* ---- the picture and the reports ----------------------------------------------------------------
 */

static void picture_is_expected_difference_actual(void **state)
{
    (void)state;
    rast_image e = split(32, 16, 8), a = copy(&e);
    set(&a, 8, 5, 0, 0, 0, 255);        /* shift-accepted */
    set(&a, 25, 12, 200, 0, 0, 255);    /* failing */
    set(&a, 20, 2, 254, 255, 255, 255); /* within */
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    rast_image pic;
    assert_ok(rast_diff_image(&e, &a, &r, &pic, NULL));
    assert_int_equal(pic.width, 96);
    assert_int_equal(pic.height, 16);
    /* left: expected as it is (opaque); right: actual */
    assert_memory_equal(at(&pic, 25, 12), at(&e, 25, 12), 4);
    assert_memory_equal(at(&pic, 64 + 25, 12), at(&a, 25, 12), 4);
    /* middle: red, yellow, faint blue, faded grey */
    assert_memory_equal(at(&pic, 32 + 25, 12), ((const uint8_t[4]){255, 0, 0, 255}), 4);
    assert_memory_equal(at(&pic, 32 + 8, 5), ((const uint8_t[4]){255, 215, 0, 255}), 4);
    const uint8_t *faint = at(&pic, 32 + 20, 2), *grey = at(&pic, 32 + 21, 2);
    assert_int_equal(faint[2], 255);
    assert_true(faint[0] < grey[0] && faint[0] > 150);
    assert_int_equal(grey[0], grey[1]);
    assert_int_equal(grey[0], 255);                /* white, faded, stays white */
    assert_int_equal(at(&pic, 32 + 0, 0)[0], 160); /* black fades to light grey */
    rast_image_free(&pic);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

static char *report(const rast_diff_result *r, const rast_diff_policy *p, bool json)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    assert_non_null(f);
    if (json) {
        rast_diff_write_json(f, r, p, "e.png", "a \"quoted\".png");
    } else {
        rast_diff_write_summary(f, r, p);
    }
    fclose(f);
    return buf;
}

static void reports_say_the_verdict(void **state)
{
    (void)state;
    rast_image e = scene(32, 32), a = copy(&e);
    set(&a, 10, 7, 140, 100, 100, 255);
    rast_diff_policy p = strict();
    rast_diff_result r = compare(&e, &a, &p);
    char *line = report(&r, &p, false);
    assert_non_null(strstr(line, "FAIL (failing_pixels) 32x32"));
    assert_non_null(strstr(line, "failing 1 in 1 clusters"));
    assert_non_null(strstr(line, "; 8-bit samples: max delta 40 of 255, MAE "));
    assert_null(strstr(line, "antialiased")); /* only when the mode is on */
    free(line);
    char *json = report(&r, &p, true);
    assert_non_null(strstr(json, "\"verdict\": \"FAIL\""));
    assert_non_null(strstr(json, "\"exit_code\": 1"));
    assert_non_null(strstr(json, "\"a \\\"quoted\\\".png\""));
    assert_non_null(strstr(json, "{\"x\": 10, \"y\": 7, \"w\": 1, \"h\": 1, \"pixels\": 1}"));
    assert_non_null(
        strstr(json, "\"expected\": [100, 100, 100, 255], \"actual\": [140, 100, 100, 255]"));
    assert_non_null(strstr(json, "\"percent\": 0.1000"));
    assert_non_null(strstr(json, "\"bit_depth\": 8,\n  \"max_value\": 255,\n"));
    assert_non_null(strstr(json, "\"width\": 32, \"height\": 32, \"bit_depth\": 8}"));
    assert_non_null(strstr(json, "\"tolerance\": 1, \"tolerance_float\": null,"));
    assert_non_null(strstr(json, "\"fail_empty\": false, \"antialiasing\": false, "
                                 "\"allow_depth_mismatch\": false, \"masks\": []"));
    assert_non_null(strstr(json, "\"antialiased\": 0, \"failing\": 1, "));
    free(json);
    rast_diff_result_free(&r);
    r = compare(&e, &e, &p);
    line = report(&r, &p, false);
    assert_true(strncmp(line, "PASS 32x32", 10) == 0);
    assert_non_null(strstr(line, "PSNR inf dB"));
    free(line);
    json = report(&r, &p, true);
    assert_non_null(strstr(json, "\"psnr_db\": null"));
    free(json);
    rast_diff_result_free(&r);
    rast_image_free(&e);
    rast_image_free(&a);
}

/* A 16-bit comparison reports in 16-bit units and says so. */
static void reports_give_the_bit_depth(void **state)
{
    (void)state;
    rast_image16 e = flat16(8, 8, 16, 30000), a = flat16(8, 8, 16, 30000);
    set16(&a, 6, 6, 30200);
    rast_diff_policy p = strict();
    p.tolerance_is_fraction = true;
    p.tolerance_ppb = 2500000; /* 0.0025 * 65535 = 163.8 */
    p.antialiasing = true;
    assert_ok(
        rast_diff_policy_add_mask(&p, (rast_diff_rect){0, 0, 1, 1}, RAST_DIFF_WINDOW_COORDS, NULL));
    rast_diff_result r = compare16(&e, &a, &p);
    char *line = report(&r, &p, false);
    assert_non_null(strstr(line, "antialiased 0, failing 1"));
    assert_non_null(strstr(line, "; 16-bit samples: max delta 200 of 65535, MAE "));
    free(line);
    char *json = report(&r, &p, true);
    assert_non_null(strstr(json, "\"bit_depth\": 16,\n  \"max_value\": 65535,\n"));
    assert_non_null(strstr(json, "\"tolerance\": 163, \"tolerance_float\": 0.0025, "));
    assert_non_null(strstr(json, "\"edge_threshold\": 163, "));
    assert_non_null(strstr(json, "\"max_delta\": 200,"));
    assert_non_null(strstr(json, "\"expected\": [30000, 30000, 30000, 65535], "
                                 "\"actual\": [30200, 30200, 30200, 65535]"));
    assert_non_null(strstr(json, "\"coords\": \"window\""));
    assert_non_null(strstr(json, "\"antialiasing\": true"));
    free(json);
    rast_diff_result_free(&r);
    rast_image16_free(&e);
    rast_image16_free(&a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(identical_images_pass),
        cmocka_unit_test(off_by_one_everywhere_passes),
        cmocka_unit_test(scattered_edge_shifts_pass),
        cmocka_unit_test(one_pixel_changed_in_flat_area_fails),
        cmocka_unit_test(edge_moved_along_whole_length_fails),
        cmocka_unit_test(flat_area_off_by_two_fails),
        cmocka_unit_test(alpha_only_change_fails),
        cmocka_unit_test(empty_image_rule_is_an_option),
        cmocka_unit_test(empty_image_against_drawn_fails_with_the_rule),
        cmocka_unit_test(sixteen_bit_images_compare_at_16_bits),
        cmocka_unit_test(tolerance_fraction_of_full_scale),
        cmocka_unit_test(depth_mismatch_is_an_error_unless_allowed),
        cmocka_unit_test(tolerance_beyond_the_depth_is_an_error),
        cmocka_unit_test(antialiased_ramp_is_accepted_when_asked),
        cmocka_unit_test(antialiased_in_either_image),
        cmocka_unit_test(antialiasing_rejects_what_is_not_a_ramp),
        cmocka_unit_test(antialiased_pixel_has_at_most_two_equal_neighbours),
        cmocka_unit_test(every_class_in_one_comparison),
        cmocka_unit_test(shift_needs_a_match_within_the_radius),
        cmocka_unit_test(edge_threshold_decides_what_is_an_edge),
        cmocka_unit_test(shift_budget_is_exact),
        cmocka_unit_test(window_limit_slides),
        cmocka_unit_test(masks_use_the_png_top_left_origin),
        cmocka_unit_test(masks_in_window_coordinates),
        cmocka_unit_test(masked_pixels_are_not_neighbours),
        cmocka_unit_test(psnr_and_mae_from_integer_sums),
        cmocka_unit_test(clusters_are_8_connected_largest_first),
        cmocka_unit_test(clusters_and_worst_pixels_are_capped),
        cmocka_unit_test(size_mismatch_is_a_result),
        cmocka_unit_test(bad_policy_and_images_are_errors),
        cmocka_unit_test(picture_is_expected_difference_actual),
        cmocka_unit_test(reports_say_the_verdict),
        cmocka_unit_test(reports_give_the_bit_depth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
