/* The scene language: every statement, the defaults, transform order for
 * nested groups, includes with relative paths, CRLF and comments, and the
 * shipped scenes (docs/scene-format.md). */
#include "check.h"

#include "rast/quaternion.h"
#include "rast/scene.h"
#include "rast/transform.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/parse"

static void load(const char *text, rast_scene *s)
{
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "t.scene", s, &err);
    if (st != RAST_OK) {
        fail_msg("scene did not load: %s", err.message);
    }
}

static void load_path(const char *path, rast_scene *s)
{
    rast_error err = {0};
    rast_status st = rast_scene_load_file(path, s, &err);
    if (st != RAST_OK) {
        fail_msg("%s did not load: %s", path, err.message);
    }
}

/* ---- comparing two models (file names and locations aside) ---- */

static void assert_color_eq(rast_color a, rast_color b)
{
    assert_near(a.r, b.r, 0.0);
    assert_near(a.g, b.g, 0.0);
    assert_near(a.b, b.b, 0.0);
    assert_near(a.a, b.a, 0.0);
}

static void assert_xform_eq(const rast_xform *a, const rast_xform *b)
{
    assert_int_equal(a->kind, b->kind);
    assert_vec3_near(a->v, b->v, 0.0);
    assert_vec3_near(a->u, b->u, 0.0);
    assert_vec3_near(a->p, b->p, 0.0);
    assert_near(a->angle_deg, b->angle_deg, 0.0);
    assert_near(a->q.w, b->q.w, 0.0);
    assert_near(a->q.x, b->q.x, 0.0);
    assert_near(a->q.y, b->q.y, 0.0);
    assert_near(a->q.z, b->q.z, 0.0);
    assert_mat4_near(a->m, b->m, 0.0);
    assert_int_equal(a->loc.line, b->loc.line);
}

static void assert_scene_eq(const rast_scene *a, const rast_scene *b)
{
    assert_int_equal(a->width, b->width);
    assert_int_equal(a->height, b->height);
    assert_color_eq(a->background, b->background);
    const rast_camera *ca = &a->camera, *cb = &b->camera;
    assert_int_equal(ca->has_look_at, cb->has_look_at);
    assert_vec3_near(ca->eye, cb->eye, 0.0);
    assert_vec3_near(ca->at, cb->at, 0.0);
    assert_vec3_near(ca->up, cb->up, 0.0);
    assert_near(ca->near_plane, cb->near_plane, 0.0);
    assert_near(ca->far_plane, cb->far_plane, 0.0);
    assert_near(ca->fov_deg, cb->fov_deg, 0.0);
    assert_near(ca->aspect, cb->aspect, 0.0);
    assert_int_equal(ca->view_count, cb->view_count);
    for (size_t i = 0; i < ca->view_count; i++) {
        assert_xform_eq(&ca->view[i], &cb->view[i]);
    }
    assert_memory_equal(&a->viewport, &b->viewport, sizeof a->viewport);
    assert_int_equal(a->viewport_given, b->viewport_given);
    assert_int_equal(a->object_count, b->object_count);
    for (size_t i = 0; i < a->object_count; i++) {
        const rast_object *oa = &a->objects[i], *ob = &b->objects[i];
        assert_string_equal(oa->kind, ob->kind);
        assert_int_equal(oa->mesh.primitive, ob->mesh.primitive);
        assert_int_equal(oa->mesh.vertex_count, ob->mesh.vertex_count);
        assert_int_equal(oa->mesh.index_count, ob->mesh.index_count);
        assert_memory_equal(oa->mesh.positions, ob->mesh.positions,
                            oa->mesh.vertex_count * sizeof *oa->mesh.positions);
        assert_memory_equal(oa->mesh.colors, ob->mesh.colors,
                            oa->mesh.vertex_count * sizeof *oa->mesh.colors);
        assert_memory_equal(oa->mesh.indices, ob->mesh.indices,
                            oa->mesh.index_count * sizeof *oa->mesh.indices);
        assert_int_equal(oa->xform_count, ob->xform_count);
        for (size_t k = 0; k < oa->xform_count; k++) {
            assert_xform_eq(&oa->xforms[k], &ob->xforms[k]);
        }
        assert_int_equal(oa->shading, ob->shading);
        assert_int_equal(oa->cull, ob->cull);
        assert_int_equal(oa->depth_test, ob->depth_test);
        assert_int_equal(oa->loc.line, ob->loc.line);
        assert_int_equal(oa->loc.col, ob->loc.col);
    }
    assert_int_equal(a->label_count, b->label_count);
    for (size_t i = 0; i < a->label_count; i++) {
        const rast_label *la = &a->labels[i], *lb = &b->labels[i];
        assert_string_equal(la->text, lb->text);
        assert_vec3_near(la->at, lb->at, 0.0);
        assert_color_eq(la->color, lb->color);
        assert_int_equal(la->loc.line, lb->loc.line);
    }
}

/* ---- the matrix of a transform, built from rast/transform.h ---- */

