/*
 * make_png_seeds - write small valid PNGs of every kind the reader takes,
 * as the seed corpus of fuzz_png.
 *
 *     make_png_seeds DIR
 *
 * Grey at 1, 4, 8 and 16 bits, grey with alpha, RGB and RGBA at 8 and 16
 * bits, palettes of 2 and 8 bits, a transparent colour or palette alpha
 * (tRNS), and Adam7 interlacing, each a few pixels of a pattern. The
 * files in tests/fuzz/regress/png/ came from this program; they are kept
 * in the tree so that every build replays them.
 */
#include "png_raw.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct seed {
    const char *name;
    int width, height, bit_depth, color_type;
    int trns;      /* a tRNS chunk: palette alpha or a transparent colour */
    int interlace; /* Adam7 */
} seed;

static const seed seeds[] = {
    {"grey1.png", 11, 3, 1, PNG_COLOR_TYPE_GRAY, 0, 0},
    {"grey4.png", 5, 4, 4, PNG_COLOR_TYPE_GRAY, 0, 0},
    {"grey8-trns.png", 4, 3, 8, PNG_COLOR_TYPE_GRAY, 1, 0},
    {"grey16.png", 3, 2, 16, PNG_COLOR_TYPE_GRAY, 0, 0},
    {"grey16-adam7.png", 9, 9, 16, PNG_COLOR_TYPE_GRAY, 0, 1},
    {"grey-alpha8.png", 3, 3, 8, PNG_COLOR_TYPE_GRAY_ALPHA, 0, 0},
    {"grey-alpha16.png", 2, 3, 16, PNG_COLOR_TYPE_GRAY_ALPHA, 0, 0},
    {"rgb8.png", 4, 4, 8, PNG_COLOR_TYPE_RGB, 0, 0},
    {"rgb8-adam7.png", 9, 7, 8, PNG_COLOR_TYPE_RGB, 0, 1},
    {"rgb16-trns.png", 3, 3, 16, PNG_COLOR_TYPE_RGB, 1, 0},
    {"rgba8.png", 5, 2, 8, PNG_COLOR_TYPE_RGB_ALPHA, 0, 0},
    {"rgba16.png", 2, 2, 16, PNG_COLOR_TYPE_RGB_ALPHA, 0, 0},
    {"palette2.png", 7, 3, 2, PNG_COLOR_TYPE_PALETTE, 0, 0},
    {"palette8-trns-adam7.png", 6, 6, 8, PNG_COLOR_TYPE_PALETTE, 1, 1},
};

static int channels(int color_type)
{
    switch (color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA:
        return 2;
    case PNG_COLOR_TYPE_RGB:
        return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA:
        return 4;
    default:
        return 1;
    }
}

static int write_seed(const char *dir, const seed *s)
{
    size_t row_bytes =
        ((size_t)s->width * (size_t)channels(s->color_type) * (size_t)s->bit_depth + 7) / 8;
    unsigned char rows[1024];
    if (row_bytes * (size_t)s->height > sizeof rows) {
        return -1;
    }
    /* Any bytes are valid samples; a full palette makes any index valid. */
    for (size_t i = 0; i < row_bytes * (size_t)s->height; i++) {
        rows[i] = (unsigned char)(i * 37u + 11u);
    }
    png_color palette[256];
    png_byte alpha[256];
    for (int i = 0; i < 256; i++) {
        palette[i] = (png_color){(png_byte)i, (png_byte)(255 - i), (png_byte)(i * 7)};
        alpha[i] = (png_byte)(i * 5);
    }
    png_color_16 transparent = {.gray = 0x0b, .red = 0x0b0b, .green = 0x3030, .blue = 0x5555};
    png_raw_image img = {.width = (png_uint_32)s->width,
                         .height = (png_uint_32)s->height,
                         .bit_depth = s->bit_depth,
                         .color_type = s->color_type,
                         .rows = rows,
                         .row_bytes = row_bytes,
                         .interlace = s->interlace};
    if (s->color_type == PNG_COLOR_TYPE_PALETTE) {
        img.palette = palette;
        img.palette_len = 1 << s->bit_depth;
        if (s->trns) {
            img.trns = alpha;
            img.trns_len = img.palette_len;
        }
    } else if (s->trns) {
        img.trns_colour = &transparent;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, s->name);
    return png_raw_write(path, &img);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: make_png_seeds DIR\n");
        return 2;
    }
    int bad = 0;
    for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
        bad |= write_seed(argv[1], &seeds[i]);
    }
    return bad ? 1 : 0;
}
