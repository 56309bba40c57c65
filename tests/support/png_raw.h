/*
 * png_raw.h - writing test PNGs of any kind libpng writes (grey, grey+alpha,
 * RGB, RGBA, palette; 1 to 16 bits per sample; tRNS; interlaced), for the
 * tests of the PNG reader and of rast-diff. rast's own writer makes only
 * 8-bit RGB and RGBA and 16-bit grey depth pictures.
 *
 *     const unsigned char grey16[4] = {0x12, 0x34, 0xff, 0xff}; // two pixels
 *     png_raw_image img = {.width = 2, .height = 1, .bit_depth = 16,
 *                          .color_type = PNG_COLOR_TYPE_GRAY,
 *                          .rows = grey16, .row_bytes = 4};
 *     if (png_raw_write("two.png", &img) != 0) { ... }
 */
#ifndef RAST_TEST_PNG_RAW_H
#define RAST_TEST_PNG_RAW_H

#include <png.h>

#include <stddef.h>

typedef struct png_raw_image {
    png_uint_32 width, height;
    int bit_depth;  /* 1, 2, 4, 8, 16 as the colour type allows */
    int color_type; /* PNG_COLOR_TYPE_... */
    /* The rows as stored in the file, top first, row_bytes each (16-bit
     * samples big-endian, low depths packed from the high bit). */
    const unsigned char *rows;
    size_t row_bytes;
    const png_color *palette; /* palette images: the entries */
    int palette_len;
    const png_byte *trns; /* palette: alpha per entry; else NULL */
    int trns_len;
    const png_color_16 *trns_colour; /* grey or RGB: the transparent colour; else NULL */
    int interlace;                   /* Adam7 when non-zero */
} png_raw_image;

/* Write img to path. Returns 0, or -1 with a line on stderr. */
int png_raw_write(const char *path, const png_raw_image *img);

#endif
