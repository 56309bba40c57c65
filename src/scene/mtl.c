/* Wavefront MTL files (scene/mtl.h). */
#include "scene/mtl.h"

#include "scene/files.h"
#include "scene/lexer.h"
#include "scene/numbers.h"
#include "scene/shown.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One MTL file being read. */
typedef struct mtl_reader {
    scene_mtl_list *list;
    const scene_file *file;
    scene_mem *mem;
    scene_warnings *warn;
    rast_error *err;
    const char *s; /* the line */
    size_t n, at;
    int line;
    char skipped[32][16]; /* the skipped words warned of */
    size_t skipped_count;
} mtl_reader;

/* The line's next blank-separated word (a '#' ends the line): false at
 * its end. */
static bool mtl_word(mtl_reader *r, const char **w, size_t *len, int *col)
{
    while (r->at < r->n && (r->s[r->at] == ' ' || r->s[r->at] == '\t')) {
        r->at++;
    }
    if (r->at >= r->n || r->s[r->at] == '#') {
        return false;
    }
    size_t start = r->at;
    while (r->at < r->n && r->s[r->at] != ' ' && r->s[r->at] != '\t' && r->s[r->at] != '#') {
        r->at++;
    }
    *w = r->s + start;
    *len = r->at - start;
    *col = (int)start + 1;
    return true;
}

static bool mtl_is(const char *w, size_t n, const char *word)
{
    return strlen(word) == n && memcmp(w, word, n) == 0;
}

/* A statement rast does not read: a warning the first time its word is
 * met in this file. False only when out of memory. */
static bool mtl_skip(mtl_reader *r, const char *w, size_t n, int col)
{
    char word[16];
    snprintf(word, sizeof word, "%.*s", (int)(n < 15 ? n : 15), w);
    for (size_t i = 0; i < r->skipped_count; i++) {
        if (strcmp(r->skipped[i], word) == 0) {
            return true;
        }
    }
    if (r->skipped_count < sizeof r->skipped / sizeof r->skipped[0]) {
        memcpy(r->skipped[r->skipped_count++], word, sizeof word);
    }
    char shown[SCENE_SHOWN_SIZE];
    return scene_warn(r->warn, r->mem, r->file, r->line, col,
                      "'%s' skipped: rast reads newmtl, Ka, Kd, Ks, Ns and d of an MTL file (and "
                      "skips the others without a warning after the first)",
                      scene_shown(w, n, shown));
}

/* The numbers after the word into v (at most k, *got says how many); *ok
 * is false when the statement is a form rast does not read (a keyword
 * first: Ka spectral, d -halo). */
static rast_status mtl_numbers(mtl_reader *r, int k, double *v, int *got, bool *ok)
{
    const char *w;
    size_t n;
    int col;
    *ok = true;
    *got = 0;
    while (mtl_word(r, &w, &n, &col)) {
        size_t used = 0;
        scene_num res = scene_parse_double(w, n, &v[*got < k ? *got : k - 1], &used);
        if (res == SCENE_NUM_BAD && *got == 0) {
            *ok = false; /* a keyword form */
            return RAST_OK;
        }
        char shown[SCENE_SHOWN_SIZE];
        if (res != SCENE_NUM_OK || used != n) {
            return scene_fail(r->err, r->file, r->line, col, RAST_EPARSE,
                              "expected a finite number, found '%s'", scene_shown(w, n, shown));
        }
        if (*got == k) {
            return scene_fail(r->err, r->file, r->line, col, RAST_EPARSE,
                              "too many numbers for this MTL statement");
        }
        (*got)++;
    }
    return RAST_OK;
}

/* newmtl NAME: a new material; a name left out is the empty name, as
 * exporters sometimes write it. */
static rast_status mtl_new(mtl_reader *r, int col)
{
    const char *w = "";
    size_t n = 0;
    int c;
    if (!mtl_word(r, &w, &n, &c)) {
        w = "";
        n = 0;
    }
    scene_mtl_list *l = r->list;
    if (!scene_reserve(r->mem, (void **)&l->items, &l->cap, l->count + 1, sizeof *l->items)) {
        return scene_fail_nomem(r->err, r->file, r->line, col);
    }
    scene_mtl *m = &l->items[l->count];
    m->name = scene_strndup(r->mem, w, n);
    if (m->name == NULL) {
        return scene_fail_nomem(r->err, r->file, r->line, col);
    }
    m->m = rast_material_default();
    l->count++;
    return RAST_OK;
}

