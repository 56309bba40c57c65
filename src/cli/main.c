/*
 * rast - the command line.
 *
 *     rast --help | --version
 *     rast render [SCENE] -o OUT.png [options]
 *
 * Exit codes: 0 ok, 1 scene or render error, 2 usage.
 */
#include <stdio.h>
#include <string.h>

static const char usage_text[] =
    "usage: rast [--help] [--version] COMMAND [ARGS]\n"
    "\n"
    "A software rasteriser that follows the CMP502 notes: row vectors, the notes'\n"
    "perspective matrix N, clipping against the cube |x|,|y|,|z| <= 1, the viewport\n"
    "matrix T and a z-buffer.\n"
    "\n"
    "options:\n"
    "  -h, --help     show this help and exit\n"
    "  -V, --version  print the version and exit\n";

static void usage(FILE *out)
{
    fputs(usage_text, out);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *arg = argv[1];
    if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(arg, "-V") == 0 || strcmp(arg, "--version") == 0) {
        printf("rast %s\n", RAST_VERSION_STRING);
        return 0;
    }
    fprintf(stderr, "rast: unknown option or command '%s'\n\n", arg);
    usage(stderr);
    return 2;
}
