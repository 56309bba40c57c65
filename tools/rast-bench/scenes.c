/* scenes.h: the bench folder, listed and sorted; scenes parsed. */
#include "scenes.h"

#include "scene_dir.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *dup_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d != NULL) {
        memcpy(d, s, n);
    }
    return d;
}

static bool is_scene_name(const char *name)
{
    size_t n = strlen(name);
    return name[0] != '.' && n > 6 && strcmp(name + n - 6, ".scene") == 0;
}

static int compare_paths(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Append dir/name to the list, growing it. */
static rast_status push_path(char ***paths, size_t *count, size_t *cap, const char *dir,
                             const char *name, rast_error *err)
{
    if (*count == *cap) {
        size_t n = *cap < 8 ? 8 : *cap * 2;
        char **p = realloc(*paths, n * sizeof *p);
        if (p == NULL) {
            return rast_error_set(err, RAST_ENOMEM, "out of memory for the scene list");
        }
        *paths = p;
        *cap = n;
    }
    size_t len = strlen(dir) + 1 + strlen(name) + 1;
    char *path = malloc(len);
    if (path == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for the scene list");
    }
    snprintf(path, len, "%s/%s", dir, name);
    (*paths)[(*count)++] = path;
    return RAST_OK;
}

static rast_status list_folder(const char *dir, char ***paths, size_t *count, rast_error *err)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        return rast_error_set(err, RAST_EIO, "%s: cannot read the folder of bench scenes: %s", dir,
                              strerror(errno));
    }
    size_t cap = 0;
    rast_status st = RAST_OK;
    const struct dirent *e;
    while (st == RAST_OK && (e = readdir(d)) != NULL) {
        if (is_scene_name(e->d_name)) {
            st = push_path(paths, count, &cap, dir, e->d_name, err);
        }
    }
    closedir(d);
    if (st == RAST_OK && *count == 0) {
        st = rast_error_set(err, RAST_EIO, "%s: no .scene files in it", dir);
    }
    if (st == RAST_OK) {
        qsort(*paths, *count, sizeof **paths, compare_paths);
    }
    return st;
}

rast_status bench_scene_paths(const bench_options *o, char ***paths, size_t *count, rast_error *err)
{
    *paths = NULL;
    *count = 0;
    rast_status st = RAST_OK;
    if (o->scene_count > 0) {
        *paths = calloc(o->scene_count, sizeof **paths);
        if (*paths == NULL) {
            return rast_error_set(err, RAST_ENOMEM, "out of memory for the scene list");
        }
        for (size_t i = 0; st == RAST_OK && i < o->scene_count; i++) {
            (*paths)[i] = dup_string(o->scenes[i]);
            if ((*paths)[i] == NULL) {
                st = rast_error_set(err, RAST_ENOMEM, "out of memory for the scene list");
            }
            *count = i + 1;
        }
    } else {
        char dir[4096];
        st = bench_scene_dir(dir, sizeof dir, err);
        if (st == RAST_OK) {
            st = list_folder(dir, paths, count, err);
        }
    }
    if (st != RAST_OK) {
        bench_scene_paths_free(*paths, *count);
        *paths = NULL;
        *count = 0;
    }
    return st;
}

void bench_scene_paths_free(char **paths, size_t count)
{
    for (size_t i = 0; paths != NULL && i < count; i++) {
        free(paths[i]);
    }
    free(paths);
}

rast_status bench_scene_load(const char *path, const bench_options *o, bench_scene *bs,
                             rast_error *err)
{
    memset(bs, 0, sizeof *bs);
    bs->path = path;
    rast_status st = rast_scene_load_file(path, &bs->scene, err);
    if (st != RAST_OK) {
        return st;
    }
    bs->loaded = true;
    if (o->width > 0) {
        bs->scene.width = o->width;
        bs->scene.height = o->height;
        if (!bs->scene.viewport_given) {
            bs->scene.viewport = rast_viewport_default(o->width, o->height);
        }
    }
    return RAST_OK;
}
