/*
 * png_pixel - check pixels of a PNG, for the rast-osmesa tests.
 *
 *     png_pixel FILE [--size W H] [X Y #rrggbb[aa] ...]
 *     png_pixel FILE --dump
 *
 * X and Y are window coordinates: y up, (0, 0) the lower-left pixel, as in
 * rast's framebuffer (rast_png_read gives the bottom row first). Each check
 * must match exactly; without alpha digits only the colour is compared.
 * --dump prints every pixel as rrggbb, top row first. Exit 0 when everything
 * matches, 1 otherwise (each mismatch is printed), 2 on bad arguments.
 */
#include "rast/image.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse_hex(const char *s, unsigned char out[4], int *channels)
{
    size_t n = strlen(s);
    if (s[0] != '#' || (n != 7 && n != 9)) {
        return 0;
    }
    *channels = (int)(n - 1) / 2;
    for (int i = 0; i < *channels; i++) {
        char byte[3] = {s[1 + 2 * i], s[2 + 2 * i], '\0'};
        char *end = NULL;
        long v = strtol(byte, &end, 16);
        if (end == NULL || *end != '\0') {
            return 0;
        }
        out[i] = (unsigned char)v;
    }
    return 1;
}

static void dump(const rast_image *img)
{
    for (int y = img->height - 1; y >= 0; y--) {
        printf("y=%3d", y);
        for (int x = 0; x < img->width; x++) {
            const unsigned char *p = img->rgba + ((size_t)y * (size_t)img->width + (size_t)x) * 4;
            printf(" %02x%02x%02x", p[0], p[1], p[2]);
        }
        printf("\n");
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: png_pixel FILE [--size W H] [X Y #rrggbb[aa] ...] | --dump\n");
        return 2;
    }
    rast_image img;
    rast_error err = {0};
    if (rast_png_read(argv[1], &img, &err) != RAST_OK) {
        fprintf(stderr, "png_pixel: %s\n", err.message);
        return 1;
    }
    int bad = 0, i = 2;
    if (i < argc && strcmp(argv[i], "--dump") == 0) {
        dump(&img);
        rast_image_free(&img);
        return 0;
    }
    if (i + 2 < argc && strcmp(argv[i], "--size") == 0) {
        int w = atoi(argv[i + 1]), h = atoi(argv[i + 2]);
        if (w != img.width || h != img.height) {
            printf("size %dx%d, expected %dx%d\n", img.width, img.height, w, h);
            bad = 1;
        }
        i += 3;
    }
    for (; i + 2 < argc; i += 3) {
        int x = atoi(argv[i]), y = atoi(argv[i + 1]), channels = 0;
        unsigned char want[4] = {0, 0, 0, 0};
        if (!parse_hex(argv[i + 2], want, &channels)) {
            fprintf(stderr, "png_pixel: bad colour '%s'\n", argv[i + 2]);
            rast_image_free(&img);
            return 2;
        }
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
            printf("pixel (%d, %d) is outside the %dx%d image\n", x, y, img.width, img.height);
            bad = 1;
            continue;
        }
        const unsigned char *p = img.rgba + ((size_t)y * (size_t)img.width + (size_t)x) * 4;
        if (memcmp(p, want, (size_t)channels) != 0) {
            printf("pixel (%d, %d) is #%02x%02x%02x%02x, expected %s\n", x, y, p[0], p[1], p[2],
                   p[3], argv[i + 2]);
            bad = 1;
        }
    }
    if (i != argc) {
        fprintf(stderr, "png_pixel: checks come as X Y #rrggbb triples\n");
        bad = 2;
    }
    rast_image_free(&img);
    return bad;
}
