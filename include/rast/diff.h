/*
 * rast/diff.h - comparing two images under a tolerance policy: the judge of
 * the image regression tests (the rast-diff command, docs/rast-diff.md).
 *
 * Every pixel is put in one class:
 *   identical         all four channels equal;
 *   within tolerance  every channel, alpha included, differs by at most t;
 *   shift-accepted    it differs by more than t, but lies on an edge in
 *                     either image, and matches (within t) some pixel at
 *                     most r away in the OTHER image, checked both ways:
 *                     the expected pixel against the actual neighbourhood
 *                     AND the actual pixel against the expected one;
 *   failing           anything else;
 *   masked            inside a mask rectangle: not compared at all.
 * "r away" is the square neighbourhood |dx| <= r, |dy| <= r. A pixel is ON
 * AN EDGE in an image when one of its eight neighbours in that image differs
 * from it by more than edge_threshold in some channel (default: t), so a
 * one-pixel move of that edge could change it by more than t.
 *
 * The comparison passes only when all of these hold together:
 *   - no pixel fails;
 *   - the shift-accepted pixels are within the budget (a count, or parts
 *     per million of the compared pixels);
 *   - no window x window square (sliding, at every position) holds more
 *     than window_max shift-accepted pixels: rounding scatters shifts, a
 *     moved edge lines them up (one per row or column it crosses);
 *   - not exactly one of the images is empty (every compared pixel equal to
 *     the first one, i.e. only background);
 *   - the sizes agree and at least one pixel is compared.
 *
 * Coordinates: everything here (masks, clusters, worst pixels, windows, the
 * class map) uses the PNG's orientation, origin at the TOP-LEFT pixel, x to
 * the right and y down, as image viewers and editors show it. (A rast_image
 * itself stores the bottom row first; the functions here do the flip.)
 *
 * All arithmetic is integer and deterministic; only MAE and PSNR are formed
 * in double from integer sums at the end.
 *
 * Example:
 *     rast_diff_policy policy;
 *     rast_diff_policy_default(&policy);
 *     rast_diff_result res;
 *     if (rast_diff_compare(&expected, &actual, &policy, &res, &err) != RAST_OK) { ... }
 *     if (!res.pass) rast_diff_write_summary(stderr, &res, &policy);
 *     rast_diff_result_free(&res);
 */
#ifndef RAST_DIFF_H
#define RAST_DIFF_H

#include "rast/image.h"
#include "rast/status.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* The classes, in the class map and in the counts. */
typedef enum rast_diff_class {
    RAST_DIFF_IDENTICAL = 0,
    RAST_DIFF_WITHIN,  /* within tolerance */
    RAST_DIFF_SHIFTED, /* shift-accepted */
    RAST_DIFF_FAILING,
    RAST_DIFF_MASKED,
    RAST_DIFF_CLASS_COUNT
} rast_diff_class;

/* Why a comparison failed: a bit set in rast_diff_result.reasons. */
enum {
    RAST_DIFF_FAIL_SIZE = 1 << 0,   /* the sizes differ: nothing else is compared */
    RAST_DIFF_FAIL_PIXELS = 1 << 1, /* at least one failing pixel */
    RAST_DIFF_FAIL_BUDGET = 1 << 2, /* too many shift-accepted pixels in all */
    RAST_DIFF_FAIL_WINDOW = 1 << 3, /* too many shift-accepted pixels in one window */
    RAST_DIFF_FAIL_EMPTY = 1 << 4,  /* one image empty, the other not */
    RAST_DIFF_FAIL_NOTHING = 1 << 5 /* the masks cover every pixel */
};

/* A rectangle in PNG coordinates (top-left origin). */
typedef struct rast_diff_rect {
    int x, y, w, h;
} rast_diff_rect;

/* The most mask rectangles a policy may hold. */
#define RAST_DIFF_MAX_MASKS 64

typedef struct rast_diff_policy {
    int tolerance;      /* t, in LSB, 0..255 (default 1) */
    int radius;         /* r, in pixels, 0..16 (default 1) */
    int edge_threshold; /* on an edge: a neighbour differs by more; -1 = t (default) */
    /* The budget: shift_budget_ppm parts per million of the compared pixels
     * when shift_budget_is_ratio, else shift_budget_count pixels. */
    bool shift_budget_is_ratio;
    int64_t shift_budget_count;
    int64_t shift_budget_ppm; /* default 1000 = 0.1 % */
    int window;               /* side of the sliding window, 1..64 (default 8) */
    int window_max;           /* K: most shift-accepted pixels in one window (default 4) */
    int mask_count;
    rast_diff_rect masks[RAST_DIFF_MAX_MASKS];
} rast_diff_policy;

