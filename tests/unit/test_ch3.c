/*
 * Chapter 3 of the notes, mathematics of projection: every worked example
 * and tutorial answer, one cmocka case each, named after its place.
 *
 * Tolerances: a printed fraction or an exact printed decimal is checked to
 * 1e-9 (EXACT); a rounded decimal to half a unit of its last printed digit.
 * Where the notes misprint (docs/errata.md), the corrected value is pinned and a
 * one-line comment says so.
 */
#include "check.h"

#include "rast/mat.h"
#include "rast/projection.h"
#include "rast/vec.h"

#include <math.h>

#define EXACT 1e-9

static rast_vec3 V(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

static rast_plane PL(double a, double b, double c, double d)
{
    rast_plane p = {a, b, c, d};
    return p;
}

static void check_vec4_near(rast_vec4 a, rast_vec4 e, double tol, const char *file, int line)
{
    check_near(a.x, e.x, tol, "x", file, line);
    check_near(a.y, e.y, tol, "y", file, line);
    check_near(a.z, e.z, tol, "z", file, line);
    check_near(a.w, e.w, tol, "w", file, line);
}
#define assert_vec4_near(a, e, tol) check_vec4_near((a), (e), (tol), __FILE__, __LINE__)

/* The homogeneous image (x, y, z, 1) . M, before the divide. */
static rast_vec4 hom(rast_mat4 m, rast_vec3 p)
{
    return rast_vec4_mul_mat4(rast_vec4_point(p), m);
}

/* The image of p under m, asserting that the divide succeeds. */
static rast_vec3 image(rast_mat4 m, rast_vec3 p)
{
    rast_vec3 out = V(NAN, NAN, NAN);
    assert_ok(rast_mat4_apply_point(m, p, &out));
    return out;
}

static void assert_on_plane(rast_plane pl, rast_vec3 p)
{
    assert_near(rast_plane_eval(pl, p), 0.0, EXACT);
}

/* ---- §3.1, §3.1.1 parallel projection ---- */

static void ch3_par_axes(void **state)
{
    (void)state;
    /* §3.1: each Par keeps two coordinates and zeroes the third. */
    assert_mat4_near(rast_mat4_par_k(), MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1), 0.0);
    assert_mat4_near(rast_mat4_par_j(), MAT4(1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 0.0);
    assert_mat4_near(rast_mat4_par_i(), MAT4(0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 0.0);
    assert_vec3_near(image(rast_mat4_par_k(), V(3, -2, 7)), V(3, -2, 0), 0.0);
    assert_vec3_near(image(rast_mat4_par_j(), V(3, -2, 7)), V(3, 0, 7), 0.0);
    assert_vec3_near(image(rast_mat4_par_i(), V(3, -2, 7)), V(0, -2, 7), 0.0);
}

static void ch3_orth_ex(void **state)
{
    (void)state;
    rast_plane pl = PL(-2, 4, -1, 3);
    rast_mat4 t;
    assert_ok(rast_mat4_orth_plane(pl, &t));
    assert_mat4_near(t, MAT4(17, 8, -2, 0, 8, 5, 4, 0, -2, 4, 20, 0, -6, 12, -3, 21), EXACT);
    rast_vec3 a = V(3, 5, -1), b = V(-4, 2, 6);
    assert_vec4_near(hom(t, a), rast_vec4_make(87, 57, -9, 21), EXACT);
    assert_vec4_near(hom(t, b), rast_vec4_make(-70, 14, 133, 21), EXACT);
    rast_vec3 a1 = image(t, a), b1 = image(t, b);
    assert_vec3_near(a1, V(29.0 / 7, 19.0 / 7, -3.0 / 7), EXACT);
    assert_vec3_near(b1, V(-10.0 / 3, 2.0 / 3, 19.0 / 3), EXACT);
    /* The line is (1/7)(29,19,-3) + (t/21)(-157,-43,142); the print has +3
     * and 124 (docs/errata.md#ch3-orth-ex). */
    assert_vec3_near(rast_vec3_scale(rast_vec3_sub(b1, a1), 21), V(-157, -43, 142), EXACT);
    /* The projection keeps lines: the image of A + s(B - A) is A' + s(B' - A'). */
    rast_vec3 mid = image(t, rast_vec3_scale(rast_vec3_add(a, b), 0.5));
    assert_vec3_near(mid, rast_vec3_scale(rast_vec3_add(a1, b1), 0.5), EXACT);
    assert_on_plane(pl, a1);
    assert_on_plane(pl, b1);
}

/* ---- §3.2.1 the standard perspective ---- */

static const rast_vec3 unit_cube[8] = {
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, /* A B C D (the notes' K) */
    {0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, /* E F G H */
};

static void check_cube(double d, const double hrows[8][4], const rast_vec3 images[8])
{
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(d, &per));
    assert_mat4_near(per, MAT4(d, 0, 0, 0, 0, d, 0, 0, 0, 0, 0, 1, 0, 0, 0, d), 0.0);
    for (int i = 0; i < 8; i++) {
        const double *h = hrows[i];
        assert_vec4_near(hom(per, unit_cube[i]), rast_vec4_make(h[0], h[1], h[2], h[3]), EXACT);
        assert_vec3_near(image(per, unit_cube[i]), images[i], EXACT);
    }
}

static void ch3_per_ex1a(void **state)
{
    (void)state;
    const double h[8][4] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1},
                            {0, 1, 0, 2}, {0, 0, 0, 2}, {1, 0, 0, 2}, {1, 1, 0, 2}};
    const rast_vec3 img[8] = {{0, 0, 0},   {1, 0, 0}, {1, 1, 0},   {0, 1, 0},
                              {0, 0.5, 0}, {0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}};
    check_cube(1, h, img);
}

