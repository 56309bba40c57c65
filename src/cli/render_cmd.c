/*
 * rast render: scene file in, PNG out.
 *
 * The order of work is what keeps a failed render harmless: every argument is
 * checked, the scene is parsed, the outputs are checked against the files it
 * was read from and against each other, the scene is rendered in memory, and only then are the
 * PNG files written, each to a temporary file; the temporary files are
 * renamed over their targets only when all of them are complete
 * (rast/image.h).
 */
#include "cli.h"

#include "rast/image.h"
#include "rast/labels.h"
#include "rast/pipeline.h"
#include "rast/scene.h"
#include "rast/window2d.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Fail early, before any rendering, when the output's folder cannot take
 * the file. */
static bool folder_writable(const char *path)
{
    char dir[4096];
    const char *slash = strrchr(path, '/');
    if (slash == NULL) {
        return access(".", W_OK) == 0;
    }
    size_t n = (size_t)(slash - path);
    if (n == 0) {
        n = 1; /* "/name" lives in "/" */
    }
    if (n >= sizeof dir) {
        return false;
    }
    memcpy(dir, path, n);
    dir[n] = '\0';
    return access(dir, W_OK) == 0;
}

/* --stages DIR: a folder that can take the files, or a new one whose
 * parent can (DIR/x stands for a file in it). */
static bool stages_writable(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            fprintf(stderr, "rast: error: --stages '%s' is not a folder\n", dir);
            return false;
        }
        if (access(dir, W_OK) != 0) {
            fprintf(stderr, "rast: error: cannot write into '%s': %s\n", dir, strerror(errno));
            return false;
        }
        return true;
    }
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') {
        n--; /* "new/" is the folder "new" */
    }
    char parent_file[4096];
    if (n >= sizeof parent_file) {
        fprintf(stderr, "rast: error: --stages: the folder name is too long\n");
        return false;
    }
    memcpy(parent_file, dir, n);
    parent_file[n] = '\0';
    if (!folder_writable(parent_file)) {
        fprintf(stderr, "rast: error: cannot make the folder '%s': %s\n", dir, strerror(errno));
        return false;
    }
    return true;
}

static bool check_outputs(const render_args *a)
{
    if (a->stages != NULL && !stages_writable(a->stages)) {
        return false;
    }
    const char *paths[4] = {a->pic.output, a->pic.depth_out, a->label_boxes, a->circle_mask};
    for (int i = 0; i < 4; i++) {
        if (paths[i] != NULL && !cli_is_stdout(paths[i]) && !folder_writable(paths[i])) {
            fprintf(stderr, "rast: error: cannot write '%s': %s\n", paths[i], strerror(errno));
            return false;
        }
    }
    return true;
}

/* --label-boxes FILE: the box of each label drawn, X,Y,W,H in image
 * coordinates, a line each. */
static rast_status write_label_boxes(const char *path, const rast_scene *scene, rast_error *err)
{
    rast_label_box *boxes = calloc(scene->label_count + 1, sizeof *boxes);
    if (boxes == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the label boxes");
    }
    rast_status st = rast_label_boxes(scene, boxes, err);
    FILE *f = (st == RAST_OK) ? fopen(path, "w") : NULL;
    if (st == RAST_OK && f == NULL) {
        st = rast_error_set(err, RAST_EIO, "error: cannot write '%s': %s", path, strerror(errno));
    }
    for (size_t i = 0; f != NULL && i < scene->label_count; i++) {
        if (boxes[i].shown) {
            fprintf(f, "%d,%d,%d,%d\n", boxes[i].x, boxes[i].y, boxes[i].w, boxes[i].h);
        }
    }
    if (f != NULL && fclose(f) != 0) {
        st = rast_error_set(err, RAST_EIO, "error: cannot write '%s'", path);
    }
    free(boxes);
    return st;
}

/* --circle-mask FILE: the viewport circle of a circular 2D window in
 * window coordinates, X,Y,RX,RY, or nothing for another scene. */
static rast_status write_circle_mask(const char *path, const rast_scene *scene, rast_error *err)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        return rast_error_set(err, RAST_EIO, "error: cannot write '%s': %s", path, strerror(errno));
    }
    rast_ellipse2 e;
    if (rast_window2d_circle_pixels(scene, &e)) {
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", e.cx, e.cy, e.rx, e.ry);
    }
    if (fclose(f) != 0) {
        return rast_error_set(err, RAST_EIO, "error: cannot write '%s'", path);
    }
    return RAST_OK;
}

