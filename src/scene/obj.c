/* Wavefront OBJ meshes (scene/obj.h). */
#include "scene/obj.h"

#include "scene/lexer.h"
#include "scene/numbers.h"

#include <stdlib.h>
#include <string.h>

typedef struct obj_reader {
    const scene_file *file;
    rast_error *err;
    scene_mem *mem;
    size_t max_vertices, max_indices;
    rast_vec3 *pos;
    rast_color *col;
    size_t nv, pos_cap, col_cap, colored;
    uint32_t *idx;
    size_t ni, idx_cap;
    size_t nvt, nvn; /* texture coordinates and normals seen (ignored) */
    int line;
} obj_reader;

typedef struct obj_token {
    const char *s;
    size_t n;
    int col;
} obj_token;

/* The next blank-separated word of line[0..len) from *at; false at the end
 * of the line or at a comment. */
static bool obj_next(const char *line, size_t len, size_t *at, obj_token *t)
{
    size_t i = *at;
    while (i < len && (line[i] == ' ' || line[i] == '\t')) {
        i++;
    }
    if (i >= len || line[i] == '#') {
        *at = len;
        return false;
    }
    size_t j = i;
    while (j < len && line[j] != ' ' && line[j] != '\t' && line[j] != '#') {
        j++;
    }
    *t = (obj_token){line + i, j - i, (int)i + 1};
    *at = j;
    return true;
}

static bool obj_is(const obj_token *t, const char *word)
{
    size_t n = strlen(word);
    return t->n == n && memcmp(t->s, word, n) == 0;
}

/* "before 'token' after" at col. */
static rast_status obj_fail(obj_reader *r, int col, rast_status st, const char *before,
                            const obj_token *t, const char *after)
{
    int shown = (int)(t->n < 40 ? t->n : 40);
    return scene_fail(r->err, r->file, r->line, col, st, "%s'%.*s'%s", before, shown, t->s, after);
}

static rast_status obj_nomem(obj_reader *r, int col)
{
    return scene_fail_nomem(r->err, r->file, r->line, col);
}

static rast_status obj_number(obj_reader *r, const obj_token *t, double *out)
{
    size_t used = 0;
    scene_num res = scene_parse_double(t->s, t->n, out, &used);
    if (res == SCENE_NUM_RANGE) {
        return obj_fail(r, t->col, RAST_EINVAL, "number ", t,
                        " is out of range (too large for a double)");
    }
    if (res != SCENE_NUM_OK || used != t->n) {
        return obj_fail(r, t->col, RAST_EPARSE, "expected a finite number, found ", t, "");
    }
    return RAST_OK;
}

