/*
 * test_gl_matrices - the matrices GL builds from rast-osmesa's calls against
 * the matrices rast's pipeline uses (rast_object_matrices_of).
 *
 * rast-osmesa never computes a matrix: it issues glTranslated, glRotated,
 * glScaled, glFrustum (and glMultMatrixd for what GL lacks), in the reverse
 * of the scene's order. Reading GL's modelview and projection matrices back
 * and finding rast's model . view and S_fov . N in them checks both: the
 * notes' mathematics in rast, and the call order in rast-osmesa.
 *
 * GL hands a matrix back column by column; the numbers of the column-vector
 * matrix read column by column are the numbers of its transpose, the notes'
 * row matrix, read row by row. So GL's array IS rast's m[0][0], m[0][1], ...
 *
 * GL keeps its matrices in float, so entries agree to about 1e-6 of their
 * size, not exactly. rast's reflection matrices carry the weight
 * w = |n|^2 (notes §2.7), so both sides are divided by their (3,3) entry
 * before the comparison when the chain is affine.
 *
 * And the mapping is complete: every transform a scene statement writes
 * has its GL calls.
 */
#include "check.h"

#include "gl_scene.h"
#include "scene/statements.h"

#include "rast/pipeline.h"
#include "rast/scene.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext context;
static uint8_t pixels[8 * 8 * 4];

static int open_context(void **state)
{
    (void)state;
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (context == NULL || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, 8, 8)) {
        return -1;
    }
    return 0;
}

static int close_context(void **state)
{
    (void)state;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
    return 0;
}

/* A scene of one object with the given transforms, made by hand. */
typedef struct one_object {
    rast_scene scene;
    rast_object object;
} one_object;

static void one_object_init(one_object *o, rast_xform *xf, size_t n)
{
    rast_scene_init(&o->scene);
    memset(&o->object, 0, sizeof o->object);
    strcpy(o->object.kind, "test");
    o->object.xforms = xf;
    o->object.xform_count = n;
    o->object.depth_test = true;
    o->scene.objects = &o->object;
    o->scene.object_count = 1;
}

static rast_mat4 gl_matrix(GLenum which)
{
    double a[16];
    glGetDoublev(which, a);
    rast_mat4 m;
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            m.m[r][c] = a[4 * r + c];
        }
    }
    return m;
}

static double max_abs(rast_mat4 m)
{
    double x = 0.0;
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            x = fmax(x, fabs(m.m[r][c]));
        }
    }
    return x;
}

/* Divide by the (3,3) entry when the last column is (0, 0, 0, w), w != 0. */
static rast_mat4 normalised(rast_mat4 m)
{
    if (m.m[0][3] == 0.0 && m.m[1][3] == 0.0 && m.m[2][3] == 0.0 && m.m[3][3] != 0.0) {
        return rast_mat4_scale_by(m, 1.0 / m.m[3][3]);
    }
    return m;
}

static void check_close(rast_mat4 gl, rast_mat4 want, const char *what, int line)
{
    gl = normalised(gl);
    want = normalised(want);
    double tol = 2e-6 * (1.0 + max_abs(want));
    double diff = rast_mat4_max_diff(gl, want);
    if (diff > tol) {
        print_error("%s: GL and rast differ by %g (tolerance %g), line %d\n", what, diff, tol,
                    line);
        for (int r = 0; r < 4; r++) {
            print_error("  gl   %12.6f %12.6f %12.6f %12.6f   rast %12.6f %12.6f %12.6f %12.6f\n",
                        gl.m[r][0], gl.m[r][1], gl.m[r][2], gl.m[r][3], want.m[r][0], want.m[r][1],
                        want.m[r][2], want.m[r][3]);
        }
        fail();
    }
}

/* GL's modelview against rast's model . view, and GL's projection (with
 * rast-osmesa's z flip) against rast's S_fov . N. */
static void check_scene(const rast_scene *sc, int line)
{
    rast_error err = {0};
    rast_object_matrices mats;
    assert_ok(rast_object_matrices_of(sc, 0, &mats, &err));
    assert_ok(gl_scene_load_matrices(sc, 0, NULL, &err));
    check_close(gl_matrix(GL_MODELVIEW_MATRIX), rast_mat4_mul(mats.model, mats.view), "modelview",
                line);
    check_close(gl_matrix(GL_PROJECTION_MATRIX), rast_mat4_mul(mats.fov, mats.n), "projection",
                line);
}

