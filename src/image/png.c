/*
 * PNG files through libpng (see rast/image.h).
 *
 * libpng reports errors by longjmp to the setjmp point of the call that
 * failed. Every function here that calls setjmp keeps what it must clean
 * up after the jump in memory owned by its caller (a png_io or a
 * png_read_state passed by pointer), never in its own automatic variables
 * changed after setjmp: those would be indeterminate after the jump unless
 * volatile. The png_struct and png_info pointers are set before setjmp and
 * not changed after it, so they stay valid.
 *
 * Writing is atomic: the PNG is written to a temporary file made by mkstemp
 * beside the target ("DIR/.NAME.XXXXXX"), flushed, synced and closed with
 * every step checked, and only then renamed over the target. Any failure
 * removes the temporary file and leaves an existing target untouched. A new
 * file gets mode 0644; a replaced file keeps its mode. A target that is not a
 * regular file (/dev/null, a pipe) is written in place instead.
 */
#include "rast/image.h"

#include <png.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- libpng error handling --------------------------------------------- */

/* What the libpng callbacks need: the file (to tell an I/O error from bad
 * data) and room for libpng's message. */
typedef struct png_io {
    FILE *fp;
    char message[256];
} png_io;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_io *io = png_get_error_ptr(png);
    snprintf(io->message, sizeof io->message, "%s", msg != NULL ? msg : "unknown error");
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    /* Warnings (a bad ancillary chunk, say) do not stop the read. */
    (void)png;
    (void)msg;
}

/* ---- writing ----------------------------------------------------------- */

/* One PNG to write: its IHDR and a function that fills PNG row `png_y`
 * (0 = top) from the caller's pixels. */
typedef struct png_source {
    int width, height;
    int bit_depth, color_type;
    size_t row_bytes;
    void (*fill_row)(const struct png_source *src, int png_y, uint8_t *row);
    const uint8_t *rgba;        /* for colour */
    const rast_framebuffer *fb; /* for depth */
    double depth_scale;         /* 65535 / zr */
    int channels;               /* 3 or 4, for colour */
} png_source;

/* The framebuffer's row for PNG row png_y: PNG rows run top to bottom. */
static size_t source_row(const png_source *src, int png_y)
{
    return (size_t)(src->height - 1 - png_y) * (size_t)src->width;
}

static void fill_colour_row(const png_source *src, int png_y, uint8_t *row)
{
    const uint8_t *in = src->rgba + 4 * source_row(src, png_y);
    size_t c = (size_t)src->channels;
    for (size_t x = 0; x < (size_t)src->width; x++) {
        memcpy(row + c * x, in + 4 * x, c);
    }
}

static void fill_depth_row(const png_source *src, int png_y, uint8_t *row)
{
    const uint32_t *in = src->fb->depth + source_row(src, png_y);
    for (size_t x = 0; x < (size_t)src->width; x++) {
        double v = round((double)in[x] * src->depth_scale);
        uint16_t g = (v >= 65535.0) ? 65535 : (uint16_t)v;
        row[2 * x] = (uint8_t)(g >> 8); /* PNG samples are big-endian */
        row[2 * x + 1] = (uint8_t)(g & 0xff);
    }
}

/* Encode src into io->fp. row is src->row_bytes long. */
static int encode_png(png_io *io, const png_source *src, uint8_t *row)
{
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, io, on_png_error, on_png_warning);
    if (png == NULL) {
        snprintf(io->message, sizeof io->message, "cannot create the PNG writer");
        return -1;
    }
    png_infop info = png_create_info_struct(png);
    if (info == NULL) {
        png_destroy_write_struct(&png, NULL);
        snprintf(io->message, sizeof io->message, "cannot create the PNG writer");
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, io->fp);
    png_set_IHDR(png, info, (png_uint_32)src->width, (png_uint_32)src->height, src->bit_depth,
                 src->color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < src->height; y++) {
        src->fill_row(src, y, row);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

/* "DIR/.NAME.XXXXXX" for path "DIR/NAME" (DIR "." when path has no slash). */
static char *temp_template(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *name = (slash != NULL) ? slash + 1 : path;
    size_t dir_len = (slash != NULL) ? (size_t)(slash - path) : 1;
    const char *dir = (slash != NULL) ? path : ".";
    if (slash == path) {
        dir_len = 0; /* "/NAME": the root folder */
    }
    size_t len = dir_len + 2 + strlen(name) + 8;
    char *t = malloc(len);
    if (t != NULL) {
        snprintf(t, len, "%.*s/.%s.XXXXXX", (int)dir_len, dir, name);
    }
    return t;
}

/* The mode the written file should have: the target's if it exists. */
static mode_t target_mode(const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
        return st.st_mode & 07777;
    }
    return 0644;
}

/* Flush, sync and close fp, each step checked; the stream is closed either
 * way. Returns 0 or an errno value. */
static int finish_file(FILE *fp)
{
    int e = 0;
    if (fflush(fp) != 0 || ferror(fp)) {
        e = errno ? errno : EIO;
    } else if (fsync(fileno(fp)) != 0) {
        e = errno;
    }
    if (fclose(fp) != 0 && e == 0) {
        e = errno ? errno : EIO;
    }
    return e;
}

