/*
 * Clipping and shielding against a rectangular window (notes §1.4):
 * Liang-Barsky lines, their complement (shielding) and Sutherland-Hodgman
 * polygons, from rast/clip2d.h.
 */
#include "check.h"

#include "rast/clip2d.h"
#include "rast/viewing2d.h"

#include <math.h>

#define TOL 1e-12

static rast_segment2 seg(double x0, double y0, double x1, double y1)
{
    return rast_segment2_make(rast_vec2_make(x0, y0), rast_vec2_make(x1, y1));
}

static double length(rast_segment2 s)
{
    return hypot(s.p1.x - s.p0.x, s.p1.y - s.p0.y);
}

/* Clip s against the unit square and expect the visible part `want`. */
static void expect_clip(rast_segment2 s, rast_segment2 want)
{
    bool visible = false;
    rast_segment2 out;
    assert_ok(rast_clip2d_line(rast_rect2_unit(), s, &visible, &out));
    assert_true(visible);
    assert_vec2_near(out.p0, want.p0, TOL);
    assert_vec2_near(out.p1, want.p1, TOL);
}

static void expect_invisible(rast_rect2 w, rast_segment2 s)
{
    bool visible = true;
    rast_segment2 out = seg(7, 7, 7, 7);
    assert_ok(rast_clip2d_line(w, s, &visible, &out));
    assert_false(visible);
    assert_vec2_near(out.p0, rast_vec2_make(7, 7), 0); /* untouched */
}

static void clip2d_line_inside(void **state)
{
    (void)state;
    rast_segment2 s = seg(0.1, 0.2, 0.9, 0.7);
    expect_clip(s, s);
    bool visible;
    double t0, t1;
    assert_ok(rast_clip2d_line_params(rast_rect2_unit(), s, &visible, &t0, &t1));
    assert_true(visible);
    assert_near(t0, 0, 0);
    assert_near(t1, 1, 0);
}

static void clip2d_line_outside(void **state)
{
    (void)state;
    rast_rect2 w = rast_rect2_unit();
    expect_invisible(w, seg(-2, 0.5, -1, 0.5));    /* left of the window */
    expect_invisible(w, seg(0.2, 1.5, 0.8, 3));    /* above it */
    expect_invisible(w, seg(3, -1, 3, 2));         /* right, parallel to the edge */
    expect_invisible(w, seg(-0.5, 0.9, 0.1, 1.6)); /* passes the corner (0,1) outside */
    expect_invisible(w, seg(1.5, 0.7, 0.7, 1.5));  /* x + y = 2.2 passes the corner (1,1) */
}

static void clip2d_line_crosses_each_edge(void **state)
{
    (void)state;
    expect_clip(seg(0.5, 0.5, -1, 0.5), seg(0.5, 0.5, 0, 0.5)); /* left */
    expect_clip(seg(0.5, 0.5, 3, 0.5), seg(0.5, 0.5, 1, 0.5));  /* right */
    expect_clip(seg(0.5, 0.5, 0.5, -2), seg(0.5, 0.5, 0.5, 0)); /* bottom */
    expect_clip(seg(0.5, 0.5, 0.5, 5), seg(0.5, 0.5, 0.5, 1));  /* top */
    expect_clip(seg(-1, 0.25, 3, 0.75), seg(0, 0.375, 1, 0.5)); /* left and right */
    expect_clip(seg(0.25, -1, 0.75, 3), seg(0.375, 0, 0.5, 1)); /* bottom and top */
    expect_clip(seg(-0.5, 0.5, 0.5, 1.5), seg(0, 1, 0, 1));     /* meets the corner (0,1) only */
}

static void clip2d_line_through_corners(void **state)
{
    (void)state;
    expect_clip(seg(-1, -1, 2, 2), seg(0, 0, 1, 1)); /* the diagonal, corner to corner */
    expect_clip(seg(2, -1, -1, 2), seg(1, 0, 0, 1)); /* the other one, reversed */
    /* touching one corner only: a single visible point */
    expect_clip(seg(-1, 1, 1, -1), seg(0, 0, 0, 0));
    expect_clip(seg(0, 2, 2, 0), seg(1, 1, 1, 1));
}

