/* The command line of rast-diff (docs/rast-diff.md lists every option). */
#ifndef RAST_DIFF_OPTIONS_H
#define RAST_DIFF_OPTIONS_H

#include "rast/diff.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct diff_options {
    const char *expected, *actual; /* the two PNG files */
    const char *diff_path;         /* --diff OUT.png, or NULL */
    bool json, quiet, help, version;
    rast_diff_policy policy;
} diff_options;

/* Parse argv into o (starting from the default policy). Returns 0, or -1
 * with a message in msg. */
int diff_options_parse(int argc, char **argv, diff_options *o, char *msg, size_t msg_size);

/* The usage text. */
extern const char diff_usage[];

#endif
