/*
 * The scene language's tables (scene/statements.h) against themselves and
 * against docs/scene-format.md §13, the statement reference: every row of a
 * table is listed under its table's heading with its usage, and every line
 * there is a row of that table. So a statement cannot be added, renamed or
 * given another usage in one place only. Also: "did you mean" finds the
 * close words and only those (scene/suggest.h).
 */
#include "check.h"

#include "scene/object.h"
#include "scene/statements.h"
#include "scene/suggest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DOC RAST_SOURCE_DIR "/docs/scene-format.md"

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    long n = ftell(f);
    assert_true(n > 0);
    rewind(f);
    char *text = malloc((size_t)n + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    return text;
}

/* The statement reference: from its heading to the next section. */
static char *reference(void)
{
    char *doc = read_text(DOC);
    const char *start = strstr(doc, "\n## 13. Statement reference\n");
    assert_non_null(start);
    const char *end = strstr(start + 1, "\n## 14.");
    assert_non_null(end);
    size_t n = (size_t)(end - start);
    char *ref = malloc(n + 1);
    assert_non_null(ref);
    memcpy(ref, start, n);
    ref[n] = '\0';
    free(doc);
    return ref;
}

/* The lines of the code block after `### TITLE`, as one string. */
static char *table_block(const char *ref, const char *title)
{
    char heading[256];
    snprintf(heading, sizeof heading, "\n### %s\n", title);
    const char *h = strstr(ref, heading);
    if (h == NULL) {
        fail_msg("docs/scene-format.md §13 has no heading '### %s'", title);
    }
    const char *open = strstr(h + 1, "\n```\n");
    const char *next = strstr(h + 1, "\n### ");
    assert_non_null(open);
    assert_true(next == NULL || open < next);
    open += 5;
    const char *close = strstr(open, "\n```\n");
    assert_non_null(close);
    size_t n = (size_t)(close - open) + 1;
    char *block = malloc(n + 1);
    assert_non_null(block);
    memcpy(block, open, n);
    block[n] = '\0';
    return block;
}

/* A line lists row when it is the row's usage, then nothing or a note in
 * brackets after some spaces. */
static bool line_lists(const char *line, size_t len, const scene_statement *row)
{
    size_t u = strlen(row->usage);
    if (len < u || memcmp(line, row->usage, u) != 0) {
        return false;
    }
    size_t i = u;
    while (i < len && line[i] == ' ') {
        i++;
    }
    return i == len || (i > u && line[i] == '(' && line[len - 1] == ')');
}

static void check_table_against_doc(const char *ref, const scene_table *t)
{
    char *block = table_block(ref, t->title);
    /* Every line is a row's. */
    for (const char *line = block; *line != '\0';) {
        const char *end = strchr(line, '\n');
        size_t len = (size_t)(end - line);
        const scene_statement *row = NULL;
        for (size_t i = 0; i < t->count && row == NULL; i++) {
            row = line_lists(line, len, &t->rows[i]) ? &t->rows[i] : NULL;
        }
        if (row == NULL) {
            fail_msg("docs §13 '%s' lists '%.*s', which is no usage of that table", t->title,
                     (int)len, line);
        }
        line = end + 1;
    }
    /* Every row has its line. */
    for (size_t i = 0; i < t->count; i++) {
        bool found = false;
        for (const char *line = block; *line != '\0' && !found;) {
            const char *end = strchr(line, '\n');
            found = line_lists(line, (size_t)(end - line), &t->rows[i]);
            line = end + 1;
        }
        if (!found) {
            fail_msg("docs §13 '%s' does not list '%s' with its usage '%s'", t->title,
                     t->rows[i].word, t->rows[i].usage);
        }
    }
    free(block);
}

