/*
 * Writing PNG files through libpng (see rast/image.h; the setjmp rules are
 * in image/png_internal.h).
 *
 * Every write is staged, then committed. Staging writes the PNG to a
 * temporary file in the target's folder (image/temp_file.h: unnamed where
 * the filesystem allows it), flushed and synced with every step checked;
 * committing gives it the target's name. Any failure removes the temporary
 * file and leaves an existing target untouched. A new file gets mode 0644;
 * a replaced file keeps its mode. A symbolic link is written through: the
 * file it leads to is replaced and the link stays. A target that is not a
 * regular file (/dev/null, a pipe) is written in place instead, when
 * staged.
 */
#include "rast/image.h"

#include "image/png_internal.h"
#include "image/temp_file.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

/* ---- encoding ---------------------------------------------------------- */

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
    int level;                  /* RAST_PNG_LEVEL_MIN..RAST_PNG_LEVEL_MAX */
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

/* zlib's level as given, with its default strategy, and every row
 * filtered by UP (each byte minus the one above it): one subtraction a byte,
 * and a rendered picture's flat areas and smooth gradients become runs of
 * zeros that even level 1 packs well. Level 0 stores the rows as they are,
 * so it filters nothing: a filter would cost time and save no byte. */
static void set_compression(png_structp png, int level)
{
    png_set_compression_level(png, level);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, level == 0 ? PNG_FILTER_NONE : PNG_FILTER_UP);
}

/* Encode src into io->fp. row is src->row_bytes long. */
static int encode_png(rast_png_io *io, const png_source *src, uint8_t *row)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, io, rast_png_on_error_,
                                              rast_png_on_warning_);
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
    set_compression(png, src->level);
    png_write_info(png, info);
    for (int y = 0; y < src->height; y++) {
        src->fill_row(src, y, row);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

/* ---- staging: the PNG complete in a temporary file --------------------- */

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

/* Encode src into the temporary file fd, which stays open (the stream
 * works on a duplicate). */
static rast_status fill_temp(int fd, const char *path, const png_source *src, uint8_t *row,
                             rast_error *err)
{
    int copy = dup(fd);
    rast_png_io io = {.fp = copy >= 0 ? fdopen(copy, "wb") : NULL, .message = ""};
    if (io.fp == NULL) {
        int e = errno;
        if (copy >= 0) {
            close(copy);
        }
        return rast_error_set(err, RAST_EIO, "%s: error: cannot write the temporary file: %s", path,
                              strerror(e));
    }
    if (fchmod(fd, target_mode(path)) != 0) {
        int e = errno;
        fclose(io.fp);
        return rast_error_set(err, RAST_EIO,
                              "%s: error: cannot set the mode of the temporary file: %s", path,
                              strerror(e));
    }
    errno = 0;
    if (encode_png(&io, src, row) != 0) {
        int e = errno;
        fclose(io.fp);
        return rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s%s%s", path,
                              io.message, e ? ": " : "", e ? strerror(e) : "");
    }
    int e = finish_file(io.fp);
    if (e != 0) {
        return rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                              strerror(e));
    }
    return RAST_OK;
}

/* Write src to a new temporary file for p->target, left open in p. */
static rast_status stage_to_temp(rast_png_pending *p, const png_source *src, rast_error *err)
{
    uint8_t *row = malloc(src->row_bytes);
    if (row == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", p->target);
    }
    rast_status st = RAST_OK;
    int e = temp_file_create(p);
    if (e != 0) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot create a temporary file: %s",
                            p->target, strerror(e));
    } else {
        st = fill_temp(p->fd, p->target, src, row, err);
        if (st != RAST_OK) {
            temp_file_discard(p);
        }
    }
    free(row);
    return st;
}

/* Encode src into the open stream fp (named path in messages) and flush it. */
static rast_status write_stream(FILE *fp, const char *path, const png_source *src, rast_error *err)
{
    uint8_t *row = malloc(src->row_bytes);
    if (row == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    rast_png_io io = {.fp = fp, .message = ""};
    rast_status st = RAST_OK;
    errno = 0;
    if (encode_png(&io, src, row) != 0) {
        int e = errno;
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s%s%s", path,
                            io.message, e ? ": " : "", e ? strerror(e) : "");
    } else if (fflush(fp) != 0 || ferror(fp)) {
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                            strerror(errno ? errno : EIO));
    }
    free(row);
    return st;
}

