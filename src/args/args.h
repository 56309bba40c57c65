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

/* "WxH" with each a whole number from 1 to RAST_MAX_IMAGE_SIZE. */
bool rast_args_size(const char *s, int *width, int *height);

#endif
