/* Wavefront OBJ meshes: every index form, negative indices, n-gon fans,
 * the statements that are read and ignored, CRLF and a missing final
 * newline, and errors located inside the OBJ file with the scene that
 * named it. */
#include "check.h"

#include "scene/context.h"
#include "scene/obj.h"
#include "scene/shapes.h"

#include "rast/scene.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/obj"

static const scene_file obj_file = {"m.obj", {false, 0, 0}, NULL, 0, 0};

/* Parse len bytes of OBJ text with the given limits into its triangles
 * (the file must draw nothing else); the mesh must be freed with
 * scene_mesh_free. */
static rast_status parse_n(const char *text, size_t len, size_t max_v, size_t max_i, rast_mesh *m,
                           rast_error *err, bool *colored)
{
    scene_obj obj;
    rast_status st = scene_obj_parse(text, len, &obj_file, max_v, max_i, NULL, NULL, err, &obj);
    *m = (rast_mesh){0};
    if (st == RAST_OK) {
        assert_int_equal(obj.part_count, 1);
        assert_int_equal(obj.parts[0].primitive, RAST_TRIANGLES);
        /* Its mesh over all the file's vertices. */
        *m = (rast_mesh){.primitive = RAST_TRIANGLES,
                         .positions = obj.positions,
                         .colors = obj.colors,
                         .vertex_count = obj.vertex_count,
                         .indices = obj.parts[0].indices,
                         .index_count = obj.parts[0].index_count};
        obj.positions = NULL;
        obj.colors = NULL;
        obj.parts[0].indices = NULL;
    }
    if (colored != NULL) {
        *colored = obj.has_colors;
    }
    scene_obj_free(&obj); /* what else it read: normals, materials */
    return st;
}

static rast_status parse(const char *text, rast_mesh *m, rast_error *err, bool *colored)
{
    return parse_n(text, strlen(text), RAST_SCENE_MAX_VERTICES, RAST_SCENE_MAX_INDICES, m, err,
                   colored);
}

static void parse_ok(const char *text, rast_mesh *m)
{
    rast_error err = {0};
    rast_status st = parse(text, m, &err, NULL);
    if (st != RAST_OK) {
        fail_msg("OBJ did not parse: %s", err.message);
    }
}

/* The error must be exactly at `where` ("m.obj:L:C: error: ") and say `what`. */
static void parse_fails(const char *text, rast_status want, const char *where, const char *what)
{
    rast_error err = {0};
    rast_mesh m = {0};
    rast_status st = parse(text, &m, &err, NULL);
    if (st != want || strncmp(err.message, where, strlen(where)) != 0 ||
        strstr(err.message, what) == NULL) {
        fail_msg("want %d '%s...%s', got %d '%s'", want, where, what, st, err.message);
    }
    assert_null(m.positions);
}

static void assert_indices(const rast_mesh *m, const uint32_t *want, size_t n)
{
    assert_int_equal(m->index_count, n);
    for (size_t i = 0; i < n; i++) {
        if (m->indices[i] != want[i]) {
            fail_msg("index %zu is %u, want %u", i, m->indices[i], want[i]);
        }
    }
}

static const char square[] = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n";

static void every_index_form(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text, "%sf 1 2 3\nf 1/1 2/2 3/1\nf 1//1 2//1 3//1\nf 1/2/1 2/1/1 3/2/1\n",
             square);
    rast_mesh m;
    parse_ok(text, &m);
    static const uint32_t want[] = {0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
    assert_indices(&m, want, 12);
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.primitive, RAST_TRIANGLES);
    assert_vec3_near(m.positions[2], rast_vec3_make(1, 1, 0), 0.0);
    scene_mesh_free(&m);
}

static void negative_indices_count_back(void **state)
{
    (void)state;
    /* -1 is the latest vertex at the face's line, not at the end of the file. */
    rast_mesh m;
    parse_ok("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nf -3/-1/-1 -2//-1 -1/-1\n"
             "v 0 1 0\nf -4 -2 -1\n",
             &m);
    static const uint32_t want[] = {0, 1, 2, 0, 2, 3};
    assert_indices(&m, want, 6);
    scene_mesh_free(&m);
}

static void ngons_are_fanned(void **state)
{
    (void)state;
    rast_mesh m;
    parse_ok("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n", &m);
    static const uint32_t want[] = {0, 1, 2, 0, 2, 3, 0, 3, 4};
    assert_indices(&m, want, 9);
    scene_mesh_free(&m);
}

