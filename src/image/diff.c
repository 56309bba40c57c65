/*
 * Image comparison: the classification of every pixel and the limits that
 * decide the verdict (see rast/diff.h for the rules).
 *
 * The work is done in image coordinates (top row first) so that what the
 * report says matches what an image viewer shows, on samples of the
 * images' own depth.
 */
#include "image/diff_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- pixels ------------------------------------------------------------------ */

static int abs_diff(uint16_t p, uint16_t q)
{
    return p > q ? p - q : q - p;
}

/* The largest channel difference, alpha included. */
static int channel_delta(const uint16_t *p, const uint16_t *q)
{
    int d = 0;
    for (int k = 0; k < 4; k++) {
        int dk = abs_diff(p[k], q[k]);
        d = dk > d ? dk : d;
    }
    return d;
}

/* A mask as an image rectangle [x0, x1) x [y0, y1), clipped to the image,
 * in 64 bits (x + w may overflow an int). Window row y is image row
 * h - 1 - y, so the window rectangle's rows y..y+h-1 are image rows
 * H - y - h .. H - 1 - y. */
static void mask_bounds(const diff_ctx *c, const rast_diff_rect *m, rast_diff_coords coords,
                        int64_t b[4])
{
    int64_t x0 = m->x, y0 = m->y;
    if (coords == RAST_DIFF_WINDOW_COORDS) {
        y0 = (int64_t)c->h - m->y - m->h;
    }
    int64_t x1 = x0 + m->w, y1 = y0 + m->h;
    b[0] = x0 < 0 ? 0 : x0;
    b[1] = y0 < 0 ? 0 : y0;
    b[2] = x1 > c->w ? c->w : x1;
    b[3] = y1 > c->h ? c->h : y1;
}

/* Image row y is window row h - 1 - y. */
static void mark_outside(diff_ctx *c, rast_ellipse2 inside)
{
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            rast_vec2 centre = rast_vec2_make(x + 0.5, (c->h - 1 - y) + 0.5);
            if (!rast_ellipse2_contains(inside, centre)) {
                c->cls[diff_index(c, x, y)] = RAST_DIFF_MASKED;
            }
        }
    }
}

static void mark_masks(diff_ctx *c, const rast_diff_policy *p)
{
    if (p->mask_outside) {
        mark_outside(c, p->inside);
    }
    for (int i = 0; i < p->mask_count; i++) {
        int64_t b[4];
        mask_bounds(c, &p->masks[i], p->mask_coords[i], b);
        for (int64_t y = b[1]; y < b[3]; y++) {
            for (int64_t x = b[0]; x < b[2]; x++) {
                c->cls[diff_index(c, (int)x, (int)y)] = RAST_DIFF_MASKED;
            }
        }
    }
}

/* edge[i] = 1 where some unmasked 8-neighbour differs by more than thr. */
static void find_edges(const diff_ctx *c, const rast_image16 *img, uint8_t *edge)
{
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            if (!diff_compared(c, x, y)) {
                continue;
            }
            const uint16_t *p = diff_pixel(img, x, y);
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; dy++) {
                for (int dx = -1; dx <= 1 && !found; dx++) {
                    int qx = x + dx, qy = y + dy;
                    found = diff_compared(c, qx, qy) &&
                            channel_delta(p, diff_pixel(img, qx, qy)) > c->thr;
                }
            }
            edge[diff_index(c, x, y)] = found ? 1 : 0;
        }
    }
}

/* Does some unmasked pixel of `other` within radius r of (x, y) match
 * colour within t? */
static bool matches_nearby(const diff_ctx *c, const uint16_t *colour, const rast_image16 *other,
                           int x, int y)
{
    for (int qy = y - c->r; qy <= y + c->r; qy++) {
        for (int qx = x - c->r; qx <= x + c->r; qx++) {
            if (diff_compared(c, qx, qy) &&
                channel_delta(colour, diff_pixel(other, qx, qy)) <= c->t) {
                return true;
            }
        }
    }
    return false;
}

/* Anti-aliased pixels are tried before shifts, so that they never count
 * against the shift limits. */
static rast_diff_class classify(const diff_ctx *c, int x, int y, int delta)
{
    if (delta == 0) {
        return RAST_DIFF_IDENTICAL;
    }
    if (delta <= c->t) {
        return RAST_DIFF_WITHIN;
    }
    if (c->antialiasing &&
        (rast_diff_antialiased_(c, c->e, x, y) || rast_diff_antialiased_(c, c->a, x, y))) {
        return RAST_DIFF_ANTIALIASED;
    }
    size_t i = diff_index(c, x, y);
    if (!c->edge_e[i] && !c->edge_a[i]) {
        return RAST_DIFF_FAILING;
    }
    const uint16_t *pe = diff_pixel(c->e, x, y), *pa = diff_pixel(c->a, x, y);
    if (matches_nearby(c, pe, c->a, x, y) && matches_nearby(c, pa, c->e, x, y)) {
        return RAST_DIFF_SHIFTED;
    }
    return RAST_DIFF_FAILING;
}

