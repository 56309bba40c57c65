/*
 * Image comparison: the policy, the classification of every pixel, and the
 * limits that decide the verdict (see rast/diff.h for the rules).
 *
 * The work is done in PNG coordinates (top row first) so that what the
 * report says matches what an image viewer shows.
 */
#include "rast/diff.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the policy ----------------------------------------------------------- */

void rast_diff_policy_default(rast_diff_policy *policy)
{
    memset(policy, 0, sizeof *policy);
    policy->tolerance = 1;
    policy->radius = 1;
    policy->edge_threshold = -1;
    policy->shift_budget_is_ratio = true;
    policy->shift_budget_ppm = 1000;
    policy->window = 8;
    policy->window_max = 4;
}

int rast_diff_policy_edge_threshold(const rast_diff_policy *policy)
{
    return policy->edge_threshold < 0 ? policy->tolerance : policy->edge_threshold;
}

rast_status rast_diff_policy_check(const rast_diff_policy *p, rast_error *err)
{
    if (p == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: no comparison policy");
    }
    if (p->tolerance < 0 || p->tolerance > 255) {
        return rast_error_set(err, RAST_EINVAL, "error: tolerance %d is outside 0..255",
                              p->tolerance);
    }
    if (p->radius < 0 || p->radius > 16) {
        return rast_error_set(err, RAST_EINVAL, "error: radius %d is outside 0..16", p->radius);
    }
    if (p->edge_threshold < -1 || p->edge_threshold > 255) {
        return rast_error_set(err, RAST_EINVAL, "error: edge threshold %d is outside 0..255",
                              p->edge_threshold);
    }
    if (p->shift_budget_count < 0 || p->shift_budget_ppm < 0 || p->shift_budget_ppm > 1000000) {
        return rast_error_set(err, RAST_EINVAL, "error: the shift budget is outside 0..100%%");
    }
    if (p->window < 1 || p->window > 64) {
        return rast_error_set(err, RAST_EINVAL, "error: window size %d is outside 1..64",
                              p->window);
    }
    if (p->window_max < 0) {
        return rast_error_set(err, RAST_EINVAL, "error: window maximum %d is negative",
                              p->window_max);
    }
    if (p->mask_count < 0 || p->mask_count > RAST_DIFF_MAX_MASKS) {
        return rast_error_set(err, RAST_EINVAL, "error: %d masks (at most %d)", p->mask_count,
                              RAST_DIFF_MAX_MASKS);
    }
    for (int i = 0; i < p->mask_count; i++) {
        const rast_diff_rect *m = &p->masks[i];
        if (m->w <= 0 || m->h <= 0) {
            return rast_error_set(err, RAST_EINVAL, "error: mask %d,%d,%d,%d is empty", m->x, m->y,
                                  m->w, m->h);
        }
    }
    return RAST_OK;
}

const char *rast_diff_class_name(rast_diff_class cls)
{
    switch (cls) {
    case RAST_DIFF_IDENTICAL:
        return "identical";
    case RAST_DIFF_WITHIN:
        return "within_tolerance";
    case RAST_DIFF_SHIFTED:
        return "shift_accepted";
    case RAST_DIFF_FAILING:
        return "failing";
    case RAST_DIFF_MASKED:
        return "masked";
    case RAST_DIFF_CLASS_COUNT:
        break;
    }
    return "unknown";
}

/* ---- pixels ------------------------------------------------------------------ */

/* The comparison under way: both images (same size) and the maps. */
typedef struct diff_ctx {
    const rast_image *e, *a;
    int w, h;
    int t, r, thr;
    uint8_t *cls;    /* w * h classes, PNG order; masked pixels marked first */
    uint8_t *edge_e; /* 1 where the pixel is on an edge in expected */
    uint8_t *edge_a; /* ... in actual */
} diff_ctx;

/* Pixel (x, y) in PNG coordinates: a rast_image stores the bottom row first. */
static const uint8_t *pixel_at(const rast_image *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
}

