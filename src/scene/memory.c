/* Checked allocation for the scene reader (see scene/context.h). */
#include "scene/context.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* True when this allocation is the one the caller asked to fail. */
static bool scene_mem_fails(scene_mem *mem)
{
    if (mem == NULL) {
        return false;
    }
    mem->count++;
    return mem->fail_at != 0 && mem->count == mem->fail_at;
}

void *scene_malloc(scene_mem *mem, size_t size)
{
    if (scene_mem_fails(mem)) {
        return NULL;
    }
    return malloc(size == 0 ? 1 : size);
}

void *scene_realloc(scene_mem *mem, void *ptr, size_t size)
{
    if (scene_mem_fails(mem)) {
        return NULL;
    }
    return realloc(ptr, size == 0 ? 1 : size);
}

void *scene_alloc_array(scene_mem *mem, size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size) {
        return NULL;
    }
    return scene_malloc(mem, count * size);
}

bool scene_reserve(scene_mem *mem, void **array, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap) {
        return true;
    }
    size_t grown = (*cap < 8) ? 8 : *cap;
    while (grown < need) {
        if (grown > SIZE_MAX / 2) {
            return false;
        }
        grown *= 2;
    }
    if (grown > SIZE_MAX / size) {
        return false;
    }
    void *p = scene_realloc(mem, *array, grown * size);
    if (p == NULL) {
        return false;
    }
    *array = p;
    *cap = grown;
    return true;
}

char *scene_strndup(scene_mem *mem, const char *s, size_t n)
{
    char *copy = scene_malloc(mem, n + 1);
    if (copy != NULL) {
        memcpy(copy, s, n);
        copy[n] = '\0';
    }
    return copy;
}

char *scene_strdup(scene_mem *mem, const char *s)
{
    return scene_strndup(mem, s, strlen(s));
}
