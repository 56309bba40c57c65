/* Wavefront OBJ files (scene/obj.h). */
#include "scene/obj.h"

#include "scene/lexer.h"
#include "scene/mtl.h"
#include "scene/numbers.h"
#include "scene/shown.h"
#include "scene/triangulate.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The indices of one kind of primitive. */
typedef struct obj_list {
    uint32_t *idx;
    size_t n, cap;
} obj_list;

typedef struct obj_reader {
    const scene_file *file;
    rast_error *err;
    scene_mem *mem;
    scene_warnings *warn;
    size_t max_vertices, max_indices;
    rast_vec3 *pos;
    rast_color *col;
    size_t nv, pos_cap, col_cap, colored;
    obj_list kind[3]; /* by rast_primitive */
    size_t ni;        /* indices of all kinds */
    size_t nvt, nvn;  /* texture coordinates and normals seen */
    rast_vec3 *vn;    /* the normals */
    size_t vn_cap;
    /* For each index of the faces' triangles, its corner's normal (x NaN:
     * none given), and how many corners gave one. */
    rast_vec3 *tri_vn;
    size_t tri_vn_cap, tri_vn_given;
    uint32_t *corner; /* the face being read: its vertices */
    size_t corner_cap;
    size_t *corner_vn; /* and their normals (SIZE_MAX: none) */
    size_t corner_vn_cap;
    uint32_t *tri; /* and its triangles, as corner numbers */
    size_t tri_cap;
    scene_tri_work work;
    uint32_t warned;          /* the skipped statements already warned of, a bit each */
    scene_mtl_list mtls;      /* every material of the files `mtllib` named */
    const scene_mtl *current; /* what `usemtl` picked (NULL: none) */
    const scene_mtl *used;    /* the first a face was drawn with */
    bool warned_materials;    /* that faces use more than one */
    /* The physical line being read, without a final backslash. */
    scene_lines lines;
    const char *text;
    size_t len, at;
    int line;
    bool continues; /* it ended in a backslash: the statement goes on */
} obj_reader;

typedef struct obj_token {
    const char *s;
    size_t n;
    int line, col;
} obj_token;

/* ---- lines and words ---- */

/* A line whose last character, blanks after it aside, is a backslash
 * outside a comment goes on in the next: *len then stops before it. */
static bool obj_continues(const char *s, size_t *len)
{
    size_t n = *len;
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t')) {
        n--;
    }
    if (n == 0 || s[n - 1] != '\\' || memchr(s, '#', n) != NULL) {
        return false;
    }
    *len = n - 1;
    return true;
}

static rast_status obj_read_line(obj_reader *r, bool *got)
{
    rast_status s = scene_lines_next(&r->lines, &r->text, &r->len, &r->line, got);
    r->at = 0;
    r->continues = (s == RAST_OK && *got) ? obj_continues(r->text, &r->len) : false;
    return s;
}

/* The statement's next blank-separated word, across continued lines;
 * *got is false at its end (a line's end, or a comment). */
static rast_status obj_next(obj_reader *r, obj_token *t, bool *got)
{
    for (;;) {
        size_t i = r->at;
        while (i < r->len && (r->text[i] == ' ' || r->text[i] == '\t')) {
            i++;
        }
        if (i < r->len && r->text[i] != '#') {
            size_t j = i;
            while (j < r->len && r->text[j] != ' ' && r->text[j] != '\t' && r->text[j] != '#') {
                j++;
            }
            *t = (obj_token){r->text + i, j - i, r->line, (int)i + 1};
            r->at = j;
            *got = true;
            return RAST_OK;
        }
        r->at = r->len;
        *got = false;
        if (!r->continues) {
            return RAST_OK;
        }
        bool more = false;
        rast_status s = obj_read_line(r, &more);
        if (s != RAST_OK || !more) {
            return s;
        }
    }
}

/* Read the rest of a statement whose words do not matter. */
static rast_status obj_drain(obj_reader *r)
{
    obj_token t;
    bool got = true;
    rast_status s = RAST_OK;
    while (s == RAST_OK && got) {
        s = obj_next(r, &t, &got);
    }
    return s;
}

