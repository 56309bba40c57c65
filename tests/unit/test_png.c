/*
 * PNG reading and writing (rast/image.h): round trips, the row flip, depth
 * scaling, every PNG flavour libpng reads, corrupt files, and atomic writes.
 * The test PNGs of other flavours are made here with libpng directly, and
 * written files are checked with libpng directly, so a mistake shared by
 * rast's reader and writer cannot hide.
 */
#include "check.h"
#include "temp_dir.h"

#include "rast/image.h"

#include <png.h>

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

/* Each run works in its own fresh folder under the build tree. */
static char test_dir[512];

static const char *path_in_dir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", test_dir, name);
    return buf;
}

/* No temporary file (".NAME.XXXXXX") may be left in the test folder. */
static void assert_no_temp_files(void)
{
    DIR *d = opendir(test_dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' && strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            fprintf(stderr, "left behind: %s\n", e->d_name);
            closedir(d);
            fail();
        }
    }
    closedir(d);
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    long size = file_size(path);
    assert_true(size >= 0);
    unsigned char *buf = malloc((size_t)size + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)size, f), (size_t)size);
    fclose(f);
    *n = (size_t)size;
    return buf;
}

static void spit(const char *path, const unsigned char *buf, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(buf, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

/* ---- libpng directly ----------------------------------------------------- */

/* A PNG as stored: IHDR fields and the raw rows, top first. */
typedef struct raw_png {
    png_uint_32 width, height;
    int bit_depth, color_type;
    size_t row_bytes;
    unsigned char *data; /* height * row_bytes */
} raw_png;

static void read_raw(const char *path, raw_png *out)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fail_msg("libpng could not read %s", path);
    }
    png_init_io(png, f);
    png_read_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    out->width = png_get_image_width(png, info);
    out->height = png_get_image_height(png, info);
    out->bit_depth = png_get_bit_depth(png, info);
    out->color_type = png_get_color_type(png, info);
    out->row_bytes = png_get_rowbytes(png, info);
    out->data = malloc(out->row_bytes * out->height);
    png_bytepp rows = png_get_rows(png, info);
    for (png_uint_32 y = 0; y < out->height; y++) {
        memcpy(out->data + y * out->row_bytes, rows[y], out->row_bytes);
    }
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
}

/* Extra chunks for write_raw. */
typedef struct raw_extras {
    const png_color *palette;
    int palette_len;
    const png_byte *trns;
    int trns_len;
    int interlace;
} raw_extras;

/* Write rows (top first, row_bytes each) as a PNG of the given kind. */
static void write_raw(const char *path, png_uint_32 w, png_uint_32 h, int bit_depth, int color,
                      const unsigned char *data, size_t row_bytes, const raw_extras *x)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    png_bytep *rows = malloc(h * sizeof *rows);
    if (setjmp(png_jmpbuf(png))) {
        fail_msg("libpng could not write %s", path);
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, bit_depth, color,
                 x != NULL && x->interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (x != NULL && x->palette != NULL) {
        png_set_PLTE(png, info, x->palette, x->palette_len);
    }
    if (x != NULL && x->trns != NULL) {
        png_set_tRNS(png, info, x->trns, x->trns_len, NULL);
    }
    for (png_uint_32 y = 0; y < h; y++) {
        rows[y] = (png_bytep)(uintptr_t)(data + y * row_bytes);
    }
    png_set_rows(png, info, rows);
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    png_destroy_write_struct(&png, &info);
    free(rows);
    assert_int_equal(fclose(f), 0);
}

/* The RGBA of pixel (x, y) of img, y up. */
static const uint8_t *px(const rast_image *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)y * (size_t)img->width + (size_t)x);
}

static void assert_px(const rast_image *img, int x, int y, int r, int g, int b, int a)
{
    const uint8_t *p = px(img, x, y);
    if (p[0] != r || p[1] != g || p[2] != b || p[3] != a) {
        fail_msg("pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d,%d", x, y, p[0], p[1], p[2], p[3],
                 r, g, b, a);
    }
}