static rast_status write_in_place(const char *path, const png_source *src, rast_error *err)
{
    FILE *fp = fopen(path, "wb");
    if (fp == NULL) {
        return rast_error_set(err, RAST_EIO, "%s: error: cannot open: %s", path, strerror(errno));
    }
    rast_status st = write_stream(fp, path, src, err);
    if (fclose(fp) != 0 && st == RAST_OK) {
        st = rast_error_set(err, RAST_EIO, "%s: error: writing the PNG failed: %s", path,
                            strerror(errno));
    }
    return st;
}

/* Stage src for path: a folder is refused here, before anything is
 * written, so that a commit never meets it; a special file (/dev/null, a
 * pipe) is written in place, since renaming over it would replace the
 * device itself and there is no earlier picture to protect. */
static rast_status stage(const char *path, const png_source *src, rast_png_pending *out,
                         rast_error *err)
{
    char *target = NULL;
    int e = temp_file_target(path, &target);
    if (e == ENOMEM) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    if (e != 0) {
        return rast_error_set(err, RAST_EIO,
                              "%s: error: cannot write through the symbolic link: %s", path,
                              strerror(e));
    }
    rast_status st = RAST_OK;
    struct stat sb;
    bool exists = stat(target, &sb) == 0;
    out->target = target;
    if (exists && S_ISDIR(sb.st_mode)) {
        st = rast_error_set(err, RAST_EIO, "%s: error: cannot write: %s", path, strerror(EISDIR));
    } else if (exists && !S_ISREG(sb.st_mode)) {
        st = write_in_place(target, src, err);
    } else {
        st = stage_to_temp(out, src, err);
    }
    if (st != RAST_OK) {
        free(target);
        memset(out, 0, sizeof *out);
        out->fd = -1;
    }
    return st;
}

/* ---- what to write ----------------------------------------------------- */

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

static rast_status check_level(const char *path, int level, rast_error *err)
{
    if (level < RAST_PNG_LEVEL_MIN || level > RAST_PNG_LEVEL_MAX) {
        return rast_error_set(err, RAST_EINVAL,
                              "%s: error: PNG compression level %d is not from %d to %d", path,
                              level, RAST_PNG_LEVEL_MIN, RAST_PNG_LEVEL_MAX);
    }
    return RAST_OK;
}

static rast_status colour_source(const char *path, int width, int height, const uint8_t *rgba,
                                 rast_png_format format, int level, png_source *src,
                                 rast_error *err)
{
    rast_status st = check_path(path, err);
    if (st == RAST_OK) {
        st = check_level(path, level, err);
    }
    if (st == RAST_OK) {
        st = rast_image_check_size(width, height, path, NULL, err);
    }
    if (st != RAST_OK) {
        return st;
    }
    if (rgba == NULL || (format != RAST_PNG_RGB8 && format != RAST_PNG_RGBA8)) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no pixels or unknown format", path);
    }
    int channels = (format == RAST_PNG_RGBA8) ? 4 : 3;
    *src = (png_source){
        .width = width,
        .height = height,
        .bit_depth = 8,
        .color_type = (channels == 4) ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
        .row_bytes = (size_t)width * (size_t)channels,
        .fill_row = fill_colour_row,
        .rgba = rgba,
        .channels = channels,
        .level = level,
    };
    return RAST_OK;
}

static rast_status depth_source(const char *path, const rast_framebuffer *fb, double zr, int level,
                                png_source *src, rast_error *err)
{
    rast_status st = check_path(path, err);
    if (st == RAST_OK) {
        st = check_level(path, level, err);
    }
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
    *src = (png_source){
        .width = fb->width,
        .height = fb->height,
        .bit_depth = 16,
        .color_type = PNG_COLOR_TYPE_GRAY,
        .row_bytes = (size_t)fb->width * 2,
        .fill_row = fill_depth_row,
        .fb = fb,
        .depth_scale = 65535.0 / zr,
        .level = level,
    };
    return RAST_OK;
}

/* ---- the public API ---------------------------------------------------- */

