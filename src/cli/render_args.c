/* The arguments of `rast render`, checked before any work starts. */
#include "cli.h"

#include "rast/pipeline.h"

#include "args/args.h"
#include "args/picture.h"

#include "rast/image.h"
#include "rast/scene.h"

#include <limits.h>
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
    "                         then what became of every triangle: clipping plane by\n"
    "                         plane, setup, culling and the pixels it drew\n"
    "  --trace-all            the same, however many vertices and triangles there are\n"
    "  --trace-object N       trace object N alone (numbered from 0, in scene order)\n"
    "  --pixel X,Y            pixel history: every primitive that covered pixel (X, Y)\n"
    "                         in window coordinates (x from the left, y up from the\n"
    "                         bottom row, as --trace prints them), its depth and\n"
    "                         colour before and after rounding and the depth test;\n"
    "                         repeatable (up to 64); printed where --trace prints\n"
    "  --stages DIR           also write the pipeline's stages into DIR (made if\n"
    "                         missing): world.scene and world.png (the scene and its\n"
    "                         viewing volume seen from outside), cube.scene and\n"
    "                         cube.png (what clipping left, in the notes' cube),\n"
    "                         window.png (the picture with the viewport's outline)\n"
    "                         and depth.png (distance from the eye, near bright)\n"
    "  --label-boxes FILE     also write each drawn label's box into FILE, a line\n"
    "                         X,Y,W,H each in image coordinates (y down), as\n"
    "                         rast-diff --mask takes them\n"
    "  --circle-mask FILE     also write the viewport circle of a circular 2D window\n"
    "                         into FILE, a line X,Y,RX,RY in window coordinates, as\n"
    "                         rast-diff --mask-outside-ellipse takes it (an empty\n"
    "                         file for any other scene)\n"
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

/* --pixel X,Y: whole numbers inside the image (checked once the size is
 * known, by the renderer). */
static rast_option_result pixel_option(const rast_picture_program *prog, render_args *out,
                                       const char *v)
{
    int x = 0, y = 0;
    char tail = '\0';
    if (v == NULL || sscanf(v, "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0) {
        rast_args_usage_error(prog, "--pixel wants X,Y, two whole numbers from 0, not '%s'",
                              v != NULL ? v : "");
        return RAST_OPTION_BAD;
    }
    if (out->pixel_count == CLI_MAX_PIXELS) {
        rast_args_usage_error(prog, "at most %d --pixel options", CLI_MAX_PIXELS);
        return RAST_OPTION_BAD;
    }
    out->pixels[out->pixel_count++] = (rast_pixel){x, y};
    return RAST_OPTION_TAKEN;
}

/* rast render's own options: the flags, --threads N and --pixel X,Y. */
static rast_option_result render_option(const rast_picture_program *prog, int argc, char **argv,
                                        int *i)
{
    render_args *out = prog->ctx;
    const char *arg = argv[*i];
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
    }
    if (flag != NULL) {
        *flag = true;
        return RAST_OPTION_TAKEN;
    }
    const char *v = NULL;
    if (rast_args_option(argc, argv, i, "--pixel", &v)) {
        return pixel_option(prog, out, v);
    }
    /* The options that name a file or folder to write. */
    const struct {
        const char *name, *what;
        const char **path;
    } paths[] = {
        {"--label-boxes", "a file", &out->label_boxes},
        {"--circle-mask", "a file", &out->circle_mask},
        {"--stages", "a folder", &out->stages},
    };
    for (size_t k = 0; k < sizeof paths / sizeof paths[0]; k++) {
        if (!rast_args_option(argc, argv, i, paths[k].name, &v)) {
            continue;
        }
        if (v == NULL || *v == '\0') {
            rast_args_usage_error(prog, "option %s needs %s", paths[k].name, paths[k].what);
            return RAST_OPTION_BAD;
        }
        *paths[k].path = v;
        return RAST_OPTION_TAKEN;
    }
    if (rast_args_option(argc, argv, i, "--trace-object", &v)) {
        if (v == NULL || !rast_args_int(v, 0, INT_MAX, &out->trace_object)) {
            rast_args_usage_error(prog, "--trace-object wants an object number from 0, not '%s'",
                                  v != NULL ? v : "");
            return RAST_OPTION_BAD;
        }
        out->trace = true;
        out->trace_one = true;
        return RAST_OPTION_TAKEN;
    }
    if (!rast_args_option(argc, argv, i, "--threads", &v)) {
        return RAST_OPTION_NOT_MINE;
    }
    if (v == NULL || *v == '\0') {
        rast_args_usage_error(prog, "option --threads needs a value");
        return RAST_OPTION_BAD;
    }
    if (!rast_args_int(v, 1, RAST_MAX_THREADS, &out->threads)) {
        rast_args_usage_error(prog, "--threads wants a whole number from 1 to %d, not '%s'",
                              RAST_MAX_THREADS, v);
        return RAST_OPTION_BAD;
    }
    return RAST_OPTION_TAKEN;
}

rast_args_result render_args_parse(int argc, char **argv, render_args *out)
{
    memset(out, 0, sizeof *out);
    const rast_picture_program prog = {"rast render", render_usage_text, render_option, out};
    rast_args_result r = rast_picture_args_parse(argc, argv, &prog, &out->pic);
    if (r != RAST_ARGS_RUN) {
        return r;
    }
    const rast_picture_args *pic = &out->pic;
    if (pic->depth_out != NULL && strcmp(pic->depth_out, pic->output) == 0) {
        rast_args_usage_error(&prog, "--depth-out and -o both name '%s'", pic->output);
        return RAST_ARGS_BAD;
    }
    if (cli_writes_stdout(out) && isatty(STDOUT_FILENO)) {
        rast_args_usage_error(&prog, "%s",
                              "standard output is a terminal: redirect it to a file or a pipe to "
                              "write a PNG there");
        return RAST_ARGS_BAD;
    }
    return RAST_ARGS_RUN;
}
