/* The normals of a lit scene's triangle meshes (scene/normals.h). */
#include "scene/normals.h"

#include "rast/vec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static rast_vec3 face_normal(const rast_mesh *m, size_t tri)
{
    const uint32_t *ix = &m->indices[3 * tri];
    rast_vec3 a = m->positions[ix[0]], b = m->positions[ix[1]], c = m->positions[ix[2]];
    return rast_vec3_cross(rast_vec3_sub(b, a), rast_vec3_sub(c, a));
}

static double cos_between(rast_vec3 a, rast_vec3 b)
{
    double la = rast_vec3_length(a), lb = rast_vec3_length(b);
    return (la > 0 && lb > 0) ? rast_vec3_dot(a, b) / (la * lb) : -2.0;
}

/* ---- places: vertices at the very same position ---- */

static const rast_vec3 *sort_pos; /* qsort has no context argument */

static int position_cmp(rast_vec3 p, rast_vec3 q)
{
    double a[3] = {p.x, p.y, p.z}, b[3] = {q.x, q.y, q.z};
    for (int i = 0; i < 3; i++) {
        if (a[i] != b[i]) {
            return a[i] < b[i] ? -1 : 1;
        }
    }
    return 0;
}

/* By position, then by index, so that the order is the same everywhere. */
static int by_position(const void *a, const void *b)
{
    uint32_t i = *(const uint32_t *)a, j = *(const uint32_t *)b;
    int c = position_cmp(sort_pos[i], sort_pos[j]);
    return c != 0 ? c : (i > j) - (i < j);
}

/* The faces around each place, as lists: place_of[v] is v's place, and
 * the faces at place k are face[first[k] .. first[k + 1] - 1]. */
typedef struct places {
    uint32_t *place_of, *first, *face;
} places;

static void places_free(places *pl)
{
    free(pl->place_of);
    free(pl->first);
    free(pl->face);
}

static bool places_make(scene_mem *mem, const rast_mesh *m, places *pl)
{
    size_t nv = m->vertex_count;
    uint32_t *order = scene_alloc_array(mem, nv, sizeof *order);
    pl->place_of = scene_alloc_array(mem, nv, sizeof *pl->place_of);
    pl->first = scene_alloc_array(mem, nv + 1, sizeof *pl->first);
    pl->face = scene_alloc_array(mem, m->index_count, sizeof *pl->face);
    if (order == NULL || pl->place_of == NULL || pl->first == NULL || pl->face == NULL) {
        free(order);
        return false;
    }
    for (size_t v = 0; v < nv; v++) {
        order[v] = (uint32_t)v;
    }
    sort_pos = m->positions;
    qsort(order, nv, sizeof *order, by_position);
    uint32_t k = 0;
    for (size_t i = 0; i < nv; i++) {
        if (i > 0 && position_cmp(m->positions[order[i - 1]], m->positions[order[i]]) != 0) {
            k++;
        }
        pl->place_of[order[i]] = k;
    }
    free(order);
    size_t places_n = nv > 0 ? (size_t)k + 1 : 0;
    memset(pl->first, 0, (nv + 1) * sizeof *pl->first);
    for (size_t i = 0; i < m->index_count; i++) {
        pl->first[pl->place_of[m->indices[i]] + 1]++;
    }
    for (size_t q = 0; q < places_n; q++) {
        pl->first[q + 1] += pl->first[q];
    }
    /* Fill each list from its start, then shift the starts back. */
    for (size_t i = 0; i < m->index_count; i++) {
        pl->face[pl->first[pl->place_of[m->indices[i]]]++] = (uint32_t)(i / 3);
    }
    for (size_t q = places_n; q > 0; q--) {
        pl->first[q] = pl->first[q - 1];
    }
    pl->first[0] = 0;
    return true;
}

/* ---- computed normals ---- */

/* Smooth: for each corner the sum of the face normals at its place within
 * the crease angle of its own face's. */
