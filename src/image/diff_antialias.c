/*
 * Anti-aliased pixels, for the comparison's optional anti-aliasing mode,
 * after the detector of V. Vysniauskas, "Anti-aliased pixel and intensity
 * slope detector" (2009), as the pixelmatch library applies it.
 *
 * An anti-aliased pixel lies on a ramp between two flat areas: few of its
 * neighbours share its colour, and its darkest and brightest neighbours are
 * each inside a flat area, in both images. A pixel of a flat area, a lone
 * stray pixel, and a pixel of a hard edge that moved are not. See
 * rast_diff_compare16 in rast/diff.h for the exact rule.
 */
#include "image/diff_internal.h"

#include <string.h>

/* At most this many equal neighbours for a pixel on a ramp; more than this
 * for a pixel inside a flat area. */
#define RAMP_EQUAL_MAX 2

static bool same_colour(const uint16_t *p, const uint16_t *q)
{
    return memcmp(p, q, 4 * sizeof *p) == 0;
}

/* Brightness as BT.601 luma (weights 299, 587, 114 per thousand) of the
 * colour composited over white: each channel c with alpha a becomes
 * c a + max (max - a), in units of 1/max^2, so that everything stays an
 * integer. At most 1000 * 65535^2 < 2^43. */
static int64_t brightness(const uint16_t *p, int64_t max)
{
    int64_t a = p[3], white = max * (max - a);
    return 299 * (p[0] * a + white) + 587 * (p[1] * a + white) + 114 * (p[2] * a + white);
}

/* How many of the compared 8 neighbours of (x, y) in img equal it. */
static int equal_neighbours(const diff_ctx *c, const rast_image16 *img, int x, int y)
{
    const uint16_t *p = diff_pixel(img, x, y);
    int n = 0;
    for (int dy = -1; dy <= 1; dy++) {
        for (int dx = -1; dx <= 1; dx++) {
            int qx = x + dx, qy = y + dy;
            if ((dx != 0 || dy != 0) && diff_compared(c, qx, qy) &&
                same_colour(p, diff_pixel(img, qx, qy))) {
                n++;
            }
        }
    }
    return n;
}

/* Inside a flat area in both images. */
static bool flat_in_both(const diff_ctx *c, int x, int y)
{
    return equal_neighbours(c, c->e, x, y) > RAMP_EQUAL_MAX &&
           equal_neighbours(c, c->a, x, y) > RAMP_EQUAL_MAX;
}

/* The darkest and brightest neighbours, first in reading order on a tie. */
typedef struct extremes {
    int dark_x, dark_y, bright_x, bright_y;
    bool has_dark, has_bright;
} extremes;

bool rast_diff_antialiased_(const diff_ctx *c, const rast_image16 *img, int x, int y)
{
    const uint16_t *p = diff_pixel(img, x, y);
    int64_t centre = brightness(p, c->max), darkest = centre, brightest = centre;
    extremes ex = {0};
    int equal = 0;
    for (int dy = -1; dy <= 1; dy++) {
        for (int dx = -1; dx <= 1; dx++) {
            int qx = x + dx, qy = y + dy;
            if ((dx == 0 && dy == 0) || !diff_compared(c, qx, qy)) {
                continue;
            }
            const uint16_t *q = diff_pixel(img, qx, qy);
            if (same_colour(p, q) && ++equal > RAMP_EQUAL_MAX) {
                return false;
            }
            int64_t b = brightness(q, c->max);
            if (b < darkest) {
                darkest = b;
                ex.dark_x = qx;
                ex.dark_y = qy;
                ex.has_dark = true;
            }
            if (b > brightest) {
                brightest = b;
                ex.bright_x = qx;
                ex.bright_y = qy;
                ex.has_bright = true;
            }
        }
    }
    return ex.has_dark && ex.has_bright && flat_in_both(c, ex.dark_x, ex.dark_y) &&
           flat_in_both(c, ex.bright_x, ex.bright_y);
}
