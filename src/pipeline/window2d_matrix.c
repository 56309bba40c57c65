/*
 * The matrices of a 2D camera (chapter 1, docs/pipeline.md "2D scenes"):
 * the notes' stages T_w, (R,) S, T_v of §1.2 and example 3, the
 * subviewport of §1.3, and how the pipeline draws the result.
 *
 * The notes' product M = T_w . S . T_v takes the world window onto the
 * viewport in normalised device coordinates (NDC, the unit square of the
 * scene's viewport). The pipeline needs clip coordinates whose cube is the
 * window, so that clipping against the cube is clipping against the window,
 * as OpenGL's glOrtho makes it: V takes the NDC viewport onto the cube's x
 * and y, and T is the notes' viewport matrix (§3.2.4) of the viewport's own
 * pixels. So clip = P . M . V and window = clip . T; z stays 0.
 */
#include "pipeline/stages.h"

#include "rast/projection.h"

/* The 2D homogeneous matrix (x, y, 1) . m as a 4x4 on (x, y, z, 1): z is
 * kept as it is. */
static rast_mat4 embed(rast_mat3 a)
{
    rast_mat4 m = rast_mat4_identity();
    int at[3] = {0, 1, 3};
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            m.m[at[r]][at[c]] = a.m[r][c];
        }
    }
    return m;
}

/* V: [xmin, xmax] x [ymin, ymax] onto [-1, 1]^2. */
static rast_mat4 onto_cube(rast_rect2 r)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = 2.0 / (r.xmax - r.xmin);
    m.m[1][1] = 2.0 / (r.ymax - r.ymin);
    m.m[3][0] = -(r.xmax + r.xmin) / (r.xmax - r.xmin);
    m.m[3][1] = -(r.ymax + r.ymin) / (r.ymax - r.ymin);
    return m;
}

/* The rotated window as the maths of rast/viewing2d.h takes it: A is the
 * lower left corner, AB runs along x. */
static rast_rotated_window rotated_of(const rast_window2d *w)
{
    return rast_rotated_window_make(w->corner[0], w->corner[1], w->corner[2], w->corner[3], 0, 1);
}

/* The window's own frame, where clip2d works: the world for an
 * axis-aligned window; after T_w . R for a turned one, where the window is
 * the axis-aligned rectangle its corners land on. */
static rast_status clip_frame(const rast_window2d *w, rast_window2d_matrix *m)
{
    if (!w->rotated) {
        m->to_frame = rast_mat3_identity();
        m->frame_window = w->window;
        return RAST_OK;
    }
    m->to_frame = rast_mat3_mul(m->t_w, m->r);
    rast_vec2 c[4];
    rast_status st = rast_mat3_apply_points(m->to_frame, w->corner, c, 4);
    rast_rect2 box = {c[0].x, c[0].y, c[0].x, c[0].y};
    for (int k = 1; k < 4; k++) {
        box.xmin = c[k].x < box.xmin ? c[k].x : box.xmin;
        box.ymin = c[k].y < box.ymin ? c[k].y : box.ymin;
        box.xmax = c[k].x > box.xmax ? c[k].x : box.xmax;
        box.ymax = c[k].y > box.ymax ? c[k].y : box.ymax;
    }
    m->frame_window = box;
    return st;
}

/* The viewport the window goes onto: as given, or its subviewport with the
 * window's aspect ratio (§1.3; a turned window's aspect is |AB| / |AD|). */
static rast_status target_viewport(const rast_window2d *w, rast_rect2 *out)
{
    if (!w->subviewport) {
        *out = w->viewport;
        return RAST_OK;
    }
    rast_rect2 shape = w->window;
    if (w->rotated) {
        double ab = rast_vec2_length(rast_vec2_sub(w->corner[1], w->corner[0]));
        double ad = rast_vec2_length(rast_vec2_sub(w->corner[3], w->corner[0]));
        shape = rast_rect2_make(0.0, 0.0, ab, ad);
    }
    return rast_rect2_subviewport(shape, w->viewport, w->align_x, w->align_y, out);
}

static rast_status stages_of(const rast_window2d *w, rast_window2d_matrix *m)
{
    rast_status st = target_viewport(w, &m->viewport);
    if (st == RAST_OK && w->rotated) {
        rast_rotated_window rw = rotated_of(w);
        rast_rotated_window_stages s;
        st = rast_rotated_window_stages_make(&rw, m->viewport, &s);
        m->t_w = s.t_w;
        m->r = s.r;
        m->s = s.s;
        m->t_v = s.t_v;
    } else if (st == RAST_OK) {
        m->r = rast_mat3_identity();
        st = rast_mat3_window_tw(w->window, &m->t_w);
        if (st == RAST_OK) {
            st = rast_mat3_window_scale(w->window, m->viewport, &m->s);
        }
        if (st == RAST_OK) {
            st = rast_mat3_viewport_tv(m->viewport, &m->t_v);
        }
    }
    return st;
}

rast_status rast_window2d_matrix_of(const rast_scene *scene, rast_window2d_matrix *out,
                                    rast_error *err)
{
    const rast_camera *cam = &scene->camera;
    const rast_window2d *w = &cam->view2d;
    rast_window2d_matrix m;
    m.rotated = w->rotated;
    rast_status st = stages_of(w, &m);
    if (st == RAST_OK) {
        st = clip_frame(w, &m);
    }
    if (st != RAST_OK) {
        return rast_error_at_loc(err, st, cam->loc,
                                 "camera: no 2D viewing transformation for this window and "
                                 "viewport (an empty or degenerate window or viewport)");
    }
    m.product = rast_mat3_mul(rast_mat3_mul(rast_mat3_mul(m.t_w, m.r), m.s), m.t_v);
    m.keep = embed(m.product);
    m.onto_cube = onto_cube(m.viewport);
    /* The viewport's pixels: the NDC rectangle inside the scene's viewport. */
    const rast_viewport *vp = &scene->viewport;
    double left = vp->x0 - vp->w / 2.0, bottom = vp->y0 - vp->h / 2.0;
    double pw = vp->w * (m.viewport.xmax - m.viewport.xmin);
    double ph = vp->h * (m.viewport.ymax - m.viewport.ymin);
    m.pixels =
        rast_rect2_make(left + vp->w * m.viewport.xmin, bottom + vp->h * m.viewport.ymin,
                        left + vp->w * m.viewport.xmin + pw, bottom + vp->h * m.viewport.ymin + ph);
    m.t = rast_mat4_viewport(pw, ph, vp->zr, m.pixels.xmin + pw / 2.0, m.pixels.ymin + ph / 2.0);
    if (!rast_mat4_is_finite(m.keep) || !rast_mat4_is_finite(m.onto_cube) ||
        !rast_mat4_is_finite(m.t)) {
        return rast_error_at_loc(err, RAST_EINVAL, cam->loc,
                                 "camera: the 2D viewing transformation is not finite");
    }
    *out = m;
    return RAST_OK;
}
