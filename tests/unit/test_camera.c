/* The cameras of chapter 3 (docs/pipeline.md, "Cameras"): the notes'
 * projection matrix is what the camera's matrix starts from, the x, y the
 * notes' matrix gives are the x, y the pipeline draws (through the
 * window), and depth runs from +1 at near to -1 at far. The numbers are
 * the notes' worked examples. */
#include "check.h"

#include "pipeline/stages.h"
#include "rast/projection.h"
#include "rast/scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The scene of a camera block (its body) and one point object. */
static void load(const char *camera, rast_scene *s)
{
    char text[1024];
    snprintf(text, sizeof text, "camera {\n%s}\nobject points {\n vertex 0 0 0\n}\n", camera);
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "t.scene", s, &err);
    if (st != RAST_OK) {
        print_error("%s\n", err.message);
    }
    assert_ok(st);
}

/* p through the notes' matrix: (x', y', z', w'). */
static rast_vec4 notes_of(const rast_camera_matrix *cm, rast_vec3 p)
{
    return rast_vec4_mul_mat4(rast_vec4_point(p), cm->notes);
}

/* p in the cube, through the pipeline's own matrices (eye = world here). */
static rast_vec3 cube_of(const rast_scene *s, rast_vec3 p)
{
    rast_object_matrices m;
    rast_error err = {0};
    assert_ok(rast_object_matrices_of(s, 0, &m, &err));
    rast_vec4 c = rast_vec4_mul_mat4(rast_vec4_mul_mat4(rast_vec4_point(p), m.fov), m.n);
    assert_true(c.w > 0);
    return rast_vec3_make(c.x / c.w, c.y / c.w, c.z / c.w);
}

/* The window's map of a plane coordinate onto the cube's. */
static double window_map(double u, double lo, double hi)
{
    return (2.0 * u - (lo + hi)) / (hi - lo);
}

static void orthographic_example_3_1_1(void **state)
{
    (void)state;
    rast_scene s;
    load("plane -2 4 -1 3\northographic\nwindow -3 -1 8 6\n", &s);
    rast_camera_matrix cm;
    rast_error err = {0};
    assert_ok(rast_camera_matrix_of(&s.camera, &cm, &err));
    assert_string_equal(cm.name, "T_orth");
    rast_vec4 a = notes_of(&cm, rast_vec3_make(3, 5, -1));
    rast_vec4 b = notes_of(&cm, rast_vec3_make(-4, 2, 6));
    assert_vec3_near(rast_vec3_make(a.x, a.y, a.z), rast_vec3_make(87, 57, -9), 1e-12);
    assert_near(a.w, 21, 1e-12);
    assert_vec3_near(rast_vec3_make(b.x, b.y, b.z), rast_vec3_make(-70, 14, 133), 1e-12);
    assert_near(b.w, 21, 1e-12);
    /* The image A' = (29/7, 19/7, -3/7) read in the plane's axes is what
     * lands in the cube. */
    rast_vec3 right, up, n;
    assert_ok(rast_plane_axes(s.camera.plane, &right, &up, &n));
    rast_vec3 img = rast_vec3_make(29.0 / 7, 19.0 / 7, -3.0 / 7);
    rast_vec3 cube = cube_of(&s, rast_vec3_make(3, 5, -1));
    assert_near(cube.x, window_map(rast_vec3_dot(img, right), -3, 8), 1e-12);
    assert_near(cube.y, window_map(rast_vec3_dot(img, up), -1, 6), 1e-12);
    /* The axes are right-handed with the normal: the view is not mirrored. */
    assert_near(rast_vec3_dot(rast_vec3_cross(right, up), n), 1, 1e-12);
    rast_scene_free(&s);
}

static void per_k_draws_the_notes_x_and_y(void **state)
{
    (void)state;
    rast_scene s;
    load("centre 0 0 -1\nnear 0.5\nfar 3\nwindow -0.25 -0.25 1.25 1.25\n", &s);
    rast_camera_matrix cm;
    rast_error err = {0};
    assert_ok(rast_camera_matrix_of(&s.camera, &cm, &err));
    assert_string_equal(cm.name, "Per_k");
    rast_mat4 per_k;
    assert_ok(rast_mat4_per_k(1, &per_k));
    assert_mat4_near(cm.notes, per_k, 0);
    assert_true(cm.axes_are_xy);
    /* K is Per_k with only its third column changed. */
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            if (c != 2) {
                assert_near(cm.keep.m[r][c], per_k.m[r][c], 0);
            }
        }
    }
    /* H(1, 1, 1) -> H'(1/2, 1/2), notes §3.2.1 example 1(a). */
    rast_vec3 cube = cube_of(&s, rast_vec3_make(1, 1, 1));
    assert_near(cube.x, window_map(0.5, -0.25, 1.25), 1e-12);
    assert_near(cube.y, window_map(0.5, -0.25, 1.25), 1e-12);
    rast_scene_free(&s);
}

