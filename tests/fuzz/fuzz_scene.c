/*
 * fuzz_scene - a libFuzzer target for the scene reader and the pipeline.
 *
 * Each input is scene text. It is parsed with rast_scene_load_string; a
 * scene that loads and is small enough is also rendered at 32 x 32, so odd
 * transforms and cameras reach the vertex, clip, setup and raster stages.
 * Either way nothing may crash, leak or trip the sanitizers, and a failed
 * load must leave the scene empty with a located message.
 *
 * docs/fuzzing.md says how to build and run it; replay.c runs the same
 * function over saved inputs as an ordinary test.
 */
#include "rast/pipeline.h"
#include "rast/scene.h"

#include "fuzz_text.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Rendering is for small scenes only: the fuzzer wants many runs a second. */
enum { RENDER_MAX_VERTICES = 20000, RENDER_SIZE = 32 };

static size_t vertex_total(const rast_scene *s)
{
    size_t n = 0;
    for (size_t i = 0; i < s->object_count; i++) {
        n += s->objects[i].mesh.vertex_count;
    }
    return n;
}

static void render_small(rast_scene *s)
{
    if (vertex_total(s) > RENDER_MAX_VERTICES) {
        return;
    }
    rast_scene_resize(s, RENDER_SIZE, RENDER_SIZE);
    rast_framebuffer fb;
    rast_error err;
    if (rast_framebuffer_init(&fb, RENDER_SIZE, RENDER_SIZE, &err) != RAST_OK) {
        return;
    }
    rast_render_stats stats;
    (void)rast_render(s, &fb, NULL, &stats, &err);
    rast_framebuffer_free(&fb);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (text == NULL) {
        return 0;
    }
    rast_scene scene;
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "fuzz.scene", &scene, &err);
    if (st == RAST_OK) {
        render_small(&scene);
        rast_scene_free(&scene);
    } else if (scene.object_count != 0 || scene.objects != NULL || err.message[0] == '\0') {
        abort(); /* a failed load must leave the scene empty and say why */
    }
    free(text);
    return 0;
}
