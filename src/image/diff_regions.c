/*
 * Where the differences are: the sliding window holding the most
 * shift-accepted pixels and the clusters of failing pixels (see rast/diff.h).
 */
#include "image/diff_internal.h"

#include <stdlib.h>

/* ---- the sliding window -------------------------------------------------------- */

/* The window (side policy->window, clipped to the image) holding the most
 * shift-accepted pixels, by a summed-area table: sat[(y)(w+1) + x] counts
 * the shifted pixels above and left of (x, y). */
rast_status rast_diff_worst_window_(const diff_ctx *c, int side, rast_diff_result *res)
{
    size_t sw = (size_t)c->w + 1;
    uint32_t *sat = calloc(sw * ((size_t)c->h + 1), sizeof *sat);
    if (sat == NULL) {
        return RAST_ENOMEM;
    }
    for (int y = 0; y < c->h; y++) {
        uint32_t row = 0;
        for (int x = 0; x < c->w; x++) {
            row += (c->cls[diff_index(c, x, y)] == RAST_DIFF_SHIFTED) ? 1u : 0u;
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
                size_t q = diff_index(c, qx, qy);
                if (!seen[q] && c->cls[q] == RAST_DIFF_FAILING) {
                    seen[q] = 1;
                    stack[top++] = (uint32_t)q;
                }
            }
        }
    }
    return (rast_diff_cluster){x0, y0, x1 - x0 + 1, y1 - y0 + 1, pixels};
}

rast_status rast_diff_find_clusters_(const diff_ctx *c, rast_diff_result *res)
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
