/*
 * Labels over the picture (rast/labels.h): each label's point through the
 * camera and T like a vertex, its box placed beside it, then the box, its
 * outline and the text written into the framebuffer, after the 3D pass.
 */
#include "rast/labels.h"
#include "rast/pipeline.h"

#include <math.h>
#include <string.h>

/* A value of the picture as a screen shows it: the PNG's 8-bit values are
 * sRGB, so decode them to linear light first. */
static double screen_linear(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

double rast_label_luminance(rast_color c)
{
    return 0.2126 * screen_linear(c.r) + 0.7152 * screen_linear(c.g) + 0.0722 * screen_linear(c.b);
}

double rast_label_contrast(rast_color text)
{
    double f = RAST_LABEL_FILL / 255.0;
    double fill = rast_label_luminance((rast_color){f, f, f, 1});
    return (rast_label_luminance(text) + 0.05) / (fill + 0.05);
}

/* The camera's matrices without a model: those of an object with no
 * transforms (rast_object_matrices_of asks for one). */
static rast_status camera_matrices(const rast_scene *scene, rast_object_matrices *m,
                                   rast_error *err)
{
    rast_scene view = *scene;
    rast_object none;
    memset(&none, 0, sizeof none);
    view.objects = &none;
    view.object_count = 1;
    return rast_object_matrices_of(&view, 0, m, err);
}

/* The label's point in window coordinates, or false when it is outside
 * the clipping volume (notes §3.2.4: |x|, |y|, |z| <= w). */
static bool window_point(const rast_object_matrices *m, rast_vec3 at, double *x, double *y)
{
    rast_vec4 c = rast_vec4_point(at);
    c = rast_vec4_mul_mat4(c, m->view);
    c = rast_vec4_mul_mat4(c, m->fov);
    c = rast_vec4_mul_mat4(c, m->n);
    if (!(c.w > 0) || fabs(c.x) > c.w || fabs(c.y) > c.w || fabs(c.z) > c.w) {
        return false;
    }
    rast_vec4 d = rast_vec4_make(c.x / c.w, c.y / c.w, c.z / c.w, 1);
    rast_vec4 win = rast_vec4_mul_mat4(d, m->t);
    *x = win.x;
    *y = win.y;
    return isfinite(*x) && isfinite(*y);
}

/* Move [*lo, *lo + size) inside [0, limit) where it fits. */
static void keep_inside(int *lo, int size, int limit)
{
    if (*lo + size > limit) {
        *lo = limit - size;
    }
    if (*lo < 0) {
        *lo = 0;
    }
}

static rast_label_box place(const rast_label *label, double wx, double wy, int width, int height)
{
    rast_label_box b = {true, 0, 0, 0, 0};
    int n = (int)strlen(label->text);
    b.w = n * RAST_LABEL_ADVANCE - 1 + 2 * RAST_LABEL_PAD + 2;
    b.h = RAST_LABEL_GLYPH_H + 2 * RAST_LABEL_PAD + 2;
    /* The pixel that holds the point, then the box up and to the right of
     * it; image rows count down from the top. */
    int px = (int)floor(fmin(fmax(wx, -1.0), (double)width));
    int py = height - 1 - (int)floor(fmin(fmax(wy, -1.0), (double)height));
    b.x = px + RAST_LABEL_OFFSET;
    b.y = py - RAST_LABEL_OFFSET - b.h + 1;
    keep_inside(&b.x, b.w, width);
    keep_inside(&b.y, b.h, height);
    return b;
}

/* Every label's box, passed to `use` in order (a label not shown too). */
static rast_status each_box(const rast_scene *scene, int width, int height,
                            void (*use)(void *ctx, size_t i, const rast_label_box *b), void *ctx,
                            rast_error *err)
{
    if (scene->label_count == 0) {
        return RAST_OK;
    }
    rast_object_matrices m;
    rast_status st = camera_matrices(scene, &m, err);
    for (size_t i = 0; st == RAST_OK && i < scene->label_count; i++) {
        double x = 0, y = 0;
        rast_label_box b = {false, 0, 0, 0, 0};
        if (window_point(&m, scene->labels[i].at, &x, &y)) {
            b = place(&scene->labels[i], x, y, width, height);
        }
        use(ctx, i, &b);
    }
    return st;
}

static void keep_box(void *ctx, size_t i, const rast_label_box *b)
{
    ((rast_label_box *)ctx)[i] = *b;
}

rast_status rast_label_boxes(const rast_scene *scene, rast_label_box *boxes, rast_error *err)
{
    return each_box(scene, scene->width, scene->height, keep_box, boxes, err);
}

/* Image pixel (x, y), y down, set to rgb when it is in the image. */
static void put(rast_framebuffer *fb, int x, int y, const uint8_t rgb[3])
{
    if (x < 0 || y < 0 || x >= fb->width || y >= fb->height) {
        return;
    }
    uint8_t *p = fb->rgba + 4 * ((size_t)(fb->height - 1 - y) * (size_t)fb->width + (size_t)x);
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
    p[3] = 255;
}

static uint8_t to8(double v)
{
    return (uint8_t)lround(fmin(fmax(v, 0.0), 1.0) * 255.0);
}

static void draw_box(rast_framebuffer *fb, const rast_label_box *b, const rast_label *label)
{
    const uint8_t fill[3] = {RAST_LABEL_FILL, RAST_LABEL_FILL, RAST_LABEL_FILL};
    const uint8_t outline[3] = {RAST_LABEL_OUTLINE, RAST_LABEL_OUTLINE, RAST_LABEL_OUTLINE};
    const uint8_t ink[3] = {to8(label->color.r), to8(label->color.g), to8(label->color.b)};
    for (int y = 0; y < b->h; y++) {
        for (int x = 0; x < b->w; x++) {
            bool edge = x == 0 || y == 0 || x == b->w - 1 || y == b->h - 1;
            put(fb, b->x + x, b->y + y, edge ? outline : fill);
        }
    }
    int left = b->x + 1 + RAST_LABEL_PAD, top = b->y + 1 + RAST_LABEL_PAD;
    for (size_t i = 0; label->text[i] != '\0'; i++) {
        for (int r = 0; r < RAST_LABEL_GLYPH_H; r++) {
            unsigned bits = rast_label_glyph_row(label->text[i], r);
            for (int k = 0; k < RAST_LABEL_GLYPH_W; k++) {
                if (bits & (1u << (RAST_LABEL_GLYPH_W - 1 - k))) {
                    put(fb, left + (int)i * RAST_LABEL_ADVANCE + k, top + r, ink);
                }
            }
        }
    }
}

typedef struct draw_ctx {
    const rast_scene *scene;
    rast_framebuffer *fb;
} draw_ctx;

static void draw_shown(void *ctx, size_t i, const rast_label_box *b)
{
    draw_ctx *d = ctx;
    if (b->shown) {
        draw_box(d->fb, b, &d->scene->labels[i]);
    }
}

rast_status rast_labels_draw(const rast_scene *scene, rast_framebuffer *fb, rast_error *err)
{
    draw_ctx d = {scene, fb};
    return each_box(scene, fb->width, fb->height, draw_shown, &d, err);
}
