/*
 * Reports of a comparison: the one-line summary and the JSON object (see
 * rast/diff.h; docs/rast-diff.md gives the JSON schema). This is printing
 * code: it writes only to the FILE it is given.
 */
#include "rast/diff.h"

#include "image/json.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

typedef struct reason_name {
    unsigned bit;
    const char *name;
} reason_name;

static const reason_name REASONS[] = {
    {RAST_DIFF_FAIL_SIZE, "size_mismatch"},  {RAST_DIFF_FAIL_PIXELS, "failing_pixels"},
    {RAST_DIFF_FAIL_BUDGET, "shift_budget"}, {RAST_DIFF_FAIL_WINDOW, "shift_window"},
    {RAST_DIFF_FAIL_EMPTY, "empty_image"},   {RAST_DIFF_FAIL_NOTHING, "nothing_compared"},
};
#define REASON_COUNT (sizeof REASONS / sizeof REASONS[0])

/* ---- the summary line ------------------------------------------------------ */

static void write_reasons(FILE *f, unsigned reasons, const char *sep)
{
    const char *s = "";
    for (size_t i = 0; i < REASON_COUNT; i++) {
        if (reasons & REASONS[i].bit) {
            fprintf(f, "%s%s", s, REASONS[i].name);
            s = sep;
        }
    }
}

static void write_psnr(FILE *f, double psnr)
{
    if (isinf(psnr)) {
        fputs("inf", f);
    } else {
        fprintf(f, "%.2f", psnr);
    }
}

static void write_counts(FILE *f, const rast_diff_result *r, const rast_diff_policy *p)
{
    const int64_t *n = r->counts;
    fprintf(f,
            " %dx%d: identical %lld, within_tolerance %lld, shift_accepted %lld (budget %lld,"
            " window max %lld of %d), ",
            r->width, r->height, (long long)n[RAST_DIFF_IDENTICAL], (long long)n[RAST_DIFF_WITHIN],
            (long long)n[RAST_DIFF_SHIFTED], (long long)r->shift_budget,
            (long long)r->worst_window_count, p->window_max);
    if (p->antialiasing || n[RAST_DIFF_ANTIALIASED] > 0) {
        fprintf(f, "antialiased %lld, ", (long long)n[RAST_DIFF_ANTIALIASED]);
    }
    fprintf(f, "failing %lld in %lld clusters, masked %lld", (long long)n[RAST_DIFF_FAILING],
            (long long)r->cluster_total, (long long)n[RAST_DIFF_MASKED]);
}

void rast_diff_write_summary(FILE *f, const rast_diff_result *r, const rast_diff_policy *p)
{
    fputs(r->pass ? "PASS" : "FAIL", f);
    if (!r->pass) {
        fputs(" (", f);
        write_reasons(f, r->reasons, ", ");
        fputs(")", f);
    }
    if (r->reasons & RAST_DIFF_FAIL_SIZE) {
        fprintf(f, " expected %dx%d, actual %dx%d\n", r->width, r->height, r->actual_width,
                r->actual_height);
        return;
    }
    write_counts(f, r, p);
    fprintf(f, "; %d-bit samples: max delta %d of %d, MAE %.4f, PSNR ", r->bits, r->max_delta,
            r->max_value, r->mae);
    write_psnr(f, r->psnr);
    fputs(" dB", f);
    if (r->expected_bits != r->actual_bits) {
        fprintf(f, " (the %d-bit image rounded to %d bits)",
                r->expected_bits > r->actual_bits ? r->expected_bits : r->actual_bits, r->bits);
    }
    if (r->expected_empty != r->actual_empty) {
        fputs(r->expected_empty ? "; expected is empty" : "; actual is empty", f);
    }
    fputc('\n', f);
}

/* ---- JSON ---------------------------------------------------------------------- */

static void json_rgba(FILE *f, const uint16_t *c)
{
    fprintf(f, "[%u, %u, %u, %u]", c[0], c[1], c[2], c[3]);
}