static void clip2d_line_touches_edge(void **state)
{
    (void)state;
    /* The boundary belongs to the window. */
    expect_clip(seg(0, -1, 0, 2), seg(0, 0, 0, 1));         /* along the left edge */
    expect_clip(seg(-3, 1, 0.5, 1), seg(0, 1, 0.5, 1));     /* along the top edge */
    expect_clip(seg(-1, 0.5, 0, 0.5), seg(0, 0.5, 0, 0.5)); /* ends on the edge */
    expect_clip(seg(1, 0.5, 1, 0.5), seg(1, 0.5, 1, 0.5));  /* a point on the edge */
    /* and just beyond it is outside */
    expect_invisible(rast_rect2_unit(), seg(-1, 0.5, -1e-12, 0.5));
    expect_invisible(rast_rect2_unit(), seg(-1e-12, -1, -1e-12, 2));
}

static void clip2d_line_zero_length(void **state)
{
    (void)state;
    expect_clip(seg(0.3, 0.4, 0.3, 0.4), seg(0.3, 0.4, 0.3, 0.4));
    expect_invisible(rast_rect2_unit(), seg(1.5, 0.4, 1.5, 0.4));
    rast_segment2 pieces[2];
    size_t n = 9;
    assert_ok(rast_shield2d_line(rast_rect2_unit(), seg(0.3, 0.4, 0.3, 0.4), pieces, &n));
    assert_int_equal(n, 0);
    assert_ok(rast_shield2d_line(rast_rect2_unit(), seg(1.5, 0.4, 1.5, 0.4), pieces, &n));
    assert_int_equal(n, 1);
    assert_vec2_near(pieces[0].p0, rast_vec2_make(1.5, 0.4), 0);
}

static void clip2d_line_other_window(void **state)
{
    (void)state;
    /* A window away from the origin, crossing from the left edge to the top. */
    rast_rect2 w = rast_rect2_make(2, -1, 6, 3);
    bool visible;
    rast_segment2 out;
    assert_ok(rast_clip2d_line(w, seg(0, 0, 8, 4), &visible, &out));
    assert_true(visible);
    assert_vec2_near(out.p0, rast_vec2_make(2, 1), TOL);
    assert_vec2_near(out.p1, rast_vec2_make(6, 3), TOL);
}

static void clip2d_degenerate_window(void **state)
{
    (void)state;
    const rast_rect2 bad[] = {{0, 0, 0, 1}, {0, 0, 1, 0}, {1, 0, 0, 1}, {0, NAN, 1, 1}};
    rast_vec2 tri[3] = {{0, 0}, {1, 0}, {0, 1}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        bool visible = true;
        rast_segment2 out = seg(7, 7, 7, 7);
        rast_segment2 pieces[2];
        rast_vec2 poly[12];
        size_t n = 9;
        assert_int_equal(rast_clip2d_line(bad[i], seg(0, 0, 1, 1), &visible, &out),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_shield2d_line(bad[i], seg(0, 0, 1, 1), pieces, &n), RAST_EDEGENERATE);
        assert_int_equal(rast_clip2d_polygon(bad[i], tri, 3, poly, 12, &n), RAST_EDEGENERATE);
        assert_true(visible);
        assert_int_equal(n, 9);
        assert_vec2_near(out.p0, rast_vec2_make(7, 7), 0);
    }
    bool visible;
    rast_segment2 out;
    assert_int_equal(rast_clip2d_line(rast_rect2_unit(), seg(0, NAN, 1, 1), &visible, &out),
                     RAST_EINVAL);
    assert_int_equal(rast_clip2d_line(rast_rect2_unit(), seg(-1e308, 0, 1e308, 0), &visible, &out),
                     RAST_EINVAL);
    rast_vec2 nan_tri[3] = {{0, 0}, {1, NAN}, {0, 1}};
    rast_vec2 poly[12];
    size_t n;
    assert_int_equal(rast_clip2d_polygon(rast_rect2_unit(), nan_tri, 3, poly, 12, &n), RAST_EINVAL);
}

/* The shielded pieces, then the clipped segment: together they are the segment. */
static void expect_shield(rast_segment2 s, size_t want_n)
{
    rast_rect2 w = rast_rect2_unit();
    rast_segment2 pieces[2];
    size_t n = 9;
    assert_ok(rast_shield2d_line(w, s, pieces, &n));
    assert_int_equal(n, want_n);
    bool visible;
    rast_segment2 in;
    assert_ok(rast_clip2d_line(w, s, &visible, &in));
    double total = visible ? length(in) : 0.0;
    for (size_t i = 0; i < n; i++) {
        total += length(pieces[i]);
    }
    assert_near(total, length(s), 1e-12);
    if (!visible) {
        assert_vec2_near(pieces[0].p0, s.p0, 0); /* all of it */
        assert_vec2_near(pieces[0].p1, s.p1, 0);
        return;
    }
    /* a piece before the clipped part, from p0 to where it starts ... */
    size_t i = 0;
    if (in.p0.x != s.p0.x || in.p0.y != s.p0.y) {
        assert_vec2_near(pieces[i].p0, s.p0, 0);
        assert_vec2_near(pieces[i].p1, in.p0, 0);
        i++;
    }
    /* ... and one after it, from where it ends to p1 */
    if (in.p1.x != s.p1.x || in.p1.y != s.p1.y) {
        assert_vec2_near(pieces[i].p0, in.p1, 0);
        assert_vec2_near(pieces[i].p1, s.p1, 0);
        i++;
    }
    assert_int_equal(i, n);
}