static bool obj_is(const obj_token *t, const char *word)
{
    size_t n = strlen(word);
    return t->n == n && memcmp(t->s, word, n) == 0;
}

/* ---- errors ---- */

/* "before 'token' after", at the token. */
static rast_status obj_fail(obj_reader *r, const obj_token *t, rast_status st, const char *before,
                            const obj_token *quoted, const char *after)
{
    char shown[SCENE_SHOWN_SIZE];
    return scene_fail(r->err, r->file, t->line, t->col, st, "%s'%s'%s", before,
                      scene_shown(quoted->s, quoted->n, shown), after);
}

static rast_status obj_nomem(obj_reader *r, const obj_token *t)
{
    return scene_fail_nomem(r->err, r->file, t->line, t->col);
}

static rast_status obj_number(obj_reader *r, const obj_token *t, double *out)
{
    size_t used = 0;
    scene_num res = scene_parse_double(t->s, t->n, out, &used);
    if (res == SCENE_NUM_RANGE) {
        return obj_fail(r, t, RAST_EINVAL, "number ", t,
                        " is out of range (too large for a double)");
    }
    if (res != SCENE_NUM_OK || used != t->n) {
        return obj_fail(r, t, RAST_EPARSE, "expected a finite number, found ", t, "");
    }
    return RAST_OK;
}

/* ---- vertices ---- */

/* v X Y Z [W] | v X Y Z R G B */
static rast_status obj_vertex(obj_reader *r, const obj_token *v)
{
    double c[8];
    size_t n = 0;
    obj_token t;
    bool got;
    rast_status s;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        if (n == 7) {
            return scene_fail(r->err, r->file, t.line, t.col, RAST_EPARSE,
                              "too many numbers for a vertex");
        }
        s = obj_number(r, &t, &c[n++]);
        if (s != RAST_OK) {
            return s;
        }
    }
    if (s != RAST_OK) {
        return s;
    }
    if (n != 3 && n != 4 && n != 6) {
        return scene_fail(r->err, r->file, v->line, v->col, RAST_EPARSE,
                          "a vertex is 'v X Y Z [W]' or 'v X Y Z R G B', this one has %zu numbers",
                          n);
    }
    if (r->nv >= r->max_vertices) {
        return scene_fail(r->err, r->file, v->line, v->col, RAST_ELIMIT,
                          "the scene would have more than %d vertices", RAST_SCENE_MAX_VERTICES);
    }
    if (!scene_reserve(r->mem, (void **)&r->pos, &r->pos_cap, r->nv + 1, sizeof *r->pos) ||
        !scene_reserve(r->mem, (void **)&r->col, &r->col_cap, r->nv + 1, sizeof *r->col)) {
        return obj_nomem(r, v);
    }
    rast_color color = {1, 1, 1, 1};
    if (n == 6) {
        for (int k = 3; k < 6; k++) {
            if (c[k] < 0 || c[k] > 1) {
                return scene_fail(r->err, r->file, v->line, v->col, RAST_EINVAL,
                                  "vertex colour components lie between 0 and 1, found %g", c[k]);
            }
        }
        color = (rast_color){c[3], c[4], c[5], 1};
        r->colored++;
    }
    r->pos[r->nv] = rast_vec3_make(c[0], c[1], c[2]);
    r->col[r->nv] = color;
    r->nv++;
    return RAST_OK;
}

/* vn X Y Z: a normal, of any length (the pipeline normalises). */
static rast_status obj_normal(obj_reader *r, const obj_token *vn)
{
    double c[3];
    size_t n = 0;
    obj_token t;
    bool got;
    rast_status s;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        if (n == 3) {
            return scene_fail(r->err, r->file, t.line, t.col, RAST_EPARSE,
                              "a normal is 'vn X Y Z': too many numbers");
        }
        s = obj_number(r, &t, &c[n++]);
        if (s != RAST_OK) {
            return s;
        }
    }
    if (s == RAST_OK && n != 3) {
        return scene_fail(r->err, r->file, vn->line, vn->col, RAST_EPARSE,
                          "a normal is 'vn X Y Z', this one has %zu numbers", n);
    }
    if (s == RAST_OK &&
        !scene_reserve(r->mem, (void **)&r->vn, &r->vn_cap, r->nvn + 1, sizeof *r->vn)) {
        return obj_nomem(r, vn);
    }
    if (s == RAST_OK) {
        r->vn[r->nvn++] = rast_vec3_make(c[0], c[1], c[2]);
    }
    return s;
}