static size_t index_of(const diff_ctx *c, int x, int y)
{
    return (size_t)y * (size_t)c->w + (size_t)x;
}

static int abs_diff(uint8_t p, uint8_t q)
{
    return p > q ? p - q : q - p;
}

/* The largest channel difference, alpha included. */
static int channel_delta(const uint8_t *p, const uint8_t *q)
{
    int d = 0;
    for (int k = 0; k < 4; k++) {
        int dk = abs_diff(p[k], q[k]);
        d = dk > d ? dk : d;
    }
    return d;
}

static bool is_masked(const diff_ctx *c, int x, int y)
{
    return c->cls[index_of(c, x, y)] == RAST_DIFF_MASKED;
}

static void mark_masks(diff_ctx *c, const rast_diff_policy *p)
{
    for (int i = 0; i < p->mask_count; i++) {
        const rast_diff_rect *m = &p->masks[i];
        /* Clip in 64 bits: x + w may overflow an int. */
        int64_t x0 = m->x < 0 ? 0 : m->x, y0 = m->y < 0 ? 0 : m->y;
        int64_t x1 = (int64_t)m->x + m->w, y1 = (int64_t)m->y + m->h;
        x1 = x1 > c->w ? c->w : x1;
        y1 = y1 > c->h ? c->h : y1;
        for (int64_t y = y0; y < y1; y++) {
            for (int64_t x = x0; x < x1; x++) {
                c->cls[index_of(c, (int)x, (int)y)] = RAST_DIFF_MASKED;
            }
        }
    }
}

/* edge[i] = 1 where some unmasked 8-neighbour differs by more than thr. */
static void find_edges(const diff_ctx *c, const rast_image *img, uint8_t *edge)
{
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            if (is_masked(c, x, y)) {
                continue;
            }
            const uint8_t *p = pixel_at(img, x, y);
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; dy++) {
                for (int dx = -1; dx <= 1 && !found; dx++) {
                    int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= c->w || qy >= c->h || is_masked(c, qx, qy)) {
                        continue;
                    }
                    found = channel_delta(p, pixel_at(img, qx, qy)) > c->thr;
                }
            }
            edge[index_of(c, x, y)] = found ? 1 : 0;
        }
    }
}

/* Does some unmasked pixel of `other` within radius r of (x, y) match
 * colour within t? */
static bool matches_nearby(const diff_ctx *c, const uint8_t *colour, const rast_image *other, int x,
                           int y)
{
    for (int qy = y - c->r; qy <= y + c->r; qy++) {
        for (int qx = x - c->r; qx <= x + c->r; qx++) {
            if (qx < 0 || qy < 0 || qx >= c->w || qy >= c->h || is_masked(c, qx, qy)) {
                continue;
            }
            if (channel_delta(colour, pixel_at(other, qx, qy)) <= c->t) {
                return true;
            }
        }
    }
    return false;
}

static rast_diff_class classify(const diff_ctx *c, int x, int y, int delta)
{
    if (delta == 0) {
        return RAST_DIFF_IDENTICAL;
    }
    if (delta <= c->t) {
        return RAST_DIFF_WITHIN;
    }
    size_t i = index_of(c, x, y);
    if (!c->edge_e[i] && !c->edge_a[i]) {
        return RAST_DIFF_FAILING;
    }
    const uint8_t *pe = pixel_at(c->e, x, y), *pa = pixel_at(c->a, x, y);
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
    memcpy(w->expected, pixel_at(c->e, x, y), 4);
    memcpy(w->actual, pixel_at(c->a, x, y), 4);
    if (n < RAST_DIFF_MAX_WORST) {
        res->worst_count = n + 1;
    }
}

static void add_error_sums(rast_diff_result *res, const uint8_t *pe, const uint8_t *pa)
{
    for (int k = 0; k < 4; k++) {
        uint64_t d = (uint64_t)abs_diff(pe[k], pa[k]);
        res->sum_abs += d;
        res->sum_sq += d * d;
    }
}