static void shield2d_line_is_the_complement(void **state)
{
    (void)state;
    expect_shield(seg(0.1, 0.1, 0.9, 0.9), 0); /* inside: nothing shielded */
    expect_shield(seg(-2, 0.5, -1, 0.5), 1);   /* outside: all of it */
    expect_shield(seg(0.5, 0.5, 2, 0.5), 1);   /* out through the right edge */
    expect_shield(seg(-1, 0.25, 3, 0.75), 2);  /* through and through */
    expect_shield(seg(-1, 1, 1, -1), 2);       /* touching a corner */
    expect_shield(seg(0, -1, 0, 2), 2);        /* along an edge */
    rast_segment2 pieces[2];
    size_t n;
    assert_ok(rast_shield2d_line(rast_rect2_unit(), seg(-1, 0.25, 3, 0.75), pieces, &n));
    assert_vec2_near(pieces[0].p1, rast_vec2_make(0, 0.375), TOL);
    assert_vec2_near(pieces[1].p0, rast_vec2_make(1, 0.5), TOL);
}

/* Twice the signed area (shoelace). */
static double area2(const rast_vec2 *p, size_t n)
{
    double a = 0;
    for (size_t i = 0; i < n; i++) {
        rast_vec2 q = p[(i + 1) % n];
        a += p[i].x * q.y - q.x * p[i].y;
    }
    return a;
}

/* `got` is `want` up to where the cycle starts. */
static void expect_cycle(const rast_vec2 *got, size_t n_got, const rast_vec2 *want, size_t n)
{
    assert_int_equal(n_got, n);
    size_t start = n;
    for (size_t s = 0; s < n && start == n; s++) {
        if (fabs(got[s].x - want[0].x) <= TOL && fabs(got[s].y - want[0].y) <= TOL) {
            start = s;
        }
    }
    assert_true(start < n);
    for (size_t i = 0; i < n; i++) {
        assert_vec2_near(got[(start + i) % n], want[i], TOL);
    }
}

static void clip2d_polygon_triangle_over_corner(void **state)
{
    (void)state;
    /* The hypotenuse x + y = 1.8 cuts off the corner (1, 1): a pentagon. */
    rast_vec2 tri[3] = {{0.4, 0.4}, {1.4, 0.4}, {0.4, 1.4}};
    rast_vec2 out[RAST_CLIP2D_POLYGON_MAX(3)];
    size_t n;
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), tri, 3, out, 12, &n));
    rast_vec2 want[5] = {{0.4, 0.4}, {1, 0.4}, {1, 0.8}, {0.8, 1}, {0.4, 1}};
    expect_cycle(out, n, want, 5);
    assert_near(area2(out, n) / 2, 0.34, TOL);
    /* A larger triangle that covers the corner: the square [0.4, 1]^2. */
    rast_vec2 big[3] = {{0.4, 0.4}, {2, 0.4}, {0.4, 2}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), big, 3, out, 12, &n));
    rast_vec2 square[4] = {{0.4, 0.4}, {1, 0.4}, {1, 1}, {0.4, 1}};
    expect_cycle(out, n, square, 4);
}

static void clip2d_polygon_inside_outside(void **state)
{
    (void)state;
    rast_vec2 in[4] = {{0.1, 0.1}, {0.9, 0.2}, {0.8, 0.9}, {0, 1}}; /* one vertex on a corner */
    rast_vec2 out[16];
    size_t n;
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), in, 4, out, 16, &n));
    expect_cycle(out, n, in, 4);
    rast_vec2 far[4] = {{2, 2}, {3, 2}, {3, 3}, {2, 3}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), far, 4, out, 16, &n));
    assert_int_equal(n, 0);
    /* Outside but wrapped round a corner: still nothing. */
    rast_vec2 ell[6] = {{-1, -1}, {2, -1}, {2, -0.5}, {-0.5, -0.5}, {-0.5, 2}, {-1, 2}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), ell, 6, out, 24, &n));
    assert_int_equal(n, 0);
    /* Around the whole window: the window itself. */
    rast_vec2 around[3] = {{-1, -1}, {5, -1}, {-1, 5}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), around, 3, out, 12, &n));
    rast_vec2 window[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    expect_cycle(out, n, window, 4);
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), around, 0, out, 0, &n));
    assert_int_equal(n, 0);
}