/* A pattern that tells every pixel and channel apart. */
static void fill_pattern(uint8_t *rgba, int w, int h)
{
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            uint8_t *p = rgba + 4 * ((size_t)y * (size_t)w + (size_t)x);
            p[0] = (uint8_t)(x * 17 + 3);
            p[1] = (uint8_t)(y * 29 + 5);
            p[2] = (uint8_t)(x * y + 7);
            p[3] = (uint8_t)(255 - x - 3 * y);
        }
    }
}

/* ---- round trips ----------------------------------------------------------- */

static void round_trip(rast_png_format format, int w, int h)
{
    char path[600];
    path_in_dir(path, sizeof path, "round.png");
    uint8_t *rgba = malloc((size_t)w * (size_t)h * 4);
    fill_pattern(rgba, w, h);
    rast_error err;
    assert_ok(rast_png_write_rgba(path, w, h, rgba, format, &err));
    rast_image img;
    assert_ok(rast_png_read(path, &img, &err));
    assert_int_equal(img.width, w);
    assert_int_equal(img.height, h);
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            const uint8_t *e = rgba + 4 * ((size_t)y * (size_t)w + (size_t)x);
            assert_px(&img, x, y, e[0], e[1], e[2], format == RAST_PNG_RGBA8 ? e[3] : 255);
        }
    }
    raw_png raw;
    read_raw(path, &raw);
    assert_int_equal(raw.bit_depth, 8);
    assert_int_equal(raw.color_type,
                     format == RAST_PNG_RGBA8 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB);
    free(raw.data);
    rast_image_free(&img);
    free(rgba);
    assert_no_temp_files();
}

static void rgb_round_trip_odd_sizes(void **state)
{
    (void)state;
    round_trip(RAST_PNG_RGB8, 7, 5);
    round_trip(RAST_PNG_RGB8, 1, 1);
    round_trip(RAST_PNG_RGB8, 1, 13);
}

static void rgba_round_trip_odd_sizes(void **state)
{
    (void)state;
    round_trip(RAST_PNG_RGBA8, 13, 3);
    round_trip(RAST_PNG_RGBA8, 31, 1);
}

/* The framebuffer's bottom row (y = 0) is the PNG's last row. */
static void bottom_row_is_last_png_row(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "flip.png");
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, 4, 3, NULL));
    rast_framebuffer_clear(&fb, (const uint8_t[4]){0, 0, 255, 255}, 0);
    for (int x = 0; x < 4; x++) {
        memcpy(fb.rgba + 4 * x, (const uint8_t[4]){255, 0, 0, 255}, 4);
    }
    assert_ok(rast_png_write_rgba(path, fb.width, fb.height, fb.rgba, RAST_PNG_RGB8, NULL));
    rast_framebuffer_free(&fb);

    raw_png raw;
    read_raw(path, &raw);
    assert_int_equal(raw.width, 4);
    assert_int_equal(raw.height, 3);
    assert_int_equal(raw.row_bytes, 12);
    for (size_t y = 0; y < 3; y++) {
        for (size_t x = 0; x < 4; x++) {
            const unsigned char *p = raw.data + y * raw.row_bytes + 3 * x;
            if (y == 2) {
                assert_memory_equal(p, ((const unsigned char[3]){255, 0, 0}), 3);
            } else {
                assert_memory_equal(p, ((const unsigned char[3]){0, 0, 255}), 3);
            }
        }
    }
    free(raw.data);
}

