/* OBJ files as exporters write them: `l` polylines and `p` points, files
 * that mix faces, lines and points, the display and free-form statements
 * skipped with one warning per kind, backslash continuation lines, a UTF-8
 * byte-order mark (in scene files too), UTF-16 refused, concave faces cut
 * by their shape, and messages that quote nothing invisible as it is. */
#include "check.h"

#include "scene/context.h"
#include "scene/obj.h"
#include "scene/shapes.h"

#include "rast/scene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/obj-exporters"

static const scene_file obj_file = {"m.obj", {false, 0, 0}, NULL, 0, 0};

typedef struct warnings {
    char **list;
    size_t count, cap;
} warnings;

static void warnings_free(warnings *w)
{
    for (size_t i = 0; i < w->count; i++) {
        free(w->list[i]);
    }
    free(w->list);
    *w = (warnings){0};
}

static rast_status parse(const char *text, scene_obj *obj, warnings *w, rast_error *err)
{
    scene_warnings sink = {&w->list, &w->count, &w->cap};
    return scene_obj_parse(text, strlen(text), &obj_file, RAST_SCENE_MAX_VERTICES,
                           RAST_SCENE_MAX_INDICES, NULL, &sink, err, obj);
}

static void parse_ok(const char *text, scene_obj *obj, warnings *w)
{
    rast_error err = {0};
    if (parse(text, obj, w, &err) != RAST_OK) {
        fail_msg("OBJ did not parse: %s", err.message);
    }
}

/* The message must be exactly `want`. */
static void parse_fails(const char *text, const char *want)
{
    rast_error err = {0};
    warnings w = {0};
    scene_obj obj;
    if (parse(text, &obj, &w, &err) == RAST_OK || strcmp(err.message, want) != 0) {
        fail_msg("want '%s', got '%s'", want, err.message);
    }
    assert_int_equal(obj.part_count, 0);
    assert_null(obj.positions);
    warnings_free(&w);
}

static void assert_indices(const scene_obj_part *m, const uint32_t *want, size_t n)
{
    assert_int_equal(m->index_count, n);
    for (size_t i = 0; i < n; i++) {
        if (m->indices[i] != want[i]) {
            fail_msg("index %zu is %u, want %u", i, m->indices[i], want[i]);
        }
    }
}

static const char square[] = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n";

static void lines_and_points(void **state)
{
    (void)state;
    char text[512];
    scene_obj obj;
    warnings w = {0};
    snprintf(text, sizeof text, "%sl 1 2 3\nl 4/1 -4/1\np 1 3\np -1\n", square);
    parse_ok(text, &obj, &w);
    assert_int_equal(obj.part_count, 2);
    static const uint32_t lines[] = {0, 1, 1, 2, 3, 0};
    static const uint32_t points[] = {0, 2, 3};
    assert_int_equal(obj.parts[0].primitive, RAST_LINES);
    assert_indices(&obj.parts[0], lines, 6);
    assert_int_equal(obj.parts[1].primitive, RAST_POINTS);
    assert_indices(&obj.parts[1], points, 3);
    assert_int_equal(obj.vertex_count, 4);
    assert_vec3_near(obj.positions[2], rast_vec3_make(1, 1, 0), 0);
    assert_int_equal(w.count, 0);
    /* As a mesh of its own a part keeps the vertices it uses, in order. */
    rast_mesh all = {
        .positions = obj.positions, .colors = obj.colors, .vertex_count = obj.vertex_count};
    rast_mesh m = {0};
    assert_ok(scene_obj_part_mesh(NULL, &all, &obj.parts[1], true, &m));
    assert_int_equal(m.primitive, RAST_POINTS);
    assert_int_equal(m.vertex_count, 3);
    static const uint32_t renumbered[] = {0, 1, 2};
    assert_indices(&(scene_obj_part){.indices = m.indices, .index_count = m.index_count},
                   renumbered, 3);
    assert_vec3_near(m.positions[1], rast_vec3_make(1, 1, 0), 0);
    assert_ptr_not_equal(m.positions, obj.positions);
    scene_mesh_free(&m);
    /* One that uses them all takes the file's arrays when it may. */
    assert_ok(scene_obj_part_mesh(NULL, &all, &obj.parts[0], true, &m));
    assert_int_equal(m.vertex_count, 4);
    assert_ptr_equal(m.positions, obj.positions);
    assert_null(all.positions);
    obj.positions = NULL;
    obj.colors = NULL;
    scene_mesh_free(&m);
    scene_obj_free(&obj);
    snprintf(text, sizeof text, "%sl 1\n", square);
    parse_fails(text, "m.obj:6:1: error: a line needs at least 2 vertices, this one has 1");
    snprintf(text, sizeof text, "%sp # nothing\n", square);
    parse_fails(text, "m.obj:6:1: error: a 'p' statement needs at least 1 vertex");
    snprintf(text, sizeof text, "%sl 1 9\n", square);
    parse_fails(text, "m.obj:6:5: error: vertex index 9 is out of range (4 defined so far)");
    snprintf(text, sizeof text, "%sp 1/\n", square);
    parse_fails(text,
                "m.obj:6:3: error: malformed point vertex '1/' (forms: v, v/vt, v//vn, v/vt/vn)");
}

