/* Timing rast's own pipeline on one scene (bench.h). */
#ifndef RAST_BENCH_RAST_RUN_H
#define RAST_BENCH_RAST_RUN_H

#include "bench.h"

/* Render bs->scene warmup + frames times into one framebuffer allocated
 * beforehand, timing each rast_render call; fill bs->runs[BENCH_RAST]
 * (with the first frame's picture) and bs->stats (the first frame's). A
 * failed render stops the run and is recorded in it. */
void bench_rast_run(bench_scene *bs, int warmup, int frames);

#endif
