/*
 * rast-bench - rast's own benchmark: rast's pipeline against OSMesa.
 *
 *     rast-bench [SCENE...] [--frames N] [--warmup N] [--size WxH] [--threads N]
 *                [--softpipe] [--json] [--no-osmesa] [--gl-client-arrays]
 *
 * Each scene is parsed once, then drawn frame after frame in this process
 * by rast (rast_render into one framebuffer) and by OSMesa llvmpipe (the
 * GL calls of tools/rast-osmesa/gl_scene.c, up to glFinish), at the same
 * size; softpipe, on request, runs in a child process (child.h says why).
 * Only the frames are timed (bench.h). The first frame of each GL driver is
 * compared with rast's, so that a time is never reported for a wrong
 * picture without saying so. docs/performance.md has the figures.
 *
 * Exit codes: 0 ok; 1 a scene could not be read (the parser's located
 * message), a renderer failed, or llvmpipe's picture differs from rast's;
 * 2 usage.
 */
#include "bench.h"
#include "child.h"
#include "gl_run.h"
#include "machine.h"
#include "options.h"
#include "picture.h"
#include "rast_run.h"
#include "report.h"
#include "scenes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { EXIT_OK = 0, EXIT_ERROR = 1, EXIT_USAGE = 2 };

static void say_error(const char *msg)
{
    if (strstr(msg, ": error: ") != NULL) {
        fprintf(stderr, "%s\n", msg);
    } else {
        fprintf(stderr, "rast-bench: error: %s\n", msg);
    }
}

/* A line on stderr while the frames run, when someone is watching. */
static void progress(const bench_scene *bs, bench_renderer which)
{
    if (isatty(STDERR_FILENO)) {
        fprintf(stderr, "rast-bench: %s: %s ...\n", bs->path, bench_renderer_name(which));
    }
}

/* The same error on every scene's run of `which` (a driver that never
 * started), so that the report shows it where the figures would be. */
static void fail_all(bench_scene *scenes, size_t n, bench_renderer which, const rast_error *err)
{
    for (size_t i = 0; i < n; i++) {
        bench_run *run = &scenes[i].runs[which];
        free(run->first);
        memset(run, 0, sizeof *run);
        run->ran = true;
        run->status = err->status != RAST_OK ? err->status : RAST_EINVAL;
        snprintf(run->message, sizeof run->message, "%s", err->message);
    }
}

/* softpipe first, in its child, before this process makes a GL context. */
static void run_softpipe(const bench_options *o, bench_scene *scenes, size_t n, bench_report *r)
{
    rast_error err = {0};
    if (isatty(STDERR_FILENO)) {
        fprintf(stderr, "rast-bench: softpipe, in a process of its own ...\n");
    }
    rast_status st = bench_child_run(BENCH_SOFTPIPE, scenes, n, o->threads, o->warmup, o->frames,
                                     o->client_arrays, &r->drivers[BENCH_SOFTPIPE], &err);
    if (st != RAST_OK) {
        err.status = st;
        fail_all(scenes, n, BENCH_SOFTPIPE, &err);
    }
}

/* rast, then llvmpipe, scene by scene; llvmpipe's context is made once. */
static void run_scenes(const bench_options *o, bench_scene *scenes, size_t n, bench_report *r)
{
    bench_gl gl;
    rast_error err = {0};
    rast_status gl_st = RAST_OK;
    if (!o->no_osmesa) {
        gl_st = bench_gl_start(&gl, BENCH_LLVMPIPE, o->threads, &r->drivers[BENCH_LLVMPIPE], &err);
        if (gl_st != RAST_OK) {
            err.status = gl_st;
            fail_all(scenes, n, BENCH_LLVMPIPE, &err);
        }
    }
    for (size_t i = 0; i < n; i++) {
        progress(&scenes[i], BENCH_RAST);
        bench_rast_run(&scenes[i], o->threads, o->warmup, o->frames);
        if (!o->no_osmesa && gl_st == RAST_OK) {
            progress(&scenes[i], BENCH_LLVMPIPE);
            bench_gl_run(&gl, BENCH_LLVMPIPE, &scenes[i], o->warmup, o->frames, o->client_arrays);
        }
    }
    if (!o->no_osmesa && gl_st == RAST_OK) {
        bench_gl_stop(&gl);
    }
}