static void ch3_per_ex1b(void **state)
{
    (void)state;
    const double h[8][4] = {{0, 0, 0, 10},  {10, 0, 0, 10}, {10, 10, 0, 10}, {0, 10, 0, 10},
                            {0, 10, 0, 11}, {0, 0, 0, 11},  {10, 0, 0, 11},  {10, 10, 0, 11}};
    const double e = 10.0 / 11;
    const rast_vec3 img[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, e, 0}, {0, 0, 0}, {e, 0, 0}, {e, e, 0}};
    check_cube(10, h, img);
}

static void ch3_per_ex2a(void **state)
{
    (void)state;
    const double ds[3] = {1, 2.5, 10};
    for (int i = 0; i < 3; i++) {
        double d = ds[i];
        rast_mat4 per;
        assert_ok(rast_mat4_per_k(d, &per));
        /* A point of z = -D has w' = z + D = 0: projected out to infinity. */
        rast_vec3 out = V(7, 7, 7);
        assert_near(hom(per, V(3, -4, -d)).w, 0.0, 0.0);
        assert_int_equal(rast_mat4_apply_point(per, V(3, -4, -d), &out), RAST_EDEGENERATE);
        assert_vec3_near(out, V(7, 7, 7), 0.0);
        /* The centre itself: the projection is undefined (all four zero). */
        assert_vec4_near(hom(per, V(0, 0, -d)), rast_vec4_make(0, 0, 0, 0), 0.0);
        assert_int_equal(rast_mat4_apply_point(per, V(0, 0, -d), &out), RAST_EDEGENERATE);
        rast_vec3 c = V(0, 0, -d);
        assert_false(rast_projection_possible(c, PL(0, 0, 1, 0), V(3, -4, -d)).possible);
        assert_int_equal(rast_project_point(c, PL(0, 0, 1, 0), V(3, -4, -d), &out),
                         RAST_EDEGENERATE);
        assert_int_equal(rast_project_point(c, PL(0, 0, 1, 0), c, &out), RAST_EDEGENERATE);
    }
}

static void ch3_per_ex2b(void **state)
{
    (void)state;
    const double ds[3] = {1, 3, 10};
    for (int i = 0; i < 3; i++) {
        double d = ds[i];
        rast_vec3 c = V(0, 0, -d), p1 = V(-1, 1, -2 * d), p2 = V(2, -2, 0);
        rast_plane z0 = PL(0, 0, 1, 0);
        rast_mat4 per;
        assert_ok(rast_mat4_per_k(d, &per));
        /* The matrix alone gives the printed (-D, D, 0, -D) -> (1, -1, 0) ... */
        assert_vec4_near(hom(per, p1), rast_vec4_make(-d, d, 0, -d), EXACT);
        assert_vec3_near(image(per, p1), V(1, -1, 0), EXACT);
        assert_vec4_near(hom(per, p2), rast_vec4_make(2 * d, -2 * d, 0, d), EXACT);
        assert_vec3_near(image(per, p2), V(2, -2, 0), EXACT);
        /* ... but P1 lies beyond the centre (D_C = -D, D_P = -2D), so §3.2.3's
         * test says it cannot be projected; only P2 has an image
         * (docs/errata.md#ch3-per-ex2b). */
        rast_projection_check k1 = rast_projection_possible(c, z0, p1);
        assert_near(k1.d_c, -d, EXACT);
        assert_near(k1.d_p, -2 * d, EXACT);
        assert_false(k1.possible);
        assert_true(rast_projection_possible(c, z0, p2).possible);
        rast_vec3 out = V(7, 7, 7);
        assert_int_equal(rast_project_point(c, z0, p1, &out), RAST_EDEGENERATE);
        assert_vec3_near(out, V(7, 7, 7), 0.0);
        assert_ok(rast_project_point(c, z0, p2, &out));
        assert_vec3_near(out, V(2, -2, 0), EXACT);
        /* The segment crosses the plane of the centre: the image of a point
         * of it is on the line x + y = 0 but outside the printed t in [0, 1]. */
        rast_vec3 q = image(per, V(0.65, -0.65, -0.9 * d)); /* s = 0.55 on P1P2 */
        assert_near(q.x + q.y, 0.0, EXACT);
        assert_near(q.x, 6.5, EXACT);
    }
}

