/* Clocks and the summary of a run's frame times (bench.h). */
#ifndef RAST_BENCH_TIMING_H
#define RAST_BENCH_TIMING_H

#include "bench.h"

#include <stddef.h>

/* Milliseconds on CLOCK_MONOTONIC: wall time, never stepped. */
double bench_wall_ms(void);
/* Milliseconds on CLOCK_PROCESS_CPUTIME_ID: the CPU time of all the
 * process's threads. */
double bench_cpu_ms(void);

/* Per-frame times of one run, wall and CPU, in ms. */
typedef struct bench_samples {
    size_t count, cap;
    double *wall, *cpu;
} bench_samples;

/* Room for n frames; false when out of memory. */
bool bench_samples_init(bench_samples *s, size_t n);
/* Append one frame (ignored past the room asked for). */
void bench_samples_add(bench_samples *s, double wall_ms, double cpu_ms);
void bench_samples_free(bench_samples *s);

/* The median (the mean of the middle two for an even count), min and max
 * of n values; all zero when n is 0. The values are not changed. */
bench_stat bench_stat_of(const double *values, size_t n);

/* Summarise the samples into run->wall, run->cpu and run->frames. */
void bench_samples_summarise(const bench_samples *s, bench_run *run);

/* A clock pair started before a frame. */
typedef struct bench_clock {
    double wall, cpu;
} bench_clock;

bench_clock bench_clock_start(void);
/* The frame since start: wall and CPU ms. */
void bench_clock_stop(bench_clock start, double *wall_ms, double *cpu_ms);

#endif
