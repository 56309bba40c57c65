/*
 * args/picture.h: the command line rast render and rast-osmesa share. Each
 * shared option is read the same way in both its forms (NAME VALUE and
 * NAME=VALUE), the program's own options are asked first, and every usage
 * error stops the parse with RAST_ARGS_BAD (its message goes to stderr).
 */
#include "check.h"

#include "args/picture.h"

#include "rast/image.h"

#include <stdio.h>
#include <string.h>

typedef struct seen {
    int verbose, value;
} seen;

/* A program with two options of its own: -v, and --value N, which also
 * catches "--size" to show that the program is asked first. */
static rast_option_result own(const rast_picture_program *prog, int argc, char **argv, int *i)
{
    seen *s = prog->ctx;
    if (strcmp(argv[*i], "-v") == 0) {
        s->verbose++;
        return RAST_OPTION_TAKEN;
    }
    if (strcmp(argv[*i], "--value") == 0) {
        if (*i + 1 >= argc) {
            rast_args_usage_error(prog, "--value needs a value");
            return RAST_OPTION_BAD;
        }
        s->value = argv[++*i][0] - '0';
        return RAST_OPTION_TAKEN;
    }
    return RAST_OPTION_NOT_MINE;
}

/* Parse the words as a command line (argv[0] "prog"); main's argv is
 * writable, so these are copied first. */
static rast_args_result parse(seen *s, rast_picture_args *a, int argc, const char *const *words)
{
    static char store[16][32];
    char *argv[16];
    assert_true(argc <= 16);
    for (int i = 0; i < argc; i++) {
        snprintf(store[i], sizeof store[i], "%s", words[i]);
        argv[i] = store[i];
    }
    memset(s, 0, sizeof *s);
    const rast_picture_program prog = {"prog", "usage: prog\n", own, s};
    return rast_picture_args_parse(argc, argv, &prog, a);
}

#define PARSE(s, a, ...)                                                                           \
    parse((s), (a), (int)(sizeof((const char *[]){"prog", __VA_ARGS__}) / sizeof(const char *)),   \
          (const char *[]){"prog", __VA_ARGS__})

static void every_shared_option(void **state)
{
    (void)state;
    seen s;
    rast_picture_args a;
    assert_int_equal(PARSE(&s, &a, "in.scene", "-o", "out.png", "--size=64x48", "--depth-out",
                           "d.png", "--rgb", "--png-level", "7", "-v", "--value", "3"),
                     RAST_ARGS_RUN);
    assert_string_equal(a.scene, "in.scene");
    assert_string_equal(a.output, "out.png");
    assert_string_equal(a.depth_out, "d.png");
    assert_int_equal(a.width, 64);
    assert_int_equal(a.height, 48);
    assert_int_equal(a.png_level, 7);
    assert_true(a.rgb);
    assert_int_equal(s.verbose, 1);
    assert_int_equal(s.value, 3);
}

static void defaults_when_not_given(void **state)
{
    (void)state;
    seen s;
    rast_picture_args a;
    assert_int_equal(PARSE(&s, &a, "--output=o.png"), RAST_ARGS_RUN);
    assert_null(a.scene);
    assert_string_equal(a.output, "o.png");
    assert_null(a.depth_out);
    assert_int_equal(a.width, 0);
    assert_int_equal(a.png_level, RAST_PNG_LEVEL_DEFAULT);
    assert_false(a.rgb);
    assert_int_equal(PARSE(&s, &a, "-", "-o", "-"), RAST_ARGS_RUN);
    assert_string_equal(a.scene, "-");
}

static void usage_errors(void **state)
{
    (void)state;
    seen s;
    rast_picture_args a;
    assert_int_equal(PARSE(&s, &a, "a.scene"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o="), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o", "x.png", "--size", "0x10"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o", "x.png", "--png-level", "10"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o", "x.png", "--frobnicate"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "a.scene", "b.scene", "-o", "x.png"), RAST_ARGS_BAD);
    assert_int_equal(PARSE(&s, &a, "-o", "x.png", "--value"), RAST_ARGS_BAD);
}

static void help_wins_where_it_stands(void **state)
{
    (void)state;
    seen s;
    rast_picture_args a;
    assert_int_equal(PARSE(&s, &a, "-o", "x.png", "--help", "--frobnicate"), RAST_ARGS_HELP);
    assert_int_equal(PARSE(&s, &a, "-h"), RAST_ARGS_HELP);
    assert_int_equal(PARSE(&s, &a, "--frobnicate", "-h"), RAST_ARGS_BAD);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_shared_option),
        cmocka_unit_test(defaults_when_not_given),
        cmocka_unit_test(usage_errors),
        cmocka_unit_test(help_wins_where_it_stands),
    };
    return cmocka_run_group_tests_name("picture_args", tests, NULL, NULL);
}
