/* The matrices of the pipeline and the vertex stage: each scene transform in
 * the notes' form, M_model as their product in order, M_view, S_fov, N, T,
 * and P . (M_model M_view S_fov N) for every vertex. */
#include "check.h"
#include "scene_build.h"

#include "pipeline/stages.h"
#include "rast/projection.h"
#include "rast/quaternion.h"
#include "rast/transform.h"

#include <math.h>
#include <string.h>

static rast_xform xf_of(rast_xform_kind kind)
{
    rast_xform x;
    memset(&x, 0, sizeof x);
    x.kind = kind;
    return x;
}

static void each_kind_is_the_notes_matrix(void **state)
{
    (void)state;
    rast_error err;
    rast_mat4 m, want;

    rast_xform x = xf_of(RAST_XF_TRANSLATE);
    x.v = rast_vec3_make(1, 2, 3);
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, rast_mat4_translate(x.v), 0);

    x = xf_of(RAST_XF_SCALE);
    x.v = rast_vec3_make(2, 3, 4);
    x.p = rast_vec3_make(1, 1, 1);
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, rast_mat4_scale_about(x.v, x.p), 0);

    x = xf_of(RAST_XF_ROTATE_X);
    x.angle_deg = 30;
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, rast_mat4_rotate_x(30), 0);
    x.kind = RAST_XF_ROTATE_Y;
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, rast_mat4_rotate_y(30), 0);
    x.kind = RAST_XF_ROTATE_Z;
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, rast_mat4_rotate_z(30), 0);

    x = xf_of(RAST_XF_ROTATE_AXIS);
    x.v = rast_vec3_make(0, 1, 1);
    x.p = rast_vec3_make(0, 1, 0);
    x.angle_deg = 45;
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_ok(rast_mat4_rotate_axis_through(x.v, x.p, 45, &want));
    assert_mat4_near(m, want, 0);

    x = xf_of(RAST_XF_REFLECT);
    x.v = rast_vec3_make(1, -1, 2);
    x.p = rast_vec3_make(0, 0, 1);
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_ok(rast_mat4_reflect_plane(x.v, x.p, &want));
    assert_mat4_near(m, want, 0);

    x = xf_of(RAST_XF_ALIGN);
    x.v = rast_vec3_make(1, 0, 0);
    x.u = rast_vec3_make(0, 1, 1);
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_ok(rast_mat4_align(x.v, x.u, &want));
    assert_mat4_near(m, want, 0);

    x = xf_of(RAST_XF_QUATERNION);
    assert_ok(rast_quat_from_axis_angle(rast_vec3_make(1, 1, 0), 60, &x.q));
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_ok(rast_quat_to_mat4(x.q, &want));
    assert_mat4_near(m, want, 0);

    x = xf_of(RAST_XF_MATRIX);
    x.m = MAT4(1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 10, 0, 1, 1, 1, 1);
    assert_ok(rast_xform_matrix(&x, &m, &err));
    assert_mat4_near(m, x.m, 0);
}

static void degenerate_transform_is_located(void **state)
{
    (void)state;
    rast_xform x = xf_of(RAST_XF_ROTATE_AXIS);
    x.angle_deg = 10; /* zero axis */
    x.loc = (rast_source_loc){"a.scene", 7, 3};
    rast_mat4 m = rast_mat4_identity();
    rast_error err = {0};
    assert_int_equal(rast_xform_matrix(&x, &m, &err), RAST_EDEGENERATE);
    assert_non_null(strstr(err.message, "a.scene:7:3: error:"));
    assert_mat4_near(m, rast_mat4_identity(), 0); /* untouched */
    x = xf_of(RAST_XF_MATRIX);
    x.m = rast_mat4_identity();
    x.m.m[2][1] = NAN;
    assert_int_equal(rast_xform_matrix(&x, &m, &err), RAST_EINVAL);
}

static void model_is_the_product_in_order(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 64, 32);
    rast_vec3 p = {1, 0, 0};
    uint32_t idx = 0;
    rast_object *o = scene_build_add(&s, RAST_POINTS, 1, &p, NULL, 1, &idx);
    /* Translate by (1, 0, 0), then rotate 90° about y: (1,0,0) -> (2,0,0)
     * -> (0,0,-2). The other order would give (1, 0, -1). */
    scene_build_xform(o, scene_build_translate(1, 0, 0));
    scene_build_xform(o, scene_build_rotate_y(90));
    rast_object_matrices m;
    rast_error err;
    assert_ok(rast_object_matrices_of(&s, 0, &m, &err));
    rast_vec3 q;
    assert_ok(rast_mat4_apply_point(m.model, p, &q));
    assert_vec3_near(q, rast_vec3_make(0, 0, -2), 1e-12);
    assert_mat4_near(m.view, rast_mat4_identity(), 0);
    assert_mat4_near(m.fov, rast_mat4_identity(), 0);
    rast_mat4 n;
    assert_ok(rast_mat4_clip_volume(1, 10, &n));
    assert_mat4_near(m.n, n, 0);
    assert_mat4_near(m.t, rast_mat4_viewport(64, 32, SCENE_BUILD_ZR, 32, 16), 0);
    scene_build_free(&s);
}

