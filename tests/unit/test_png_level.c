/*
 * PNG compression levels (rast/image.h): every level reads back to the same
 * pixels, a higher level never gives a larger file than level 1 on a
 * rendered-looking picture, level 0 really stores, and a level outside 0..9
 * is refused before anything is written.
 */
#include "check.h"
#include "temp_dir.h"

#include "rast/image.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { PIC_W = 96, PIC_H = 64 };

static char test_dir[512];

static const char *path_in_dir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", test_dir, name);
    return buf;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* What a render looks like: a flat background, a smooth gradient in a
 * disc, a hard-edged box and a few scattered pixels of noise, with alpha
 * that is not all 255. Its depth is a ramp over the disc. */
static void fill_picture(rast_framebuffer *fb)
{
    rast_test_rng rng = rast_test_rng_seed(7);
    for (int y = 0; y < fb->height; y++) {
        for (int x = 0; x < fb->width; x++) {
            size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
            uint8_t *p = fb->rgba + 4 * i;
            int dx = x - 40, dy = y - 30;
            bool disc = dx * dx + dy * dy < 22 * 22;
            bool box = x >= 60 && x < 90 && y >= 8 && y < 24;
            uint8_t px[4] = {20, 20, 26, 255};
            if (disc) {
                px[0] = (uint8_t)(4 * x);
                px[1] = (uint8_t)(3 * y);
                px[2] = (uint8_t)(200 - x);
                px[3] = 200;
            } else if (box) {
                px[0] = 250;
                px[1] = 120;
                px[2] = 0;
            }
            if (rast_test_rng_uniform(&rng, 0, 1) < 0.02) {
                px[1] = (uint8_t)rast_test_rng_uniform(&rng, 0, 256);
            }
            memcpy(p, px, 4);
            fb->depth[i] = disc ? (uint32_t)(1000 * (y + 1)) : 0;
        }
    }
}

/* Stage and commit the picture (and its depth) at `level`. */
static void write_at(const rast_framebuffer *fb, rast_png_format format, int level,
                     const char *colour, const char *depth)
{
    rast_error err;
    assert_ok(rast_png_write_frame(colour, depth, fb, format, 100000.0, level, &err));
}

static void assert_same_pixels(const char *a, const char *b)
{
    rast_image ia, ib;
    assert_ok(rast_png_read(a, &ia, NULL));
    assert_ok(rast_png_read(b, &ib, NULL));
    assert_int_equal(ia.width, ib.width);
    assert_int_equal(ia.height, ib.height);
    assert_memory_equal(ia.rgba, ib.rgba, (size_t)ia.width * (size_t)ia.height * 4);
    rast_image_free(&ia);
    rast_image_free(&ib);
}

/* Colour (RGBA and RGB) and depth at every level decode to exactly what
 * rast_png_read gives for level 1, which itself is the framebuffer. */
static void every_level_reads_back_the_same_pixels(void **state)
{
    (void)state;
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, PIC_W, PIC_H, NULL));
    fill_picture(&fb);
    const rast_png_format formats[2] = {RAST_PNG_RGBA8, RAST_PNG_RGB8};
    for (int f = 0; f < 2; f++) {
        char ref[600], ref_depth[600], path[600], depth[600];
        path_in_dir(ref, sizeof ref, "ref.png");
        path_in_dir(ref_depth, sizeof ref_depth, "ref-depth.png");
        write_at(&fb, formats[f], 1, ref, ref_depth);
        rast_image img;
        assert_ok(rast_png_read(ref, &img, NULL));
        for (size_t i = 0; i < (size_t)PIC_W * PIC_H; i++) {
            size_t n = (formats[f] == RAST_PNG_RGBA8) ? 4 : 3;
            assert_memory_equal(img.rgba + 4 * i, fb.rgba + 4 * i, n);
        }
        rast_image_free(&img);
        for (int level = RAST_PNG_LEVEL_MIN; level <= RAST_PNG_LEVEL_MAX; level++) {
            path_in_dir(path, sizeof path, "level.png");
            path_in_dir(depth, sizeof depth, "level-depth.png");
            write_at(&fb, formats[f], level, path, depth);
            assert_same_pixels(ref, path);
            assert_same_pixels(ref_depth, depth);
        }
    }
    rast_framebuffer_free(&fb);
}