static rast_mat4 xform_matrix(const rast_xform *x)
{
    rast_mat4 m = rast_mat4_identity();
    switch (x->kind) {
    case RAST_XF_TRANSLATE:
        return rast_mat4_translate(x->v);
    case RAST_XF_SCALE:
        return rast_mat4_scale_about(x->v, x->p);
    case RAST_XF_ROTATE_X:
        return rast_mat4_rotate_x(x->angle_deg);
    case RAST_XF_ROTATE_Y:
        return rast_mat4_rotate_y(x->angle_deg);
    case RAST_XF_ROTATE_Z:
        return rast_mat4_rotate_z(x->angle_deg);
    case RAST_XF_ROTATE_AXIS:
        assert_ok(rast_mat4_rotate_axis_through(x->v, x->p, x->angle_deg, &m));
        return m;
    case RAST_XF_REFLECT:
        assert_ok(rast_mat4_reflect_plane_unit(x->v, x->p, &m));
        return m;
    case RAST_XF_ALIGN:
        assert_ok(rast_mat4_align(x->v, x->u, &m));
        return m;
    case RAST_XF_QUATERNION:
        assert_ok(rast_quat_to_mat4(x->q, &m));
        return m;
    case RAST_XF_MATRIX:
        return x->m;
    }
    return m;
}

static rast_mat4 chain(const rast_xform *x, size_t n)
{
    rast_mat4 m = rast_mat4_identity();
    for (size_t i = 0; i < n; i++) {
        m = rast_mat4_mul(m, xform_matrix(&x[i]));
    }
    return m;
}

/* ---- defaults ---- */

static void empty_scene_has_the_defaults(void **state)
{
    (void)state;
    rast_scene s;
    load("", &s);
    assert_int_equal(s.width, 512);
    assert_int_equal(s.height, 512);
    assert_color_eq(s.background, (rast_color){0, 0, 0, 1});
    assert_false(s.camera.has_look_at);
    assert_int_equal(s.camera.view_count, 0);
    assert_null(s.camera.view);
    assert_near(s.camera.near_plane, 1.0, 0.0);
    assert_near(s.camera.far_plane, 10.0, 0.0);
    assert_near(s.camera.fov_deg, 0.0, 0.0);
    assert_near(s.camera.aspect, 0.0, 0.0);
    assert_vec3_near(s.camera.eye, rast_vec3_make(0, 0, 0), 0.0);
    assert_vec3_near(s.camera.at, rast_vec3_make(0, 0, -1), 0.0);
    assert_string_equal(s.camera.loc.file, "t.scene");
    assert_near(s.viewport.x0, 256, 0.0);
    assert_near(s.viewport.y0, 256, 0.0);
    assert_near(s.viewport.w, 512, 0.0);
    assert_near(s.viewport.h, 512, 0.0);
    assert_near(s.viewport.zr, 16777215.0, 0.0);
    assert_false(s.viewport_given);
    assert_int_equal(s.object_count, 0);
    assert_int_equal(s.file_count, 1);
    assert_string_equal(s.files[0], "t.scene");
    rast_scene_free(&s);
    rast_scene_free(&s); /* freeing twice is harmless */

    rast_scene init;
    rast_scene_init(&init);
    load("# nothing but a comment\n\n", &s);
    assert_scene_eq(&s, &init);
    rast_scene_free(&s);
}

static void viewport_follows_the_size(void **state)
{
    (void)state;
    rast_scene s;
    load("size 640 480\n", &s);
    assert_int_equal(s.width, 640);
    assert_int_equal(s.height, 480);
    rast_viewport v = rast_viewport_default(640, 480);
    assert_memory_equal(&s.viewport, &v, sizeof v);
    assert_near(v.x0, 320, 0.0);
    assert_near(v.y0, 240, 0.0);
    assert_near(v.zr, 16777215.0, 0.0);
    assert_false(s.viewport_given);
    rast_scene_free(&s);
    rast_viewport odd = rast_viewport_default(5, 3);
    assert_near(odd.x0, 2.5, 0.0);
    assert_near(odd.y0, 1.5, 0.0);
}

static void viewport_statement(void **state)
{
    (void)state;
    rast_scene s;
    load("size 400 300\nviewport -0.5 0.5 200 150\n", &s);
    assert_true(s.viewport_given);
    assert_near(s.viewport.x0, -0.5, 0.0);
    assert_near(s.viewport.y0, 0.5, 0.0);
    assert_near(s.viewport.w, 200, 0.0);
    assert_near(s.viewport.h, 150, 0.0);
    assert_near(s.viewport.zr, 16777215.0, 0.0);
    rast_scene_free(&s);
    load("viewport 10 20 30 40 255\n", &s);
    assert_near(s.viewport.zr, 255, 0.0);
    rast_scene_free(&s);
}

static void background_forms(void **state)
{
    (void)state;
    rast_scene s;
    load("background 0.25 0.5 1\n", &s);
    assert_color_eq(s.background, (rast_color){0.25, 0.5, 1, 1});
    rast_scene_free(&s);
    load("background 0.25 0.5 1 0.75\n", &s);
    assert_color_eq(s.background, (rast_color){0.25, 0.5, 1, 0.75});
    rast_scene_free(&s);
    load("background #ff8000 # orange\n", &s);
    assert_color_eq(s.background, (rast_color){1, 128 / 255.0, 0, 1});
    rast_scene_free(&s);
    load("background #FF800033\n", &s);
    assert_color_eq(s.background, (rast_color){1, 128 / 255.0, 0, 0x33 / 255.0});
    rast_scene_free(&s);
}

