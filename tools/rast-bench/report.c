/* report.h: the numbers, in words and in JSON. */
#include "report.h"

#include "rast_run.h"

#include "image/json.h"

#include <string.h>

/* What rast-bench says about what it times, in both reports. */
static const char timed_text[] = "the rendering of one frame: parsing, allocation, mesh upload "
                                 "and PNG writing are outside the timed region";
static const char triangles_text[] =
    "triangles in the scene per frame (rast's triangles_in) / median frame time";
static const char pixels_text[] = "pixels written per frame by rast (rast's pixels_written, "
                                  "overdraw included) / median frame time";

static bool asked(const bench_report *r, bench_renderer which)
{
    const bench_options *o = r->options;
    switch (which) {
    case BENCH_RAST:
        return true;
    case BENCH_LLVMPIPE:
        return !o->no_osmesa;
    default:
        return o->softpipe;
    }
}

static double per_second(uint64_t count, double ms)
{
    return ms > 0.0 ? (double)count / (ms / 1000.0) : 0.0;
}

/* The block kernel rast ran (the same for every scene of one run). */
static const char *rast_kernel(const bench_report *r)
{
    for (size_t i = 0; i < r->scene_count; i++) {
        if (r->scenes[i].stats.simd != NULL) {
            return r->scenes[i].stats.simd;
        }
    }
    return "no";
}

/* ---- text ---- */

static void text_threads(FILE *f, const bench_report *r)
{
    const bench_options *o = r->options;
    int rt = bench_rast_threads(o->threads);
    fprintf(f,
            "rast      %d worker thread%s for the 64x64 tiles, setup and binning on the calling "
            "thread (a large mesh's shared with the workers), %s kernel\n",
            rt, rt == 1 ? "" : "s", rast_kernel(r));
    if (asked(r, BENCH_LLVMPIPE)) {
        const bench_driver *d = &r->drivers[BENCH_LLVMPIPE];
        int lp = d->used ? d->lp_num_threads : o->threads;
        if (lp == 0) {
            fprintf(f, "llvmpipe  LP_NUM_THREADS=0: everything on the calling thread\n");
        } else {
            fprintf(f,
                    "llvmpipe  LP_NUM_THREADS=%d: %d rasteriser thread%s; vertex work and "
                    "binning on the calling thread\n",
                    lp, lp, lp == 1 ? "" : "s");
        }
        if (d->used) {
            fprintf(f, "          %s; %s\n", d->renderer, d->version);
        }
    }
    if (asked(r, BENCH_SOFTPIPE)) {
        const bench_driver *d = &r->drivers[BENCH_SOFTPIPE];
        fprintf(f, "softpipe  1 thread (softpipe has none of its own), in a process of its own\n");
        if (d->used) {
            fprintf(f, "          %s; %s\n", d->renderer, d->version);
        }
    }
    if (asked(r, BENCH_LLVMPIPE)) {
        fprintf(f, "GL input  %s\n",
                o->client_arrays ? "the scene's arrays of doubles, every frame (as rast-osmesa)"
                                 : "meshes in buffer objects, filled once (floats)");
    }
}

static void text_picture(FILE *f, const bench_picture *p)
{
    if (!p->checked) {
        fprintf(f, "not compared");
        return;
    }
    fprintf(f,
            "%s rast's (%lld identical, %lld within 1, %lld shifted, %lld failing, max delta %d)",
            p->same ? "same as" : "DIFFERS from", (long long)p->identical, (long long)p->within,
            (long long)p->shifted, (long long)p->failing, p->max_delta);
}

static void text_run(FILE *f, const bench_scene *bs, bench_renderer which)
{
    const bench_run *run = &bs->runs[which];
    const char *name = bench_renderer_name(which);
    if (run->status != RAST_OK) {
        fprintf(f, "  %-9s failed: %s\n", name, run->message);
        return;
    }
    const bench_stat *w = &run->wall;
    double util = w->median > 0.0 ? run->cpu.median / w->median : 0.0;
    fprintf(f, "  %-9s %10.3f %10.3f %10.3f %8.2f %10.4g %10.4g  ", name, w->median, w->min, w->max,
            util, per_second(bs->stats.triangles_in, w->median) / 1e6,
            per_second(bs->stats.pixels_written, w->median) / 1e6);
    if (which == BENCH_RAST) {
        fprintf(f, "reference");
    } else {
        text_picture(f, &bs->pictures[which]);
    }
    fputc('\n', f);
}

