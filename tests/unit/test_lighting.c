/* Lighting (docs/scene-format.md §15, pipeline/lighting.c): the normals a
 * lit scene's meshes get, checked against what they must be; the direction
 * convention of a directional light, which the OSMesa comparison cannot
 * catch (both renderers read the same scene); and the trace of one lit
 * vertex against the lighting equation worked out by hand. */
#include "check.h"

#include "pipeline/stages.h"

#include "rast/image.h"
#include "rast/pipeline.h"
#include "rast/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/lighting"

static void work_dir(void)
{
    test_make_dir(RAST_BINARY_DIR "/tests");
    test_make_dir(RAST_BINARY_DIR "/tests/scene-work");
    test_make_dir(WORK);
}

static void load(const char *text, rast_scene *s)
{
    rast_error err;
    if (rast_scene_load_string(text, WORK "/t.scene", s, &err) != RAST_OK) {
        fail_msg("%s", err.message);
    }
}

static rast_vec3 unit(rast_vec3 v)
{
    double n = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    assert_true(n > 0);
    return (rast_vec3){v.x / n, v.y / n, v.z / n};
}

static double dot(rast_vec3 a, rast_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* ---- normals ---- */

/* A UV sphere written as an OBJ file without normals: the computed smooth
 * normals must point away from the centre, as the analytic ones do. */
static void sphere_obj_normals_are_radial(void **state)
{
    (void)state;
    work_dir();
    const int slices = 48, stacks = 24;
    size_t cap = 1 << 20, used = 0;
    char *obj = malloc(cap);
    assert_non_null(obj);
    used += (size_t)snprintf(obj + used, cap - used, "v 0 1 0\n");
    for (int r = 1; r < stacks; r++) {
        double phi = RAST_PI * r / stacks;
        for (int j = 0; j < slices; j++) {
            double th = 2 * RAST_PI * j / slices;
            used += (size_t)snprintf(obj + used, cap - used, "v %.17g %.17g %.17g\n",
                                     sin(phi) * sin(th), cos(phi), sin(phi) * cos(th));
        }
    }
    used += (size_t)snprintf(obj + used, cap - used, "v 0 -1 0\n");
    int south = 2 + slices * (stacks - 1);
    for (int j = 0; j < slices; j++) {
        int jn = (j + 1) % slices;
        used += (size_t)snprintf(obj + used, cap - used, "f 1 %d %d\n", 2 + j, 2 + jn);
        for (int r = 0; r + 2 < stacks; r++) {
            int ul = 2 + r * slices + j, ur = 2 + r * slices + jn;
            used += (size_t)snprintf(obj + used, cap - used, "f %d %d %d %d\n", ul, ul + slices,
                                     ur + slices, ur);
        }
        int last = 2 + (stacks - 2) * slices;
        used +=
            (size_t)snprintf(obj + used, cap - used, "f %d %d %d\n", last + j, south, last + jn);
    }
    test_write_file(WORK "/sphere.obj", obj);
    free(obj);
    rast_scene s;
    load("light {\n}\nobject obj \"sphere.obj\"\n", &s);
    const rast_mesh *m = &s.objects[0].mesh;
    assert_non_null(m->normals);
    /* Smooth normals agree at every corner: no vertex is split. */
    assert_int_equal(m->vertex_count, (size_t)south);
    double worst = 1;
    for (size_t i = 0; i < m->vertex_count; i++) {
        worst = fmin(worst, dot(unit(m->normals[i]), unit(m->positions[i])));
    }
    /* Within 2 degrees of the analytic normal everywhere (the area weights
     * lean a little towards the larger faces); a face normal is 5 off. */
    assert_true(worst > cos(2 * RAST_PI / 180));
    rast_scene_free(&s);
}

/* A cube written as an OBJ file of six quads without normals, shaded
 * smooth: its edges are sharper than the crease angle, so each corner keeps
 * its face's normal, one of the axes, and each of the 8 vertices becomes 3. */
static void cube_obj_normals_are_the_axes(void **state)
{
    (void)state;
    work_dir();
    test_write_file(WORK "/cube.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                      "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\n"
                                      "f 2 3 7 6\nf 1 2 6 5\nf 4 8 7 3\n");
    rast_scene s;
    load("light {\n}\nobject obj \"cube.obj\" {\n  shading smooth\n}\n", &s);
    const rast_mesh *m = &s.objects[0].mesh;
    assert_non_null(m->normals);
    assert_int_equal(m->vertex_count, 24);
    for (size_t i = 0; i < m->vertex_count; i++) {
        rast_vec3 n = unit(m->normals[i]), p = m->positions[i];
        /* An axis, pointing out of the cube through a face the vertex is on. */
        double along = fabs(n.x) + fabs(n.y) + fabs(n.z);
        assert_true(fabs(along - 1) < 1e-12);
        rast_vec3 out = {p.x - 0.5, p.y - 0.5, p.z - 0.5};
        check_near(dot(n, out), 0.5, 1e-12, "n . (p - centre)", __FILE__, __LINE__);
    }
    rast_scene_free(&s);
}

/* The file's own normals win over computed ones, in every index form. */
static void obj_vn_in_every_form(void **state)
{
    (void)state;
    work_dir();
    test_write_file(WORK "/vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
                                    "vn 0 0 2\nvn 0 1 1\nvn 1 0 1\n"
                                    "f 1//1 2/1/2 3/1/-1\n");
    rast_scene s;
    load("light {\n}\nobject obj \"vn.obj\"\n", &s);
    const rast_mesh *m = &s.objects[0].mesh;
    assert_int_equal(m->vertex_count, 3);
    for (size_t i = 0; i < 3; i++) {
        uint32_t v = m->indices[i];
        rast_vec3 want = i == 0   ? (rast_vec3){0, 0, 2}
                         : i == 1 ? (rast_vec3){0, 1, 1}
                                  : (rast_vec3){1, 0, 1};
        check_vec3_near(m->normals[v], want, 0, __FILE__, __LINE__);
    }
    rast_scene_free(&s);
}

/* Without a light nothing gets normals and no vertex is split. */
static void unlit_scenes_keep_their_meshes(void **state)
{
    (void)state;
    rast_scene s;
    load("object cube\n", &s);
    assert_null(s.objects[0].mesh.normals);
    assert_int_equal(s.objects[0].mesh.vertex_count, 8);
    rast_scene_free(&s);
}

/* ---- the direction of a directional light ---- */

/* The centre pixel of a quad facing +z (towards the default camera),
 * lit by a white directional light with the given direction; `settings`
 * are more top-level statements, `turn` transforms about the quad's centre
 * (it then sits 2 in front of the camera). */
static void centre_of_turned_quad(const char *settings, const char *direction, const char *turn,
                                  uint8_t rgb[3])
{
    char text[512];
    snprintf(text, sizeof text,
             "size 32 32\nambient 0 0 0\n%s\nlight {\n  directional %s\n}\n"
             "object quad {\n  material {\n    ambient 0 0 0\n    diffuse 0.8 0.6 0.4\n  }\n"
             "  translate -0.5 -0.5 0\n  %s\n  translate 0 0 -2\n}\n",
             settings, direction, turn);
    rast_scene s;
    load(text, &s);
    rast_framebuffer fb;
    rast_error err;
    rast_render_options opt = {0};
    rast_render_stats st;
    assert_int_equal(rast_framebuffer_init(&fb, 32, 32, &err), RAST_OK);
    assert_int_equal(rast_render(&s, &fb, &opt, &st, &err), RAST_OK);
    size_t at = 4 * (16 * 32 + 16);
    memcpy(rgb, &fb.rgba[at], 3);
    rast_framebuffer_free(&fb);
    rast_scene_free(&s);
}

static void centre_of_lit_quad(const char *direction, uint8_t rgb[3])
{
    centre_of_turned_quad("", direction, "", rgb);
}

/* Seen from behind (turned away from the camera, the light behind the
 * camera): without two-sided lighting the back shows the front's colour,
 * whose normal faces away from the light (black); with it, the colour lit
 * with the normal reversed, which faces the light (the diffuse colour). */
static void two_sided_lighting_lights_the_back(void **state)
{
    (void)state;
    uint8_t off[3], on[3];
    centre_of_turned_quad("", "0 0 1", "rotate y 180", off);
    centre_of_turned_quad("two-sided on", "0 0 1", "rotate y 180", on);
    assert_int_equal(off[0], 0);
    assert_int_equal(off[1], 0);
    assert_int_equal(off[2], 0);
    assert_int_equal(on[0], 204);
    assert_int_equal(on[1], 153);
    assert_int_equal(on[2], 102);
}

/* `directional 0 0 1` is the direction towards the light: from +z it
 * lights a face whose normal is +z fully (n.l = 1, the diffuse colour), and
 * from -z not at all. */
static void a_light_from_plus_z_lights_a_face_facing_plus_z(void **state)
{
    (void)state;
    uint8_t front[3], behind[3];
    centre_of_lit_quad("0 0 1", front);
    centre_of_lit_quad("0 0 -1", behind);
    assert_int_equal(front[0], 204); /* 0.8 * 255 */
    assert_int_equal(front[1], 153);
    assert_int_equal(front[2], 102);
    assert_int_equal(behind[0], 0);
    assert_int_equal(behind[1], 0);
    assert_int_equal(behind[2], 0);
}

/* ---- the trace ---- */

static char *trace_of(const char *text)
{
    rast_scene s;
    load(text, &s);
    rast_framebuffer fb;
    rast_error err;
    FILE *out = tmpfile();
    assert_non_null(out);
    rast_render_options opt = {.trace = out};
    rast_render_stats st;
    assert_int_equal(rast_framebuffer_init(&fb, s.width, s.height, &err), RAST_OK);
    assert_int_equal(rast_render(&s, &fb, &opt, &st, &err), RAST_OK);
    long len = ftell(out);
    assert_true(len > 0);
    char *buf = malloc((size_t)len + 1);
    assert_non_null(buf);
    rewind(out);
    assert_int_equal(fread(buf, 1, (size_t)len, out), (size_t)len);
    buf[len] = '\0';
    fclose(out);
    rast_framebuffer_free(&fb);
    rast_scene_free(&s);
    return buf;
}

/* The line of the trace that starts with `label` after `after`. */
static void expect_line(const char *trace, const char *after, const char *line)
{
    const char *from = strstr(trace, after);
    assert_non_null(from);
    const char *at = strstr(from, line);
    if (at == NULL) {
        fail_msg("no '%s' after '%s' in the trace:\n%s", line, after, trace);
    }
}

static const char *four(double v, char *buf)
{
    return rast_trace_number(v, buf, 32);
}

/*
 * Vertex 0 of a quad at z = -3 (eye coordinates, the default camera), at
 * (-0.5, -0.5, -3) with normal (0, 0, 1), lit by a point light at the eye
 * with attenuation 1 0.5 0, diffuse (1, 1, 1), specular (1, 1, 1), on a
 * material diffuse (0.5, 0.5, 0.5), specular (1, 1, 1), shininess 10,
 * ambient 0, and no global ambient. By hand:
 *   VP = (0.5, 0.5, 3), d = sqrt(9.5), l = VP / d, n.l = 3 / sqrt(9.5);
 *   attenuation = 1 / (1 + 0.5 sqrt(9.5));
 *   l + (0, 0, 1) = (0.5, 0.5, 3 + sqrt(9.5)) / sqrt(9.5), so
 *   n.h = (3 + sqrt(9.5)) / sqrt(0.5 + (3 + sqrt(9.5))^2);
 *   colour = attenuation (0.5 n.l + (n.h)^10) in each channel.
 */
static void the_trace_shows_a_lit_vertex_term_by_term(void **state)
{
    (void)state;
    char *t = trace_of("size 64 64\nambient 0 0 0\nlight {\n  point 0 0 0\n"
                       "  attenuation 1 0.5 0\n}\nobject quad {\n  material {\n"
                       "    ambient 0 0 0\n    diffuse 0.5 0.5 0.5\n    specular 1 1 1\n"
                       "    shininess 10\n  }\n  translate -0.5 -0.5 -3\n}\n");
    double d = sqrt(9.5);
    double ndl = 3 / d;
    double att = 1 / (1 + 0.5 * d);
    double ndh = (3 + d) / sqrt(0.5 + (3 + d) * (3 + d));
    double c = att * (0.5 * ndl + pow(ndh, 10));
    char a[32], b[32], e[32], line[256];
    expect_line(t, "vertex 0\n", "  eye n   (0, 0, 1)\n");
    snprintf(line, sizeof line, "  light 0  n.l %s, n.h %s, attenuation %s\n", four(ndl, a),
             four(ndh, b), four(att, e));
    expect_line(t, "vertex 0\n", line);
    snprintf(line, sizeof line, "    diff  (%s, %s, %s)\n", four(0.5 * ndl, a), a, a);
    expect_line(t, "vertex 0\n", line);
    snprintf(line, sizeof line, "    spec  (%s, %s, %s)\n", four(pow(ndh, 10), a), a, a);
    expect_line(t, "vertex 0\n", line);
    snprintf(line, sizeof line, "  colour  (%s, %s, %s, 1)\n", four(c, a), a, a);
    expect_line(t, "vertex 0\n", line);
    free(t);
}

/* ---- MTL files ---- */

static bool has_warning(const rast_scene *s, const char *text)
{
    for (size_t i = 0; i < s->warning_count; i++) {
        if (strstr(s->warnings[i], text) != NULL) {
            return true;
        }
    }
    return false;
}

static void mtl_materials_are_read(void **state)
{
    (void)state;
    work_dir();
    test_write_file(WORK "/m.mtl", "# two materials\nnewmtl red\nKa 0.1 0.2 0.3\nKd 0.9 0.1 0.1\n"
                                   "Ks 0.5\nNs 500\nd 0.75\nillum 2\nmap_Kd red.png\n"
                                   "newmtl blue\nKd 0 0 1\n");
    test_write_file(WORK "/m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\n"
                                   "f 1 2 3\nusemtl blue\nf 1 3 2\n");
    rast_scene s;
    load("object obj \"m.obj\"\n", &s);
    const rast_object *o = &s.objects[0];
    assert_false(o->colors_material);
    const rast_material *m = &o->material;
    check_near(m->ambient.g, 0.2, 0, "Ka", __FILE__, __LINE__);
    check_near(m->diffuse.r, 0.9, 0, "Kd", __FILE__, __LINE__);
    check_near(m->specular.b, 0.5, 0, "Ks, one number for three", __FILE__, __LINE__);
    check_near(m->shininess, 128, 0, "Ns, clamped to GL's range", __FILE__, __LINE__);
    check_near(m->diffuse.a, 0.75, 0, "d", __FILE__, __LINE__);
    assert_true(has_warning(&s, "m.mtl:8:1: warning: 'illum' skipped"));
    assert_true(has_warning(&s, "m.mtl:9:1: warning: 'map_Kd' skipped"));
    /* The faces drawn with blue are an object of their own. */
    assert_int_equal(s.object_count, 2);
    check_near(s.objects[1].material.diffuse.b, 1, 0, "blue's Kd", __FILE__, __LINE__);
    check_near(s.objects[1].material.diffuse.r, 0, 0, "blue's Kd", __FILE__, __LINE__);
    /* The MTL file is one of the scene's inputs (an output may not be it). */
    bool listed = false;
    for (size_t i = 0; i < s.input_count; i++) {
        listed |= strstr(s.inputs[i].name, "/m.mtl") != NULL;
    }
    assert_true(listed);
    rast_scene_free(&s);
    /* The scene's own material wins over the file's. */
    load("object obj \"m.obj\" {\n  material {\n    shininess 3\n  }\n}\n", &s);
    for (size_t i = 0; i < 2; i++) {
        check_near(s.objects[i].material.shininess, 3, 0, "the scene's", __FILE__, __LINE__);
        check_near(s.objects[i].material.diffuse.r, 0.8, 0, "GL's default", __FILE__, __LINE__);
    }
    rast_scene_free(&s);
}

static void a_missing_mtl_is_a_warning(void **state)
{
    (void)state;
    work_dir();
    test_write_file(WORK "/lost.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nmtllib  gone.mtl\n"
                                      "usemtl red\nf 1 2 3\n");
    rast_scene s;
    load("object obj \"lost.obj\"\n", &s);
    assert_true(has_warning(&s, "lost.obj:4:9: warning: cannot read MTL file"));
    assert_true(has_warning(&s, "lost.obj:5:8: warning: material 'red' is in no MTL file read"));
    assert_true(s.objects[0].colors_material);
    rast_scene_free(&s);
}

/* ---- errors ---- */

static void fails(const char *text, const char *want)
{
    rast_scene s;
    rast_error err;
    assert_int_not_equal(rast_scene_load_string(text, "l.scene", &s, &err), RAST_OK);
    if (strstr(err.message, want) == NULL) {
        fail_msg("want '%s'\ngot  '%s'", want, err.message);
    }
}

static void bad_lighting_is_a_located_error(void **state)
{
    (void)state;
    char nine[512] = "";
    for (int i = 0; i < 9; i++) {
        strcat(nine, "light {\n}\n");
    }
    fails(nine, "l.scene:17:1: error: a scene has at most 8 lights");
    fails("object cube {\n  material {\n    shininess 129\n  }\n}\n",
          "l.scene:3:15: error: the shininess lies between 0 and 128 (OpenGL's range), found 129");
    fails("object cube {\n  material {\n    shininess nan\n  }\n}\n", "l.scene:3:15: error: ");
    fails("light {\n  diffuse 1 nan 1\n}\n", "l.scene:2:13: error: ");
    fails("light {\n  attenuation 0 0 0\n}\n",
          "l.scene:2:15: error: attenuation 0 0 0 divides by zero");
    fails("light {\n  attenuation 1 -1 0\n}\n",
          "l.scene:2:17: error: attenuation factors cannot be negative, found -1");
    fails("light {\n  directional 0 0 0\n}\n",
          "l.scene:2:15: error: the direction towards a directional light cannot be zero");
    fails(
        "light {\n  point 0 0 0\n  directional 0 0 1\n}\n",
        "l.scene:3:3: error: a light is 'directional' or 'point', not both ('point' is at line 2)");
    fails("light {\n  diffuse 1 1 1\n  diffuse 1 1 1\n}\n",
          "l.scene:3:3: error: 'diffuse' is given twice in this light (first at line 2)");
    fails("object lines {\n  vertex 0 0 0\n  vertex 1 0 0\n  material {\n  }\n}\n",
          "l.scene:4:3: error: 'material' is only for");
    fails("light {\n  shininess 3\n}\n", "l.scene:2:3: error: 'shininess' cannot appear in a "
                                         "light block; it belongs in a material block");
    fails("ambient 1 1 1\nambient 1 1 1\n",
          "l.scene:2:1: error: 'ambient' is given twice (first at line 1)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sphere_obj_normals_are_radial),
        cmocka_unit_test(cube_obj_normals_are_the_axes),
        cmocka_unit_test(obj_vn_in_every_form),
        cmocka_unit_test(unlit_scenes_keep_their_meshes),
        cmocka_unit_test(a_light_from_plus_z_lights_a_face_facing_plus_z),
        cmocka_unit_test(two_sided_lighting_lights_the_back),
        cmocka_unit_test(the_trace_shows_a_lit_vertex_term_by_term),
        cmocka_unit_test(mtl_materials_are_read),
        cmocka_unit_test(a_missing_mtl_is_a_warning),
        cmocka_unit_test(bad_lighting_is_a_located_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
