/*
 * fuzz_obj - a libFuzzer target for the Wavefront OBJ reader.
 *
 * Each input is the text of an OBJ file, read by scene_obj_parse as
 * `object obj` would read it (the scene's limits apply). Each kind of mesh
 * that loads (triangles, lines, points) must hold whole primitives that
 * index only its own vertices; a failure must leave every mesh empty and
 * give a message located in the OBJ file, and every warning is located
 * there too.
 *
 * docs/fuzzing.md says how to build and run it; replay.c runs the same
 * function over saved inputs as an ordinary test.
 */
#include "scene/obj.h"

#include "fuzz_text.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A kind's mesh is empty, or whole primitives over its own vertices. */
static void check_mesh(const rast_mesh *m, size_t per)
{
    if (m->index_count % per != 0 || (m->index_count > 0) != (m->positions != NULL)) {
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
    char *text = fuzz_text(data, size);
    if (text == NULL) {
        return 0;
    }
    scene_file file = {.name = "fuzz.obj"};
    scene_mem mem = {0};
    rast_error err = {0};
    char **list = NULL;
    size_t count = 0, cap = 0;
    scene_warnings warn = {&list, &count, &cap};
    scene_obj obj;
    rast_status st = scene_obj_parse(text, size, &file, RAST_SCENE_MAX_VERTICES,
                                     RAST_SCENE_MAX_INDICES, &mem, &warn, &err, &obj);
    static const size_t per[3] = {3, 2, 1};
    for (int k = 0; k < 3; k++) {
        check_mesh(&obj.part[k], per[k]);
        if (st != RAST_OK && obj.part[k].positions != NULL) {
            abort();
        }
    }
    if (st != RAST_OK && strncmp(err.message, "fuzz.obj:", 9) != 0) {
        abort();
    }
    for (size_t i = 0; i < count; i++) {
        if (strncmp(list[i], "fuzz.obj:", 9) != 0) {
            abort();
        }
        free(list[i]);
    }
    free(list);
    scene_obj_free(&obj);
    free(text);
    return 0;
}
