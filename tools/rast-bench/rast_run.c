/* rast_run.h: one rast_renderer into a preallocated framebuffer, frame after frame. */
#include "rast_run.h"

#include "timing.h"

#include "rast/image.h"
#include "rast/pipeline.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void record_error(bench_run *run, rast_status st, const rast_error *err)
{
    run->status = st;
    snprintf(run->message, sizeof run->message, "%s",
             err->message[0] != '\0' ? err->message : rast_status_name(st));
}

/* Keep a copy of the framebuffer's colours. */
static rast_status keep_first(bench_run *run, const rast_framebuffer *fb, rast_error *err)
{
    size_t bytes = (size_t)fb->width * (size_t)fb->height * 4;
    run->first = malloc(bytes);
    if (run->first == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for a copy of the picture");
    }
    memcpy(run->first, fb->rgba, bytes);
    return RAST_OK;
}

int bench_rast_threads(int requested)
{
    return requested < 1 ? 1 : requested;
}

void bench_rast_run(bench_scene *bs, int threads, int warmup, int frames)
{
    bench_run *run = &bs->runs[BENCH_RAST];
    const rast_scene *sc = &bs->scene;
    memset(run, 0, sizeof *run);
    run->ran = true;
    rast_error err = {0};
    rast_framebuffer fb = {0};
    bench_samples samples;
    if (!bench_samples_init(&samples, (size_t)frames)) {
        record_error(run, RAST_ENOMEM, &(rast_error){RAST_ENOMEM, "out of memory for the times"});
        return;
    }
    rast_renderer *renderer = NULL;
    rast_status st = rast_framebuffer_init(&fb, sc->width, sc->height, &err);
    if (st == RAST_OK) {
        st = rast_renderer_create(bench_rast_threads(threads), &renderer, &err);
    }
    for (int i = 0; st == RAST_OK && i < warmup + frames; i++) {
        rast_render_stats stats;
        bench_clock c = bench_clock_start();
        st = rast_renderer_render(renderer, sc, &fb, NULL, &stats, &err);
        double wall = 0.0, cpu = 0.0;
        bench_clock_stop(c, &wall, &cpu);
        if (st == RAST_OK && i == 0) {
            bs->stats = stats;
            st = keep_first(run, &fb, &err);
        }
        if (st == RAST_OK && i >= warmup) {
            bench_samples_add(&samples, wall, cpu);
        }
    }
    if (st != RAST_OK) {
        record_error(run, st, &err);
    }
    bench_samples_summarise(&samples, run);
    bench_samples_free(&samples);
    rast_renderer_destroy(renderer);
    rast_framebuffer_free(&fb);
}
