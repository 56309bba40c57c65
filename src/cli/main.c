/*
 * rast - the command line.
 *
 *     rast --help | --version
 *     rast render [SCENE] -o OUT.png [options]
 *     rast calc [options] TRANSFORM [TRANSFORM ...]
 *
 * Exit codes: 0 ok, 1 scene or render error, 2 usage.
 */
#include "cli.h"

#include "rast/image.h"

#include <stdio.h>
#include <string.h>

static const char usage_text[] =
    "usage: rast [--help] [--version] COMMAND [ARGS]\n"
    "\n"
    "A software rasteriser that follows the CMP502 notes: row vectors, the notes'\n"
    "perspective matrix N, clipping against the cube |x|,|y|,|z| <= 1, the viewport\n"
    "matrix T and a z-buffer.\n"
    "\n"
    "commands:\n"
    "  render [SCENE] -o OUT.png   render a scene file (or the default scene) to PNG\n"
    "  calc TRANSFORM ...          the notes' matrices: each transform's factors, their\n"
    "                              product and inverse, the points they move\n"
    "\n"
    "options:\n"
    "  -h, --help     show this help and exit\n"
    "  -V, --version  print the version and exit\n"
    "\n"
    "`rast render --help` and `rast calc --help` list their options. Exit codes:\n"
    "0 ok, 1 scene, render or calculation error, 2 usage.\n";

void cli_usage(FILE *out)
{
    fputs(usage_text, out);
}

int main(int argc, char **argv)
{
    rast_png_remove_temps_on_signals();
    if (argc < 2) {
        cli_usage(stderr);
        return EXIT_USAGE;
    }
    const char *arg = argv[1];
    if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
        cli_usage(stdout);
        return EXIT_OK;
    }
    if (strcmp(arg, "-V") == 0 || strcmp(arg, "--version") == 0) {
        printf("rast %s\n", RAST_VERSION_STRING);
        return EXIT_OK;
    }
    if (strcmp(arg, "render") == 0) {
        return cli_render(argc - 1, argv + 1);
    }
    if (strcmp(arg, "calc") == 0) {
        return cli_calc(argc - 1, argv + 1);
    }
    fprintf(stderr, "rast: unknown option or command '%s'\n\n", arg);
    cli_usage(stderr);
    return EXIT_USAGE;
}
