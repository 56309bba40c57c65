/*
 * Reading PNGs at their own precision (rast_png_read16, rast_image16 in
 * rast/image.h): 16-bit grey, grey+alpha, RGB and RGBA keep every sample;
 * palette, low-bit grey and tRNS go through libpng's expansions to 8 bits;
 * streams; errors; and the changes of depth the comparison uses.
 */
#include "check.h"
#include "png_raw.h"

#include "rast/image.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Each run works in its own fresh folder under the build tree. */
static char test_dir[512];

static const char *path_in_dir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", test_dir, name);
    return buf;
}

/* Write a raw PNG into the test folder and read it back with rast_png_read16. */
static rast_image16 write_and_read(const char *name, const png_raw_image *raw)
{
    char path[600];
    path_in_dir(path, sizeof path, name);
    assert_int_equal(png_raw_write(path, raw), 0);
    rast_image16 img;
    rast_error err;
    if (rast_png_read16(path, &img, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_int_equal(img.width, (int)raw->width);
    assert_int_equal(img.height, (int)raw->height);
    return img;
}

/* Pixel (x, y) with y DOWN, as the PNG stores it (the image keeps the
 * bottom row first). */
static void assert_px(const rast_image16 *img, int x, int y, int r, int g, int b, int a)
{
    const uint16_t *p =
        img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
    if (p[0] != r || p[1] != g || p[2] != b || p[3] != a) {
        fail_msg("pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d,%d", x, y, p[0], p[1], p[2], p[3],
                 r, g, b, a);
    }
}

/* ---- 16 bits per sample: kept as stored ----------------------------------------- */

static void grey16_keeps_every_sample(void **state)
{
    (void)state;
    /* two rows: 0x1234 0x00ff / 0xffff 0x0001 (big-endian in the file) */
    const unsigned char rows[8] = {0x12, 0x34, 0x00, 0xff, 0xff, 0xff, 0x00, 0x01};
    png_raw_image raw = {.width = 2,
                         .height = 2,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = 4};
    rast_image16 img = write_and_read("grey16.png", &raw);
    assert_int_equal(img.bits, 16);
    assert_px(&img, 0, 0, 0x1234, 0x1234, 0x1234, 65535);
    assert_px(&img, 1, 0, 0x00ff, 0x00ff, 0x00ff, 65535);
    assert_px(&img, 0, 1, 0xffff, 0xffff, 0xffff, 65535);
    assert_px(&img, 1, 1, 1, 1, 1, 65535);
    rast_image16_free(&img);
}

static void grey_alpha16_rgb16_rgba16(void **state)
{
    (void)state;
    const unsigned char ga[4] = {0x01, 0x02, 0x80, 0x01};
    png_raw_image raw = {.width = 1,
                         .height = 1,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_GRAY_ALPHA,
                         .rows = ga,
                         .row_bytes = 4};
    rast_image16 img = write_and_read("ga16.png", &raw);
    assert_px(&img, 0, 0, 0x0102, 0x0102, 0x0102, 0x8001);
    rast_image16_free(&img);

    const unsigned char rgb[6] = {0x00, 0xc8, 0x75, 0x30, 0xff, 0xfe};
    raw = (png_raw_image){.width = 1,
                          .height = 1,
                          .bit_depth = 16,
                          .color_type = PNG_COLOR_TYPE_RGB,
                          .rows = rgb,
                          .row_bytes = 6};
    img = write_and_read("rgb16.png", &raw);
    assert_px(&img, 0, 0, 200, 30000, 65534, 65535);
    rast_image16_free(&img);

    const unsigned char rgba[8] = {0x00, 0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x04};
    raw = (png_raw_image){.width = 1,
                          .height = 1,
                          .bit_depth = 16,
                          .color_type = PNG_COLOR_TYPE_RGB_ALPHA,
                          .rows = rgba,
                          .row_bytes = 8};
    img = write_and_read("rgba16.png", &raw);
    assert_int_equal(img.bits, 16);
    assert_px(&img, 0, 0, 1, 2, 3, 4);
    rast_image16_free(&img);
}

/* tRNS on 16-bit grey: that one value reads as transparent, 16-bit alpha 0. */
static void grey16_transparent_colour_becomes_alpha(void **state)
{
    (void)state;
    const unsigned char rows[4] = {0x12, 0x34, 0x43, 0x21};
    const png_color_16 clear = {.gray = 0x4321};
    png_raw_image raw = {.width = 2,
                         .height = 1,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = 4,
                         .trns_colour = &clear};
    rast_image16 img = write_and_read("grey16-trns.png", &raw);
    assert_px(&img, 0, 0, 0x1234, 0x1234, 0x1234, 65535);
    assert_px(&img, 1, 0, 0x4321, 0x4321, 0x4321, 0);
    rast_image16_free(&img);
}

/* Interlaced 16-bit RGBA: every pass lands in the right place. */
static void interlaced_rgba16(void **state)
{
    (void)state;
    enum { W = 11, H = 9 };
    static unsigned char rows[W * H * 8];
    for (int i = 0; i < W * H * 4; i++) {
        uint16_t v = (uint16_t)(i * 331 + 7);
        rows[2 * i] = (unsigned char)(v >> 8);
        rows[2 * i + 1] = (unsigned char)(v & 0xff);
    }
    png_raw_image raw = {.width = W,
                         .height = H,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_RGB_ALPHA,
                         .rows = rows,
                         .row_bytes = W * 8,
                         .interlace = 1};
    rast_image16 img = write_and_read("adam7-16.png", &raw);
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            int i = 4 * (y * W + x);
            assert_px(&img, x, y, (i * 331 + 7) & 0xffff, ((i + 1) * 331 + 7) & 0xffff,
                      ((i + 2) * 331 + 7) & 0xffff, ((i + 3) * 331 + 7) & 0xffff);
        }
    }
    rast_image16_free(&img);
}

