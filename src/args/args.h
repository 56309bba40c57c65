/*
 * args/args.h - the small pieces of command-line parsing that rast, rast-osmesa
 * and rast-bench share, so that `--size 640x480` and `--opt=VALUE` mean the
 * same in every program.
 */
#ifndef RAST_ARGS_H
#define RAST_ARGS_H

#include <stdbool.h>

/* Whether argv[*i] is the option `name`, as "NAME VALUE" or "NAME=VALUE".
 * When it is, *value is the value (NULL when it is missing) and *i moves
 * past a value taken from the next argument. */
bool rast_args_option(int argc, char **argv, int *i, const char *name, const char **value);

/* The whole of s as a decimal number from lo to hi (no sign, no spaces). */
bool rast_args_int(const char *s, long lo, long hi, int *out);

/* "WxH" with each a whole number from 1 to RAST_IMAGE_MAX_SIZE. */
bool rast_args_size(const char *s, int *width, int *height);

/* --png-level N: the whole of s as a PNG compression level (rast/image.h),
 * from RAST_PNG_LEVEL_MIN to RAST_PNG_LEVEL_MAX. */
bool rast_args_png_level(const char *s, int *level);

/* The help lines for --png-level, and the start of its usage error. */
#define RAST_ARGS_PNG_LEVEL_HELP                                                                   \
    "  --png-level N          PNG compression, 0 (none: least work, largest file) to\n"            \
    "                         9 (smallest file, slowest); default 1, fast and small\n"
#define RAST_ARGS_PNG_LEVEL_BAD "--png-level wants a whole number from 0 to 9"

#endif
