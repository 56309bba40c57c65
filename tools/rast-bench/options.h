/* The command line of rast-bench (docs/performance.md). */
#ifndef RAST_BENCH_OPTIONS_H
#define RAST_BENCH_OPTIONS_H

#include <stdbool.h>
#include <stddef.h>

typedef struct bench_options {
    const char **scenes; /* the SCENE arguments (points into argv), scene_count of them */
    size_t scene_count;
    int frames; /* timed frames per renderer and scene (default 10) */
    int warmup; /* untimed frames before them (default 2) */
    int width;  /* --size, or 0 for each scene's own */
    int height;
    int threads; /* --threads: LP_NUM_THREADS for llvmpipe (default 1) */
    bool softpipe, json, no_osmesa, client_arrays, help;
} bench_options;

/* Parse argv into o. Returns 0, or -1 with a message in msg (a usage
 * error). o->scenes is allocated: free it with bench_options_free. */
int bench_options_parse(int argc, char **argv, bench_options *o, char *msg, size_t msg_size);
void bench_options_free(bench_options *o);

extern const char bench_usage[];

#endif