/* Display and free-form statements: skipped, one warning per kind and
 * file, at the first of its kind, their continuation lines skipped too. */
static void skipped_statements_warn_once_per_kind(void **state)
{
    (void)state;
    char text[512];
    scene_obj obj;
    warnings w = {0};
    snprintf(text, sizeof text,
             "%slod 1\nusemap brick\nvp 0.5 0.5\ncurv 0 1 \\\n  1 2 3 4\nf 1 2 3\nlod 2\n"
             "  usemap off\nend\nparm u 0 1\n",
             square);
    parse_ok(text, &obj, &w);
    assert_int_equal(obj.parts[0].index_count, 3);
    static const char *const want[] = {
        "m.obj:6:1: warning: 'lod' skipped: rast does not use display and render attributes "
        "(later 'lod' lines of this file are skipped without a warning)",
        "m.obj:7:1: warning: 'usemap' skipped",
        "m.obj:8:1: warning: 'vp' skipped: rast does not draw free-form curves and surfaces",
        "m.obj:9:1: warning: 'curv' skipped",
        "m.obj:14:1: warning: 'end' skipped",
        "m.obj:15:1: warning: 'parm' skipped",
    };
    assert_int_equal(w.count, sizeof want / sizeof want[0]);
    for (size_t i = 0; i < w.count; i++) {
        if (strncmp(w.list[i], want[i], strlen(want[i])) != 0) {
            fail_msg("warning %zu is '%s', want '%s...'", i, w.list[i], want[i]);
        }
    }
    scene_obj_free(&obj);
    warnings_free(&w);
    /* Every kind the reader skips. */
    static const char *const kinds[] = {
        "usemap",    "maplib", "lod",   "bevel", "c_interp", "d_interp", "shadow_obj",
        "trace_obj", "ctech",  "stech", "vp",    "cstype",   "deg",      "bmat",
        "step",      "curv",   "curv2", "surf",  "parm",     "trim",     "hole",
        "scrv",      "sp",     "end",   "con",   "mg"};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        snprintf(text, sizeof text, "%s%s 1 2\nf 1 2 3\n", square, kinds[i]);
        parse_ok(text, &obj, &w);
        assert_int_equal(w.count, 1);
        scene_obj_free(&obj);
        warnings_free(&w);
    }
}

static void backslash_continues_a_line(void **state)
{
    (void)state;
    char text[512];
    scene_obj obj;
    warnings w = {0};
    /* A face over three lines, a vertex over two (CRLF), and a backslash
     * in a comment that continues nothing. */
    snprintf(text, sizeof text,
             "v 0 0 0\nv 1 \\\r\n 0 0\nv 1 1 0\nv 0 1 0\nf 1 \\\n 2 \\  \n\t3 4 # a square\n"
             "# not continued \\\nf 1 2 3\n");
    parse_ok(text, &obj, &w);
    static const uint32_t want[] = {0, 1, 2, 0, 2, 3, 0, 1, 2};
    assert_indices(&obj.parts[0], want, 9);
    assert_int_equal(obj.vertex_count, 4);
    assert_vec3_near(obj.positions[1], rast_vec3_make(1, 0, 0), 0);
    scene_obj_free(&obj);
    /* Errors in a continuation line are located there; a file may end in
     * a backslash. */
    parse_fails("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 \\\n  9\n",
                "m.obj:5:3: error: vertex index 9 is out of range (3 defined so far)");
    parse_fails("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 \\",
                "m.obj:4:1: error: a face needs at least 3 corners, this one has 2");
}