static const char *json_bool(bool b)
{
    return b ? "true" : "false";
}

/* A fraction of 10^9 parts as a decimal without trailing zeros (0.003). */
static void json_fraction(FILE *f, int64_t ppb)
{
    char digits[16];
    snprintf(digits, sizeof digits, "%09lld", (long long)(ppb % RAST_DIFF_PPB));
    size_t n = strlen(digits);
    while (n > 1 && digits[n - 1] == '0') {
        digits[--n] = '\0';
    }
    fprintf(f, "%lld.%s", (long long)(ppb / RAST_DIFF_PPB), digits);
}

static void json_rect(FILE *f, const rast_diff_rect *m)
{
    fprintf(f, "{\"x\": %d, \"y\": %d, \"w\": %d, \"h\": %d}", m->x, m->y, m->w, m->h);
}

/* The policy as applied: t and E in LSB of the compared depth. */
static void json_policy(FILE *f, const rast_diff_policy *p, const rast_diff_result *r)
{
    fprintf(f, "  \"policy\": {\"tolerance\": %d, \"tolerance_float\": ", r->tolerance);
    if (p->tolerance_is_fraction) {
        json_fraction(f, p->tolerance_ppb);
    } else {
        fputs("null", f);
    }
    fprintf(f, ", \"radius\": %d, \"edge_threshold\": %d, ", p->radius, r->edge_threshold);
    if (p->shift_budget_is_ratio) {
        fprintf(f, "\"shift_budget\": {\"percent\": %lld.%04lld}, ",
                (long long)(p->shift_budget_ppm / 10000), (long long)(p->shift_budget_ppm % 10000));
    } else {
        fprintf(f, "\"shift_budget\": {\"pixels\": %lld}, ", (long long)p->shift_budget_count);
    }
    fprintf(f,
            "\"shift_window\": %d, \"shift_window_max\": %d, \"fail_empty\": %s, "
            "\"antialiasing\": %s, \"allow_depth_mismatch\": %s, \"masks\": [",
            p->window, p->window_max, json_bool(p->fail_empty), json_bool(p->antialiasing),
            json_bool(p->allow_depth_mismatch));
    for (int i = 0; i < p->mask_count; i++) {
        const rast_diff_rect *m = &p->masks[i];
        fprintf(f, "%s{\"x\": %d, \"y\": %d, \"w\": %d, \"h\": %d, \"coords\": \"%s\"}",
                i ? ", " : "", m->x, m->y, m->w, m->h,
                p->mask_coords[i] == RAST_DIFF_WINDOW_COORDS ? "window" : "image");
    }
    fputs("]", f);
    if (p->mask_outside) {
        fprintf(f,
                ", \"mask_outside_ellipse\": {\"x\": %.17g, \"y\": %.17g, \"rx\": %.17g, "
                "\"ry\": %.17g, \"coords\": \"window\"}",
                p->inside.cx, p->inside.cy, p->inside.rx, p->inside.ry);
    }
    fputs("},\n", f);
}

static void json_files(FILE *f, const char *ep, const char *ap, const rast_diff_result *r)
{
    fputs("  \"expected\": {\"path\": ", f);
    rast_json_string(f, ep);
    if (r != NULL) {
        fprintf(f, ", \"width\": %d, \"height\": %d, \"bit_depth\": %d", r->width, r->height,
                r->expected_bits);
    }
    fputs("},\n  \"actual\": {\"path\": ", f);
    rast_json_string(f, ap);
    if (r != NULL) {
        fprintf(f, ", \"width\": %d, \"height\": %d, \"bit_depth\": %d", r->actual_width,
                r->actual_height, r->actual_bits);
    }
    fputs("},\n", f);
    if (r != NULL) {
        fprintf(f, "  \"bit_depth\": %d,\n  \"max_value\": %d,\n", r->bits, r->max_value);
    }
}