static void the_reference_lists_every_table(void **state)
{
    (void)state;
    char *ref = reference();
    size_t tables = 0;
    for (size_t i = 0; scene_tables[i] != NULL; i++) {
        check_table_against_doc(ref, scene_tables[i]);
        tables++;
    }
    /* ... and has no part that is no table's. */
    size_t headings = 0;
    for (const char *h = strstr(ref, "\n### "); h != NULL; h = strstr(h + 1, "\n### ")) {
        headings++;
    }
    assert_int_equal(headings, tables);
    free(ref);
}

/* Each usage form starts with its word; counts are sane; words are unique
 * in each table; a handler for every row; every transform writes a kind. */
static void the_tables_are_well_formed(void **state)
{
    (void)state;
    for (size_t i = 0; scene_tables[i] != NULL; i++) {
        const scene_table *t = scene_tables[i];
        assert_true(t->count > 0);
        for (size_t r = 0; r < t->count; r++) {
            const scene_statement *row = &t->rows[r];
            size_t n = strlen(row->word);
            assert_non_null(row->handler);
            assert_true(row->min_args <= row->max_args);
            for (const char *form = row->usage; form != NULL;) {
                if (strncmp(form, row->word, n) != 0 || (form[n] != ' ' && form[n] != '\0')) {
                    fail_msg("a form of '%s' does not start with its word: '%s'", row->word, form);
                }
                form = strstr(form, " | ");
                form = (form != NULL) ? form + 3 : NULL;
            }
            for (size_t o = r + 1; o < t->count; o++) {
                assert_string_not_equal(row->word, t->rows[o].word);
            }
            assert_true((t == &scene_transform_table) == (row->make_count > 0));
        }
    }
}

/* `object`'s usage names every kind of the kinds table. */
static void the_object_usage_names_every_kind(void **state)
{
    (void)state;
    const scene_statement *object = NULL;
    for (size_t r = 0; r < scene_members_table.count; r++) {
        if (strcmp(scene_members_table.rows[r].word, "object") == 0) {
            object = &scene_members_table.rows[r];
        }
    }
    assert_non_null(object);
    for (size_t k = 0; k < scene_kind_count; k++) {
        char spelled[64];
        snprintf(spelled, sizeof spelled, "%s%s", scene_kinds[k].word,
                 scene_kinds[k].takes_path ? " \"PATH\"" : "");
        if (strstr(object->usage, spelled) == NULL) {
            fail_msg("the usage of 'object' does not name the kind '%s'", spelled);
        }
    }
}

static const char *suggest(const char *typed, const char *const *words)
{
    scene_token t = {SCENE_TOK_WORD, typed, strlen(typed), 1, 1};
    scene_suggestion s;
    scene_suggest_init(&s, &t);
    for (size_t i = 0; words[i] != NULL; i++) {
        scene_suggest_consider(&s, words[i]);
    }
    return s.word;
}

static void did_you_mean_finds_close_words_only(void **state)
{
    (void)state;
    static const char *const words[] = {"size", "background", "viewport", "camera",
                                        "at",   "up",         "x",        NULL};
    assert_string_equal(suggest("Size", words), "size");             /* case */
    assert_string_equal(suggest("sise", words), "size");             /* a change */
    assert_string_equal(suggest("sze", words), "size");              /* a letter missing */
    assert_string_equal(suggest("backgorund", words), "background"); /* a swap */
    assert_string_equal(suggest("vewiport", words), "viewport");
    assert_string_equal(suggest("camra", words), "camera");
    assert_string_equal(suggest("X", words), "x");
    assert_null(suggest("q", words));  /* one letter is near any one letter */
    assert_null(suggest("ta", words)); /* nor two */
    assert_null(suggest("bogus", words));
    assert_null(suggest("size", words)); /* the word itself is no suggestion */
    assert_null(suggest("zzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzz", words));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_reference_lists_every_table),
        cmocka_unit_test(the_tables_are_well_formed),
        cmocka_unit_test(the_object_usage_names_every_kind),
        cmocka_unit_test(did_you_mean_finds_close_words_only),
    };
    return cmocka_run_group_tests_name("scene_words", tests, NULL, NULL);
}