static void classify_all(const diff_ctx *c, rast_diff_result *res)
{
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            size_t i = index_of(c, x, y);
            if (c->cls[i] == RAST_DIFF_MASKED) {
                res->counts[RAST_DIFF_MASKED]++;
                continue;
            }
            const uint8_t *pe = pixel_at(c->e, x, y), *pa = pixel_at(c->a, x, y);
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
    if (res->compared > 0) {
        double channels = 4.0 * (double)res->compared;
        double mse = (double)res->sum_sq / channels;
        res->mae = (double)res->sum_abs / channels;
        res->psnr = (res->sum_sq == 0) ? INFINITY : 10.0 * log10(255.0 * 255.0 / mse);
    } else {
        res->psnr = INFINITY;
    }
}

/* Empty: every compared pixel equals the first compared pixel. */
static bool is_empty(const diff_ctx *c, const rast_image *img)
{
    const uint8_t *first = NULL;
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            if (is_masked(c, x, y)) {
                continue;
            }
            const uint8_t *p = pixel_at(img, x, y);
            if (first == NULL) {
                first = p;
            } else if (memcmp(first, p, 4) != 0) {
                return false;
            }
        }
    }
    return true;
}

/* ---- the sliding window -------------------------------------------------------- */

/* The window (side policy->window, clipped to the image) holding the most
 * shift-accepted pixels, by a summed-area table: sat[(y)(w+1) + x] counts
 * the shifted pixels above and left of (x, y). */
static rast_status worst_window(const diff_ctx *c, int side, rast_diff_result *res)
{
    size_t sw = (size_t)c->w + 1;
    uint32_t *sat = calloc(sw * ((size_t)c->h + 1), sizeof *sat);
    if (sat == NULL) {
        return RAST_ENOMEM;
    }
    for (int y = 0; y < c->h; y++) {
        uint32_t row = 0;
        for (int x = 0; x < c->w; x++) {
            row += (c->cls[index_of(c, x, y)] == RAST_DIFF_SHIFTED) ? 1u : 0u;
            sat[(size_t)(y + 1) * sw + (size_t)(x + 1)] =
                sat[(size_t)y * sw + (size_t)(x + 1)] + row;
        }
    }
    int ww = side < c->w ? side : c->w, wh = side < c->h ? side : c->h;
    res->worst_window = (rast_diff_rect){0, 0, ww, wh};
    res->worst_window_count = 0;
    for (int y = 0; y + wh <= c->h; y++) {
        for (int x = 0; x + ww <= c->w; x++) {
            size_t y0 = (size_t)y * sw, y1 = (size_t)(y + wh) * sw;
            size_t x0 = (size_t)x, x1 = (size_t)(x + ww);
            int64_t n = (int64_t)sat[y1 + x1] - sat[y0 + x1] - sat[y1 + x0] + sat[y0 + x0];
            if (n > res->worst_window_count) {
                res->worst_window_count = n;
                res->worst_window = (rast_diff_rect){x, y, ww, wh};
            }
        }
    }
    free(sat);
    return RAST_OK;
}

/* ---- failing clusters ---------------------------------------------------------- */

/* Keep the largest clusters, ties in the order found. */
static void keep_cluster(rast_diff_result *res, const rast_diff_cluster *k)
{
    int n = res->cluster_count;
    if (n == RAST_DIFF_MAX_CLUSTERS && res->clusters[n - 1].pixels >= k->pixels) {
        return;
    }
    int at = n < RAST_DIFF_MAX_CLUSTERS ? n : n - 1;
    while (at > 0 && res->clusters[at - 1].pixels < k->pixels) {
        res->clusters[at] = res->clusters[at - 1];
        at--;
    }
    res->clusters[at] = *k;
    if (n < RAST_DIFF_MAX_CLUSTERS) {
        res->cluster_count = n + 1;
    }
}

/* Flood one 8-connected cluster of failing pixels from `start`, with an
 * explicit stack; seen marks pixels already taken. */