/* ---- camera ---- */

static void camera_look_at_and_frustum(void **state)
{
    (void)state;
    rast_scene s;
    load("camera {\n  eye 1 2 3\n  at 0 0.5 0\n  up 0 0 1\n  near 0.5\n  far 50\n  fov 60\n"
         "  aspect 1.5\n}\n",
         &s);
    const rast_camera *c = &s.camera;
    assert_true(c->has_look_at);
    assert_vec3_near(c->eye, rast_vec3_make(1, 2, 3), 0.0);
    assert_vec3_near(c->at, rast_vec3_make(0, 0.5, 0), 0.0);
    assert_vec3_near(c->up, rast_vec3_make(0, 0, 1), 0.0);
    assert_near(c->near_plane, 0.5, 0.0);
    assert_near(c->far_plane, 50, 0.0);
    assert_near(c->fov_deg, 60, 0.0);
    assert_near(c->aspect, 1.5, 0.0);
    assert_int_equal(c->loc.line, 1);
    rast_scene_free(&s);
    /* eye alone looks at the origin, with y up. */
    load("camera {\n  eye 0 0 5\n  fov 1.0471975511965976rad\n}\n", &s);
    assert_true(s.camera.has_look_at);
    assert_vec3_near(s.camera.at, rast_vec3_make(0, 0, 0), 0.0);
    assert_vec3_near(s.camera.up, rast_vec3_make(0, 1, 0), 0.0);
    assert_near(s.camera.fov_deg, 60, 1e-12);
    assert_near(s.camera.aspect, 0.0, 0.0);
    rast_scene_free(&s);
}

static void camera_view_block_in_order(void **state)
{
    (void)state;
    rast_scene s;
    load("camera {\n  view {\n    translate 0 0 -5\n    rotate y 30\n  }\n  near 2\n  far 4\n}\n",
         &s);
    assert_false(s.camera.has_look_at);
    assert_int_equal(s.camera.view_count, 2);
    assert_int_equal(s.camera.view[0].kind, RAST_XF_TRANSLATE);
    assert_vec3_near(s.camera.view[0].v, rast_vec3_make(0, 0, -5), 0.0);
    assert_int_equal(s.camera.view[1].kind, RAST_XF_ROTATE_Y);
    assert_near(s.camera.view[1].angle_deg, 30, 0.0);
    assert_int_equal(s.camera.view[1].loc.line, 4);
    assert_near(s.camera.near_plane, 2, 0.0);
    assert_near(s.camera.far_plane, 4, 0.0);
    rast_scene_free(&s);
}

/* A placement M1 ... Mk becomes the view Mk^-1 ... M1^-1: their product is I. */
static void camera_placement_is_undone(void **state)
{
    (void)state;
    static const char text[] = "camera {\n"
                               "  placement {\n"
                               "    scale 2 3 4 about 1 1 1\n"
                               "    rotate 30 about 1 2 3 through 0 1 0\n"
                               "    rotate x 10\n"
                               "    rotate y -20\n"
                               "    rotate z 0.5rad\n"
                               "    reflect normal 0 0 1 through 0 0 2\n"
                               "    align 1 0 0 to 0 1 1\n"
                               "    quaternion 1 2 3 4\n"
                               "    quaternion 40 about 0 1 0\n"
                               "    matrix 2 0 0 0  0 1 1 0  0 0 1 0  1 2 3 1\n"
                               "    translate 0 1 5\n"
                               "  }\n"
                               "}\n";
    rast_scene s;
    load(text, &s);
    assert_int_equal(s.camera.view_count, 11);
    /* Written last, undone first. */
    assert_int_equal(s.camera.view[0].kind, RAST_XF_TRANSLATE);
    assert_vec3_near(s.camera.view[0].v, rast_vec3_make(0, -1, -5), 0.0);
    assert_int_equal(s.camera.view[0].loc.line, 13);
    assert_int_equal(s.camera.view[10].kind, RAST_XF_SCALE);
    assert_vec3_near(s.camera.view[10].v, rast_vec3_make(0.5, 1.0 / 3, 0.25), 1e-15);
    assert_vec3_near(s.camera.view[10].p, rast_vec3_make(1, 1, 1), 0.0);
    assert_int_equal(s.camera.view[6].kind, RAST_XF_ROTATE_Z);
    assert_near(s.camera.view[6].angle_deg, -rast_rad_to_deg(0.5), 1e-12);

    rast_scene placed;
    load("object cube {\n"
         "    scale 2 3 4 about 1 1 1\n    rotate 30 about 1 2 3 through 0 1 0\n"
         "    rotate x 10\n    rotate y -20\n    rotate z 0.5rad\n"
         "    reflect normal 0 0 1 through 0 0 2\n    align 1 0 0 to 0 1 1\n"
         "    quaternion 1 2 3 4\n    quaternion 40 about 0 1 0\n"
         "    matrix 2 0 0 0  0 1 1 0  0 0 1 0  1 2 3 1\n    translate 0 1 5\n}\n",
         &placed);
    rast_mat4 p = chain(placed.objects[0].xforms, placed.objects[0].xform_count);
    rast_mat4 v = chain(s.camera.view, s.camera.view_count);
    assert_mat4_near(rast_mat4_mul(p, v), rast_mat4_identity(), 1e-12);
    rast_scene_free(&placed);
    rast_scene_free(&s);
}