static bool smooth_normals(scene_mem *mem, const rast_mesh *m, const rast_vec3 *fn, rast_vec3 *out)
{
    places pl = {0};
    if (!places_make(mem, m, &pl)) {
        places_free(&pl);
        return false;
    }
    double crease = cos(SCENE_CREASE_DEG * RAST_PI / 180.0);
    for (size_t i = 0; i < m->index_count; i++) {
        if (!isnan(out[i].x)) {
            continue; /* given by the file */
        }
        rast_vec3 own = fn[i / 3], sum = rast_vec3_make(0, 0, 0);
        uint32_t k = pl.place_of[m->indices[i]];
        for (uint32_t j = pl.first[k]; j < pl.first[k + 1]; j++) {
            rast_vec3 g = fn[pl.face[j]];
            if (cos_between(own, g) >= crease) {
                sum = rast_vec3_add(sum, g);
            }
        }
        out[i] = sum;
    }
    places_free(&pl);
    return true;
}

/* The corners' normals before splitting: the file's, else by kind. */
static rast_status corner_normals(scene_parser *p, const rast_object *o, const rast_vec3 *given,
                                  rast_vec3 *out)
{
    const rast_mesh *m = &o->mesh;
    bool sphere = strcmp(o->kind, "sphere") == 0;
    bool shape = sphere || strcmp(o->kind, "cube") == 0 || strcmp(o->kind, "pyramid") == 0 ||
                 strcmp(o->kind, "quad") == 0 || strcmp(o->kind, "grid") == 0;
    size_t ntri = m->index_count / 3;
    rast_vec3 *fn = scene_alloc_array(p->mem, ntri > 0 ? ntri : 1, sizeof *fn);
    if (fn == NULL) {
        return RAST_ENOMEM;
    }
    for (size_t t = 0; t < ntri; t++) {
        fn[t] = face_normal(m, t);
    }
    for (size_t i = 0; i < m->index_count; i++) {
        out[i] = given != NULL ? given[i] : rast_vec3_make(NAN, 0, 0);
        if (sphere) {
            out[i] = m->positions[m->indices[i]];
        } else if (isnan(out[i].x) && (shape || o->shading == RAST_SHADE_FLAT)) {
            out[i] = fn[i / 3];
        }
    }
    rast_status s = RAST_OK;
    if (!shape && o->shading == RAST_SHADE_SMOOTH && !smooth_normals(p->mem, m, fn, out)) {
        s = RAST_ENOMEM;
    }
    free(fn);
    return s;
}

/* ---- one normal per vertex ---- */

typedef struct corner_key {
    uint32_t vertex, corner;
    rast_vec3 n;
} corner_key;

static int by_vertex_normal(const void *a, const void *b)
{
    const corner_key *x = a, *y = b;
    if (x->vertex != y->vertex) {
        return x->vertex < y->vertex ? -1 : 1;
    }
    int c = memcmp(&x->n, &y->n, sizeof x->n);
    if (c != 0) {
        return c;
    }
    return (x->corner > y->corner) - (x->corner < y->corner);
}

/* The mesh rebuilt with a vertex for each vertex-normal pair. */
static rast_status split_vertices(scene_parser *p, rast_object *o, const rast_vec3 *cn)
{
    rast_mesh *m = &o->mesh;
    size_t ni = m->index_count;
    corner_key *key = scene_alloc_array(p->mem, ni > 0 ? ni : 1, sizeof *key);
    if (key == NULL) {
        return RAST_ENOMEM;
    }
    for (size_t i = 0; i < ni; i++) {
        key[i] = (corner_key){m->indices[i], (uint32_t)i, cn[i]};
    }
    qsort(key, ni, sizeof *key, by_vertex_normal);
    size_t nv = 0;
    for (size_t i = 0; i < ni; i++) {
        nv += (i == 0 || key[i].vertex != key[i - 1].vertex ||
               memcmp(&key[i].n, &key[i - 1].n, sizeof key[i].n) != 0);
    }
    if (nv > m->vertex_count && nv - m->vertex_count > RAST_SCENE_MAX_VERTICES - p->vertices) {
        free(key);
        return rast_error_at_loc(p->err, RAST_ELIMIT, o->loc,
                                 "with a vertex for each of its normals this object would give "
                                 "the scene more than %d vertices",
                                 RAST_SCENE_MAX_VERTICES);
    }
    rast_vec3 *pos = scene_alloc_array(p->mem, nv > 0 ? nv : 1, sizeof *pos);
    rast_color *col = scene_alloc_array(p->mem, nv > 0 ? nv : 1, sizeof *col);
    rast_vec3 *nrm = scene_alloc_array(p->mem, nv > 0 ? nv : 1, sizeof *nrm);
    if (pos == NULL || col == NULL || nrm == NULL) {
        free(key);
        free(pos);
        free(col);
        free(nrm);
        return RAST_ENOMEM;
    }
    size_t v = 0;
    for (size_t i = 0; i < ni; i++) {
        if (i > 0 && (key[i].vertex != key[i - 1].vertex ||
                      memcmp(&key[i].n, &key[i - 1].n, sizeof key[i].n) != 0)) {
            v++;
        }
        pos[v] = m->positions[key[i].vertex];
        col[v] = m->colors[key[i].vertex];
        nrm[v] = key[i].n;
        m->indices[key[i].corner] = (uint32_t)v;
    }
    free(key);
    if (nv > m->vertex_count) {
        p->vertices += nv - m->vertex_count;
    }
    free(m->positions);
    free(m->colors);
    m->positions = pos;
    m->colors = col;
    m->normals = nrm;
    m->vertex_count = nv;
    return RAST_OK;
}

