/* The built-in objects as meshes (scene/shapes.h). */
#include "scene/shapes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

rast_status scene_mesh_alloc(scene_mem *mem, rast_primitive prim, size_t nv, size_t ni,
                             rast_mesh *out)
{
    rast_mesh m = {prim, nv, NULL, NULL, ni, NULL, NULL};
    m.positions = scene_alloc_array(mem, nv, sizeof *m.positions);
    m.colors = (m.positions != NULL) ? scene_alloc_array(mem, nv, sizeof *m.colors) : NULL;
    m.indices = (m.colors != NULL) ? scene_alloc_array(mem, ni, sizeof *m.indices) : NULL;
    if (m.indices == NULL) {
        free(m.positions);
        free(m.colors);
        return RAST_ENOMEM;
    }
    for (size_t i = 0; i < nv; i++) {
        m.colors[i] = (rast_color){1, 1, 1, 1};
    }
    *out = m;
    return RAST_OK;
}

void scene_mesh_free(rast_mesh *mesh)
{
    free(mesh->positions);
    free(mesh->colors);
    free(mesh->indices);
    free(mesh->normals);
    *mesh = (rast_mesh){0};
}

/* A mesh from fixed tables. */
static rast_status scene_shape_table(scene_mem *mem, const double (*v)[3], size_t nv,
                                     const uint32_t *idx, size_t ni, rast_mesh *out)
{
    rast_status st = scene_mesh_alloc(mem, RAST_TRIANGLES, nv, ni, out);
    if (st != RAST_OK) {
        return st;
    }
    for (size_t i = 0; i < nv; i++) {
        out->positions[i] = rast_vec3_make(v[i][0], v[i][1], v[i][2]);
    }
    memcpy(out->indices, idx, ni * sizeof *idx);
    return RAST_OK;
}

rast_status scene_shape_cube(scene_mem *mem, rast_mesh *out)
{
    /* A..H of notes §3.2.1 example 1. */
    static const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}};
    /* Two triangles per face, counter-clockwise seen from outside. */
    static const uint32_t idx[36] = {
        0, 2, 1, 0, 3, 2, /* z = 0: A C B, A D C */
        5, 6, 7, 5, 7, 4, /* z = 1: F G H, F H E */
        0, 5, 4, 0, 4, 3, /* x = 0: A F E, A E D */
        1, 2, 7, 1, 7, 6, /* x = 1: B C H, B H G */
        0, 1, 6, 0, 6, 5, /* y = 0: A B G, A G F */
        3, 4, 7, 3, 7, 2, /* y = 1: D E H, D H C */
    };
    return scene_shape_table(mem, v, 8, idx, 36, out);
}

rast_status scene_shape_pyramid(scene_mem *mem, rast_mesh *out)
{
    /* O, B, C, D of notes §2.6. */
    static const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    static const uint32_t idx[12] = {
        0, 2, 1, /* O C B, in z = 0 */
        0, 1, 3, /* O B D, in y = 0 */
        0, 3, 2, /* O D C, in x = 0 */
        1, 2, 3, /* B C D, the slanted face */
    };
    return scene_shape_table(mem, v, 4, idx, 12, out);
}

rast_status scene_shape_quad(scene_mem *mem, rast_mesh *out)
{
    static const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    static const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    return scene_shape_table(mem, v, 4, idx, 6, out);
}

void scene_sphere_size(long slices, long stacks, size_t *vertices, size_t *indices)
{
    size_t sl = (size_t)slices, st = (size_t)stacks;
    *vertices = 2 + sl * (st - 1);
    *indices = 3 * 2 * sl * (st - 1);
}