/* v X Y Z [W] | v X Y Z R G B */
static rast_status obj_vertex(obj_reader *r, const char *line, size_t len, size_t at,
                              const obj_token *v)
{
    double c[8];
    size_t n = 0;
    obj_token t;
    while (obj_next(line, len, &at, &t)) {
        if (n == 7) {
            return scene_fail(r->err, r->file, r->line, t.col, RAST_EPARSE,
                              "too many numbers for a vertex");
        }
        rast_status s = obj_number(r, &t, &c[n++]);
        if (s != RAST_OK) {
            return s;
        }
    }
    if (n != 3 && n != 4 && n != 6) {
        return scene_fail(r->err, r->file, r->line, v->col, RAST_EPARSE,
                          "a vertex is 'v X Y Z [W]' or 'v X Y Z R G B', this one has %zu numbers",
                          n);
    }
    if (r->nv >= r->max_vertices) {
        return scene_fail(r->err, r->file, r->line, v->col, RAST_ELIMIT,
                          "the scene would have more than %d vertices", RAST_SCENE_MAX_VERTICES);
    }
    if (!scene_reserve(r->mem, (void **)&r->pos, &r->pos_cap, r->nv + 1, sizeof *r->pos) ||
        !scene_reserve(r->mem, (void **)&r->col, &r->col_cap, r->nv + 1, sizeof *r->col)) {
        return obj_nomem(r, v->col);
    }
    rast_color color = {1, 1, 1, 1};
    if (n == 6) {
        for (int k = 3; k < 6; k++) {
            if (c[k] < 0 || c[k] > 1) {
                return scene_fail(r->err, r->file, r->line, v->col, RAST_EINVAL,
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

/* One index of a corner: 1-based, or negative counting back from the
 * latest; it must name one of the `have` elements written so far. */
static rast_status obj_index(obj_reader *r, const obj_token *corner, const char *s, size_t n,
                             size_t have, const char *what, size_t *out)
{
    long v = 0;
    scene_num res = scene_parse_long(s, n, 100000000L, &v);
    if (res == SCENE_NUM_BAD) {
        return obj_fail(r, corner->col, RAST_EPARSE, "malformed face corner ", corner,
                        " (forms: v, v/vt, v//vn, v/vt/vn)");
    }
    if (res == SCENE_NUM_OK && v == 0) {
        return scene_fail(r->err, r->file, r->line, corner->col, RAST_EPARSE,
                          "%s index 0 in '%.*s' (OBJ indices start at 1)", what,
                          (int)(corner->n < 40 ? corner->n : 40), corner->s);
    }
    long count = (long)have;
    long i = (v > 0) ? v - 1 : count + v;
    if (res == SCENE_NUM_RANGE || i < 0 || i >= count) {
        return scene_fail(r->err, r->file, r->line, corner->col, RAST_EPARSE,
                          "%s index %.*s is out of range (%zu defined so far)", what, (int)n, s,
                          have);
    }
    *out = (size_t)i;
    return RAST_OK;
}

/* v, v/vt, v//vn or v/vt/vn: the vertex index, the others checked. */
static rast_status obj_corner(obj_reader *r, const obj_token *t, uint32_t *vertex)
{
    const char *field[3] = {t->s, NULL, NULL};
    size_t len[3] = {t->n, 0, 0};
    int fields = 1;
    for (size_t i = 0; i < t->n; i++) {
        if (t->s[i] == '/') {
            if (fields == 3) {
                return obj_fail(r, t->col, RAST_EPARSE, "malformed face corner ", t,
                                " (forms: v, v/vt, v//vn, v/vt/vn)");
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
        return obj_fail(r, t->col, RAST_EPARSE, "malformed face corner ", t,
                        " (forms: v, v/vt, v//vn, v/vt/vn)");
    }
    size_t v = 0, unused = 0;
    rast_status s = obj_index(r, t, field[0], len[0], r->nv, "vertex", &v);
    if (s == RAST_OK && fields >= 2 && len[1] > 0) {
        s = obj_index(r, t, field[1], len[1], r->nvt, "texture coordinate", &unused);
    }
    if (s == RAST_OK && fields == 3) {
        s = obj_index(r, t, field[2], len[2], r->nvn, "normal", &unused);
    }
    *vertex = (uint32_t)v;
    return s;
}

static rast_status obj_push_index(obj_reader *r, uint32_t i, int col)
{
    if (r->ni >= r->max_indices) {
        return scene_fail(r->err, r->file, r->line, col, RAST_ELIMIT,
                          "the scene would have more than %d indices", RAST_SCENE_MAX_INDICES);
    }
    if (!scene_reserve(r->mem, (void **)&r->idx, &r->idx_cap, r->ni + 1, sizeof *r->idx)) {
        return obj_nomem(r, col);
    }
    r->idx[r->ni++] = i;
    return RAST_OK;
}

/* f c0 c1 c2 ...: the fan c0 c1 c2, c0 c2 c3, ... */
static rast_status obj_face(obj_reader *r, const char *line, size_t len, size_t at,
                            const obj_token *f)
{
    uint32_t first = 0, prev = 0;
    size_t corners = 0;
    obj_token t;
    while (obj_next(line, len, &at, &t)) {
        uint32_t v = 0; /* set by obj_corner whenever it succeeds */
        rast_status s = obj_corner(r, &t, &v);
        if (s == RAST_OK && corners >= 2) {
            s = obj_push_index(r, first, t.col);
            if (s == RAST_OK) {
                s = obj_push_index(r, prev, t.col);
            }
            if (s == RAST_OK) {
                s = obj_push_index(r, v, t.col);
            }
        }
        if (s != RAST_OK) {
            return s;
        }
        first = (corners == 0) ? v : first;
        prev = v;
        corners++;
    }
    if (corners < 3) {
        return scene_fail(r->err, r->file, r->line, f->col, RAST_EPARSE,
                          "a face needs at least 3 corners, this one has %zu", corners);
    }
    return RAST_OK;
}

static rast_status obj_line(obj_reader *r, const char *line, size_t len)
{
    static const char *const ignored[] = {"o", "g", "s", "usemtl", "mtllib"};
    size_t at = 0;
    obj_token t;
    if (!obj_next(line, len, &at, &t)) {
        return RAST_OK;
    }
    if (obj_is(&t, "v")) {
        return obj_vertex(r, line, len, at, &t);
    }
    if (obj_is(&t, "f")) {
        return obj_face(r, line, len, at, &t);
    }
    if (obj_is(&t, "vt") || obj_is(&t, "vn")) {
        size_t *count = obj_is(&t, "vt") ? &r->nvt : &r->nvn;
        (*count)++;
        return RAST_OK;
    }
    for (size_t i = 0; i < sizeof ignored / sizeof ignored[0]; i++) {
        if (obj_is(&t, ignored[i])) {
            return RAST_OK;
        }
    }
    return obj_fail(r, t.col, RAST_EPARSE, "unsupported OBJ statement ", &t,
                    " (rast reads v and f, and ignores vt, vn, o, g, s, usemtl, mtllib)");
}

/* The array at *p cut down to `bytes`; where that fails it stays as it is. */
static void obj_shrink(void **p, size_t bytes)
{
    void *q = realloc(*p, bytes);
    if (q != NULL) {
        *p = q;
    }
}

/* The mesh takes the reader's arrays as they are, cut to size: no copy.
 * Its colours are the file's when every vertex has one, else all white. */
static rast_status obj_finish(obj_reader *r, rast_mesh *out, bool *has_colors)
{
    if (r->ni == 0) {
        return scene_fail(r->err, r->file, 1, 1, RAST_EPARSE,
                          "the OBJ file has no faces (rast draws its 'f' lines as triangles)");
    }
    *has_colors = (r->colored == r->nv);
    for (size_t i = 0; !*has_colors && r->colored > 0 && i < r->nv; i++) {
        r->col[i] = (rast_color){1, 1, 1, 1};
    }
    obj_shrink((void **)&r->pos, r->nv * sizeof *r->pos);
    obj_shrink((void **)&r->col, r->nv * sizeof *r->col);
    obj_shrink((void **)&r->idx, r->ni * sizeof *r->idx);
    *out = (rast_mesh){RAST_TRIANGLES, r->nv, r->pos, r->col, r->ni, r->idx};
    r->pos = NULL;
    r->col = NULL;
    r->idx = NULL;
    return RAST_OK;
}

rast_status scene_obj_parse(const char *text, size_t len, const scene_file *file,
                            size_t max_vertices, size_t max_indices, scene_mem *mem,
                            rast_error *err, rast_mesh *out, bool *has_colors)
{
    obj_reader r;
    memset(&r, 0, sizeof r);
    r.file = file;
    r.err = err;
    r.mem = mem;
    r.max_vertices = max_vertices;
    r.max_indices = max_indices;
    *has_colors = false;
    scene_lines lines;
    scene_lines_init(&lines, text, len, file, err);
    rast_status s = RAST_OK;
    for (;;) {
        const char *line;
        size_t n;
        bool got;
        s = scene_lines_next(&lines, &line, &n, &r.line, &got);
        if (s != RAST_OK || !got) {
            break;
        }
        s = obj_line(&r, line, n);
        if (s != RAST_OK) {
            break;
        }
    }
    if (s == RAST_OK) {
        s = obj_finish(&r, out, has_colors);
    }
    free(r.pos);
    free(r.col);
    free(r.idx);
    return s;
}
