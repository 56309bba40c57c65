/*
 * Clipping in homogeneous clip coordinates (notes §3.2.4).
 *
 * The notes' N maps the frustum onto the cube |x|, |y|, |z| <= 1 after the
 * divide. Before the divide the same cube is the six half-spaces
 * -w <= x, y, z <= w, which need no division and stay right for points
 * behind the eye (w < 0 fails at least one of them: w + x and w - x cannot
 * both be >= 0). N's third column is z' = ((f+n) z + 2fn) / (f - n) and its
 * fourth w' = -z, so at the near plane z = -n: z' = n = w' (the plane
 * w - z = 0), and at the far plane z = -f: z' = -f = -w' (the plane w + z = 0).
 *
 * The rules follow Mesa's clipper (src/gallium/auxiliary/draw/
 * draw_pipe_clip.c, do_clip_tri and do_clip_line), which llvmpipe uses for
 * all six planes when a depth buffer is bound:
 *   - a point is inside a plane when its value is >= 0 (the boundary counts);
 *   - only the planes some vertex fails are visited, in the order right,
 *     left, top, bottom, far (z + w), near (w - z);
 *   - a new vertex on an edge is interpolated starting from whichever end is
 *     nearer the plane (the inside one on a tie), with
 *     t = |d_near| / (|d_in| + |d_out|). The edge gives the same t and the
 *     same start whichever way round it is walked, so two triangles sharing
 *     an edge get bit-identical new vertices and no crack opens;
 *   - colours are interpolated with the same t in clip space, which is what
 *     keeps them perspective-correct later.
 */
#include "pipeline/stages.h"

#include <math.h>
#include <string.h>

double rast_clip_distance(rast_vec4 c, rast_clip_plane plane)
{
    switch (plane) {
    case RAST_PLANE_RIGHT:
        return c.w - c.x;
    case RAST_PLANE_LEFT:
        return c.w + c.x;
    case RAST_PLANE_TOP:
        return c.w - c.y;
    case RAST_PLANE_BOTTOM:
        return c.w + c.y;
    case RAST_PLANE_FAR:
        return c.w + c.z;
    case RAST_PLANE_NEAR:
        return c.w - c.z;
    case RAST_PLANE_COUNT:
        break;
    }
    return NAN;
}

const char *rast_clip_plane_name(rast_clip_plane plane)
{
    static const char *const names[RAST_PLANE_COUNT] = {
        "right (x > w)",   "left (x < -w)", "top (y > w)",
        "bottom (y < -w)", "far (z < -w)",  "near (z > w)",
    };
    return plane < RAST_PLANE_COUNT ? names[plane] : "?";
}

unsigned rast_clip_code(rast_vec4 c)
{
    /* Each plane's distance tested as !(d >= 0) so that NaN counts as
     * outside, and combined without a branch: the vertex stage computes
     * this for every vertex (the loop unrolls, and the switch of
     * rast_clip_distance folds away). */
    unsigned code = 0;
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        code |= (unsigned)!(rast_clip_distance(c, (rast_clip_plane)p) >= 0.0) << p;
    }
    /* x - x is 0 for a finite x and NaN otherwise: one test for all four. */
    bool finite = (c.x - c.x) + (c.y - c.y) + (c.z - c.z) + (c.w - c.w) == 0.0;
    if (!finite || (code == 0 && !(c.w > 0.0))) {
        code |= RAST_CLIP_DEGENERATE;
    }
    return code;
}

/* from + t (to - from), position and colour. */
static void lerp(rast_clip_vertex *dst, double t, const rast_clip_vertex *from,
                 const rast_clip_vertex *to)
{
    dst->clip.x = from->clip.x + t * (to->clip.x - from->clip.x);
    dst->clip.y = from->clip.y + t * (to->clip.y - from->clip.y);
    dst->clip.z = from->clip.z + t * (to->clip.z - from->clip.z);
    dst->clip.w = from->clip.w + t * (to->clip.w - from->clip.w);
    dst->color.r = from->color.r + t * (to->color.r - from->color.r);
    dst->color.g = from->color.g + t * (to->color.g - from->color.g);
    dst->color.b = from->color.b + t * (to->color.b - from->color.b);
    dst->color.a = from->color.a + t * (to->color.a - from->color.a);
}

/* The vertex where the edge prev -> cur (values d_prev, d_cur of opposite
 * inside/outside) meets the plane. Both branches start at the end nearer the
 * plane, so walking the edge backwards gives the same vertex. Returns where
 * the vertex lies along prev -> cur, as t in prev + t (cur - prev) (for the
 * trace: when the vertex is measured from cur, 1 minus that fraction). */
static double edge_intersection(rast_clip_vertex *dst, const rast_clip_vertex *prev, double d_prev,
                                const rast_clip_vertex *cur, double d_cur)
{
    double denom = d_cur - d_prev; /* never 0: the signs differ */
    bool from_prev = d_cur < 0.0 ? !(-d_cur < d_prev) : -d_prev < d_cur;
    if (from_prev) {
        double t = -d_prev / denom;
        lerp(dst, t, prev, cur);
        return t;
    }
    double t = d_cur / denom;
    lerp(dst, t, cur, prev);
    return 1.0 - t;
}

