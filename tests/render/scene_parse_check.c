/*
 * scene_parse_check - read scene files without rendering them.
 *
 *     scene_parse_check SCENE.scene...
 *
 * Loads each scene with rast_scene_load_file (its includes and OBJ files
 * too) and prints its size and how many objects, vertices and primitives it
 * holds. The render tests use it for the benchmark scenes, which are too big
 * to render under the sanitizers but must stay valid. Exit 0 when every
 * scene loads, 1 when one does not (its located error is printed), 2 on bad
 * arguments.
 */
#include "rast/scene.h"

#include <stdio.h>

static int check_one(const char *path)
{
    rast_scene scene;
    rast_error err = {0};
    if (rast_scene_load_file(path, &scene, &err) != RAST_OK) {
        printf("FAIL: %s\n", err.message);
        return 1;
    }
    size_t vertices = 0, primitives = 0;
    for (size_t i = 0; i < scene.object_count; i++) {
        const rast_mesh *m = &scene.objects[i].mesh;
        size_t per = m->primitive == RAST_TRIANGLES ? 3 : m->primitive == RAST_LINES ? 2 : 1;
        vertices += m->vertex_count;
        primitives += m->index_count / per;
    }
    printf("%s: %dx%d, %zu objects, %zu vertices, %zu primitives\n", path, scene.width,
           scene.height, scene.object_count, vertices, primitives);
    rast_scene_free(&scene);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: scene_parse_check SCENE.scene...\n");
        return 2;
    }
    int result = 0;
    for (int i = 1; i < argc; i++) {
        if (check_one(argv[i]) != 0) {
            result = 1;
        }
    }
    return result;
}
