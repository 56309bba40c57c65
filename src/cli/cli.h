/*
 * cli.h - the pieces of the rast command line (src/cli/).
 *
 * main.c dispatches to a command; render_cmd.c runs `rast render`;
 * render_args.c turns its arguments into a render_args value; progress.c
 * shows progress on a terminal; report.c prints --stats.
 */
#ifndef RAST_CLI_H
#define RAST_CLI_H

#include "rast/pipeline.h"

#include <stdbool.h>
#include <stdio.h>

/* Exit codes shared by every command. */
enum { EXIT_OK = 0, EXIT_RENDER = 1, EXIT_USAGE = 2 };

typedef struct render_args {
    const char *scene;     /* NULL: the embedded default scene; "-": standard input */
    const char *output;    /* -o */
    const char *depth_out; /* --depth-out */
    int threads;           /* --threads, 0 when not given */
    int width, height;     /* --size, 0 when not given */
    int png_level;         /* --png-level, RAST_PNG_LEVEL_DEFAULT when not given */
    bool stats, trace, trace_all, quiet, rgb;
} render_args;

void cli_usage(FILE *out);
void cli_render_usage(FILE *out);

typedef enum args_result { ARGS_RUN, ARGS_HELP, ARGS_BAD } args_result;

/* Parse `rast render` arguments (argv[0] is "render"). --help prints the
 * usage on stdout (ARGS_HELP); a usage error prints the reason and the usage
 * on stderr (ARGS_BAD). */
args_result render_args_parse(int argc, char **argv, render_args *out);

int cli_render(int argc, char **argv);

/* Progress on stderr: shown only when stderr is a terminal and the work has
 * taken more than a second. */
typedef struct progress {
    bool enabled;
    bool shown;
    double start_ms;
} progress;
void progress_begin(progress *p, bool allowed);
void progress_update(void *context, size_t done, size_t total);
void progress_end(progress *p);
double cli_now_ms(void);

void report_stats(FILE *out, const rast_render_stats *s);

#endif