/* ---- transforms ---- */

static void every_transform_statement(void **state)
{
    (void)state;
    static const char text[] = "object cube {\n"
                               "    translate 1 -2 3.5\n"
                               "    scale 2\n"
                               "    scale 1 2 3\n"
                               "    scale 4 5 6 about 7 8 9\n"
                               "    scale 3 about 1 1 1\n"
                               "    rotate x 90\n"
                               "    rotate y -45deg\n"
                               "    rotate z 3.141592653589793rad\n"
                               "    rotate 45 about 0 1 1\n"
                               "    rotate 45 about 0 1 1 through 0 1 0\n"
                               "    reflect normal 1 1 0\n"
                               "    reflect normal 0 0 2 through 0 0 1\n"
                               "    align 1 0 0 to 0 0 -1\n"
                               "    quaternion 0 0 0 2\n"
                               "    quaternion 90 about 0 0 3\n"
                               "    matrix 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16\n"
                               "    matrix 1 0 0 0\n"
                               "           0 1 0 0\n"
                               "           0 0 1 0\n"
                               "           2 3 4 1\n"
                               "}\n";
    rast_scene s;
    load(text, &s);
    assert_int_equal(s.object_count, 1);
    const rast_xform *x = s.objects[0].xforms;
    assert_int_equal(s.objects[0].xform_count, 17);
    assert_int_equal(x[0].kind, RAST_XF_TRANSLATE);
    assert_vec3_near(x[0].v, rast_vec3_make(1, -2, 3.5), 0.0);
    assert_int_equal(x[0].loc.line, 2);
    assert_int_equal(x[0].loc.col, 5);
    assert_string_equal(x[0].loc.file, "t.scene");
    assert_int_equal(x[1].kind, RAST_XF_SCALE);
    assert_vec3_near(x[1].v, rast_vec3_make(2, 2, 2), 0.0);
    assert_vec3_near(x[1].p, rast_vec3_make(0, 0, 0), 0.0);
    assert_vec3_near(x[2].v, rast_vec3_make(1, 2, 3), 0.0);
    assert_vec3_near(x[3].v, rast_vec3_make(4, 5, 6), 0.0);
    assert_vec3_near(x[3].p, rast_vec3_make(7, 8, 9), 0.0);
    assert_vec3_near(x[4].v, rast_vec3_make(3, 3, 3), 0.0);
    assert_vec3_near(x[4].p, rast_vec3_make(1, 1, 1), 0.0);
    assert_int_equal(x[5].kind, RAST_XF_ROTATE_X);
    assert_near(x[5].angle_deg, 90, 0.0);
    assert_int_equal(x[6].kind, RAST_XF_ROTATE_Y);
    assert_near(x[6].angle_deg, -45, 0.0);
    assert_int_equal(x[7].kind, RAST_XF_ROTATE_Z);
    assert_near(x[7].angle_deg, 180, 1e-12);
    assert_int_equal(x[8].kind, RAST_XF_ROTATE_AXIS);
    assert_vec3_near(x[8].v, rast_vec3_make(0, 1, 1), 0.0);
    assert_vec3_near(x[8].p, rast_vec3_make(0, 0, 0), 0.0);
    assert_near(x[8].angle_deg, 45, 0.0);
    assert_vec3_near(x[9].p, rast_vec3_make(0, 1, 0), 0.0);
    assert_int_equal(x[10].kind, RAST_XF_REFLECT);
    assert_vec3_near(x[10].v, rast_vec3_make(1, 1, 0), 0.0);
    assert_vec3_near(x[11].v, rast_vec3_make(0, 0, 2), 0.0);
    assert_vec3_near(x[11].p, rast_vec3_make(0, 0, 1), 0.0);
    assert_int_equal(x[12].kind, RAST_XF_ALIGN);
    assert_vec3_near(x[12].v, rast_vec3_make(1, 0, 0), 0.0);
    assert_vec3_near(x[12].u, rast_vec3_make(0, 0, -1), 0.0);
    /* w x y z, normalised to a unit quaternion. */
    assert_int_equal(x[13].kind, RAST_XF_QUATERNION);
    assert_near(x[13].q.w, 0, 0.0);
    assert_near(x[13].q.z, 1, 0.0);
    /* The axis-angle form is cos(45°) + k sin(45°). */
    rast_quat q;
    assert_ok(rast_quat_from_axis_angle(rast_vec3_make(0, 0, 3), 90, &q));
    assert_near(x[14].q.w, q.w, 0.0);
    assert_near(x[14].q.z, q.z, 0.0);
    assert_near(x[14].q.z, sqrt(0.5), 1e-15);
    assert_near(x[14].q.x, 0, 0.0);
    /* A matrix is read row by row: m[r][c] is the (4r + c + 1)-th number. */
    assert_int_equal(x[15].kind, RAST_XF_MATRIX);
    assert_near(x[15].m.m[0][1], 2, 0.0);
    assert_near(x[15].m.m[1][0], 5, 0.0);
    assert_near(x[15].m.m[3][2], 15, 0.0);
    assert_mat4_near(x[16].m, rast_mat4_translate(rast_vec3_make(2, 3, 4)), 0.0);
    assert_int_equal(x[16].loc.line, 18);
    /* Transforms other than a matrix carry the identity there. */
    assert_mat4_near(x[0].m, rast_mat4_identity(), 0.0);
    rast_scene_free(&s);
}

