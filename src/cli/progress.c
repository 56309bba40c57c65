/* Progress for long renders: on stderr, only on a terminal, only after 1 s. */
#include "cli.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

double cli_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1e6;
}

void progress_begin(progress *p, bool allowed)
{
    p->enabled = allowed && isatty(STDERR_FILENO);
    p->shown = false;
    p->start_ms = cli_now_ms();
}

void progress_update(void *context, size_t done, size_t total)
{
    progress *p = context;
    if (!p->enabled || total == 0 || cli_now_ms() - p->start_ms < 1000.0) {
        return;
    }
    p->shown = true;
    fprintf(stderr, "\rrast: rendering %zu/%zu objects (%3.0f%%)", done, total,
            100.0 * (double)done / (double)total);
    fflush(stderr);
}

void progress_end(progress *p)
{
    if (p->shown) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
    }
}