/* ---- §3.2.2 centre at the origin ---- */

static void ch3_origin_ex(void **state)
{
    (void)state;
    const double ds[3] = {1, 2, -5};
    for (int i = 0; i < 3; i++) {
        double d = ds[i];
        rast_mat4 per;
        assert_ok(rast_mat4_per_origin(PL(0, 0, 1, d), &per));
        assert_mat4_near(per, MAT4(d, 0, 0, 0, 0, d, 0, 0, 0, 0, d, 1, 0, 0, 0, 0), 0.0);
        /* (x, y, z) -> (x D/z, y D/z, D) */
        assert_vec3_near(image(per, V(3, -6, 4)), V(3 * d / 4, -6 * d / 4, d), EXACT);
    }
}

/* ---- §3.2.3 the general case ---- */

static void ch3_general_ex1(void **state)
{
    (void)state;
    rast_vec3 c = V(1, 2, 1), p = V(2, -3, 4);
    rast_plane pl = PL(1, -2, -3, 4);
    rast_projection_check k = rast_projection_possible(c, pl, p);
    assert_near(k.d_c, -10, EXACT);
    assert_near(k.d_p, -8, EXACT);
    assert_true(k.possible);
    rast_mat4 per;
    assert_ok(rast_mat4_perspective(c, pl, &per));
    assert_mat4_near(per, MAT4(11, 2, 1, 1, -2, 6, -2, -2, -3, -6, 7, -3, -4, -8, -4, 6), EXACT);
    assert_vec4_near(hom(per, p), rast_vec4_make(12, -46, 32, 2), EXACT);
    rast_vec3 out;
    assert_ok(rast_project_point(c, pl, p, &out));
    assert_vec3_near(out, V(6, -23, 16), EXACT);
    assert_on_plane(pl, out);
}

static void ch3_general_ex2(void **state)
{
    (void)state;
    rast_vec3 c = V(2, 3, 4), p1 = V(2, 4, -1), p2 = V(-3, 6, 4);
    rast_plane pl = PL(3, -1, 1, 5);
    rast_projection_check k1 = rast_projection_possible(c, pl, p1);
    rast_projection_check k2 = rast_projection_possible(c, pl, p2);
    assert_near(k1.d_c, 2, EXACT);
    assert_near(k1.d_p, -4, EXACT);
    assert_near(k2.d_p, -16, EXACT);
    assert_true(k1.possible);
    assert_true(k2.possible);
    rast_mat4 per;
    assert_ok(rast_mat4_perspective(c, pl, &per));
    assert_mat4_near(per, MAT4(4, 9, 12, 3, -2, -5, -4, -1, 2, 3, 2, 1, -10, -15, -20, -7), EXACT);
    assert_vec4_near(hom(per, p1), rast_vec4_make(-12, -20, -14, -6), EXACT);
    assert_vec4_near(hom(per, p2), rast_vec4_make(-26, -60, -72, -18), EXACT);
    rast_vec3 i1, i2;
    assert_ok(rast_project_point(c, pl, p1, &i1));
    assert_ok(rast_project_point(c, pl, p2, &i2));
    assert_vec3_near(i1, V(2, 10.0 / 3, 7.0 / 3), EXACT);
    assert_vec3_near(i2, V(13.0 / 9, 10.0 / 3, 4), EXACT);
    /* The direction is (t/9)(-5, 0, 15); the print drops the 1/9
     * (docs/errata.md#ch3-general-ex2). */
    assert_vec3_near(rast_vec3_scale(rast_vec3_sub(i2, i1), 9), V(-5, 0, 15), EXACT);
    assert_on_plane(pl, i1);
    assert_on_plane(pl, i2);
}

/* ---- §3.2.4 the clipped volume ---- */

