/* Images at a PNG's own precision: allocation and changes of depth (see
 * rast_image16 in rast/image.h). */
#include "rast/image.h"

#include "image/image_internal.h"

#include <stdlib.h>
#include <string.h>

rast_status rast_image16_init(rast_image16 *img, int width, int height, int bits, rast_error *err)
{
    memset(img, 0, sizeof *img);
    if (bits != 8 && bits != 16) {
        return rast_error_set(err, RAST_EINVAL, "error: %d bits per sample (8 or 16 only)", bits);
    }
    size_t n = 0;
    rast_status st = rast_image_check_size(width, height, "image", &n, err);
    if (st != RAST_OK) {
        return st;
    }
    img->rgba = calloc(4 * n, sizeof *img->rgba);
    if (img->rgba == NULL) {
        return rast_image_no_memory(err, "image", width, height);
    }
    img->width = width;
    img->height = height;
    img->bits = bits;
    return RAST_OK;
}

void rast_image16_free(rast_image16 *img)
{
    if (img != NULL) {
        free(img->rgba);
        memset(img, 0, sizeof *img);
    }
}

static size_t sample_count(int width, int height)
{
    return 4 * (size_t)width * (size_t)height;
}

rast_status rast_image16_from_image(const rast_image *src, rast_image16 *out, rast_error *err)
{
    if (src == NULL || src->rgba == NULL) {
        memset(out, 0, sizeof *out);
        return rast_error_set(err, RAST_EINVAL, "error: no image to convert");
    }
    rast_status st = rast_image16_init(out, src->width, src->height, 8, err);
    if (st != RAST_OK) {
        return st;
    }
    size_t n = sample_count(src->width, src->height);
    for (size_t i = 0; i < n; i++) {
        out->rgba[i] = src->rgba[i];
    }
    return RAST_OK;
}

/* round(v * to / from) for to, from in {255, 65535}, in integers. */
static uint16_t rescale_sample(uint32_t v, uint32_t from, uint32_t to)
{
    return (uint16_t)((v * to + from / 2) / from);
}

rast_status rast_image16_rescale(const rast_image16 *src, int bits, rast_image16 *out,
                                 rast_error *err)
{
    if (src == NULL || src->rgba == NULL || (src->bits != 8 && src->bits != 16)) {
        memset(out, 0, sizeof *out);
        return rast_error_set(err, RAST_EINVAL, "error: no image to rescale");
    }
    rast_status st = rast_image16_init(out, src->width, src->height, bits, err);
    if (st != RAST_OK) {
        return st;
    }
    uint32_t from = (1u << src->bits) - 1, to = (1u << bits) - 1;
    size_t n = sample_count(src->width, src->height);
    for (size_t i = 0; i < n; i++) {
        out->rgba[i] = rescale_sample(src->rgba[i], from, to);
    }
    return RAST_OK;
}

rast_status rast_image16_to_image(const rast_image16 *src, rast_image *out, rast_error *err)
{
    if (src == NULL || src->rgba == NULL || (src->bits != 8 && src->bits != 16)) {
        memset(out, 0, sizeof *out);
        return rast_error_set(err, RAST_EINVAL, "error: no image to convert");
    }
    rast_status st = rast_image_init(out, src->width, src->height, err);
    if (st != RAST_OK) {
        return st;
    }
    uint32_t from = (1u << src->bits) - 1;
    size_t n = sample_count(src->width, src->height);
    for (size_t i = 0; i < n; i++) {
        out->rgba[i] = (uint8_t)rescale_sample(src->rgba[i], from, 255);
    }
    return RAST_OK;
}
