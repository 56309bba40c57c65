/*
 * fuzz_png - a libFuzzer target for the PNG reader (rast-diff reads PNGs it
 * did not write).
 *
 * Each input is the bytes of a PNG file, read twice: at its own precision by
 * rast_png_read16_stream (as rast-diff reads standard input) and as 8-bit
 * RGBA by rast_png_read (through /proc/self/fd, as a file). Neither may
 * crash, leak or trip the sanitizers. Both must agree: the same outcome,
 * the same size, and the 8-bit pixels are the 16-bit ones rounded to 8 bits
 * (rast_image16_to_image). A success has a size within the limits, 8 or 16
 * bits and samples within them; a failure leaves the image empty and names
 * the file in its message.
 *
 * A header that asks for more than MAX_PIXELS pixels is skipped: the
 * reader would rightly allocate gigabytes for it, which is no bug but would
 * stop the fuzzer at its memory limit.
 *
 * docs/fuzzing.md says how to build and run it; replay.c runs the same
 * function over saved inputs as an ordinary test.
 */
#define _GNU_SOURCE /* fmemopen, memfd_create */

#include "rast/image.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { MAX_PIXELS = 1 << 22 };

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* The size IHDR declares, which libpng requires to be the first chunk:
 * the 8-byte signature, then length, "IHDR", width, height. */
static bool too_large(const uint8_t *data, size_t size)
{
    if (size < 24 || memcmp(data + 12, "IHDR", 4) != 0) {
        return false;
    }
    return (uint64_t)be32(data + 16) * be32(data + 20) > MAX_PIXELS;
}

static void check_failure(const char *name, const rast_error *err, const void *pixels)
{
    if (pixels != NULL || strncmp(err->message, name, strlen(name)) != 0 ||
        strstr(err->message, ": error: ") == NULL) {
        abort();
    }
}

static rast_status read16(const uint8_t *data, size_t size, rast_image16 *img)
{
    /* fmemopen refuses an empty buffer: read an empty file instead. Opened
     * for reading, it never writes to the buffer it is given. */
    FILE *fp = size > 0 ? fmemopen((void *)(uintptr_t)data, size, "rb") : fopen("/dev/null", "rb");
    if (fp == NULL) {
        abort();
    }
    rast_error err = {0};
    rast_status st = rast_png_read16_stream(fp, "fuzz.png", img, &err);
    fclose(fp);
    if (st != RAST_OK) {
        check_failure("fuzz.png", &err, img->rgba);
        return st;
    }
    if (img->width < 1 || img->height < 1 || img->width > RAST_IMAGE_MAX_SIZE ||
        img->height > RAST_IMAGE_MAX_SIZE || (img->bits != 8 && img->bits != 16)) {
        abort();
    }
    size_t n = 4 * (size_t)img->width * (size_t)img->height;
    for (size_t i = 0; i < n && img->bits == 8; i++) {
        if (img->rgba[i] > 255) {
            abort();
        }
    }
    return st;
}

static rast_status read8(const uint8_t *data, size_t size, rast_image *img)
{
    int fd = memfd_create("fuzz.png", 0);
    if (fd < 0 || (size > 0 && write(fd, data, size) != (ssize_t)size)) {
        abort();
    }
    char path[64];
    snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    rast_error err = {0};
    rast_status st = rast_png_read(path, img, &err);
    close(fd);
    if (st != RAST_OK) {
        check_failure(path, &err, img->rgba);
    }
    return st;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (too_large(data, size)) {
        return 0;
    }
    rast_image16 wide;
    rast_image narrow;
    rast_status st16 = read16(data, size, &wide);
    rast_status st8 = read8(data, size, &narrow);
    if ((st16 == RAST_OK) != (st8 == RAST_OK)) {
        abort();
    }
    if (st16 == RAST_OK) {
        rast_image rounded;
        rast_error err;
        if (rast_image16_to_image(&wide, &rounded, &err) != RAST_OK) {
            abort();
        }
        size_t bytes = 4 * (size_t)narrow.width * (size_t)narrow.height;
        if (rounded.width != narrow.width || rounded.height != narrow.height ||
            memcmp(rounded.rgba, narrow.rgba, bytes) != 0) {
            abort();
        }
        rast_image_free(&rounded);
    }
    rast_image16_free(&wide);
    rast_image_free(&narrow);
    return 0;
}