/* Depth zr -> 65535, 0 -> 0, rounded to nearest, beyond zr clamped. */
static void depth_png_is_16_bit_near_bright(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "depth.png");
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, 3, 2, NULL));
    /* bottom row y = 0, top row y = 1 */
    const uint32_t depth[6] = {0, 1000, 500, 1, 2000, 999};
    memcpy(fb.depth, depth, sizeof depth);
    assert_ok(rast_png_write_depth(path, &fb, 1000.0, NULL));
    rast_framebuffer_free(&fb);

    raw_png raw;
    read_raw(path, &raw);
    assert_int_equal(raw.bit_depth, 16);
    assert_int_equal(raw.color_type, PNG_COLOR_TYPE_GRAY);
    /* PNG row 0 is the top row: depths 1, 2000, 999. 1 * 65.535 -> 66;
     * 2000 clamps; 999 * 65.535 = 65469.465 -> 65469. Row 1: 0, 1000, 500
     * (32767.5 rounds up). */
    const unsigned expected[6] = {66, 65535, 65469, 0, 65535, 32768};
    for (size_t i = 0; i < 6; i++) {
        const unsigned char *p = raw.data + (i / 3) * raw.row_bytes + 2 * (i % 3);
        assert_int_equal((unsigned)p[0] << 8 | p[1], expected[i]);
    }
    free(raw.data);

    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, 1, 1, NULL));
    assert_int_equal(rast_png_write_depth(path, &fb, 0.0, &err), RAST_EINVAL);
    assert_int_equal(rast_png_write_depth(path, &fb, NAN, &err), RAST_EINVAL);
    rast_framebuffer_free(&fb);
}

/* ---- reading every flavour ------------------------------------------------- */

static void reads_palette_with_transparency(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "palette.png");
    const png_color pal[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    const png_byte trns[1] = {128}; /* entry 0 half transparent */
    /* 2-bit indices, 3 pixels per row, 2 rows: top 0 1 2, bottom 2 2 1 */
    const unsigned char rows[2] = {0x00 << 6 | 0x01 << 4 | 0x02 << 2,
                                   0x02 << 6 | 0x02 << 4 | 0x01 << 2};
    raw_extras x = {.palette = pal, .palette_len = 3, .trns = trns, .trns_len = 1};
    write_raw(path, 3, 2, 2, PNG_COLOR_TYPE_PALETTE, rows, 1, &x);
    rast_image img;
    assert_ok(rast_png_read(path, &img, NULL));
    assert_int_equal(img.width, 3);
    assert_int_equal(img.height, 2);
    assert_px(&img, 0, 1, 255, 0, 0, 128);
    assert_px(&img, 1, 1, 0, 255, 0, 255);
    assert_px(&img, 2, 1, 0, 0, 255, 255);
    assert_px(&img, 0, 0, 0, 0, 255, 255);
    assert_px(&img, 2, 0, 0, 255, 0, 255);
    rast_image_free(&img);
}

static void reads_grey_1_bit_and_grey_alpha(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "grey1.png");
    const unsigned char bits[2] = {0xa0, 0x40}; /* top 1 0 1, bottom 0 1 0 */
    write_raw(path, 3, 2, 1, PNG_COLOR_TYPE_GRAY, bits, 1, NULL);
    rast_image img;
    assert_ok(rast_png_read(path, &img, NULL));
    assert_px(&img, 0, 1, 255, 255, 255, 255);
    assert_px(&img, 1, 1, 0, 0, 0, 255);
    assert_px(&img, 1, 0, 255, 255, 255, 255);
    rast_image_free(&img);

    path_in_dir(path, sizeof path, "greya.png");
    const unsigned char ga[4] = {10, 20, 30, 40}; /* one row: (10,a20) (30,a40) */
    write_raw(path, 2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, ga, 4, NULL);
    assert_ok(rast_png_read(path, &img, NULL));
    assert_px(&img, 0, 0, 10, 10, 10, 20);
    assert_px(&img, 1, 0, 30, 30, 30, 40);
    rast_image_free(&img);
}