static void ignored_statements_and_comments(void **state)
{
    (void)state;
    rast_mesh m;
    parse_ok("# a comment\nmtllib house.mtl\no thing\ng part one\ns off\ns 1\nusemtl red\n"
             "\n   \t\nv 0 0 0 # the origin\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0.5 0.5\n"
             "f 1 2 3 # one triangle\n",
             &m);
    assert_int_equal(m.vertex_count, 3);
    assert_int_equal(m.index_count, 3);
    scene_mesh_free(&m);
}

static void crlf_and_no_final_newline(void **state)
{
    (void)state;
    rast_mesh a, b;
    parse_ok("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 0 0 1\r\nf 1 2 3\r\nf 1 2 4", &a);
    parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n", &b);
    assert_int_equal(a.vertex_count, 4);
    assert_int_equal(a.index_count, 6);
    assert_memory_equal(a.indices, b.indices, 6 * sizeof *a.indices);
    assert_memory_equal(a.positions, b.positions, 4 * sizeof *a.positions);
    scene_mesh_free(&a);
    scene_mesh_free(&b);
}

static void vertex_colours_and_w(void **state)
{
    (void)state;
    rast_mesh m;
    rast_error err = {0};
    bool colored = false;
    assert_ok(parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n", &m, &err, &colored));
    assert_true(colored);
    assert_near(m.colors[1].g, 1.0, 0.0);
    assert_near(m.colors[1].r, 0.0, 0.0);
    scene_mesh_free(&m);
    /* v x y z w: the weight is read and ignored; no colours means white. */
    assert_ok(parse("v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1 2 3\n", &m, &err, &colored));
    assert_false(colored);
    assert_near(m.colors[0].r + m.colors[0].g + m.colors[0].b, 3.0, 0.0);
    scene_mesh_free(&m);
    /* Colours on some vertices only: none are used, every vertex is white. */
    assert_ok(parse("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n", &m, &err, &colored));
    assert_false(colored);
    for (size_t i = 0; i < 3; i++) {
        assert_near(m.colors[i].r + m.colors[i].g + m.colors[i].b + m.colors[i].a, 4.0, 0.0);
    }
    scene_mesh_free(&m);
}

static void errors_are_located_in_the_obj(void **state)
{
    (void)state;
    parse_fails("v 0 0 0\nv 1 0 0\nf 1 2 3\n", RAST_EPARSE,
                "m.obj:3:7: error: ", "vertex index 3 is out of range (2 defined so far)");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", RAST_EPARSE,
                "m.obj:4:3: error: ", "index 0");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "vertex index -4 is out of range");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "texture coordinate index 1 is out of range (0 defined");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3//2\n", RAST_EPARSE,
                "m.obj:5:7: error: ", "normal index 2 is out of range");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "out of range");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "malformed face corner '3/'");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1/1/1/1\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "malformed face corner");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", RAST_EPARSE,
                "m.obj:4:7: error: ", "malformed face corner 'x'");
    parse_fails("v 0 0 0\nv 1 0 0\nf 1 2\n", RAST_EPARSE,
                "m.obj:3:1: error: ", "at least 3 corners");
    parse_fails("v 0 0 0\nv 1 0 0\nlx 1 2\n", RAST_EPARSE,
                "m.obj:3:1: error: ", "unsupported OBJ statement 'lx'");
    parse_fails("v 0 0 0\nv 1 0 0\nv 0 1 0\n", RAST_EPARSE, "m.obj:1:1: error: ", "no faces");
    parse_fails("v 0 nan 0\n", RAST_EPARSE, "m.obj:1:5: error: ", "finite number, found 'nan'");
    parse_fails("v 0 1e999 0\n", RAST_EINVAL, "m.obj:1:5: error: ", "out of range");
    parse_fails("v 0 1\n", RAST_EPARSE, "m.obj:1:1: error: ", "has 2 numbers");
    parse_fails("v 0 0 0 2 0 0\n", RAST_EINVAL, "m.obj:1:1: error: ", "between 0 and 1");
    parse_fails("v 0 0 0\nv 1\x01 0 0\n", RAST_EPARSE, "m.obj:2:4: error: ", "not a text file");
}

static void nul_bytes_are_refused(void **state)
{
    (void)state;
    static const char text[] = "v 0 0 0\nv 1 0\0 0\nv 0 1 0\nf 1 2 3\n";
    rast_error err = {0};
    rast_mesh m = {0};
    bool c;
    assert_int_equal(parse_n(text, sizeof text - 1, 100, 100, &m, &err, &c), RAST_EPARSE);
    assert_string_equal(err.message,
                        "m.obj:2:6: error: this is not a text file (it contains a NUL byte)");
}