static void per_general_examples_3_2_3(void **state)
{
    (void)state;
    rast_scene s;
    rast_camera_matrix cm;
    rast_error err = {0};
    load("plane 1 -2 -3 4\ncentre 1 2 1\nnear 0.1\nfar 50\n", &s);
    assert_ok(rast_camera_matrix_of(&s.camera, &cm, &err));
    assert_string_equal(cm.name, "Per");
    rast_vec4 h = notes_of(&cm, rast_vec3_make(2, -3, 4));
    assert_vec3_near(rast_vec3_make(h.x, h.y, h.z), rast_vec3_make(12, -46, 32), 1e-12);
    assert_near(h.w, 2, 1e-12);
    rast_scene_free(&s);

    /* Example 2: the notes' w is negative (the plane is on the -n side of
     * C); the camera's is positive and the image the same. */
    load("plane 3 -1 1 5\ncentre 2 3 4\nnear 0.3\nfar 8\n", &s);
    assert_ok(rast_camera_matrix_of(&s.camera, &cm, &err));
    h = notes_of(&cm, rast_vec3_make(2, 4, -1));
    assert_vec3_near(rast_vec3_make(h.x, h.y, h.z), rast_vec3_make(-12, -20, -14), 1e-12);
    assert_near(h.w, -6, 1e-12);
    rast_vec3 right, up, n;
    assert_ok(rast_plane_axes(s.camera.plane, &right, &up, &n));
    rast_vec3 img = rast_vec3_make(2, 10.0 / 3, 7.0 / 3);
    rast_vec3 cube = cube_of(&s, rast_vec3_make(2, 4, -1));
    assert_near(cube.x, rast_vec3_dot(img, right), 1e-12); /* window -1 .. 1 */
    assert_near(cube.y, rast_vec3_dot(img, up), 1e-12);
    rast_scene_free(&s);
}

static void depth_runs_from_near_to_far(void **state)
{
    (void)state;
    rast_scene s;
    /* Centre (0, 0, -1) looking along +z: distances 0.5 and 3 from it. */
    load("centre 0 0 -1\nnear 0.5\nfar 3\n", &s);
    assert_near(cube_of(&s, rast_vec3_make(0.1, 0.2, -0.5)).z, 1, 1e-12);
    assert_near(cube_of(&s, rast_vec3_make(0.1, 0.2, 2)).z, -1, 1e-12);
    assert_true(cube_of(&s, rast_vec3_make(0, 0, 0)).z > cube_of(&s, rast_vec3_make(0, 0, 1)).z);
    rast_scene_free(&s);
    /* The centre on the other side: the plane z = 0 seen from (0, 0, 4). */
    load("centre 0 0 4\nnear 1\nfar 8\n", &s);
    assert_near(cube_of(&s, rast_vec3_make(0, 0, 3)).z, 1, 1e-12);
    assert_near(cube_of(&s, rast_vec3_make(0, 0, -4)).z, -1, 1e-12);
    rast_scene_free(&s);
    /* Parallel: signed distances along -n from the plane z = 1. */
    load("plane 0 0 2 2\northographic\nnear -2\nfar 3\n", &s);
    assert_near(cube_of(&s, rast_vec3_make(0.3, 0, 3)).z, 1, 1e-12);
    assert_near(cube_of(&s, rast_vec3_make(0.3, 0, -2)).z, -1, 1e-12);
    assert_near(cube_of(&s, rast_vec3_make(0.3, 0, 3)).x, 0.3, 1e-12);
    rast_scene_free(&s);
}

