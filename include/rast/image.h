/*
 * rast/image.h - the framebuffer and PNG files.
 *
 * A framebuffer holds what the pipeline writes: 8-bit RGBA colour and an
 * unsigned depth per pixel. Its rows run bottom to top, as window
 * coordinates do in OpenGL and in the notes' viewport (y up, the origin at
 * the lower left): pixel (x, y) is at index y * width + x. PNG files store
 * the top row first, so writing flips the rows, and reading flips them back.
 *
 * Depth follows the notes (§3.2.4): T puts z in [0, ZR], and because N sends
 * the near plane to z' = +1, a larger depth is nearer. The buffer therefore
 * starts at 0 (the far limit) and the depth test keeps the larger value.
 *
 * Writing is atomic: the PNG goes to a temporary file in the target's folder
 * and is renamed over the target only when complete, so a failed write never
 * harms an existing file. A program that writes several files (a picture and
 * its depth) stages each one first and commits them together only when all
 * of them were written, so a failure in the last leaves the first untouched
 * too (rast_png_stage_rgba, rast_png_stage_depth, rast_png_commit).
 *
 * Compression: a level from RAST_PNG_LEVEL_MIN to RAST_PNG_LEVEL_MAX is
 * zlib's level. 0 stores the rows uncompressed: the least work and the
 * largest file (4 bytes a pixel for RGBA). 9 searches hardest for repeats:
 * the smallest file, and many times slower than 1. The default, 1, is the
 * fastest level that compresses. Above 0 every row is filtered against the
 * row above it, which turns a rendered picture's flat areas into runs of
 * zeros, so level 1 already writes a small part of the stored size. Every
 * level reads back to the same pixels. The staged writers and
 * rast_png_write_frame take the level; rast_png_write_rgba, _depth and
 * _image write at RAST_PNG_LEVEL_DEFAULT.
 *
 * No file but the finished one ever appears. Where the filesystem allows it
 * (Linux's O_TMPFILE) the temporary file has no name until it is complete:
 * the commit links it to a hidden name beside the target and renames that
 * over the target at once, holding back SIGINT, SIGTERM, SIGHUP and SIGPIPE
 * between the two, so only SIGKILL in that instant can leave the hidden name
 * ".NAME.XXXXXX". Where O_TMPFILE is refused the temporary file is named
 * ".NAME.XXXXXX" while it is written; a program that calls
 * rast_png_remove_temps_on_signals has it removed when one of those four
 * signals ends the process. (RAST_TEST_NAMED_TEMP=1 in the environment, for
 * tests only, uses named temporary files everywhere.)
 *
 * A symbolic link is written through, as cp does: the file it leads to is
 * replaced and the link stays; a link that leads nowhere is an error.
 *
 * Sizes: width and height run from 1 to RAST_IMAGE_MAX_SIZE. Zero or a
 * negative size is RAST_EINVAL; a larger one is RAST_ELIMIT.
 *
 * Example:
 *     rast_framebuffer fb;
 *     rast_error err;
 *     if (rast_framebuffer_init(&fb, 64, 48, &err) != RAST_OK) { ... err.message ... }
 *     rast_framebuffer_clear(&fb, (const uint8_t[4]){0, 0, 0, 255}, 0);
 *     ... render ...
 *     rast_status st = rast_png_write_rgba("out.png", fb.width, fb.height, fb.rgba,
 *                                          RAST_PNG_RGB8, &err);
 *     rast_framebuffer_free(&fb);
 */
#ifndef RAST_IMAGE_H
#define RAST_IMAGE_H

#include "rast/status.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* The largest width or height an image or framebuffer may have. */
#define RAST_IMAGE_MAX_SIZE 16384

typedef struct rast_framebuffer {
    int width, height;
    uint8_t *rgba;   /* width * height * 4, bottom row first */
    uint32_t *depth; /* width * height, bottom row first */
} rast_framebuffer;

/* An 8-bit RGBA image as read from or written to a PNG, bottom row first. */
typedef struct rast_image {
    int width, height;
    uint8_t *rgba;
} rast_image;

/* Check width x height against the limits and return the pixel count in
 * *pixels (so that pixels * 4 * sizeof(uint32_t) cannot overflow). `what`
 * names the image in the message ("framebuffer", a file name). */
rast_status rast_image_check_size(int width, int height, const char *what, size_t *pixels,
                                  rast_error *err);

