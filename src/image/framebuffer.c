/* Framebuffers and images: allocation, clearing and the size limits (see
 * rast/image.h). */
#include "rast/image.h"

#include "image/image_internal.h"
#include "image/pages.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

rast_status rast_image_check_size(int width, int height, const char *what, size_t *pixels,
                                  rast_error *err)
{
    if (what == NULL) {
        what = "image";
    }
    if (width <= 0 || height <= 0) {
        return rast_error_set(err, RAST_EINVAL, "%s: error: size %dx%d is not positive", what,
                              width, height);
    }
    if (width > RAST_IMAGE_MAX_SIZE || height > RAST_IMAGE_MAX_SIZE) {
        return rast_error_set(err, RAST_ELIMIT, "%s: error: size %dx%d exceeds the limit %dx%d",
                              what, width, height, RAST_IMAGE_MAX_SIZE, RAST_IMAGE_MAX_SIZE);
    }
    /* Both factors are at most 2^14, so the product fits in 2^28; the check
     * keeps that true should the limit ever grow. The widest buffer per
     * pixel is 4 bytes of colour or one uint32_t of depth. */
    size_t w = (size_t)width, h = (size_t)height;
    if (w > SIZE_MAX / h || w * h > SIZE_MAX / (4 * sizeof(uint32_t))) {
        return rast_error_set(err, RAST_ELIMIT, "%s: error: size %dx%d overflows memory", what,
                              width, height);
    }
    if (pixels != NULL) {
        *pixels = w * h;
    }
    return RAST_OK;
}

rast_status rast_image_no_memory(rast_error *err, const char *what, int width, int height)
{
    return rast_error_set(err, RAST_ENOMEM, "error: out of memory for a %dx%d %s", width, height,
                          what);
}

rast_status rast_framebuffer_init(rast_framebuffer *fb, int width, int height, rast_error *err)
{
    memset(fb, 0, sizeof *fb);
    size_t n = 0;
    rast_status st = rast_image_check_size(width, height, "framebuffer", &n, err);
    if (st != RAST_OK) {
        return st;
    }
    fb->rgba = rast_pages_zeroed_(n, 4);
    fb->depth = rast_pages_zeroed_(n, sizeof *fb->depth);
    if (fb->rgba == NULL || fb->depth == NULL) {
        rast_framebuffer_free(fb);
        return rast_image_no_memory(err, "framebuffer", width, height);
    }
    fb->width = width;
    fb->height = height;
    return RAST_OK;
}

void rast_framebuffer_free(rast_framebuffer *fb)
{
    if (fb == NULL) {
        return;
    }
    free(fb->rgba);
    free(fb->depth);
    memset(fb, 0, sizeof *fb);
}

void rast_framebuffer_clear(rast_framebuffer *fb, const uint8_t rgba[4], uint32_t depth)
{
    if (fb == NULL || fb->rgba == NULL || fb->depth == NULL) {
        return;
    }
    size_t n = (size_t)fb->width * (size_t)fb->height;
    for (size_t i = 0; i < n; i++) {
        memcpy(fb->rgba + 4 * i, rgba, 4);
        fb->depth[i] = depth;
    }
}

rast_status rast_image_init(rast_image *img, int width, int height, rast_error *err)
{
    memset(img, 0, sizeof *img);
    size_t n = 0;
    rast_status st = rast_image_check_size(width, height, "image", &n, err);
    if (st != RAST_OK) {
        return st;
    }
    img->rgba = calloc(n, 4);
    if (img->rgba == NULL) {
        return rast_image_no_memory(err, "image", width, height);
    }
    img->width = width;
    img->height = height;
    return RAST_OK;
}

void rast_image_free(rast_image *img)
{
    if (img == NULL) {
        return;
    }
    free(img->rgba);
    memset(img, 0, sizeof *img);
}
