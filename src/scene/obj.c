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

/* A part being read: one kind of primitive drawn with one material. */
typedef struct obj_part {
    scene_obj_part p;
    size_t mtl; /* its material, in mtls (SIZE_MAX: none) */
    size_t cap, vn_cap;
    size_t vn_given; /* corners that named a normal */
} obj_part;

typedef struct obj_reader {
    const scene_file *file;
    rast_error *err;
    scene_mem *mem;
    scene_warnings *warn;
    size_t max_vertices, max_indices;
    rast_vec3 *pos;
    rast_color *col;
    size_t nv, pos_cap, col_cap, colored;
    obj_part *parts; /* in the order first drawn */
    size_t part_count, part_cap;
    size_t open[3];  /* by rast_primitive: the part drawn now (SIZE_MAX: to find) */
    size_t ni;       /* indices of all parts */
    size_t nvt, nvn; /* texture coordinates and normals seen */
    rast_vec3 *vn;   /* the normals */
    size_t vn_cap;
    scene_mtl_list mtls; /* every material of the files `mtllib` named */
    size_t current;      /* what `usemtl` picked, in mtls (SIZE_MAX: none) */
    uint32_t *corner;    /* the face being read: its vertices */
    size_t corner_cap;
    size_t *corner_vn; /* and their normals (SIZE_MAX: none) */
    size_t corner_vn_cap;
    uint32_t *tri; /* and its triangles, as corner numbers */
    size_t tri_cap;
    scene_tri_work work;
    uint32_t warned; /* the skipped statements already warned of, a bit each */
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

/* The part that primitives of this kind go to under the current material:
 * the one they went to before, or a new one. NULL when out of memory. */
static obj_part *obj_open(obj_reader *r, rast_primitive kind)
{
    if (r->open[kind] == SIZE_MAX) {
        for (size_t i = 0; i < r->part_count && r->open[kind] == SIZE_MAX; i++) {
            if (r->parts[i].p.primitive == kind && r->parts[i].mtl == r->current) {
                r->open[kind] = i;
            }
        }
    }
    if (r->open[kind] == SIZE_MAX) {
        if (!scene_reserve(r->mem, (void **)&r->parts, &r->part_cap, r->part_count + 1,
                           sizeof *r->parts)) {
            return NULL;
        }
        r->parts[r->part_count] = (obj_part){.p.primitive = kind, .mtl = r->current};
        r->open[kind] = r->part_count++;
    }
    return &r->parts[r->open[kind]];
}

static rast_status obj_push(obj_reader *r, rast_primitive kind, uint32_t i, const obj_token *at)
{
    rast_status s = obj_room(r, 1, at);
    obj_part *part = (s == RAST_OK) ? obj_open(r, kind) : NULL;
    if (s == RAST_OK &&
        (part == NULL || !scene_reserve(r->mem, (void **)&part->p.indices, &part->cap,
                                        part->p.index_count + 1, sizeof *part->p.indices))) {
        s = obj_nomem(r, at);
    }
    if (s == RAST_OK) {
        part->p.indices[part->p.index_count++] = i;
        r->ni++;
    }
    return s;
}

/* The normal of the triangle index just pushed: normal vn of the file, or
 * none (SIZE_MAX). */
static rast_status obj_push_normal(obj_reader *r, size_t vn, const obj_token *at)
{
    obj_part *part = &r->parts[r->open[RAST_TRIANGLES]];
    size_t n = part->p.index_count;
    if (!scene_reserve(r->mem, (void **)&part->p.corner_normals, &part->vn_cap, n,
                       sizeof *part->p.corner_normals)) {
        return obj_nomem(r, at);
    }
    part->p.corner_normals[n - 1] = (vn == SIZE_MAX) ? rast_vec3_make(NAN, 0, 0) : r->vn[vn];
    part->vn_given += (vn != SIZE_MAX);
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

/* usemtl NAME: the material of the faces, lines and points that follow (a
 * name left out is the empty name, which `newmtl` may give too); they go to
 * the part of their kind with that material. */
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
    const scene_mtl *m = scene_mtl_find(&r->mtls, t.s, t.n);
    r->current = (m != NULL) ? (size_t)(m - r->mtls.items) : SIZE_MAX;
    for (int k = 0; k < 3; k++) {
        r->open[k] = SIZE_MAX;
    }
    char shown[SCENE_SHOWN_SIZE];
    if (m == NULL && !scene_warn(r->warn, r->mem, r->file, t.line, t.col,
                                 "material '%s' is in no MTL file read: what follows it keeps the "
                                 "object's own colours and material",
                                 scene_shown(t.s, t.n, shown))) {
        return obj_nomem(r, &t);
    }
    return RAST_OK;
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
        return obj_face(r, t);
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

/* The parts in their order: by kind (faces, lines, points), each kind's in
 * the order first drawn; each takes its material and gives up its normals
 * when no corner named one. */
static rast_status obj_parts(obj_reader *r, scene_obj *out)
{
    out->parts = scene_alloc_array(r->mem, r->part_count, sizeof *out->parts);
    if (out->parts == NULL) {
        obj_token start = {r->text, 0, 1, 1};
        return obj_nomem(r, &start);
    }
    for (int k = 0; k < 3; k++) {
        for (size_t i = 0; i < r->part_count; i++) {
            obj_part *part = &r->parts[i];
            if (part->p.primitive != (rast_primitive)k) {
                continue;
            }
            obj_shrink((void **)&part->p.indices, part->p.index_count * sizeof *part->p.indices);
            if (part->vn_given == 0) {
                free(part->p.corner_normals);
                part->p.corner_normals = NULL;
            }
            if (part->mtl != SIZE_MAX) {
                part->p.has_material = true;
                part->p.material = r->mtls.items[part->mtl].m;
            }
            out->parts[out->part_count++] = part->p;
            part->p = (scene_obj_part){0};
        }
    }
    return RAST_OK;
}

/* Colours are the file's when every vertex has one, else all white. */
static rast_status obj_finish(obj_reader *r, scene_obj *out)
{
    if (r->part_count == 0) {
        return scene_fail(r->err, r->file, 1, 1, RAST_EPARSE,
                          "the OBJ file draws nothing: it has no faces ('f'), lines ('l') or "
                          "points ('p')");
    }
    out->has_colors = (r->colored == r->nv);
    for (size_t i = 0; !out->has_colors && r->colored > 0 && i < r->nv; i++) {
        r->col[i] = (rast_color){1, 1, 1, 1};
    }
    rast_status s = obj_parts(r, out);
    if (s == RAST_OK) {
        obj_shrink((void **)&r->pos, r->nv * sizeof *r->pos);
        obj_shrink((void **)&r->col, r->nv * sizeof *r->col);
        out->positions = r->pos;
        out->colors = r->col;
        out->vertex_count = r->nv;
        r->pos = NULL;
        r->col = NULL;
        out->mtls = r->mtls;
        r->mtls = (scene_mtl_list){0};
    }
    return s;
}

void scene_obj_free(scene_obj *obj)
{
    free(obj->positions);
    free(obj->colors);
    for (size_t i = 0; i < obj->part_count; i++) {
        free(obj->parts[i].indices);
        free(obj->parts[i].corner_normals);
    }
    free(obj->parts);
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
    r.current = SIZE_MAX;
    for (int k = 0; k < 3; k++) {
        r.open[k] = SIZE_MAX;
    }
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
    for (size_t i = 0; i < r.part_count; i++) {
        free(r.parts[i].p.indices);
        free(r.parts[i].p.corner_normals);
    }
    free(r.parts);
    scene_mtl_free(&r.mtls);
    free(r.corner);
    free(r.corner_vn);
    free(r.vn);
    free(r.tri);
    scene_tri_work_free(&r.work);
    return s;
}