static void ch3_clip_ex(void **state)
{
    (void)state;
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(2, 4, &n));
    assert_mat4_near(n, MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 3, -1, 0, 0, 8, 0), EXACT);
    rast_vec3 p1 = V(3, -2, -3), p2 = V(-2.4, 0.5, -2.6), p3 = V(1, 3.5, 0.5);
    /* The first row's homogeneous z is -1 (print: 1); -1/3 after the divide
     * (docs/errata.md#ch3-clip-ex). */
    assert_vec4_near(hom(n, p1), rast_vec4_make(3, -2, -1, 3), EXACT);
    assert_vec4_near(hom(n, p2), rast_vec4_make(-2.4, 0.5, 0.2, 2.6), EXACT);
    assert_vec4_near(hom(n, p3), rast_vec4_make(1, 3.5, 9.5, -0.5), EXACT);
    rast_vec3 i1 = image(n, p1), i2 = image(n, p2), i3 = image(n, p3);
    assert_vec3_near(i1, V(1, -2.0 / 3, -1.0 / 3), EXACT);
    assert_vec3_near(i2, V(-0.923, 0.192, 0.077), 0.0005);
    assert_vec3_near(i3, V(-2, -7, -19), EXACT);
    /* p1 is on the frustum's side x = -z, so on the cube's face x' = 1: kept. */
    assert_true(rast_clip_cube_contains(i1));
    assert_true(rast_clip_cube_contains(i2));
    /* p3 is behind the eye (z > 0): outside the cube, no image on screen. */
    assert_false(rast_clip_cube_contains(i3));
}

static void ch3_clip_ex_moved(void **state)
{
    (void)state;
    /* The example's second part has no printed answer. Reading: keep the
     * x-scale (w = 2, as the cube's face), aspect 4:3 so h = 1.5, lower left
     * corner at (-0.5, 0.5) so the centre is (0.5, 1.25); ZR = 2 keeps z'. */
    rast_mat4 n, nt;
    assert_ok(rast_mat4_clip_volume(2, 4, &n));
    rast_mat4 t = rast_mat4_viewport(2, 1.5, 2, 0.5, 1.25);
    nt = rast_mat4_mul(n, t);
    assert_vec3_near(image(nt, V(-2, 2, -2)), V(-0.5, 2, 2), EXACT);    /* near top left corner */
    assert_vec3_near(image(nt, V(-4, -4, -4)), V(-0.5, 0.5, 0), EXACT); /* lower left, far */
    rast_vec3 i1 = image(nt, V(3, -2, -3)), i2 = image(nt, V(-2.4, 0.5, -2.6));
    assert_near(i1.x, 1.5, EXACT);
    assert_near(i1.y, 0.75, EXACT);
    assert_near(i2.x, -11.0 / 26, EXACT);
    assert_near(i2.y, 145.0 / 104, EXACT);
}

/* ---- tutorial exercises ---- */

static void ch3_tut1(void **state)
{
    (void)state;
    rast_plane pl = PL(5, -2, 3, 2);
    rast_mat4 t;
    assert_ok(rast_mat4_orth_plane(pl, &t));
    rast_vec3 i = image(t, V(-1, 4, 3));
    assert_vec3_near(i, V(-4.0 / 19, 70.0 / 19, 66.0 / 19), EXACT);
    assert_on_plane(pl, i);
}

static void ch3_tut2(void **state)
{
    (void)state;
    /* (1,1,2) goes to the origin orthographically: the view plane passes
     * through the origin with normal (1,1,2) - (0,0,0). */
    rast_plane pl = rast_plane_through(V(1, 1, 2), V(0, 0, 0));
    rast_mat4 t;
    assert_ok(rast_mat4_orth_plane(pl, &t));
    assert_vec3_near(image(t, V(1, 1, 2)), V(0, 0, 0), EXACT);
    assert_vec3_near(image(t, V(-1, 4, -3)), V(-0.5, 4.5, -2), EXACT);
}

static void ch3_tut3(void **state)
{
    (void)state;
    rast_plane pl = PL(4, 1, 2, 1);
    rast_mat4 t;
    assert_ok(rast_mat4_orth_plane(pl, &t));
    rast_vec3 a = V(2, 0, 3), dir = V(-2, 1, 4);
    rast_vec3 a1 = image(t, a), b1 = image(t, rast_vec3_add(a, dir));
    assert_vec3_near(rast_vec3_scale(a1, 21), V(-10, -13, 37), EXACT);
    assert_vec3_near(rast_vec3_scale(rast_vec3_sub(b1, a1), 21), V(-46, 20, 82), EXACT);
    assert_on_plane(pl, a1);
    assert_on_plane(pl, b1);
}

/* Tutorial 4's cube: base A B C D in y = 0, then the top face. */
static const rast_vec3 tut4_base[4] = {{0, 0, 0}, {0, 0, 3}, {3, 0, 3}, {3, 0, 0}};

static void ch3_tut4a(void **state)
{
    (void)state;
    /* E F G H sit one edge (3) along the base's normal AB x AD (+y). */
    const rast_vec3 printed[4] = {{0, 3, 0}, {0, 3, 3}, {3, 3, 3}, {3, 3, 0}};
    rast_vec3 ab = rast_vec3_sub(tut4_base[1], tut4_base[0]);
    rast_vec3 ad = rast_vec3_sub(tut4_base[3], tut4_base[0]);
    rast_vec3 up;
    assert_ok(rast_vec3_normalize(rast_vec3_cross(ab, ad), &up));
    double edge = rast_vec3_length(ab);
    assert_near(edge, 3, EXACT);
    assert_near(rast_vec3_length(ad), 3, EXACT);
    assert_near(rast_vec3_dot(ab, ad), 0, EXACT);
    for (int i = 0; i < 4; i++) {
        assert_vec3_near(rast_vec3_add(tut4_base[i], rast_vec3_scale(up, edge)), printed[i], EXACT);
    }
}

