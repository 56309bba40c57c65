/*
 * rast-bench's report, as text or as one JSON object (docs/performance.md
 * describes both).
 *
 * Per scene and renderer: the median, min and max milliseconds per frame,
 * the CPU time beside the wall time (cpu/wall above 1 means more than one
 * thread was busy), triangles per second and pixels per second, and the
 * ratio of each GL driver's median to rast's (above 1: rast is faster).
 *   triangles per second = the scene's triangles (rast's triangles_in: every
 *     triangle submitted, culled or not) / the median frame time;
 *   pixels per second = the pixels rast wrote in one frame (pixels_written:
 *     overdraw included; a renderer that drew the same picture wrote as
 *     many) / the median frame time.
 */
#ifndef RAST_BENCH_REPORT_H
#define RAST_BENCH_REPORT_H

#include "bench.h"
#include "machine.h"
#include "options.h"

#include <stdio.h>

typedef struct bench_report {
    const bench_options *options;
    const bench_scene *scenes;
    size_t scene_count;
    bench_driver drivers[BENCH_RENDERER_COUNT]; /* [BENCH_RAST] unused */
    bench_machine machine;
} bench_report;

void bench_report_text(FILE *f, const bench_report *r);
void bench_report_json(FILE *f, const bench_report *r);

/* Whether every run asked for succeeded and llvmpipe drew rast's picture. */
bool bench_report_ok(const bench_report *r);

#endif
