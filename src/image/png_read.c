/*
 * Reading PNG files through libpng into RGBA, bottom row first: 8-bit for
 * rast_png_read, the file's own precision for rast_png_read16 (see
 * rast/image.h; the setjmp rules are in image/png_internal.h).
 */
#include "rast/image.h"

#include "image/png_internal.h"

#include <errno.h>
#include <stdbool.h>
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
    bool keep16;       /* rast_png_read16: 16-bit samples stay 16-bit */
    uint8_t *pixels;   /* !keep16: width * height * 4 bytes */
    uint16_t *samples; /* keep16: width * height * 4 samples */
    png_bytep *rows;
    int width, height;
    int bits;                              /* per sample after libpng's conversion: 8 or 16 */
    unsigned long file_width, file_height; /* as the header says */
    rast_status size_status;               /* that size against rast's limits */
} png_read_state;

/* Ask libpng for RGBA whatever the file holds: 8 bits per sample, or 16 for
 * a 16-bit file when keep16. No gamma correction: the samples are taken as
 * they are stored. */
static void request_rgba(png_structp png, png_infop info, bool keep16)
{
    int color = png_get_color_type(png, info);
    int depth = png_get_bit_depth(png, info);
    bool sixteen = depth == 16 && keep16;
    if (color == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
    }
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
    }
    if (png_get_valid(png, info, PNG_INFO_tRNS)) {
        png_set_tRNS_to_alpha(png);
    } else if ((color & PNG_COLOR_MASK_ALPHA) == 0) {
        png_set_filler(png, sixteen ? 0xffff : 0xff, PNG_FILLER_AFTER);
    }
    if (depth == 16 && !keep16) {
        png_set_scale_16(png); /* rounds 16 -> 8 bits, not truncates */
    }
    if ((color & PNG_COLOR_MASK_COLOR) == 0) {
        png_set_gray_to_rgb(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

/* The buffer libpng decodes into, and its row pointers: PNG row i (top
 * first) lands in image row h-1-i (bottom first). For rast_png_read16 every
 * row has room for 4w uint16_t samples; an 8-bit file's row is decoded into
 * the second half of that room and widened in place afterwards. */
static int allocate_rows(png_read_state *s)
{
    size_t w = (size_t)s->width, h = (size_t)s->height;
    s->rows = malloc(h * sizeof *s->rows);
    if (s->keep16) {
        s->samples = malloc(4 * w * h * sizeof *s->samples);
    } else {
        s->pixels = malloc(4 * w * h);
    }
    if (s->rows == NULL || (s->samples == NULL && s->pixels == NULL)) {
        return -1;
    }
    for (size_t i = 0; i < h; i++) {
        size_t row = 4 * w * (h - 1 - i);
        s->rows[i] = s->keep16 ? (png_bytep)(s->samples + row) + (s->bits == 8 ? 4 * w : 0)
                               : s->pixels + row;
    }
    return 0;
}

/* rast_png_read16, after decoding: make each row's bytes uint16_t samples.
 * 16-bit: PNG stores each sample big-endian, two bytes in its own place.
 * 8-bit: the row's bytes sit in the second half of its room; sample j is
 * written over bytes 2j and 2j+1, which are before every byte (4w + j and
 * on) still to be read, so widening from the front is safe. */
static void widen_rows(png_read_state *s)
{
    size_t n = 4 * (size_t)s->width;
    for (int y = 0; y < s->height; y++) {
        uint16_t *row = s->samples + n * (size_t)y;
        const unsigned char *bytes = (const unsigned char *)row;
        for (size_t j = 0; j < n; j++) {
            unsigned v =
                s->bits == 16 ? (unsigned)bytes[2 * j] << 8 | bytes[2 * j + 1] : bytes[n + j];
            row[j] = (uint16_t)v;
        }
    }
}

/* Decode io.fp (its signature already checked) into s's buffer. */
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
    request_rgba(png, info, s->keep16);
    s->bits = png_get_bit_depth(png, info);
    if ((s->bits != 8 && s->bits != 16) ||
        png_get_rowbytes(png, info) != 4 * (size_t)s->width * (size_t)(s->bits / 8)) {
        png_error(png, "unexpected row size after conversion to RGBA");
    }
    if (allocate_rows(s) != 0) {
        png_error(png, "out of memory");
    }
    png_read_image(png, s->rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    return 0;
}

/* Check the signature and decode from s->io.fp; name names the file in
 * messages. On failure the caller frees what s holds. */
static rast_status read_stream(png_read_state *s, const char *name, rast_error *err)
{
    png_byte sig[8];
    size_t got = fread(sig, 1, sizeof sig, s->io.fp);
    if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        return ferror(s->io.fp)
                   ? rast_error_set(err, RAST_EIO, "%s: error: cannot read: %s", name,
                                    strerror(errno))
                   : rast_error_set(err, RAST_EPARSE, "%s: error: not a PNG file", name);
    }
    if (decode_png(s) == 0) {
        if (s->keep16) {
            widen_rows(s);
        }
        return RAST_OK;
    }
    if (ferror(s->io.fp)) {
        return rast_error_set(err, RAST_EIO, "%s: error: cannot read: %s", name, strerror(errno));
    }
    if (s->size_status != RAST_OK) {
        return rast_error_set(err, s->size_status, "%s: error: image size %lux%lu exceeds %dx%d",
                              name, s->file_width, s->file_height, RAST_IMAGE_MAX_SIZE,
                              RAST_IMAGE_MAX_SIZE);
    }
    return rast_error_set(err, RAST_EPARSE, "%s: error: bad or truncated PNG: %s", name,
                          s->io.message);
}

/* Open path, read it into s, close it. */
static rast_status read_file(png_read_state *s, const char *path, rast_error *err)
{
    if (path == NULL || path[0] == '\0') {
        return rast_error_set(err, RAST_EINVAL, "error: no PNG file name given");
    }
    s->io.fp = fopen(path, "rb");
    if (s->io.fp == NULL) {
        return rast_error_set(err, RAST_EIO, "%s: error: cannot open: %s", path, strerror(errno));
    }
    rast_status st = read_stream(s, path, err);
    fclose(s->io.fp);
    s->io.fp = NULL;
    return st;
}

rast_status rast_png_read(const char *path, rast_image *out, rast_error *err)
{
    if (out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no image to read into",
                              path ? path : "(null)");
    }
    memset(out, 0, sizeof *out);
    png_read_state s = {.keep16 = false};
    rast_status st = read_file(&s, path, err);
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

/* Hand a finished rast_png_read16 over to out, or free it after an error. */
static rast_status finish16(png_read_state *s, rast_status st, rast_image16 *out)
{
    free(s->rows);
    if (st != RAST_OK) {
        free(s->samples);
        return st;
    }
    out->width = s->width;
    out->height = s->height;
    out->bits = s->bits;
    out->rgba = s->samples;
    return RAST_OK;
}

rast_status rast_png_read16(const char *path, rast_image16 *out, rast_error *err)
{
    if (out == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no image to read into",
                              path ? path : "(null)");
    }
    memset(out, 0, sizeof *out);
    png_read_state s = {.keep16 = true};
    return finish16(&s, read_file(&s, path, err), out);
}

rast_status rast_png_read16_stream(FILE *fp, const char *name, rast_image16 *out, rast_error *err)
{
    if (name == NULL) {
        name = "<stream>";
    }
    if (out == NULL || fp == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: nothing to read from or into", name);
    }
    memset(out, 0, sizeof *out);
    png_read_state s = {.io = {.fp = fp}, .keep16 = true};
    return finish16(&s, read_stream(&s, name, err), out);
}
