/*
 * scene_dir.h - where rast-bench looks for its bench scenes when no SCENE
 * is named.
 *
 * In order: the folder the environment variable RAST_BENCH_SCENES names;
 * the source tree's scenes/bench when this program runs from the bin folder
 * of the build tree it was built in; otherwise the installed copy,
 * DATADIR/rast/scenes/bench, found from the folder this program was
 * started from (BINDIR) by their relative path at configure time, so a
 * prefix installed elsewhere, or moved, still finds its own scenes.
 */
#ifndef RAST_BENCH_SCENE_DIR_H
#define RAST_BENCH_SCENE_DIR_H

#include "rast/status.h"

#include <stddef.h>

/* The folder, written to buf (size bytes); RAST_EINVAL when it does not
 * fit. */
rast_status bench_scene_dir(char *buf, size_t size, rast_error *err);

#endif
