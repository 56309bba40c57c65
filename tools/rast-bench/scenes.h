/* Which scenes rast-bench runs, and reading them (once). */
#ifndef RAST_BENCH_SCENES_H
#define RAST_BENCH_SCENES_H

#include "bench.h"
#include "options.h"

/* The scene files: the SCENE arguments, or else every *.scene of the folder
 * of bench scenes (scene_dir.h), in name order. *paths (and each path in it) is allocated; RAST_EIO
 * when the folder cannot be read or holds no scene. */
rast_status bench_scene_paths(const bench_options *o, char ***paths, size_t *count,
                              rast_error *err);
void bench_scene_paths_free(char **paths, size_t count);

/* Parse the scene at path into bs (and apply --size: a viewport the scene
 * did not give follows the new size, as in rast render). */
rast_status bench_scene_load(const char *path, const bench_options *o, bench_scene *bs,
                             rast_error *err);

#endif