static void ch3_tut4b(void **state)
{
    (void)state;
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    assert_mat4_near(per, MAT4(20, 0, 0, 0, 0, 20, 0, 0, 0, 0, 0, 1, 0, 0, 0, 20), 0.0);
    /* Per_k is the general perspective from Z(0, 0, -20) onto z = 0. */
    rast_mat4 general;
    assert_ok(rast_mat4_perspective(V(0, 0, -20), PL(0, 0, 1, 0), &general));
    assert_mat4_near(general, per, 0.0);
}

/* The printed rows 5-8 of (c) and (d) list the top face as H, G, F, E of (a). */
static const rast_vec3 tut4_printed_order[8] = {{0, 0, 0}, {0, 0, 3}, {3, 0, 3}, {3, 0, 0},
                                                {3, 3, 0}, {3, 3, 3}, {0, 3, 3}, {0, 3, 0}};

static void ch3_tut4c(void **state)
{
    (void)state;
    const double h[8][4] = {{0, 0, 0, 20},   {0, 0, 0, 23},   {60, 0, 0, 23}, {60, 0, 0, 20},
                            {60, 60, 0, 20}, {60, 60, 0, 23}, {0, 60, 0, 23}, {0, 60, 0, 20}};
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    for (int i = 0; i < 8; i++) {
        assert_vec4_near(hom(per, tut4_printed_order[i]),
                         rast_vec4_make(h[i][0], h[i][1], h[i][2], h[i][3]), EXACT);
    }
}

static void ch3_tut4d(void **state)
{
    (void)state;
    const double e = 60.0 / 23;
    const rast_vec2 printed[8] = {{0, 0}, {0, 0}, {e, 0}, {3, 0}, {3, 3}, {e, e}, {0, e}, {0, 3}};
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    /* "Perspective, then project onto z = 0": Per_k already zeroes z, so the
     * second step, Par_k, changes nothing; the planar shape is the divide. */
    rast_mat4 both = rast_mat4_mul(per, rast_mat4_par_k());
    assert_mat4_near(both, per, 0.0);
    for (int i = 0; i < 8; i++) {
        rast_vec3 q = image(both, tut4_printed_order[i]);
        assert_near(q.z, 0, 0.0);
        assert_vec2_near(rast_vec2_make(q.x, q.y), printed[i], EXACT);
    }
}

static void ch3_tut5a(void **state)
{
    (void)state;
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    assert_vec4_near(hom(per, V(0, 0, 0)), rast_vec4_make(0, 0, 0, 20), EXACT);
    /* (0, 0, 0): invariant. */
    assert_vec3_near(image(per, V(0, 0, 0)), V(0, 0, 0), EXACT);
}

static void ch3_tut5b(void **state)
{
    (void)state;
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    assert_vec4_near(hom(per, V(0, 0, -19)), rast_vec4_make(0, 0, 0, 1), EXACT);
    rast_vec3 q = image(per, V(0, 0, -19));
    assert_vec3_near(q, V(0, 0, 0), EXACT);
    /* Not invariant: (0, 0, -19) moves to the origin. */
    assert_true(fabs(q.z - (-19)) > 1);
}

static void ch3_tut5c(void **state)
{
    (void)state;
    rast_mat4 per;
    assert_ok(rast_mat4_per_k(20, &per));
    /* w = 0: projected out to infinity. */
    assert_vec4_near(hom(per, V(1, 1, -20)), rast_vec4_make(20, 20, 0, 0), EXACT);
    rast_vec3 out;
    assert_int_equal(rast_mat4_apply_point(per, V(1, 1, -20), &out), RAST_EDEGENERATE);
}

static void ch3_tut6(void **state)
{
    (void)state;
    rast_plane pl = PL(2, 3, -1, 3);
    rast_vec3 p = V(5, 4, -6);
    assert_true(rast_projection_possible(V(0, 0, 0), pl, p).possible);
    rast_mat4 per;
    assert_ok(rast_mat4_per_origin(pl, &per));
    assert_vec4_near(hom(per, p), rast_vec4_make(15, 12, -18, 28), EXACT);
    rast_vec3 q = image(per, p);
    assert_vec3_near(q, V(15.0 / 28, 3.0 / 7, -9.0 / 14), EXACT);
    assert_on_plane(pl, q);
    rast_vec3 r;
    assert_ok(rast_project_point(V(0, 0, 0), pl, p, &r));
    assert_vec3_near(r, q, EXACT);
}

