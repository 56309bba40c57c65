/*
 * Lighting (OpenGL 2.1 §2.14.1): the colour of each vertex of a lit
 * object, computed in eye coordinates before clipping, as GL's fixed
 * function does, with the local viewer off, no spotlights and one side.
 *
 *   colour = e_cm + a_cm a_cs
 *          + sum over lights of att (a_cm a_cl + max(n.l, 0) d_cm d_cl
 *                                    + f max(n.h, 0)^s_rm s_cm s_cl)
 *
 * n is the normal taken through the normal matrix and normalised
 * (GL_NORMALIZE); l the unit vector from the vertex towards the light; h the
 * unit half vector of l and the viewer's direction (0, 0, 1); f is 1 when
 * n.l > 0 and 0 otherwise; att = 1 / (k_c + k_l d + k_q d^2) for a point
 * light at distance d, 1 for a directional one. Each channel is clamped to
 * [0, 1]; alpha is the diffuse colour's.
 *
 * With row vectors (notes §2.5) a point goes to eye coordinates as
 * P . M_model . M_view. A normal n (a row) must stay perpendicular to every
 * tangent t . M, so it goes as n . A^-T, A the upper-left 3x3 of
 * M_model . M_view; A^-T is the cofactor matrix of A over det A.
 */
#include "pipeline/stages.h"

#include <math.h>

/* ---- preparing ---- */

static void normal_matrix(const rast_mat4 *mv, double out[3][3])
{
    const double(*a)[4] = mv->m;
    double cof[3][3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            cof[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
        }
    }
    double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
    /* A singular matrix has no inverse: its normals become 0 (no diffuse or
     * specular light). */
    double k = (det != 0.0) ? 1.0 / det : 0.0;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            out[i][j] = cof[i][j] * k;
        }
    }
}

static rast_vec3 unit_or_zero(rast_vec3 v)
{
    rast_vec3 u;
    return rast_vec3_normalize(v, &u) == RAST_OK ? u : rast_vec3_make(0, 0, 0);
}

bool rast_lighting_prepare(const rast_scene *scene, const rast_object *obj,
                           const rast_object_matrices *m, rast_vertex_lighting *out)
{
    const rast_lighting *sl = &scene->lighting;
    if (sl->light_count == 0 || obj->mesh.normals == NULL) {
        return false;
    }
    out->model_view = rast_mat4_mul(m->model, m->view);
    normal_matrix(&out->model_view, out->normal);
    out->light_count = sl->light_count;
    out->scene_ambient = sl->ambient;
    out->material = obj->material;
    out->colors_material = obj->colors_material;
    for (size_t i = 0; i < sl->light_count; i++) {
        const rast_light *l = &sl->lights[i];
        rast_light *e = &out->lights[i];
        /* World -> eye through M_view alone: a direction (w = 0) or a point. */
        rast_vec4 v = {l->v.x, l->v.y, l->v.z, l->kind == RAST_LIGHT_POINT ? 1.0 : 0.0};
        rast_vec4 ev = rast_vec4_mul_mat4(v, m->view);
        *e = *l;
        e->v = rast_vec3_make(ev.x, ev.y, ev.z);
        if (l->kind == RAST_LIGHT_DIRECTIONAL) {
            e->v = unit_or_zero(e->v);
        }
    }
    return true;
}

/* ---- one vertex ---- */

static rast_color mul(rast_color a, rast_color b)
{
    return (rast_color){a.r * b.r, a.g * b.g, a.b * b.b, a.a * b.a};
}

static rast_color scaled(rast_color a, double k)
{
    return (rast_color){a.r * k, a.g * k, a.b * k, a.a * k};
}

static rast_color add(rast_color a, rast_color b)
{
    return (rast_color){a.r + b.r, a.g + b.g, a.b + b.b, a.a + b.a};
}

static rast_vec3 times_normal_matrix(const double nm[3][3], rast_vec3 n)
{
    return rast_vec3_make(n.x * nm[0][0] + n.y * nm[1][0] + n.z * nm[2][0],
                          n.x * nm[0][1] + n.y * nm[1][1] + n.z * nm[2][1],
                          n.x * nm[0][2] + n.y * nm[1][2] + n.z * nm[2][2]);
}

static void light_terms(const rast_light *e, const rast_material *mat, rast_vec3 eye, rast_vec3 n,
                        rast_light_terms *t)
{
    t->attenuation = 1.0;
    if (e->kind == RAST_LIGHT_DIRECTIONAL) {
        t->l = e->v;
    } else {
        rast_vec3 vp = rast_vec3_sub(e->v, eye);
        double d = rast_vec3_length(vp);
        t->l = unit_or_zero(vp);
        t->attenuation = 1.0 / (e->constant + e->linear * d + e->quadratic * d * d);
    }
    t->h = unit_or_zero(rast_vec3_add(t->l, rast_vec3_make(0, 0, 1)));
    t->n_dot_l = rast_vec3_dot(n, t->l);
    t->n_dot_h = rast_vec3_dot(n, t->h);
    t->ambient = mul(mat->ambient, e->ambient);
    t->diffuse = scaled(mul(mat->diffuse, e->diffuse), fmax(t->n_dot_l, 0.0));
    double f = t->n_dot_l > 0.0 ? pow(fmax(t->n_dot_h, 0.0), mat->shininess) : 0.0;
    t->specular = scaled(mul(mat->specular, e->specular), f);
}

void rast_light_vertex(const rast_vertex_lighting *lit, rast_vec3 p, rast_vec3 n, rast_color c,
                       rast_lit_vertex *out)
{
    rast_material mat = lit->material;
    if (lit->colors_material) {
        mat.ambient = c;
        mat.diffuse = c;
    }
    rast_vec4 e = rast_vec4_mul_mat4(rast_vec4_point(p), lit->model_view);
    out->eye = rast_vec3_make(e.x, e.y, e.z);
    out->normal = times_normal_matrix(lit->normal, n);
    out->unit = unit_or_zero(out->normal);
    out->emission = mat.emission;
    out->scene_ambient = mul(lit->scene_ambient, mat.ambient);
    rast_color sum = add(out->emission, out->scene_ambient);
    for (size_t i = 0; i < lit->light_count; i++) {
        rast_light_terms *t = &out->light[i];
        light_terms(&lit->lights[i], &mat, out->eye, out->unit, t);
        sum = add(sum, scaled(add(add(t->ambient, t->diffuse), t->specular), t->attenuation));
    }
    sum.a = mat.diffuse.a; /* alpha is the material's diffuse alpha alone */
    out->sum = sum;
    out->color = rast_color_clamp(sum);
}

void rast_light_vertices(const rast_vertex_lighting *lit, const rast_mesh *mesh,
                         rast_clip_vertex *out, size_t first, size_t end)
{
    for (size_t i = first; i < end; i++) {
        rast_lit_vertex v;
        rast_light_vertex(lit, mesh->positions[i], mesh->normals[i], mesh->colors[i], &v);
        out[i].color = v.color;
    }
}

void rast_light_vertices_back(const rast_vertex_lighting *lit, const rast_mesh *mesh,
                              rast_color *out, size_t first, size_t end)
{
    for (size_t i = first; i < end; i++) {
        /* GL's back colour: the same material lit with the normal reversed. */
        rast_vec3 n = mesh->normals[i];
        rast_vec3 back = {-n.x, -n.y, -n.z};
        rast_lit_vertex v;
        rast_light_vertex(lit, mesh->positions[i], back, mesh->colors[i], &v);
        out[i] = v.color;
    }
}