static rast_diff_cluster flood(const diff_ctx *c, size_t start, uint8_t *seen, uint32_t *stack)
{
    int x0 = c->w, y0 = c->h, x1 = -1, y1 = -1;
    int64_t pixels = 0;
    size_t top = 0;
    stack[top++] = (uint32_t)start;
    seen[start] = 1;
    while (top > 0) {
        size_t i = stack[--top];
        int x = (int)(i % (size_t)c->w), y = (int)(i / (size_t)c->w);
        pixels++;
        x0 = x < x0 ? x : x0;
        y0 = y < y0 ? y : y0;
        x1 = x > x1 ? x : x1;
        y1 = y > y1 ? y : y1;
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int qx = x + dx, qy = y + dy;
                if (qx < 0 || qy < 0 || qx >= c->w || qy >= c->h) {
                    continue;
                }
                size_t q = index_of(c, qx, qy);
                if (!seen[q] && c->cls[q] == RAST_DIFF_FAILING) {
                    seen[q] = 1;
                    stack[top++] = (uint32_t)q;
                }
            }
        }
    }
    return (rast_diff_cluster){x0, y0, x1 - x0 + 1, y1 - y0 + 1, pixels};
}

static rast_status find_clusters(const diff_ctx *c, rast_diff_result *res)
{
    if (res->counts[RAST_DIFF_FAILING] == 0) {
        return RAST_OK;
    }
    size_t n = (size_t)c->w * (size_t)c->h;
    uint8_t *seen = calloc(n, 1);
    /* Each pixel is pushed at most once, so n entries suffice. */
    uint32_t *stack = malloc(n * sizeof *stack);
    if (seen == NULL || stack == NULL) {
        free(seen);
        free(stack);
        return RAST_ENOMEM;
    }
    for (size_t i = 0; i < n; i++) {
        if (!seen[i] && c->cls[i] == RAST_DIFF_FAILING) {
            rast_diff_cluster k = flood(c, i, seen, stack);
            res->cluster_total++;
            keep_cluster(res, &k);
        }
    }
    free(seen);
    free(stack);
    return RAST_OK;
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
    if (res->expected_empty != res->actual_empty) {
        res->reasons |= RAST_DIFF_FAIL_EMPTY;
    }
    if (res->compared == 0) {
        res->reasons |= RAST_DIFF_FAIL_NOTHING;
    }
    res->pass = (res->reasons == 0);
}

static rast_status check_image(const rast_image *img, const char *what, rast_error *err)
{
    if (img == NULL || img->rgba == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: no %s image", what);
    }
    return rast_image_check_size(img->width, img->height, what, NULL, err);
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
        st = worst_window(c, p->window, res);
        if (st == RAST_OK) {
            st = find_clusters(c, res);
        }
    }
    free(c->edge_e);
    free(c->edge_a);
    res->classes = c->cls; /* the result owns the class map, even after an error */
    return st;
}

rast_status rast_diff_compare(const rast_image *expected, const rast_image *actual,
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
    if (st != RAST_OK) {
        return st;
    }
    out->width = expected->width;
    out->height = expected->height;
    out->actual_width = actual->width;
    out->actual_height = actual->height;
    out->psnr = INFINITY;
    if (expected->width != actual->width || expected->height != actual->height) {
        out->reasons = RAST_DIFF_FAIL_SIZE;
        out->pass = false;
        return RAST_OK;
    }
    diff_ctx c = {
        .e = expected,
        .a = actual,
        .w = expected->width,
        .h = expected->height,
        .t = policy->tolerance,
        .r = policy->radius,
        .thr = rast_diff_policy_edge_threshold(policy),
    };
    st = compare_same_size(&c, policy, out);
    if (st != RAST_OK) {
        return rast_error_set(err, st, "error: out of memory comparing %dx%d images", c.w, c.h);
    }
    decide(policy, out);
    return RAST_OK;
}

void rast_diff_result_free(rast_diff_result *result)
{
    if (result != NULL) {
        free(result->classes);
        result->classes = NULL;
    }
}
