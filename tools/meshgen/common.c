/* What the generators share (meshgen.h). */
#include "meshgen.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void mg_rng_seed(mg_rng *r, uint64_t seed)
{
    r->state = seed;
}

uint64_t mg_rng_next(mg_rng *r)
{
    uint64_t z = (r->state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

double mg_rng_unit(mg_rng *r)
{
    return (double)(mg_rng_next(r) >> 11) * 0x1p-53;
}

double mg_rng_range(mg_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * mg_rng_unit(r);
}

long mg_rng_below(mg_rng *r, long n)
{
    return (long)(mg_rng_next(r) % (uint64_t)n);
}

long *mg_permutation(mg_rng *r, long n)
{
    long *p = malloc((size_t)n * sizeof *p);
    if (p == NULL) {
        return NULL;
    }
    for (long i = 0; i < n; i++) {
        p[i] = i;
    }
    for (long i = n - 1; i > 0; i--) {
        long j = mg_rng_below(r, i + 1), t = p[i];
        p[i] = p[j];
        p[j] = t;
    }
    return p;
}

long *mg_scatter_begin(mg_rng *r, const mg_scatter *s)
{
    if (2.0 * s->margin >= (double)(s->width < s->height ? s->width : s->height)) {
        mg_fail("%s of %g pixels do not fit in %ld x %ld", s->what, s->size, s->width, s->height);
        return NULL;
    }
    mg_rng_seed(r, s->seed);
    long *level = mg_permutation(r, s->count);
    if (level == NULL) {
        mg_fail("out of memory for %ld depth levels", s->count);
    }
    return level;
}

const char *mg_palette_colour(mg_rng *r)
{
    static const char *const palette[7] = {"1 0 0", "0 1 0", "0 0 1", "1 1 0",
                                           "1 0 1", "0 1 1", "1 1 1"};
    return palette[mg_rng_below(r, 7)];
}

double mg_tie_distance(double window)
{
    /* In units of 1/512 the ties are the odd integers. */
    double u = window * 512.0;
    double tie = 2.0 * floor(u / 2.0) + 1.0;
    return fabs(u - tie) / 512.0;
}

int mg_vfail(int status, const char *fmt, va_list ap)
{
    fputs("meshgen: error: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    return status;
}

int mg_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int status = mg_vfail(1, fmt, ap);
    va_end(ap);
    return status;
}

int mg_finish_output(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        return mg_fail("cannot write the output: %s", strerror(errno));
    }
    return 0;
}
