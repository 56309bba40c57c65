/* timing.h: CLOCK_MONOTONIC for wall time, the process CPU clock beside it. */
#include "timing.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

static double clock_ms(clockid_t id)
{
    struct timespec ts;
    if (clock_gettime(id, &ts) != 0) {
        return 0.0;
    }
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

double bench_wall_ms(void)
{
    return clock_ms(CLOCK_MONOTONIC);
}

double bench_cpu_ms(void)
{
    return clock_ms(CLOCK_PROCESS_CPUTIME_ID);
}

bench_clock bench_clock_start(void)
{
    bench_clock c;
    c.cpu = bench_cpu_ms();
    c.wall = bench_wall_ms();
    return c;
}

void bench_clock_stop(bench_clock start, double *wall_ms, double *cpu_ms)
{
    double wall = bench_wall_ms();
    double cpu = bench_cpu_ms();
    *wall_ms = wall - start.wall;
    *cpu_ms = cpu - start.cpu;
}

bool bench_samples_init(bench_samples *s, size_t n)
{
    memset(s, 0, sizeof *s);
    s->wall = calloc(n > 0 ? n : 1, sizeof *s->wall);
    s->cpu = calloc(n > 0 ? n : 1, sizeof *s->cpu);
    if (s->wall == NULL || s->cpu == NULL) {
        bench_samples_free(s);
        return false;
    }
    s->cap = n;
    return true;
}

void bench_samples_add(bench_samples *s, double wall_ms, double cpu_ms)
{
    if (s->count < s->cap) {
        s->wall[s->count] = wall_ms;
        s->cpu[s->count] = cpu_ms;
        s->count++;
    }
}

void bench_samples_free(bench_samples *s)
{
    free(s->wall);
    free(s->cpu);
    memset(s, 0, sizeof *s);
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

bench_stat bench_stat_of(const double *values, size_t n)
{
    bench_stat st = {0.0, 0.0, 0.0};
    double *v = n > 0 ? malloc(n * sizeof *v) : NULL;
    if (v == NULL) {
        return st;
    }
    memcpy(v, values, n * sizeof *v);
    qsort(v, n, sizeof *v, compare_doubles);
    st.min = v[0];
    st.max = v[n - 1];
    st.median = n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
    free(v);
    return st;
}

void bench_samples_summarise(const bench_samples *s, bench_run *run)
{
    run->frames = (int)s->count;
    run->wall = bench_stat_of(s->wall, s->count);
    run->cpu = bench_stat_of(s->cpu, s->count);
}