/* ---- corners ---- */

static rast_status obj_malformed(obj_reader *r, const obj_token *t, const char *noun)
{
    char shown[SCENE_SHOWN_SIZE];
    return scene_fail(r->err, r->file, t->line, t->col, RAST_EPARSE,
                      "malformed %s '%s' (forms: v, v/vt, v//vn, v/vt/vn)", noun,
                      scene_shown(t->s, t->n, shown));
}

/* One index of a corner: 1-based, or negative counting back from the
 * latest; it must name one of the `have` elements written so far. */
static rast_status obj_index(obj_reader *r, const obj_token *corner, const char *noun,
                             const char *s, size_t n, size_t have, const char *what, size_t *out)
{
    long v = 0;
    scene_num res = scene_parse_long(s, n, 100000000L, &v);
    if (res == SCENE_NUM_BAD) {
        return obj_malformed(r, corner, noun);
    }
    char shown[SCENE_SHOWN_SIZE];
    if (res == SCENE_NUM_OK && v == 0) {
        return scene_fail(r->err, r->file, corner->line, corner->col, RAST_EPARSE,
                          "%sindex 0 in '%s' (OBJ indices start at 1)", what,
                          scene_shown(corner->s, corner->n, shown));
    }
    long count = (long)have;
    long i = (v > 0) ? v - 1 : count + v;
    if (res == SCENE_NUM_RANGE || i < 0 || i >= count) {
        return scene_fail(r->err, r->file, corner->line, corner->col, RAST_EPARSE,
                          "%sindex %s is out of range (%zu defined so far)", what,
                          scene_shown(s, n, shown), have);
    }
    *out = (size_t)i;
    return RAST_OK;
}

/* v, v/vt, v//vn or v/vt/vn (a face corner, a line or a point vertex, as
 * noun says): the vertex index and the normal's (SIZE_MAX: none), the
 * texture coordinate's checked. */
static rast_status obj_corner(obj_reader *r, const obj_token *t, const char *noun, uint32_t *vertex,
                              size_t *normal)
{
    const char *field[3] = {t->s, NULL, NULL};
    size_t len[3] = {t->n, 0, 0};
    int fields = 1;
    for (size_t i = 0; i < t->n; i++) {
        if (t->s[i] == '/') {
            if (fields == 3) {
                return obj_malformed(r, t, noun);
            }
            len[fields - 1] = (size_t)(t->s + i - field[fields - 1]);
            field[fields] = t->s + i + 1;
            len[fields] = t->n - i - 1;
            fields++;
        }
    }
    bool empty_vt_ok = (fields == 3); /* v//vn */
    if (len[0] == 0 || (fields >= 2 && len[1] == 0 && !empty_vt_ok) ||
        (fields == 3 && len[2] == 0)) {
        return obj_malformed(r, t, noun);
    }
    size_t v = 0, unused = 0, vn = SIZE_MAX;
    rast_status s = obj_index(r, t, noun, field[0], len[0], r->nv, "vertex ", &v);
    if (s == RAST_OK && fields >= 2 && len[1] > 0) {
        s = obj_index(r, t, noun, field[1], len[1], r->nvt, "texture coordinate ", &unused);
    }
    if (s == RAST_OK && fields == 3) {
        s = obj_index(r, t, noun, field[2], len[2], r->nvn, "normal ", &vn);
    }
    *vertex = (uint32_t)v;
    *normal = vn;
    return s;
}

/* Room for `more` indices of any kind, within the limit. */
static rast_status obj_room(obj_reader *r, size_t more, const obj_token *at)
{
    if (more > r->max_indices - r->ni) {
        return scene_fail(r->err, r->file, at->line, at->col, RAST_ELIMIT,
                          "the scene would have more than %d indices", RAST_SCENE_MAX_INDICES);
    }
    return RAST_OK;
}