static void clip2d_polygon_concave(void **state)
{
    (void)state;
    /* An arch: two legs inside, joined above the window. The clip is the two
     * legs, joined along y = 1 by an edge and its way back (zero area). */
    rast_vec2 arch[8] = {{0.2, 0.2}, {0.4, 0.2}, {0.4, 1.2}, {0.6, 1.2},
                         {0.6, 0.2}, {0.8, 0.2}, {0.8, 1.4}, {0.2, 1.4}};
    rast_vec2 out[32];
    size_t n;
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), arch, 8, out, 32, &n));
    rast_vec2 want[8] = {{0.2, 0.2}, {0.4, 0.2}, {0.4, 1}, {0.6, 1},
                         {0.6, 0.2}, {0.8, 0.2}, {0.8, 1}, {0.2, 1}};
    expect_cycle(out, n, want, 8);
    assert_near(area2(out, n) / 2, 2 * 0.2 * 0.8, TOL);
    /* A U whose legs leave through the top: no sliver this time. */
    rast_vec2 u[8] = {{0.2, 0.2}, {0.8, 0.2}, {0.8, 1.5}, {0.6, 1.5},
                      {0.6, 0.4}, {0.4, 0.4}, {0.4, 1.5}, {0.2, 1.5}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), u, 8, out, 32, &n));
    assert_int_equal(n, 8);
    assert_near(area2(out, n) / 2, 0.6 * 0.2 + 2 * 0.2 * 0.6, TOL);
    /* A C-shaped ring round the window, open on the right, misses it: the
     * result is not empty but has no area, all of it on the left edge. */
    rast_vec2 ring[12] = {{2, 0.6},     {2, 2},      {-1, 2},    {-1, -1},
                          {2, -1},      {2, 0.4},    {1.5, 0.4}, {1.5, -0.5},
                          {-0.5, -0.5}, {-0.5, 1.5}, {1.5, 1.5}, {1.5, 0.6}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), ring, 12, out, 32, &n));
    assert_true(n > 0);
    assert_near(area2(out, n), 0, TOL);
    for (size_t i = 0; i < n; i++) {
        assert_near(out[i].x, 0, 0);
    }
}

/* The bound: 2n is not enough, 4n is; a short buffer is reported. */
static void clip2d_polygon_capacity(void **state)
{
    (void)state;
    /* Each edge of this triangle cuts one corner of the square: a heptagon. */
    rast_vec2 tri[3] = {{-0.9, -0.9}, {0.3, 1.6}, {1.6, 0.3}};
    rast_vec2 out[RAST_CLIP2D_POLYGON_MAX(4)];
    size_t n = 0;
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), tri, 3, out, RAST_CLIP2D_POLYGON_MAX(3), &n));
    assert_int_equal(n, 7);
    out[6] = rast_vec2_make(42, 42);
    assert_int_equal(rast_clip2d_polygon(rast_rect2_unit(), tri, 3, out, 6, &n), RAST_ELIMIT);
    assert_int_equal(n, 7);                              /* what it needs */
    assert_vec2_near(out[6], rast_vec2_make(42, 42), 0); /* nothing written past the end */
    /* A self-crossing quadrilateral that clips to 11 vertices (> 2n = 8). */
    rast_vec2 quad[4] = {{1.5, 0.4}, {-8.3, 5}, {5.6, -3.1}, {-11.9, 8.8}};
    assert_ok(rast_clip2d_polygon(rast_rect2_unit(), quad, 4, out, RAST_CLIP2D_POLYGON_MAX(4), &n));
    assert_int_equal(n, 11);
    for (size_t i = 0; i < n; i++) {
        assert_true(rast_rect2_contains(rast_rect2_unit(), out[i]));
    }
}

/* Distance of p from the line through s, relative to the segment's size. */
static double off_line(rast_segment2 s, rast_vec2 p)
{
    double dx = s.p1.x - s.p0.x, dy = s.p1.y - s.p0.y;
    double len = hypot(dx, dy);
    if (len == 0) {
        return hypot(p.x - s.p0.x, p.y - s.p0.y);
    }
    return fabs(dx * (p.y - s.p0.y) - dy * (p.x - s.p0.x)) / len;
}

