/*
 * cli.h - the pieces of the rast command line (src/cli/).
 *
 * main.c dispatches to a command; render_cmd.c runs `rast render`;
 * calc*.c run `rast calc` (calc.h);
 * render_args.c turns its arguments into a render_args value; output.c
 * writes the pictures (files, or standard output for "-"); progress.c
 * shows progress on a terminal; report.c prints --stats.
 */
#ifndef RAST_CLI_H
#define RAST_CLI_H

#include "args/picture.h"

#include "rast/pipeline.h"

#include <stdbool.h>
#include <stdio.h>

/* Exit codes shared by every command. */
enum { EXIT_OK = 0, EXIT_RENDER = 1, EXIT_USAGE = 2 };

/* The most --pixel options one render takes. */
#define CLI_MAX_PIXELS 64

typedef struct render_args {
    rast_picture_args pic; /* scene, -o, --size, ... (args/picture.h); "-": standard output */
    int threads;           /* --threads, 0 when not given */
    bool stats, trace, trace_all, quiet;
    bool trace_one; /* --trace-object N: trace object trace_object alone */
    int trace_object;
    const char *stages;                /* --stages DIR, or NULL */
    const char *label_boxes;           /* --label-boxes FILE, or NULL */
    const char *circle_mask;           /* --circle-mask FILE, or NULL */
    rast_pixel pixels[CLI_MAX_PIXELS]; /* --pixel X,Y, in the order given */
    size_t pixel_count;
} render_args;

void cli_usage(FILE *out);
void cli_render_usage(FILE *out);

/* Parse `rast render` arguments (argv[0] is "render"). --help prints the
 * usage on stdout (RAST_ARGS_HELP); a usage error prints the reason and the usage
 * on stderr (RAST_ARGS_BAD). */
rast_args_result render_args_parse(int argc, char **argv, render_args *out);

int cli_render(int argc, char **argv);

/* `rast calc` (calc.c; argv[0] is "calc"). */
void cli_calc_usage(FILE *out);
int cli_calc(int argc, char **argv);

/* ---- output.c ---- */
/* Whether path is "-", standard output. */
bool cli_is_stdout(const char *path);
/* Whether -o or --depth-out is "-": then nothing but that PNG goes to
 * standard output, and what rast prints (--trace too) goes to standard
 * error. */
bool cli_writes_stdout(const render_args *a);
/* path for messages: "standard output" for "-". */
const char *cli_output_name(const char *path);
/* Write fb's colour to a->output and, when given, its depth to a->depth_out
 * (rast_png_write_frame's rules), either of them to standard output. */
rast_status cli_write_frame(const render_args *a, const rast_framebuffer *fb,
                            rast_png_format format, double zr, rast_error *err);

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

/* --stages DIR (stages.c): the stage scenes and pictures of the frame fb
 * just rendered from scene, staged and committed together. */
rast_status cli_write_stages(const render_args *a, const rast_scene *scene,
                             const rast_framebuffer *fb, rast_error *err);

void report_stats(FILE *out, const rast_render_stats *s);
/* Warn about each object that drew nothing (o: one outcome per object) and
 * a picture with no pixel drawn (nothing_drawn.c). */
void cli_warn_nothing_drawn(FILE *out, const rast_scene *scene, const rast_object_outcome *o,
                            const rast_render_stats *s);

#endif