static rast_status obj_push(obj_reader *r, rast_primitive kind, uint32_t i, const obj_token *at)
{
    obj_list *l = &r->kind[kind];
    rast_status s = obj_room(r, 1, at);
    if (s == RAST_OK &&
        !scene_reserve(r->mem, (void **)&l->idx, &l->cap, l->n + 1, sizeof *l->idx)) {
        s = obj_nomem(r, at);
    }
    if (s == RAST_OK) {
        l->idx[l->n++] = i;
        r->ni++;
    }
    return s;
}

/* The normal of the triangle index just pushed: normal vn of the file, or
 * none (SIZE_MAX). */
static rast_status obj_push_normal(obj_reader *r, size_t vn, const obj_token *at)
{
    size_t n = r->kind[RAST_TRIANGLES].n;
    if (!scene_reserve(r->mem, (void **)&r->tri_vn, &r->tri_vn_cap, n, sizeof *r->tri_vn)) {
        return obj_nomem(r, at);
    }
    r->tri_vn[n - 1] = (vn == SIZE_MAX) ? rast_vec3_make(NAN, 0, 0) : r->vn[vn];
    r->tri_vn_given += (vn != SIZE_MAX);
    return RAST_OK;
}

/* ---- faces, lines, points ---- */

/* The corners of a face into r->corner; *n says how many. */
static rast_status obj_face_corners(obj_reader *r, size_t *n)
{
    obj_token t;
    bool got;
    rast_status s;
    *n = 0;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        uint32_t v = 0;
        size_t vn = SIZE_MAX;
        s = obj_corner(r, &t, "face corner", &v, &vn);
        if (s == RAST_OK && (!scene_reserve(r->mem, (void **)&r->corner, &r->corner_cap, *n + 1,
                                            sizeof *r->corner) ||
                             !scene_reserve(r->mem, (void **)&r->corner_vn, &r->corner_vn_cap,
                                            *n + 1, sizeof *r->corner_vn))) {
            s = obj_nomem(r, &t);
        }
        if (s != RAST_OK) {
            return s;
        }
        r->corner_vn[*n] = vn;
        r->corner[(*n)++] = v;
    }
    return s;
}

/* f c0 c1 c2 ...: its triangles, as scene/triangulate.h cuts them. */
static rast_status obj_face(obj_reader *r, const obj_token *f)
{
    size_t n = 0, count = 0;
    rast_status s = obj_face_corners(r, &n);
    if (s != RAST_OK) {
        return s;
    }
    if (n < 3) {
        return scene_fail(r->err, r->file, f->line, f->col, RAST_EPARSE,
                          "a face needs at least 3 corners, this one has %zu", n);
    }
    if (!scene_reserve(r->mem, (void **)&r->tri, &r->tri_cap, 3 * (n - 2), sizeof *r->tri)) {
        return obj_nomem(r, f);
    }
    switch (scene_triangulate(&r->work, r->mem, r->pos, r->corner, n, r->tri, &count)) {
    case SCENE_TRI_OK:
        break;
    case SCENE_TRI_FLAT:
        return scene_fail(r->err, r->file, f->line, f->col, RAST_EPARSE,
                          "this face cannot be cut into triangles: it has no area (its corners "
                          "lie on one line, or its loops cancel out)");
    case SCENE_TRI_STUCK:
        return scene_fail(r->err, r->file, f->line, f->col, RAST_EPARSE,
                          "this face cannot be cut into triangles: its edges cross each other");
    case SCENE_TRI_NOMEM:
        return obj_nomem(r, f);
    }
    s = obj_room(r, 3 * count, f);
    for (size_t k = 0; s == RAST_OK && k < 3 * count; k++) {
        s = obj_push(r, RAST_TRIANGLES, r->corner[r->tri[k]], f);
        if (s == RAST_OK) {
            s = obj_push_normal(r, r->corner_vn[r->tri[k]], f);
        }
    }
    return s;
}