static void oblique_moves_receding_points(void **state)
{
    (void)state;
    rast_scene s;
    double h = sqrt(0.5);
    load("oblique cavalier\n", &s);
    rast_vec3 c = cube_of(&s, rast_vec3_make(0, 0, -1));
    assert_vec2_near(rast_vec2_make(c.x, c.y), rast_vec2_make(h, h), 1e-12);
    rast_scene_free(&s);
    load("oblique cabinet 30\nwindow -2 -2 2 2\n", &s);
    c = cube_of(&s, rast_vec3_make(1, 1, -1));
    assert_vec2_near(
        rast_vec2_make(c.x, c.y),
        rast_vec2_make((1 + 0.5 * cos(acos(-1.0) / 6)) / 2, (1 + 0.5 * sin(acos(-1.0) / 6)) / 2),
        1e-12);
    rast_scene_free(&s);
}

/* The plane's axes: x and y for z = const, x and -z for a horizontal
 * plane, right-handed with the normal always; none for a zero normal. */
static void plane_axes_are_right_handed(void **state)
{
    (void)state;
    rast_vec3 r, u, n;
    assert_ok(rast_plane_axes(rast_plane_make(0, 0, 3, 1), &r, &u, &n));
    assert_vec3_near(r, rast_vec3_make(1, 0, 0), 0);
    assert_vec3_near(u, rast_vec3_make(0, 1, 0), 0);
    assert_ok(rast_plane_axes(rast_plane_make(0, 2, 0, 0), &r, &u, &n));
    assert_vec3_near(r, rast_vec3_make(1, 0, 0), 1e-15);
    assert_vec3_near(u, rast_vec3_make(0, 0, -1), 1e-15);
    assert_ok(rast_plane_axes(rast_plane_make(1, 0, 0, 0), &r, &u, &n));
    assert_vec3_near(r, rast_vec3_make(0, 0, -1), 1e-15);
    assert_vec3_near(u, rast_vec3_make(0, 1, 0), 1e-15);
    rast_test_rng rng = rast_test_rng_seed(11);
    for (int i = 0; i < 200; i++) {
        rast_vec3 d = rast_test_rng_direction(&rng);
        assert_ok(rast_plane_axes(rast_plane_make(d.x, d.y, d.z, 1), &r, &u, &n));
        assert_near(rast_vec3_dot(rast_vec3_cross(r, u), n), 1, 1e-12);
        assert_near(rast_vec3_dot(r, n), 0, 1e-12);
        assert_near(rast_vec3_length(u), 1, 1e-12);
    }
    assert_int_equal(rast_plane_axes(rast_plane_make(0, 0, 0, 1), &r, &u, &n), RAST_EDEGENERATE);
    assert_int_equal(rast_plane_axes(rast_plane_make(NAN, 0, 1, 1), &r, &u, &n), RAST_EINVAL);
}

/* A camera built in code that no scene could give is an error located at
 * the camera block, not a matrix of NaNs. */
static void degenerate_camera_is_refused(void **state)
{
    (void)state;
    rast_scene s;
    load("centre 0 0 -1\n", &s);
    rast_object_matrices m;
    rast_error err = {0};
    s.camera.centre = rast_vec3_make(3, 4, 0); /* on the plane z = 0 */
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EDEGENERATE);
    assert_non_null(strstr(err.message, "t.scene:1:1: error: camera:"));
    s.camera.centre = rast_vec3_make(0, 0, -1);
    s.camera.near_plane = 0;
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EINVAL);
    s.camera.near_plane = 1;
    s.camera.window[2] = s.camera.window[0];
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EINVAL);
    s.camera.window[2] = 1;
    s.camera.projection = RAST_PROJECT_PARALLEL;
    s.camera.direction = rast_vec3_make(1, 0, 0); /* along the plane */
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EDEGENERATE);
    rast_scene_free(&s);
}

/* Without a projection the frustum's matrices are as before. */
static void frustum_is_unchanged(void **state)
{
    (void)state;
    rast_scene s;
    load("near 2\nfar 4\n", &s);
    rast_object_matrices m;
    rast_error err = {0};
    assert_ok(rast_object_matrices_of(&s, 0, &m, &err));
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(2, 4, &n));
    assert_mat4_near(m.fov, rast_mat4_identity(), 0);
    assert_mat4_near(m.n, n, 0);
    rast_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(orthographic_example_3_1_1),
        cmocka_unit_test(per_k_draws_the_notes_x_and_y),
        cmocka_unit_test(per_general_examples_3_2_3),
        cmocka_unit_test(depth_runs_from_near_to_far),
        cmocka_unit_test(oblique_moves_receding_points),
        cmocka_unit_test(plane_axes_are_right_handed),
        cmocka_unit_test(degenerate_camera_is_refused),
        cmocka_unit_test(frustum_is_unchanged),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