static void text_ratio(FILE *f, const bench_scene *bs, bench_renderer which)
{
    const bench_run *ref = &bs->runs[BENCH_RAST], *run = &bs->runs[which];
    if (ref->status != RAST_OK || run->status != RAST_OK || !(ref->wall.median > 0.0)) {
        return;
    }
    double ratio = run->wall.median / ref->wall.median;
    fprintf(f, "  ratio %s/rast %.3f: rast is %.2fx %s\n", bench_renderer_name(which), ratio,
            ratio >= 1.0 ? ratio : 1.0 / ratio, ratio >= 1.0 ? "faster" : "slower");
}

static void text_scene(FILE *f, const bench_report *r, const bench_scene *bs)
{
    const rast_scene *sc = &bs->scene;
    uint64_t tris = bs->stats.triangles_in;
    fprintf(f, "\n%s  %dx%d: %llu triangle%s, %llu pixels written per frame\n", bs->path, sc->width,
            sc->height, (unsigned long long)tris, tris == 1 ? "" : "s",
            (unsigned long long)bs->stats.pixels_written);
    fprintf(f, "  %-9s %10s %10s %10s %8s %10s %10s  %s\n", "renderer", "median ms", "min ms",
            "max ms", "cpu/wall", "Mtri/s", "Mpix/s", "picture (first frame)");
    for (int k = 0; k < BENCH_RENDERER_COUNT; k++) {
        if (asked(r, (bench_renderer)k) && bs->runs[k].ran) {
            text_run(f, bs, (bench_renderer)k);
        }
    }
    for (int k = BENCH_LLVMPIPE; k < BENCH_RENDERER_COUNT; k++) {
        if (asked(r, (bench_renderer)k) && bs->runs[k].ran) {
            text_ratio(f, bs, (bench_renderer)k);
        }
    }
}

void bench_report_text(FILE *f, const bench_report *r)
{
    const bench_options *o = r->options;
    fprintf(f, "rast-bench %s: %d timed frame%s per renderer and scene, after %d warm-up\n",
            RAST_VERSION_STRING, o->frames, o->frames == 1 ? "" : "s", o->warmup);
    fprintf(f, "timed     %s\n", timed_text);
    fprintf(f, "machine   %d CPU%s (%s), %.1f GiB\n", r->machine.cpus,
            r->machine.cpus == 1 ? "" : "s", r->machine.cpu_model,
            (double)r->machine.memory_mib / 1024.0);
    text_threads(f, r);
    for (size_t i = 0; i < r->scene_count; i++) {
        text_scene(f, r, &r->scenes[i]);
    }
    fprintf(f, "\nMtri/s: %s\nMpix/s: %s\n", triangles_text, pixels_text);
}

/* ---- JSON ---- */

static void json_key_string(FILE *f, const char *key, const char *value, bool comma)
{
    rast_json_string(f, key);
    fputs(": ", f);
    rast_json_string(f, value);
    fputs(comma ? ", " : "", f);
}

static void json_threads(FILE *f, const bench_report *r)
{
    const bench_options *o = r->options;
    fprintf(f, "  \"renderers\": {\n    \"rast\": {\"threads\": %d, \"threads_requested\": %d, ",
            bench_rast_threads(o->threads), o->threads);
    json_key_string(f, "simd", rast_kernel(r), true);
    json_key_string(f, "note",
                    "worker threads rasterise 64x64 tiles; setup and binning on the calling "
                    "thread, a large mesh's in tasks shared with the workers",
                    false);
    fputc('}', f);
    for (int k = BENCH_LLVMPIPE; k < BENCH_RENDERER_COUNT; k++) {
        const bench_driver *d = &r->drivers[k];
        if (!asked(r, (bench_renderer)k)) {
            continue;
        }
        fprintf(f, ",\n    \"%s\": {", bench_renderer_name((bench_renderer)k));
        json_key_string(f, "gl_renderer", d->used ? d->renderer : "", true);
        json_key_string(f, "gl_version", d->used ? d->version : "", true);
        if (k == BENCH_LLVMPIPE) {
            fprintf(f, "\"lp_num_threads\": %d, ", d->used ? d->lp_num_threads : o->threads);
        } else {
            fprintf(f, "\"threads\": 1, ");
        }
        json_key_string(f, "gl_input", o->client_arrays ? "client arrays" : "buffer objects",
                        false);
        fputc('}', f);
    }
    fputs("\n  },\n", f);
}