/* 16-bit samples are rounded to 8 bits (round(v * 255 / 65535)), not cut. */
static void reads_16_bit_rounded(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "rgb16.png");
    /* one pixel: R 0x00ff (rounds to 1, truncation says 0), G 0xffff, B 0x8080 */
    const unsigned char rgb16[6] = {0x00, 0xff, 0xff, 0xff, 0x80, 0x80};
    write_raw(path, 1, 1, 16, PNG_COLOR_TYPE_RGB, rgb16, 6, NULL);
    rast_image img;
    assert_ok(rast_png_read(path, &img, NULL));
    assert_px(&img, 0, 0, 1, 255, 128, 255);
    rast_image_free(&img);

    path_in_dir(path, sizeof path, "grey16.png");
    const unsigned char g16[4] = {0x12, 0x34, 0xff, 0xff};
    write_raw(path, 2, 1, 16, PNG_COLOR_TYPE_GRAY, g16, 4, NULL);
    assert_ok(rast_png_read(path, &img, NULL));
    assert_px(&img, 0, 0, 0x12, 0x12, 0x12, 255); /* 0x1234 * 255 / 65535 = 18.1 */
    assert_px(&img, 1, 0, 255, 255, 255, 255);
    rast_image_free(&img);
}

static void reads_interlaced(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "adam7.png");
    enum { W = 11, H = 9 };
    unsigned char rgb[W * H * 3];
    for (int i = 0; i < W * H; i++) {
        rgb[3 * i] = (unsigned char)i;
        rgb[3 * i + 1] = (unsigned char)(i * 3);
        rgb[3 * i + 2] = (unsigned char)(255 - i);
    }
    raw_extras x = {.interlace = 1};
    write_raw(path, W, H, 8, PNG_COLOR_TYPE_RGB, rgb, W * 3, &x);
    rast_image img;
    assert_ok(rast_png_read(path, &img, NULL));
    for (int r = 0; r < H; r++) { /* PNG row r is image row H-1-r */
        for (int c = 0; c < W; c++) {
            int i = r * W + c;
            assert_px(&img, c, H - 1 - r, i, (i * 3) & 255, 255 - i, 255);
        }
    }
    rast_image_free(&img);
}

/* ---- bad files ------------------------------------------------------------ */

/* Every cut of a valid PNG is an error naming the file, with no leak. */
static void truncated_png_is_an_error(void **state)
{
    (void)state;
    char path[600], cut[600];
    path_in_dir(path, sizeof path, "whole.png");
    path_in_dir(cut, sizeof cut, "cut.png");
    uint8_t rgba[9 * 7 * 4];
    fill_pattern(rgba, 9, 7);
    assert_ok(rast_png_write_rgba(path, 9, 7, rgba, RAST_PNG_RGBA8, NULL));
    size_t n = 0;
    unsigned char *bytes = slurp(path, &n);
    assert_true(n > 60);
    for (size_t len = 0; len < n; len++) {
        spit(cut, bytes, len);
        rast_image img = {.width = 77};
        rast_error err = {0};
        rast_status st = rast_png_read(cut, &img, &err);
        if (st == RAST_OK) {
            fail_msg("a PNG cut to %zu of %zu bytes was accepted", len, n);
        }
        assert_int_equal(err.status, st);
        assert_non_null(strstr(err.message, cut));
        assert_null(img.rgba);
        assert_int_equal(img.width, 0);
    }
    /* A flipped bit in the image data fails the chunk's CRC. */
    bytes[n / 2] ^= 0x10;
    spit(cut, bytes, n);
    rast_image img;
    rast_error err;
    assert_int_equal(rast_png_read(cut, &img, &err), RAST_EPARSE);
    assert_non_null(strstr(err.message, cut));
    free(bytes);
}

static void missing_or_foreign_file_is_an_error(void **state)
{
    (void)state;
    char path[600];
    rast_image img;
    rast_error err;
    path_in_dir(path, sizeof path, "no-such.png");
    assert_int_equal(rast_png_read(path, &img, &err), RAST_EIO);
    assert_non_null(strstr(err.message, path));
    path_in_dir(path, sizeof path, "text.png");
    spit(path, (const unsigned char *)"hello, not a picture\n", 21);
    assert_int_equal(rast_png_read(path, &img, &err), RAST_EPARSE);
    assert_non_null(strstr(err.message, "not a PNG"));
    assert_null(img.rgba);
}