/* The picture and its depth are both staged before either replaces its
 * target, so a depth file that cannot be written leaves OUT.png as it was. */
static rast_status render_scene(const render_args *a, rast_scene *scene, rast_error *err)
{
    rast_framebuffer fb;
    rast_status st = rast_framebuffer_init(&fb, scene->width, scene->height, err);
    if (st != RAST_OK) {
        return st;
    }
    progress prog;
    progress_begin(&prog, !a->quiet && !a->trace);
    rast_render_options opt = {0};
    opt.trace = !a->trace ? NULL : cli_writes_stdout(a) ? stderr : stdout;
    opt.trace_all = a->trace_all;
    opt.trace_one_object = a->trace_one;
    opt.trace_object = (size_t)a->trace_object;
    opt.history = a->pixels;
    opt.history_count = a->pixel_count;
    opt.history_out = cli_writes_stdout(a) ? stderr : stdout;
    opt.progress = progress_update;
    opt.progress_context = &prog;
    opt.threads = a->threads; /* 0: RAST_THREADS or the online CPUs */
    rast_render_stats stats = {0};
    rast_object_outcome *outcomes = NULL;
    if (!a->quiet && scene->object_count > 0) {
        outcomes = calloc(scene->object_count, sizeof *outcomes); /* no room: no warnings */
    }
    opt.outcomes = outcomes;
    /* A 2D scene is first clipped against its window as chapter 1 does
     * it (rast/window2d.h); the trace says how, then follows what is left. */
    rast_scene clipped;
    st = rast_window2d_clip(scene, opt.trace, &clipped, err);
    if (st == RAST_OK) {
        st = rast_render(&clipped, &fb, &opt, &stats, err);
        rast_window2d_clipped_free(&clipped);
    }
    progress_end(&prog);
    if (st == RAST_OK && outcomes != NULL) {
        cli_warn_nothing_drawn(stderr, scene, outcomes, &stats);
    }
    free(outcomes);
    if (st == RAST_OK) {
        rast_png_format format = a->pic.rgb ? RAST_PNG_RGB8 : RAST_PNG_RGBA8;
        st = cli_write_frame(a, &fb, format, scene->viewport.zr, err);
    }
    if (st == RAST_OK && a->stages != NULL) {
        st = cli_write_stages(a, scene, &fb, err);
    }
    if (st == RAST_OK && a->label_boxes != NULL) {
        st = write_label_boxes(a->label_boxes, scene, err);
    }
    if (st == RAST_OK && a->circle_mask != NULL) {
        st = write_circle_mask(a->circle_mask, scene, err);
    }
    if (st == RAST_OK && a->stats) {
        report_stats(stderr, &stats);
    }
    rast_framebuffer_free(&fb);
    return st;
}

int cli_render(int argc, char **argv)
{
    render_args a;
    rast_args_result parsed = render_args_parse(argc, argv, &a);
    if (parsed != RAST_ARGS_RUN) {
        return rast_args_stop_code(parsed);
    }
    if (!check_outputs(&a)) {
        return EXIT_RENDER;
    }
    rast_error err = {0};
    rast_scene scene;
    bool clash = false;
    rast_status st = rast_picture_scene_load(&a.pic, "rast", a.quiet, true, &scene, &clash, &err);
    if (clash) {
        return EXIT_USAGE;
    }
    if (st == RAST_OK && a.trace_one && (size_t)a.trace_object >= scene.object_count) {
        fprintf(stderr,
                "rast render: --trace-object %d: the scene has %zu object%s (numbered from 0)\n",
                a.trace_object, scene.object_count, scene.object_count == 1 ? "" : "s");
        rast_scene_free(&scene);
        return EXIT_USAGE;
    }
    int width = 0, height = 0;
    if (st == RAST_OK) {
        width = scene.width;
        height = scene.height;
        st = render_scene(&a, &scene, &err);
        rast_scene_free(&scene);
    }
    if (st != RAST_OK) {
        rast_error_report(stderr, "rast", st, &err);
        return EXIT_RENDER;
    }
    if (!a.quiet) {
        fprintf(stderr, "rast: wrote %s (%dx%d)\n", cli_output_name(a.pic.output), width, height);
    }
    return EXIT_OK;
}