rast_status scene_shape_sphere(scene_mem *mem, double radius, long slices, long stacks,
                               rast_mesh *out)
{
    if (!(radius > 0) || !isfinite(radius) || slices < 3 || stacks < 2 ||
        slices > RAST_SCENE_MAX_SUBDIVISIONS || stacks > RAST_SCENE_MAX_SUBDIVISIONS) {
        return RAST_EINVAL;
    }
    size_t nv, ni;
    scene_sphere_size(slices, stacks, &nv, &ni);
    rast_status st = scene_mesh_alloc(mem, RAST_TRIANGLES, nv, ni, out);
    if (st != RAST_OK) {
        return st;
    }
    uint32_t ns = (uint32_t)slices, rings = (uint32_t)stacks - 1;
    /* Vertex 0 is the north pole, then ring r (from 0) slice j is
     * 1 + r * ns + j, and the south pole is last. Slice angles run from +z
     * towards +x. */
    rast_vec3 *pos = out->positions;
    pos[0] = rast_vec3_make(0, radius, 0);
    for (uint32_t r = 0; r < rings; r++) {
        double phi = RAST_PI * (double)(r + 1) / (double)stacks;
        double y = radius * cos(phi), rho = radius * sin(phi);
        for (uint32_t j = 0; j < ns; j++) {
            double theta = 2.0 * RAST_PI * (double)j / (double)ns;
            pos[1 + r * ns + j] = rast_vec3_make(rho * sin(theta), y, rho * cos(theta));
        }
    }
    uint32_t south = (uint32_t)nv - 1;
    pos[south] = rast_vec3_make(0, -radius, 0);
    uint32_t *ix = out->indices;
    size_t k = 0;
    for (uint32_t j = 0; j < ns; j++) {
        uint32_t jn = (j + 1) % ns;
        /* The north cap: pole, then left, then right, seen from outside. */
        ix[k++] = 0;
        ix[k++] = 1 + j;
        ix[k++] = 1 + jn;
        for (uint32_t r = 0; r + 1 < rings; r++) {
            uint32_t ul = 1 + r * ns + j, ur = 1 + r * ns + jn;
            uint32_t ll = ul + ns, lr = ur + ns;
            ix[k++] = ul;
            ix[k++] = ll;
            ix[k++] = lr;
            ix[k++] = ul;
            ix[k++] = lr;
            ix[k++] = ur;
        }
        /* The south cap. */
        uint32_t last = 1 + (rings - 1) * ns;
        ix[k++] = last + j;
        ix[k++] = south;
        ix[k++] = last + jn;
    }
    return RAST_OK;
}

void scene_grid_size(long divisions, size_t *vertices, size_t *indices)
{
    size_t n = (size_t)divisions;
    *vertices = (n + 1) * (n + 1);
    *indices = 6 * n * n;
}

bool scene_grid_args_ok(double size, long divisions)
{
    return size > 0 && isfinite(size) && divisions >= 1 && divisions <= RAST_SCENE_MAX_SUBDIVISIONS;
}

rast_status scene_shape_grid(scene_mem *mem, double size, long divisions, rast_mesh *out)
{
    if (!scene_grid_args_ok(size, divisions)) {
        return RAST_EINVAL;
    }
    size_t nv, ni;
    scene_grid_size(divisions, &nv, &ni);
    rast_status st = scene_mesh_alloc(mem, RAST_TRIANGLES, nv, ni, out);
    if (st != RAST_OK) {
        return st;
    }
    uint32_t n = (uint32_t)divisions, row = n + 1;
    /* Vertex (i, j) is x step i, z step j, at index i * row + j. */
    for (uint32_t i = 0; i <= n; i++) {
        for (uint32_t j = 0; j <= n; j++) {
            double x = size * ((double)i / (double)n - 0.5);
            double z = size * ((double)j / (double)n - 0.5);
            out->positions[i * row + j] = rast_vec3_make(x, 0, z);
        }
    }
    size_t k = 0;
    for (uint32_t i = 0; i < n; i++) {
        for (uint32_t j = 0; j < n; j++) {
            uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
            /* Seen from +y: (x, z), (x, z+1), (x+1, z) turns counter-clockwise. */
            out->indices[k++] = a;
            out->indices[k++] = b;
            out->indices[k++] = c;
            out->indices[k++] = c;
            out->indices[k++] = b;
            out->indices[k++] = d;
        }
    }
    return RAST_OK;
}
