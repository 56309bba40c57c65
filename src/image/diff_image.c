/*
 * The picture of a comparison (see rast_diff_image in rast/diff.h):
 * expected | differences | actual, side by side.
 */
#include "rast/diff.h"

#include <string.h>

/* Grey of the padding beyond a smaller image, on a size mismatch. */
#define PAD_GREY 32

/* Set pixel (x, y), PNG coordinates, of out to an opaque colour. */
static void put(rast_image *out, int x, int y, uint8_t r, uint8_t g, uint8_t b)
{
    uint8_t *p = out->rgba + 4 * ((size_t)(out->height - 1 - y) * (size_t)out->width + (size_t)x);
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
}

static const uint8_t *get(const rast_image *img, int x, int y)
{
    return img->rgba + 4 * ((size_t)(img->height - 1 - y) * (size_t)img->width + (size_t)x);
}

/* c over the checkerboard grey bg with alpha a, rounded. */
static uint8_t over(uint8_t c, uint8_t a, uint8_t bg)
{
    return (uint8_t)(((unsigned)c * a + (unsigned)bg * (255u - a) + 127u) / 255u);
}

/* An image as an outer panel at x offset ox: over an 8-pixel checkerboard so
 * that transparency shows; padding where the panel is larger. */
static void draw_panel(rast_image *out, int ox, int pw, int ph, const rast_image *img)
{
    for (int y = 0; y < ph; y++) {
        for (int x = 0; x < pw; x++) {
            if (x >= img->width || y >= img->height) {
                put(out, ox + x, y, PAD_GREY, PAD_GREY, PAD_GREY);
                continue;
            }
            uint8_t bg = (((x >> 3) + (y >> 3)) & 1) ? 102 : 153;
            const uint8_t *p = get(img, x, y);
            put(out, ox + x, y, over(p[0], p[3], bg), over(p[1], p[3], bg), over(p[2], p[3], bg));
        }
    }
}

/* The middle panel: the classes over a faded grey copy of expected. */
static void draw_classes(rast_image *out, int ox, const rast_image *e, const uint8_t *classes)
{
    for (int y = 0; y < e->height; y++) {
        for (int x = 0; x < e->width; x++) {
            const uint8_t *p = get(e, x, y);
            /* luma (BT.601 weights / 256), then faded into 160..255 */
            unsigned luma = (77u * p[0] + 150u * p[1] + 29u * p[2] + 128u) >> 8;
            uint8_t f = (uint8_t)(160u + luma * 95u / 255u);
            switch (classes[(size_t)y * (size_t)e->width + (size_t)x]) {
            case RAST_DIFF_WITHIN: /* faint: a quarter of the way to blue */
                put(out, ox + x, y, (uint8_t)(f * 3 / 4), (uint8_t)(f * 3 / 4), 255);
                break;
            case RAST_DIFF_SHIFTED:
                put(out, ox + x, y, 255, 215, 0);
                break;
            case RAST_DIFF_ANTIALIASED:
                put(out, ox + x, y, 96, 200, 96);
                break;
            case RAST_DIFF_FAILING:
                put(out, ox + x, y, 255, 0, 0);
                break;
            case RAST_DIFF_MASKED:
                put(out, ox + x, y, 64, 64, 64);
                break;
            default:
                put(out, ox + x, y, f, f, f);
                break;
            }
        }
    }
}

rast_status rast_diff_image(const rast_image *expected, const rast_image *actual,
                            const rast_diff_result *result, rast_image *out, rast_error *err)
{
    if (expected == NULL || actual == NULL || result == NULL || expected->rgba == NULL ||
        actual->rgba == NULL) {
        if (out != NULL) {
            memset(out, 0, sizeof *out);
        }
        return rast_error_set(err, RAST_EINVAL, "error: nothing to draw a difference of");
    }
    bool same = expected->width == actual->width && expected->height == actual->height;
    if (same && result->classes == NULL) {
        memset(out, 0, sizeof *out);
        return rast_error_set(err, RAST_EINVAL, "error: the comparison has no class map");
    }
    int pw = expected->width > actual->width ? expected->width : actual->width;
    int ph = expected->height > actual->height ? expected->height : actual->height;
    if (pw > RAST_IMAGE_MAX_SIZE / 3) {
        memset(out, 0, sizeof *out);
        return rast_error_set(err, RAST_ELIMIT,
                              "error: a %d pixels wide image is too wide for a 3-panel picture",
                              pw);
    }
    rast_status st = rast_image_init(out, 3 * pw, ph, err);
    if (st != RAST_OK) {
        return st;
    }
    draw_panel(out, 0, pw, ph, expected);
    draw_panel(out, 2 * pw, pw, ph, actual);
    if (same) {
        draw_classes(out, pw, expected, result->classes);
    } else {
        for (int y = 0; y < ph; y++) {
            for (int x = 0; x < pw; x++) {
                put(out, pw + x, y, 255, 0, 0);
            }
        }
    }
    return RAST_OK;
}
