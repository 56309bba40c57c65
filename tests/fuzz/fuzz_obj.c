/*
 * fuzz_obj - a libFuzzer target for the Wavefront OBJ reader.
 *
 * Each input is the text of an OBJ file, read by scene_obj_parse as
 * `object obj` would read it (the scene's limits apply). A mesh that loads
 * must index only its own vertices; a failure must leave the mesh empty and
 * give a message located in the OBJ file.
 *
 * docs/fuzzing.md says how to build and run it; replay.c runs the same
 * function over saved inputs as an ordinary test.
 */
#include "scene/obj.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_mesh(const rast_mesh *m)
{
    if (m->index_count % 3 != 0) {
        abort();
    }
    for (size_t i = 0; i < m->index_count; i++) {
        if (m->indices[i] >= m->vertex_count) {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The reader gets the bytes as a file holds them, NUL bytes and all. */
    char *text = malloc(size + 1);
    if (text == NULL) {
        return 0;
    }
    memcpy(text, data, size);
    text[size] = '\0';
    scene_file file = {.name = "fuzz.obj"};
    scene_mem mem = {0};
    rast_error err = {0};
    rast_mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    bool has_colors = false;
    rast_status st = scene_obj_parse(text, size, &file, RAST_SCENE_MAX_VERTICES,
                                     RAST_SCENE_MAX_INDICES, &mem, &err, &mesh, &has_colors);
    if (st == RAST_OK) {
        check_mesh(&mesh);
    } else if (mesh.positions != NULL || strncmp(err.message, "fuzz.obj:", 9) != 0) {
        abort();
    }
    free(mesh.positions);
    free(mesh.colors);
    free(mesh.indices);
    free(text);
    return 0;
}
