/*
 * args/picture.h - the command line of a program that draws a scene into a
 * PNG (rast render, rast-osmesa), read the same way by both:
 *
 *     PROGRAM [SCENE] -o OUT.png [--size WxH] [--depth-out D.png] [--rgb]
 *             [--png-level N] [-h] [the program's own options]
 *
 * Each program hands its own options (rast's --threads, rast-osmesa's
 * --verbose, ...) to a callback, which sees every argument before the
 * shared ones. A usage error is one line, `PROGRAM: REASON`, then a blank
 * line and the usage, on standard error.
 */
#ifndef RAST_ARGS_PICTURE_H
#define RAST_ARGS_PICTURE_H

#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>

typedef struct rast_picture_args {
    const char *scene;     /* NULL: the embedded default scene; "-": standard input */
    const char *output;    /* -o, --output (required) */
    const char *depth_out; /* --depth-out, NULL when not given */
    int width, height;     /* --size, 0 when not given */
    int png_level;         /* --png-level, RAST_PNG_LEVEL_DEFAULT when not given */
    bool rgb;              /* --rgb */
} rast_picture_args;

typedef enum rast_args_result { RAST_ARGS_RUN, RAST_ARGS_HELP, RAST_ARGS_BAD } rast_args_result;

/* What a program's callback made of argv[*i]. */
typedef enum rast_option_result {
    RAST_OPTION_NOT_MINE, /* not one of the program's own options */
    RAST_OPTION_TAKEN,    /* taken (with *i moved past a value it used) */
    RAST_OPTION_BAD       /* a usage error, already printed (rast_args_usage_error) */
} rast_option_result;

typedef struct rast_picture_program rast_picture_program;
struct rast_picture_program {
    const char *name;  /* as usage errors start: "rast render", "rast-osmesa" */
    const char *usage; /* the whole help text, printed by -h and after a usage error */
    /* The program's own options; NULL when it has none. */
    rast_option_result (*option)(const rast_picture_program *prog, int argc, char **argv, int *i);
    void *ctx; /* for option: where the program keeps what it read */
};

/* Read argv[1..argc) into *out. -h or --help prints the usage on standard
 * output (RAST_ARGS_HELP); a usage error prints its reason and the usage on
 * standard error (RAST_ARGS_BAD): a missing or bad value, an unknown option,
 * a second scene, no -o. */
rast_args_result rast_picture_args_parse(int argc, char **argv, const rast_picture_program *prog,
                                         rast_picture_args *out);

/* The exit code of a program that stops after parsing (anything but
 * RAST_ARGS_RUN): 0 after -h, 2 after a usage error, as every program's
 * exit codes are (0 ok, 1 scene or render error, 2 usage). */
int rast_args_stop_code(rast_args_result r);

/* The scene pic names, made ready to draw (picture_scene.c): read
 * (pic->scene; "-" standard input; NULL the embedded default scene), its
 * warnings printed on standard error unless quiet, then the outputs checked
 * against the files it was read from and against each other
 * (args/outputs.h; with dash_is_stdout an output "-" is standard output),
 * and last the scene resized to --size when given. RAST_OK when it is ready
 * (the caller frees it). A scene that cannot be read returns its status
 * with err filled. A clash of outputs is printed as `NAME: error: WHY;
 * nothing was written`, the scene freed and *clash set (a usage error), and
 * returns RAST_EINVAL. */
rast_status rast_picture_scene_load(const rast_picture_args *pic, const char *name, bool quiet,
                                    bool dash_is_stdout, rast_scene *scene, bool *clash,
                                    rast_error *err);

/* Print `PROG: REASON`, a blank line and the usage on standard error. */
void rast_args_usage_error(const rast_picture_program *prog, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