static void view_is_look_at_then_view_transforms(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 16, 16);
    rast_vec3 p = {0, 0, 0};
    uint32_t idx = 0;
    scene_build_add(&s, RAST_POINTS, 1, &p, NULL, 1, &idx);
    s.camera.has_look_at = true;
    s.camera.eye = rast_vec3_make(0, 0, 5);
    s.camera.at = rast_vec3_make(0, 0, 0);
    s.camera.up = rast_vec3_make(0, 1, 0);
    rast_xform view = scene_build_translate(0, 1, 0);
    s.camera.view = &view;
    s.camera.view_count = 1;
    rast_object_matrices m;
    rast_error err;
    assert_ok(rast_object_matrices_of(&s, 0, &m, &err));
    rast_vec3 q;
    /* The world origin is 5 in front of the eye, then moved up by 1. */
    assert_ok(rast_mat4_apply_point(m.view, p, &q));
    assert_vec3_near(q, rast_vec3_make(0, 1, -5), 1e-12);
    s.camera.view = NULL;
    s.camera.view_count = 0;
    /* A degenerate camera is an error. */
    s.camera.at = s.camera.eye;
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EDEGENERATE);
    scene_build_free(&s);
}

static void fov_scales_onto_the_standard_frustum(void **state)
{
    (void)state;
    rast_scene s;
    scene_build_init(&s, 200, 100);
    rast_vec3 p = {0, 0, 0};
    uint32_t idx = 0;
    scene_build_add(&s, RAST_POINTS, 1, &p, NULL, 1, &idx);
    rast_object_matrices m;
    rast_error err;
    s.camera.fov_deg = 90; /* aspect from the viewport: 2 */
    assert_ok(rast_object_matrices_of(&s, 0, &m, &err));
    assert_mat4_near(m.fov, MAT4(0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 1e-15);
    s.camera.fov_deg = 60;
    s.camera.aspect = 1.5;
    assert_ok(rast_object_matrices_of(&s, 0, &m, &err));
    double t = tan(RAST_PI / 6);
    assert_near(m.fov.m[0][0], 1 / (1.5 * t), 1e-14);
    assert_near(m.fov.m[1][1], 1 / t, 1e-14);
    assert_near(m.fov.m[2][2], 1, 0);
    /* A point on the edge of the 60° view lands on the frustum's side y = -z. */
    rast_vec4 e = rast_vec4_mul_mat4(rast_vec4_make(0, t * 3, -3, 1), m.fov);
    assert_near(e.y, 3, 1e-12);
    s.camera.fov_deg = 180;
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EINVAL);
    s.camera.fov_deg = 0;
    s.camera.near_plane = 5;
    s.camera.far_plane = 5;
    assert_int_equal(rast_object_matrices_of(&s, 0, &m, &err), RAST_EINVAL);
    assert_int_equal(rast_object_matrices_of(&s, 3, &m, &err), RAST_EINVAL);
    scene_build_free(&s);
}

static void vertex_stage_is_one_product(void **state)
{
    (void)state;
    rast_object_matrices m;
    m.model = rast_mat4_translate(rast_vec3_make(0, 0, -3));
    m.view = rast_mat4_rotate_z(90);
    m.fov = rast_mat4_identity();
    m.fov.m[0][0] = 0.5;
    assert_ok(rast_mat4_clip_volume(2, 4, &m.n));
    m.t = rast_mat4_identity();
    rast_mat4 all = rast_object_clip_matrix(&m);
    rast_vec3 pos[2] = {{1, 2, 0}, {3, -2, 0}};
    rast_color col[2] = {{2, -1, 0.5, NAN}, {0.25, 0.5, 0.75, 1}};
    rast_mesh mesh = {RAST_POINTS, 2, pos, col, 0, NULL, NULL};
    rast_clip_vertex out[2];
    rast_vertex_stage(&mesh, &all, out);
    for (int i = 0; i < 2; i++) {
        rast_vec4 w = rast_vec4_mul_mat4(rast_vec4_point(pos[i]), m.model);
        rast_vec4 e = rast_vec4_mul_mat4(w, m.view);
        rast_vec4 c = rast_vec4_mul_mat4(rast_vec4_mul_mat4(e, m.fov), m.n);
        assert_near(out[i].clip.x, c.x, 1e-12);
        assert_near(out[i].clip.y, c.y, 1e-12);
        assert_near(out[i].clip.z, c.z, 1e-12);
        assert_near(out[i].clip.w, c.w, 1e-12);
    }
    /* (1, 2, 0) -> world (1, 2, -3) -> eye (-2, 1, -3) -> clip w = 3. */
    assert_near(out[0].clip.w, 3, 1e-12);
    assert_near(out[0].clip.x, -1, 1e-12);
    /* Colours clamped to [0, 1], NaN to 0. */
    assert_near(out[0].color.r, 1, 0);
    assert_near(out[0].color.g, 0, 0);
    assert_near(out[0].color.b, 0.5, 0);
    assert_near(out[0].color.a, 0, 0);
    assert_near(out[1].color.b, 0.75, 0);
    /* -0 becomes +0, as every other value at or below 0 does. */
    assert_true(!signbit(rast_color_clamp((rast_color){-0.0, -1, 2, NAN}).r));
    /* No colours: white. */
    mesh.colors = NULL;
    rast_vertex_stage(&mesh, &all, out);
    assert_near(out[1].color.r, 1, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_kind_is_the_notes_matrix),
        cmocka_unit_test(degenerate_transform_is_located),
        cmocka_unit_test(model_is_the_product_in_order),
        cmocka_unit_test(view_is_look_at_then_view_transforms),
        cmocka_unit_test(fov_scales_onto_the_standard_frustum),
        cmocka_unit_test(vertex_stage_is_one_product),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
