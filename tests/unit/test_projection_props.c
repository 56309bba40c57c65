/*
 * Properties of the chapter 3 projections, checked on PROPERTY_CASES random
 * inputs drawn from the fixed-seed rast_test_rng (so runs repeat exactly).
 */
#include "check.h"

#include "rast/mat.h"
#include "rast/projection.h"
#include "rast/vec.h"

#include <math.h>

static rast_vec3 V(double x, double y, double z)
{
    return rast_vec3_make(x, y, z);
}

static rast_vec3 image(rast_mat4 m, rast_vec3 p)
{
    rast_vec3 out = V(NAN, NAN, NAN);
    assert_ok(rast_mat4_apply_point(m, p, &out));
    return out;
}

/* A random frustum 0 < n < f, f/n up to about 1000. */
static void random_frustum(rast_test_rng *rng, double *n, double *f, rast_mat4 *m)
{
    *n = rast_test_rng_uniform(rng, 0.1, 10.0);
    *f = *n + rast_test_rng_uniform(rng, 0.1, 100.0);
    assert_ok(rast_mat4_clip_volume(*n, *f, m));
}

static rast_plane random_plane(rast_test_rng *rng)
{
    rast_vec3 nrm = rast_test_rng_direction(rng);
    rast_plane p = {nrm.x, nrm.y, nrm.z, rast_test_rng_uniform(rng, -5.0, 5.0)};
    return p;
}

/* |a x + b y + c z - d| small next to the size of the terms. */
static void assert_on_plane(rast_plane pl, rast_vec3 p)
{
    double scale = fabs(pl.d) + fabs(pl.a * p.x) + fabs(pl.b * p.y) + fabs(pl.c * p.z);
    assert_true(fabs(rast_plane_eval(pl, p)) <= 1e-9 * (1.0 + scale));
}

/* u and v point along the same line (either sense). */
static void assert_parallel(rast_vec3 u, rast_vec3 v)
{
    double cross = rast_vec3_length(rast_vec3_cross(u, v));
    assert_true(cross <= 1e-9 * (1e-9 + rast_vec3_length(u) * rast_vec3_length(v)));
}

static void n_maps_frustum_corners_to_cube_corners(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(301);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double n, f;
        rast_mat4 m;
        random_frustum(&rng, &n, &f, &m);
        for (int k = 0; k < 8; k++) {
            double sx = (k & 1) ? 1 : -1, sy = (k & 2) ? 1 : -1;
            double z = (k & 4) ? -f : -n;
            /* x = ±z and y = ±z: |x| = |y| = -z. The near plane goes to +1. */
            rast_vec3 q = image(m, V(-sx * z, -sy * z, z));
            assert_vec3_near(q, V(sx, sy, (k & 4) ? -1.0 : 1.0), 1e-9);
        }
    }
}

static void n_preserves_depth_order(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(302);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double n, f;
        rast_mat4 m;
        random_frustum(&rng, &n, &f, &m);
        double z1 = rast_test_rng_uniform(&rng, -f, -n);
        double z2 = rast_test_rng_uniform(&rng, -f, -n);
        if (fabs(z1 - z2) < 1e-6 * f) {
            continue;
        }
        double z1p = image(m, V(0.3 * z1, -0.2 * z1, z1)).z;
        double z2p = image(m, V(-0.5 * z2, 0.1 * z2, z2)).z;
        /* z1 > z2 (z1 nearer the eye) exactly when z1' > z2'. */
        assert_int_equal(z1 > z2, z1p > z2p);
    }
}

static void n_keeps_the_frustum_and_only_the_frustum(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(303);
    int inside = 0, outside = 0;
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double n, f;
        rast_mat4 m;
        random_frustum(&rng, &n, &f, &m);
        /* A point strictly inside lands inside the cube. */
        double margin = 1e-9 * (f - n);
        double z = rast_test_rng_uniform(&rng, -f + margin, -n - margin);
        double x = rast_test_rng_uniform(&rng, -0.999999, 0.999999) * -z;
        double y = rast_test_rng_uniform(&rng, -0.999999, 0.999999) * -z;
        assert_true(rast_clip_cube_contains(image(m, V(x, y, z))));
        /* Any point, not too near the boundary, is kept iff it is inside;
         * points behind the eye (w' = -z < 0) included. */
        rast_vec3 p = rast_test_rng_vec3(&rng, -2.0 * f, 2.0 * f);
        double gap = fmin(fmin(fabs(p.z + n), fabs(p.z + f)),
                          fmin(fabs(fabs(p.x) + p.z), fabs(fabs(p.y) + p.z)));
        if (gap < 1e-6 * f || p.z == 0.0) {
            continue;
        }
        bool in = p.z <= -n && p.z >= -f && fabs(p.x) <= -p.z && fabs(p.y) <= -p.z;
        assert_int_equal(rast_clip_cube_contains(image(m, p)), in);
        in ? inside++ : outside++;
    }
    assert_true(inside > 0 && outside > PROPERTY_CASES / 2);
}