/* l v1 v2 ...: a line from each vertex to the next. */
static rast_status obj_polyline(obj_reader *r, const obj_token *l)
{
    obj_token t;
    bool got;
    size_t n = 0;
    uint32_t prev = 0;
    rast_status s;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        uint32_t v = 0;
        size_t vn = 0;
        s = obj_corner(r, &t, "line vertex", &v, &vn);
        if (s == RAST_OK && n > 0) {
            s = obj_push(r, RAST_LINES, prev, &t);
        }
        if (s == RAST_OK && n > 0) {
            s = obj_push(r, RAST_LINES, v, &t);
        }
        if (s != RAST_OK) {
            return s;
        }
        prev = v;
        n++;
    }
    if (s == RAST_OK && n < 2) {
        return scene_fail(r->err, r->file, l->line, l->col, RAST_EPARSE,
                          "a line needs at least 2 vertices, this one has %zu", n);
    }
    return s;
}

/* p v1 v2 ...: a point at each vertex. */
static rast_status obj_points(obj_reader *r, const obj_token *p)
{
    obj_token t;
    bool got;
    size_t n = 0;
    rast_status s;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        uint32_t v = 0;
        size_t vn = 0;
        s = obj_corner(r, &t, "point vertex", &v, &vn);
        if (s == RAST_OK) {
            s = obj_push(r, RAST_POINTS, v, &t);
        }
        if (s != RAST_OK) {
            return s;
        }
        n++;
    }
    if (s == RAST_OK && n == 0) {
        return scene_fail(r->err, r->file, p->line, p->col, RAST_EPARSE,
                          "a 'p' statement needs at least 1 vertex");
    }
    return s;
}

/* ---- materials ---- */

/* mtllib FILE...: read each MTL file (a missing one is a warning). */
static rast_status obj_mtllib(obj_reader *r, const obj_token *at)
{
    obj_token t;
    bool got;
    rast_status s;
    size_t n = 0;
    while ((s = obj_next(r, &t, &got)) == RAST_OK && got) {
        char *name = scene_strndup(r->mem, t.s, t.n);
        if (name == NULL) {
            return obj_nomem(r, &t);
        }
        s = scene_mtl_read(&r->mtls, name, r->file, t.line, t.col, r->mem, r->warn, r->err);
        free(name);
        if (s != RAST_OK) {
            return s;
        }
        n++;
    }
    if (s == RAST_OK && n == 0) {
        return scene_fail(r->err, r->file, at->line, at->col, RAST_EPARSE,
                          "'mtllib' needs the name of an MTL file");
    }
    return s;
}

/* usemtl NAME: the material of the faces that follow (a name left out is
 * the empty name, which `newmtl` may give too). */
static rast_status obj_usemtl(obj_reader *r, const obj_token *at)
{
    obj_token t = *at;
    bool got;
    rast_status s = obj_next(r, &t, &got);
    if (s != RAST_OK) {
        return s;
    }
    if (!got) {
        t.s = "";
        t.n = 0;
    }
    r->current = scene_mtl_find(&r->mtls, t.s, t.n);
    char shown[SCENE_SHOWN_SIZE];
    if (r->current == NULL &&
        !scene_warn(r->warn, r->mem, r->file, t.line, t.col,
                    "material '%s' is in no MTL file read: the faces after it keep the "
                    "object's colours",
                    scene_shown(t.s, t.n, shown))) {
        return obj_nomem(r, &t);
    }
    return RAST_OK;
}

/* A face drawn with the current material: the object takes the first; a
 * second is a warning, once. */
static rast_status obj_face_material(obj_reader *r, const obj_token *f)
{
    if (r->current == NULL || r->current == r->used) {
        return RAST_OK;
    }
    if (r->used == NULL) {
        r->used = r->current;
        return RAST_OK;
    }
    if (r->warned_materials) {
        return RAST_OK;
    }
    r->warned_materials = true;
    return scene_warn(r->warn, r->mem, r->file, f->line, f->col,
                      "these faces use material '%s' but rast gives an OBJ object one material: "
                      "all its faces use the first, '%s'",
                      r->current->name, r->used->name)
               ? RAST_OK
               : obj_nomem(r, f);
}

/* ---- statements ---- */

/* Statements rast skips, with a warning the first time each is met in a
 * file: display and render attributes, and free-form geometry. */