/* ---- 8 bits or fewer: libpng's expansions, to 8 bits ------------------------------ */

static void palette_with_transparency_reads_as_8_bit_rgba(void **state)
{
    (void)state;
    const png_color pal[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    const png_byte trns[1] = {128};
    const unsigned char rows[1] = {0x00 << 6 | 0x01 << 4 | 0x02 << 2}; /* 2-bit: 0 1 2 */
    png_raw_image raw = {.width = 3,
                         .height = 1,
                         .bit_depth = 2,
                         .color_type = PNG_COLOR_TYPE_PALETTE,
                         .rows = rows,
                         .row_bytes = 1,
                         .palette = pal,
                         .palette_len = 3,
                         .trns = trns,
                         .trns_len = 1};
    rast_image16 img = write_and_read("palette.png", &raw);
    assert_int_equal(img.bits, 8);
    assert_px(&img, 0, 0, 255, 0, 0, 128);
    assert_px(&img, 1, 0, 0, 255, 0, 255);
    assert_px(&img, 2, 0, 0, 0, 255, 255);
    rast_image16_free(&img);
}

/* 1-, 2- and 4-bit grey scale to 8 bits: the largest value becomes 255. */
static void low_bit_grey_scales_to_8_bits(void **state)
{
    (void)state;
    const unsigned char one[1] = {0x80};        /* 1 0 */
    const unsigned char two[1] = {0x1b};        /* 0 1 2 3 */
    const unsigned char four[2] = {0x07, 0xf0}; /* 0 7 15 0 */
    const int widths[3] = {2, 4, 4}, depths[3] = {1, 2, 4};
    const unsigned char *data[3] = {one, two, four};
    const int expect[3][4] = {{255, 0, -1, -1}, {0, 85, 170, 255}, {0, 119, 255, 0}};
    for (int k = 0; k < 3; k++) {
        png_raw_image raw = {.width = (png_uint_32)widths[k],
                             .height = 1,
                             .bit_depth = depths[k],
                             .color_type = PNG_COLOR_TYPE_GRAY,
                             .rows = data[k],
                             .row_bytes = k == 2 ? 2 : 1};
        rast_image16 img = write_and_read("grey-low.png", &raw);
        assert_int_equal(img.bits, 8);
        for (int x = 0; x < widths[k]; x++) {
            int v = expect[k][x];
            assert_px(&img, x, 0, v, v, v, 255);
        }
        rast_image16_free(&img);
    }
}

/* tRNS on 8-bit grey; and an 8-bit RGB file reads as rast_png_read reads it. */
static void grey8_transparency_and_rgb8(void **state)
{
    (void)state;
    const unsigned char rows[2] = {10, 20};
    const png_color_16 clear = {.gray = 20};
    png_raw_image raw = {.width = 2,
                         .height = 1,
                         .bit_depth = 8,
                         .color_type = PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = 2,
                         .trns_colour = &clear};
    rast_image16 img = write_and_read("grey8-trns.png", &raw);
    assert_px(&img, 0, 0, 10, 10, 10, 255);
    assert_px(&img, 1, 0, 20, 20, 20, 0);
    rast_image16_free(&img);

    const unsigned char rgb[2 * 2 * 3] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 250, 251, 252};
    raw = (png_raw_image){.width = 2,
                          .height = 2,
                          .bit_depth = 8,
                          .color_type = PNG_COLOR_TYPE_RGB,
                          .rows = rgb,
                          .row_bytes = 6};
    img = write_and_read("rgb8.png", &raw);
    char path[600];
    rast_image img8;
    assert_ok(rast_png_read(path_in_dir(path, sizeof path, "rgb8.png"), &img8, NULL));
    for (int i = 0; i < 16; i++) {
        assert_int_equal(img.rgba[i], img8.rgba[i]);
    }
    assert_px(&img, 1, 1, 250, 251, 252, 255);
    rast_image_free(&img8);
    rast_image16_free(&img);
}