static void t_maps_cube_onto_screen(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(304);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double w = rast_test_rng_uniform(&rng, 1, 2000), h = rast_test_rng_uniform(&rng, 1, 2000);
        double zr = rast_test_rng_uniform(&rng, 1, 16777215);
        double x0 = rast_test_rng_uniform(&rng, -1000, 1000);
        double y0 = rast_test_rng_uniform(&rng, -1000, 1000);
        rast_mat4 t = rast_mat4_viewport(w, h, zr, x0, y0);
        for (int k = 0; k < 8; k++) {
            double sx = (k & 1) ? 1 : -1, sy = (k & 2) ? 1 : -1, sz = (k & 4) ? 1 : -1;
            rast_vec3 q = image(t, V(sx, sy, sz));
            rast_vec3 want = V(x0 + sx * w / 2, y0 + sy * h / 2, sz > 0 ? zr : 0);
            assert_vec3_near(q, want, 1e-9 * zr);
        }
        /* depth in [-1, 1] lands in [0, ZR], in the same order */
        double za = rast_test_rng_uniform(&rng, -1, 1), zb = rast_test_rng_uniform(&rng, -1, 1);
        double qa = image(t, V(0, 0, za)).z, qb = image(t, V(0, 0, zb)).z;
        assert_true(qa >= 0 && qa <= zr && qb >= 0 && qb <= zr);
        assert_int_equal(za > zb, qa > qb);
    }
}

static void orthographic_images_lie_on_plane_along_normal(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(305);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_plane pl = random_plane(&rng);
        rast_mat4 t;
        assert_ok(rast_mat4_orth_plane(pl, &t));
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 q = image(t, p);
        assert_on_plane(pl, q);
        assert_parallel(rast_vec3_sub(q, p), rast_plane_normal(pl));
        /* a point already on the plane stays put */
        assert_vec3_near(image(t, q), q, 1e-9);
    }
}

static void parallel_images_lie_on_plane_along_direction(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(306);
    int used = 0;
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_plane pl = random_plane(&rng);
        rast_vec3 v = rast_test_rng_direction(&rng);
        rast_vec3 nrm = rast_plane_normal(pl);
        double cosine = rast_vec3_dot(nrm, v) / (rast_vec3_length(nrm) * rast_vec3_length(v));
        if (fabs(cosine) < 0.05) {
            continue; /* nearly along the plane: the image is far away */
        }
        rast_mat4 t;
        assert_ok(rast_mat4_par_plane(pl, v, &t));
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 q = image(t, p);
        assert_on_plane(pl, q);
        assert_parallel(rast_vec3_sub(q, p), v);
        /* along the normal T_par is T_orth */
        rast_mat4 par, orth;
        assert_ok(rast_mat4_par_plane(pl, nrm, &par));
        assert_ok(rast_mat4_orth_plane(pl, &orth));
        assert_true(rast_mat4_max_diff(par, orth) <= 1e-12);
        used++;
    }
    assert_true(used > PROPERTY_CASES / 2);
}

static void perspective_images_lie_on_plane_and_ray(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(307);
    int used = 0;
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_plane pl = random_plane(&rng);
        rast_vec3 c = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 p2 = rast_test_rng_vec3(&rng, -10, 10);
        rast_projection_check k = rast_projection_possible(c, pl, p);
        rast_projection_check k2 = rast_projection_possible(c, pl, p2);
        double len = rast_vec3_length(rast_plane_normal(pl));
        /* keep images within reach: the rays must not run nearly along the plane */
        if (!k.possible || !k2.possible || fabs(k.d_c - k.d_p) < 0.5 * len ||
            fabs(k2.d_c - k2.d_p) < 0.5 * len) {
            continue;
        }
        rast_vec3 q, q2, qm;
        assert_ok(rast_project_point(c, pl, p, &q));
        assert_ok(rast_project_point(c, pl, p2, &q2));
        assert_on_plane(pl, q);
        assert_parallel(rast_vec3_sub(q, c), rast_vec3_sub(p, c));
        /* lines go to lines: a point between p and p2 lands on the line q q2 */
        rast_vec3 mid = rast_vec3_scale(rast_vec3_add(p, p2), 0.5);
        if (rast_project_point(c, pl, mid, &qm) == RAST_OK) {
            assert_parallel(rast_vec3_sub(qm, q), rast_vec3_sub(q2, q));
        }
        used++;
    }
    assert_true(used > PROPERTY_CASES / 10);
}

/*
 * The D_C, D_P rule against geometry. The matrix image P' (no check) is where
 * the LINE through C and P meets the plane: P' = C + t (P - C). The rule says
 * "possible" exactly when t > 0, i.e. the RAY from C through P meets the
 * plane; then t < 1 when C and P are on opposite sides (the plane between
 * them) and t > 1 when they share a side (the plane beyond P).
 */
