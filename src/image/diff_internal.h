/*
 * image/diff_internal.h - what the files of the image comparison share:
 * diff.c classifies the pixels and decides, diff_policy.c holds the policy,
 * diff_regions.c finds the worst window and the failing clusters,
 * diff_antialias.c tells anti-aliased pixels. Not part of the public API.
 *
 * Everything here works in image coordinates (top row first), on two
 * images of the same size and depth.
 */
#ifndef RAST_IMAGE_DIFF_INTERNAL_H
#define RAST_IMAGE_DIFF_INTERNAL_H

#include "rast/diff.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The comparison under way: both images and the maps. */
typedef struct diff_ctx {
    const rast_image16 *e, *a;
    int w, h;
    int t, r, thr; /* tolerance, radius, edge threshold, in LSB */
    int max;       /* the largest sample: 255 or 65535 */
    bool antialiasing;
    uint8_t *cls;    /* w * h classes, image order; masked pixels marked first */
    uint8_t *edge_e; /* 1 where the pixel is on an edge in expected */
    uint8_t *edge_a; /* ... in actual */
} diff_ctx;

/* Pixel (x, y) in image coordinates: a rast_image16 stores the bottom row
 * first. */
static inline const uint16_t *diff_pixel(const rast_image16 *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
}

static inline size_t diff_index(const diff_ctx *c, int x, int y)
{
    return (size_t)y * (size_t)c->w + (size_t)x;
}

/* Inside the image and not masked: a pixel that takes part. */
static inline bool diff_compared(const diff_ctx *c, int x, int y)
{
    return x >= 0 && y >= 0 && x < c->w && y < c->h &&
           c->cls[diff_index(c, x, y)] != RAST_DIFF_MASKED;
}

/* t and the edge threshold in force for images whose largest sample is
 * max; RAST_EINVAL when either is beyond max. */
rast_status rast_diff_policy_resolve_(const rast_diff_policy *p, int max, int *t, int *thr,
                                      rast_error *err);

/* Is (x, y) an anti-aliased pixel in img (c->e or c->a)? Its darkest and
 * brightest neighbours are checked in both images. */
bool rast_diff_antialiased_(const diff_ctx *c, const rast_image16 *img, int x, int y);

/* res->worst_window and its count: the window (side `side`, clipped to the
 * image) holding the most shift-accepted pixels. */
rast_status rast_diff_worst_window_(const diff_ctx *c, int side, rast_diff_result *res);
/* res->cluster_total and the largest clusters of failing pixels. */
rast_status rast_diff_find_clusters_(const diff_ctx *c, rast_diff_result *res);

#endif