/* The project's strict policy: t = 1, r = 1, edge threshold t, budget 0.1 %,
 * at most 4 shift-accepted pixels in any 8x8 window, no masks. */
void rast_diff_policy_default(rast_diff_policy *policy);
/* RAST_EINVAL with a message if a field is out of range. */
rast_status rast_diff_policy_check(const rast_diff_policy *policy, rast_error *err);
/* The edge threshold in force (edge_threshold, or t when it is -1). */
int rast_diff_policy_edge_threshold(const rast_diff_policy *policy);

/* A failing cluster: 8-connected failing pixels, with their bounding box. */
typedef struct rast_diff_cluster {
    int x, y, w, h;
    int64_t pixels;
} rast_diff_cluster;

/* One differing pixel and both its colours. */
typedef struct rast_diff_pixel {
    int x, y;
    int delta; /* the largest channel difference */
    rast_diff_class cls;
    uint8_t expected[4], actual[4];
} rast_diff_pixel;

#define RAST_DIFF_MAX_CLUSTERS 16 /* the largest ones are kept */
#define RAST_DIFF_MAX_WORST    10 /* the worst pixels kept */

typedef struct rast_diff_result {
    bool pass;
    unsigned reasons;                /* RAST_DIFF_FAIL_* bits; 0 when pass */
    int width, height;               /* of the expected image */
    int actual_width, actual_height; /* differ from the above on a size mismatch */
    int64_t counts[RAST_DIFF_CLASS_COUNT];
    int64_t compared;         /* pixels not masked */
    int64_t shift_budget;     /* the budget in pixels (rounded down for a ratio) */
    int max_delta;            /* largest channel difference over compared pixels */
    uint64_t sum_abs, sum_sq; /* over every channel of every compared pixel */
    double mae;               /* sum_abs / (4 compared) */
    double psnr;              /* 10 log10(255^2 / MSE) in dB; INFINITY when MSE = 0 */
    bool expected_empty, actual_empty;
    /* The window holding the most shift-accepted pixels (first in reading
     * order); w and h are the window clipped to the image. */
    rast_diff_rect worst_window;
    int64_t worst_window_count;
    int64_t cluster_total; /* how many failing clusters there are */
    int cluster_count;     /* how many are listed, the largest first */
    rast_diff_cluster clusters[RAST_DIFF_MAX_CLUSTERS];
    int worst_count; /* the largest deltas first; ties in reading order */
    rast_diff_pixel worst[RAST_DIFF_MAX_WORST];
    /* width * height classes (rast_diff_class), top row first; NULL on a
     * size mismatch. */
    uint8_t *classes;
} rast_diff_result;

/* Compare actual against expected under policy. A size mismatch is a result
 * (pass false, reasons RAST_DIFF_FAIL_SIZE), not an error; errors are a bad
 * policy, an empty image or no memory. Free the result with
 * rast_diff_result_free, also after an error. */
rast_status rast_diff_compare(const rast_image *expected, const rast_image *actual,
                              const rast_diff_policy *policy, rast_diff_result *out,
                              rast_error *err);
void rast_diff_result_free(rast_diff_result *result);

/* The class name used in reports: "identical", "within_tolerance",
 * "shift_accepted", "failing", "masked". */
const char *rast_diff_class_name(rast_diff_class cls);

/* The picture of a comparison, 3W x H: expected | differences | actual.
 * The middle panel is a faded grey copy of expected with within-tolerance
 * pixels tinted faint blue, shift-accepted yellow, failing red and masked
 * dark grey. The outer panels show the images over a grey checkerboard so
 * alpha shows. On a size mismatch every panel is as large as the larger
 * image, the middle one all red. */
rast_status rast_diff_image(const rast_image *expected, const rast_image *actual,
                            const rast_diff_result *result, rast_image *out, rast_error *err);

/* One line: the verdict, why, the counts, max delta, MAE and PSNR. */
void rast_diff_write_summary(FILE *f, const rast_diff_result *result,
                             const rast_diff_policy *policy);
/* The result as one JSON object (docs/rast-diff.md gives the schema). The
 * paths are only reported; either may be NULL. */
void rast_diff_write_json(FILE *f, const rast_diff_result *result, const rast_diff_policy *policy,
                          const char *expected_path, const char *actual_path);
/* The JSON object for two files with identical bytes, compared without
 * decoding. */
void rast_diff_write_json_identical_files(FILE *f, const char *expected_path,
                                          const char *actual_path);

#endif
