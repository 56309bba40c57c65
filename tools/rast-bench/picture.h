/* Whether a renderer drew the same first frame as rast (bench.h). */
#ifndef RAST_BENCH_PICTURE_H
#define RAST_BENCH_PICTURE_H

#include "bench.h"

/* Compare bs->runs[which].first against rast's under the project's
 * default policy (rast/diff.h: t = 1, r = 1, a 0.1 % shift budget) and fill
 * bs->pictures[which]; nothing is checked when either picture is missing.
 * An error only for no memory. */
rast_status bench_picture_compare(bench_scene *bs, bench_renderer which, rast_error *err);

#endif
