/*
 * bench.h - what rast-bench measures, shared by its parts.
 *
 * One bench_scene per scene file: the scene, parsed once, and one bench_run
 * per renderer (rast's pipeline, OSMesa llvmpipe, OSMesa softpipe). A run
 * is warm-up frames then timed frames, each frame timed on its own with
 * CLOCK_MONOTONIC (wall) and CLOCK_PROCESS_CPUTIME_ID (the CPU time of every
 * thread of the process, which shows how many threads a renderer kept
 * busy). Only rendering is timed: parsing, allocating the framebuffer and
 * uploading meshes happen before the first frame, and nothing is written.
 * The first frame's picture is kept, so the report can say whether the
 * renderers drew the same thing (rast/diff.h).
 */
#ifndef RAST_BENCH_H
#define RAST_BENCH_H

#include "rast/pipeline.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The renderers, in the order they are reported. */
typedef enum bench_renderer {
    BENCH_RAST = 0,
    BENCH_LLVMPIPE,
    BENCH_SOFTPIPE,
    BENCH_RENDERER_COUNT
} bench_renderer;

/* The name a renderer has in reports: "rast", "llvmpipe", "softpipe". */
const char *bench_renderer_name(bench_renderer r);

/* The median, smallest and largest of a run's per-frame times, in ms. */
typedef struct bench_stat {
    double median, min, max;
} bench_stat;

typedef struct bench_run {
    bool ran;           /* the renderer was asked for (and tried) */
    rast_status status; /* RAST_OK, or why it stopped */
    char message[RAST_ERROR_MAX];
    int frames; /* timed frames done */
    bench_stat wall, cpu;
    uint8_t *first; /* the first frame, RGBA bottom row first; NULL when none */
} bench_run;

/* One renderer's picture against rast's (first frames, default policy). */
typedef struct bench_picture {
    bool checked;
    bool same; /* the comparison passed */
    int64_t identical, within, shifted, failing;
    int max_delta;
} bench_picture;

typedef struct bench_scene {
    const char *path;
    rast_scene scene;
    bool loaded;
    rast_render_stats stats; /* rast's first frame: the work one frame holds */
    bench_run runs[BENCH_RENDERER_COUNT];
    bench_picture pictures[BENCH_RENDERER_COUNT]; /* [BENCH_RAST] unused */
} bench_scene;

/* What a GL driver said about itself, and the threads it was given. */
typedef struct bench_driver {
    bool used;
    char renderer[256]; /* GL_RENDERER */
    char version[256];  /* GL_VERSION (Mesa's version at its end) */
    int lp_num_threads; /* LP_NUM_THREADS when the context was made; -1 for softpipe */
} bench_driver;

/* Free what a scene's runs hold (not the scene itself). */
void bench_runs_free(bench_scene *bs);

#endif
