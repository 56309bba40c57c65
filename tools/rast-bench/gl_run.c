/* gl_run.h: one OSMesa context, a colour buffer per scene, frames timed. */
#include "gl_run.h"

#include "gl_scene.h"
#include "timing.h"

#include "rast/image.h"

#include <GL/gl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Copy a GL string into dst, or "(none)". */
static void copy_gl_string(char *dst, size_t size, GLenum name)
{
    const GLubyte *s = glGetString(name);
    snprintf(dst, size, "%s", s != NULL ? (const char *)s : "(none)");
}

/* Make the context current on a new width x height colour buffer. */
static rast_status use_buffer(bench_gl *gl, int width, int height, rast_error *err)
{
    if (gl->rgba != NULL && gl->width == width && gl->height == height) {
        return RAST_OK;
    }
    size_t pixels = 0;
    rast_status st = rast_image_check_size(width, height, "image", &pixels, err);
    if (st != RAST_OK) {
        return st;
    }
    uint8_t *rgba = calloc(pixels, 4);
    if (rgba == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for a %dx%d image", width, height);
    }
    if (!OSMesaMakeCurrent(gl->ctx, rgba, GL_UNSIGNED_BYTE, width, height)) {
        free(rgba);
        return rast_error_set(err, RAST_EINVAL, "OSMesa cannot draw a %dx%d image", width, height);
    }
    /* Row 0 is the bottom row, as in rast's framebuffer. */
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    free(gl->rgba);
    gl->rgba = rgba;
    gl->width = width;
    gl->height = height;
    return RAST_OK;
}

rast_status bench_gl_start(bench_gl *gl, bench_renderer which, int threads, bench_driver *driver,
                           rast_error *err)
{
    memset(gl, 0, sizeof *gl);
    memset(driver, 0, sizeof *driver);
    const char *name = bench_renderer_name(which);
    char count[16];
    snprintf(count, sizeof count, "%d", threads);
    /* Read by Mesa when the first context makes its screen: before it. */
    if (setenv("GALLIUM_DRIVER", name, 1) != 0 ||
        (which == BENCH_LLVMPIPE && setenv("LP_NUM_THREADS", count, 1) != 0)) {
        return rast_error_set(err, RAST_EINVAL, "cannot set the environment for %s", name);
    }
    /* RGBA, a 24-bit depth buffer, no stencil or accumulation buffer. */
    gl->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (gl->ctx == NULL) {
        return rast_error_set(err, RAST_EINVAL, "cannot create an OSMesa context (%s)", name);
    }
    rast_status st = use_buffer(gl, 1, 1, err);
    if (st != RAST_OK) {
        bench_gl_stop(gl);
        return st;
    }
    /* What the screen was made with, read back rather than assumed. */
    const char *lp = getenv("LP_NUM_THREADS");
    driver->lp_num_threads = which == BENCH_LLVMPIPE && lp != NULL ? atoi(lp) : -1;
    copy_gl_string(driver->renderer, sizeof driver->renderer, GL_RENDERER);
    copy_gl_string(driver->version, sizeof driver->version, GL_VERSION);
    driver->used = true;
    if (strncmp(driver->renderer, name, strlen(name)) != 0) {
        st = rast_error_set(err, RAST_EINVAL, "asked OSMesa for %s but GL_RENDERER is '%s'", name,
                            driver->renderer);
        bench_gl_stop(gl);
    }
    return st;
}

void bench_gl_stop(bench_gl *gl)
{
    if (gl->ctx != NULL) {
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(gl->ctx);
    }
    free(gl->rgba);
    memset(gl, 0, sizeof *gl);
}

/* The frames themselves: *first gets a copy of the first. */
static rast_status draw_frames(bench_gl *gl, const rast_scene *sc, const gl_scene_buffers *bufs,
                               int warmup, bench_samples *samples, uint8_t **first, rast_error *err)
{
    size_t bytes = (size_t)gl->width * (size_t)gl->height * 4;
    rast_status st = RAST_OK;
    for (size_t i = 0; st == RAST_OK && i < (size_t)warmup + samples->cap; i++) {
        bench_clock c = bench_clock_start();
        /* Both end in glFinish: the picture is complete in gl->rgba. */
        st = bufs != NULL ? gl_scene_draw_buffers(sc, bufs, NULL, err)
                          : gl_scene_draw(sc, NULL, err);
        double wall = 0.0, cpu = 0.0;
        bench_clock_stop(c, &wall, &cpu);
        if (st == RAST_OK && i == 0) {
            *first = malloc(bytes);
            if (*first == NULL) {
                return rast_error_set(err, RAST_ENOMEM, "out of memory for a copy of the picture");
            }
            memcpy(*first, gl->rgba, bytes);
        }
        if (st == RAST_OK && i >= (size_t)warmup) {
            bench_samples_add(samples, wall, cpu);
        }
    }
    return st;
}

void bench_gl_run(bench_gl *gl, bench_renderer which, bench_scene *bs, int warmup, int frames,
                  bool client_arrays)
{
    bench_run *run = &bs->runs[which];
    const rast_scene *sc = &bs->scene;
    memset(run, 0, sizeof *run);
    run->ran = true;
    rast_error err = {0};
    bench_samples samples;
    gl_scene_buffers bufs = {0};
    rast_status st = RAST_ENOMEM;
    if (bench_samples_init(&samples, (size_t)frames)) {
        st = use_buffer(gl, sc->width, sc->height, &err);
        if (st == RAST_OK && !client_arrays) {
            st = gl_scene_upload(sc, &bufs, &err);
        }
        if (st == RAST_OK) {
            st = draw_frames(gl, sc, client_arrays ? NULL : &bufs, warmup, &samples, &run->first,
                             &err);
        }
        gl_scene_buffers_free(&bufs);
    } else {
        rast_error_set(&err, st, "out of memory for the times");
    }
    if (st != RAST_OK) {
        run->status = st;
        snprintf(run->message, sizeof run->message, "%s",
                 err.message[0] != '\0' ? err.message : rast_status_name(st));
    }
    bench_samples_summarise(&samples, run);
    bench_samples_free(&samples);
}
