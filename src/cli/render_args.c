/* The arguments of `rast render`, checked before any work starts. */
#include "cli.h"

#include "rast/pipeline.h"

#include "args/args.h"

#include "rast/image.h"
#include "rast/scene.h"

#include <stdarg.h>
#include <string.h>
#include <unistd.h>

static const char render_usage_text[] =
    "usage: rast render [SCENE] -o OUT.png [options]\n"
    "\n"
    "Render SCENE (a .scene file; - reads standard input; none renders the\n"
    "embedded default scene) to the PNG file OUT.png.\n"
    "\n"
    "options:\n"
    "  -o, --output OUT.png   where to write the image (required); - for standard output\n"
    "  --size WxH             image size in pixels, overriding the scene's (1..16384)\n"
    "  --depth-out D.png      also write the z-buffer as 16-bit grey, near bright;\n"
    "                         - for standard output\n"
    "  --rgb                  write RGB instead of RGBA\n" RAST_ARGS_PNG_LEVEL_HELP
    "  --threads N            worker threads that rasterise (1..256; default: RAST_THREADS\n"
    "                         from the environment, else the number of online CPUs)\n"
    "  --stats                print counts, times per stage, threads and kernel on stderr\n"
    "  --trace                print every vertex's way through the pipeline (stdout,\n"
    "                         or stderr when a PNG goes to standard output)\n"
    "  --trace-all            the same, however many vertices there are\n"
    "  -q, --quiet            print nothing but errors\n"
    "  -h, --help             show this help and exit\n"
    "\n"
    "With -o - (or --depth-out -) standard output carries nothing but that PNG,\n"
    "and is refused (exit 2) when it is a terminal; messages go to standard error.\n"
    "A failed render writes nothing and leaves an existing OUT.png untouched. An\n"
    "output that is the scene, a file it includes or reads, or the other output is\n"
    "refused (exit 2) before rendering.\n";

void cli_render_usage(FILE *out)
{
    fputs(render_usage_text, out);
}

__attribute__((format(printf, 1, 2))) static bool usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("rast render: ", stderr);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputs("\n\n", stderr);
    cli_render_usage(stderr);
    return false;
}

static bool parse_flag(const char *arg, render_args *out)
{
    bool *flag = NULL;
    if (strcmp(arg, "--stats") == 0) {
        flag = &out->stats;
    } else if (strcmp(arg, "--trace") == 0) {
        flag = &out->trace;
    } else if (strcmp(arg, "--trace-all") == 0) {
        out->trace = true;
        flag = &out->trace_all;
    } else if (strcmp(arg, "-q") == 0 || strcmp(arg, "--quiet") == 0) {
        flag = &out->quiet;
    } else if (strcmp(arg, "--rgb") == 0) {
        flag = &out->rgb;
    }
    if (flag != NULL) {
        *flag = true;
    }
    return flag != NULL;
}

static bool parse_valued(int argc, char **argv, int *i, render_args *out, bool *handled)
{
    const char *names[] = {"-o", "--output", "--size", "--depth-out", "--png-level", "--threads"};
    *handled = false;
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        const char *v = NULL;
        if (!rast_args_option(argc, argv, i, names[k], &v)) {
            continue;
        }
        *handled = true;
        if (v == NULL || *v == '\0') {
            return usage_error("option %s needs a value", names[k]);
        }
        if (k <= 1) {
            out->output = v;
        } else if (k == 2) {
            if (!rast_args_size(v, &out->width, &out->height)) {
                return usage_error("--size wants WxH with each from 1 to 16384, not '%s'", v);
            }
        } else if (k == 3) {
            out->depth_out = v;
        } else if (k == 4) {
            if (!rast_args_png_level(v, &out->png_level)) {
                return usage_error("%s, not '%s'", RAST_ARGS_PNG_LEVEL_BAD, v);
            }
        } else if (!rast_args_int(v, 1, RAST_MAX_THREADS, &out->threads)) {
            return usage_error("--threads wants a whole number from 1 to %d, not '%s'",
                               RAST_MAX_THREADS, v);
        }
        return true;
    }
    return true;
}

args_result render_args_parse(int argc, char **argv, render_args *out)
{
    memset(out, 0, sizeof *out);
    out->png_level = RAST_PNG_LEVEL_DEFAULT;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        bool handled = false;
        if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
            cli_render_usage(stdout);
            return ARGS_HELP;
        }
        if (parse_flag(arg, out)) {
            continue;
        }
        if (!parse_valued(argc, argv, &i, out, &handled)) {
            return ARGS_BAD;
        }
        if (handled) {
            continue;
        }
        if (arg[0] == '-' && arg[1] != '\0') {
            usage_error("unknown option '%s'", arg);
            return ARGS_BAD;
        }
        if (out->scene != NULL) {
            usage_error("more than one scene given ('%s')", arg);
            return ARGS_BAD;
        }
        out->scene = arg;
    }
    if (out->output == NULL) {
        usage_error("%s", "no output file: give -o OUT.png");
        return ARGS_BAD;
    }
    if (out->depth_out != NULL && strcmp(out->depth_out, out->output) == 0) {
        usage_error("--depth-out and -o both name '%s'", out->output);
        return ARGS_BAD;
    }
    if (cli_writes_stdout(out) && isatty(STDOUT_FILENO)) {
        usage_error("%s", "standard output is a terminal: redirect it to a file or a pipe to "
                          "write a PNG there");
        return ARGS_BAD;
    }
    return ARGS_RUN;
}
