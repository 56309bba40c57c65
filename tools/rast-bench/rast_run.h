/* Timing rast's own pipeline on one scene (bench.h). */
#ifndef RAST_BENCH_RAST_RUN_H
#define RAST_BENCH_RAST_RUN_H

#include "bench.h"

/* Render bs->scene warmup + frames times into one framebuffer allocated
 * beforehand, timing each rast_render call; fill bs->runs[BENCH_RAST]
 * (with the first frame's picture) and bs->stats (the first frame's). A
 * failed render stops the run and is recorded in it. */
/* rast's worker threads for --threads N: N, and 1 for 0 (llvmpipe's
 * LP_NUM_THREADS=0 draws on the calling thread; rast always has a worker). */
int bench_rast_threads(int requested);
/* Draw bs with one rast_renderer of `threads` workers (bench_rast_threads),
 * warmup frames untimed, then frames timed. */
void bench_rast_run(bench_scene *bs, int threads, int warmup, int frames);

#endif
