/* machine.h: read from /proc, which every Linux has; "unknown" elsewhere. */
#include "machine.h"

#include <stdio.h>
#include <string.h>

/* The text after "key<spaces>:<spaces>" when line starts with key. */
static const char *field(const char *line, const char *key)
{
    size_t n = strlen(key);
    if (strncmp(line, key, n) != 0) {
        return NULL;
    }
    const char *p = line + n;
    while (*p == ' ' || *p == '\t') {
        p++;
    }
    if (*p != ':') {
        return NULL;
    }
    p++;
    while (*p == ' ' || *p == '\t') {
        p++;
    }
    return p;
}

static void read_cpuinfo(bench_machine *m)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f == NULL) {
        return;
    }
    char line[512];
    while (fgets(line, sizeof line, f) != NULL) {
        line[strcspn(line, "\n")] = '\0';
        const char *model = field(line, "model name");
        if (field(line, "processor") != NULL) {
            m->cpus++;
        } else if (model != NULL && strcmp(m->cpu_model, "unknown") == 0) {
            snprintf(m->cpu_model, sizeof m->cpu_model, "%s", model);
        }
    }
    fclose(f);
}

static void read_meminfo(bench_machine *m)
{
    FILE *f = fopen("/proc/meminfo", "r");
    if (f == NULL) {
        return;
    }
    char line[256];
    while (fgets(line, sizeof line, f) != NULL) {
        const char *v = field(line, "MemTotal");
        long kib = 0;
        if (v != NULL && sscanf(v, "%ld", &kib) == 1) {
            m->memory_mib = kib / 1024;
            break;
        }
    }
    fclose(f);
}

void bench_machine_read(bench_machine *m)
{
    memset(m, 0, sizeof *m);
    snprintf(m->cpu_model, sizeof m->cpu_model, "unknown");
    read_cpuinfo(m);
    read_meminfo(m);
}