static void json_run(FILE *f, const bench_scene *bs, bench_renderer which)
{
    const bench_run *run = &bs->runs[which];
    fprintf(f, "      \"%s\": {\"ok\": %s", bench_renderer_name(which),
            run->status == RAST_OK ? "true" : "false");
    if (run->status != RAST_OK) {
        fputs(", ", f);
        json_key_string(f, "error", run->message, false);
        fputc('}', f);
        return;
    }
    const bench_stat *w = &run->wall;
    fprintf(f,
            ", \"frames\": %d, \"median_ms\": %.6g, \"min_ms\": %.6g, \"max_ms\": %.6g, "
            "\"cpu_median_ms\": %.6g, \"triangles_per_s\": %.6g, \"pixels_per_s\": %.6g",
            run->frames, w->median, w->min, w->max, run->cpu.median,
            per_second(bs->stats.triangles_in, w->median),
            per_second(bs->stats.pixels_written, w->median));
    const bench_run *ref = &bs->runs[BENCH_RAST];
    if (which != BENCH_RAST && ref->status == RAST_OK && ref->wall.median > 0.0) {
        fprintf(f, ", \"ratio\": %.6g", w->median / ref->wall.median);
    }
    const bench_picture *p = &bs->pictures[which];
    if (which != BENCH_RAST && p->checked) {
        fprintf(f,
                ", \"picture\": {\"same\": %s, \"identical\": %lld, \"within_tolerance\": %lld, "
                "\"shift_accepted\": %lld, \"failing\": %lld, \"max_delta\": %d}",
                p->same ? "true" : "false", (long long)p->identical, (long long)p->within,
                (long long)p->shifted, (long long)p->failing, p->max_delta);
    }
    fputc('}', f);
}

static void json_scene(FILE *f, const bench_report *r, const bench_scene *bs)
{
    const rast_scene *sc = &bs->scene;
    fputs("    {", f);
    json_key_string(f, "scene", bs->path, true);
    fprintf(f,
            "\"width\": %d, \"height\": %d, \"triangles\": %llu, \"pixels_written\": %llu, "
            "\"pixels_per_frame\": %llu,\n",
            sc->width, sc->height, (unsigned long long)bs->stats.triangles_in,
            (unsigned long long)bs->stats.pixels_written,
            (unsigned long long)sc->width * (unsigned long long)sc->height);
    bool first = true;
    for (int k = 0; k < BENCH_RENDERER_COUNT; k++) {
        if (asked(r, (bench_renderer)k) && bs->runs[k].ran) {
            fputs(first ? "" : ",\n", f);
            json_run(f, bs, (bench_renderer)k);
            first = false;
        }
    }
    fputs("}", f);
}

void bench_report_json(FILE *f, const bench_report *r)
{
    const bench_options *o = r->options;
    fputs("{\n  ", f);
    json_key_string(f, "tool", "rast-bench", true);
    json_key_string(f, "version", RAST_VERSION_STRING, false);
    fprintf(f, ",\n  \"frames\": %d, \"warmup\": %d, \"threads\": %d,\n  ", o->frames, o->warmup,
            o->threads);
    json_key_string(f, "timed", timed_text, false);
    fputs(",\n  ", f);
    json_key_string(f, "triangles_per_s", triangles_text, true);
    json_key_string(f, "pixels_per_s", pixels_text, false);
    fprintf(f, ",\n  \"machine\": {\"cpus\": %d, ", r->machine.cpus);
    json_key_string(f, "cpu_model", r->machine.cpu_model, true);
    fprintf(f, "\"memory_mib\": %ld},\n", r->machine.memory_mib);
    json_threads(f, r);
    fputs("  \"scenes\": [\n", f);
    for (size_t i = 0; i < r->scene_count; i++) {
        json_scene(f, r, &r->scenes[i]);
        fputs(i + 1 < r->scene_count ? ",\n" : "\n", f);
    }
    fprintf(f, "  ],\n  \"ok\": %s\n}\n", bench_report_ok(r) ? "true" : "false");
}

bool bench_report_ok(const bench_report *r)
{
    for (size_t i = 0; i < r->scene_count; i++) {
        const bench_scene *bs = &r->scenes[i];
        for (int k = 0; k < BENCH_RENDERER_COUNT; k++) {
            if (asked(r, (bench_renderer)k) && bs->runs[k].status != RAST_OK) {
                return false;
            }
        }
        if (asked(r, BENCH_LLVMPIPE) && !bs->pictures[BENCH_LLVMPIPE].same) {
            return false;
        }
    }
    return true;
}
