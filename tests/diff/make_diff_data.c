/*
 * make_diff_data DIR: writes the PNGs the rast-diff command-line tests use.
 * Each is a small picture of one case of docs/rast-diff.md.
 */
#include "rast/image.h"

#include <stdio.h>
#include <string.h>

enum { W = 64, H = 64 };

/* Pixel (x, y) with y down, as the PNG shows it. */
static void set(rast_image *img, int x, int y, uint8_t v)
{
    uint8_t *p = img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
    p[0] = p[1] = p[2] = v;
    p[3] = 255;
}

/* Black left of column `edge`, white from it on. */
static void split(rast_image *img, int edge)
{
    for (int y = 0; y < img->height; y++) {
        for (int x = 0; x < img->width; x++) {
            set(img, x, y, x < edge ? 0 : 255);
        }
    }
}

static int save(const char *dir, const char *name, const rast_image *img, rast_png_format fmt)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    rast_error err;
    if (rast_png_write_image(path, img, fmt, &err) != RAST_OK) {
        fprintf(stderr, "make_diff_data: %s\n", err.message);
        return -1;
    }
    return 0;
}

static int write_text(const char *dir, const char *name, const char *text, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(text, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "make_diff_data: cannot write %s\n", path);
        return -1;
    }
    return 0;
}

/* The first half of edge.png: a PNG cut short. */
static int write_truncated(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/edge.png", dir);
    FILE *f = fopen(path, "rb");
    char buf[8192];
    size_t n = f != NULL ? fread(buf, 1, sizeof buf, f) : 0;
    if (f != NULL) {
        fclose(f);
    }
    return n < 16 ? -1 : write_text(dir, "truncated.png", buf, n / 2);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: make_diff_data DIR\n");
        return 2;
    }
    const char *dir = argv[1];
    rast_image img, small;
    if (rast_image_init(&img, W, H, NULL) != RAST_OK ||
        rast_image_init(&small, W / 2, H, NULL) != RAST_OK) {
        return 1;
    }
    int bad = 0;
    split(&img, 32);
    bad |= save(dir, "edge.png", &img, RAST_PNG_RGB8);
    bad |= save(dir, "edge_rgba.png", &img, RAST_PNG_RGBA8); /* same pixels, other bytes */
    set(&img, 32, 5, 0);
    set(&img, 32, 30, 0);
    set(&img, 32, 55, 0);
    bad |= save(dir, "edge_shift3.png", &img, RAST_PNG_RGB8); /* scattered shifts */
    split(&img, 33);
    bad |= save(dir, "edge_moved.png", &img, RAST_PNG_RGB8); /* the whole edge moved */
    split(&img, 64);
    bad |= save(dir, "flat.png", &img, RAST_PNG_RGB8);
    set(&img, 40, 10, 90);
    bad |= save(dir, "flat_dot.png", &img, RAST_PNG_RGB8); /* one pixel changed at (40,10) */
    split(&small, 16);
    bad |= save(dir, "small.png", &small, RAST_PNG_RGB8);
    bad |= write_text(dir, "notpng.png", "not a picture\n", 14);
    bad |= write_truncated(dir);
    rast_image_free(&img);
    rast_image_free(&small);
    return bad ? 1 : 0;
}
