/* The built-in objects: the notes' unit cube (§3.2.1 example 1) and pyramid
 * OBCD (§2.6) exactly, the quad, the UV sphere and the grid; counts,
 * positions and counter-clockwise winding seen from outside. */
#include "check.h"

#include "scene/shapes.h"

#include <math.h>
#include <stdlib.h>

static rast_vec3 tri_normal(const rast_mesh *m, size_t t)
{
    rast_vec3 a = m->positions[m->indices[3 * t]];
    rast_vec3 b = m->positions[m->indices[3 * t + 1]];
    rast_vec3 c = m->positions[m->indices[3 * t + 2]];
    return rast_vec3_cross(rast_vec3_sub(b, a), rast_vec3_sub(c, a));
}

static rast_vec3 tri_centre(const rast_mesh *m, size_t t)
{
    rast_vec3 s = rast_vec3_make(0, 0, 0);
    for (int k = 0; k < 3; k++) {
        s = rast_vec3_add(s, m->positions[m->indices[3 * t + k]]);
    }
    return rast_vec3_scale(s, 1.0 / 3.0);
}

static rast_vec3 centroid(const rast_mesh *m)
{
    rast_vec3 s = rast_vec3_make(0, 0, 0);
    for (size_t i = 0; i < m->vertex_count; i++) {
        s = rast_vec3_add(s, m->positions[i]);
    }
    return rast_vec3_scale(s, 1.0 / (double)m->vertex_count);
}

/* Every triangle is non-degenerate and faces away from the centroid of a
 * convex solid: its normal (b - a) x (c - a) points outward. */
static void assert_outward(const rast_mesh *m)
{
    assert_int_equal(m->primitive, RAST_TRIANGLES);
    assert_int_equal(m->index_count % 3, 0);
    rast_vec3 o = centroid(m);
    for (size_t t = 0; t < m->index_count / 3; t++) {
        for (int k = 0; k < 3; k++) {
            assert_true(m->indices[3 * t + k] < m->vertex_count);
        }
        rast_vec3 n = tri_normal(m, t);
        assert_true(rast_vec3_length(n) > 1e-9);
        double out = rast_vec3_dot(n, rast_vec3_sub(tri_centre(m, t), o));
        if (!(out > 0)) {
            fail_msg("triangle %zu faces inward (n . (centre - o) = %g)", t, out);
        }
    }
}

/* Each edge of a closed surface is shared by exactly two triangles, once in
 * each direction (consistent winding). */
static void assert_closed(const rast_mesh *m)
{
    size_t nt = m->index_count / 3;
    for (size_t t = 0; t < nt; t++) {
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->indices[3 * t + k], b = m->indices[3 * t + (k + 1) % 3];
            int forward = 0, backward = 0;
            for (size_t u = 0; u < nt; u++) {
                for (int j = 0; j < 3; j++) {
                    uint32_t c = m->indices[3 * u + j], d = m->indices[3 * u + (j + 1) % 3];
                    forward += (c == a && d == b);
                    backward += (c == b && d == a);
                }
            }
            assert_int_equal(forward, 1);
            assert_int_equal(backward, 1);
        }
    }
}

static void assert_white(const rast_mesh *m)
{
    for (size_t i = 0; i < m->vertex_count; i++) {
        assert_near(m->colors[i].r + m->colors[i].g + m->colors[i].b + m->colors[i].a, 4.0, 0.0);
    }
}

static void cube_is_the_notes_unit_cube(void **state)
{
    (void)state;
    /* A..H of §3.2.1 example 1, in that order. */
    static const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}};
    rast_mesh m;
    assert_ok(scene_shape_cube(NULL, &m));
    assert_int_equal(m.vertex_count, 8);
    assert_int_equal(m.index_count, 36);
    for (int i = 0; i < 8; i++) {
        assert_vec3_near(m.positions[i], rast_vec3_make(v[i][0], v[i][1], v[i][2]), 0.0);
    }
    assert_outward(&m);
    assert_closed(&m);
    assert_white(&m);
    scene_mesh_free(&m);
}

static void pyramid_is_the_notes_obcd(void **state)
{
    (void)state;
    static const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    rast_mesh m;
    assert_ok(scene_shape_pyramid(NULL, &m));
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.index_count, 12);
    for (int i = 0; i < 4; i++) {
        assert_vec3_near(m.positions[i], rast_vec3_make(v[i][0], v[i][1], v[i][2]), 0.0);
    }
    assert_outward(&m);
    assert_closed(&m);
    scene_mesh_free(&m);
}