static double clamp01(double v)
{
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* Ka, Kd, Ks, Ns or d: into the latest material. */
static rast_status mtl_value(mtl_reader *r, const char *w, size_t n, int col)
{
    bool color = w[0] == 'K';
    double v[3] = {0, 0, 0};
    bool ok = false;
    int got = 0;
    rast_status s = mtl_numbers(r, color ? 3 : 1, v, &got, &ok);
    if (s == RAST_OK && ok && !(got == 1 || (color && got == 3))) {
        return scene_fail(r->err, r->file, r->line, col, RAST_EPARSE,
                          color ? "'%.*s' takes R G B, or one number for all three"
                                : "'%.*s' takes one number",
                          (int)n, w);
    }
    if (color && got == 1) {
        v[1] = v[2] = v[0]; /* MTL: g and b default to r */
    }
    if (s != RAST_OK || !ok) {
        return (s == RAST_OK && !mtl_skip(r, w, n, col))
                   ? scene_fail_nomem(r->err, r->file, r->line, col)
                   : s;
    }
    if (r->list->count == 0) {
        return scene_fail(r->err, r->file, r->line, col, RAST_EPARSE,
                          "a material's statements come after its 'newmtl NAME'");
    }
    rast_material *m = &r->list->items[r->list->count - 1].m;
    rast_color c = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), 1.0};
    if (mtl_is(w, n, "Ka")) {
        m->ambient = c;
    } else if (mtl_is(w, n, "Kd")) {
        c.a = m->diffuse.a;
        m->diffuse = c;
    } else if (mtl_is(w, n, "Ks")) {
        m->specular = c;
    } else if (mtl_is(w, n, "Ns")) {
        m->shininess = fmin(fmax(v[0], 0), 128);
    } else {
        m->diffuse.a = clamp01(v[0]);
    }
    return RAST_OK;
}

static rast_status mtl_statement(mtl_reader *r)
{
    const char *w;
    size_t n;
    int col;
    if (!mtl_word(r, &w, &n, &col)) {
        return RAST_OK;
    }
    if (mtl_is(w, n, "newmtl")) {
        return mtl_new(r, col);
    }
    static const char *const values[] = {"Ka", "Kd", "Ks", "Ns", "d"};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        if (mtl_is(w, n, values[i])) {
            return mtl_value(r, w, n, col);
        }
    }
    return mtl_skip(r, w, n, col) ? RAST_OK : scene_fail_nomem(r->err, r->file, r->line, col);
}

static rast_status mtl_parse(mtl_reader *r, const char *text, size_t len)
{
    scene_lines lines;
    scene_lines_init(&lines, text, len, r->file, r->err);
    for (;;) {
        bool got = false;
        rast_status s = scene_lines_next(&lines, &r->s, &r->n, &r->line, &got);
        if (s != RAST_OK || !got) {
            return s;
        }
        r->at = 0;
        s = mtl_statement(r);
        if (s != RAST_OK) {
            return s;
        }
    }
}

rast_status scene_mtl_read(scene_mtl_list *list, const char *path, const scene_file *obj, int line,
                           int col, scene_mem *mem, scene_warnings *warn, rast_error *err)
{
    char *full = scene_path_join(mem, obj->name, path);
    if (full == NULL) {
        return scene_fail_nomem(err, obj, line, col);
    }
    scene_text text = {0};
    char why[256] = "";
    rast_status s = scene_read_file(mem, full, false, &text, why, sizeof why);
    if (s == RAST_ENOMEM) {
        free(full);
        return scene_fail_nomem(err, obj, line, col);
    }
    if (s != RAST_OK) {
        char shown[SCENE_SHOWN_PATH_SIZE];
        bool kept = scene_warn(warn, mem, obj, line, col,
                               "cannot read MTL file '%s': %s (its materials are not used)",
                               scene_shown_path(full, shown), why);
        free(full);
        return kept ? RAST_OK : scene_fail_nomem(err, obj, line, col);
    }
    scene_file file = {full, text.id, obj, line, col};
    mtl_reader r;
    memset(&r, 0, sizeof r);
    r.list = list;
    r.file = &file;
    r.mem = mem;
    r.warn = warn;
    r.err = err;
    s = mtl_parse(&r, text.data, text.len);
    free(text.data);
    if (s == RAST_OK && !scene_reserve(mem, (void **)&list->inputs, &list->input_cap,
                                       list->input_count + 1, sizeof *list->inputs)) {
        s = scene_fail_nomem(err, obj, line, col);
    }
    if (s == RAST_OK) {
        list->inputs[list->input_count++] = (scene_mtl_input){full, text.id};
        return RAST_OK;
    }
    free(full);
    return s;
}

const scene_mtl *scene_mtl_find(const scene_mtl_list *list, const char *name, size_t n)
{
    for (size_t i = list->count; i-- > 0;) {
        if (strlen(list->items[i].name) == n && memcmp(list->items[i].name, name, n) == 0) {
            return &list->items[i];
        }
    }
    return NULL;
}

void scene_mtl_free(scene_mtl_list *list)
{
    for (size_t i = 0; i < list->count; i++) {
        free(list->items[i].name);
    }
    for (size_t i = 0; i < list->input_count; i++) {
        free(list->inputs[i].path);
    }
    free(list->items);
    free(list->inputs);
    memset(list, 0, sizeof *list);
}
