/* Cutting an OBJ face into triangles (scene/triangulate.h). */
#include "scene/triangulate.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

/* A corner in the face's plane, in the loop of corners not yet cut off. */
typedef struct scene_tri_corner {
    double x, y;
    uint32_t prev, next;
} scene_tri_corner;

/* Twice the area of a face with no area, against the square of its size. */
#define TRI_FLAT 1e-12
/* The sine of a turn too small to tell from none. */
#define TRI_NO_TURN 1e-10
/* A length too small to tell from none, against the face's size. */
#define TRI_NO_LENGTH 1e-12
#define TRI_TWO_PI    6.283185307179586

void scene_tri_work_free(scene_tri_work *w)
{
    free(w->corner);
    w->corner = NULL;
    w->cap = 0;
}

/* ---- the face's plane ---- */

/* The corners' bounding box: its centre and its largest side. */
static rast_vec3 tri_centre(const rast_vec3 *pos, const uint32_t *corner, size_t n, double *size)
{
    rast_vec3 lo = pos[corner[0]], hi = lo;
    for (size_t i = 1; i < n; i++) {
        rast_vec3 q = pos[corner[i]];
        lo = rast_vec3_make(fmin(lo.x, q.x), fmin(lo.y, q.y), fmin(lo.z, q.z));
        hi = rast_vec3_make(fmax(hi.x, q.x), fmax(hi.y, q.y), fmax(hi.z, q.z));
    }
    *size = fmax(hi.x - lo.x, fmax(hi.y - lo.y, hi.z - lo.z));
    return rast_vec3_scale(rast_vec3_add(lo, hi), 0.5);
}

/* The Newell normal: its length is twice the face's area in its plane, and
 * the face turns counter-clockwise seen from where it points. Measured from
 * o, near the face, to keep the products small. */
static rast_vec3 tri_newell(const rast_vec3 *pos, const uint32_t *corner, size_t n, rast_vec3 o)
{
    rast_vec3 sum = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
        rast_vec3 a = rast_vec3_sub(pos[corner[i]], o);
        rast_vec3 b = rast_vec3_sub(pos[corner[(i + 1) % n]], o);
        sum.x += (a.y - b.y) * (a.z + b.z);
        sum.y += (a.z - b.z) * (a.x + b.x);
        sum.z += (a.x - b.x) * (a.y + b.y);
    }
    return sum;
}

/* Axes u, v of the plane with unit normal nn, so that u x v = nn. */
static void tri_axes(rast_vec3 nn, rast_vec3 *u, rast_vec3 *v)
{
    /* Start from the world axis furthest from the normal. */
    rast_vec3 e = {1, 0, 0};
    if (fabs(nn.y) <= fabs(nn.x) && fabs(nn.y) <= fabs(nn.z)) {
        e = rast_vec3_make(0, 1, 0);
    } else if (fabs(nn.z) <= fabs(nn.x) && fabs(nn.z) <= fabs(nn.y)) {
        e = rast_vec3_make(0, 0, 1);
    }
    rast_vec3 w = rast_vec3_cross(e, nn);
    *u = rast_vec3_scale(w, 1.0 / rast_vec3_length(w));
    *v = rast_vec3_cross(nn, *u);
}

/* ---- convex faces ---- */

/* Add the turn from edge direction (px, py) to (dx, dy) to *turn; false
 * when it turns right or back on itself. */
static bool tri_left_turn(double px, double py, double dx, double dy, double *turn)
{
    double cross = px * dy - py * dx, dot = px * dx + py * dy;
    double scale = hypot(px, py) * hypot(dx, dy);
    if (cross < -TRI_NO_TURN * scale || (cross <= TRI_NO_TURN * scale && dot < 0)) {
        return false;
    }
    *turn += atan2(cross, dot);
    return true;
}

/* Every turn to the left, and once around in all (a star turns twice).
 * Edges of no length do not count. */
static bool tri_convex(const scene_tri_corner *c, size_t n, double tiny)
{
    double fx = 0, fy = 0, px = 0, py = 0, turn = 0;
    size_t edges = 0;
    for (size_t i = 0; i < n; i++) {
        const scene_tri_corner *a = &c[i], *b = &c[(i + 1) % n];
        double dx = b->x - a->x, dy = b->y - a->y;
        if (fabs(dx) <= tiny && fabs(dy) <= tiny) {
            continue;
        }
        if (edges == 0) {
            fx = dx;
            fy = dy;
        } else if (!tri_left_turn(px, py, dx, dy, &turn)) {
            return false;
        }
        px = dx;
        py = dy;
        edges++;
    }
    return edges >= 3 && tri_left_turn(px, py, fx, fy, &turn) && fabs(turn - TRI_TWO_PI) < 1e-6;
}

static size_t tri_fan(size_t n, uint32_t *tri)
{
    for (size_t i = 1; i + 1 < n; i++) {
        tri[3 * (i - 1)] = 0;
        tri[3 * (i - 1) + 1] = (uint32_t)i;
        tri[3 * (i - 1) + 2] = (uint32_t)(i + 1);
    }
    return n - 2;
}

/* ---- ear clipping ---- */

/* Twice the signed area of a b c: positive when it turns left. */
static double tri_area2(const scene_tri_corner *a, const scene_tri_corner *b,
                        const scene_tri_corner *c)
{
    return (b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x);
}