static void quad_is_the_unit_square_facing_z(void **state)
{
    (void)state;
    rast_mesh m;
    assert_ok(scene_shape_quad(NULL, &m));
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.index_count, 6);
    assert_vec3_near(m.positions[2], rast_vec3_make(1, 1, 0), 0.0);
    for (size_t t = 0; t < 2; t++) {
        rast_vec3 n = tri_normal(&m, t);
        assert_vec3_near(n, rast_vec3_make(0, 0, 1), 0.0);
    }
    scene_mesh_free(&m);
}

static void sphere_counts_radius_and_winding(void **state)
{
    (void)state;
    static const long cases[][2] = {{3, 2}, {4, 3}, {8, 4}, {24, 12}, {7, 9}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        long slices = cases[c][0], stacks = cases[c][1];
        double r = 1.75;
        rast_mesh m;
        assert_ok(scene_shape_sphere(NULL, r, slices, stacks, &m));
        size_t nv, ni;
        scene_sphere_size(slices, stacks, &nv, &ni);
        assert_int_equal(m.vertex_count, nv);
        assert_int_equal(m.index_count, ni);
        assert_int_equal(nv, (size_t)(2 + slices * (stacks - 1)));
        assert_int_equal(ni, (size_t)(6 * slices * (stacks - 1)));
        for (size_t i = 0; i < m.vertex_count; i++) {
            assert_near(rast_vec3_length(m.positions[i]), r, 1e-12);
        }
        assert_vec3_near(m.positions[0], rast_vec3_make(0, r, 0), 0.0);
        assert_vec3_near(m.positions[nv - 1], rast_vec3_make(0, -r, 0), 0.0);
        /* No degenerate triangle anywhere, caps included, and all outward. */
        assert_outward(&m);
        assert_closed(&m);
        scene_mesh_free(&m);
    }
}

static void sphere_cap_triangles_have_area(void **state)
{
    (void)state;
    rast_mesh m;
    assert_ok(scene_shape_sphere(NULL, 1.0, 32, 16, &m));
    /* The first and last `slices` triangles touch a pole: each uses the
     * pole once and two distinct ring vertices. */
    size_t nt = m.index_count / 3;
    for (size_t t = 0; t < nt; t++) {
        uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
        assert_true(a != b && b != c && a != c);
        assert_true(rast_vec3_length(tri_normal(&m, t)) > 1e-6);
    }
    scene_mesh_free(&m);
}

static void grid_counts_and_faces_up(void **state)
{
    (void)state;
    rast_mesh m;
    assert_ok(scene_shape_grid(NULL, 4.0, 3, &m));
    assert_int_equal(m.vertex_count, 16);
    assert_int_equal(m.index_count, 54);
    for (size_t i = 0; i < m.vertex_count; i++) {
        rast_vec3 p = m.positions[i];
        assert_near(p.y, 0.0, 0.0);
        assert_true(p.x >= -2.0 && p.x <= 2.0 && p.z >= -2.0 && p.z <= 2.0);
    }
    double area = 0;
    for (size_t t = 0; t < m.index_count / 3; t++) {
        rast_vec3 n = tri_normal(&m, t);
        assert_true(n.y > 0);
        assert_near(n.x, 0.0, 1e-12);
        assert_near(n.z, 0.0, 1e-12);
        area += n.y / 2;
    }
    assert_near(area, 16.0, 1e-12);
    assert_vec3_near(m.positions[0], rast_vec3_make(-2, 0, -2), 0.0);
    assert_vec3_near(m.positions[15], rast_vec3_make(2, 0, 2), 0.0);
    scene_mesh_free(&m);
}

