/*
 * rast/status.h: status names, located messages, and how a program prints
 * an error (rast_error_report): one line, never "error: error:"; errors at
 * a statement's place (rast_error_at_loc).
 */
#include "check.h"

#include "rast/status.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What rast_error_report prints for a message, as one string. */
static char *report_of(rast_status st, const char *message)
{
    rast_error err = {.status = st};
    snprintf(err.message, sizeof err.message, "%s", message);
    char *text = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&text, &size);
    assert_non_null(out);
    rast_error_report(out, "prog", st, &err);
    fclose(out);
    return text;
}

static void expect_report(rast_status st, const char *message, const char *printed)
{
    char *text = report_of(st, message);
    assert_string_equal(text, printed);
    free(text);
}

static void located_message_is_printed_as_it_is(void **state)
{
    (void)state;
    expect_report(RAST_EPARSE, "a.scene:2:5: error: unknown statement 'x'",
                  "a.scene:2:5: error: unknown statement 'x'\n");
    expect_report(RAST_EIO, "out.png: error: cannot write: Is a directory",
                  "out.png: error: cannot write: Is a directory\n");
}

static void unlocated_message_gets_the_program_once(void **state)
{
    (void)state;
    expect_report(RAST_ELIMIT, "error: the viewport is too large",
                  "prog: error: the viewport is too large\n");
    expect_report(RAST_EINVAL, "no pixels", "prog: error: no pixels\n");
    expect_report(RAST_ENOMEM, "", "prog: error: out of memory\n");
}

static void error_at_keeps_the_location_when_cut(void **state)
{
    (void)state;
    char longer[2 * RAST_ERROR_MAX];
    memset(longer, 'x', sizeof longer - 1);
    longer[sizeof longer - 1] = '\0';
    rast_error err;
    assert_int_equal(rast_error_at(&err, RAST_EPARSE, "f.scene", 3, 4, "%s", longer), RAST_EPARSE);
    assert_int_equal(err.status, RAST_EPARSE);
    assert_memory_equal(err.message, "f.scene:3:4: error: xxx", 23);
    assert_int_equal(strlen(err.message), RAST_ERROR_MAX - 1);
    assert_int_equal(rast_error_at(NULL, RAST_EIO, "f", 1, 1, "ignored"), RAST_EIO);
    assert_string_equal(rast_status_name(RAST_EDEGENERATE), "degenerate input");
}

/* rast_error_at_loc: at a statement's place when it has one (a line or
 * column of 0 shown as 1), else unlocated, and then reported with the
 * program's name. */
static void error_at_loc_locates_when_it_can(void **state)
{
    (void)state;
    rast_error err;
    rast_source_loc at = {"s.scene", 7, 3};
    assert_int_equal(rast_error_at_loc(&err, RAST_EDEGENERATE, at, "rotate: %s", "no axis"),
                     RAST_EDEGENERATE);
    assert_int_equal(err.status, RAST_EDEGENERATE);
    assert_string_equal(err.message, "s.scene:7:3: error: rotate: no axis");
    rast_error_at_loc(&err, RAST_EINVAL, (rast_source_loc){"s.scene", 0, 0}, "the camera");
    assert_string_equal(err.message, "s.scene:1:1: error: the camera");
    rast_error_at_loc(&err, RAST_ELIMIT, (rast_source_loc){NULL, 4, 2}, "%d vertices", 9);
    assert_int_equal(err.status, RAST_ELIMIT);
    assert_string_equal(err.message, "error: 9 vertices");
    char *text = report_of(err.status, err.message);
    assert_string_equal(text, "prog: error: 9 vertices\n");
    free(text);
    assert_int_equal(rast_error_at_loc(NULL, RAST_EIO, at, "ignored"), RAST_EIO);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(located_message_is_printed_as_it_is),
        cmocka_unit_test(unlocated_message_gets_the_program_once),
        cmocka_unit_test(error_at_keeps_the_location_when_cut),
        cmocka_unit_test(error_at_loc_locates_when_it_can),
    };
    return cmocka_run_group_tests_name("status", tests, NULL, NULL);
}