static void byte_order_marks(void **state)
{
    (void)state;
    scene_obj obj;
    warnings w = {0};
    parse_ok("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", &obj, &w);
    assert_int_equal(obj.parts[0].index_count, 3);
    scene_obj_free(&obj);
    /* Columns count from after it. */
    parse_fails("\xEF\xBB\xBFv 0 x 0\n", "m.obj:1:5: error: expected a finite number, found 'x'");
    /* One anywhere else is shown for what it is. */
    parse_fails(
        "v 0 0 0\n\xEF\xBB\xBFv 1 0 0\n",
        "m.obj:2:1: error: unsupported OBJ statement '<U+FEFF>v' (rast draws v, f, l and "
        "p, reads vn, mtllib and usemtl, ignores vt, o, g and s, and skips display and free-form "
        "statements with a warning)");
    parse_fails("\xFF\xFE"
                "v\0 0\0",
                "m.obj:1:1: error: this file is UTF-16 text (it starts with a UTF-16 byte-order "
                "mark); rast reads UTF-8 (ASCII is UTF-8)");
    /* Scene files too. */
    rast_scene s;
    rast_error err = {0};
    assert_ok(rast_scene_load_string("\xEF\xBB\xBFsize 8 4\n", "b.scene", &s, &err));
    assert_int_equal(s.width, 8);
    rast_scene_free(&s);
    assert_int_equal(rast_scene_load_string("\xEF\xBB\xBFsize 8 x\n", "b.scene", &s, &err),
                     RAST_EPARSE);
    assert_string_equal(err.message, "b.scene:1:8: error: the image height must be a whole "
                                     "number, found 'x' (not a number)");
}

/* Invisible characters in quoted words are escaped: \xHH for bytes that
 * are not UTF-8, <U+XXXX> for blanks and marks; other letters stay. */
static void messages_quote_nothing_invisible(void **state)
{
    (void)state;
    parse_fails("v 0 0\xC2\xA0"
                "0\n",
                "m.obj:1:5: error: expected a finite number, found '0<U+00A0>0'");
    parse_fails("v 0 0 1\xFF\n", "m.obj:1:7: error: expected a finite number, found '1\\xFF'");
    parse_fails("v 0 0 \xE2\x80\x8B"
                "1\n",
                "m.obj:1:7: error: expected a finite number, found '<U+200B>1'");
    parse_fails("v 0 0 \xC3\xA9\n", "m.obj:1:7: error: expected a finite number, found '\xC3\xA9'");
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(rast_scene_load_string("obj\xE2\x80\x8B"
                                            "ect cube\n",
                                            "q.scene", &s, &err),
                     RAST_EPARSE);
    assert_non_null(strstr(err.message, "'obj<U+200B>ect'"));
}

static void concave_faces_are_cut_by_their_shape(void **state)
{
    (void)state;
    scene_obj obj;
    warnings w = {0};
    /* An arrow head whose fan from the first corner would cover the notch
     * (corner 2). */
    parse_ok("v -1 -1 0\nv 0 0 0\nv 1 -1 0\nv 0 2 0\nf 1 2 3 4\n", &obj, &w);
    const scene_obj_part *m = &obj.parts[0];
    assert_int_equal(m->index_count, 6);
    for (size_t t = 0; t < 2; t++) {
        /* No triangle has both outer tips of the notch and not the notch. */
        bool tip1 = false, tip3 = false, notch = false;
        for (int k = 0; k < 3; k++) {
            tip1 |= m->indices[3 * t + k] == 0;
            tip3 |= m->indices[3 * t + k] == 2;
            notch |= m->indices[3 * t + k] == 1;
        }
        assert_false(tip1 && tip3 && !notch);
    }
    scene_obj_free(&obj);
    parse_fails("v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\n  f 1 2 3 4\n",
                "m.obj:5:3: error: this face cannot be cut into triangles: it has no area (its "
                "corners lie on one line, or its loops cancel out)");
    parse_fails("v 0 0 0\nv 4 0 0\nv 4 3 0\nv 1 -1 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n",
                "m.obj:7:1: error: this face cannot be cut into triangles: its edges cross each "
                "other");
}

