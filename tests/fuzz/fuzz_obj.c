/*
 * fuzz_obj - a libFuzzer target for the Wavefront OBJ reader.
 *
 * Each input is the text of an OBJ file, read by scene_obj_parse as
 * `object obj` would read it (the scene's limits apply). Each part that
 * loads (triangles, lines or points of one material) must hold whole
 * primitives that index only the file's vertices, with a normal per index
 * when it has normals, and the parts come in the order faces, lines,
 * points; a failure must leave the result empty and give a message located
 * in the OBJ file, and every warning is located there too.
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

/* A part holds whole primitives over the file's vertices, and comes after
 * the parts of the kinds before its own (kind: the previous part's). */
static void check_part(const scene_obj *obj, const scene_obj_part *part, rast_primitive *kind)
{
    static const size_t per[3] = {3, 2, 1};
    if (part->index_count == 0 || part->index_count % per[part->primitive] != 0 ||
        part->primitive < *kind ||
        (part->corner_normals != NULL && part->primitive != RAST_TRIANGLES)) {
        abort();
    }
    *kind = part->primitive;
    for (size_t i = 0; i < part->index_count; i++) {
        if (part->indices[i] >= obj->vertex_count) {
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
    rast_primitive kind = RAST_TRIANGLES;
    for (size_t i = 0; i < obj.part_count; i++) {
        check_part(&obj, &obj.parts[i], &kind);
    }
    if ((st == RAST_OK) != (obj.part_count > 0 && obj.positions != NULL)) {
        abort();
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