/* ---- random transforms of every kind ---- */

static rast_xform random_xform(rast_test_rng *rng, rast_xform_kind kind)
{
    rast_xform xf;
    memset(&xf, 0, sizeof xf);
    xf.kind = kind;
    xf.angle_deg = rast_test_rng_uniform(rng, -360.0, 360.0);
    xf.v = rast_test_rng_vec3(rng, -5.0, 5.0);
    xf.p = rast_test_rng_vec3(rng, -3.0, 3.0);
    switch (kind) {
    case RAST_XF_SCALE:
        xf.v = rast_vec3_make(rast_test_rng_uniform(rng, 0.2, 3.0),
                              -rast_test_rng_uniform(rng, 0.2, 3.0),
                              rast_test_rng_uniform(rng, 0.2, 3.0));
        break;
    case RAST_XF_ROTATE_AXIS:
    case RAST_XF_REFLECT:
        xf.v = rast_vec3_scale(rast_test_rng_direction(rng), rast_test_rng_uniform(rng, 0.5, 3));
        break;
    case RAST_XF_ALIGN:
        xf.v = rast_test_rng_direction(rng);
        xf.u = rast_test_rng_direction(rng);
        break;
    case RAST_XF_QUATERNION:
        xf.q = rast_quat_make(rast_test_rng_uniform(rng, -1, 1), rast_test_rng_uniform(rng, -1, 1),
                              rast_test_rng_uniform(rng, -1, 1), rast_test_rng_uniform(rng, -1, 1));
        break;
    case RAST_XF_MATRIX:
        xf.m = rast_mat4_identity();
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 3; c++) {
                xf.m.m[r][c] = rast_test_rng_uniform(rng, -2.0, 2.0);
            }
        }
        break;
    default:
        break;
    }
    return xf;
}

static const rast_xform_kind all_kinds[] = {
    RAST_XF_TRANSLATE,   RAST_XF_SCALE,   RAST_XF_ROTATE_X, RAST_XF_ROTATE_Y,   RAST_XF_ROTATE_Z,
    RAST_XF_ROTATE_AXIS, RAST_XF_REFLECT, RAST_XF_ALIGN,    RAST_XF_QUATERNION, RAST_XF_MATRIX};
#define KIND_COUNT (sizeof all_kinds / sizeof all_kinds[0])

static void each_kind_alone(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(502);
    for (size_t k = 0; k < KIND_COUNT; k++) {
        for (int i = 0; i < 100; i++) {
            rast_xform xf = random_xform(&rng, all_kinds[k]);
            one_object o;
            one_object_init(&o, &xf, 1);
            check_scene(&o.scene, __LINE__);
        }
    }
}

/* Chains of three, in every order the generator happens to pick: the call
 * order is what these catch. */
static void chains_of_three(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(2024);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_xform xf[3];
        for (int j = 0; j < 3; j++) {
            size_t k = (size_t)rast_test_rng_uniform(&rng, 0.0, (double)KIND_COUNT);
            xf[j] = random_xform(&rng, all_kinds[k < KIND_COUNT ? k : 0]);
        }
        one_object o;
        one_object_init(&o, xf, 3);
        check_scene(&o.scene, __LINE__);
    }
}

/* Rotate z 90 then translate (1, 0, 0): the origin goes to (1, 0, 0), not
 * to (0, 1, 0); GL's matrix then has (1, 0, 0) where rast's bottom row is. */