static void make_dirs(void)
{
    test_make_dir(RAST_BINARY_DIR "/tests");
    test_make_dir(RAST_BINARY_DIR "/tests/scene-work");
    test_make_dir(WORK);
}

/* In a scene, each kind an OBJ file draws is an object of its own, over
 * the vertices it uses, with the object's colours and transforms (a
 * group's too); the scene keeps the
 * warnings, with the include chain, once for each place in a file. */
static void mixed_files_in_a_scene(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/mixed.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nl 1 2\np 3\nlod 1\n");
    test_write_file(WORK "/part.scene", "object obj mixed.obj\n");
    test_write_file(WORK "/mixed.scene", "group {\n  translate 0 0 -3\n  object obj mixed.obj {\n"
                                         "    color #ff0000\n    rotate z 90\n  }\n"
                                         "  include part.scene\n}\n");
    rast_scene s;
    rast_error err = {0};
    if (rast_scene_load_file(WORK "/mixed.scene", &s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_int_equal(s.object_count, 6);
    static const rast_primitive want[] = {RAST_TRIANGLES, RAST_LINES, RAST_POINTS};
    for (size_t i = 0; i < 6; i++) {
        const rast_object *o = &s.objects[i];
        size_t nv = 3 - i % 3; /* f 1 2 3, l 1 2, p 3 */
        assert_string_equal(o->kind, "obj");
        assert_int_equal(o->mesh.primitive, want[i % 3]);
        assert_int_equal(o->mesh.vertex_count, nv);
        assert_vec3_near(o->mesh.positions[nv - 1], rast_vec3_make(1, nv == 2 ? 0 : 1, 0), 0);
        assert_int_equal(o->xform_count, i < 3 ? 2 : 1);
        assert_int_equal(o->xforms[o->xform_count - 1].kind, RAST_XF_TRANSLATE);
        assert_near(o->mesh.colors[nv - 1].r, 1.0, 0);
        assert_near(o->mesh.colors[nv - 1].g, i < 3 ? 0.0 : 1.0, 0);
    }
    assert_int_equal(s.objects[1].xforms[0].kind, RAST_XF_ROTATE_Z);
    /* The file read twice warns once, from where it was read first. */
    assert_int_equal(s.warning_count, 1);
    assert_string_equal(s.warnings[0], WORK "/mixed.obj:7:1: warning: 'lod' skipped: rast does "
                                            "not use display and render attributes (later "
                                            "'lod' lines of this file are skipped without a "
                                            "warning)\n  included from " WORK "/mixed.scene:3:3");
    rast_scene_free(&s);
    assert_int_equal(s.warning_count, 0);
    assert_null(s.warnings);
}

/* The same file read by two objects warns once. */
static void identical_warnings_are_kept_once(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/lod.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nlod 1\n");
    rast_scene s;
    rast_error err = {0};
    char text[256];
    snprintf(text, sizeof text, "object obj \"%s\"\nobject obj \"%s\"\n", WORK "/lod.obj",
             WORK "/lod.obj");
    assert_ok(rast_scene_load_string(text, "twice.scene", &s, &err));
    assert_int_equal(s.object_count, 2);
    assert_int_equal(s.warning_count, 1);
    assert_non_null(strstr(s.warnings[0], "included from twice.scene:1:1"));
    rast_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lines_and_points),
        cmocka_unit_test(skipped_statements_warn_once_per_kind),
        cmocka_unit_test(backslash_continues_a_line),
        cmocka_unit_test(byte_order_marks),
        cmocka_unit_test(messages_quote_nothing_invisible),
        cmocka_unit_test(concave_faces_are_cut_by_their_shape),
        cmocka_unit_test(mixed_files_in_a_scene),
        cmocka_unit_test(identical_warnings_are_kept_once),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