/* ---- objects ---- */

static void object_kinds_and_defaults(void **state)
{
    (void)state;
    rast_scene s;
    load("object cube\nobject pyramid\nobject quad\nobject sphere\nobject grid\n", &s);
    assert_int_equal(s.object_count, 5);
    static const char *const kinds[] = {"cube", "pyramid", "quad", "sphere", "grid"};
    static const size_t nv[] = {8, 4, 4, 2 + 24 * 11, 81};
    static const size_t ni[] = {36, 12, 6, 6 * 24 * 11, 6 * 64};
    for (size_t i = 0; i < 5; i++) {
        const rast_object *o = &s.objects[i];
        assert_string_equal(o->kind, kinds[i]);
        assert_int_equal(o->mesh.primitive, RAST_TRIANGLES);
        assert_int_equal(o->mesh.vertex_count, nv[i]);
        assert_int_equal(o->mesh.index_count, ni[i]);
        assert_int_equal(o->shading, RAST_SHADE_SMOOTH);
        assert_int_equal(o->cull, RAST_CULL_NONE);
        assert_true(o->depth_test);
        assert_int_equal(o->xform_count, 0);
        assert_int_equal(o->loc.line, (int)i + 1);
        assert_int_equal(o->loc.col, 1);
        assert_color_eq(o->mesh.colors[0], (rast_color){1, 1, 1, 1});
    }
    /* The default sphere has radius 1 and the default grid side 2. */
    assert_near(rast_vec3_length(s.objects[3].mesh.positions[5]), 1.0, 1e-12);
    assert_vec3_near(s.objects[4].mesh.positions[0], rast_vec3_make(-1, 0, -1), 0.0);
    rast_scene_free(&s);
}

static void object_properties(void **state)
{
    (void)state;
    rast_scene s;
    load("object cube {\n  shading flat\n  cull back\n  depth off\n}\n"
         "object cube {\n  cull front\n  shading smooth\n  depth on\n}\n"
         "object sphere {\n  radius 2.5\n  slices 5\n  stacks 3\n  cull none\n}\n"
         "object grid {\n  size 10\n  divisions 2\n}\n",
         &s);
    assert_int_equal(s.objects[0].shading, RAST_SHADE_FLAT);
    assert_int_equal(s.objects[0].cull, RAST_CULL_BACK);
    assert_false(s.objects[0].depth_test);
    assert_int_equal(s.objects[1].shading, RAST_SHADE_SMOOTH);
    assert_int_equal(s.objects[1].cull, RAST_CULL_FRONT);
    assert_true(s.objects[1].depth_test);
    assert_int_equal(s.objects[2].mesh.vertex_count, 12);
    assert_int_equal(s.objects[2].mesh.index_count, 60);
    assert_int_equal(s.objects[2].cull, RAST_CULL_NONE);
    assert_near(rast_vec3_length(s.objects[2].mesh.positions[7]), 2.5, 1e-12);
    assert_int_equal(s.objects[3].mesh.vertex_count, 9);
    assert_vec3_near(s.objects[3].mesh.positions[8], rast_vec3_make(5, 0, 5), 0.0);
    rast_scene_free(&s);
}

static void explicit_triangles_lines_points(void **state)
{
    (void)state;
    rast_scene s;
    load("object triangles {\n  vertex 0 0 0\n  vertex 1 0 0 1 0 0\n  vertex 0 1 0 #00ff00\n"
         "}\nobject lines {\n  color 0.5 0.5 0.5\n  vertex 0 0 0 0 0 1 0.5\n  vertex 1 1 1\n}\n"
         "object points {\n  vertex 3 -2 -3\n}\n",
         &s);
    assert_int_equal(s.object_count, 3);
    const rast_mesh *t = &s.objects[0].mesh;
    assert_int_equal(t->primitive, RAST_TRIANGLES);
    assert_int_equal(t->vertex_count, 3);
    assert_int_equal(t->index_count, 3);
    assert_int_equal(t->indices[2], 2);
    assert_color_eq(t->colors[0], (rast_color){1, 1, 1, 1});
    assert_color_eq(t->colors[1], (rast_color){1, 0, 0, 1});
    assert_color_eq(t->colors[2], (rast_color){0, 1, 0, 1});
    const rast_mesh *l = &s.objects[1].mesh;
    assert_int_equal(l->primitive, RAST_LINES);
    assert_int_equal(l->index_count, 2);
    /* A colour on a vertex line beats the object's colour. */
    assert_color_eq(l->colors[0], (rast_color){0, 0, 1, 0.5});
    assert_color_eq(l->colors[1], (rast_color){0.5, 0.5, 0.5, 1});
    assert_string_equal(s.objects[1].kind, "lines");
    const rast_mesh *p = &s.objects[2].mesh;
    assert_int_equal(p->primitive, RAST_POINTS);
    assert_int_equal(p->index_count, 1);
    assert_vec3_near(p->positions[0], rast_vec3_make(3, -2, -3), 0.0);
    rast_scene_free(&s);
}