static void possible_iff_ray_from_centre_meets_plane(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(308);
    int yes_between = 0, yes_beyond = 0, no = 0;
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_plane pl = random_plane(&rng);
        rast_vec3 c = rast_test_rng_vec3(&rng, -10, 10);
        rast_vec3 p = rast_test_rng_vec3(&rng, -10, 10);
        rast_projection_check k = rast_projection_possible(c, pl, p);
        double len = rast_vec3_length(rast_plane_normal(pl));
        if (fabs(k.d_c) < 0.01 * len || fabs(k.d_p) < 0.01 * len ||
            fabs(k.d_c - k.d_p) < 0.01 * len) {
            continue; /* too near a boundary case to decide numerically */
        }
        rast_mat4 m;
        assert_ok(rast_mat4_perspective(c, pl, &m));
        rast_vec3 q = image(m, p);
        rast_vec3 cp = rast_vec3_sub(p, c);
        double t = rast_vec3_dot(rast_vec3_sub(q, c), cp) / rast_vec3_dot(cp, cp);
        assert_int_equal(k.possible, t > 0);
        bool opposite = (k.d_c > 0) != (k.d_p > 0);
        if (t > 0) {
            assert_int_equal(opposite, t < 1);
            opposite ? yes_between++ : yes_beyond++;
        } else {
            no++;
        }
        rast_vec3 out;
        assert_int_equal(rast_project_point(c, pl, p, &out),
                         k.possible ? RAST_OK : RAST_EDEGENERATE);
    }
    /* every branch of the rule was exercised */
    assert_true(yes_between > 50 && yes_beyond > 50 && no > 50);
}

static void per_axis_matrices_are_the_general_case(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(309);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        double d = rast_test_rng_uniform(&rng, 0.1, 100) * (i % 2 ? 1 : -1);
        rast_mat4 axis, general;
        rast_plane x0 = {1, 0, 0, 0}, y0 = {0, 1, 0, 0}, z0 = {0, 0, 1, 0};
        assert_ok(rast_mat4_per_k(d, &axis));
        assert_ok(rast_mat4_perspective(V(0, 0, -d), z0, &general));
        assert_mat4_near(general, axis, 0.0);
        assert_ok(rast_mat4_per_j(d, &axis));
        assert_ok(rast_mat4_perspective(V(0, -d, 0), y0, &general));
        assert_mat4_near(general, axis, 0.0);
        assert_ok(rast_mat4_per_i(d, &axis));
        assert_ok(rast_mat4_perspective(V(-d, 0, 0), x0, &general));
        assert_mat4_near(general, axis, 0.0);
        /* and from the origin the general case is Per_n */
        rast_plane pl = random_plane(&rng);
        pl.d = d;
        assert_ok(rast_mat4_per_origin(pl, &axis));
        assert_ok(rast_mat4_perspective(V(0, 0, 0), pl, &general));
        assert_mat4_near(general, axis, 0.0);
    }
}

/* Finite inputs whose products overflow give RAST_EINVAL, never a matrix
 * holding an infinity or a NaN, and leave the output as it was. */
static void overflowing_inputs_are_refused(void **state)
{
    (void)state;
    const double big = 1e160;
    rast_mat4 sentinel = rast_mat4_identity(), m = sentinel;
    rast_plane huge_normal = {big, big, big, 1};
    rast_plane far_plane = {1, 1, 1, 1e308};
    assert_int_equal(rast_mat4_orth_plane(huge_normal, &m), RAST_EINVAL);
    assert_int_equal(rast_mat4_par_plane(far_plane, rast_vec3_make(1, 2, 3), &m), RAST_EINVAL);
    assert_int_equal(
        rast_mat4_perspective(rast_vec3_make(big, big, big), (rast_plane){0, 0, 1, 5}, &m),
        RAST_EINVAL);
    assert_int_equal(rast_mat4_clip_volume(1e300, 1.7e308, &m), RAST_EINVAL);
    assert_mat4_near(m, sentinel, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(n_maps_frustum_corners_to_cube_corners),
        cmocka_unit_test(n_preserves_depth_order),
        cmocka_unit_test(n_keeps_the_frustum_and_only_the_frustum),
        cmocka_unit_test(t_maps_cube_onto_screen),
        cmocka_unit_test(orthographic_images_lie_on_plane_along_normal),
        cmocka_unit_test(parallel_images_lie_on_plane_along_direction),
        cmocka_unit_test(perspective_images_lie_on_plane_and_ray),
        cmocka_unit_test(possible_iff_ray_from_centre_meets_plane),
        cmocka_unit_test(per_axis_matrices_are_the_general_case),
        cmocka_unit_test(overflowing_inputs_are_refused),
    };
    return cmocka_run_group_tests_name("projection_props", tests, NULL, NULL);
}