/* ---- streams and errors ------------------------------------------------------------ */

static void reads_from_a_stream_and_leaves_it_open(void **state)
{
    (void)state;
    char path[600];
    const unsigned char rows[2] = {0xab, 0xcd};
    png_raw_image raw = {.width = 1,
                         .height = 1,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = 2};
    assert_int_equal(png_raw_write(path_in_dir(path, sizeof path, "stream.png"), &raw), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    rast_image16 img;
    assert_ok(rast_png_read16_stream(f, "<stdin>", &img, NULL));
    assert_px(&img, 0, 0, 0xabcd, 0xabcd, 0xabcd, 65535);
    assert_int_equal(fgetc(f), EOF); /* read to the end (IEND), still open */
    assert_int_equal(fclose(f), 0);
    rast_image16_free(&img);

    /* Not a PNG: the stream's name in the message, the image empty. */
    f = fopen(path_in_dir(path, sizeof path, "text.png"), "w+b");
    assert_non_null(f);
    fputs("hello, not a picture\n", f);
    rewind(f);
    rast_error err;
    assert_int_equal(rast_png_read16_stream(f, "<stdin>", &img, &err), RAST_EPARSE);
    assert_string_equal(err.message, "<stdin>: error: not a PNG file");
    assert_null(img.rgba);
    assert_int_equal(img.width, 0);
    fclose(f);
}

/* A PNG cut short: every cut is an error naming the file, nothing kept. */
static void truncated_and_missing_files_are_errors(void **state)
{
    (void)state;
    char path[600], cut[600];
    static unsigned char rows[16 * 16 * 8];
    for (size_t i = 0; i < sizeof rows; i++) {
        rows[i] = (unsigned char)(i * 7);
    }
    png_raw_image raw = {.width = 16,
                         .height = 16,
                         .bit_depth = 16,
                         .color_type = PNG_COLOR_TYPE_RGB_ALPHA,
                         .rows = rows,
                         .row_bytes = 128};
    assert_int_equal(png_raw_write(path_in_dir(path, sizeof path, "whole.png"), &raw), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    static unsigned char bytes[8192];
    size_t n = fread(bytes, 1, sizeof bytes, f);
    fclose(f);
    assert_true(n > 100 && n < sizeof bytes);
    path_in_dir(cut, sizeof cut, "cut.png");
    for (size_t len = 0; len < n; len += 37) {
        f = fopen(cut, "wb");
        assert_non_null(f);
        assert_int_equal(fwrite(bytes, 1, len, f), len);
        fclose(f);
        rast_image16 img;
        rast_error err;
        rast_status st = rast_png_read16(cut, &img, &err);
        assert_int_equal(st, RAST_EPARSE);
        assert_non_null(strstr(err.message, "cut.png: error: "));
        assert_null(img.rgba);
    }
    rast_image16 img;
    rast_error err;
    assert_int_equal(rast_png_read16(path_in_dir(path, sizeof path, "absent.png"), &img, &err),
                     RAST_EIO);
    assert_non_null(strstr(err.message, "absent.png: error: cannot open"));
    assert_int_equal(rast_png_read16("", &img, &err), RAST_EINVAL);
}

/* ---- changes of depth ----------------------------------------------------------------- */

static void rescaling_rounds_to_nearest(void **state)
{
    (void)state;
    rast_image16 deep;
    assert_ok(rast_image16_init(&deep, 2, 1, 16, NULL));
    const uint16_t samples[8] = {0x00ff, 0x0080, 0x807f, 0xffff, 0x7f7f, 0x8080, 0, 65535};
    memcpy(deep.rgba, samples, sizeof samples);
    rast_image16 shallow;
    assert_ok(rast_image16_rescale(&deep, 8, &shallow, NULL));
    assert_int_equal(shallow.bits, 8);
    /* round(v * 255 / 65535): 0x00ff -> 0.99 -> 1, 0x0080 -> 0.498 -> 0,
     * 0x807f -> 127.998 -> 128, 0x7f7f -> 127, 0x8080 -> 128 */
    const uint16_t want[8] = {1, 0, 128, 255, 127, 128, 0, 255};
    assert_memory_equal(shallow.rgba, want, sizeof want);
    rast_image img8;
    assert_ok(rast_image16_to_image(&deep, &img8, NULL));
    for (int i = 0; i < 8; i++) {
        assert_int_equal(img8.rgba[i], want[i]);
    }
    rast_image16 back;
    assert_ok(rast_image16_rescale(&shallow, 16, &back, NULL));
    for (int i = 0; i < 8; i++) {
        assert_int_equal(back.rgba[i], want[i] * 257);
    }
    rast_image16 same;
    assert_ok(rast_image16_from_image(&img8, &same, NULL));
    assert_int_equal(same.bits, 8);
    assert_memory_equal(same.rgba, want, sizeof want);
    rast_image_free(&img8);
    rast_image16_free(&deep);
    rast_image16_free(&shallow);
    rast_image16_free(&back);
    rast_image16_free(&same);
    rast_error err;
    assert_int_equal(rast_image16_init(&deep, 2, 2, 12, &err), RAST_EINVAL);
    assert_null(deep.rgba);
    assert_int_equal(rast_image16_init(&deep, 0, 2, 8, &err), RAST_EINVAL);
    rast_image16_free(&deep); /* a zeroed image is fine to free */
}

static int make_dir(void **state)
{
    (void)state;
    char parent[400];
    snprintf(parent, sizeof parent, "%s/tests", RAST_BINARY_DIR);
    mkdir(parent, 0755);
    snprintf(test_dir, sizeof test_dir, "%s/png16-XXXXXX", parent);
    return mkdtemp(test_dir) == NULL ? -1 : 0;
}

static const char *const FILES[] = {
    "grey16.png",   "ga16.png",    "rgb16.png",    "rgba16.png",     "grey16-trns.png",
    "adam7-16.png", "palette.png", "grey-low.png", "grey8-trns.png", "rgb8.png",
    "stream.png",   "text.png",    "whole.png",    "cut.png"};

static int remove_dir(void **state)
{
    (void)state;
    char path[600];
    for (size_t i = 0; i < sizeof FILES / sizeof FILES[0]; i++) {
        unlink(path_in_dir(path, sizeof path, FILES[i]));
    }
    return rmdir(test_dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grey16_keeps_every_sample),
        cmocka_unit_test(grey_alpha16_rgb16_rgba16),
        cmocka_unit_test(grey16_transparent_colour_becomes_alpha),
        cmocka_unit_test(interlaced_rgba16),
        cmocka_unit_test(palette_with_transparency_reads_as_8_bit_rgba),
        cmocka_unit_test(low_bit_grey_scales_to_8_bits),
        cmocka_unit_test(grey8_transparency_and_rgb8),
        cmocka_unit_test(reads_from_a_stream_and_leaves_it_open),
        cmocka_unit_test(truncated_and_missing_files_are_errors),
        cmocka_unit_test(rescaling_rounds_to_nearest),
    };
    return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