static rast_status write_atomically(const char *path, const png_source *src, rast_error *err)
{
    uint8_t *row = malloc(src->row_bytes);
    char *tmp = temp_template(path);
    if (row == NULL || tmp == NULL) {
        free(row);
        free(tmp);
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    rast_status st = RAST_OK;
    int fd = mkstemp(tmp);
    if (fd < 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot create a temporary file: %s", path,
                            strerror(errno));
        goto done_no_file;
    }
    png_io io = {.fp = fdopen(fd, "wb"), .message = ""};
    if (io.fp == NULL) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot open %s: %s", path, tmp,
                            strerror(errno));
        close(fd);
        goto done;
    }
    if (fchmod(fd, target_mode(path)) != 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot set the mode of %s: %s", path, tmp,
                            strerror(errno));
        fclose(io.fp);
        goto done;
    }
    errno = 0;
    if (encode_png(&io, src, row) != 0) {
        int e = errno;
        fclose(io.fp);
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s%s%s", path,
                            io.message, e ? ": " : "", e ? strerror(e) : "");
        goto done;
    }
    int e = finish_file(io.fp);
    if (e != 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                            strerror(e));
        goto done;
    }
    if (rename(tmp, path) != 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot rename the temporary file: %s", path,
                            strerror(errno));
    }
done:
    if (st != RAST_OK) {
        unlink(tmp);
    }
done_no_file:
    free(tmp);
    free(row);
    return st;
}

/* A target that exists but is not a regular file (/dev/null, a pipe) is
 * written in place: renaming a temporary file over it would replace the
 * device itself, and there is no earlier picture to protect. */
static bool is_special_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

static rast_status write_in_place(const char *path, const png_source *src, rast_error *err)
{
    uint8_t *row = malloc(src->row_bytes);
    if (row == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    rast_status st = RAST_OK;
    png_io io = {.fp = fopen(path, "wb"), .message = ""};
    if (io.fp == NULL) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot open: %s", path, strerror(errno));
    } else if (encode_png(&io, src, row) != 0) {
        fclose(io.fp);
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                            io.message);
    } else if (fclose(io.fp) != 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                            strerror(errno));
    }
    free(row);
    return st;
}

static rast_status write_png(const char *path, const png_source *src, rast_error *err)
{
    return is_special_file(path) ? write_in_place(path, src, err)
                                 : write_atomically(path, src, err);
}

static rast_status check_path(const char *path, rast_error *err)
{
    if (path == NULL || path[0] == '\0') {
        return rast_error_set(err, RAST_EINVAL, "error: no PNG file name given");
    }
    size_t n = strlen(path);
    if (path[n - 1] == '/') {
        return rast_error_set(err, RAST_EINVAL, "%s: error: the name is a folder", path);
    }
    return RAST_OK;
}

rast_status rast_png_write_rgba(const char *path, int width, int height, const uint8_t *rgba,
                                rast_png_format format, rast_error *err)
{
    rast_status st = check_path(path, err);
    if (st != RAST_OK) {
        return st;
    }
    st = rast_image_check_size(width, height, path, NULL, err);
    if (st != RAST_OK) {
        return st;
    }
    if (rgba == NULL || (format != RAST_PNG_RGB8 && format != RAST_PNG_RGBA8)) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no pixels or unknown format", path);
    }
    int channels = (format == RAST_PNG_RGBA8) ? 4 : 3;
    png_source src = {
        .width = width,
        .height = height,
        .bit_depth = 8,
        .color_type = (channels == 4) ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
        .row_bytes = (size_t)width * (size_t)channels,
        .fill_row = fill_colour_row,
        .rgba = rgba,
        .channels = channels,
    };
    return write_png(path, &src, err);
}

rast_status rast_png_write_image(const char *path, const rast_image *img, rast_png_format format,
                                 rast_error *err)
{
    if (img == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no image", path ? path : "(null)");
    }
    return rast_png_write_rgba(path, img->width, img->height, img->rgba, format, err);
}

rast_status rast_png_write_depth(const char *path, const rast_framebuffer *fb, double zr,
                                 rast_error *err)
{
    rast_status st = check_path(path, err);
    if (st != RAST_OK) {
        return st;
    }
    if (fb == NULL || fb->depth == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no depth buffer", path);
    }
    st = rast_image_check_size(fb->width, fb->height, path, NULL, err);
    if (st != RAST_OK) {
        return st;
    }
    if (!(zr > 0.0) || !isfinite(zr)) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: depth range ZR = %g is not positive",
                              path, zr);
    }
    png_source src = {
        .width = fb->width,
        .height = fb->height,
        .bit_depth = 16,
        .color_type = PNG_COLOR_TYPE_GRAY,
        .row_bytes = (size_t)fb->width * 2,
        .fill_row = fill_depth_row,
        .fb = fb,
        .depth_scale = 65535.0 / zr,
    };
    return write_png(path, &src, err);
}

/* ---- reading ----------------------------------------------------------- */

/* What a read allocates; freed by the caller whether decoding succeeded or
 * jumped out. */
typedef struct png_read_state {
    png_io io;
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
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &s->io, on_png_error, on_png_warning);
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