static void order_rotate_then_translate(void **state)
{
    (void)state;
    rast_xform xf[2];
    memset(xf, 0, sizeof xf);
    xf[0].kind = RAST_XF_ROTATE_Z;
    xf[0].angle_deg = 90.0;
    xf[1].kind = RAST_XF_TRANSLATE;
    xf[1].v = rast_vec3_make(1, 0, 0);
    one_object o;
    one_object_init(&o, xf, 2);
    rast_error err = {0};
    assert_ok(gl_scene_load_matrices(&o.scene, 0, NULL, &err));
    rast_mat4 gl = gl_matrix(GL_MODELVIEW_MATRIX);
    assert_near(gl.m[3][0], 1.0, 1e-6);
    assert_near(gl.m[3][1], 0.0, 1e-6);
    assert_near(gl.m[0][1], 1.0, 1e-6); /* R_z row form: (1,0,0) -> (0,1,0) */
    check_scene(&o.scene, __LINE__);
}

static void align_parallel_and_opposite(void **state)
{
    (void)state;
    const rast_vec3 dirs[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}, {-3, 0.5, 2}};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        for (int sign = -1; sign <= 1; sign += 2) {
            rast_xform xf;
            memset(&xf, 0, sizeof xf);
            xf.kind = RAST_XF_ALIGN;
            xf.v = dirs[i];
            xf.u = rast_vec3_scale(dirs[i], 2.0 * sign);
            one_object o;
            one_object_init(&o, &xf, 1);
            check_scene(&o.scene, __LINE__);
        }
    }
}

/* ---- the camera ---- */

static void look_at_random(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(77);
    int done = 0;
    while (done < PROPERTY_CASES) {
        rast_xform xf = random_xform(&rng, RAST_XF_ROTATE_AXIS);
        one_object o;
        one_object_init(&o, &xf, 1);
        rast_camera *cam = &o.scene.camera;
        cam->has_look_at = true;
        cam->eye = rast_test_rng_vec3(&rng, -10, 10);
        cam->at = rast_test_rng_vec3(&rng, -10, 10);
        cam->up = rast_test_rng_direction(&rng);
        rast_vec3 f = rast_vec3_sub(cam->at, cam->eye);
        double side = rast_vec3_length(rast_vec3_cross(f, cam->up));
        if (side < 0.05 * rast_vec3_length(f) * rast_vec3_length(cam->up)) {
            continue; /* nearly parallel: both refuse it, tested below */
        }
        cam->near_plane = rast_test_rng_uniform(&rng, 0.1, 2.0);
        cam->far_plane = cam->near_plane + rast_test_rng_uniform(&rng, 0.5, 50.0);
        if (done % 2 == 1) {
            cam->fov_deg = rast_test_rng_uniform(&rng, 5.0, 170.0);
            cam->aspect = done % 4 == 1 ? 0.0 : rast_test_rng_uniform(&rng, 0.2, 5.0);
        }
        rast_viewport vp = {37.5, 20, 75, 40, 16777215.0};
        o.scene.viewport = vp;
        check_scene(&o.scene, __LINE__);
        done++;
    }
}

/* ---- the cameras of chapter 3 ---- */

/* The whole chain, object to clip, scaled so that its w column has unit
 * length: GL's w is e, rast's |(a, b, c)| e or k (the notes' scale), the
 * same projection. */
static rast_mat4 w_normalised(rast_mat4 m)
{
    double len = sqrt(m.m[0][3] * m.m[0][3] + m.m[1][3] * m.m[1][3] + m.m[2][3] * m.m[2][3] +
                      m.m[3][3] * m.m[3][3]);
    return rast_mat4_scale_by(m, 1.0 / len);
}

static void check_projection_camera(const rast_scene *sc, int line)
{
    rast_error err = {0};
    rast_object_matrices mats;
    assert_ok(rast_object_matrices_of(sc, 0, &mats, &err));
    assert_ok(gl_scene_load_matrices(sc, 0, NULL, &err));
    rast_mat4 gl = rast_mat4_mul(gl_matrix(GL_MODELVIEW_MATRIX), gl_matrix(GL_PROJECTION_MATRIX));
    rast_mat4 want = rast_mat4_chain((rast_mat4[]){mats.model, mats.view, mats.fov, mats.n}, 4);
    gl = w_normalised(gl);
    want = w_normalised(want);
    double diff = rast_mat4_max_diff(gl, want), tol = 1e-5 * (1.0 + max_abs(want));
    if (diff > tol) {
        print_error("camera of chapter 3: GL and rast differ by %g (tolerance %g), line %d\n", diff,
                    tol, line);
        fail();
    }
}