static void oversized_png_is_refused(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "wide.png");
    enum { W = RAST_IMAGE_MAX_SIZE + 1 };
    unsigned char *row = calloc(W, 1);
    write_raw(path, W, 1, 8, PNG_COLOR_TYPE_GRAY, row, W, NULL);
    free(row);
    rast_image img;
    rast_error err;
    assert_int_equal(rast_png_read(path, &img, &err), RAST_ELIMIT);
    assert_non_null(strstr(err.message, path));
    assert_null(img.rgba);
}

/* ---- atomic writing --------------------------------------------------------- */

static void write_to_missing_folder_fails_and_leaves_nothing(void **state)
{
    (void)state;
    char path[600], dir[600];
    path_in_dir(dir, sizeof dir, "absent");
    path_in_dir(path, sizeof path, "absent/out.png");
    const uint8_t px1[4] = {1, 2, 3, 4};
    rast_error err;
    assert_int_equal(rast_png_write_rgba(path, 1, 1, px1, RAST_PNG_RGB8, &err), RAST_EIO);
    assert_non_null(strstr(err.message, path));
    assert_int_equal(file_size(path), -1);
    assert_int_equal(file_size(dir), -1);
    assert_no_temp_files();
}

static void bad_arguments_write_nothing(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "never.png");
    const uint8_t px1[4] = {1, 2, 3, 4};
    rast_error err;
    assert_int_equal(rast_png_write_rgba(path, 0, 1, px1, RAST_PNG_RGB8, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, path));
    assert_int_equal(rast_png_write_rgba(path, 1, -2, px1, RAST_PNG_RGB8, &err), RAST_EINVAL);
    assert_int_equal(rast_png_write_rgba(path, 16385, 1, px1, RAST_PNG_RGB8, &err), RAST_ELIMIT);
    assert_int_equal(rast_png_write_rgba(path, 1, 1, NULL, RAST_PNG_RGB8, &err), RAST_EINVAL);
    assert_int_equal(rast_png_write_rgba(path, 1, 1, px1, (rast_png_format)7, &err), RAST_EINVAL);
    assert_int_equal(rast_png_write_rgba("", 1, 1, px1, RAST_PNG_RGB8, &err), RAST_EINVAL);
    assert_int_equal(file_size(path), -1);
    assert_no_temp_files();
}

/* A write that fails half way (the file size limit stops it) reports the
 * failure and leaves the old file exactly as it was. */
static void failed_write_leaves_existing_file_unchanged(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "keep.png");
    const uint8_t old_px[4] = {9, 8, 7, 255};
    assert_ok(rast_png_write_rgba(path, 1, 1, old_px, RAST_PNG_RGBA8, NULL));
    size_t n_before = 0;
    unsigned char *before = slurp(path, &n_before);

    /* Noise does not compress: 128x128 RGBA is about 64 KiB. */
    enum { W = 128, H = 128 };
    uint8_t *noise = malloc(W * H * 4);
    rast_test_rng rng = rast_test_rng_seed(42);
    for (size_t i = 0; i < W * H * 4; i++) {
        noise[i] = (uint8_t)rast_test_rng_uniform(&rng, 0, 256);
    }
    struct rlimit old_limit, small;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    small = old_limit;
    small.rlim_cur = 4096;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
    rast_error err;
    rast_status st = rast_png_write_rgba(path, W, H, noise, RAST_PNG_RGBA8, &err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    signal(SIGXFSZ, old_handler);
    assert_int_equal(st, RAST_EIO);
    assert_non_null(strstr(err.message, path));

    size_t n_after = 0;
    unsigned char *after = slurp(path, &n_after);
    assert_int_equal(n_after, n_before);
    assert_memory_equal(after, before, n_before);
    assert_no_temp_files();
    free(after);
    free(before);

    /* Without the limit the same write succeeds and replaces the file. */
    assert_ok(rast_png_write_rgba(path, W, H, noise, RAST_PNG_RGBA8, NULL));
    assert_true(file_size(path) > 4096);
    free(noise);
    assert_no_temp_files();
}