static void json_counts(FILE *f, const rast_diff_result *r)
{
    fputs("  \"counts\": {", f);
    for (int k = 0; k < RAST_DIFF_CLASS_COUNT; k++) {
        fprintf(f, "\"%s\": %lld, ", rast_diff_class_name((rast_diff_class)k),
                (long long)r->counts[k]);
    }
    fprintf(f, "\"compared\": %lld},\n", (long long)r->compared);
    fprintf(f, "  \"shift_budget_pixels\": %lld,\n", (long long)r->shift_budget);
    fprintf(f, "  \"max_delta\": %d,\n  \"mae\": %.6f,\n  \"psnr_db\": ", r->max_delta, r->mae);
    if (isinf(r->psnr)) {
        fputs("null", f);
    } else {
        fprintf(f, "%.6f", r->psnr);
    }
    fprintf(f, ",\n  \"empty\": {\"expected\": %s, \"actual\": %s},\n",
            json_bool(r->expected_empty), json_bool(r->actual_empty));
    fputs("  \"worst_window\": ", f);
    json_rect(f, &r->worst_window);
    fprintf(f, ",\n  \"worst_window_shift_accepted\": %lld,\n", (long long)r->worst_window_count);
}

static void json_regions(FILE *f, const rast_diff_result *r)
{
    fprintf(f, "  \"failing_clusters\": {\"total\": %lld, \"listed\": [",
            (long long)r->cluster_total);
    for (int i = 0; i < r->cluster_count; i++) {
        const rast_diff_cluster *k = &r->clusters[i];
        fprintf(f, "%s\n    {\"x\": %d, \"y\": %d, \"w\": %d, \"h\": %d, \"pixels\": %lld}",
                i ? "," : "", k->x, k->y, k->w, k->h, (long long)k->pixels);
    }
    fputs(r->cluster_count ? "\n  ]},\n" : "]},\n", f);
    fputs("  \"worst_pixels\": [", f);
    for (int i = 0; i < r->worst_count; i++) {
        const rast_diff_pixel *w = &r->worst[i];
        fprintf(f,
                "%s\n    {\"x\": %d, \"y\": %d, \"delta\": %d, \"class\": \"%s\", \"expected\": ",
                i ? "," : "", w->x, w->y, w->delta, rast_diff_class_name(w->cls));
        json_rgba(f, w->expected);
        fputs(", \"actual\": ", f);
        json_rgba(f, w->actual);
        fputc('}', f);
    }
    fputs(r->worst_count ? "\n  ]\n" : "]\n", f);
}

static void json_head(FILE *f, bool pass, unsigned reasons, bool identical_files)
{
    int code = pass ? 0 : (reasons & RAST_DIFF_FAIL_SIZE) ? 3 : 1;
    fprintf(f, "{\n  \"verdict\": \"%s\",\n  \"exit_code\": %d,\n  \"reasons\": [",
            pass ? "PASS" : "FAIL", code);
    const char *s = "";
    for (size_t i = 0; i < REASON_COUNT; i++) {
        if (reasons & REASONS[i].bit) {
            fprintf(f, "%s\"%s\"", s, REASONS[i].name);
            s = ", ";
        }
    }
    fprintf(f, "],\n  \"identical_files\": %s,\n", identical_files ? "true" : "false");
}

void rast_diff_write_json(FILE *f, const rast_diff_result *r, const rast_diff_policy *p,
                          const char *expected_path, const char *actual_path)
{
    json_head(f, r->pass, r->reasons, false);
    json_files(f, expected_path, actual_path, r);
    json_policy(f, p, r);
    if (r->reasons & RAST_DIFF_FAIL_SIZE) {
        /* Nothing was compared. */
        fputs("  \"counts\": null\n}\n", f);
        return;
    }
    json_counts(f, r);
    json_regions(f, r);
    fputs("}\n", f);
}

void rast_diff_write_json_identical_files(FILE *f, const char *expected_path,
                                          const char *actual_path)
{
    json_head(f, true, 0, true);
    json_files(f, expected_path, actual_path, NULL);
    fputs("  \"policy\": null\n}\n", f);
}