static void limits_are_enforced(void **state)
{
    (void)state;
    static const char text[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
    rast_error err = {0};
    rast_mesh m = {0};
    bool c;
    assert_int_equal(parse_n(text, strlen(text), 3, 100, &m, &err, &c), RAST_ELIMIT);
    assert_non_null(strstr(err.message, "m.obj:4:1: error: "));
    assert_int_equal(parse_n(text, strlen(text), 100, 5, &m, &err, &c), RAST_ELIMIT);
    assert_non_null(strstr(err.message, "m.obj:6:"));
    assert_null(m.positions);
}

static void make_dirs(void)
{
    static const char *const dirs[] = {RAST_BINARY_DIR "/tests",
                                       RAST_BINARY_DIR "/tests/scene-work", WORK, WORK "/models"};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        test_make_dir(dirs[i]);
    }
}

static void obj_in_a_scene_is_relative_to_the_scene(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/models/tri.obj", "v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n");
    test_write_file(WORK "/ok.scene", "object obj \"models/tri.obj\" {\n    color position\n}\n");
    rast_scene s;
    rast_error err = {0};
    rast_status st = rast_scene_load_file(WORK "/ok.scene", &s, &err);
    if (st != RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_int_equal(s.object_count, 1);
    assert_string_equal(s.objects[0].kind, "obj");
    assert_int_equal(s.objects[0].mesh.vertex_count, 3);
    assert_near(s.objects[0].mesh.colors[1].r, 1.0, 0.0);
    assert_int_equal(s.file_count, 2);
    assert_string_equal(s.files[1], WORK "/models/tri.obj");
    rast_scene_free(&s);
}

/* The scene lists every file it read once, with the identity stat gives:
 * the scene, an include, and an OBJ named twice under two spellings. */
static void scene_lists_the_files_it_read(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/models/tri.obj", "v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n");
    test_write_file(WORK "/part.scene", "object obj \"./models/tri.obj\"\n");
    test_write_file(WORK "/inputs.scene", "include \"part.scene\"\nobject obj models/tri.obj\n");
    rast_scene s;
    rast_error err = {0};
    if (rast_scene_load_file(WORK "/inputs.scene", &s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
    const char *want[] = {WORK "/inputs.scene", WORK "/part.scene", WORK "/./models/tri.obj"};
    assert_int_equal(s.input_count, 3);
    for (size_t i = 0; i < 3; i++) {
        struct stat sb;
        assert_int_equal(stat(want[i], &sb), 0);
        assert_string_equal(s.inputs[i].name, want[i]);
        assert_true(s.inputs[i].dev == (unsigned long long)sb.st_dev);
        assert_true(s.inputs[i].ino == (unsigned long long)sb.st_ino);
    }
    rast_scene_free(&s);
    assert_null(s.inputs);
    /* Text given as a string is no input; the default scene reads nothing. */
    assert_ok(rast_scene_load_string("object obj \"" WORK "/models/tri.obj\"\n", WORK "/x.scene",
                                     &s, &err));
    assert_int_equal(s.input_count, 1);
    assert_string_equal(s.inputs[0].name, WORK "/models/tri.obj");
    rast_scene_free(&s);
    assert_ok(rast_scene_load_default(&s, &err));
    assert_int_equal(s.input_count, 0);
    rast_scene_free(&s);
}

static void obj_error_names_the_obj_and_the_scene(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/models/bad.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 9\r\n");
    test_write_file(WORK "/bad.scene", "# a scene\n  object obj models/bad.obj\n");
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(rast_scene_load_file(WORK "/bad.scene", &s, &err), RAST_EPARSE);
    assert_string_equal(err.message,
                        WORK "/models/bad.obj:4:7: error: vertex index 9 is out of "
                             "range (3 defined so far)\n  included from " WORK "/bad.scene:2:3");
    assert_int_equal(s.object_count, 0);
    assert_null(s.files);
    /* A missing OBJ file is reported at the object statement. */
    test_write_file(WORK "/missing.scene", "size 8 8\nobject obj \"models/none.obj\"\n");
    assert_int_equal(rast_scene_load_file(WORK "/missing.scene", &s, &err), RAST_EIO);
    assert_non_null(strstr(err.message,
                           WORK "/missing.scene:2:1: error: cannot read OBJ file '" WORK
                                "/models/none.obj'"));
}

static void shipped_house_model_faces_outward(void **state)
{
    (void)state;
    rast_scene s;
    rast_error err = {0};
    rast_status st = rast_scene_load_string("object obj \"models/house.obj\"\n",
                                            RAST_SOURCE_DIR "/scenes/x.scene", &s, &err);
    if (st != RAST_OK) {
        fail_msg("%s", err.message);
    }
    const rast_mesh *m = &s.objects[0].mesh;
    /* Two pentagons (3 triangles each) and five quads (2 each). */
    assert_int_equal(m->vertex_count, 10);
    assert_int_equal(m->index_count, 16 * 3);
    rast_vec3 o = rast_vec3_make(0.5, 0.7, 0.5);
    for (size_t t = 0; t < m->index_count / 3; t++) {
        rast_vec3 a = m->positions[m->indices[3 * t]];
        rast_vec3 b = m->positions[m->indices[3 * t + 1]];
        rast_vec3 c = m->positions[m->indices[3 * t + 2]];
        rast_vec3 n = rast_vec3_cross(rast_vec3_sub(b, a), rast_vec3_sub(c, a));
        rast_vec3 mid = rast_vec3_scale(rast_vec3_add(rast_vec3_add(a, b), c), 1.0 / 3.0);
        assert_true(rast_vec3_dot(n, rast_vec3_sub(mid, o)) > 0);
    }
    rast_scene_free(&s);
}

/* Corrupted variants of a valid OBJ never crash and either parse or fail
 * with a located error. */
static void mutated_obj_never_crashes(void **state)
{
    (void)state;
    static const char base[] = "# cube\no c\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 1 1\n"
                               "v 0 0 1\nv 1 0 1\nv 1 1 1\nvt 0 0\nvn 0 0 -1\ns 1\n"
                               "f 1/1/1 3/1/1 2/1/1\nf 1//1 4//1 3//1\nf 6 7 8 5\nf -8 -3 -4 -7\n"
                               "f 2 3 8 7\nf 1 6 5 4\nf 3 4 5 8\n";
    rast_test_rng rng = rast_test_rng_seed(0x0b1);
    char buf[sizeof base + 64];
    for (int iter = 0; iter < 3000; iter++) {
        size_t n = sizeof base - 1;
        memcpy(buf, base, n);
        int edits = 1 + (int)rast_test_rng_uniform(&rng, 0, 4);
        for (int e = 0; e < edits; e++) {
            size_t at = (size_t)rast_test_rng_uniform(&rng, 0, (double)n);
            int op = (int)rast_test_rng_uniform(&rng, 0, 3);
            if (op == 0) {
                buf[at] = (char)(int)rast_test_rng_uniform(&rng, 0, 256);
            } else if (op == 1) {
                n = at; /* truncate */
            } else if (n + 1 < sizeof buf) {
                static const char junk[] = "/-0 9#\r\nf";
                memmove(buf + at + 1, buf + at, n - at);
                buf[at] = junk[(int)rast_test_rng_uniform(&rng, 0, sizeof junk - 1)];
                n++;
            }
        }
        rast_error err = {0};
        scene_obj obj;
        rast_status st = scene_obj_parse(buf, n, &obj_file, 1000, 1000, NULL, NULL, &err, &obj);
        if (st == RAST_OK) {
            for (size_t k = 0; k < obj.part_count; k++) {
                const scene_obj_part *part = &obj.parts[k];
                for (size_t i = 0; i < part->index_count; i++) {
                    assert_true(part->indices[i] < obj.vertex_count);
                }
            }
            scene_obj_free(&obj);
        } else {
            assert_int_equal(strncmp(err.message, "m.obj:", 6), 0);
            assert_non_null(strstr(err.message, ": error: "));
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_index_form),
        cmocka_unit_test(negative_indices_count_back),
        cmocka_unit_test(ngons_are_fanned),
        cmocka_unit_test(ignored_statements_and_comments),
        cmocka_unit_test(crlf_and_no_final_newline),
        cmocka_unit_test(vertex_colours_and_w),
        cmocka_unit_test(errors_are_located_in_the_obj),
        cmocka_unit_test(nul_bytes_are_refused),
        cmocka_unit_test(limits_are_enforced),
        cmocka_unit_test(obj_in_a_scene_is_relative_to_the_scene),
        cmocka_unit_test(scene_lists_the_files_it_read),
        cmocka_unit_test(obj_error_names_the_obj_and_the_scene),
        cmocka_unit_test(shipped_house_model_faces_outward),
        cmocka_unit_test(mutated_obj_never_crashes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
