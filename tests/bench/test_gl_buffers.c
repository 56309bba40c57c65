/*
 * test_gl_buffers - rast-bench draws GL from buffer objects filled once
 * (gl_scene_upload, gl_scene_draw_buffers); rast-osmesa draws from the
 * scene's arrays of doubles (gl_scene_draw). The benchmark is only fair to
 * rast-osmesa's picture if the two give the same bytes: GL's vertex stage
 * computes in floats either way. These cases pin that, and the errors of
 * the upload.
 */
#include "check.h"

#include "gl_scene.h"
#include "rast/scene.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext context;

static int open_context(void **state)
{
    (void)state;
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    return context != NULL ? 0 : -1;
}

static int close_context(void **state)
{
    (void)state;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
    return 0;
}

/* A colour buffer of the scene's size, current, bottom row first. */
static uint8_t *use_buffer(const rast_scene *sc)
{
    uint8_t *rgba = calloc((size_t)sc->width * (size_t)sc->height, 4);
    assert_non_null(rgba);
    assert_true(OSMesaMakeCurrent(context, rgba, GL_UNSIGNED_BYTE, sc->width, sc->height));
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return rgba;
}

/* How many pixels differ from the first one (the background, here). */
static size_t pixels_unlike_first(const uint8_t *rgba, size_t n)
{
    size_t count = 0;
    for (size_t i = 1; i < n; i++) {
        count += memcmp(rgba + 4 * i, rgba, 4) != 0;
    }
    return count;
}

/* Both ways of drawing give the same bytes, and something was drawn. */
static void assert_same_both_ways(const rast_scene *sc)
{
    rast_error err = {0};
    size_t n = (size_t)sc->width * (size_t)sc->height;
    uint8_t *arrays = use_buffer(sc);
    assert_ok(gl_scene_draw(sc, NULL, &err));
    uint8_t *buffers = use_buffer(sc);
    gl_scene_buffers bufs;
    assert_ok(gl_scene_upload(sc, &bufs, &err));
    assert_int_equal(bufs.object_count, sc->object_count);
    /* Twice: the buffers stay valid from frame to frame. */
    assert_ok(gl_scene_draw_buffers(sc, &bufs, NULL, &err));
    assert_ok(gl_scene_draw_buffers(sc, &bufs, NULL, &err));
    gl_scene_buffers_free(&bufs);
    assert_null(bufs.names);
    assert_true(pixels_unlike_first(arrays, n) > 0);
    assert_memory_equal(arrays, buffers, n * 4);
    free(arrays);
    free(buffers);
}

static void load_file(const char *path, rast_scene *sc)
{
    rast_error err = {0};
    if (rast_scene_load_file(path, sc, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
}

/* Smooth triangles, depth test, flat shading (tiny.scene); culling and flat
 * shading (state.scene); lines and points (prims.scene). */
static void gl_buffers_same_picture_small_scenes(void **state)
{
    (void)state;
    static const char *const paths[] = {RAST_SOURCE_DIR "/tests/bench/tiny.scene",
                                        RAST_SOURCE_DIR "/tests/osmesa/state.scene",
                                        RAST_SOURCE_DIR "/tests/osmesa/prims.scene"};
    for (size_t i = 0; i < sizeof paths / sizeof paths[0]; i++) {
        rast_scene sc;
        load_file(paths[i], &sc);
        assert_same_both_ways(&sc);
        rast_scene_free(&sc);
    }
}

/* The default scene and the 51 200-triangle torus knot, in perspective with
 * back faces culled: many small triangles and clipping-free depth ties. */
static void gl_buffers_same_picture_meshes(void **state)
{
    (void)state;
    rast_error err = {0};
    rast_scene sc;
    assert_ok(rast_scene_load_default(&sc, &err));
    assert_same_both_ways(&sc);
    rast_scene_free(&sc);
    static const char text[] = "size 160 120\n"
                               "camera {\n    eye 0 1 6\n    at 0 0 0\n    fov 45\n    far 20\n}\n"
                               "object obj \"models/torus-knot.obj\" {\n"
                               "    color direction\n    cull back\n}\n";
    if (rast_scene_load_string(text, RAST_SOURCE_DIR "/scenes/bench-test.scene", &sc, &err) !=
        RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_int_equal(sc.objects[0].mesh.index_count, 3 * 51200);
    assert_same_both_ways(&sc);
    rast_scene_free(&sc);
}

/* A coordinate a float cannot hold: the upload refuses it, located at the
 * object, and leaves nothing behind. */
static void gl_buffers_float_range(void **state)
{
    (void)state;
    static const char text[] = "size 8 8\n"
                               "object triangles {\n"
                               "    vertex 0 0 -2\n    vertex 1e39 0 -2\n    vertex 0 1 -2\n}\n";
    rast_error err = {0};
    rast_scene sc;
    assert_ok(rast_scene_load_string(text, "huge.scene", &sc, &err));
    uint8_t *rgba = use_buffer(&sc);
    gl_scene_buffers bufs;
    assert_int_equal(gl_scene_upload(&sc, &bufs, &err), RAST_ELIMIT);
    assert_non_null(strstr(err.message, "huge.scene:2:1: error: "));
    assert_non_null(strstr(err.message, "vertex 2 has a coordinate that does not fit a float"));
    assert_int_equal(bufs.object_count, 0);
    assert_null(bufs.names);
    gl_scene_buffers_free(&bufs);
    rast_scene_free(&sc);
    free(rgba);
}

/* Buffers made for one scene are refused for another, and none at all. */
static void gl_buffers_wrong_scene(void **state)
{
    (void)state;
    rast_error err = {0};
    rast_scene one, two;
    assert_ok(rast_scene_load_string("size 8 8\nobject cube\n", "one.scene", &one, &err));
    assert_ok(
        rast_scene_load_string("size 8 8\nobject cube\nobject cube\n", "two.scene", &two, &err));
    uint8_t *rgba = use_buffer(&one);
    gl_scene_buffers bufs;
    assert_ok(gl_scene_upload(&one, &bufs, &err));
    assert_int_equal(gl_scene_draw_buffers(&two, &bufs, NULL, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "not this scene's"));
    assert_int_equal(gl_scene_draw_buffers(&one, NULL, NULL, &err), RAST_EINVAL);
    assert_ok(gl_scene_draw_buffers(&one, &bufs, NULL, &err));
    gl_scene_buffers_free(&bufs);
    gl_scene_buffers_free(&bufs); /* an empty one is fine */
    rast_scene_free(&one);
    rast_scene_free(&two);
    free(rgba);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gl_buffers_same_picture_small_scenes),
        cmocka_unit_test(gl_buffers_same_picture_meshes),
        cmocka_unit_test(gl_buffers_float_range),
        cmocka_unit_test(gl_buffers_wrong_scene),
    };
    return cmocka_run_group_tests(tests, open_context, close_context);
}
