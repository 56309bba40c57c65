/*
 * The vertex stage (notes §2.5, §3.2.4): object -> world -> eye -> clip.
 *
 * With row vectors a vertex P goes through P . M_model (world), . M_view
 * (eye), . S_fov . N (clip). The four matrices are multiplied once per
 * object, so each vertex costs one 4x4 product; the trace (trace.c) applies
 * them one at a time to show every stage.
 */
#include "pipeline/stages.h"

rast_mat4 rast_object_clip_matrix(const rast_object_matrices *m)
{
    rast_mat4 chain[4] = {m->model, m->view, m->fov, m->n};
    return rast_mat4_chain(chain, 4);
}

static double clamp01(double v)
{
    /* NaN fails v > 0 and lands on 0; lo is never NaN, so the second test
     * needs no care. Both are selects the compiler makes maxsd and minsd:
     * no branch per channel. */
    double lo = v > 0.0 ? v : 0.0;
    return lo < 1.0 ? lo : 1.0;
}

rast_color rast_color_clamp(rast_color c)
{
    /* GL clamps vertex colours to [0, 1] (GL_CLAMP_VERTEX_COLOR is on in the
     * compatibility profile the reference renderer uses). */
    rast_color out = {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
    return out;
}

void rast_vertex_stage(const rast_mesh *mesh, const rast_mat4 *clip_matrix, rast_clip_vertex *out)
{
    rast_vertex_stage_range(mesh, clip_matrix, out, 0, mesh->vertex_count);
}

void rast_vertex_stage_range(const rast_mesh *mesh, const rast_mat4 *clip_matrix,
                             rast_clip_vertex *out, size_t first, size_t end)
{
    /* A copy of the matrix that the stores to out cannot alias, so that it
     * stays in registers; the products are rast_vec4_mul_mat4's. */
    const rast_mat4 m = *clip_matrix;
    for (size_t i = first; i < end; i++) {
        out[i].clip = rast_vec4_mul_mat4(rast_vec4_point(mesh->positions[i]), m);
    }
    if (mesh->colors == NULL) {
        /* Without colours every vertex is white, GL's initial current colour. */
        const rast_color white = {1.0, 1.0, 1.0, 1.0};
        for (size_t i = first; i < end; i++) {
            out[i].color = white;
        }
        return;
    }
    for (size_t i = first; i < end; i++) {
        out[i].color = rast_color_clamp(mesh->colors[i]);
    }
}