/* ---- statistics ----------------------------------------------------------------- */

/* Keep the worst pixels: largest delta first, ties in reading order (the
 * pixels arrive in reading order, so a tie goes after those already kept). */
static void keep_worst(rast_diff_result *res, const diff_ctx *c, int x, int y, int delta,
                       rast_diff_class cls)
{
    int n = res->worst_count;
    if (n == RAST_DIFF_MAX_WORST && res->worst[n - 1].delta >= delta) {
        return;
    }
    int at = n < RAST_DIFF_MAX_WORST ? n : n - 1;
    while (at > 0 && res->worst[at - 1].delta < delta) {
        res->worst[at] = res->worst[at - 1];
        at--;
    }
    rast_diff_pixel *w = &res->worst[at];
    w->x = x;
    w->y = y;
    w->delta = delta;
    w->cls = cls;
    memcpy(w->expected, diff_pixel(c->e, x, y), sizeof w->expected);
    memcpy(w->actual, diff_pixel(c->a, x, y), sizeof w->actual);
    if (n < RAST_DIFF_MAX_WORST) {
        res->worst_count = n + 1;
    }
}

/* Each term is below 2^32 and there are at most 2^30 of them, so the sums
 * stay below 2^62. */
static void add_error_sums(rast_diff_result *res, const uint16_t *pe, const uint16_t *pa)
{
    for (int k = 0; k < 4; k++) {
        uint64_t d = (uint64_t)abs_diff(pe[k], pa[k]);
        res->sum_abs += d;
        res->sum_sq += d * d;
    }
}

static void finish_metrics(const diff_ctx *c, rast_diff_result *res)
{
    res->psnr = INFINITY;
    if (res->compared > 0) {
        double channels = 4.0 * (double)res->compared;
        double mse = (double)res->sum_sq / channels;
        double peak = (double)c->max;
        res->mae = (double)res->sum_abs / channels;
        if (res->sum_sq != 0) {
            res->psnr = 10.0 * log10(peak * peak / mse);
        }
    }
}

static void classify_all(const diff_ctx *c, rast_diff_result *res)
{
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            size_t i = diff_index(c, x, y);
            if (c->cls[i] == RAST_DIFF_MASKED) {
                res->counts[RAST_DIFF_MASKED]++;
                continue;
            }
            const uint16_t *pe = diff_pixel(c->e, x, y), *pa = diff_pixel(c->a, x, y);
            int delta = channel_delta(pe, pa);
            rast_diff_class cls = classify(c, x, y, delta);
            c->cls[i] = (uint8_t)cls;
            res->counts[cls]++;
            res->compared++;
            res->max_delta = delta > res->max_delta ? delta : res->max_delta;
            add_error_sums(res, pe, pa);
            if (delta > 0) {
                keep_worst(res, c, x, y, delta, cls);
            }
        }
    }
    finish_metrics(c, res);
}

/* Empty: every compared pixel equals the first compared pixel. */
static bool is_empty(const diff_ctx *c, const rast_image16 *img)
{
    const uint16_t *first = NULL;
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            if (!diff_compared(c, x, y)) {
                continue;
            }
            const uint16_t *p = diff_pixel(img, x, y);
            if (first == NULL) {
                first = p;
            } else if (memcmp(first, p, 4 * sizeof *p) != 0) {
                return false;
            }
        }
    }
    return true;
}

/* ---- the verdict ----------------------------------------------------------------- */

static void decide(const rast_diff_policy *p, rast_diff_result *res)
{
    int64_t shifted = res->counts[RAST_DIFF_SHIFTED];
    if (res->counts[RAST_DIFF_FAILING] > 0) {
        res->reasons |= RAST_DIFF_FAIL_PIXELS;
    }
    if (p->shift_budget_is_ratio) {
        /* shifted <= ppm / 10^6 of compared, exactly, in integers (both
         * products stay below 2^49). */
        res->shift_budget = p->shift_budget_ppm * res->compared / 1000000;
        if (shifted * 1000000 > p->shift_budget_ppm * res->compared) {
            res->reasons |= RAST_DIFF_FAIL_BUDGET;
        }
    } else {
        res->shift_budget = p->shift_budget_count;
        if (shifted > p->shift_budget_count) {
            res->reasons |= RAST_DIFF_FAIL_BUDGET;
        }
    }
    if (res->worst_window_count > p->window_max) {
        res->reasons |= RAST_DIFF_FAIL_WINDOW;
    }
    if (p->fail_empty && res->expected_empty != res->actual_empty) {
        res->reasons |= RAST_DIFF_FAIL_EMPTY;
    }
    if (res->compared == 0) {
        res->reasons |= RAST_DIFF_FAIL_NOTHING;
    }
    res->pass = (res->reasons == 0);
}