static bool strictly_inside(rast_rect2 w, rast_vec2 p, double margin)
{
    return p.x > w.xmin + margin && p.x < w.xmax - margin && p.y > w.ymin + margin &&
           p.y < w.ymax - margin;
}

static rast_vec2 random_point(rast_test_rng *rng)
{
    return rast_vec2_make(rast_test_rng_uniform(rng, -2, 3), rast_test_rng_uniform(rng, -2, 3));
}

static void check_random_segment(rast_rect2 w, rast_segment2 s)
{
    bool visible;
    rast_segment2 c;
    assert_ok(rast_clip2d_line(w, s, &visible, &c));
    rast_segment2 pieces[2];
    size_t n;
    assert_ok(rast_shield2d_line(w, s, pieces, &n));
    double total = 0;
    if (visible) {
        assert_true(rast_rect2_contains(w, c.p0));
        assert_true(rast_rect2_contains(w, c.p1));
        assert_true(off_line(s, c.p0) <= 1e-12);
        assert_true(off_line(s, c.p1) <= 1e-12);
        total += length(c);
    } else {
        for (int k = 0; k <= 64; k++) { /* no sample of it is inside */
            double t = k / 64.0;
            rast_vec2 p = {s.p0.x + t * (s.p1.x - s.p0.x), s.p0.y + t * (s.p1.y - s.p0.y)};
            assert_false(strictly_inside(w, p, 1e-9));
        }
    }
    for (size_t i = 0; i < n; i++) {
        rast_vec2 mid = {(pieces[i].p0.x + pieces[i].p1.x) / 2,
                         (pieces[i].p0.y + pieces[i].p1.y) / 2};
        assert_false(strictly_inside(w, mid, 1e-9));
        total += length(pieces[i]);
    }
    assert_near(total, length(s), 1e-12);
}

static void clip2d_line_random_property(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(1401);
    rast_rect2 w = rast_rect2_make(-0.25, 0.125, 1.5, 1);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        check_random_segment(w, rast_segment2_make(random_point(&rng), random_point(&rng)));
        /* one end on the boundary: the exact cases rounding likes to break */
        rast_vec2 on = {w.xmin, rast_test_rng_uniform(&rng, w.ymin, w.ymax)};
        check_random_segment(w, rast_segment2_make(on, random_point(&rng)));
    }
}

static void clip2d_polygon_random_property(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(1402);
    rast_rect2 w = rast_rect2_make(-0.25, 0.125, 1.5, 1);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        size_t n = 3 + (size_t)rast_test_rng_uniform(&rng, 0, 10);
        rast_vec2 in[12], out[RAST_CLIP2D_POLYGON_MAX(12)], again[RAST_CLIP2D_POLYGON_MAX(48)];
        for (size_t k = 0; k < n; k++) {
            in[k] = random_point(&rng);
        }
        size_t m, m2;
        assert_ok(rast_clip2d_polygon(w, in, n, out, RAST_CLIP2D_POLYGON_MAX(n), &m));
        assert_true(m <= RAST_CLIP2D_POLYGON_MAX(n));
        for (size_t k = 0; k < m; k++) {
            assert_true(rast_rect2_contains(w, out[k]));
        }
        /* Clipping is idempotent: what is already inside keeps its area. */
        assert_ok(rast_clip2d_polygon(w, out, m, again, RAST_CLIP2D_POLYGON_MAX(m), &m2));
        assert_near(area2(again, m2), area2(out, m), 1e-9);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(clip2d_line_inside),
        cmocka_unit_test(clip2d_line_outside),
        cmocka_unit_test(clip2d_line_crosses_each_edge),
        cmocka_unit_test(clip2d_line_through_corners),
        cmocka_unit_test(clip2d_line_touches_edge),
        cmocka_unit_test(clip2d_line_zero_length),
        cmocka_unit_test(clip2d_line_other_window),
        cmocka_unit_test(clip2d_degenerate_window),
        cmocka_unit_test(shield2d_line_is_the_complement),
        cmocka_unit_test(clip2d_polygon_triangle_over_corner),
        cmocka_unit_test(clip2d_polygon_inside_outside),
        cmocka_unit_test(clip2d_polygon_concave),
        cmocka_unit_test(clip2d_polygon_capacity),
        cmocka_unit_test(clip2d_line_random_property),
        cmocka_unit_test(clip2d_polygon_random_property),
    };
    return cmocka_run_group_tests_name("clip2d", tests, NULL, NULL);
}
