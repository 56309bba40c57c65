/*
 * A GL driver timed in a child process.
 *
 * Mesa picks its gallium driver once per process (gl_run.h), so softpipe
 * cannot follow llvmpipe in the same process. It runs in a child forked
 * before this process makes any GL context: the child inherits the parsed
 * scenes, times every scene with one context of its own (all its frames in
 * that one process), and hands the runs and first pictures back through a
 * temporary file.
 */
#ifndef RAST_BENCH_CHILD_H
#define RAST_BENCH_CHILD_H

#include "bench.h"

/* Time `which` on every loaded scene of scenes[0..n) in a child process;
 * fill scenes[i].runs[which] and *driver. An error is returned when the
 * child could not run the driver at all (err says why); a failure on one
 * scene is recorded in that scene's run. Call it before this process makes
 * a GL context. */
rast_status bench_child_run(bench_renderer which, bench_scene *scenes, size_t n, int threads,
                            int warmup, int frames, bool client_arrays, bench_driver *driver,
                            rast_error *err);

#endif