static const struct obj_skipped {
    const char *word;
    bool free_form;
} obj_skipped[] = {
    {"usemap", false},   {"maplib", false},   {"lod", false},        {"bevel", false},
    {"c_interp", false}, {"d_interp", false}, {"shadow_obj", false}, {"trace_obj", false},
    {"ctech", false},    {"stech", false},    {"vp", true},          {"cstype", true},
    {"deg", true},       {"bmat", true},      {"step", true},        {"curv", true},
    {"curv2", true},     {"surf", true},      {"parm", true},        {"trim", true},
    {"hole", true},      {"scrv", true},      {"sp", true},          {"end", true},
    {"con", true},       {"mg", true},
};

/* The statement t skipped, or false when it is none rast skips. */
static bool obj_skip(obj_reader *r, const obj_token *t, rast_status *s)
{
    for (size_t i = 0; i < sizeof obj_skipped / sizeof obj_skipped[0]; i++) {
        const struct obj_skipped *k = &obj_skipped[i];
        if (!obj_is(t, k->word)) {
            continue;
        }
        *s = RAST_OK;
        if ((r->warned & (1u << i)) == 0) {
            r->warned |= 1u << i;
            if (!scene_warn(r->warn, r->mem, r->file, t->line, t->col,
                            "'%s' skipped: rast does not %s (later '%s' lines of this file are "
                            "skipped without a warning)",
                            k->word,
                            k->free_form ? "draw free-form curves and surfaces"
                                         : "use display and render attributes",
                            k->word)) {
                *s = obj_nomem(r, t);
            }
        }
        return true;
    }
    return false;
}

static rast_status obj_statement(obj_reader *r, const obj_token *t)
{
    static const char *const ignored[] = {"o", "g", "s"};
    if (obj_is(t, "v")) {
        return obj_vertex(r, t);
    }
    if (obj_is(t, "f")) {
        rast_status s = obj_face(r, t);
        return s == RAST_OK ? obj_face_material(r, t) : s;
    }
    if (obj_is(t, "mtllib")) {
        return obj_mtllib(r, t);
    }
    if (obj_is(t, "usemtl")) {
        return obj_usemtl(r, t);
    }
    if (obj_is(t, "l")) {
        return obj_polyline(r, t);
    }
    if (obj_is(t, "p")) {
        return obj_points(r, t);
    }
    if (obj_is(t, "vn")) {
        return obj_normal(r, t);
    }
    if (obj_is(t, "vt")) {
        r->nvt++;
        return RAST_OK;
    }
    for (size_t i = 0; i < sizeof ignored / sizeof ignored[0]; i++) {
        if (obj_is(t, ignored[i])) {
            return RAST_OK;
        }
    }
    rast_status s = RAST_OK;
    if (obj_skip(r, t, &s)) {
        return s;
    }
    return obj_fail(
        r, t, RAST_EPARSE, "unsupported OBJ statement ", t,
        " (rast draws v, f, l and p, reads vn, mtllib and usemtl, ignores vt, o, g and s, and "
        "skips display and free-form statements with a warning)");
}

/* ---- the meshes ---- */

/* The array at *p cut down to `bytes`; where that fails it stays as it is. */
static void obj_shrink(void **p, size_t bytes)
{
    void *q = realloc(*p, bytes);
    if (q != NULL) {
        *p = q;
    }
}

static void *obj_copy(scene_mem *mem, const void *from, size_t count, size_t size)
{
    void *to = scene_alloc_array(mem, count, size);
    if (to != NULL) {
        memcpy(to, from, count * size);
    }
    return to;
}

/* Each kind the file draws becomes a mesh: the first takes the reader's
 * vertex arrays, the others copies. */
