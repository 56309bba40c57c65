/* OBJ files with several materials (docs/scene-format.md §9, §15): the
 * reader splits what a file draws by kind and by the material `usemtl`
 * put in force, keeping what came before any usemtl (or after an unknown
 * name) apart; in a scene each part is an object with its material and the
 * object's own statements, the scene's `material` block winning; and the
 * normals of the face parts are computed as for one mesh, so a material
 * seam is as smooth as the mesh. */
#include "check.h"

#include "scene/context.h"
#include "scene/obj.h"

#include "rast/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/obj-materials"

static const char mat_mtl[] =
    "newmtl red\nKd 1 0 0\n"
    "newmtl blue\nKd 0 0 1\n"
    "newmtl green\nKa 0.1 0.2 0.3\nKd 0 1 0\nKs 0.5 0.5 0.5\nNs 20\nd 0.5\n";

/* Line numbers on the right: the warning's place is checked. */
static const char mat_obj[] = "mtllib mat.mtl\n"   /* 1 */
                              "v 0 0 0\n"          /* 2 */
                              "v 1 0 0\n"          /* 3 */
                              "v 1 1 0\n"          /* 4 */
                              "v 0 1 0\n"          /* 5 */
                              "vn 0 0 1\n"         /* 6 */
                              "f 1 2 3\n"          /* 7: before any usemtl */
                              "usemtl red\n"       /* 8 */
                              "f 1 3 4\n"          /* 9 */
                              "f 1 2 4\n"          /* 10 */
                              "usemtl blue\n"      /* 11 */
                              "f 2//1 3//1 4//1\n" /* 12 */
                              "l 1 2\n"            /* 13 */
                              "usemtl red\n"       /* 14: red again */
                              "f 4 3 2\n"          /* 15 */
                              "usemtl green\n"     /* 16 */
                              "f 1 2 3 4\n"        /* 17: two triangles */
                              "usemtl  nosuch\n"   /* 18 */
                              "f 3 4 1\n"          /* 19: no material, as line 7 */
                              "p 1\n";             /* 20 */

static void write_files(void)
{
    test_make_dir(RAST_BINARY_DIR "/tests");
    test_make_dir(RAST_BINARY_DIR "/tests/scene-work");
    test_make_dir(WORK);
    test_write_file(WORK "/mat.mtl", mat_mtl);
    test_write_file(WORK "/mat.obj", mat_obj);
}

typedef struct want_part {
    rast_primitive primitive;
    size_t index_count;
    bool has_material;
    rast_color diffuse;
    bool normals;
} want_part;

/* Faces (in the order their material was first used), then lines, then
 * points. */
static const want_part want[] = {
    {RAST_TRIANGLES, 6, false, {0.8, 0.8, 0.8, 1}, false},
    {RAST_TRIANGLES, 9, true, {1, 0, 0, 1}, false},
    {RAST_TRIANGLES, 3, true, {0, 0, 1, 1}, true},
    {RAST_TRIANGLES, 6, true, {0, 1, 0, 0.5}, false},
    {RAST_LINES, 2, true, {0, 0, 1, 1}, false},
    {RAST_POINTS, 1, false, {0.8, 0.8, 0.8, 1}, false},
};
#define WANT_PARTS (sizeof want / sizeof want[0])

static void check_color(rast_color got, rast_color c, const char *what)
{
    check_near(got.r, c.r, 0, what, __FILE__, __LINE__);
    check_near(got.g, c.g, 0, what, __FILE__, __LINE__);
    check_near(got.b, c.b, 0, what, __FILE__, __LINE__);
    check_near(got.a, c.a, 0, what, __FILE__, __LINE__);
}

static void reader_splits_by_material(void **state)
{
    (void)state;
    write_files();
    scene_file file = {WORK "/mat.obj", {false, 0, 0}, NULL, 0, 0};
    char **list = NULL;
    size_t count = 0, cap = 0;
    scene_warnings warn = {&list, &count, &cap};
    rast_error err = {0};
    scene_obj obj;
    if (scene_obj_parse(mat_obj, strlen(mat_obj), &file, RAST_SCENE_MAX_VERTICES,
                        RAST_SCENE_MAX_INDICES, NULL, &warn, &err, &obj) != RAST_OK) {
        fail_msg("%s", err.message);
    }
    assert_int_equal(obj.vertex_count, 4);
    assert_int_equal(obj.part_count, WANT_PARTS);
    for (size_t i = 0; i < WANT_PARTS; i++) {
        const scene_obj_part *part = &obj.parts[i];
        assert_int_equal(part->primitive, want[i].primitive);
        assert_int_equal(part->index_count, want[i].index_count);
        assert_int_equal(part->has_material, want[i].has_material);
        assert_int_equal(part->corner_normals != NULL, want[i].normals);
        if (part->has_material) {
            check_color(part->material.diffuse, want[i].diffuse, "Kd");
        }
    }
    /* Red's third face is the one of line 15, after blue's. */
    assert_int_equal(obj.parts[1].indices[6], 3);
    assert_vec3_near(obj.parts[2].corner_normals[1], rast_vec3_make(0, 0, 1), 0);
    const rast_material *green = &obj.parts[3].material;
    check_near(green->ambient.g, 0.2, 0, "Ka", __FILE__, __LINE__);
    check_near(green->specular.b, 0.5, 0, "Ks", __FILE__, __LINE__);
    check_near(green->shininess, 20, 0, "Ns", __FILE__, __LINE__);
    /* The unknown name warns at its place in the OBJ file, and nothing else
     * does (using several materials is no longer a warning). */
    assert_int_equal(count, 1);
    assert_string_equal(list[0], WORK "/mat.obj:18:9: warning: material 'nosuch' is in no MTL "
                                      "file read: what follows it keeps the object's own "
                                      "colours and material");
    free(list[0]);
    free(list);
    scene_obj_free(&obj);
}