/* The framebuffer starts black and transparent, depth 0; free it with
 * rast_framebuffer_free, which also accepts a zeroed or freed one. */
rast_status rast_framebuffer_init(rast_framebuffer *fb, int width, int height, rast_error *err);
void rast_framebuffer_free(rast_framebuffer *fb);
/* Fill colour with rgba (each 0..255) and depth with `depth`. */
void rast_framebuffer_clear(rast_framebuffer *fb, const uint8_t rgba[4], uint32_t depth);

/* An image starts all zero (transparent black). */
rast_status rast_image_init(rast_image *img, int width, int height, rast_error *err);
void rast_image_free(rast_image *img);

typedef enum rast_png_format { RAST_PNG_RGB8, RAST_PNG_RGBA8 } rast_png_format;

/* PNG compression levels (see the top of this header); a level outside
 * MIN..MAX is RAST_EINVAL. */
enum { RAST_PNG_LEVEL_MIN = 0, RAST_PNG_LEVEL_MAX = 9, RAST_PNG_LEVEL_DEFAULT = 1 };

/* Write 8-bit RGB or RGBA, flipping the rows so the PNG's top row is the
 * framebuffer's last. RGB drops alpha. The file is replaced atomically; a
 * new file gets mode 0644, a replaced one keeps its mode. Errors name the
 * file: RAST_EIO (folder missing, disk full, ...), RAST_EINVAL, RAST_ELIMIT. */
rast_status rast_png_write_rgba(const char *path, int width, int height, const uint8_t *rgba,
                                rast_png_format format, rast_error *err);
/* Write the depth buffer as 16-bit greyscale, scaled so that depth zr is
 * white (65535) and 0 black: near is bright. Values are rounded to nearest
 * (round(d * 65535 / zr)); depths beyond zr stay white. zr must be finite
 * and positive. */
rast_status rast_png_write_depth(const char *path, const rast_framebuffer *fb, double zr,
                                 rast_error *err);
/* Write an image (rast_png_write_rgba on its pixels). */
rast_status rast_png_write_image(const char *path, const rast_image *img, rast_png_format format,
                                 rast_error *err);
/* ---- several files at once ----
 *
 * A staged PNG is complete on disk in a temporary file beside its target
 * (unnamed, or "DIR/.NAME.XXXXXX"), flushed and synced; rast_png_commit
 * gives each its target's name. Staging checks everything that can fail (the folder, the
 * name not being a folder, the encoding, the disk), so that a commit is
 * left with renames within one folder. A target that is not a regular file
 * (/dev/null, a FIFO) is written in place when staged: there is no earlier
 * picture there to protect.
 *
 *     rast_png_pending png, depth;
 *     int level = RAST_PNG_LEVEL_DEFAULT;
 *     if (rast_png_stage_rgba(&png, "out.png", w, h, rgba, RAST_PNG_RGBA8, level, &err) ==
 *         RAST_OK) {
 *         if (rast_png_stage_depth(&depth, "depth.png", &fb, zr, level, &err) == RAST_OK) {
 *             rast_png_pending both[2] = {png, depth};
 *             st = rast_png_commit(both, 2, &err);   // frees both
 *         } else {
 *             rast_png_discard(&png);                // out.png is as it was
 *         }
 *     }
 */
typedef struct rast_png_pending {
    char *target; /* the file to replace: a copy of the path, or a link's target */
    char *temp;   /* the temporary file's name; NULL when unnamed or written in place */
    int fd;       /* the temporary file, open until committed; -1 when written in place */
} rast_png_pending;

/* Write the PNG that rast_png_write_rgba would, at compression `level`, but
 * leave it staged. On failure nothing is left behind and *out is empty. */
rast_status rast_png_stage_rgba(rast_png_pending *out, const char *path, int width, int height,
                                const uint8_t *rgba, rast_png_format format, int level,
                                rast_error *err);
/* The same for rast_png_write_depth. */
rast_status rast_png_stage_depth(rast_png_pending *out, const char *path,
                                 const rast_framebuffer *fb, double zr, int level, rast_error *err);
/* Rename every staged file over its target, in order, and free them all
 * (also on failure, when the files not yet renamed are removed). */
rast_status rast_png_commit(rast_png_pending *files, size_t count, rast_error *err);
/* Remove a staged file unrenamed and free it; an empty one is ignored. */
void rast_png_discard(rast_png_pending *pending);

