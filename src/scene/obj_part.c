/* One part of an OBJ file as a mesh of its own (scene/obj.h). */
#include "scene/obj.h"
#include "scene/shapes.h"

#include <stdlib.h>
#include <string.h>

/* The vertices the part uses: new[v] is vertex v's number in the part's
 * mesh (UINT32_MAX: unused); *used says how many. */
static uint32_t *obj_part_numbering(scene_mem *mem, size_t nv, const scene_obj_part *part,
                                    size_t *used)
{
    uint32_t *number = scene_alloc_array(mem, nv, sizeof *number);
    if (number == NULL) {
        return NULL;
    }
    memset(number, 0xff, nv * sizeof *number);
    for (size_t i = 0; i < part->index_count; i++) {
        number[part->indices[i]] = 0;
    }
    *used = 0;
    for (size_t v = 0; v < nv; v++) {
        if (number[v] == 0) {
            number[v] = (uint32_t)(*used)++;
        }
    }
    return number;
}

rast_status scene_obj_part_mesh(scene_mem *mem, rast_mesh *all, const scene_obj_part *part,
                                bool take, rast_mesh *out)
{
    size_t nv = all->vertex_count, used = 0;
    *out = (rast_mesh){.primitive = part->primitive};
    out->indices = scene_alloc_array(mem, part->index_count, sizeof *out->indices);
    uint32_t *number = obj_part_numbering(mem, nv, part, &used);
    if (out->indices == NULL || number == NULL) {
        free(number);
        scene_mesh_free(out);
        return RAST_ENOMEM;
    }
    for (size_t i = 0; i < part->index_count; i++) {
        out->indices[i] = number[part->indices[i]];
    }
    out->index_count = part->index_count;
    out->vertex_count = used;
    if (used == nv && take) {
        /* Every vertex, in the file's order: the numbers are the file's. */
        out->positions = all->positions;
        out->colors = all->colors;
        all->positions = NULL;
        all->colors = NULL;
        free(number);
        return RAST_OK;
    }
    out->positions = scene_alloc_array(mem, used, sizeof *out->positions);
    out->colors = scene_alloc_array(mem, used, sizeof *out->colors);
    if (out->positions == NULL || out->colors == NULL) {
        free(number);
        scene_mesh_free(out);
        return RAST_ENOMEM;
    }
    for (size_t v = 0; v < nv; v++) {
        if (number[v] != UINT32_MAX) {
            out->positions[number[v]] = all->positions[v];
            out->colors[number[v]] = all->colors[v];
        }
    }
    free(number);
    return RAST_OK;
}