static rast_status compare_same_size(diff_ctx *c, const rast_diff_policy *p, rast_diff_result *res)
{
    size_t n = (size_t)c->w * (size_t)c->h;
    c->cls = calloc(n, 1);
    c->edge_e = calloc(n, 1);
    c->edge_a = calloc(n, 1);
    rast_status st = RAST_ENOMEM;
    if (c->cls != NULL && c->edge_e != NULL && c->edge_a != NULL) {
        mark_masks(c, p);
        find_edges(c, c->e, c->edge_e);
        find_edges(c, c->a, c->edge_a);
        classify_all(c, res);
        res->expected_empty = is_empty(c, c->e);
        res->actual_empty = is_empty(c, c->a);
        st = rast_diff_worst_window_(c, p->window, res);
        if (st == RAST_OK) {
            st = rast_diff_find_clusters_(c, res);
        }
    }
    free(c->edge_e);
    free(c->edge_a);
    res->classes = c->cls; /* the result owns the class map, even after an error */
    return st;
}

/* ---- the entry points ------------------------------------------------------------ */

static rast_status check_image(const rast_image16 *img, const char *what, rast_error *err)
{
    if (img == NULL || img->rgba == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: no %s image", what);
    }
    if (img->bits != 8 && img->bits != 16) {
        return rast_error_set(err, RAST_EINVAL, "error: the %s image has %d bits per sample", what,
                              img->bits);
    }
    return rast_image_check_size(img->width, img->height, what, NULL, err);
}

/* Sizes, depths and the tolerance in force into out; RAST_OK to go on. */
static rast_status start_result(const rast_image16 *e, const rast_image16 *a,
                                const rast_diff_policy *p, rast_diff_result *out, rast_error *err)
{
    out->width = e->width;
    out->height = e->height;
    out->actual_width = a->width;
    out->actual_height = a->height;
    out->expected_bits = e->bits;
    out->actual_bits = a->bits;
    out->psnr = INFINITY;
    if (e->bits != a->bits && !p->allow_depth_mismatch) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: the expected image has %d bits per sample and the actual "
                              "image %d: allow the depth mismatch to compare them at 8 bits",
                              e->bits, a->bits);
    }
    out->bits = e->bits < a->bits ? e->bits : a->bits;
    out->max_value = (1 << out->bits) - 1;
    return rast_diff_policy_resolve_(p, out->max_value, &out->tolerance, &out->edge_threshold, err);
}

/* Compare two images of one size, the deeper one rounded to the other's
 * depth first when they differ. */
static rast_status compare_images(const rast_image16 *e, const rast_image16 *a,
                                  const rast_diff_policy *p, rast_diff_result *out, rast_error *err)
{
    rast_image16 rounded = {0};
    if (e->bits != a->bits) {
        const rast_image16 *deep = e->bits > a->bits ? e : a;
        rast_status st = rast_image16_rescale(deep, out->bits, &rounded, err);
        if (st != RAST_OK) {
            return st;
        }
        e = e == deep ? &rounded : e;
        a = a == deep ? &rounded : a;
    }
    diff_ctx c = {
        .e = e,
        .a = a,
        .w = e->width,
        .h = e->height,
        .t = out->tolerance,
        .r = p->radius,
        .thr = out->edge_threshold,
        .max = out->max_value,
        .antialiasing = p->antialiasing,
    };
    rast_status st = compare_same_size(&c, p, out);
    rast_image16_free(&rounded);
    if (st != RAST_OK) {
        return rast_error_set(err, st, "error: out of memory comparing %dx%d images", c.w, c.h);
    }
    decide(p, out);
    return RAST_OK;
}

rast_status rast_diff_compare16(const rast_image16 *expected, const rast_image16 *actual,
                                const rast_diff_policy *policy, rast_diff_result *out,
                                rast_error *err)
{
    memset(out, 0, sizeof *out);
    rast_status st = rast_diff_policy_check(policy, err);
    if (st == RAST_OK) {
        st = check_image(expected, "expected", err);
    }
    if (st == RAST_OK) {
        st = check_image(actual, "actual", err);
    }
    if (st == RAST_OK) {
        st = start_result(expected, actual, policy, out, err);
    }
    if (st != RAST_OK) {
        return st;
    }
    if (expected->width != actual->width || expected->height != actual->height) {
        out->reasons = RAST_DIFF_FAIL_SIZE;
        out->pass = false;
        return RAST_OK;
    }
    return compare_images(expected, actual, policy, out, err);
}

rast_status rast_diff_compare(const rast_image *expected, const rast_image *actual,
                              const rast_diff_policy *policy, rast_diff_result *out,
                              rast_error *err)
{
    memset(out, 0, sizeof *out);
    if (expected == NULL || expected->rgba == NULL || actual == NULL || actual->rgba == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: no %s image",
                              expected == NULL || expected->rgba == NULL ? "expected" : "actual");
    }
    rast_image16 e, a = {0};
    rast_status st = rast_image16_from_image(expected, &e, err);
    if (st == RAST_OK) {
        st = rast_image16_from_image(actual, &a, err);
    }
    if (st == RAST_OK) {
        st = rast_diff_compare16(&e, &a, policy, out, err);
    }
    rast_image16_free(&e);
    rast_image16_free(&a);
    return st;
}

void rast_diff_result_free(rast_diff_result *result)
{
    if (result != NULL) {
        free(result->classes);
        result->classes = NULL;
    }
}
