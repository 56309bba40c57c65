/* rast-bench's command line: options.h. */
#include "options.h"

#include "args/args.h"

#include "rast/scene.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char bench_usage[] =
    "usage: rast-bench [SCENE...] [options]\n"
    "\n"
    "Render each SCENE many times in this one process with rast's pipeline and with\n"
    "OSMesa (llvmpipe), at the same size and thread count, and report the time per\n"
    "frame of each. Only rendering is timed: each scene is parsed once and nothing is\n"
    "written. Without SCENE, every scenes/bench/*.scene is run: the source tree's\n"
    "when run from its build tree, else the installed copy, DATADIR/rast/scenes/bench\n"
    "of this program's prefix (the environment variable RAST_BENCH_SCENES names\n"
    "another folder).\n"
    "\n"
    "options:\n"
    "  --frames N         timed frames per renderer and scene (1..1000000; default 10)\n"
    "  --warmup N         untimed frames before them (0..1000000; default 2)\n"
    "  --size WxH         render at this size instead of each scene's (1..16384)\n"
    "  --threads N        threads per renderer (0..64; default 1): llvmpipe runs with\n"
    "                     LP_NUM_THREADS=N (0: all on the calling thread), rast with\n"
    "                     N worker threads (1 for 0)\n"
    "  --softpipe         also time OSMesa's softpipe driver (slow)\n"
    "  --json             print the results as one JSON object\n"
    "  --no-osmesa        time rast alone (no comparison, no ratio)\n"
    "  --gl-client-arrays draw GL from the scene's arrays each frame, as rast-osmesa\n"
    "                     does, instead of buffer objects filled once\n"
    "  -h, --help         show this help and exit\n"
    "\n"
    "Exit status: 0 ok; 1 a scene or renderer failed, or rast's picture differs from\n"
    "llvmpipe's (the times would compare different work); 2 usage.\n";

static int fail(char *msg, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int fail(char *msg, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, size, fmt, ap);
    va_end(ap);
    return -1;
}

/* An option with a value: 1 if argv[*i] was one (and was good), 0 if it is
 * not one of them, -1 on a usage error. */
static int parse_valued(int argc, char **argv, int *i, bench_options *o, char *msg, size_t size)
{
    static const char *const names[] = {"--frames", "--warmup", "--size", "--threads"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        const char *v = NULL;
        if (!rast_args_option(argc, argv, i, names[k], &v)) {
            continue;
        }
        if (v == NULL || *v == '\0') {
            return fail(msg, size, "option %s needs a value", names[k]);
        }
        bool ok = false;
        switch (k) {
        case 0:
            ok = rast_args_int(v, 1, 1000000, &o->frames);
            break;
        case 1:
            ok = rast_args_int(v, 0, 1000000, &o->warmup);
            break;
        case 2:
            ok = rast_args_size(v, &o->width, &o->height);
            break;
        default:
            ok = rast_args_int(v, 0, 64, &o->threads);
            break;
        }
        if (!ok) {
            static const char *const wants[] = {
                "a whole number from 1 to 1000000", "a whole number from 0 to 1000000",
                "WxH with each from 1 to 16384", "a whole number from 0 to 64"};
            return fail(msg, size, "%s wants %s, not '%s'", names[k], wants[k], v);
        }
        return 1;
    }
    return 0;
}

/* A flag: true if argv[i] is one. */
static bool parse_flag(const char *arg, bench_options *o)
{
    struct {
        const char *name;
        bool *flag;
    } flags[] = {{"--softpipe", &o->softpipe},   {"--json", &o->json},
                 {"--no-osmesa", &o->no_osmesa}, {"--gl-client-arrays", &o->client_arrays},
                 {"--help", &o->help},           {"-h", &o->help}};
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++) {
        if (strcmp(arg, flags[k].name) == 0) {
            *flags[k].flag = true;
            return true;
        }
    }
    return false;
}

int bench_options_parse(int argc, char **argv, bench_options *o, char *msg, size_t size)
{
    memset(o, 0, sizeof *o);
    o->frames = 10;
    o->warmup = 2;
    o->threads = 1;
    o->scenes = calloc(argc > 0 ? (size_t)argc : 1, sizeof *o->scenes);
    if (o->scenes == NULL) {
        return fail(msg, size, "out of memory");
    }
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (parse_flag(arg, o)) {
            if (o->help) {
                return 0;
            }
            continue;
        }
        int r = parse_valued(argc, argv, &i, o, msg, size);
        if (r < 0) {
            return -1;
        }
        if (r > 0) {
            continue;
        }
        if (arg[0] == '-' && arg[1] != '\0') {
            return fail(msg, size, "unknown option '%s'", arg);
        }
        o->scenes[o->scene_count++] = arg;
    }
    if (o->no_osmesa && o->softpipe) {
        return fail(msg, size, "--softpipe runs OSMesa: it cannot go with --no-osmesa");
    }
    if (o->no_osmesa && o->client_arrays) {
        return fail(msg, size, "--gl-client-arrays is about OSMesa: it cannot go with --no-osmesa");
    }
    return 0;
}

void bench_options_free(bench_options *o)
{
    free(o->scenes);
    o->scenes = NULL;
    o->scene_count = 0;
}
