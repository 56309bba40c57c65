/* Writing test PNGs with libpng directly (see png_raw.h). */
#include "png_raw.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* What must be freed after a longjmp out of libpng, kept outside the
 * function that calls setjmp (see src/image/png_internal.h). */
typedef struct raw_state {
    FILE *f;
    png_bytep *rows;
} raw_state;

static int encode(raw_state *s, const png_raw_image *img)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png != NULL ? png_create_info_struct(png) : NULL;
    if (info == NULL) {
        png_destroy_write_struct(&png, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, s->f);
    png_set_IHDR(png, info, img->width, img->height, img->bit_depth, img->color_type,
                 img->interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (img->palette != NULL) {
        png_set_PLTE(png, info, img->palette, img->palette_len);
    }
    if (img->trns != NULL || img->trns_colour != NULL) {
        png_set_tRNS(png, info, img->trns, img->trns_len, img->trns_colour);
    }
    for (png_uint_32 y = 0; y < img->height; y++) {
        s->rows[y] = (png_bytep)(uintptr_t)(img->rows + y * img->row_bytes);
    }
    png_set_rows(png, info, s->rows);
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int png_raw_write(const char *path, const png_raw_image *img)
{
    raw_state s = {fopen(path, "wb"), malloc(img->height * sizeof(png_bytep))};
    int bad = s.f == NULL || s.rows == NULL || encode(&s, img) != 0;
    if (s.f != NULL && fclose(s.f) != 0) {
        bad = 1;
    }
    free(s.rows);
    if (bad) {
        fprintf(stderr, "png_raw_write: cannot write %s\n", path);
        return -1;
    }
    return 0;
}