static void colour_modes(void **state)
{
    (void)state;
    rast_scene s;
    load("object cube {\n  color position\n  scale 5\n}\n"
         "object sphere {\n  color direction\n  radius 3\n}\n"
         "object pyramid {\n  color 0.1 0.2 0.3 0.4\n}\n"
         "object pyramid {\n  color #336699\n  colors 1 0 0  0 1 0\n    0 0 1  #ffffff\n}\n"
         "object quad {\n  color position\n}\n",
         &s);
    /* position: the unit cube becomes the RGB cube. */
    const rast_mesh *c = &s.objects[0].mesh;
    for (size_t i = 0; i < c->vertex_count; i++) {
        assert_color_eq(c->colors[i],
                        (rast_color){c->positions[i].x, c->positions[i].y, c->positions[i].z, 1});
    }
    /* direction: 0.5 + 0.5 n for the outward unit normal n. */
    const rast_mesh *sp = &s.objects[1].mesh;
    for (size_t i = 0; i < sp->vertex_count; i++) {
        rast_vec3 n = rast_vec3_scale(sp->positions[i], 1.0 / 3.0);
        assert_near(sp->colors[i].r, 0.5 + 0.5 * n.x, 1e-12);
        assert_near(sp->colors[i].g, 0.5 + 0.5 * n.y, 1e-12);
        assert_near(sp->colors[i].b, 0.5 + 0.5 * n.z, 1e-12);
    }
    assert_color_eq(s.objects[2].mesh.colors[3], (rast_color){0.1, 0.2, 0.3, 0.4});
    /* colors beats color, one per vertex, across lines. */
    const rast_mesh *p = &s.objects[3].mesh;
    assert_color_eq(p->colors[0], (rast_color){1, 0, 0, 1});
    assert_color_eq(p->colors[2], (rast_color){0, 0, 1, 1});
    assert_color_eq(p->colors[3], (rast_color){1, 1, 1, 1});
    /* A flat box: the missing extent gives 0. */
    assert_color_eq(s.objects[4].mesh.colors[2], (rast_color){1, 1, 0, 1});
    rast_scene_free(&s);
}

/* ---- groups ---- */

static void nested_groups_flatten_innermost_first(void **state)
{
    (void)state;
    static const char text[] = "group {\n"
                               "    translate 1 0 0\n"
                               "    scale 3\n"
                               "    group {\n"
                               "        rotate x 10\n"
                               "        object cube {\n"
                               "            scale 2\n"
                               "            rotate z 5\n"
                               "        }\n"
                               "        group {\n"
                               "            object quad\n"
                               "        }\n"
                               "    }\n"
                               "    object pyramid {\n"
                               "        rotate y 5\n"
                               "    }\n"
                               "}\n"
                               "object sphere\n";
    rast_scene s;
    load(text, &s);
    assert_int_equal(s.object_count, 4);
    /* cube: its own, then the inner group's, then the outer group's. */
    const rast_object *cube = &s.objects[0];
    assert_string_equal(cube->kind, "cube");
    assert_int_equal(cube->xform_count, 5);
    static const int cube_lines[] = {7, 8, 5, 2, 3};
    static const rast_xform_kind cube_kinds[] = {RAST_XF_SCALE, RAST_XF_ROTATE_Z, RAST_XF_ROTATE_X,
                                                 RAST_XF_TRANSLATE, RAST_XF_SCALE};
    for (size_t i = 0; i < 5; i++) {
        assert_int_equal(cube->xforms[i].kind, cube_kinds[i]);
        assert_int_equal(cube->xforms[i].loc.line, cube_lines[i]);
    }
    const rast_object *quad = &s.objects[1];
    assert_int_equal(quad->xform_count, 3);
    assert_int_equal(quad->xforms[0].loc.line, 5);
    assert_int_equal(quad->xforms[1].loc.line, 2);
    const rast_object *pyr = &s.objects[2];
    assert_int_equal(pyr->xform_count, 3);
    assert_int_equal(pyr->xforms[0].kind, RAST_XF_ROTATE_Y);
    assert_int_equal(pyr->xforms[1].kind, RAST_XF_TRANSLATE);
    assert_int_equal(pyr->xforms[2].kind, RAST_XF_SCALE);
    assert_int_equal(s.objects[3].xform_count, 0);
    /* In the notes' order, the cube's (0,0,0)->(2,0,0)->... ends where
     * P . S2 . Rz . Rx . T . S3 puts it. */
    rast_vec3 p;
    assert_ok(
        rast_mat4_apply_point(chain(cube->xforms, cube->xform_count), rast_vec3_make(1, 0, 0), &p));
    rast_mat4 want =
        rast_mat4_mul(rast_mat4_mul(rast_mat4_mul(rast_mat4_scale(rast_vec3_make(2, 2, 2)),
                                                  rast_mat4_rotate_z(5)),
                                    rast_mat4_rotate_x(10)),
                      rast_mat4_mul(rast_mat4_translate(rast_vec3_make(1, 0, 0)),
                                    rast_mat4_scale(rast_vec3_make(3, 3, 3))));
    rast_vec3 q;
    assert_ok(rast_mat4_apply_point(want, rast_vec3_make(1, 0, 0), &q));
    assert_vec3_near(p, q, 1e-12);
    rast_scene_free(&s);
}

