/*
 * rast/diff.h - comparing two images under a tolerance policy: the judge of
 * the image regression tests (the rast-diff command, docs/rast-diff.md).
 *
 * Images are compared at their own precision: two 16-bit images sample by
 * sample at 16 bits (0..65535), two 8-bit ones at 8 bits. Tolerances,
 * thresholds and every delta reported are in those units (LSB of that
 * depth). An 8-bit image against a 16-bit one is an error unless the policy
 * allows it; then the 16-bit one is rounded to 8 bits first.
 *
 * Every pixel is put in one class:
 *   identical         all four channels equal;
 *   within tolerance  every channel, alpha included, differs by at most t;
 *   antialiased       (only when the policy asks for it) it differs by more
 *                     than t, and is an anti-aliased pixel in either image,
 *                     detected as rast_diff_compare16 describes below;
 *   shift-accepted    it differs by more than t, but lies on an edge in
 *                     either image, and matches (within t) some pixel at
 *                     most r away in the OTHER image, checked both ways:
 *                     the expected pixel against the actual neighbourhood
 *                     AND the actual pixel against the expected one;
 *   failing           anything else;
 *   masked            inside a mask rectangle, or outside the ellipse of
 *                     mask_outside: not compared at all.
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
 *   - with fail_empty only: not exactly one of the images is empty (every
 *     compared pixel equal to the first one, i.e. only background);
 *   - the sizes agree and at least one pixel is compared.
 * Anti-aliased pixels count against neither the budget nor the window.
 *
 * Coordinates: everything here (clusters, worst pixels, windows, the class
 * map, masks given in RAST_DIFF_IMAGE_COORDS) uses the PNG's orientation,
 * IMAGE COORDINATES: origin at the TOP-LEFT pixel, x to the right and y
 * down, as image viewers and editors show it. A mask may instead be given
 * in RAST_DIFF_WINDOW_COORDS, rast's window coordinates: origin at the
 * BOTTOM-LEFT pixel, y up, as rast's --trace prints pixels; window row y is
 * image row H - 1 - y. (A rast_image itself stores the bottom row first;
 * the functions here do the flip.)
 *
 * All arithmetic is integer and deterministic; only MAE and PSNR are formed
 * in double from integer sums at the end.
 *
 * Example:
 *     rast_diff_policy policy;
 *     rast_diff_policy_default(&policy);
 *     rast_diff_result res;
 *     if (rast_diff_compare16(&expected, &actual, &policy, &res, &err) != RAST_OK) { ... }
 *     if (!res.pass) rast_diff_write_summary(stderr, &res, &policy);
 *     rast_diff_result_free(&res);
 */
#ifndef RAST_DIFF_H
#define RAST_DIFF_H

#include "rast/image.h"
#include "rast/status.h"
#include "rast/viewing2d.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* Exported by a shared librast (README, "Using rast from another project"). */
#pragma GCC visibility push(default)

/* The classes, in the class map and in the counts. */
typedef enum rast_diff_class {
    RAST_DIFF_IDENTICAL = 0,
    RAST_DIFF_WITHIN,      /* within tolerance */
    RAST_DIFF_SHIFTED,     /* shift-accepted */
    RAST_DIFF_ANTIALIASED, /* accepted as an anti-aliased pixel (policy.antialiasing) */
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
    RAST_DIFF_FAIL_EMPTY = 1 << 4,  /* one image empty, the other not (fail_empty) */
    RAST_DIFF_FAIL_NOTHING = 1 << 5 /* the masks cover every pixel */
};

/* A rectangle; in image coordinates (top-left origin, y down) unless said
 * otherwise. */
typedef struct rast_diff_rect {
    int x, y, w, h;
} rast_diff_rect;

/* Which coordinates a mask is given in (see the top of this header). */
typedef enum rast_diff_coords {
    RAST_DIFF_IMAGE_COORDS = 0, /* top-left origin, y down, as the PNG */
    RAST_DIFF_WINDOW_COORDS     /* bottom-left origin, y up, as rast's window */
} rast_diff_coords;

/* The most mask rectangles a policy may hold. */
#define RAST_DIFF_MAX_MASKS 64

/* The largest tolerance fraction, in parts per 10^9 of full scale: 1. */
#define RAST_DIFF_PPB 1000000000

typedef struct rast_diff_policy {
    /* t, in LSB of the images' depth, 0..65535 and at most its largest
     * sample (default 1); or, when tolerance_is_fraction, the fraction
     * tolerance_ppb / 10^9 of full scale: t = floor(ppb * max / 10^9), with
     * max 255 or 65535. */
    int tolerance;
    bool tolerance_is_fraction;
    int64_t tolerance_ppb;
    int radius;         /* r, in pixels, 0..16 (default 1) */
    int edge_threshold; /* on an edge: a neighbour differs by more, in LSB; -1 = t (default) */
    /* The budget: shift_budget_ppm parts per million of the compared pixels
     * when shift_budget_is_ratio, else shift_budget_count pixels. */
    bool shift_budget_is_ratio;
    int64_t shift_budget_count;
    int64_t shift_budget_ppm;  /* default 1000 = 0.1 % */
    int window;                /* side of the sliding window, 1..64 (default 8) */
    int window_max;            /* K: most shift-accepted pixels in one window (default 4) */
    bool fail_empty;           /* fail when exactly one image is empty (default off) */
    bool antialiasing;         /* accept anti-aliased pixels (default off) */
    bool allow_depth_mismatch; /* 8-bit against 16-bit: compare at 8 bits (default: error) */
    int mask_count;
    rast_diff_rect masks[RAST_DIFF_MAX_MASKS];
    rast_diff_coords mask_coords[RAST_DIFF_MAX_MASKS]; /* zero: image coordinates */
    /* When mask_outside is set, also every pixel whose centre lies outside
     * the ellipse `inside`, in WINDOW coordinates (pixel (x, y) has its
     * centre at (x + 1/2, y + 1/2)), by rast_ellipse2_contains: the test
     * rast's circular 2D window applies to its own picture (rast/window2d.h). */
    bool mask_outside;
    rast_ellipse2 inside;
} rast_diff_policy;

