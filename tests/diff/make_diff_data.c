/*
 * make_diff_data DIR: writes the PNGs the rast-diff command-line tests use.
 * Each is a small picture of one case of docs/rast-diff.md. rast writes the
 * 8-bit RGB ones; png_raw (tests/support) the 16-bit, grey, palette ones.
 */
#include "png_raw.h"
#include "rast/image.h"

#include <stdbool.h>
#include <stdint.h>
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

/* Black above row `edge`, white from it down. */
static void split_h(rast_image *img, int edge)
{
    for (int y = 0; y < img->height; y++) {
        for (int x = 0; x < img->width; x++) {
            set(img, x, y, y < edge ? 0 : 255);
        }
    }
}

static void fill_rect(rast_image *img, int x0, int y0, int w, int h, uint8_t v)
{
    for (int y = y0; y < y0 + h; y++) {
        for (int x = x0; x < x0 + w; x++) {
            set(img, x, y, v);
        }
    }
}

/* An anti-aliased vertical edge: black, one column of grey `ramp` at x = 31,
 * white. */
static void aa_edge(rast_image *img, uint8_t ramp)
{
    split(img, 32);
    fill_rect(img, 31, 0, 1, img->height, ramp);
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

/* ---- PNGs rast does not write ----------------------------------------------- */

static int save_raw(const char *dir, const char *name, const png_raw_image *img)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return png_raw_write(path, img);
}

/* A depth-like 16-bit grey picture: 30000, with a square of 50000 at
 * (10..19, 10..19) so that it is not empty, and a square of `patch` at
 * (40..47, 40..47); written as grey, or as RGBA with opaque alpha. */
static int save_depth16(const char *dir, const char *name, uint16_t patch, int rgba)
{
    static unsigned char rows[W * H * 8];
    int channels = rgba ? 4 : 1;
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            bool square = x >= 10 && x < 20 && y >= 10 && y < 20;
            bool patched = x >= 40 && x < 48 && y >= 40 && y < 48;
            uint16_t v = square ? 50000 : patched ? patch : 30000;
            for (int k = 0; k < channels; k++) {
                uint16_t s = (k == 3) ? 65535 : v;
                unsigned char *b = rows + 2 * (channels * (y * W + x) + k);
                b[0] = (unsigned char)(s >> 8);
                b[1] = (unsigned char)(s & 0xff);
            }
        }
    }
    png_raw_image img = {.width = W,
                         .height = H,
                         .bit_depth = 16,
                         .color_type = rgba ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = (size_t)(2 * channels * W)};
    return save_raw(dir, name, &img);
}

/* save_depth16's picture (patch 30000) rounded to 8-bit grey:
 * 30000 -> 117, 50000 -> 195. */
static int save_depth8(const char *dir)
{
    static unsigned char rows[W * H];
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            rows[y * W + x] = (x >= 10 && x < 20 && y >= 10 && y < 20) ? 195 : 117;
        }
    }
    png_raw_image img = {.width = W,
                         .height = H,
                         .bit_depth = 8,
                         .color_type = PNG_COLOR_TYPE_GRAY,
                         .rows = rows,
                         .row_bytes = W};
    return save_raw(dir, "depth8.png", &img);
}

/* edge.png's picture in one bit per pixel: as 1-bit grey, and as a 1-bit
 * palette of black and white. */
static int save_low_bit_edges(const char *dir)
{
    static unsigned char rows[H * (W / 8)];
    for (int y = 0; y < H; y++) {
        for (int i = 0; i < W / 8; i++) {
            rows[y * (W / 8) + i] = (i >= 4) ? 0xff : 0x00; /* x >= 32 white */
        }
    }
    png_raw_image grey = {.width = W,
                          .height = H,
                          .bit_depth = 1,
                          .color_type = PNG_COLOR_TYPE_GRAY,
                          .rows = rows,
                          .row_bytes = W / 8};
    const png_color bw[2] = {{0, 0, 0}, {255, 255, 255}};
    png_raw_image pal = grey;
    pal.color_type = PNG_COLOR_TYPE_PALETTE;
    pal.palette = bw;
    pal.palette_len = 2;
    pal.interlace = 1;
    return save_raw(dir, "edge_grey1.png", &grey) | save_raw(dir, "edge_palette.png", &pal);
}

static int save_raw_cases(const char *dir)
{
    int bad = 0;
    bad |= save_depth16(dir, "depth16.png", 30000, 0);
    bad |= save_depth16(dir, "depth16_rgba.png", 30000, 1); /* the same samples as RGBA */
    bad |= save_depth16(dir, "depth16_200.png", 30200, 0);  /* a patch 200/65535 off */
    bad |= save_depth8(dir);
    bad |= save_low_bit_edges(dir);
    return bad;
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
    fill_rect(&img, 0, 0, W, H, 128);
    bad |= save(dir, "grey.png", &img, RAST_PNG_RGB8);
    fill_rect(&img, 20, 20, 4, 4, 129);
    bad |= save(dir, "grey_lsb.png", &img, RAST_PNG_RGB8); /* 16 pixels 1 LSB off */
    split_h(&img, 32);
    bad |= save(dir, "edge_h.png", &img, RAST_PNG_RGB8);
    set(&img, 9, 32, 0);
    set(&img, 34, 32, 0);
    set(&img, 59, 32, 0);
    bad |= save(dir, "edge_h_shift3.png", &img, RAST_PNG_RGB8); /* scattered shifts */
    split_h(&img, 33);
    bad |= save(dir, "edge_h_moved.png", &img, RAST_PNG_RGB8); /* the whole edge moved */
    aa_edge(&img, 128);
    bad |= save(dir, "aa.png", &img, RAST_PNG_RGB8);
    aa_edge(&img, 100);
    bad |= save(dir, "aa_other.png", &img, RAST_PNG_RGB8); /* another ramp colour */
    bad |= save_raw_cases(dir);
    bad |= write_text(dir, "notpng.png", "not a picture\n", 14);
    bad |= write_truncated(dir);
    rast_image_free(&img);
    rast_image_free(&small);
    return bad ? 1 : 0;
}