/* A random view plane, its window and a camera of each kind on it. */
static void random_projection_camera(rast_test_rng *rng, rast_camera *cam, int kind)
{
    rast_vec3 n = rast_vec3_scale(rast_test_rng_direction(rng), rast_test_rng_uniform(rng, 0.3, 4));
    if (kind == 3) {
        n = rast_vec3_make(0, rast_test_rng_uniform(rng, -2, 2) > 0 ? 2 : -0.5, 0); /* along y */
    }
    cam->plane = rast_plane_make(n.x, n.y, n.z, rast_test_rng_uniform(rng, -3, 3));
    double x0 = rast_test_rng_uniform(rng, -3, 1), y0 = rast_test_rng_uniform(rng, -3, 1);
    cam->window[0] = x0;
    cam->window[1] = y0;
    cam->window[2] = x0 + rast_test_rng_uniform(rng, 0.5, 4);
    cam->window[3] = y0 + rast_test_rng_uniform(rng, 0.5, 4);
    cam->near_plane = rast_test_rng_uniform(rng, -2, 1);
    cam->far_plane = cam->near_plane + rast_test_rng_uniform(rng, 0.5, 20);
    cam->projection = (rast_projection_kind)(1 + kind % 3);
    rast_vec3 unit;
    assert_ok(rast_vec3_normalize(n, &unit));
    if (cam->projection == RAST_PROJECT_PARALLEL) {
        /* At least 0.3 of the way along the normal, either sense. */
        rast_vec3 side = rast_vec3_scale(rast_test_rng_direction(rng), 0.9);
        double along =
            rast_test_rng_uniform(rng, 0.3, 1.0) * (rast_test_rng_uniform(rng, -1, 1) > 0 ? 1 : -1);
        cam->direction = rast_vec3_add(rast_vec3_scale(unit, along), side);
    }
    if (cam->projection == RAST_PROJECT_PERSPECTIVE) {
        /* 0.5 to 5 from the plane, on either side. */
        double dist =
            rast_test_rng_uniform(rng, 0.5, 5) * (rast_test_rng_uniform(rng, -1, 1) > 0 ? 1 : -1);
        rast_vec3 foot = rast_vec3_scale(unit, cam->plane.d / rast_vec3_length(n));
        cam->centre = rast_vec3_add(rast_vec3_add(foot, rast_vec3_scale(unit, dist)),
                                    rast_vec3_scale(rast_test_rng_direction(rng), 0.4));
        cam->near_plane = rast_test_rng_uniform(rng, 0.1, 2);
        cam->far_plane = cam->near_plane + rast_test_rng_uniform(rng, 0.5, 20);
    }
}

static void projection_cameras_random(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(313);
    for (int i = 0; i < PROPERTY_CASES; i++) {
        rast_xform xf = random_xform(&rng, RAST_XF_ROTATE_AXIS);
        one_object o;
        one_object_init(&o, &xf, 1);
        rast_camera *cam = &o.scene.camera;
        random_projection_camera(&rng, cam, i % 4 == 3 ? 3 : i % 3);
        rast_xform view = random_xform(&rng, RAST_XF_TRANSLATE);
        if (i % 2 == 1) {
            cam->view = &view;
            cam->view_count = 1;
        }
        check_projection_camera(&o.scene, __LINE__);
    }
}