/* What a renderer writes at the end: fb's colour to colour_path and, when
 * depth_path is not NULL, its depth (rast_png_write_depth's scaling) to
 * depth_path, both at compression `level` and both staged before either is
 * committed, so that a failure leaves both targets as they were. */
rast_status rast_png_write_frame(const char *colour_path, const char *depth_path,
                                 const rast_framebuffer *fb, rast_png_format format, double zr,
                                 int level, rast_error *err);

/* Write the PNG rast_png_write_rgba would write, or rast_png_write_depth,
 * into an open stream (standard output, say) and flush it; the stream stays
 * open. name stands for the stream in messages. Nothing is staged: a
 * program that also writes files stages them first, streams, then commits
 * them, so that a stream that fails leaves the files as they were. */
rast_status rast_png_stream_rgba(FILE *out, const char *name, int width, int height,
                                 const uint8_t *rgba, rast_png_format format, int level,
                                 rast_error *err);
rast_status rast_png_stream_depth(FILE *out, const char *name, const rast_framebuffer *fb,
                                  double zr, int level, rast_error *err);

/* Remove named temporary files (see the top of this header) when SIGINT,
 * SIGTERM, SIGHUP or SIGPIPE ends the process: the handler only unlinks
 * them, then raises the signal again with its default action. Only signals
 * whose action is still the default are taken; an ignored signal stays
 * ignored. Call it once, early in main. */
void rast_png_remove_temps_on_signals(void);

/* Read any PNG libpng understands (palette, grey, 16-bit, alpha, interlaced)
 * into 8-bit RGBA, bottom row first. Missing alpha reads as 255. On failure
 * *out is left empty (zeroed) and err names the file. */
rast_status rast_png_read(const char *path, rast_image *out, rast_error *err);

/* ---- images at a PNG's own precision ----
 *
 * A rast_image16 holds RGBA samples of `bits` bits each, 8 or 16 (values
 * 0..255 or 0..65535), one uint16_t per sample whatever the depth, bottom
 * row first like a rast_image. Reading keeps a 16-bit file's samples as they
 * are; a file of 8 bits or fewer per sample reads as 8-bit, expanded by
 * libpng: palette entries become RGB, 1-, 2- and 4-bit grey is scaled to
 * 8 bits (1 -> 255), grey is copied into R, G and B, a tRNS chunk becomes
 * alpha, and missing alpha reads as the largest value (255 or 65535). No
 * gamma correction is applied.
 *
 *     rast_image16 img;
 *     if (rast_png_read16("depth.png", &img, &err) == RAST_OK) {
 *         // img.bits == 16, img.rgba[4 * i + 0] is the grey of pixel i
 *         rast_image16_free(&img);
 *     }
 */
typedef struct rast_image16 {
    int width, height;
    int bits;       /* 8 or 16 */
    uint16_t *rgba; /* width * height * 4, bottom row first */
} rast_image16;

/* All samples zero; bits must be 8 or 16. Free with rast_image16_free,
 * which also accepts a zeroed or freed image. */
rast_status rast_image16_init(rast_image16 *img, int width, int height, int bits, rast_error *err);
void rast_image16_free(rast_image16 *img);
/* An 8-bit image's samples, unchanged, as a rast_image16 of 8 bits. */
rast_status rast_image16_from_image(const rast_image *src, rast_image16 *out, rast_error *err);
/* src at another depth (8 or 16): each sample v becomes
 * round(v * (2^bits - 1) / (2^src.bits - 1)), so 8 -> 16 multiplies by 257
 * and 16 -> 8 rounds to the nearest 8-bit value. */
rast_status rast_image16_rescale(const rast_image16 *src, int bits, rast_image16 *out,
                                 rast_error *err);
/* src as an 8-bit rast_image (rescaled as above when it has 16 bits). */
rast_status rast_image16_to_image(const rast_image16 *src, rast_image *out, rast_error *err);

/* Read a PNG at its own precision (see above). On failure *out is left
 * empty and err names the file. */
rast_status rast_png_read16(const char *path, rast_image16 *out, rast_error *err);
/* The same from a stream already open for reading, such as stdin; `name`
 * names it in messages ("<stdin>"). The stream is not closed. */
rast_status rast_png_read16_stream(FILE *fp, const char *name, rast_image16 *out, rast_error *err);

#pragma GCC visibility pop

#endif