/* Compare the first frames; false only when out of memory. */
static bool compare_pictures(const bench_options *o, bench_scene *scenes, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        for (int k = BENCH_LLVMPIPE; k < BENCH_RENDERER_COUNT; k++) {
            if ((k == BENCH_LLVMPIPE && o->no_osmesa) || (k == BENCH_SOFTPIPE && !o->softpipe)) {
                continue;
            }
            rast_error err = {0};
            if (bench_picture_compare(&scenes[i], (bench_renderer)k, &err) != RAST_OK) {
                say_error(err.message);
                return false;
            }
        }
    }
    return true;
}

/* Every failure on stderr, one line each, after the report. */
static void say_failures(const bench_report *r)
{
    const bench_options *o = r->options;
    for (size_t i = 0; i < r->scene_count; i++) {
        const bench_scene *bs = &r->scenes[i];
        for (int k = 0; k < BENCH_RENDERER_COUNT; k++) {
            const bench_run *run = &bs->runs[k];
            if (run->ran && run->status != RAST_OK) {
                fprintf(stderr, "rast-bench: error: %s: %s: %s\n", bs->path,
                        bench_renderer_name((bench_renderer)k), run->message);
            }
        }
        const bench_picture *p = &bs->pictures[BENCH_LLVMPIPE];
        if (!o->no_osmesa && bs->runs[BENCH_RAST].status == RAST_OK &&
            bs->runs[BENCH_LLVMPIPE].status == RAST_OK && !p->same) {
            fprintf(stderr,
                    "rast-bench: error: %s: rast's picture differs from llvmpipe's (%lld failing "
                    "pixels): the times compare different work\n",
                    bs->path, (long long)p->failing);
        }
    }
}

static int run(const bench_options *o)
{
    char **paths = NULL;
    size_t n = 0;
    rast_error err = {0};
    if (bench_scene_paths(o, &paths, &n, &err) != RAST_OK) {
        say_error(err.message);
        return EXIT_ERROR;
    }
    bench_scene *scenes = calloc(n, sizeof *scenes);
    int code = scenes != NULL ? EXIT_OK : EXIT_ERROR;
    /* Every scene is read before anything is timed: a bad one stops here. */
    for (size_t i = 0; code == EXIT_OK && i < n; i++) {
        if (bench_scene_load(paths[i], o, &scenes[i], &err) != RAST_OK) {
            say_error(err.message);
            code = EXIT_ERROR;
        }
    }
    bench_report r;
    memset(&r, 0, sizeof r);
    r.options = o;
    r.scenes = scenes;
    r.scene_count = n;
    bench_machine_read(&r.machine);
    if (code == EXIT_OK) {
        if (o->softpipe) {
            run_softpipe(o, scenes, n, &r);
        }
        run_scenes(o, scenes, n, &r);
        code = compare_pictures(o, scenes, n) ? EXIT_OK : EXIT_ERROR;
    }
    if (code == EXIT_OK) {
        if (o->json) {
            bench_report_json(stdout, &r);
        } else {
            bench_report_text(stdout, &r);
        }
        fflush(stdout);
        say_failures(&r);
        code = bench_report_ok(&r) ? EXIT_OK : EXIT_ERROR;
    }
    for (size_t i = 0; scenes != NULL && i < n; i++) {
        bench_runs_free(&scenes[i]);
        if (scenes[i].loaded) {
            rast_scene_free(&scenes[i].scene);
        }
    }
    free(scenes);
    bench_scene_paths_free(paths, n);
    return code;
}

int main(int argc, char **argv)
{
    bench_options o;
    char msg[512];
    if (bench_options_parse(argc, argv, &o, msg, sizeof msg) != 0) {
        fprintf(stderr, "rast-bench: %s\n\n%s", msg, bench_usage);
        bench_options_free(&o);
        return EXIT_USAGE;
    }
    if (o.help) {
        fputs(bench_usage, stdout);
        bench_options_free(&o);
        return EXIT_OK;
    }
    int code = run(&o);
    bench_options_free(&o);
    return code;
}