rast_status rast_png_stage_rgba(rast_png_pending *out, const char *path, int width, int height,
                                const uint8_t *rgba, rast_png_format format, int level,
                                rast_error *err)
{
    memset(out, 0, sizeof *out);
    out->fd = -1;
    png_source src;
    rast_status st = colour_source(path, width, height, rgba, format, level, &src, err);
    return st != RAST_OK ? st : stage(path, &src, out, err);
}

rast_status rast_png_stage_depth(rast_png_pending *out, const char *path,
                                 const rast_framebuffer *fb, double zr, int level, rast_error *err)
{
    memset(out, 0, sizeof *out);
    out->fd = -1;
    png_source src;
    rast_status st = depth_source(path, fb, zr, level, &src, err);
    return st != RAST_OK ? st : stage(path, &src, out, err);
}

void rast_png_discard(rast_png_pending *pending)
{
    if (pending->target != NULL) {
        temp_file_discard(pending);
    }
    free(pending->target);
    memset(pending, 0, sizeof *pending);
    pending->fd = -1;
}

rast_status rast_png_commit(rast_png_pending *files, size_t count, rast_error *err)
{
    rast_status st = RAST_OK;
    for (size_t i = 0; i < count; i++) {
        rast_png_pending *f = &files[i];
        bool staged = f->target != NULL && (f->temp != NULL || f->fd >= 0);
        int e = (st == RAST_OK && staged) ? temp_file_commit(f) : 0;
        if (e != 0) {
            st = rast_error_set(err, RAST_EIO, "%s: error: cannot rename the temporary file: %s",
                                f->target, strerror(e));
        }
        rast_png_discard(f);
    }
    return st;
}

static rast_status write_staged(rast_status st, rast_png_pending *p, rast_error *err)
{
    return st != RAST_OK ? st : rast_png_commit(p, 1, err);
}

rast_status rast_png_write_rgba(const char *path, int width, int height, const uint8_t *rgba,
                                rast_png_format format, rast_error *err)
{
    rast_png_pending p;
    rast_status st =
        rast_png_stage_rgba(&p, path, width, height, rgba, format, RAST_PNG_LEVEL_DEFAULT, err);
    return write_staged(st, &p, err);
}

rast_status rast_png_write_depth(const char *path, const rast_framebuffer *fb, double zr,
                                 rast_error *err)
{
    rast_png_pending p;
    rast_status st = rast_png_stage_depth(&p, path, fb, zr, RAST_PNG_LEVEL_DEFAULT, err);
    return write_staged(st, &p, err);
}

rast_status rast_png_write_image(const char *path, const rast_image *img, rast_png_format format,
                                 rast_error *err)
{
    if (img == NULL) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: no image", path ? path : "(null)");
    }
    return rast_png_write_rgba(path, img->width, img->height, img->rgba, format, err);
}

rast_status rast_png_stream_rgba(FILE *out, const char *name, int width, int height,
                                 const uint8_t *rgba, rast_png_format format, int level,
                                 rast_error *err)
{
    png_source src;
    rast_status st = colour_source(name, width, height, rgba, format, level, &src, err);
    return st != RAST_OK ? st : write_stream(out, name, &src, err);
}

rast_status rast_png_stream_depth(FILE *out, const char *name, const rast_framebuffer *fb,
                                  double zr, int level, rast_error *err)
{
    png_source src;
    rast_status st = depth_source(name, fb, zr, level, &src, err);
    return st != RAST_OK ? st : write_stream(out, name, &src, err);
}

rast_status rast_png_write_frame(const char *colour_path, const char *depth_path,
                                 const rast_framebuffer *fb, rast_png_format format, double zr,
                                 int level, rast_error *err)
{
    rast_png_pending files[2];
    size_t count = 0;
    rast_status st = rast_png_stage_rgba(&files[0], colour_path, fb->width, fb->height, fb->rgba,
                                         format, level, err);
    if (st == RAST_OK) {
        count = 1;
        if (depth_path != NULL) {
            st = rast_png_stage_depth(&files[1], depth_path, fb, zr, level, err);
            count = (st == RAST_OK) ? 2 : 1;
        }
    }
    if (st != RAST_OK) {
        for (size_t i = 0; i < count; i++) {
            rast_png_discard(&files[i]);
        }
        return st;
    }
    return rast_png_commit(files, count, err);
}
