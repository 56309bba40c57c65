/*
 * rast/labels.h - text labels on a picture: names written next to points
 * of the scene (`label "O" at 0 0 0`, docs/scene-format.md), so that a
 * figure says which point is which.
 *
 * A label is not part of the 3D scene: its point goes through the camera
 * and the viewport like a vertex (notes §3.2.4: clip coordinates, the divide
 * by w, T), and the label is then drawn flat in window space after every
 * object, with a small built-in bitmap font, on a dark box with a light
 * outline so that it reads on any colour. A label whose point lies outside
 * the clipping volume is not drawn. OpenGL has no call for such text, so the
 * OSMesa comparison masks each label's box (docs/validation.md).
 *
 * The font: printable ASCII (32 to 126), each glyph 5 x 7 pixels above the
 * baseline and 2 below it for descenders (g j p q y , ;), in a cell 6 pixels
 * wide.
 */
#ifndef RAST_LABELS_H
#define RAST_LABELS_H

#include "rast/image.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stdbool.h>

/* The glyph cell and the box around a label's text. */
#define RAST_LABEL_GLYPH_W 5
#define RAST_LABEL_GLYPH_H 9 /* 7 above the baseline, 2 below */
#define RAST_LABEL_ADVANCE 6
#define RAST_LABEL_PAD     2 /* between the text and the outline */
/* The box's lower-left corner is this far right of and above the point. */
#define RAST_LABEL_OFFSET 4

/* The box's fill and outline (8-bit grey levels), and the least contrast
 * ratio a label's text colour must have against the fill: the WCAG 2 ratio
 * (L1 + 0.05) / (L2 + 0.05) of the relative luminances of the two colours
 * as the PNG shows them (rast_label_luminance). */
#define RAST_LABEL_FILL         0x14
#define RAST_LABEL_OUTLINE      0xd8
#define RAST_LABEL_MIN_CONTRAST 4.5

/* Whether the font has a glyph for c (printable ASCII, the space too). */
bool rast_label_glyph_known(char c);
/* Row r (0 at the top, RAST_LABEL_GLYPH_H rows) of c's glyph: bit 4 is the
 * leftmost of its 5 columns. 0 for a character the font does not have. */
unsigned rast_label_glyph_row(char c, int r);
/* The relative luminance of a colour as a screen shows the picture: its
 * values are what the PNG holds, sRGB-encoded, so each is decoded to linear
 * light and L = 0.2126 R + 0.7152 G + 0.0722 B. */
double rast_label_luminance(rast_color c);
/* The contrast ratio of a text colour against the box's fill. */
double rast_label_contrast(rast_color text);

/* Where a label is drawn: its box in image coordinates (y down, the top
 * left pixel at x, y; w x h pixels, outline included), or shown false when
 * its point is outside the clipping volume. The box is moved inside the
 * image when it would stick out of it (an image too small for it shows
 * what fits). */
typedef struct rast_label_box {
    bool shown;
    int x, y, w, h;
} rast_label_box;

/* The boxes of the scene's labels, one per label, in order. */
rast_status rast_label_boxes(const rast_scene *scene, rast_label_box *boxes, rast_error *err);

/* Draw the scene's labels over the picture in fb (after the 3D pass). */
rast_status rast_labels_draw(const rast_scene *scene, rast_framebuffer *fb, rast_error *err);

#endif
