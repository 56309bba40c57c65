/* One transform statement from a string (rast_xform_parse, rast/scene.h):
 * the scene language's reading of each form, and its located errors. */
#include "check.h"

#include "rast/scene.h"

#include <string.h>

static void reads_rotate_through_a_point(void **state)
{
    (void)state;
    rast_xform xf;
    rast_error err;
    assert_ok(rast_xform_parse("rotate 45 about 1 1 1 through 1 0 0", "calc", &xf, &err));
    assert_int_equal(xf.kind, RAST_XF_ROTATE_AXIS);
    assert_near(xf.angle_deg, 45, 0);
    assert_vec3_near(xf.v, rast_vec3_make(1, 1, 1), 0);
    assert_vec3_near(xf.p, rast_vec3_make(1, 0, 0), 0);
    assert_string_equal(xf.loc.file, "calc");
    assert_int_equal(xf.loc.line, 1);
    assert_int_equal(xf.loc.col, 1);
}

static void reads_every_form(void **state)
{
    (void)state;
    const struct {
        const char *text;
        rast_xform_kind kind;
    } cases[] = {
        {"translate 1 2 3", RAST_XF_TRANSLATE},
        {"scale 2 about 1 1 1", RAST_XF_SCALE},
        {"rotate y 1.5708rad", RAST_XF_ROTATE_Y},
        {"reflect normal 0 1 0", RAST_XF_REFLECT},
        {"align 1 0 0 to 0 1 0", RAST_XF_ALIGN},
        {"quaternion 90 about 1 0 0", RAST_XF_QUATERNION},
        {"matrix 1 0 0 0\n 0 1 0 0\n 0 0 1 0\n 0 0 0 1", RAST_XF_MATRIX},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        rast_xform xf;
        rast_error err;
        assert_ok(rast_xform_parse(cases[i].text, "calc", &xf, &err));
        assert_int_equal(xf.kind, cases[i].kind);
    }
}

/* The error, and that *out is left as it was. */
static void refuses(const char *text, rast_status want, const char *message)
{
    rast_xform xf;
    memset(&xf, 0x5a, sizeof xf);
    rast_xform before = xf;
    rast_error err;
    assert_int_equal(rast_xform_parse(text, "calc", &xf, &err), want);
    assert_string_equal(err.message, message);
    assert_memory_equal(&xf, &before, sizeof xf);
}

static void errors_are_located(void **state)
{
    (void)state;
    refuses("rotat 45 about 1 1 1", RAST_EPARSE,
            "calc:1:1: error: unknown statement 'rotat'; did you mean 'rotate'?");
    refuses("translate 1 nan 3", RAST_EINVAL,
            "calc:1:13: error: 'nan' is not allowed: numbers must be finite");
    refuses("rotate 30 about 0 0 0", RAST_EDEGENERATE,
            "calc:1:17: error: the rotation axis is the zero vector");
    refuses("", RAST_EPARSE,
            "calc:1:1: error: no transform statement (translate, scale, rotate, reflect, align, "
            "quaternion or matrix)");
    refuses("translate 1 2 3\nrotate x 9", RAST_EPARSE,
            "calc:2:1: error: one transform statement is read here; 'rotate' is a second one");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reads_rotate_through_a_point),
        cmocka_unit_test(reads_every_form),
        cmocka_unit_test(errors_are_located),
    };
    return cmocka_run_group_tests_name("xform_parse", tests, NULL, NULL);
}