/* One Sutherland-Hodgman pass: the polygon in[0..n-1] (with room for one
 * more) against one plane, recording where each output vertex came from
 * when origin is not NULL. Returns the new vertex count, or SIZE_MAX when a
 * value is not finite. */
static size_t clip_against(rast_clip_plane plane, rast_clip_vertex *in, size_t n,
                           rast_clip_vertex *out, rast_clip_origin *origin)
{
    in[n] = in[0]; /* close the loop without rotating the polygon */
    const rast_clip_vertex *prev = &in[0];
    double d_prev = rast_clip_distance(prev->clip, plane);
    if (!isfinite(d_prev)) {
        return SIZE_MAX;
    }
    size_t m = 0;
    for (size_t i = 1; i <= n; i++) {
        const rast_clip_vertex *cur = &in[i];
        double d_cur = rast_clip_distance(cur->clip, plane);
        if (!isfinite(d_cur) || m + 2 > RAST_CLIP_MAX_VERTICES) {
            return SIZE_MAX;
        }
        bool crosses;
        if (d_prev >= 0.0) {
            if (origin != NULL) {
                origin[m] = (rast_clip_origin){i - 1, -1.0};
            }
            out[m++] = *prev;
            crosses = d_cur < 0.0;
        } else {
            crosses = !(d_cur < 0.0);
        }
        if (crosses) {
            double t = edge_intersection(&out[m], prev, d_prev, cur, d_cur);
            if (origin != NULL) {
                origin[m] = (rast_clip_origin){i - 1, t};
            }
            m++;
        }
        prev = cur;
        d_prev = d_cur;
    }
    return m;
}

size_t rast_clip_polygon_plane(rast_clip_plane plane, const rast_clip_vertex *in, size_t n,
                               rast_clip_vertex out[RAST_CLIP_MAX_VERTICES],
                               rast_clip_origin origin[RAST_CLIP_MAX_VERTICES])
{
    rast_clip_vertex copy[RAST_CLIP_MAX_VERTICES + 1];
    if (n < 3 || n > RAST_CLIP_MAX_VERTICES) {
        return 0;
    }
    memcpy(copy, in, n * sizeof *in);
    size_t m = clip_against(plane, copy, n, out, origin);
    return m == SIZE_MAX ? 0 : m;
}

size_t rast_clip_polygon(const rast_clip_vertex in[3], unsigned planes,
                         rast_clip_vertex out[RAST_CLIP_MAX_VERTICES])
{
    /* Two lists, one slot longer than a polygon can be, swapped per plane. */
    rast_clip_vertex a[RAST_CLIP_MAX_VERTICES + 1], b[RAST_CLIP_MAX_VERTICES + 1];
    rast_clip_vertex *cur = a, *next = b;
    memcpy(a, in, 3 * sizeof *in);
    size_t n = 3;
    for (int p = 0; p < RAST_PLANE_COUNT && n >= 3; p++) {
        if ((planes & (1u << p)) == 0) {
            continue;
        }
        n = clip_against((rast_clip_plane)p, cur, n, next, NULL);
        if (n == SIZE_MAX) {
            return 0; /* NaN or infinity: discard, as Mesa does */
        }
        rast_clip_vertex *tmp = cur;
        cur = next;
        next = tmp;
    }
    if (n < 3) {
        return 0;
    }
    memcpy(out, cur, n * sizeof *cur);
    return n;
}

size_t rast_clip_triangle(const rast_clip_vertex in[3], unsigned planes, bool flat,
                          rast_clip_vertex out[RAST_CLIP_MAX_VERTICES])
{
    size_t n = rast_clip_polygon(in, planes, out);
    if (n >= 3 && flat) {
        out[0].color = in[2].color;
    }
    return n;
}

bool rast_clip_segment(const rast_clip_vertex *a, const rast_clip_vertex *b, unsigned code_a,
                       unsigned code_b, rast_clip_vertex out[2])
{
    if (((code_a | code_b) & RAST_CLIP_DEGENERATE) != 0 ||
        (code_a & code_b & RAST_CLIP_PLANES_MASK) != 0) {
        return false; /* wholly outside one plane, or not drawable */
    }
    unsigned planes = (code_a | code_b) & RAST_CLIP_PLANES_MASK;
    /* t0 cuts from a's end, t1 from b's; each plane fails at most one end. */
    double t0 = 0.0, t1 = 0.0;
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        if ((planes & (1u << p)) == 0) {
            continue;
        }
        double d0 = rast_clip_distance(a->clip, (rast_clip_plane)p);
        double d1 = rast_clip_distance(b->clip, (rast_clip_plane)p);
        if (!isfinite(d0) || !isfinite(d1)) {
            return false;
        }
        if (d1 < 0.0) {
            double t = d1 / (d1 - d0);
            t1 = t > t1 ? t : t1;
        }
        if (d0 < 0.0) {
            double t = d0 / (d0 - d1);
            t0 = t > t0 ? t : t0;
        }
        if (t0 + t1 >= 1.0) {
            return false; /* the cuts meet: nothing is left */
        }
    }
    if (code_a != 0) {
        lerp(&out[0], t0, a, b);
    } else {
        out[0] = *a;
    }
    if (code_b != 0) {
        lerp(&out[1], t1, b, a);
    } else {
        out[1] = *b;
    }
    return true;
}
