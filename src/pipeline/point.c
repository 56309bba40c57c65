/*
 * Points of size 1, as llvmpipe draws them for OpenGL's legacy (non-sprite)
 * points (src/gallium/drivers/llvmpipe/lp_setup_point.c, try_setup_point,
 * the legacy_points branch: a compatibility context without point sprites
 * and without multisampling).
 *
 * GL 2.1 §3.4 draws a size-1 point as the pixel (floor(x), floor(y)) that
 * holds its window position. llvmpipe finds it in its y-down coordinates:
 *   px = util_iround(256 x) >> 8,  py = (util_iround(256 y_down) - 1) >> 8,
 * the -1 being its bottom_edge_rule adjustment, so that a point exactly on
 * a row boundary goes to the row above it in y-down terms, i.e. the row
 * whose bottom edge it is on with y up. util_iround rounds halves away from
 * zero. llvmpipe's window coordinates are floats: the position is rounded
 * to float first, so a tie written with more digits than a float holds is
 * the tie. The rectangle is the single pixel; depth and colour are the
 * vertex's.
 *
 * Points are not clipped, only rejected: one outside any of the six planes
 * is not drawn (draw_pipe_clip.c clip_point), and a point inside the volume
 * whose pixel falls outside the framebuffer draws nothing.
 */
#include "pipeline/stages.h"

#include "pipeline/color.h"
#include "pipeline/fixed.h"

/* util_iround(256 v) on llvmpipe's float v: (int)(f + 0.5f) for f >= 0,
 * (int)(f - 0.5f) below, with f = 256 v and the half added in float. */
static int64_t snap_away(float v)
{
    float f = (float)RAST_SUBPIXEL_ONE * v;
    float r = f >= 0.0f ? f + 0.5f : f - 0.5f;
    return (int64_t)r;
}

rast_setup_result rast_setup_point(const rast_window_vertex *v, int fb_height, rast_setup_prim *out)
{
    if (!rast_window_coord_ok(v->x) || !rast_window_coord_ok(v->y)) {
        return RAST_SETUP_OUT_OF_RANGE;
    }
    /* llvmpipe's vertex is floats, y down: each coordinate rounded once. */
    float x = (float)v->x, y_down = (float)((double)fb_height - v->y);
    int64_t px = rast_floor_div_subpixel(snap_away(x));
    int64_t py_down = rast_floor_div_subpixel(snap_away(y_down) - 1);
    int64_t row = (int64_t)fb_height - 1 - py_down;

    out->edge_count = 0; /* the box is the whole point */
    out->max_step = 0;
    out->x0 = px;
    out->x1 = px + 1;
    out->y0 = row;
    out->y1 = row + 1;
    out->covered = true; /* its one pixel */
    out->cover = 1;
    rast_shade_setup *s = &out->shade;
    s->z = (rast_attr_plane){v->z, 0.0, 0.0};
    s->oow = (rast_attr_plane){v->oow, 0.0, 0.0};
    s->constant_mask = 0xfu;
    rast_color_to_rgba8(v->color, s->constant);
    for (int i = 0; i < 4; i++) {
        s->cw[i] = (rast_attr_plane){0.0, 0.0, 0.0};
    }
    return RAST_SETUP_OK;
}