static void ch3_tut7(void **state)
{
    (void)state;
    rast_plane pl = PL(1, 1, -1, 2); /* z + 2 = x + y */
    rast_vec3 a = V(-1, 2, -4), b = rast_vec3_add(a, V(2, 3, -5));
    rast_mat4 per;
    assert_ok(rast_mat4_per_origin(pl, &per));
    rast_vec3 a1 = image(per, a), b1 = image(per, b);
    /* The start is (2/5)(-i + 2j - 4k) (print: +4k) and the direction
     * carries the parameter, t (2/15)(4i - j + 3k), 0 <= t <= 1
     * (docs/errata.md#ch3-tut7). */
    assert_vec3_near(a1, rast_vec3_scale(V(-1, 2, -4), 2.0 / 5), EXACT);
    assert_vec3_near(rast_vec3_sub(b1, a1), rast_vec3_scale(V(4, -1, 3), 2.0 / 15), EXACT);
    assert_on_plane(pl, a1);
    assert_on_plane(pl, b1);
}

static void check_tut8(rast_vec3 c, rast_vec3 p, rast_plane pl, double dc, double dp, bool yes)
{
    rast_projection_check k = rast_projection_possible(c, pl, p);
    assert_near(k.d_c, dc, EXACT);
    assert_near(k.d_p, dp, EXACT);
    assert_int_equal(k.possible, yes);
    rast_vec3 out;
    assert_int_equal(rast_project_point(c, pl, p, &out), yes ? RAST_OK : RAST_EDEGENERATE);
}

static void ch3_tut8i(void **state)
{
    (void)state;
    check_tut8(V(2, 2, 3), V(3, -1, 2), PL(1, 2, -1, 2), 1, -3, true); /* opposite sides */
}

static void ch3_tut8ii(void **state)
{
    (void)state;
    check_tut8(V(-2, 3, 1), V(5, 0, -1), PL(3, -1, 2, 4), -11, 9, true); /* opposite sides */
}

static void ch3_tut8iii(void **state)
{
    (void)state;
    check_tut8(V(-1, -2, -3), V(3, -2, -1), PL(-1, 3, 4, 1), -18, -14, true); /* |D_C| > |D_P| */
}

static void ch3_tut8iv(void **state)
{
    (void)state;
    check_tut8(V(2, 3, 2), V(4, 3, 3), PL(1, 2, 1, 5), 5, 8, false); /* |D_C| < |D_P| */
}

static void ch3_tut9(void **state)
{
    (void)state;
    rast_plane pl = PL(2, 3, -1, 3);
    rast_vec3 c = V(1, -1, 1), out;
    assert_ok(rast_project_point(c, pl, V(5, 4, -6), &out));
    assert_vec3_near(out, V(5.0 / 3, -1.0 / 6, -1.0 / 6), EXACT);
    assert_on_plane(pl, out);
}

static void ch3_tut10(void **state)
{
    (void)state;
    rast_plane pl = PL(1, 1, 1, 4);
    rast_vec3 c = V(-4, 3, -6), i1, i2;
    assert_ok(rast_project_point(c, pl, V(0, 2, 4), &i1));
    /* (-2, 5, 1) is on the plane (D_P = 0): it is its own image. */
    assert_near(rast_projection_possible(c, pl, V(-2, 5, 1)).d_p, 0, 0.0);
    assert_ok(rast_project_point(c, pl, V(-2, 5, 1), &i2));
    assert_vec3_near(i1, V(-8.0 / 13, 28.0 / 13, 32.0 / 13), EXACT);
    assert_vec3_near(i2, V(-2, 5, 1), EXACT);
    assert_vec3_near(rast_vec3_scale(rast_vec3_sub(i2, i1), 13), V(-18, 37, -19), EXACT);
}

static void ch3_tut11i(void **state)
{
    (void)state;
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1.5, 4.5, &n));
    assert_mat4_near(n, MAT4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, -1, 0, 0, 4.5, 0), EXACT);
    rast_vec3 q = image(n, V(0.2, -1.4, -3.2));
    assert_near(q.x, 0.0625, EXACT);
    assert_near(q.y, -0.4375, EXACT);
    assert_true(rast_clip_cube_contains(q));
}

static void ch3_tut11ii(void **state)
{
    (void)state;
    /* The print names this matrix N; it is the viewport matrix T
     * (docs/errata.md#ch3-tut11ii). */
    assert_mat4_near(rast_mat4_viewport(3, 1.5, 10, 1, 2),
                     MAT4(1.5, 0, 0, 0, 0, 0.75, 0, 0, 0, 0, 5, 0, 1, 2, 5, 1), EXACT);
}

static void ch3_tut11iii(void **state)
{
    (void)state;
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1.5, 4.5, &n));
    rast_mat4 nt = rast_mat4_mul(n, rast_mat4_viewport(3, 1.5, 10, 1, 2));
    rast_vec3 q = image(nt, V(0.2, -1.4, -3.2));
    assert_near(q.x, 1.094, 0.0005);
    assert_near(q.y, 1.672, 0.0005);
}