/* Level 0 stores the rows (at least 4 bytes a pixel for RGBA); every level
 * above 1 gives a file no larger than level 1's, and level 1 is a small part
 * of the stored size. */
static void higher_levels_are_no_larger(void **state)
{
    (void)state;
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, PIC_W, PIC_H, NULL));
    fill_picture(&fb);
    long size[RAST_PNG_LEVEL_MAX + 1];
    char path[600];
    path_in_dir(path, sizeof path, "size.png");
    for (int level = RAST_PNG_LEVEL_MIN; level <= RAST_PNG_LEVEL_MAX; level++) {
        write_at(&fb, RAST_PNG_RGBA8, level, path, NULL);
        size[level] = file_size(path);
    }
    assert_true(size[0] >= 4L * PIC_W * PIC_H);
    assert_true(size[1] * 3 < size[0]);
    for (int level = 2; level <= RAST_PNG_LEVEL_MAX; level++) {
        if (size[level] > size[1]) {
            fail_msg("level %d wrote %ld bytes, level 1 %ld", level, size[level], size[1]);
        }
    }
    assert_true(size[RAST_PNG_LEVEL_MAX] < size[1]);
    rast_framebuffer_free(&fb);
}

/* The one-file writers use the default level: the same bytes as a frame
 * written at RAST_PNG_LEVEL_DEFAULT. */
static void one_file_writers_use_the_default_level(void **state)
{
    (void)state;
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, PIC_W, PIC_H, NULL));
    fill_picture(&fb);
    char a[600], b[600];
    path_in_dir(a, sizeof a, "one.png");
    path_in_dir(b, sizeof b, "frame.png");
    assert_ok(rast_png_write_rgba(a, PIC_W, PIC_H, fb.rgba, RAST_PNG_RGBA8, NULL));
    write_at(&fb, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT, b, NULL);
    assert_int_equal(file_size(a), file_size(b));
    write_at(&fb, RAST_PNG_RGBA8, RAST_PNG_LEVEL_MAX, b, NULL);
    assert_int_not_equal(file_size(a), file_size(b));
    rast_framebuffer_free(&fb);
}

/* -1 and 10 are refused with RAST_EINVAL and a message naming the file and
 * the level; nothing is written and an existing file stays as it was. */
static void level_out_of_range_writes_nothing(void **state)
{
    (void)state;
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, 4, 4, NULL));
    char keep[600], fresh[600];
    path_in_dir(keep, sizeof keep, "keep.png");
    path_in_dir(fresh, sizeof fresh, "fresh.png");
    test_write_file(keep, "not a picture\n");
    const int bad[2] = {-1, 10};
    for (int k = 0; k < 2; k++) {
        rast_error err;
        assert_int_equal(rast_png_write_frame(keep, NULL, &fb, RAST_PNG_RGBA8, 1.0, bad[k], &err),
                         RAST_EINVAL);
        assert_non_null(strstr(err.message, keep));
        char what[64];
        snprintf(what, sizeof what, "compression level %d is not from 0 to 9", bad[k]);
        assert_non_null(strstr(err.message, what));
        rast_png_pending p;
        assert_int_equal(rast_png_stage_depth(&p, fresh, &fb, 1.0, bad[k], &err), RAST_EINVAL);
        assert_null(p.target);
        assert_int_equal(file_size(fresh), -1);
    }
    assert_int_equal(file_size(keep), (long)strlen("not a picture\n"));
    rast_framebuffer_free(&fb);
}

static int make_dir(void **state)
{
    (void)state;
    return temp_dir_make(test_dir, sizeof test_dir, RAST_BINARY_DIR, "png-level");
}

/* Remove the folder and what the tests left in it; a leftover temporary
 * file (".NAME.XXXXXX") is a failure. */
static int remove_dir(void **state)
{
    (void)state;
    int temps = 0;
    return (temp_dir_remove(test_dir, &temps) != 0 || temps != 0) ? -1 : 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_level_reads_back_the_same_pixels),
        cmocka_unit_test(higher_levels_are_no_larger),
        cmocka_unit_test(one_file_writers_use_the_default_level),
        cmocka_unit_test(level_out_of_range_writes_nothing),
    };
    return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
