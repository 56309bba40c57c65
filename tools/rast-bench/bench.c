/* bench.h: the names and the clean-up shared by rast-bench's parts. */
#include "bench.h"

#include <stdlib.h>

const char *bench_renderer_name(bench_renderer r)
{
    switch (r) {
    case BENCH_RAST:
        return "rast";
    case BENCH_LLVMPIPE:
        return "llvmpipe";
    case BENCH_SOFTPIPE:
        return "softpipe";
    default:
        return "?";
    }
}

void bench_runs_free(bench_scene *bs)
{
    for (int k = 0; k < BENCH_RENDERER_COUNT; k++) {
        free(bs->runs[k].first);
        bs->runs[k].first = NULL;
    }
}
