/*
 * Writing PNG files through libpng (see rast/image.h; the setjmp rules are
 * in image/png_internal.h).
 *
 * Every write is staged, then committed. Staging writes the PNG to a
 * temporary file made by mkstemp beside the target ("DIR/.NAME.XXXXXX"),
 * flushed, synced and closed with every step checked; committing renames it
 * over the target. Any failure removes the temporary file and leaves an
 * existing target untouched. A new file gets mode 0644; a replaced file
 * keeps its mode. A target that is not a regular file (/dev/null, a pipe) is
 * written in place instead, when staged.
 */
#include "rast/image.h"

#include "image/png_internal.h"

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

/* Encode src into the already created temporary file fd, named tmp. */
static rast_status fill_temp(int fd, const char *tmp, const char *path, const png_source *src,
                             uint8_t *row, rast_error *err)
{
    rast_png_io io = {.fp = fdopen(fd, "wb"), .message = ""};
    if (io.fp == NULL) {
        int e = errno;
        close(fd);
        return rast_error_set(err, RAST_EIO, "%s: error: cannot open %s: %s", path, tmp,
                              strerror(e));
    }
    if (fchmod(fd, target_mode(path)) != 0) {
        int e = errno;
        fclose(io.fp);
        return rast_error_set(err, RAST_EIO, "%s: error: cannot set the mode of %s: %s", path, tmp,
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

/* Write src to a new temporary file beside path; *temp is its name. */
static rast_status stage_to_temp(const char *path, const png_source *src, char **temp,
                                 rast_error *err)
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
    } else {
        st = fill_temp(fd, tmp, path, src, row, err);
        if (st != RAST_OK) {
            unlink(tmp);
        }
    }
    free(row);
    if (st != RAST_OK) {
        free(tmp);
        tmp = NULL;
    }
    *temp = tmp;
    return st;
}

static rast_status write_in_place(const char *path, const png_source *src, rast_error *err)
{
    uint8_t *row = malloc(src->row_bytes);
    if (row == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    rast_status st = RAST_OK;
    rast_png_io io = {.fp = fopen(path, "wb"), .message = ""};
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

/* Stage src for path: a folder is refused here, before anything is
 * written, so that a commit never meets it; a special file (/dev/null, a
 * pipe) is written in place, since renaming over it would replace the
 * device itself and there is no earlier picture to protect. */
static rast_status stage(const char *path, const png_source *src, rast_png_pending *out,
                         rast_error *err)
{
    struct stat sb;
    bool exists = stat(path, &sb) == 0;
    if (exists && S_ISDIR(sb.st_mode)) {
        return rast_error_set(err, RAST_EIO, "%s: error: cannot write: %s", path, strerror(EISDIR));
    }
    char *target = malloc(strlen(path) + 1);
    if (target == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "%s: error: out of memory", path);
    }
    strcpy(target, path);
    char *temp = NULL;
    rast_status st = (exists && !S_ISREG(sb.st_mode)) ? write_in_place(path, src, err)
                                                      : stage_to_temp(path, src, &temp, err);
    if (st != RAST_OK) {
        free(target);
        return st;
    }
    out->target = target;
    out->temp = temp;
    return RAST_OK;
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
    png_source src;
    rast_status st = colour_source(path, width, height, rgba, format, level, &src, err);
    return st != RAST_OK ? st : stage(path, &src, out, err);
}

rast_status rast_png_stage_depth(rast_png_pending *out, const char *path,
                                 const rast_framebuffer *fb, double zr, int level, rast_error *err)
{
    memset(out, 0, sizeof *out);
    png_source src;
    rast_status st = depth_source(path, fb, zr, level, &src, err);
    return st != RAST_OK ? st : stage(path, &src, out, err);
}

void rast_png_discard(rast_png_pending *pending)
{
    if (pending->temp != NULL) {
        unlink(pending->temp);
    }
    free(pending->temp);
    free(pending->target);
    memset(pending, 0, sizeof *pending);
}

rast_status rast_png_commit(rast_png_pending *files, size_t count, rast_error *err)
{
    rast_status st = RAST_OK;
    for (size_t i = 0; i < count; i++) {
        rast_png_pending *f = &files[i];
        if (st == RAST_OK && f->temp != NULL && rename(f->temp, f->target) != 0) {
            st = rast_error_set(err, RAST_EIO, "%s: error: cannot rename the temporary file: %s",
                                f->target, strerror(errno));
        } else if (st == RAST_OK) {
            free(f->temp); /* renamed: nothing to remove */
            f->temp = NULL;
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