/* b makes no turn between a and c: on their line, or where one of them is. */
static bool tri_no_turn(const scene_tri_corner *a, const scene_tri_corner *b,
                        const scene_tri_corner *c)
{
    double ux = b->x - a->x, uy = b->y - a->y, vx = c->x - b->x, vy = c->y - b->y;
    return fabs(ux * vy - uy * vx) <= TRI_NO_TURN * hypot(ux, uy) * hypot(vx, vy);
}

static bool tri_same_place(const scene_tri_corner *p, const scene_tri_corner *q)
{
    return p->x == q->x && p->y == q->y;
}

/* p in the counter-clockwise triangle a b c, or on its edges. */
static bool tri_covers(const scene_tri_corner *a, const scene_tri_corner *b,
                       const scene_tri_corner *c, const scene_tri_corner *p)
{
    return tri_area2(a, b, p) >= 0 && tri_area2(b, c, p) >= 0 && tri_area2(c, a, p) >= 0;
}

/* Corner b (between a and d) can be cut off: it turns left and no other
 * corner left lies in or on its triangle, but for those at the triangle's
 * own corners. */
static bool tri_is_ear(const scene_tri_corner *c, uint32_t a, uint32_t b, uint32_t d)
{
    const scene_tri_corner *pa = &c[a], *pb = &c[b], *pd = &c[d];
    if (tri_area2(pa, pb, pd) <= 0) {
        return false;
    }
    double x0 = fmin(pa->x, fmin(pb->x, pd->x)), x1 = fmax(pa->x, fmax(pb->x, pd->x));
    double y0 = fmin(pa->y, fmin(pb->y, pd->y)), y1 = fmax(pa->y, fmax(pb->y, pd->y));
    for (uint32_t i = c[d].next; i != a; i = c[i].next) {
        const scene_tri_corner *p = &c[i];
        if (p->x < x0 || p->x > x1 || p->y < y0 || p->y > y1 || tri_same_place(p, pa) ||
            tri_same_place(p, pb) || tri_same_place(p, pd)) {
            continue;
        }
        if (tri_covers(pa, pb, pd, p)) {
            return false;
        }
    }
    return true;
}

static void tri_unlink(scene_tri_corner *c, uint32_t b)
{
    c[c[b].prev].next = c[b].next;
    c[c[b].next].prev = c[b].prev;
}

static void tri_emit(uint32_t *tri, size_t *out, uint32_t a, uint32_t b, uint32_t d)
{
    tri[3 * *out] = a;
    tri[3 * *out + 1] = b;
    tri[3 * *out + 2] = d;
    (*out)++;
}

/* Cut ears until three corners are left. A whole round of the corners left
 * without a cut means none is an ear. */
static scene_tri_result tri_clip(scene_tri_corner *c, size_t n, uint32_t *tri, size_t *count)
{
    for (size_t i = 0; i < n; i++) {
        c[i].prev = (uint32_t)((i + n - 1) % n);
        c[i].next = (uint32_t)((i + 1) % n);
    }
    size_t left = n, fails = 0, out = 0;
    uint32_t b = 1;
    while (left > 3) {
        uint32_t a = c[b].prev, d = c[b].next;
        bool flat = tri_no_turn(&c[a], &c[b], &c[d]);
        if (flat || tri_is_ear(c, a, b, d)) {
            if (!flat) {
                tri_emit(tri, &out, a, b, d);
            }
            tri_unlink(c, b);
            left--;
            fails = 0;
            b = a; /* whose triangle just changed: often an ear now */
        } else if (++fails > left) {
            return SCENE_TRI_STUCK;
        } else {
            b = d;
        }
    }
    uint32_t a = c[b].prev, d = c[b].next;
    if (!tri_no_turn(&c[a], &c[b], &c[d])) {
        if (tri_area2(&c[a], &c[b], &c[d]) < 0) {
            return SCENE_TRI_STUCK;
        }
        tri_emit(tri, &out, a, b, d);
    }
    *count = out;
    return out > 0 ? SCENE_TRI_OK : SCENE_TRI_FLAT;
}

scene_tri_result scene_triangulate(scene_tri_work *w, scene_mem *mem, const rast_vec3 *pos,
                                   const uint32_t *corner, size_t n, uint32_t *tri, size_t *count)
{
    *count = 0;
    if (n == 3) {
        *count = tri_fan(n, tri);
        return SCENE_TRI_OK;
    }
    double size = 0;
    rast_vec3 o = tri_centre(pos, corner, n, &size);
    rast_vec3 nn = tri_newell(pos, corner, n, o);
    double twice_area = rast_vec3_length(nn);
    if (!(twice_area > TRI_FLAT * size * size)) {
        return SCENE_TRI_FLAT;
    }
    if (!scene_reserve(mem, (void **)&w->corner, &w->cap, n, sizeof *w->corner)) {
        return SCENE_TRI_NOMEM;
    }
    rast_vec3 u, v;
    tri_axes(rast_vec3_scale(nn, 1.0 / twice_area), &u, &v);
    for (size_t i = 0; i < n; i++) {
        rast_vec3 q = rast_vec3_sub(pos[corner[i]], o);
        w->corner[i].x = rast_vec3_dot(q, u);
        w->corner[i].y = rast_vec3_dot(q, v);
    }
    if (tri_convex(w->corner, n, TRI_NO_LENGTH * size)) {
        *count = tri_fan(n, tri);
        return SCENE_TRI_OK;
    }
    return tri_clip(w->corner, n, tri, count);
}