static void ch3_tut12(void **state)
{
    (void)state;
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(3, 6, &n));
    rast_mat4 t = rast_mat4_viewport(4, 3, 8, 2, 5);
    rast_vec3 c1 = image(n, V(0.5, 1, -5)), c2 = image(n, V(1, 4, -3));
    rast_vec3 s1 = image(t, c1), s2 = image(t, c2);
    assert_near(s1.x, 2.2, EXACT);
    assert_near(s1.y, 5.3, EXACT);
    assert_near(s2.x, 2.67, 0.005);
    assert_near(s2.y, 7, EXACT);
    /* The first is on screen; the second has y' = 4/3 > 1: off the top. */
    assert_true(rast_clip_cube_contains(c1));
    assert_false(rast_clip_cube_contains(c2));
    assert_true(s2.y > 5 + 3.0 / 2);
    /* Depths: z' = -0.6 -> 1.6 and the near plane z' = 1 -> ZR = 8. */
    assert_near(s1.z, 1.6, EXACT);
    assert_near(s2.z, 8, EXACT);
}

static void ch3_tut13(void **state)
{
    (void)state;
    rast_plane pl = PL(2, -1, 3, 4);
    rast_vec3 v = V(1, 2, -2);
    double a = pl.a, b = pl.b, c = pl.c, d = pl.d;
    rast_mat4 t;
    assert_ok(rast_mat4_par_plane(pl, v, &t));
    /* The matrix exactly as the tutorial prints it. */
    assert_mat4_near(t,
                     MAT4(b * v.y + c * v.z, -a * v.y, -a * v.z, 0, -b * v.x, a * v.x + c * v.z,
                          -b * v.z, 0, -c * v.x, -c * v.y, a * v.x + b * v.y, 0, d * v.x, d * v.y,
                          d * v.z, a * v.x + b * v.y + c * v.z),
                     0.0);
    /* Images lie on the plane, reached from P along v. */
    const rast_vec3 pts[3] = {{3, 5, -1}, {-4, 2, 6}, {0, 0, 0}};
    for (int i = 0; i < 3; i++) {
        rast_vec3 q = image(t, pts[i]);
        assert_on_plane(pl, q);
        assert_vec3_near(rast_vec3_cross(rast_vec3_sub(q, pts[i]), v), V(0, 0, 0), EXACT);
    }
    /* Along the normal, T_par is T_orth (§3.1.1 example's plane). */
    rast_plane ex = PL(-2, 4, -1, 3);
    rast_mat4 par, orth;
    assert_ok(rast_mat4_par_plane(ex, rast_plane_normal(ex), &par));
    assert_ok(rast_mat4_orth_plane(ex, &orth));
    assert_mat4_near(par, orth, 0.0);
}

/* ---- the other perspective matrices and degenerate input ---- */

static void ch3_per_ij(void **state)
{
    (void)state;
    /* §3.2.1: from (0, -D, 0) onto y = 0, and from (-D, 0, 0) onto x = 0. */
    rast_mat4 pj, pi, g;
    assert_ok(rast_mat4_per_j(4, &pj));
    assert_mat4_near(pj, MAT4(4, 0, 0, 0, 0, 0, 0, 1, 0, 0, 4, 0, 0, 0, 0, 4), 0.0);
    assert_vec3_near(image(pj, V(2, 4, -6)), V(1, 0, -3), EXACT);
    assert_ok(rast_mat4_perspective(V(0, -4, 0), PL(0, 1, 0, 0), &g));
    assert_mat4_near(g, pj, 0.0);
    assert_ok(rast_mat4_per_i(4, &pi));
    assert_mat4_near(pi, MAT4(0, 0, 0, 1, 0, 4, 0, 0, 0, 0, 4, 0, 0, 0, 0, 4), 0.0);
    assert_vec3_near(image(pi, V(4, 2, -6)), V(0, 1, -3), EXACT);
    assert_ok(rast_mat4_perspective(V(-4, 0, 0), PL(1, 0, 0, 0), &g));
    assert_mat4_near(g, pi, 0.0);
}

