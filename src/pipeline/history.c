/*
 * Pixel history (pipeline/history.h): the probes, and their report in the
 * notes' terms (T's z, the depth test that keeps the larger value, §3.2.4).
 */
#include "pipeline/history.h"

#include "pipeline/stages.h"

#include <stdlib.h>
#include <string.h>

rast_status rast_probes_init(rast_probes *ps, const rast_render_options *options, int width,
                             int height, rast_error *err)
{
    memset(ps, 0, sizeof *ps);
    if (options == NULL || options->history_count == 0) {
        return RAST_OK;
    }
    for (size_t i = 0; i < options->history_count; i++) {
        rast_pixel px = options->history[i];
        if (px.x < 0 || px.y < 0 || px.x >= width || px.y >= height) {
            return rast_error_set(err, RAST_EINVAL,
                                  "error: pixel (%d, %d) is outside the %dx%d image", px.x, px.y,
                                  width, height);
        }
    }
    ps->probe = calloc(options->history_count, sizeof *ps->probe);
    if (ps->probe == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the pixel history");
    }
    ps->count = options->history_count;
    for (size_t i = 0; i < ps->count; i++) {
        ps->probe[i].x = options->history[i].x;
        ps->probe[i].y = options->history[i].y;
    }
    return RAST_OK;
}

void rast_probes_free(rast_probes *ps)
{
    for (size_t i = 0; i < ps->count; i++) {
        free(ps->probe[i].events);
    }
    free(ps->probe);
    memset(ps, 0, sizeof *ps);
}

rast_probe *rast_probes_at(const rast_probes *ps, int x, int y)
{
    for (size_t i = 0; i < ps->count; i++) {
        if (ps->probe[i].x == x && ps->probe[i].y == y) {
            return &ps->probe[i]; /* the same pixel asked twice is reported once */
        }
    }
    return NULL;
}

bool rast_probes_in(const rast_probes *ps, int x0, int y0, int x1, int y1)
{
    for (size_t i = 0; i < ps->count; i++) {
        const rast_probe *p = &ps->probe[i];
        if (p->x >= x0 && p->x < x1 && p->y >= y0 && p->y < y1) {
            return true;
        }
    }
    return false;
}

void rast_probe_record(rast_probe *p, const rast_pixel_event *e)
{
    if (p->count == p->cap) {
        size_t cap = p->cap < 8 ? 8 : 2 * p->cap;
        rast_pixel_event *q = realloc(p->events, cap * sizeof *q);
        if (q == NULL) {
            p->truncated = true;
            return;
        }
        p->events = q;
        p->cap = cap;
    }
    p->events[p->count++] = *e;
}

static const char *primitive_word(rast_primitive kind)
{
    return kind == RAST_TRIANGLES ? "triangle" : kind == RAST_LINES ? "line" : "point";
}

static void print_object(FILE *out, const rast_scene *scene, const rast_pixel_event *e)
{
    const rast_object *obj = &scene->objects[e->object];
    fprintf(out, "object %u (%.16s", e->object, obj->kind);
    if (obj->loc.file != NULL) {
        fprintf(out, ", %s:%d:%d", obj->loc.file, obj->loc.line, obj->loc.col);
    }
    fprintf(out, "), %s %u\n", primitive_word(obj->mesh.primitive), e->primitive);
}

static void print_event(FILE *out, const rast_scene *scene, const rast_pixel_event *e, size_t n)
{
    char b[4][48];
    fprintf(out, "  %zu. ", n);
    print_object(out, scene, e);
    fprintf(out, "     depth   z = %s of ZR %s, rounded to %lu", rast_trace_number(e->z, b[0], 48),
            rast_trace_number(scene->viewport.zr, b[1], 48), (unsigned long)e->depth);
    if (e->depth_test) {
        fprintf(out, "; the buffer held %lu: %s\n", (unsigned long)e->stored,
                e->passed ? "passes (the larger value is nearer)" : "fails: nothing written");
    } else {
        fprintf(out, "; no depth test: passes, and the buffer keeps %lu\n",
                (unsigned long)e->stored);
    }
    if (!e->passed) {
        return;
    }
    fprintf(out, "     colour  (%s, %s, %s, ", rast_trace_number(e->colour[0], b[0], 48),
            rast_trace_number(e->colour[1], b[1], 48), rast_trace_number(e->colour[2], b[2], 48));
    fprintf(out, "%s) -> (%u, %u, %u, %u): written\n", rast_trace_number(e->colour[3], b[3], 48),
            e->rgba[0], e->rgba[1], e->rgba[2], e->rgba[3]);
}

void rast_probes_print(const rast_probes *ps, const rast_scene *scene, const rast_framebuffer *fb,
                       FILE *out)
{
    for (size_t i = 0; i < ps->count; i++) {
        const rast_probe *p = &ps->probe[i];
        if (rast_probes_at(ps, p->x, p->y) != p) {
            continue; /* asked again: already reported */
        }
        fprintf(out, "pixel (%d, %d): %zu primitive%s covered it, in draw order\n", p->x, p->y,
                p->count, p->count == 1 ? "" : "s");
        for (size_t k = 0; k < p->count; k++) {
            print_event(out, scene, &p->events[k], k + 1);
        }
        if (p->truncated) {
            fprintf(out, "  (more were not recorded: out of memory)\n");
        }
        size_t at = (size_t)p->y * (size_t)fb->width + (size_t)p->x;
        const uint8_t *c = fb->rgba + 4 * at;
        fprintf(out, "  final   colour (%u, %u, %u, %u), depth %lu%s\n", c[0], c[1], c[2], c[3],
                (unsigned long)fb->depth[at], p->count == 0 ? " (the background)" : "");
    }
}
