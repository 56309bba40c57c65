/* The command line of a program that draws a scene into a PNG (see
 * args/picture.h). */
#include "args/picture.h"
#include "args/args.h"

#include "rast/image.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int rast_args_stop_code(rast_args_result r)
{
    return r == RAST_ARGS_HELP ? 0 : 2;
}

void rast_args_usage_error(const rast_picture_program *prog, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s: ", prog->name);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputs("\n\n", stderr);
    fputs(prog->usage, stderr);
}

/* The value of one valued option into *out; false after a usage error. */
static bool take_value(const rast_picture_program *prog, const char *name, const char *v,
                       rast_picture_args *out)
{
    if (v == NULL || *v == '\0') {
        rast_args_usage_error(prog, "option %s needs a value", name);
        return false;
    }
    if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
        out->output = v;
    } else if (strcmp(name, "--depth-out") == 0) {
        out->depth_out = v;
    } else if (strcmp(name, "--size") == 0) {
        if (!rast_args_size(v, &out->width, &out->height)) {
            rast_args_usage_error(prog, "--size wants WxH with each from 1 to 16384, not '%s'", v);
            return false;
        }
    } else if (!rast_args_png_level(v, &out->png_level)) {
        rast_args_usage_error(prog, "%s, not '%s'", RAST_ARGS_PNG_LEVEL_BAD, v);
        return false;
    }
    return true;
}

/* The shared options: RAST_OPTION_NOT_MINE when argv[*i] is none of them. */
static rast_option_result shared_option(const rast_picture_program *prog, int argc, char **argv,
                                        int *i, rast_picture_args *out)
{
    static const char *const valued[] = {"-o", "--output", "--size", "--depth-out", "--png-level"};
    if (strcmp(argv[*i], "--rgb") == 0) {
        out->rgb = true;
        return RAST_OPTION_TAKEN;
    }
    for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++) {
        const char *v = NULL;
        if (rast_args_option(argc, argv, i, valued[k], &v)) {
            return take_value(prog, valued[k], v, out) ? RAST_OPTION_TAKEN : RAST_OPTION_BAD;
        }
    }
    return RAST_OPTION_NOT_MINE;
}

/* One argument that is not -h: the program's, a shared option, or the scene. */
static bool one_argument(const rast_picture_program *prog, int argc, char **argv, int *i,
                         rast_picture_args *out)
{
    const char *arg = argv[*i];
    rast_option_result r =
        (prog->option != NULL) ? prog->option(prog, argc, argv, i) : RAST_OPTION_NOT_MINE;
    if (r == RAST_OPTION_NOT_MINE) {
        r = shared_option(prog, argc, argv, i, out);
    }
    if (r != RAST_OPTION_NOT_MINE) {
        return r == RAST_OPTION_TAKEN;
    }
    if (arg[0] == '-' && arg[1] != '\0') {
        rast_args_usage_error(prog, "unknown option '%s'", arg);
        return false;
    }
    if (out->scene != NULL) {
        rast_args_usage_error(prog, "more than one scene given ('%s')", arg);
        return false;
    }
    out->scene = arg;
    return true;
}

rast_args_result rast_picture_args_parse(int argc, char **argv, const rast_picture_program *prog,
                                         rast_picture_args *out)
{
    memset(out, 0, sizeof *out);
    out->png_level = RAST_PNG_LEVEL_DEFAULT;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(prog->usage, stdout);
            return RAST_ARGS_HELP;
        }
        if (!one_argument(prog, argc, argv, &i, out)) {
            return RAST_ARGS_BAD;
        }
    }
    if (out->output == NULL) {
        rast_args_usage_error(prog, "no output file: give -o OUT.png");
        return RAST_ARGS_BAD;
    }
    return RAST_ARGS_RUN;
}
