/* Bad scene input: each gives one located error `FILE:LINE:COL: error: ...`
 * (with the include chain), a non-OK status and an empty scene; never a
 * crash, a hang or a leak. Also: every allocation failing in turn, and a
 * few thousand corrupted variants of a valid scene. */
#include "check.h"

#include "scene/loader.h"

#include "rast/scene.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define WORK RAST_BINARY_DIR "/tests/scene-work/errors"

static void assert_empty(const rast_scene *s)
{
    assert_int_equal(s->object_count, 0);
    assert_null(s->objects);
    assert_null(s->files);
    assert_int_equal(s->file_count, 0);
    assert_null(s->camera.view);
}

/* Load text named "t.scene"; it must fail with status want, its message
 * starting with `where` and holding `what`. */
static void fails(const char *text, rast_status want, const char *where, const char *what)
{
    rast_scene s;
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "t.scene", &s, &err);
    if (st != want || strncmp(err.message, where, strlen(where)) != 0 ||
        strstr(err.message, what) == NULL) {
        fail_msg("for\n%s\nwant status %d and '%s...%s'\ngot status %d and '%s'", text, want, where,
                 what, st, err.message);
    }
    assert_int_equal(err.status, want);
    /* One error: one line, unless an include chain follows. */
    assert_null(strchr(err.message, '\n'));
    assert_empty(&s);
    rast_scene_free(&s);
}

/* The same, with the whole message given: location and text. */
static void fails_exactly(const char *text, rast_status want, const char *message)
{
    rast_scene s;
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "t.scene", &s, &err);
    if (st != want || strcmp(err.message, message) != 0) {
        fail_msg("for\n%s\nwant status %d and\n'%s'\ngot status %d and\n'%s'", text, want, message,
                 st, err.message);
    }
    assert_empty(&s);
    rast_scene_free(&s);
}

static void malformed_statements(void **state)
{
    (void)state;
    fails("object cube { translate 1 2 3 }\n", RAST_EPARSE,
          "t.scene:1:15: error: ", "nothing may follow '{'");
    fails("object cube\n{\n}\n", RAST_EPARSE, "t.scene:2:1: error: ", "'{' must end the line");
    fails("5 5\n", RAST_EPARSE, "t.scene:1:1: error: ", "expected a statement, found '5'");
    fails("\"size\" 5 5\n", RAST_EPARSE, "t.scene:1:1: error: ", "expected a statement");
    fails("group {\n  object cube }\n}\n", RAST_EPARSE,
          "t.scene:2:15: error: ", "'}' must be alone on its line");
    fails("group {\n} object cube\n", RAST_EPARSE, "t.scene:2:3: error: ", "'}' must be alone");
    fails("size 5 5 {\n", RAST_EPARSE, "t.scene:1:10: error: ", "'size' does not open a block");
    fails("group\nobject cube\n", RAST_EPARSE, "t.scene:1:1: error: ", "'group' needs '{'");
    fails("camera\n", RAST_EPARSE, "t.scene:1:1: error: ", "'camera' needs '{'");
    fails("include \"a.scene\n", RAST_EPARSE, "t.scene:1:9: error: ", "unterminated string");
    fails("object cube {\n  rotate q 30\n}\n", RAST_EPARSE,
          "t.scene:2:10: error: ", "must be one of 'x', 'y', 'z', found 'q'");
    fails("object cube {\n  rotate 30 around 0 1 0\n}\n", RAST_EPARSE,
          "t.scene:2:13: error: ", "expected 'about', found 'around'");
    fails("object cube {\n  align 1 0 0 onto 0 1 0\n}\n", RAST_EPARSE,
          "t.scene:2:15: error: ", "expected 'to'");
    fails("object cube {\n  reflect plane 0 0 1\n}\n", RAST_EPARSE,
          "t.scene:2:11: error: ", "expected 'normal'");
    fails("object cube {\n  scale 1 2 3 at 0 0 0\n}\n", RAST_EPARSE,
          "t.scene:2:15: error: ", "expected 'about'");
}

static void wrong_argument_counts(void **state)
{
    (void)state;
    fails("size 5\n", RAST_EPARSE,
          "t.scene:1:1: error: ", "too few arguments to 'size' (usage: size WIDTH HEIGHT)");
    fails("size 1 2 3\n", RAST_EPARSE, "t.scene:1:10: error: ", "too many arguments to 'size'");
    fails("object cube {\n  translate 1 2\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'translate'");
    fails("object cube {\n  translate 1 2 3 4\n}\n", RAST_EPARSE,
          "t.scene:2:19: error: ", "too many arguments to 'translate'");
    fails("object cube {\n  matrix 1 0 0 0\n    0 1 0 0\n    0 0 1 0\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'matrix'");
    fails("object cube {\n  scale 1 2\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'scale'");
    fails("object cube {\n  rotate x\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'rotate'");
    fails("object cube {\n  quaternion 1 0 0\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'quaternion'");
    fails("background 1 0\n", RAST_EPARSE, "t.scene:1:1: error: ", "too few arguments");
    fails("viewport 1 2 3\n", RAST_EPARSE, "t.scene:1:1: error: ", "too few arguments");
    fails("include\n", RAST_EPARSE, "t.scene:1:1: error: ", "too few arguments to 'include'");
    fails("object\n", RAST_EPARSE, "t.scene:1:1: error: ", "too few arguments to 'object'");
    fails("object obj\n", RAST_EPARSE, "t.scene:1:8: error: ", "needs its file");
    fails("object cube extra\n", RAST_EPARSE, "t.scene:1:13: error: ", "too many arguments");
    fails("camera {\n  near\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'near'");
    fails("object points {\n  vertex 1 2\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'vertex'");
    /* A line that starts with a number continues the statement above it. */
    fails("size 5 5\n6\n", RAST_EPARSE, "t.scene:2:1: error: ", "too many arguments to 'size'");
}