static void ch3_degenerate_inputs(void **state)
{
    (void)state;
    const rast_mat4 keep = MAT4(7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7);
    rast_mat4 m = keep;
    rast_vec3 q = V(7, 7, 7);
    rast_plane zero = PL(0, 0, 0, 1), ok = PL(0, 0, 1, 1);
    /* zero normal */
    assert_int_equal(rast_mat4_orth_plane(zero, &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_par_plane(zero, V(0, 0, 1), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_per_origin(zero, &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_perspective(V(0, 0, 5), zero, &m), RAST_EDEGENERATE);
    assert_int_equal(rast_project_point(V(0, 0, 5), zero, V(1, 1, 1), &q), RAST_EDEGENERATE);
    /* D = 0 */
    assert_int_equal(rast_mat4_per_k(0, &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_per_j(0, &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_per_i(0, &m), RAST_EDEGENERATE);
    /* a plane through the centre: Per_n with d = 0, a general centre on the plane */
    assert_int_equal(rast_mat4_per_origin(PL(1, 2, 3, 0), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_perspective(V(1, 2, 1), PL(1, -2, -3, -6), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_perspective(V(0.1, 0.2, 0.3), PL(1, 1, 1, 0.6), &m),
                     RAST_EDEGENERATE); /* 0.1 + 0.2 + 0.3 - 0.6 rounds to ~1e-16 */
    assert_false(rast_projection_possible(V(1, 2, 1), PL(1, -2, -3, -6), V(0, 0, 0)).possible);
    /* a direction along the plane, or no direction */
    assert_int_equal(rast_mat4_par_plane(ok, V(1, 2, 0), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_par_plane(PL(1, 1, 1, 0), V(0.1, 0.2, -0.3), &m), RAST_EDEGENERATE);
    assert_int_equal(rast_mat4_par_plane(ok, V(0, 0, 0), &m), RAST_EDEGENERATE);
    /* a point whose ray runs parallel to the plane, and the centre itself */
    assert_false(rast_projection_possible(V(0, 0, 5), ok, V(3, 4, 5)).possible);
    assert_int_equal(rast_project_point(V(0, 0, 5), ok, V(3, 4, 5), &q), RAST_EDEGENERATE);
    assert_int_equal(rast_project_point(V(0, 0, 5), ok, V(0, 0, 5), &q), RAST_EDEGENERATE);
    /* the frustum: 0 < n < f */
    assert_int_equal(rast_mat4_clip_volume(0, 4, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_clip_volume(-1, 4, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_clip_volume(4, 4, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_clip_volume(4, 2, &m), RAST_EINVAL);
    /* NaN and infinity */
    assert_int_equal(rast_mat4_clip_volume(NAN, 4, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_clip_volume(1, INFINITY, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_per_k(NAN, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_per_i(INFINITY, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_orth_plane(PL(NAN, 0, 1, 0), &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_par_plane(ok, V(0, INFINITY, 1), &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_per_origin(PL(0, 0, 1, NAN), &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_perspective(V(NAN, 0, 0), ok, &m), RAST_EINVAL);
    assert_int_equal(rast_project_point(V(0, 0, -5), ok, V(0, NAN, 0), &q), RAST_EINVAL);
    assert_false(rast_projection_possible(V(0, 0, -5), ok, V(0, NAN, 0)).possible);
    assert_false(rast_clip_cube_contains(V(0, NAN, 0)));
    /* nothing was written */
    assert_mat4_near(m, keep, 0.0);
    assert_vec3_near(q, V(7, 7, 7), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ch3_par_axes),      cmocka_unit_test(ch3_orth_ex),
        cmocka_unit_test(ch3_per_ex1a),      cmocka_unit_test(ch3_per_ex1b),
        cmocka_unit_test(ch3_per_ex2a),      cmocka_unit_test(ch3_per_ex2b),
        cmocka_unit_test(ch3_origin_ex),     cmocka_unit_test(ch3_general_ex1),
        cmocka_unit_test(ch3_general_ex2),   cmocka_unit_test(ch3_clip_ex),
        cmocka_unit_test(ch3_clip_ex_moved), cmocka_unit_test(ch3_tut1),
        cmocka_unit_test(ch3_tut2),          cmocka_unit_test(ch3_tut3),
        cmocka_unit_test(ch3_tut4a),         cmocka_unit_test(ch3_tut4b),
        cmocka_unit_test(ch3_tut4c),         cmocka_unit_test(ch3_tut4d),
        cmocka_unit_test(ch3_tut5a),         cmocka_unit_test(ch3_tut5b),
        cmocka_unit_test(ch3_tut5c),         cmocka_unit_test(ch3_tut6),
        cmocka_unit_test(ch3_tut7),          cmocka_unit_test(ch3_tut8i),
        cmocka_unit_test(ch3_tut8ii),        cmocka_unit_test(ch3_tut8iii),
        cmocka_unit_test(ch3_tut8iv),        cmocka_unit_test(ch3_tut9),
        cmocka_unit_test(ch3_tut10),         cmocka_unit_test(ch3_tut11i),
        cmocka_unit_test(ch3_tut11ii),       cmocka_unit_test(ch3_tut11iii),
        cmocka_unit_test(ch3_tut12),         cmocka_unit_test(ch3_tut13),
        cmocka_unit_test(ch3_per_ij),        cmocka_unit_test(ch3_degenerate_inputs),
    };
    return cmocka_run_group_tests_name("ch3", tests, NULL, NULL);
}