/* ---- lexical matters ---- */

static void crlf_comments_tabs_and_blank_lines(void **state)
{
    (void)state;
    static const char lf[] = "size 64 32\n"
                             "background #102030\n"
                             "camera {\n"
                             "    near 2\n"
                             "    far 4\n"
                             "}\n"
                             "object cube {\n"
                             "    color 1 0 0\n"
                             "    matrix 1 0 0 0\n"
                             "           0 1 0 0\n"
                             "           0 0 1 0\n"
                             "           1 2 3 1\n"
                             "    rotate y 90\n"
                             "}\n";
    static const char crlf[] = "# a comment line\r\n"
                               "size\t64   32   # trailing comment\r\n"
                               "background #102030 #not a colour: a comment\r\n"
                               "   \r\n"
                               "camera {\r\n"
                               "\tnear 2\r\n"
                               "\tfar 4\r\n"
                               "}\r\n"
                               "object cube{\r\n"
                               "    color 1 0 0\r\n"
                               "    matrix 1 0 0 0   # rows may take a line each\r\n"
                               "\r\n"
                               "           0 1 0 0\r\n"
                               "           # comments and blank lines between rows\r\n"
                               "           0 0 1 0\r\n"
                               "           1 2 3 1\r\n"
                               "    rotate y 90\r\n"
                               "}";
    rast_scene a, b;
    load(lf, &a);
    load(crlf, &b);
    assert_int_equal(b.objects[0].xform_count, 2);
    assert_mat4_near(b.objects[0].xforms[0].m, rast_mat4_translate(rast_vec3_make(1, 2, 3)), 0.0);
    assert_color_eq(b.background, (rast_color){0x10 / 255.0, 0x20 / 255.0, 0x30 / 255.0, 1});
    /* Same model; the CRLF text has its statements on other lines. */
    assert_int_equal(a.objects[0].xform_count, b.objects[0].xform_count);
    assert_int_equal(b.objects[0].xforms[1].loc.line, 17);
    assert_int_equal(b.objects[0].loc.line, 9);
    b.objects[0].loc = a.objects[0].loc;
    for (size_t i = 0; i < b.objects[0].xform_count; i++) {
        b.objects[0].xforms[i].loc = a.objects[0].xforms[i].loc;
    }
    assert_scene_eq(&a, &b);
    rast_scene_free(&a);
    rast_scene_free(&b);
}

static void quoted_and_bare_paths(void **state)
{
    (void)state;
    rast_scene s;
    rast_error err = {0};
    /* Both spellings name the same file. */
    assert_ok(rast_scene_load_string("object obj models/house.obj\n"
                                     "object obj \"models/house.obj\" {\n}\n",
                                     RAST_SOURCE_DIR "/scenes/t.scene", &s, &err));
    assert_int_equal(s.object_count, 2);
    assert_int_equal(s.file_count, 2);
    assert_string_equal(s.files[1], RAST_SOURCE_DIR "/scenes/models/house.obj");
    assert_ptr_equal(s.objects[0].loc.file, s.files[0]);
    rast_scene_free(&s);
}

/* ---- includes ---- */

