/*
 * Timing OSMesa on one scene (bench.h), through tools/rast-osmesa/gl_scene.c.
 *
 * Mesa creates its gallium screen, and with it the driver (GALLIUM_DRIVER)
 * and llvmpipe's thread count (LP_NUM_THREADS), once per process, when the
 * first context is made: both are set here before that, and a process can
 * run only one driver. GL_RENDERER is read back to check which one came.
 *
 *     bench_gl gl;
 *     if (bench_gl_start(&gl, BENCH_LLVMPIPE, 1, &driver, &err) == RAST_OK) {
 *         bench_gl_run(&gl, BENCH_LLVMPIPE, &scene, 2, 10, false);
 *         bench_gl_stop(&gl);
 *     }
 */
#ifndef RAST_BENCH_GL_RUN_H
#define RAST_BENCH_GL_RUN_H

#include "bench.h"

#include <GL/osmesa.h>

typedef struct bench_gl {
    OSMesaContext ctx;
    uint8_t *rgba; /* the current colour buffer */
    int width, height;
} bench_gl;

/* Set the environment for the driver (llvmpipe with LP_NUM_THREADS =
 * threads, or softpipe), make the context and describe it in *driver.
 * RAST_EINVAL when Mesa gives another driver than the one asked for. */
rast_status bench_gl_start(bench_gl *gl, bench_renderer which, int threads, bench_driver *driver,
                           rast_error *err);
void bench_gl_stop(bench_gl *gl);

/* Draw bs->scene warmup + frames times, timing each frame's GL calls up to
 * and including glFinish; fill bs->runs[which]. With client_arrays the
 * meshes go from the scene's arrays every frame (gl_scene_draw, as
 * rast-osmesa draws); otherwise they are put in buffer objects once,
 * before the first frame (gl_scene_upload, gl_scene_draw_buffers). */
void bench_gl_run(bench_gl *gl, bench_renderer which, bench_scene *bs, int warmup, int frames,
                  bool client_arrays);

#endif