/* A target that is a folder cannot be replaced: the rename fails, the
 * folder stays, and the temporary file goes. */
static void target_that_is_a_folder_is_left_alone(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "folder.png");
    assert_int_equal(mkdir(path, 0755), 0);
    const uint8_t px1[4] = {1, 2, 3, 4};
    rast_error err;
    assert_int_equal(rast_png_write_rgba(path, 1, 1, px1, RAST_PNG_RGB8, &err), RAST_EIO);
    assert_non_null(strstr(err.message, path));
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    assert_int_equal(rmdir(path), 0);
    assert_no_temp_files();
}

/* A new file is 0644; a replaced file keeps its mode. */
static void written_file_mode(void **state)
{
    (void)state;
    char path[600];
    path_in_dir(path, sizeof path, "mode.png");
    const uint8_t px1[4] = {1, 2, 3, 4};
    assert_ok(rast_png_write_rgba(path, 1, 1, px1, RAST_PNG_RGB8, NULL));
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 0777, 0644);
    assert_int_equal(chmod(path, 0600), 0);
    assert_ok(rast_png_write_rgba(path, 1, 1, px1, RAST_PNG_RGB8, NULL));
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 0777, 0600);
}

/* A name without a folder goes to the current folder. */
static void bare_file_name_writes_in_current_folder(void **state)
{
    (void)state;
    char cwd[1024];
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir(test_dir), 0);
    const uint8_t px1[4] = {1, 2, 3, 4};
    rast_status st = rast_png_write_rgba("bare.png", 1, 1, px1, RAST_PNG_RGB8, NULL);
    assert_int_equal(chdir(cwd), 0);
    assert_ok(st);
    char path[600];
    assert_true(file_size(path_in_dir(path, sizeof path, "bare.png")) > 0);
    assert_no_temp_files();
}

/* ---- the fixture: a fresh folder per run ------------------------------------ */

/* The picture and its depth are staged, then committed together: a depth
 * file that cannot be written leaves the picture's target as it was. */
static void staged_pair_fails_whole_when_one_fails(void **state)
{
    (void)state;
    char keep[600], folder[600];
    path_in_dir(keep, sizeof keep, "pair.png");
    path_in_dir(folder, sizeof folder, "pair-depth.png");
    const uint8_t old_px[4] = {9, 8, 7, 255}, new_px[4] = {1, 2, 3, 255};
    assert_ok(rast_png_write_rgba(keep, 1, 1, old_px, RAST_PNG_RGBA8, NULL));
    size_t n_before = 0;
    unsigned char *before = slurp(keep, &n_before);
    assert_int_equal(mkdir(folder, 0755), 0);

    uint32_t depth = 7;
    uint8_t rgba[4] = {1, 2, 3, 255};
    rast_framebuffer fb = {1, 1, rgba, &depth};
    rast_png_pending colour, zbuf;
    rast_error err;
    assert_ok(rast_png_stage_rgba(&colour, keep, 1, 1, new_px, RAST_PNG_RGBA8,
                                  RAST_PNG_LEVEL_DEFAULT, &err));
    assert_true(colour.fd >= 0); /* staged, the file still open */
    assert_int_equal(rast_png_stage_depth(&zbuf, folder, &fb, 255.0, RAST_PNG_LEVEL_DEFAULT, &err),
                     RAST_EIO);
    assert_non_null(strstr(err.message, folder));
    assert_null(zbuf.target);
    rast_png_discard(&colour);
    assert_null(colour.temp);

    size_t n_after = 0;
    unsigned char *after = slurp(keep, &n_after);
    assert_int_equal(n_after, n_before);
    assert_memory_equal(after, before, n_before);
    assert_no_temp_files();
    assert_int_equal(rmdir(folder), 0);
    free(after);
    free(before);
}

