/* The machine the figures come from, for the report. */
#ifndef RAST_BENCH_MACHINE_H
#define RAST_BENCH_MACHINE_H

typedef struct bench_machine {
    int cpus;            /* online processors ("processor" lines of /proc/cpuinfo) */
    char cpu_model[256]; /* the first "model name" of /proc/cpuinfo, or "unknown" */
    long memory_mib;     /* MemTotal of /proc/meminfo, or 0 */
} bench_machine;

void bench_machine_read(bench_machine *m);

#endif