/* A statement with optional parts says which part is short, at its
 * keyword, and what it takes; a '#' that can only be meant as a colour is
 * one, or an error. */
static void statements_say_what_they_take(void **state)
{
    (void)state;
    fails_exactly("object cube {\n  rotate 30 about 0 0 1 through\n}\n", RAST_EPARSE,
                  "t.scene:2:25: error: 'through' needs a point, three numbers PX PY PZ, and none "
                  "follow it (usage: rotate x|y|z DEG | rotate DEG about AX AY AZ [through PX PY "
                  "PZ])");
    fails_exactly("object cube {\n  reflect normal 0 1 0 through\n}\n", RAST_EPARSE,
                  "t.scene:2:24: error: 'through' needs a point, three numbers PX PY PZ, and none "
                  "follow it (usage: reflect normal NX NY NZ [through PX PY PZ])");
    fails_exactly(
        "object cube {\n  quaternion 30 about 1 0\n}\n", RAST_EPARSE,
        "t.scene:2:17: error: 'about' needs an axis, three numbers AX AY AZ, and 2 follow "
        "it (usage: quaternion W X Y Z | quaternion DEG about AX AY AZ)");
    fails_exactly("object points {\n  vertex 0 0 0 1 0\n}\n", RAST_EPARSE,
                  "t.scene:2:16: error: 'vertex' takes X Y Z, then optionally R G B [A] or a "
                  "#rrggbb[aa] colour: 3, 6 or 7 numbers, and this one has 5");
    fails_exactly("object points {\n  vertex 0 0 0 1\n}\n", RAST_EPARSE,
                  "t.scene:2:16: error: 'vertex' takes X Y Z, then optionally R G B [A] or a "
                  "#rrggbb[aa] colour: 3, 6 or 7 numbers, and this one has 4");
    fails_exactly("object points {\n  vertex 0 0 0 1 0 0 1 5\n}\n", RAST_EPARSE,
                  "t.scene:2:24: error: 'vertex' takes X Y Z, then optionally R G B [A] or a "
                  "#rrggbb[aa] colour: 3, 6 or 7 numbers, and this one has 8");
    fails_exactly("object cube {\n  quaternion 1 0 0 0 0\n}\n", RAST_EPARSE,
                  "t.scene:2:22: error: 'quaternion' takes four numbers W X Y Z, or DEG about AX "
                  "AY AZ: this one has 5 numbers (usage: quaternion W X Y Z | quaternion DEG about "
                  "AX AY AZ)");
    fails_exactly("object cube {\n  colors #ff0000 #00ff00 #ff00\n}\n", RAST_EPARSE,
                  "t.scene:2:26: error: '#ff00' is not a colour (#rrggbb or #rrggbbaa)");
    fails_exactly("object cube {\n  color #ff00\n}\n", RAST_EPARSE,
                  "t.scene:2:9: error: '#ff00' is not a colour (#rrggbb or #rrggbbaa)");
    fails_exactly("background #fff\n", RAST_EPARSE,
                  "t.scene:1:12: error: '#fff' is not a colour (#rrggbb or #rrggbbaa)");
    fails_exactly("object points {\n  vertex 0 0 0 #12345\n}\n", RAST_EPARSE,
                  "t.scene:2:16: error: '#12345' is not a colour (#rrggbb or #rrggbbaa)");
    /* The other keyword parts. */
    fails_exactly(
        "object cube {\n  rotate 30 about 0 0\n}\n", RAST_EPARSE,
        "t.scene:2:13: error: 'about' needs an axis, three numbers AX AY AZ, and 2 follow "
        "it (usage: rotate x|y|z DEG | rotate DEG about AX AY AZ [through PX PY PZ])");
    fails_exactly("object cube {\n  rotate 30 about 0 through 1 2 3\n}\n", RAST_EPARSE,
                  "t.scene:2:13: error: 'about' needs an axis, three numbers AX AY AZ, and 1 "
                  "follows it (usage: rotate x|y|z DEG | rotate DEG about AX AY AZ [through PX PY "
                  "PZ])");
    fails_exactly("object cube {\n  scale 1 2 3 about 0 0\n}\n", RAST_EPARSE,
                  "t.scene:2:15: error: 'about' needs a point, three numbers PX PY PZ, and 2 "
                  "follow it (usage: scale S | scale SX SY SZ [about PX PY PZ] | scale S about PX "
                  "PY PZ)");
    fails_exactly("object cube {\n  scale 2 about\n}\n", RAST_EPARSE,
                  "t.scene:2:11: error: 'about' needs a point, three numbers PX PY PZ, and none "
                  "follow it (usage: scale S | scale SX SY SZ [about PX PY PZ] | scale S about PX "
                  "PY PZ)");
    fails_exactly("object cube {\n  reflect normal 0 1\n}\n", RAST_EPARSE,
                  "t.scene:2:11: error: 'normal' needs a direction, three numbers NX NY NZ, and 2 "
                  "follow it (usage: reflect normal NX NY NZ [through PX PY PZ])");
    /* Comments stay comments: after a number, with a space, or not hex. */
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(rast_scene_load_string("object cube {\n  color 1 0 0 #ff00\n  translate 1 2 "
                                            "3 #fade\n}\nbackground # dark\n  0 0 0\n",
                                            "t.scene", &s, &err),
                     RAST_OK);
    rast_scene_free(&s);
    fails("object cube {\n  color #red\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "too few arguments to 'color'");
}

static void unknown_words(void **state)
{
    (void)state;
    fails("bogus 1 2\n", RAST_EPARSE, "t.scene:1:1: error: ", "unknown statement 'bogus'");
    fails("object cubee\n", RAST_EPARSE,
          "t.scene:1:8: error: ", "the object kind must be one of 'cube', 'pyramid'");
    fails("object cube {\n  shading glossy\n}\n", RAST_EPARSE,
          "t.scene:2:11: error: ", "'shading' must be one of 'smooth', 'flat', found 'glossy'");
    fails("object cube {\n  cull sideways\n}\n", RAST_EPARSE, "t.scene:2:8: error: ", "'cull'");
    fails("object cube {\n  depth maybe\n}\n", RAST_EPARSE, "t.scene:2:9: error: ", "'depth'");
    fails("object cube {\n  color red\n}\n", RAST_EPARSE,
          "t.scene:2:9: error: ", "unknown colour 'red'");
    fails("Size 5 5\n", RAST_EPARSE, "t.scene:1:1: error: ", "unknown statement 'Size'");
    fails("camera {\n  zoom 2\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "unknown statement 'zoom'");
}

/* A misspelt word gets the closest word the tables know; a word close to
 * none gets the list of what the block takes. */
static void did_you_mean(void **state)
{
    (void)state;
    fails("Size 5 5\n", RAST_EPARSE,
          "t.scene:1:1: error: ", "unknown statement 'Size'; did you mean 'size'?");
    fails("backgruond 1 1 1\n", RAST_EPARSE, "t.scene:1:1: error: ", "did you mean 'background'?");
    fails("object cube {\n  shadin flat\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "unknown statement 'shadin'; did you mean 'shading'?");
    fails("object cube {\n  rotat y 30\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "did you mean 'rotate'?");
    fails("nera 1\n", RAST_EPARSE, "t.scene:1:1: error: ",
          "unknown statement 'nera'; did you mean 'near' (which belongs in the camera block)?");
    fails("object cubee\n", RAST_EPARSE,
          "t.scene:1:8: error: ", "found 'cubee'; did you mean 'cube'?");
    fails("object cube {\n  shading flt\n}\n", RAST_EPARSE,
          "t.scene:2:11: error: ", "found 'flt'; did you mean 'flat'?");
    fails("camera {\n  zoom 2\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "unknown statement 'zoom' (the camera block takes eye, at, up, near, far, fov, aspect, "
          "view, placement, plane, orthographic, parallel, oblique, centre, window, window2d, "
          "viewport2d, subviewport)");
    fails("bogus\n", RAST_EPARSE, "t.scene:1:1: error: ",
          "(the top level takes size, background, viewport, camera, light, ambient, two-sided, "
          "label, object, group, include)");
    fails("group {\n  bogus\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "(a group takes object, group, include and the transforms translate, scale, rotate, "
          "reflect, align, quaternion, matrix)");
    fails("object cube {\n  frobnicate\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "(an object block takes color, colors, shading, cull, depth, radius, slices, stacks, "
          "length, size, divisions, material, vertex and the transforms translate, ");
    /* Nothing is close to a one-letter word: no guess. */
    rast_scene s;
    rast_error err = {0};
    assert_int_not_equal(
        rast_scene_load_string("object cube {\n  rotate q 30\n}\n", "t.scene", &s, &err), RAST_OK);
    assert_null(strstr(err.message, "did you mean"));
}

static void misplaced_statements(void **state)
{
    (void)state;
    fails("near 1\n", RAST_EPARSE, "t.scene:1:1: error: ", "it belongs in the camera block");
    fails("color 1 0 0\n", RAST_EPARSE, "t.scene:1:1: error: ", "belongs in an object block");
    fails("rotate x 30\n", RAST_EPARSE, "t.scene:1:1: error: ", "a transform belongs in an object");
    fails("object cube {\n  size 4 4\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "'size' is only for grid and gridlines objects (this is a cube)");
    fails("object cube {\n  radius 2\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "only for sphere objects");
    fails("object cube {\n  vertex 0 0 0\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "only for triangles, lines, points, polygon2d, polyline2d and points2d objects");
    fails("object cube {\n  object pyramid\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "'object' cannot appear in an object block");
    fails("group {\n  size 5 5\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "'size' cannot appear inside a group");
    fails("group {\n  near 2\n}\n", RAST_EPARSE, "t.scene:2:3: error: ", "camera block");
    fails("camera {\n  translate 0 0 -5\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "'translate' cannot appear directly in the camera block: a camera transform goes in a "
          "'view { }' block");
    fails("camera {\n  view {\n    near 2\n  }\n}\n", RAST_EPARSE,
          "t.scene:3:5: error: ", "'near' cannot appear in a view block");
    fails("group {\n  object cube\n  rotate y 30\n}\n", RAST_EPARSE,
          "t.scene:3:3: error: ", "a group's transforms must come before its objects");
}

static void duplicates(void **state)
{
    (void)state;
    fails("size 5 5\nsize 6 6\n", RAST_EPARSE,
          "t.scene:2:1: error: ", "'size' is given twice (first at line 1)");
    fails("camera {\n}\ncamera {\n}\n", RAST_EPARSE,
          "t.scene:3:1: error: ", "'camera' is given twice");
    fails("camera {\n  near 1\n  near 2\n}\n", RAST_EPARSE, "t.scene:3:3: error: ", "given twice");
    fails("object cube {\n  color 1 0 0\n  color 0 1 0\n}\n", RAST_EPARSE,
          "t.scene:3:3: error: ", "'color' is given twice in this object (first at line 2)");
}

static void numbers_must_be_finite_decimals(void **state)
{
    (void)state;
    fails("object cube {\n  translate 1 x 3\n}\n", RAST_EPARSE,
          "t.scene:2:15: error: ", "expected a number, found 'x'");
    fails("object cube {\n  translate 1 2e 3\n}\n", RAST_EPARSE,
          "t.scene:2:15: error: ", "expected a number, found '2e'");
    fails("object cube {\n  translate 0x10 2 3\n}\n", RAST_EPARSE,
          "t.scene:2:13: error: ", "expected a number");
    fails("object cube {\n  translate nan 2 3\n}\n", RAST_EINVAL,
          "t.scene:2:13: error: ", "'nan' is not allowed: numbers must be finite");
    fails("object cube {\n  translate 1 NaN 3\n}\n", RAST_EINVAL,
          "t.scene:2:15: error: ", "must be finite");
    fails("object cube {\n  translate 1 2 -inf\n}\n", RAST_EINVAL,
          "t.scene:2:17: error: ", "'-inf' is not allowed");
    fails("object cube {\n  scale Infinity\n}\n", RAST_EINVAL,
          "t.scene:2:9: error: ", "must be finite");
    fails("object cube {\n  translate 1e999 2 3\n}\n", RAST_EINVAL,
          "t.scene:2:13: error: ", "number '1e999' is out of range");
    fails("object cube {\n  rotate x 1e308rad\n}\n", RAST_EINVAL,
          "t.scene:2:12: error: ", "out of range");
    fails("object cube {\n  rotate x 90grad\n}\n", RAST_EPARSE,
          "t.scene:2:12: error: ", "unknown angle unit");
    fails("object cube {\n  translate \"1\" 2 3\n}\n", RAST_EPARSE,
          "t.scene:2:13: error: ", "expected a number, found a string");
    fails("size 512.5 512\n", RAST_EPARSE, "t.scene:1:6: error: ", "must be a whole number");
    fails("object sphere {\n  slices many\n}\n", RAST_EPARSE,
          "t.scene:2:10: error: ", "slices must be a whole number, found 'many' (not a number)");
}

static void values_out_of_range(void **state)
{
    (void)state;
    fails("camera {\n  near 0\n}\n", RAST_EINVAL,
          "t.scene:2:8: error: ", "near must be greater than 0");
    fails("camera {\n  near -1\n}\n", RAST_EINVAL, "t.scene:2:8: error: ", "greater than 0");
    fails("camera {\n  near 5\n  far 5\n}\n", RAST_EINVAL,
          "t.scene:3:3: error: ", "far (5) must be greater than near (5)");
    fails("camera {\n  near 20\n}\n", RAST_EINVAL,
          "t.scene:2:3: error: ", "far (10) must be greater than near (20)");
    fails("camera {\n  fov 180\n}\n", RAST_EINVAL, "t.scene:2:7: error: ", "field of view");
    fails("camera {\n  fov 0\n}\n", RAST_EINVAL, "t.scene:2:7: error: ", "between 0 and 180");
    fails("camera {\n  aspect 2\n}\n", RAST_EINVAL, "t.scene:2:3: error: ", "'aspect' needs 'fov'");
    fails("size 0 10\n", RAST_EINVAL,
          "t.scene:1:6: error: ", "the image width must be at least 1, found 0");
    fails("size -5 10\n", RAST_EINVAL, "t.scene:1:6: error: ", "at least 1");
    fails("size 10 16385\n", RAST_ELIMIT,
          "t.scene:1:9: error: ", "the image height must be at most 16384");
    fails("size 99999999999999999999 10\n", RAST_ELIMIT, "t.scene:1:6: error: ", "at most 16384");
    fails("viewport 0 0 0 10\n", RAST_EINVAL,
          "t.scene:1:14: error: ", "viewport width must be greater than 0");
    fails("viewport 0 0 10 10 -1\n", RAST_EINVAL, "t.scene:1:20: error: ", "depth range");
    /* The pipeline's limits, located at the viewport statement rather than
     * reported unlocated when rendering starts. */
    fails("viewport 2097000 10 400 10\n", RAST_ELIMIT,
          "t.scene:1:10: error: ", "the viewport reaches past x = 2097152");
    fails("viewport 10 -2097100 10 200\n", RAST_ELIMIT,
          "t.scene:1:13: error: ", "the viewport reaches past y = 2097152");
    fails("viewport 10 10 10 10 4294967296\n", RAST_ELIMIT,
          "t.scene:1:22: error: ", "the depth range ZR must be at most 4294967295");
    fails("background 1.5 0 0\n", RAST_EINVAL,
          "t.scene:1:12: error: ", "colour components lie between 0 and 1, found 1.5");
    fails("object cube {\n  color 0 0 -0.1\n}\n", RAST_EINVAL,
          "t.scene:2:13: error: ", "between 0 and 1");
    fails("object sphere {\n  radius 0\n}\n", RAST_EINVAL,
          "t.scene:2:10: error: ", "radius must be greater than 0");
    fails("object sphere {\n  slices 2\n}\n", RAST_EINVAL,
          "t.scene:2:10: error: ", "slices must be at least 3");
    fails("object sphere {\n  stacks 1\n}\n", RAST_EINVAL,
          "t.scene:2:10: error: ", "stacks must be at least 2");
    fails("object grid {\n  size -2\n}\n", RAST_EINVAL, "t.scene:2:8: error: ", "grid size");
    fails("object cube {\n  colors 1 0 0\n}\n", RAST_EPARSE,
          "t.scene:2:3: error: ", "'colors' gives 1 colours but this cube has 8 vertices");
    fails("object cube {\n  colors 1 0 0 1 0\n}\n", RAST_EPARSE,
          "t.scene:2:16: error: ", "incomplete colour");
    fails("object triangles {\n  vertex 0 0 0\n  vertex 1 0 0\n}\n", RAST_EPARSE,
          "t.scene:1:1: error: ",
          "a triangles object needs a multiple of 3 vertices, this one has 2");
    fails("object lines {\n}\n", RAST_EPARSE, "t.scene:1:1: error: ", "has no vertices");
    fails("object points\n", RAST_EPARSE, "t.scene:1:1: error: ", "has no vertices");
    fails("include \"\"\n", RAST_EINVAL, "t.scene:1:9: error: ", "the file name is empty");
}

static void degenerate_geometry(void **state)
{
    (void)state;
    fails("camera {\n  eye 1e308 0 0\n  at -1e308 0 0\n}\n", RAST_EINVAL, "t.scene:3:3: error: ",
          "eye and at are so far apart that the distance between them overflows");
    fails("object cube {\n  rotate 30 about 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:19: error: ", "the rotation axis is the zero vector");
    fails("object cube {\n  rotate 30 about 1e200 1e200 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:19: error: ", "too small or too large");
    fails("object cube {\n  reflect normal 0 0 0 through 1 1 1\n}\n", RAST_EDEGENERATE,
          "t.scene:2:18: error: ", "the reflection normal is the zero vector");
    fails("object cube {\n  align 0 0 0 to 1 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:9: error: ", "zero vector");
    fails("object cube {\n  align 1 0 0 to 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:18: error: ", "zero vector");
    fails("object cube {\n  quaternion 0 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:14: error: ", "the zero quaternion is not a rotation");
    fails("object cube {\n  quaternion 30 about 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:2:23: error: ", "zero vector");
    fails("camera {\n  placement {\n    matrix 1 0 0 0  0 1 0 0  0 0 0 0  0 0 0 1\n  }\n}\n",
          RAST_EDEGENERATE, "t.scene:3:5: error: ", "this matrix is singular");
    fails("camera {\n  placement {\n    translate 0 0 5\n    scale 1 0 1\n  }\n}\n",
          RAST_EDEGENERATE, "t.scene:4:5: error: ", "a scale by 0 cannot be undone");
    fails("camera {\n  eye 1 2 3\n  at 1 2 3\n}\n", RAST_EDEGENERATE,
          "t.scene:3:3: error: ", "eye and at are the same point");
    fails("camera {\n  eye 0 0 0\n}\n", RAST_EDEGENERATE, "t.scene:2:3: error: ", "the same point");
    fails("camera {\n  eye 0 5 0\n  at 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:1:1: error: ", "parallel to the direction from eye to at");
    fails("camera {\n  eye 0 0 5\n  up 0 0 0\n}\n", RAST_EDEGENERATE,
          "t.scene:3:3: error: ", "up (0 0 0) is zero or parallel");
}

static void unclosed_blocks_and_stray_braces(void **state)
{
    (void)state;
    fails("object cube {\n  translate 1 2 3\n", RAST_EPARSE,
          "t.scene:1:1: error: ", "this 'object' block is never closed (missing '}')");
    fails("size 8 8\ngroup {\n  group {\n    object cube\n  }\n", RAST_EPARSE,
          "t.scene:2:1: error: ", "'group' block is never closed");
    fails("group {\n  group {\n", RAST_EPARSE, "t.scene:2:3: error: ", "never closed");
    fails("camera {\n  view {\n  }\n", RAST_EPARSE,
          "t.scene:1:1: error: ", "'camera' block is never closed");
    fails("camera {\n  placement {\n", RAST_EPARSE, "t.scene:2:3: error: ", "'placement' block");
    fails("object cube\n}\n", RAST_EPARSE, "t.scene:2:1: error: ", "'}' without a block to close");
    fails("group {\n}\n}\n", RAST_EPARSE, "t.scene:3:1: error: ", "without a block");
}

static void text_problems(void **state)
{
    (void)state;
    fails("size 8 8\nobject cube\x01\n", RAST_EPARSE,
          "t.scene:2:12: error: ", "not a text file (control character 0x01)");
    fails("size 8 8\rsize 9 9\n", RAST_EPARSE, "t.scene:1:9: error: ", "carriage return");
    char *long_line = malloc(RAST_SCENE_MAX_LINE + 100);
    assert_non_null(long_line);
    memset(long_line, ' ', RAST_SCENE_MAX_LINE + 98);
    memcpy(long_line, "# ", 2);
    long_line[RAST_SCENE_MAX_LINE + 98] = '\n';
    long_line[RAST_SCENE_MAX_LINE + 99] = '\0';
    fails(long_line, RAST_ELIMIT, "t.scene:1:8193: error: ", "line is longer than 8192 characters");
    free(long_line);
    /* A NUL byte cannot be in a C string, but can be in a file. */
    static const char nul[] = "size 8 8\nobject cube\0\n";
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(scene_load_text(nul, sizeof nul - 1, "n.scene", NULL, &s, &err), RAST_EPARSE);
    assert_string_equal(err.message,
                        "n.scene:2:12: error: this is not a text file (it contains a NUL byte)");
    assert_empty(&s);
}

static void limits(void **state)
{
    (void)state;
    fails("object sphere {\n  slices 4097\n}\n", RAST_ELIMIT,
          "t.scene:2:10: error: ", "slices must be at most 4096");
    fails("object grid {\n  divisions 100000\n}\n", RAST_ELIMIT,
          "t.scene:2:13: error: ", "divisions must be at most 4096");
    fails("object sphere {\n  slices 4096\n  stacks 4096\n}\n", RAST_ELIMIT,
          "t.scene:1:1: error: ", "more than 10000000 vertices");
    /* Nesting deeper than RAST_SCENE_MAX_DEPTH. */
    size_t depth = RAST_SCENE_MAX_DEPTH + 5;
    char *text = malloc(depth * 16 + 64);
    assert_non_null(text);
    text[0] = '\0';
    for (size_t i = 0; i < depth; i++) {
        strcat(text, "group {\n");
    }
    fails(text, RAST_ELIMIT, "t.scene:65:1: error: ", "blocks are nested more than 64 deep");
    free(text);
}

/* ---- files ---- */

static void make_dirs(void)
{
    static const char *const dirs[] = {RAST_BINARY_DIR "/tests",
                                       RAST_BINARY_DIR "/tests/scene-work", WORK, WORK "/sub"};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        test_make_dir(dirs[i]);
    }
}

/* Load a file; it must fail with status want and exactly the message. */
static void file_fails(const char *path, rast_status want, const char *message)
{
    rast_scene s;
    rast_error err = {0};
    rast_status st = rast_scene_load_file(path, &s, &err);
    if (st != want || strcmp(err.message, message) != 0) {
        fail_msg("%s: want %d\n'%s'\ngot %d\n'%s'", path, want, message, st, err.message);
    }
    assert_empty(&s);
}

static void missing_and_unreadable_files(void **state)
{
    (void)state;
    make_dirs();
    /* "-" is standard input only for the scene file itself. */
    fails("include -\n", RAST_EIO,
          "t.scene:1:1: error: ", "cannot read included file '-': No such file or directory");
    file_fails(WORK "/none.scene", RAST_EIO,
               WORK "/none.scene:1:1: error: cannot read scene file: No such file or directory");
    test_write_file(WORK "/inc-missing.scene", "size 8 8\n\n   include \"sub/none.scene\"\n");
    file_fails(WORK "/inc-missing.scene", RAST_EIO,
               WORK "/inc-missing.scene:3:4: error: cannot read included file '" WORK
                    "/sub/none.scene': No such file or directory");
    test_write_file(WORK "/inc-dir.scene", "include sub\n");
    file_fails(WORK "/inc-dir.scene", RAST_EIO,
               WORK "/inc-dir.scene:1:1: error: cannot read included file '" WORK
                    "/sub': Is a directory");
    test_write_file(WORK "/obj-missing.scene", "object obj \"sub/none.obj\" {\n  color 1 0 0\n}\n");
    file_fails(WORK "/obj-missing.scene", RAST_EIO,
               WORK "/obj-missing.scene:1:1: error: cannot read OBJ file '" WORK
                    "/sub/none.obj': No such file or directory");
    /* A binary file given as a scene. */
    FILE *f = fopen(WORK "/binary.scene", "wb");
    assert_non_null(f);
    fwrite("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 1, 16, f);
    fclose(f);
    file_fails(WORK "/binary.scene", RAST_EPARSE,
               WORK "/binary.scene:2:1: error: this is not a text file (control character 0x1a)");
}

static void errors_in_includes_name_the_chain(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/top.scene", "size 8 8\ngroup {\n  include \"sub/mid.scene\"\n}\n");
    test_write_file(WORK "/sub/mid.scene", "object cube\n\ninclude bad.scene\n");
    test_write_file(WORK "/sub/bad.scene", "object cube {\n  translate 1 two 3\n}\n");
    file_fails(WORK "/top.scene", RAST_EPARSE,
               WORK "/sub/bad.scene:2:15: error: expected a number, found 'two'\n"
                    "  included from " WORK "/sub/mid.scene:3:1\n"
                    "  included from " WORK "/top.scene:3:3");
    /* What an included file may not set. */
    test_write_file(WORK "/sub/cam.scene", "camera {\n  near 2\n}\n");
    test_write_file(WORK "/cam.scene", "include sub/cam.scene\n");
    file_fails(WORK "/cam.scene", RAST_EPARSE,
               WORK
               "/sub/cam.scene:1:1: error: 'camera' cannot appear in an included file: only "
               "the main scene file sets the image size, background, camera, viewport, lighting "
               "and labels\n"
               "  included from " WORK "/cam.scene:1:1");
    /* Braces must balance inside each file. */
    test_write_file(WORK "/sub/open.scene", "group {\n  object cube\n");
    test_write_file(WORK "/open.scene", "group {\n  include sub/open.scene\n}\n");
    file_fails(WORK "/open.scene", RAST_EPARSE,
               WORK "/sub/open.scene:1:1: error: this 'group' block is never closed (missing '}')\n"
                    "  included from " WORK "/open.scene:2:3");
    test_write_file(WORK "/sub/close.scene", "object cube\n}\n");
    test_write_file(WORK "/close.scene", "group {\n  include sub/close.scene\n}\n");
    file_fails(WORK "/close.scene", RAST_EPARSE,
               WORK "/sub/close.scene:2:1: error: '}' without a block to close\n"
                    "  included from " WORK "/close.scene:2:3");
}

static void include_cycles_are_refused(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/self.scene", "object cube\ninclude self.scene\n");
    file_fails(WORK "/self.scene", RAST_EPARSE,
               WORK "/self.scene:2:1: error: include cycle: '" WORK
                    "/self.scene' is already being read (it includes itself, directly or through "
                    "other files)");
    test_write_file(WORK "/ping.scene", "include \"sub/pong.scene\"\n");
    test_write_file(WORK "/sub/pong.scene", "group {\n  include \"../ping.scene\"\n}\n");
    file_fails(WORK "/ping.scene", RAST_EPARSE,
               WORK "/sub/pong.scene:2:3: error: include cycle: '" WORK
                    "/sub/../ping.scene' is already being read (it includes itself, directly or "
                    "through other files)\n  included from " WORK "/ping.scene:1:1");
    /* A scene given as text under its file's name is part of the chain too. */
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(rast_scene_load_string("include self.scene\n", WORK "/self.scene", &s, &err),
                     RAST_EPARSE);
    assert_non_null(strstr(err.message, "include cycle"));
    /* The same file twice, side by side, is no cycle. */
    test_write_file(WORK "/sub/leaf.scene", "object quad\n");
    test_write_file(WORK "/twice.scene", "include sub/leaf.scene\ninclude sub/leaf.scene\n");
    assert_ok(rast_scene_load_file(WORK "/twice.scene", &s, &err));
    assert_int_equal(s.object_count, 2);
    rast_scene_free(&s);
}

static void include_limits(void **state)
{
    (void)state;
    make_dirs();
    /* A chain of files deeper than RAST_SCENE_MAX_INCLUDE_DEPTH. */
    for (int i = 0; i < RAST_SCENE_MAX_INCLUDE_DEPTH + 2; i++) {
        char path[512], text[64];
        snprintf(path, sizeof path, WORK "/sub/deep%d.scene", i);
        snprintf(text, sizeof text, "object quad\ninclude deep%d.scene\n", i + 1);
        test_write_file(path, text);
    }
    rast_scene s;
    rast_error err = {0};
    assert_int_equal(rast_scene_load_file(WORK "/sub/deep0.scene", &s, &err), RAST_ELIMIT);
    assert_non_null(strstr(err.message, "/sub/deep16.scene:2:1: error: includes are nested more "
                                        "than 16 deep"));
    assert_empty(&s);
    /* More include statements than RAST_SCENE_MAX_INCLUDES. */
    test_write_file(WORK "/sub/leaf.scene", "object quad\n");
    char *text = malloc(40 * (RAST_SCENE_MAX_INCLUDES + 2));
    assert_non_null(text);
    text[0] = '\0';
    for (int i = 0; i < RAST_SCENE_MAX_INCLUDES + 1; i++) {
        strcat(text, "include sub/leaf.scene\n");
    }
    test_write_file(WORK "/many.scene", text);
    free(text);
    assert_int_equal(rast_scene_load_file(WORK "/many.scene", &s, &err), RAST_ELIMIT);
    assert_non_null(
        strstr(err.message, "/many.scene:257:1: error: the scene runs more than 256 includes"));
    assert_empty(&s);
}

/* ---- running out of memory ---- */

static void every_allocation_failure_is_reported(void **state)
{
    (void)state;
    make_dirs();
    test_write_file(WORK "/sub/part.scene", "group {\n  rotate y 5\n  object obj \"m.obj\" {\n"
                                            "    color position\n  }\n}\n");
    test_write_file(WORK "/sub/m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    static const char text[] = "size 64 64\nbackground #102030\n"
                               "camera {\n  eye 0 0 5\n  placement {\n    translate 0 0 5\n  }\n"
                               "  view {\n    rotate x 3\n  }\n}\n"
                               "object cube {\n  colors 1 0 0  0 1 0  0 0 1  1 1 0\n"
                               "    1 0 1  0 1 1  1 1 1  0 0 0\n  translate 1 2 3\n}\n"
                               "object sphere {\n  slices 5\n  stacks 3\n  color direction\n}\n"
                               "object points {\n  vertex 0 0 0 1 0 0\n  vertex 1 1 1\n}\n"
                               "group {\n  scale 2\n  group {\n    rotate z 9\n"
                               "    include \"sub/part.scene\"\n    object grid\n  }\n}\n";
    /* Count the allocations of a successful load... */
    scene_mem mem = {0, 0};
    rast_scene s;
    rast_error err = {0};
    assert_ok(scene_load_text(text, strlen(text), WORK "/oom.scene", &mem, &s, &err));
    rast_scene_free(&s);
    size_t total = mem.count;
    assert_true(total > 20);
    /* ...then fail each one in turn: every failure is reported, located,
     * and leaves nothing behind (the leak checker would say). */
    for (size_t k = 1; k <= total; k++) {
        mem = (scene_mem){k, 0};
        err = (rast_error){0};
        rast_status st = scene_load_text(text, strlen(text), WORK "/oom.scene", &mem, &s, &err);
        if (st != RAST_ENOMEM || strstr(err.message, ": error: out of memory") == NULL) {
            fail_msg("allocation %zu of %zu: status %d, '%s'", k, total, st, err.message);
        }
        assert_empty(&s);
    }
}

/* ---- corrupted scenes ---- */

static const char fuzz_base[] = "# a scene to corrupt\n"
                                "size 64 48\n"
                                "background 0.1 0.2 0.3\n"
                                "viewport 32 24 64 48 255\n"
                                "camera {\n"
                                "    eye 1 2 3\n"
                                "    at 0 0 0\n"
                                "    up 0 1 0\n"
                                "    near 1\n"
                                "    far 10\n"
                                "    fov 60\n"
                                "    aspect 1.5\n"
                                "    view {\n"
                                "        rotate z 5\n"
                                "    }\n"
                                "    placement {\n"
                                "        translate 0 0 1\n"
                                "        matrix 1 0 0 0\n"
                                "               0 2 0 0\n"
                                "               0 0 1 0\n"
                                "               0 0 0 1\n"
                                "    }\n"
                                "}\n"
                                "object cube {\n"
                                "    color position\n"
                                "    shading flat\n"
                                "    cull back\n"
                                "    depth on\n"
                                "    translate 1 2 3\n"
                                "    scale 2 about 1 1 1\n"
                                "    rotate 30 about 0 1 1 through 0 1 0\n"
                                "    reflect normal 0 0 1\n"
                                "    align 1 0 0 to 0 1 0\n"
                                "    quaternion 1 0 0 0\n"
                                "    quaternion 20 about 1 0 0\n"
                                "}\n"
                                "group {\n"
                                "    rotate y 1.5rad\n"
                                "    object sphere {\n"
                                "        radius 2\n"
                                "        slices 6\n"
                                "        stacks 4\n"
                                "        color #ff8000\n"
                                "    }\n"
                                "    group {\n"
                                "        object grid {\n"
                                "            size 3\n"
                                "            divisions 2\n"
                                "            color direction\n"
                                "        }\n"
                                "        object pyramid {\n"
                                "            colors 1 0 0  0 1 0  0 0 1  1 1 1\n"
                                "        }\n"
                                "    }\n"
                                "}\n"
                                "object triangles {\n"
                                "    vertex 0 0 0 1 0 0\n"
                                "    vertex 1 0 0 #00ff00\n"
                                "    vertex 0 1 0 0 0 1 0.5\n"
                                "}\n"
                                "object lines {\n"
                                "    vertex 0 0 0\n"
                                "    vertex 1 1 1\n"
                                "}\n"
                                "object points {\n"
                                "    vertex 3 -2 -3\n"
                                "}\n"
                                "object quad\n";

/* Bytes and words that make interesting damage. */
static const char *const fuzz_words[] = {"{",
                                         "}",
                                         "\n",
                                         "\r\n",
                                         "\r",
                                         "#",
                                         "\"",
                                         "nan",
                                         "1e999",
                                         "-",
                                         ".",
                                         "0",
                                         "99999",
                                         "4096",
                                         "object ",
                                         "group {\n",
                                         "camera {\n",
                                         "include \"none.scene\"\n",
                                         "rotate",
                                         " about ",
                                         "matrix 1 2 3\n",
                                         "colors 1\n",
                                         "vertex 1 2 3\n",
                                         "#ffffff",
                                         "rad",
                                         "\t",
                                         "  "};

static void corrupted_scenes_never_crash(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(0x5ce7e);
    size_t base = sizeof fuzz_base - 1;
    size_t cap = base + 256;
    char *buf = malloc(cap + 1);
    assert_non_null(buf);
    int ok = 0, failed = 0;
    for (int iter = 0; iter < 4000; iter++) {
        size_t n = base;
        memcpy(buf, fuzz_base, n);
        int edits = 1 + (int)rast_test_rng_uniform(&rng, 0, 4);
        for (int e = 0; e < edits && n > 0; e++) {
            size_t at = (size_t)rast_test_rng_uniform(&rng, 0, (double)n);
            int op = (int)rast_test_rng_uniform(&rng, 0, 5);
            if (op == 0) { /* flip a byte (never to NUL: that ends the text) */
                buf[at] = (char)(1 + (int)rast_test_rng_uniform(&rng, 0, 255));
            } else if (op == 1) { /* truncate */
                n = at;
            } else if (op == 2) { /* delete a run */
                size_t len = (size_t)rast_test_rng_uniform(&rng, 1, 20);
                len = (at + len > n) ? n - at : len;
                memmove(buf + at, buf + at + len, n - at - len);
                n -= len;
            } else { /* insert a word */
                const char *w = fuzz_words[(size_t)rast_test_rng_uniform(
                    &rng, 0, sizeof fuzz_words / sizeof fuzz_words[0])];
                size_t len = strlen(w);
                if (n + len <= cap) {
                    memmove(buf + at + len, buf + at, n - at);
                    memcpy(buf + at, w, len);
                    n += len;
                }
            }
        }
        buf[n] = '\0';
        rast_scene s;
        rast_error err = {0};
        rast_status st = rast_scene_load_string(buf, WORK "/fuzz.scene", &s, &err);
        if (st == RAST_OK) {
            ok++;
            for (size_t i = 0; i < s.object_count; i++) {
                const rast_mesh *m = &s.objects[i].mesh;
                for (size_t k = 0; k < m->index_count; k++) {
                    assert_true(m->indices[k] < m->vertex_count);
                }
            }
            rast_scene_free(&s);
        } else {
            failed++;
            const char *prefix = WORK "/fuzz.scene:";
            if (strncmp(err.message, prefix, strlen(prefix)) != 0 ||
                strstr(err.message, ": error: ") == NULL) {
                fail_msg("unlocated error for\n%s\n: %s", buf, err.message);
            }
            int line = 0, col = 0;
            assert_int_equal(sscanf(err.message + strlen(prefix), "%d:%d", &line, &col), 2);
            assert_true(line >= 1 && col >= 1);
            assert_empty(&s);
        }
    }
    free(buf);
    /* The corruption should both break and spare scenes. */
    assert_true(ok > 100);
    assert_true(failed > 1000);
}

static void bad_labels(void **state)
{
    (void)state;
    fails("label O at 0 0 0\n", RAST_EPARSE,
          "t.scene:1:7: error: ", "a label's text is written in double quotes");
    fails("label \"\" at 0 0 0\n", RAST_EPARSE, "t.scene:1:7: error: ", "1 to 48 characters");
    fails("label \"caf\xc3\xa9\" at 0 0 0\n", RAST_EPARSE, "t.scene:1:11: error: ",
          "printable ASCII (the font has no other characters); byte 4 is 0xc3");
    fails("label \"O\" on 0 0 0\n", RAST_EPARSE, "t.scene:1:11: error: ", "expected 'at'");
    fails("label \"O\" at 0 0\n", RAST_EPARSE,
          "t.scene:1:11: error: ", "'at' needs a point, three numbers X Y Z, and 2 follow it");
    fails("label \"O\" at 0 0 0 1 1\n", RAST_EPARSE,
          "t.scene:1:20: error: ", "a label's colour is R G B or #rrggbb");
    fails("label \"O\" at 0 0 0 0 0 1\n", RAST_EPARSE, "t.scene:1:20: error: ",
          "contrast 2.14 against the label's dark box; it needs at least 4.5");
    /* One label more than RAST_SCENE_MAX_LABELS: an error at that one. */
    size_t line = strlen("label \"O\" at 0 0 0\n");
    char *many = malloc(line * (RAST_SCENE_MAX_LABELS + 1) + 1);
    assert_non_null(many);
    many[0] = '\0';
    for (int i = 0; i <= RAST_SCENE_MAX_LABELS; i++) {
        strcat(many, "label \"O\" at 0 0 0\n");
    }
    fails(many, RAST_ELIMIT, "t.scene:1001:1: error: ", "the scene has more than 1000 labels");
    free(many);
    fails("group {\n  label \"O\" at 0 0 0\n}\n", RAST_EPARSE, "t.scene:2:3: error: ",
          "'label' cannot appear inside a group; it belongs at the top level of the scene file");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(malformed_statements),
        cmocka_unit_test(wrong_argument_counts),
        cmocka_unit_test(statements_say_what_they_take),
        cmocka_unit_test(unknown_words),
        cmocka_unit_test(did_you_mean),
        cmocka_unit_test(misplaced_statements),
        cmocka_unit_test(duplicates),
        cmocka_unit_test(numbers_must_be_finite_decimals),
        cmocka_unit_test(values_out_of_range),
        cmocka_unit_test(degenerate_geometry),
        cmocka_unit_test(unclosed_blocks_and_stray_braces),
        cmocka_unit_test(text_problems),
        cmocka_unit_test(limits),
        cmocka_unit_test(missing_and_unreadable_files),
        cmocka_unit_test(errors_in_includes_name_the_chain),
        cmocka_unit_test(include_cycles_are_refused),
        cmocka_unit_test(include_limits),
        cmocka_unit_test(every_allocation_failure_is_reported),
        cmocka_unit_test(corrupted_scenes_never_crash),
        cmocka_unit_test(bad_labels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