/* The project's strict policy: t = 1, r = 1, edge threshold t, budget 0.1 %,
 * at most 4 shift-accepted pixels in any 8x8 window, no empty-image rule,
 * no anti-aliasing, depths must agree, no masks. */
void rast_diff_policy_default(rast_diff_policy *policy);
/* RAST_EINVAL with a message if a field is out of range. */
rast_status rast_diff_policy_check(const rast_diff_policy *policy, rast_error *err);
/* The edge threshold in force for an absolute tolerance (edge_threshold,
 * or tolerance when it is -1). rast_diff_result says what was used. */
int rast_diff_policy_edge_threshold(const rast_diff_policy *policy);
/* Add a mask in the given coordinates; RAST_ELIMIT when there are
 * RAST_DIFF_MAX_MASKS already. */
rast_status rast_diff_policy_add_mask(rast_diff_policy *policy, rast_diff_rect rect,
                                      rast_diff_coords coords, rast_error *err);

/* A failing cluster: 8-connected failing pixels, with their bounding box. */
typedef struct rast_diff_cluster {
    int x, y, w, h;
    int64_t pixels;
} rast_diff_cluster;

/* One differing pixel and both its colours, in the compared depth's units. */
typedef struct rast_diff_pixel {
    int x, y;
    int delta; /* the largest channel difference */
    rast_diff_class cls;
    uint16_t expected[4], actual[4];
} rast_diff_pixel;

#define RAST_DIFF_MAX_CLUSTERS 16 /* the largest ones are kept */
#define RAST_DIFF_MAX_WORST    10 /* the worst pixels kept */

typedef struct rast_diff_result {
    bool pass;
    unsigned reasons;                /* RAST_DIFF_FAIL_* bits; 0 when pass */
    int width, height;               /* of the expected image */
    int actual_width, actual_height; /* differ from the above on a size mismatch */
    int expected_bits, actual_bits;  /* the images' depths: 8 or 16 */
    int bits;                        /* the depth compared at (the lower of the two) */
    int max_value;                   /* its largest sample: 255 or 65535 */
    int tolerance, edge_threshold;   /* t and E in force, in LSB of that depth */
    int64_t counts[RAST_DIFF_CLASS_COUNT];
    int64_t compared;         /* pixels not masked */
    int64_t shift_budget;     /* the budget in pixels (rounded down for a ratio) */
    int max_delta;            /* largest channel difference over compared pixels */
    uint64_t sum_abs, sum_sq; /* over every channel of every compared pixel */
    double mae;               /* sum_abs / (4 compared) */
    double psnr;              /* 10 log10(max_value^2 / MSE) in dB; INFINITY when MSE = 0 */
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

/* Compare actual against expected under policy, at the images' precision.
 * A size mismatch is a result (pass false, reasons RAST_DIFF_FAIL_SIZE),
 * not an error; errors are a bad policy (also a tolerance or threshold
 * beyond the depth's largest sample), an empty image, images of different
 * depths without allow_depth_mismatch, or no memory. Free the result with
 * rast_diff_result_free, also after an error.
 *
 * Anti-aliased pixels (policy.antialiasing), after the detector of
 * V. Vysniauskas, "Anti-aliased pixel and intensity slope detector" (2009):
 * a pixel is anti-aliased in an image when at most 2 of its 8 neighbours
 * equal it (all four channels), some neighbour is darker and some brighter
 * (brightness: BT.601 luma of the colour over white), and the darkest and
 * the brightest neighbour (the first in reading order on a tie) each have
 * more than 2 equal neighbours in both images: it sits on a ramp between
 * two flat areas. Neighbours outside the image or masked do not count. */
rast_status rast_diff_compare16(const rast_image16 *expected, const rast_image16 *actual,
                                const rast_diff_policy *policy, rast_diff_result *out,
                                rast_error *err);
/* The same for two 8-bit images. */
rast_status rast_diff_compare(const rast_image *expected, const rast_image *actual,
                              const rast_diff_policy *policy, rast_diff_result *out,
                              rast_error *err);
void rast_diff_result_free(rast_diff_result *result);

/* The class name used in reports: "identical", "within_tolerance",
 * "shift_accepted", "antialiased", "failing", "masked". */
const char *rast_diff_class_name(rast_diff_class cls);

/* The picture of a comparison, 3W x H: expected | differences | actual.
 * It takes 8-bit images: give 16-bit ones as rast_image16_to_image copies
 * (the classes stay those of the comparison at 16 bits).
 * The middle panel is a faded grey copy of expected with within-tolerance
 * pixels tinted faint blue, shift-accepted yellow, anti-aliased green,
 * failing red and masked dark grey. The outer panels show the images over a grey checkerboard so
 * alpha shows. On a size mismatch every panel is as large as the larger
 * image, the middle one all red. */
rast_status rast_diff_image(const rast_image *expected, const rast_image *actual,
                            const rast_diff_result *result, rast_image *out, rast_error *err);

/* One line: the verdict, why, the counts, then the compared depth and max
 * delta (in its units), MAE and PSNR. */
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

#pragma GCC visibility pop

#endif
