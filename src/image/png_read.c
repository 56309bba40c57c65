/*
 * Reading PNG files through libpng into 8-bit RGBA, bottom row first (see
 * rast/image.h; the setjmp rules are in image/png_internal.h).
 */
#include "rast/image.h"

#include "image/png_internal.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

void rast_png_on_error_(png_structp png, png_const_charp msg)
{
    rast_png_io *io = png_get_error_ptr(png);
    snprintf(io->message, sizeof io->message, "%s", msg != NULL ? msg : "unknown error");
    png_longjmp(png, 1);
}

void rast_png_on_warning_(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* What a read allocates; freed by the caller whether decoding succeeded or
 * jumped out. */
typedef struct png_read_state {
    rast_png_io io;
    uint8_t *pixels;
    png_bytep *rows;
    int width, height;
    unsigned long file_width, file_height; /* as the header says */
    rast_status size_status;               /* that size against rast's limits */
} png_read_state;

/* Ask libpng for 8-bit RGBA whatever the file holds. No gamma correction:
 * the samples are taken as they are stored. */
static void request_rgba8(png_structp png, png_infop info)
{
    int color = png_get_color_type(png, info);
    int depth = png_get_bit_depth(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
    }
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
    }
    if (png_get_valid(png, info, PNG_INFO_tRNS)) {
        png_set_tRNS_to_alpha(png);
    } else if ((color & PNG_COLOR_MASK_ALPHA) == 0) {
        png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    }
    if (depth == 16) {
        png_set_scale_16(png); /* rounds 16 -> 8 bits, not truncates */
    }
    if ((color & PNG_COLOR_MASK_COLOR) == 0) {
        png_set_gray_to_rgb(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

/* Decode io.fp (its signature already checked) into s->pixels. */
static int decode_png(png_read_state *s)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s->io, rast_png_on_error_,
                                             rast_png_on_warning_);
    if (png == NULL) {
        snprintf(s->io.message, sizeof s->io.message, "cannot create the PNG reader");
        return -1;
    }
    png_infop info = png_create_info_struct(png);
    if (info == NULL) {
        png_destroy_read_struct(&png, NULL, NULL);
        snprintf(s->io.message, sizeof s->io.message, "cannot create the PNG reader");
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        return -1;
    }
    png_init_io(png, s->io.fp);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    /* libpng itself refuses sizes above 10^6; refuse ours before any
     * allocation for the pixels. */
    s->file_width = png_get_image_width(png, info);
    s->file_height = png_get_image_height(png, info);
    s->width = (s->file_width > RAST_IMAGE_MAX_SIZE) ? RAST_IMAGE_MAX_SIZE + 1 : (int)s->file_width;
    s->height =
        (s->file_height > RAST_IMAGE_MAX_SIZE) ? RAST_IMAGE_MAX_SIZE + 1 : (int)s->file_height;
    s->size_status = rast_image_check_size(s->width, s->height, NULL, NULL, NULL);
    if (s->size_status != RAST_OK) {
        png_error(png, "image size out of range");
    }
    request_rgba8(png, info);
    size_t w = (size_t)s->width, h = (size_t)s->height;
    if (png_get_rowbytes(png, info) != 4 * w) {
        png_error(png, "unexpected row size after conversion to RGBA");
    }
    s->pixels = malloc(4 * w * h);
    s->rows = malloc(h * sizeof *s->rows);
    if (s->pixels == NULL || s->rows == NULL) {
        png_error(png, "out of memory");
    }
    /* PNG row i (top first) lands in framebuffer row h-1-i (bottom first). */
    for (size_t i = 0; i < h; i++) {
        s->rows[i] = s->pixels + 4 * w * (h - 1 - i);
    }
    png_read_image(png, s->rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    return 0;
}

rast_status rast_png_read(const char *path, rast_image *out, rast_error *err)
{
    if (out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no image to read into",
                              path ? path : "(null)");
    }
    memset(out, 0, sizeof *out);
    if (path == NULL || path[0] == '\0') {
        return rast_error_set(err, RAST_EINVAL, "error: no PNG file name given");
    }
    png_read_state s = {.io = {.fp = fopen(path, "rb"), .message = ""}};
    if (s.io.fp == NULL) {
        return rast_error_set(err, RAST_EIO, "%s: error: cannot open: %s", path, strerror(errno));
    }
    rast_status st = RAST_OK;
    png_byte sig[8];
    size_t got = fread(sig, 1, sizeof sig, s.io.fp);
    if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        st = ferror(s.io.fp) ? rast_error_set(err, RAST_EIO, "%s: error: cannot read: %s", path,
                                              strerror(errno))
                             : rast_error_set(err, RAST_EPARSE, "%s: error: not a PNG file", path);
    } else if (decode_png(&s) != 0) {
        if (ferror(s.io.fp)) {
            st = rast_error_set(err, RAST_EIO, "%s: error: cannot read: %s", path, strerror(errno));
        } else if (s.size_status != RAST_OK) {
            st = rast_error_set(err, s.size_status, "%s: error: image size %lux%lu exceeds %dx%d",
                                path, s.file_width, s.file_height, RAST_IMAGE_MAX_SIZE,
                                RAST_IMAGE_MAX_SIZE);
        } else {
            st = rast_error_set(err, RAST_EPARSE, "%s: error: bad or truncated PNG: %s", path,
                                s.io.message);
        }
    }
    fclose(s.io.fp);
    free(s.rows);
    if (st != RAST_OK) {
        free(s.pixels);
        return st;
    }
    out->width = s.width;
    out->height = s.height;
    out->rgba = s.pixels;
    return RAST_OK;
}