static void load(const char *text, rast_scene *s)
{
    rast_error err;
    if (rast_scene_load_string(text, WORK "/t.scene", s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
}

/* In a scene: an object per part, each with the object's statements; the
 * parts without a material keep the object's colours and GL's default
 * material with the colours as ambient and diffuse. */
static void parts_are_objects(void **state)
{
    (void)state;
    write_files();
    rast_scene s;
    load("object obj \"mat.obj\" {\n  color 0.25 0.5 0.75\n  shading flat\n"
         "  translate 1 2 3\n}\n",
         &s);
    static const size_t vertices[WANT_PARTS] = {4, 4, 3, 4, 2, 1};
    assert_int_equal(s.object_count, WANT_PARTS);
    for (size_t i = 0; i < WANT_PARTS; i++) {
        const rast_object *o = &s.objects[i];
        assert_string_equal(o->kind, "obj");
        assert_int_equal(o->mesh.primitive, want[i].primitive);
        assert_int_equal(o->mesh.index_count, want[i].index_count);
        assert_int_equal(o->mesh.vertex_count, vertices[i]);
        assert_int_equal(o->shading, RAST_SHADE_FLAT);
        assert_int_equal(o->xform_count, 1);
        assert_int_equal(o->xforms[0].kind, RAST_XF_TRANSLATE);
        assert_int_equal(o->loc.line, 1);
        assert_int_equal(o->colors_material, !want[i].has_material);
        check_color(o->material.diffuse, want[i].diffuse, "the part's material");
        check_color(o->mesh.colors[0], (rast_color){0.25, 0.5, 0.75, 1}, "the object's colour");
    }
    /* Each part over the vertices it uses: blue's face is 2 3 4. */
    assert_vec3_near(s.objects[2].mesh.positions[0], rast_vec3_make(1, 0, 0), 0);
    assert_ptr_not_equal(s.objects[0].xforms, s.objects[1].xforms);
    rast_scene_free(&s);
    /* The scene's material block wins over every part's. */
    load("object obj \"mat.obj\" {\n  material {\n    diffuse 0.125 0.25 0.5\n  }\n}\n", &s);
    for (size_t i = 0; i < WANT_PARTS; i++) {
        check_color(s.objects[i].material.diffuse, (rast_color){0.125, 0.25, 0.5, 1},
                    "the scene's material");
        assert_int_equal(s.objects[i].colors_material, s.objects[0].colors_material);
    }
    rast_scene_free(&s);
}

/* The normal at `at` in object o (a lit triangle mesh), made unit length;
 * the vertex there must have one. */
static rast_vec3 normal_at(const rast_object *o, rast_vec3 at)
{
    assert_non_null(o->mesh.normals);
    size_t found = 0;
    rast_vec3 n = {0, 0, 0};
    for (size_t v = 0; v < o->mesh.vertex_count; v++) {
        rast_vec3 p = o->mesh.positions[v];
        if (p.x == at.x && p.y == at.y && p.z == at.z) {
            n = o->mesh.normals[v];
            found++;
        }
    }
    assert_int_equal(found, 1);
    double len = sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    assert_true(len > 0);
    return rast_vec3_make(n.x / len, n.y / len, n.z / len);
}

/* Two faces folded by about 35 degrees along the edge 2-3, smooth: with a
 * material each, the normals on the seam are the mesh's, the same in both
 * parts, not each face's own. */
static void normals_are_smooth_across_a_material_seam(void **state)
{
    (void)state;
    write_files();
    static const char verts[] = "mtllib mat.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\n";
    char text[256];
    snprintf(text, sizeof text, "%sf 1 2 3\nf 2 4 3\n", verts);
    test_write_file(WORK "/seam-one.obj", text);
    snprintf(text, sizeof text, "%susemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\n", verts);
    test_write_file(WORK "/seam-two.obj", text);
    rast_scene one, two;
    load("light {\n}\nobject obj \"seam-one.obj\"\n", &one);
    load("light {\n}\nobject obj \"seam-two.obj\"\n", &two);
    assert_int_equal(one.object_count, 1);
    assert_int_equal(two.object_count, 2);
    const rast_vec3 seam[2] = {{1, 0, 0}, {0, 1, 0}};
    for (int k = 0; k < 2; k++) {
        /* The mesh's normal there: one per vertex of the single part. */
        rast_vec3 mesh = normal_at(&one.objects[0], seam[k]);
        assert_true(mesh.z < 0.99); /* not the first face's own (0, 0, 1) */
        for (size_t i = 0; i < 2; i++) {
            check_vec3_near(normal_at(&two.objects[i], seam[k]), mesh, 1e-12, __FILE__, __LINE__);
        }
    }
    /* Away from the seam each part keeps the mesh's normal too. */
    check_vec3_near(normal_at(&two.objects[0], rast_vec3_make(0, 0, 0)), rast_vec3_make(0, 0, 1),
                    1e-12, __FILE__, __LINE__);
    rast_scene_free(&one);
    rast_scene_free(&two);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reader_splits_by_material),
        cmocka_unit_test(parts_are_objects),
        cmocka_unit_test(normals_are_smooth_across_a_material_seam),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