static void axes_are_red_green_blue_with_arrow_heads(void **state)
{
    (void)state;
    rast_mesh m;
    assert_ok(scene_shape_axes(NULL, 2.0, &m));
    assert_int_equal(m.primitive, RAST_LINES);
    assert_int_equal(m.vertex_count, SCENE_AXES_VERTICES);
    assert_int_equal(m.index_count, SCENE_AXES_VERTICES);
    for (int k = 0; k < 3; k++) {
        const rast_vec3 *v = &m.positions[10 * k];
        double tip[3] = {k == 0 ? 2.0 : 0.0, k == 1 ? 2.0 : 0.0, k == 2 ? 2.0 : 0.0};
        /* The shaft from the origin to the tip, in the axis's colour. */
        assert_vec3_near(v[0], rast_vec3_make(0, 0, 0), 0.0);
        assert_vec3_near(v[1], rast_vec3_make(tip[0], tip[1], tip[2]), 0.0);
        for (size_t i = 0; i < 10; i++) {
            const rast_color *c = &m.colors[10 * k + i];
            assert_true(c->r == (k == 0) && c->g == (k == 1) && c->b == (k == 2) && c->a == 1);
        }
        /* Four strokes from the tip back along the axis and out to the side. */
        for (size_t s = 0; s < 4; s++) {
            rast_vec3 a = v[2 + 2 * s], b = v[3 + 2 * s];
            assert_vec3_near(a, v[1], 0.0);
            rast_vec3 d = rast_vec3_sub(b, a);
            double along = k == 0 ? d.x : k == 1 ? d.y : d.z;
            assert_near(along, -0.16, 1e-12);
            assert_near(rast_vec3_length(d), sqrt(0.16 * 0.16 + 0.08 * 0.08), 1e-12);
        }
    }
    scene_mesh_free(&m);
}

static void gridlines_cross_the_grid_square(void **state)
{
    (void)state;
    rast_mesh m;
    assert_ok(scene_shape_gridlines(NULL, 4.0, 3, &m));
    assert_int_equal(m.primitive, RAST_LINES);
    assert_int_equal(m.vertex_count, 16);
    assert_int_equal(m.index_count, 16);
    for (size_t l = 0; l < 8; l++) {
        rast_vec3 a = m.positions[2 * l], b = m.positions[2 * l + 1];
        assert_near(a.y, 0.0, 0.0);
        assert_near(rast_vec3_length(rast_vec3_sub(b, a)), 4.0, 1e-12);
        double at = l < 4 ? a.x : a.z; /* x steps first, then z steps */
        assert_near(at, -2.0 + 4.0 * (double)(l % 4) / 3.0, 1e-12);
        assert_near(l < 4 ? b.x - a.x : b.z - a.z, 0.0, 0.0);
    }
    scene_mesh_free(&m);
}

static void generators_reject_bad_arguments(void **state)
{
    (void)state;
    rast_mesh m;
    assert_int_equal(scene_shape_sphere(NULL, 0.0, 8, 4, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_sphere(NULL, NAN, 8, 4, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_sphere(NULL, 1.0, 2, 4, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_sphere(NULL, 1.0, 8, 1, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_sphere(NULL, 1.0, RAST_SCENE_MAX_SUBDIVISIONS + 1, 4, &m),
                     RAST_EINVAL);
    assert_int_equal(scene_shape_grid(NULL, -1.0, 4, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_grid(NULL, 1.0, 0, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_grid(NULL, 1.0, RAST_SCENE_MAX_SUBDIVISIONS + 1, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_axes(NULL, 0.0, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_axes(NULL, INFINITY, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_gridlines(NULL, 1.0, 0, &m), RAST_EINVAL);
    assert_int_equal(scene_shape_gridlines(NULL, NAN, 2, &m), RAST_EINVAL);
}

static void generators_report_out_of_memory(void **state)
{
    (void)state;
    /* Each of the three allocations of a mesh may fail; nothing leaks. */
    for (size_t k = 1; k <= 3; k++) {
        scene_mem mem = {k, 0};
        rast_mesh m;
        assert_int_equal(scene_shape_sphere(&mem, 1.0, 8, 4, &m), RAST_ENOMEM);
        mem = (scene_mem){k, 0};
        assert_int_equal(scene_shape_cube(&mem, &m), RAST_ENOMEM);
    }
    scene_mem mem = {4, 0};
    rast_mesh m;
    assert_ok(scene_shape_grid(&mem, 1.0, 2, &m));
    assert_int_equal(mem.count, 3);
    scene_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cube_is_the_notes_unit_cube),
        cmocka_unit_test(pyramid_is_the_notes_obcd),
        cmocka_unit_test(quad_is_the_unit_square_facing_z),
        cmocka_unit_test(sphere_counts_radius_and_winding),
        cmocka_unit_test(sphere_cap_triangles_have_area),
        cmocka_unit_test(grid_counts_and_faces_up),
        cmocka_unit_test(axes_are_red_green_blue_with_arrow_heads),
        cmocka_unit_test(gridlines_cross_the_grid_square),
        cmocka_unit_test(generators_reject_bad_arguments),
        cmocka_unit_test(generators_report_out_of_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
