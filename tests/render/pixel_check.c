/*
 * pixel_check - check one pixel of a PNG, or its size, for the render tests.
 *
 *     pixel_check IMAGE.png X Y R G B [A] [--tol N]
 *     pixel_check IMAGE.png --size W H
 *
 * X and Y are PNG coordinates: (0, 0) is the TOP-left pixel and Y grows
 * downwards, as an image viewer shows them (not rast's window coordinates,
 * whose y grows upwards from the bottom row). R G B [A] are 0..255; without
 * A the alpha channel is not compared. --tol N accepts each channel within
 * N of the expected value (default 0: exact). --size checks that the image
 * decodes and is W x H.
 *
 * Exit 0 when the pixel (or size) matches, 1 when it does not or the image
 * cannot be read (the actual value is printed), 2 on bad arguments.
 */
#include "rast/image.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] = "usage: pixel_check IMAGE.png X Y R G B [A] [--tol N]\n"
                            "       pixel_check IMAGE.png --size W H\n"
                            "X, Y: PNG coordinates, (0, 0) the top-left pixel, Y down.\n";

/* A whole number from lo to hi, the whole string. */
static bool parse_int(const char *s, long lo, long hi, long *out)
{
    char *end = NULL;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) {
        return false;
    }
    *out = v;
    return true;
}

static int bad_usage(const char *what)
{
    fprintf(stderr, "pixel_check: %s\n%s", what, usage);
    return 2;
}

static int check_size(const rast_image *img, const char *path, long w, long h)
{
    if (img->width == w && img->height == h) {
        return 0;
    }
    printf("FAIL: %s is %dx%d, expected %ldx%ld\n", path, img->width, img->height, w, h);
    return 1;
}

typedef struct pixel_want {
    long x, y;
    long rgba[4];
    int channels; /* 3 or 4 */
    long tol;
} pixel_want;

static int check_pixel(const rast_image *img, const char *path, const pixel_want *want)
{
    if (want->x >= img->width || want->y >= img->height) {
        printf("FAIL: (%ld, %ld) lies outside %s (%dx%d)\n", want->x, want->y, path, img->width,
               img->height);
        return 1;
    }
    /* rast_png_read keeps the bottom row first: PNG row Y is row H-1-Y. */
    size_t row = (size_t)(img->height - 1 - want->y);
    const uint8_t *p = img->rgba + (row * (size_t)img->width + (size_t)want->x) * 4;
    bool ok = true;
    for (int c = 0; c < want->channels; c++) {
        long d = (long)p[c] - want->rgba[c];
        if (d > want->tol || d < -want->tol) {
            ok = false;
        }
    }
    if (ok) {
        return 0;
    }
    printf("FAIL: %s pixel (%ld, %ld) from the top left is %d %d %d %d, expected %ld %ld %ld", path,
           want->x, want->y, p[0], p[1], p[2], p[3], want->rgba[0], want->rgba[1], want->rgba[2]);
    if (want->channels == 4) {
        printf(" %ld", want->rgba[3]);
    }
    printf(" (tolerance %ld)\n", want->tol);
    return 1;
}

/* argv[2..]: X Y R G B [A] [--tol N]. */
static int parse_pixel(int argc, char **argv, pixel_want *want)
{
    int n = 0;
    long nums[6];
    want->tol = 0;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--tol") == 0) {
            if (i + 1 >= argc || !parse_int(argv[i + 1], 0, 255, &want->tol)) {
                return bad_usage("--tol wants a number from 0 to 255");
            }
            i++;
            continue;
        }
        long limit = n < 2 ? 16383 : 255;
        if (n == 6 || !parse_int(argv[i], 0, limit, &nums[n])) {
            return bad_usage("X Y are pixel coordinates, R G B [A] numbers from 0 to 255");
        }
        n++;
    }
    if (n != 5 && n != 6) {
        return bad_usage("expected X Y R G B [A]");
    }
    want->x = nums[0];
    want->y = nums[1];
    want->channels = n - 2;
    for (int c = 0; c < want->channels; c++) {
        want->rgba[c] = nums[2 + c];
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        return bad_usage("too few arguments");
    }
    const char *path = argv[1];
    bool size_mode = strcmp(argv[2], "--size") == 0;
    long w = 0, h = 0;
    pixel_want want;
    if (size_mode) {
        if (argc != 5 || !parse_int(argv[3], 1, RAST_IMAGE_MAX_SIZE, &w) ||
            !parse_int(argv[4], 1, RAST_IMAGE_MAX_SIZE, &h)) {
            return bad_usage("--size wants W H");
        }
    } else {
        int st = parse_pixel(argc, argv, &want);
        if (st != 0) {
            return st;
        }
    }
    rast_image img;
    rast_error err = {0};
    if (rast_png_read(path, &img, &err) != RAST_OK) {
        printf("FAIL: %s\n", err.message);
        return 1;
    }
    int result = size_mode ? check_size(&img, path, w, h) : check_pixel(&img, path, &want);
    rast_image_free(&img);
    return result;
}
