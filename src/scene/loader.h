/*
 * scene/loader.h - the scene loader's entry points with an allocation
 * failure switch, for the tests that prove every allocation is checked
 * (rast/scene.h has the public ones). Not part of the public API.
 */
#ifndef RAST_SCENE_LOADER_H
#define RAST_SCENE_LOADER_H

#include "scene/context.h"

#include "rast/scene.h"

/* rast_scene_load_string over len bytes (which may hold NUL bytes). */
rast_status scene_load_text(const char *text, size_t len, const char *name, scene_mem *mem,
                            rast_scene *out, rast_error *err);
/* rast_scene_load_file. */
rast_status scene_load_path(const char *path, scene_mem *mem, rast_scene *out, rast_error *err);

#endif