static void includes_are_relative_to_their_file(void **state)
{
    (void)state;
    test_make_dir(RAST_BINARY_DIR "/tests");
    test_make_dir(RAST_BINARY_DIR "/tests/scene-work");
    test_make_dir(WORK);
    test_make_dir(WORK "/parts");
    test_make_dir(WORK "/parts/deeper");
    test_make_dir(WORK "/models");
    test_write_file(WORK "/main.scene", "size 32 16\n"
                                        "object quad\n"
                                        "group {\n"
                                        "    translate 5 0 0\n"
                                        "    include \"parts/a.scene\"\n"
                                        "}\n"
                                        "include parts/a.scene\n");
    test_write_file(WORK "/parts/a.scene", "# a part\n"
                                           "object cube {\n"
                                           "    scale 2\n"
                                           "}\n"
                                           "include \"deeper/b.scene\"\n");
    test_write_file(WORK "/parts/deeper/b.scene", "group {\n"
                                                  "    rotate z 90\n"
                                                  "    object obj \"../../models/t.obj\"\n"
                                                  "}\n");
    test_write_file(WORK "/models/t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    rast_scene s;
    load_path(WORK "/main.scene", &s);
    assert_int_equal(s.width, 32);
    assert_int_equal(s.object_count, 5);
    /* Inside the group: the group's translation comes last. */
    const rast_object *cube = &s.objects[1];
    assert_string_equal(cube->loc.file, WORK "/parts/a.scene");
    assert_int_equal(cube->loc.line, 2);
    assert_int_equal(cube->xform_count, 2);
    assert_int_equal(cube->xforms[0].kind, RAST_XF_SCALE);
    assert_string_equal(cube->xforms[0].loc.file, WORK "/parts/a.scene");
    assert_int_equal(cube->xforms[1].kind, RAST_XF_TRANSLATE);
    assert_string_equal(cube->xforms[1].loc.file, WORK "/main.scene");
    const rast_object *obj = &s.objects[2];
    assert_string_equal(obj->kind, "obj");
    assert_string_equal(obj->loc.file, WORK "/parts/deeper/b.scene");
    assert_int_equal(obj->xform_count, 2);
    assert_int_equal(obj->xforms[0].kind, RAST_XF_ROTATE_Z);
    assert_int_equal(obj->xforms[1].kind, RAST_XF_TRANSLATE);
    /* The same files again, outside the group: no group transforms. */
    assert_int_equal(s.objects[3].xform_count, 1);
    assert_int_equal(s.objects[4].xform_count, 1);
    /* Each file once in the list, in the order first read. */
    assert_int_equal(s.file_count, 4);
    assert_string_equal(s.files[0], WORK "/main.scene");
    assert_string_equal(s.files[1], WORK "/parts/a.scene");
    assert_string_equal(s.files[2], WORK "/parts/deeper/b.scene");
    assert_string_equal(s.files[3], WORK "/parts/deeper/../../models/t.obj");
    assert_ptr_equal(s.objects[3].loc.file, s.objects[1].loc.file);
    rast_scene_free(&s);
}

/* ---- the shipped scenes ---- */

static void default_scene_matches_its_file(void **state)
{
    (void)state;
    rast_scene a, b;
    rast_error err = {0};
    assert_ok(rast_scene_load_default(&a, &err));
    load_path(RAST_SOURCE_DIR "/scenes/default.scene", &b);
    assert_scene_eq(&a, &b);
    assert_int_equal(a.width, 512);
    assert_int_equal(a.height, 512);
    assert_int_equal(a.object_count, 2);
    assert_string_equal(a.objects[0].kind, "cube");
    assert_string_equal(a.objects[1].kind, "pyramid");
    assert_true(a.camera.has_look_at);
    /* Two titles, the seven corners of the cube that show and the images
     * of the pyramid's four. */
    assert_int_equal(a.label_count, 13);
    rast_scene_free(&a);
    rast_scene_free(&b);
}

static void clip_volume_example_scene(void **state)
{
    (void)state;
    rast_scene s;
    load_path(RAST_SOURCE_DIR "/scenes/clip-volume-3-2-4.scene", &s);
    assert_near(s.camera.near_plane, 2, 0.0);
    assert_near(s.camera.far_plane, 4, 0.0);
    assert_false(s.camera.has_look_at);
    assert_int_equal(s.camera.view_count, 0);
    assert_near(s.camera.fov_deg, 0, 0.0);
    assert_int_equal(s.object_count, 1);
    const rast_mesh *m = &s.objects[0].mesh;
    assert_int_equal(m->primitive, RAST_POINTS);
    assert_int_equal(m->vertex_count, 3);
    assert_vec3_near(m->positions[0], rast_vec3_make(3, -2, -3), 0.0);
    assert_vec3_near(m->positions[1], rast_vec3_make(-2.4, 0.5, -2.6), 0.0);
    assert_vec3_near(m->positions[2], rast_vec3_make(1, 3.5, 0.5), 0.0);
    assert_int_equal(s.objects[0].xform_count, 0);
    rast_scene_free(&s);
}

static void every_shipped_scene_loads(void **state)
{
    (void)state;
    static const char *const scenes[] = {
        "default.scene",          "clip-volume-3-2-4.scene", "pyramid-rotate-axis.scene",
        "cube-perspective.scene", "include-demo.scene",      "obj-house.scene",
        "sphere-grid.scene",      "parts/axes.scene",        "parts/tower.scene",
        "parts/roof.scene"};
    for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/scenes/%s", RAST_SOURCE_DIR, scenes[i]);
        rast_scene s;
        load_path(path, &s);
        assert_true(s.object_count > 0);
        rast_scene_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(empty_scene_has_the_defaults),
        cmocka_unit_test(viewport_follows_the_size),
        cmocka_unit_test(viewport_statement),
        cmocka_unit_test(background_forms),
        cmocka_unit_test(camera_look_at_and_frustum),
        cmocka_unit_test(camera_view_block_in_order),
        cmocka_unit_test(camera_placement_is_undone),
        cmocka_unit_test(every_transform_statement),
        cmocka_unit_test(object_kinds_and_defaults),
        cmocka_unit_test(object_properties),
        cmocka_unit_test(explicit_triangles_lines_points),
        cmocka_unit_test(colour_modes),
        cmocka_unit_test(nested_groups_flatten_innermost_first),
        cmocka_unit_test(crlf_comments_tabs_and_blank_lines),
        cmocka_unit_test(quoted_and_bare_paths),
        cmocka_unit_test(includes_are_relative_to_their_file),
        cmocka_unit_test(default_scene_matches_its_file),
        cmocka_unit_test(clip_volume_example_scene),
        cmocka_unit_test(every_shipped_scene_loads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