static void staged_pair_commits_both(void **state)
{
    (void)state;
    char colour_path[600], depth_path[600];
    path_in_dir(colour_path, sizeof colour_path, "both.png");
    path_in_dir(depth_path, sizeof depth_path, "both-depth.png");
    uint32_t depth = 255;
    uint8_t rgba[4] = {10, 20, 30, 255};
    rast_framebuffer fb = {1, 1, rgba, &depth};
    rast_png_pending files[2];
    assert_ok(rast_png_stage_rgba(&files[0], colour_path, 1, 1, rgba, RAST_PNG_RGBA8,
                                  RAST_PNG_LEVEL_DEFAULT, NULL));
    assert_ok(
        rast_png_stage_depth(&files[1], depth_path, &fb, 255.0, RAST_PNG_LEVEL_DEFAULT, NULL));
    /* Staged only: neither target exists yet. */
    assert_int_equal(file_size(colour_path), -1);
    assert_int_equal(file_size(depth_path), -1);
    assert_ok(rast_png_commit(files, 2, NULL));
    assert_null(files[0].target);
    assert_null(files[1].temp);
    rast_image img;
    assert_ok(rast_png_read(colour_path, &img, NULL));
    assert_px(&img, 0, 0, 10, 20, 30, 255);
    rast_image_free(&img);
    assert_ok(rast_png_read(depth_path, &img, NULL));
    assert_px(&img, 0, 0, 255, 255, 255, 255); /* depth zr is white */
    rast_image_free(&img);
    assert_no_temp_files();
}

/* A commit whose rename fails (the target turned into a folder after it was
 * staged) reports it and removes every temporary file not yet renamed. */
static void failed_commit_leaves_no_temporary_files(void **state)
{
    (void)state;
    char a[600], b[600];
    path_in_dir(a, sizeof a, "commit-a.png");
    path_in_dir(b, sizeof b, "commit-b.png");
    const uint8_t px[4] = {1, 2, 3, 255};
    rast_png_pending files[2];
    assert_ok(
        rast_png_stage_rgba(&files[0], b, 1, 1, px, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT, NULL));
    assert_ok(
        rast_png_stage_rgba(&files[1], a, 1, 1, px, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT, NULL));
    assert_int_equal(mkdir(b, 0755), 0);
    rast_error err;
    assert_int_equal(rast_png_commit(files, 2, &err), RAST_EIO);
    assert_non_null(strstr(err.message, b));
    assert_int_equal(file_size(a), -1); /* the second was never renamed */
    assert_null(files[1].temp);
    assert_no_temp_files();
    assert_int_equal(rmdir(b), 0);
}

static int make_dir(void **state)
{
    (void)state;
    return temp_dir_make(test_dir, sizeof test_dir, RAST_BINARY_DIR, "png");
}

static int remove_dir(void **state)
{
    (void)state;
    return temp_dir_remove(test_dir, NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rgb_round_trip_odd_sizes),
        cmocka_unit_test(rgba_round_trip_odd_sizes),
        cmocka_unit_test(bottom_row_is_last_png_row),
        cmocka_unit_test(depth_png_is_16_bit_near_bright),
        cmocka_unit_test(reads_palette_with_transparency),
        cmocka_unit_test(reads_grey_1_bit_and_grey_alpha),
        cmocka_unit_test(reads_16_bit_rounded),
        cmocka_unit_test(reads_interlaced),
        cmocka_unit_test(truncated_png_is_an_error),
        cmocka_unit_test(missing_or_foreign_file_is_an_error),
        cmocka_unit_test(oversized_png_is_refused),
        cmocka_unit_test(write_to_missing_folder_fails_and_leaves_nothing),
        cmocka_unit_test(bad_arguments_write_nothing),
        cmocka_unit_test(failed_write_leaves_existing_file_unchanged),
        cmocka_unit_test(target_that_is_a_folder_is_left_alone),
        cmocka_unit_test(written_file_mode),
        cmocka_unit_test(bare_file_name_writes_in_current_folder),
        cmocka_unit_test(staged_pair_fails_whole_when_one_fails),
        cmocka_unit_test(staged_pair_commits_both),
        cmocka_unit_test(failed_commit_leaves_no_temporary_files),
    };
    return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