/* Objects first .. first + count - 1 as one mesh (a copy: their vertices
 * one after another, their indices moved along to match) and their corner
 * normals from the files in the same order, NULL when none gave any. */
static rast_status join_meshes(scene_parser *p, size_t first, size_t count,
                               rast_vec3 *const *corners, rast_mesh *out, rast_vec3 **given)
{
    const rast_object *o = &p->scene->objects[first];
    size_t nv = 0, ni = 0;
    bool any = false;
    for (size_t j = 0; j < count; j++) {
        nv += o[j].mesh.vertex_count;
        ni += o[j].mesh.index_count;
        any |= corners[j] != NULL;
    }
    *out = (rast_mesh){.primitive = RAST_TRIANGLES, .vertex_count = nv, .index_count = ni};
    out->positions = scene_alloc_array(p->mem, nv, sizeof *out->positions);
    out->indices = scene_alloc_array(p->mem, ni, sizeof *out->indices);
    *given = any ? scene_alloc_array(p->mem, ni, sizeof **given) : NULL;
    if (out->positions == NULL || out->indices == NULL || (any && *given == NULL)) {
        return RAST_ENOMEM;
    }
    size_t v = 0, i = 0;
    for (size_t j = 0; j < count; j++) {
        const rast_mesh *m = &o[j].mesh;
        memcpy(out->positions + v, m->positions, m->vertex_count * sizeof *m->positions);
        for (size_t k = 0; k < m->index_count; k++) {
            out->indices[i + k] = (uint32_t)(m->indices[k] + v);
            if (any) {
                (*given)[i + k] = corners[j] != NULL ? corners[j][k] : rast_vec3_make(NAN, 0, 0);
            }
        }
        v += m->vertex_count;
        i += m->index_count;
    }
    return RAST_OK;
}

/* The corner normals of objects first .. first + count - 1, computed as
 * for one mesh, one after another in cn. */
static rast_status joint_normals(scene_parser *p, size_t first, size_t count,
                                 rast_vec3 *const *corners, rast_vec3 *cn)
{
    const rast_object *o = &p->scene->objects[first];
    if (count == 1) {
        return corner_normals(p, o, corners[0], cn);
    }
    rast_object whole = *o;
    rast_vec3 *given = NULL;
    rast_status s = join_meshes(p, first, count, corners, &whole.mesh, &given);
    if (s == RAST_OK) {
        s = corner_normals(p, &whole, given, cn);
    }
    free(whole.mesh.positions);
    free(whole.mesh.indices);
    free(given);
    return s;
}

rast_status scene_object_normals(scene_parser *p, size_t first, size_t count,
                                 rast_vec3 *const *corners)
{
    rast_object *o = &p->scene->objects[first];
    if (o->mesh.primitive != RAST_TRIANGLES || o->mesh.index_count == 0) {
        return RAST_OK;
    }
    size_t ni = 0;
    for (size_t j = 0; j < count; j++) {
        ni += o[j].mesh.index_count;
    }
    rast_vec3 *cn = scene_alloc_array(p->mem, ni, sizeof *cn);
    rast_status s = (cn != NULL) ? joint_normals(p, first, count, corners, cn) : RAST_ENOMEM;
    size_t at = 0;
    for (size_t j = 0; s == RAST_OK && j < count; j++) {
        s = split_vertices(p, &o[j], cn + at);
        at += o[j].mesh.index_count;
    }
    free(cn);
    if (s == RAST_ENOMEM) {
        return rast_error_at_loc(p->err, s, o->loc, "out of memory");
    }
    return s;
}