/* Straight down and straight up, where the yaw angle is undefined. */
static void look_at_vertical(void **state)
{
    (void)state;
    const rast_vec3 ups[] = {{0, 0, -1}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
    for (int dir = -1; dir <= 1; dir += 2) {
        for (size_t i = 0; i < sizeof ups / sizeof ups[0]; i++) {
            one_object o;
            one_object_init(&o, NULL, 0);
            rast_camera *cam = &o.scene.camera;
            cam->has_look_at = true;
            cam->eye = rast_vec3_make(1, 5.0 * dir, 2);
            cam->at = rast_vec3_make(1, 0, 2);
            cam->up = ups[i];
            check_scene(&o.scene, __LINE__);
        }
    }
}

static void view_transforms_then_object(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(9);
    for (int i = 0; i < 200; i++) {
        rast_xform model[2], view[2];
        for (int j = 0; j < 2; j++) {
            model[j] = random_xform(&rng, all_kinds[(size_t)(i + j) % KIND_COUNT]);
            view[j] = random_xform(&rng, all_kinds[(size_t)(i + 3 * j + 1) % KIND_COUNT]);
        }
        one_object o;
        one_object_init(&o, model, 2);
        rast_camera *cam = &o.scene.camera;
        cam->view = view;
        cam->view_count = 2;
        cam->has_look_at = i % 2 == 0;
        cam->eye = rast_vec3_make(1, 2, 3);
        cam->at = rast_vec3_make(-1, 0.5, -2);
        cam->up = rast_vec3_make(0, 1, 0);
        check_scene(&o.scene, __LINE__);
    }
}

/* ---- refusals ---- */

static void zero_axis_is_refused_at_its_statement(void **state)
{
    (void)state;
    rast_xform xf;
    memset(&xf, 0, sizeof xf);
    xf.kind = RAST_XF_ROTATE_AXIS;
    xf.angle_deg = 30.0;
    xf.loc = (rast_source_loc){"t.scene", 3, 5};
    one_object o;
    one_object_init(&o, &xf, 1);
    rast_error err = {0};
    assert_int_equal(gl_scene_load_matrices(&o.scene, 0, NULL, &err), RAST_EDEGENERATE);
    assert_string_equal(err.message, "t.scene:3:5: error: rotate: the axis is the zero vector");
}

/* Every kind of transform a scene statement writes (the scene's transform
 * table) has its GL calls, and no kind is written by two statements: a new
 * transform statement must come with its mapping to GL. */
static void every_transform_statement_has_gl_calls(void **state)
{
    (void)state;
    int made[RAST_XF_MATRIX + 1] = {0};
    const scene_table *t = &scene_transform_table;
    for (size_t i = 0; i < t->count; i++) {
        assert_true(t->rows[i].make_count > 0);
        for (size_t k = 0; k < t->rows[i].make_count; k++) {
            rast_xform_kind kind = t->rows[i].makes[k];
            if (!gl_scene_maps_xform(kind)) {
                fail_msg("'%s' writes kind %d, which rast-osmesa does not draw", t->rows[i].word,
                         (int)kind);
            }
            assert_true((int)kind <= RAST_XF_MATRIX);
            made[kind]++;
            assert_string_equal(rast_xform_statement(kind), t->rows[i].word);
        }
    }
    for (int kind = 0; kind <= RAST_XF_MATRIX; kind++) {
        assert_int_equal(made[kind], 1);
    }
    assert_false(gl_scene_maps_xform((rast_xform_kind)(RAST_XF_MATRIX + 1)));
}

static void eye_at_target_is_refused(void **state)
{
    (void)state;
    one_object o;
    one_object_init(&o, NULL, 0);
    o.scene.camera.has_look_at = true;
    o.scene.camera.eye = rast_vec3_make(1, 1, 1);
    o.scene.camera.at = rast_vec3_make(1, 1, 1);
    o.scene.camera.up = rast_vec3_make(0, 1, 0);
    rast_error err = {0};
    assert_int_equal(gl_scene_load_matrices(&o.scene, 0, NULL, &err), RAST_EDEGENERATE);
    o.scene.camera.at = rast_vec3_make(1, 3, 1); /* up along the view */
    assert_int_equal(gl_scene_load_matrices(&o.scene, 0, NULL, &err), RAST_EDEGENERATE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_kind_alone),
        cmocka_unit_test(chains_of_three),
        cmocka_unit_test(order_rotate_then_translate),
        cmocka_unit_test(align_parallel_and_opposite),
        cmocka_unit_test(look_at_random),
        cmocka_unit_test(look_at_vertical),
        cmocka_unit_test(projection_cameras_random),
        cmocka_unit_test(view_transforms_then_object),
        cmocka_unit_test(zero_axis_is_refused_at_its_statement),
        cmocka_unit_test(eye_at_target_is_refused),
        cmocka_unit_test(every_transform_statement_has_gl_calls),
    };
    return cmocka_run_group_tests_name("gl_matrices", tests, open_context, close_context);
}