static rast_status obj_parts(obj_reader *r, scene_obj *out)
{
    obj_token start = {r->text, 0, 1, 1};
    int first = -1;
    for (int k = 0; k < 3; k++) {
        obj_list *l = &r->kind[k];
        if (l->n == 0) {
            continue;
        }
        rast_mesh *m = &out->part[k];
        m->primitive = (rast_primitive)k;
        m->vertex_count = r->nv;
        if (first >= 0) {
            m->positions = obj_copy(r->mem, r->pos, r->nv, sizeof *r->pos);
            m->colors = obj_copy(r->mem, r->col, r->nv, sizeof *r->col);
            if (m->positions == NULL || m->colors == NULL) {
                return obj_nomem(r, &start);
            }
        } else {
            first = k;
        }
        obj_shrink((void **)&l->idx, l->n * sizeof *l->idx);
        m->indices = l->idx;
        m->index_count = l->n;
        *l = (obj_list){0};
    }
    obj_shrink((void **)&r->pos, r->nv * sizeof *r->pos);
    obj_shrink((void **)&r->col, r->nv * sizeof *r->col);
    out->part[first].positions = r->pos;
    out->part[first].colors = r->col;
    r->pos = NULL;
    r->col = NULL;
    if (r->tri_vn_given > 0) {
        out->corner_normals = r->tri_vn;
        r->tri_vn = NULL;
    }
    return RAST_OK;
}

/* Colours are the file's when every vertex has one, else all white. */
static rast_status obj_finish(obj_reader *r, scene_obj *out)
{
    size_t kinds = (r->kind[0].n > 0) + (r->kind[1].n > 0) + (r->kind[2].n > 0);
    if (kinds == 0) {
        return scene_fail(r->err, r->file, 1, 1, RAST_EPARSE,
                          "the OBJ file draws nothing: it has no faces ('f'), lines ('l') or "
                          "points ('p')");
    }
    if (r->nv > r->max_vertices / kinds) {
        return scene_fail(r->err, r->file, 1, 1, RAST_ELIMIT,
                          "with a copy of its %zu vertices for each kind it draws (faces, lines, "
                          "points), the OBJ file would give the scene more than %d vertices",
                          r->nv, RAST_SCENE_MAX_VERTICES);
    }
    out->has_colors = (r->colored == r->nv);
    if (r->used != NULL) {
        out->has_material = true;
        out->material = r->used->m;
    }
    out->mtls = r->mtls;
    r->mtls = (scene_mtl_list){0};
    for (size_t i = 0; !out->has_colors && r->colored > 0 && i < r->nv; i++) {
        r->col[i] = (rast_color){1, 1, 1, 1};
    }
    return obj_parts(r, out);
}

void scene_obj_free(scene_obj *obj)
{
    for (int k = 0; k < 3; k++) {
        free(obj->part[k].positions);
        free(obj->part[k].colors);
        free(obj->part[k].indices);
    }
    free(obj->corner_normals);
    scene_mtl_free(&obj->mtls);
    memset(obj, 0, sizeof *obj);
}

static rast_status obj_read(obj_reader *r)
{
    for (;;) {
        bool got = false;
        obj_token t;
        rast_status s = obj_read_line(r, &got);
        if (s != RAST_OK || !got) {
            return s;
        }
        s = obj_next(r, &t, &got);
        if (s == RAST_OK && got) {
            s = obj_statement(r, &t);
        }
        if (s == RAST_OK) {
            s = obj_drain(r);
        }
        if (s != RAST_OK) {
            return s;
        }
    }
}

rast_status scene_obj_parse(const char *text, size_t len, const scene_file *file,
                            size_t max_vertices, size_t max_indices, scene_mem *mem,
                            scene_warnings *warn, rast_error *err, scene_obj *out)
{
    obj_reader r;
    memset(&r, 0, sizeof r);
    memset(out, 0, sizeof *out);
    r.file = file;
    r.err = err;
    r.mem = mem;
    r.warn = warn;
    r.max_vertices = max_vertices;
    r.max_indices = max_indices;
    scene_lines_init(&r.lines, text, len, file, err);
    rast_status s = obj_read(&r);
    if (s == RAST_OK) {
        s = obj_finish(&r, out);
    }
    if (s != RAST_OK) {
        scene_obj_free(out);
    }
    free(r.pos);
    free(r.col);
    for (int k = 0; k < 3; k++) {
        free(r.kind[k].idx);
    }
    scene_mtl_free(&r.mtls);
    free(r.corner);
    free(r.corner_vn);
    free(r.vn);
    free(r.tri_vn);
    free(r.tri);
    scene_tri_work_free(&r.work);
    return s;
}
