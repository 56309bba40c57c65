/*
 * scene/files.h - reading scene and OBJ files whole, and the paths between
 * them: a path in a scene file is relative to the folder of the file that
 * names it. Not part of the public API.
 */
#ifndef RAST_SCENE_FILES_H
#define RAST_SCENE_FILES_H

#include "scene/context.h"

#include <stddef.h>

/* A file's bytes, NUL-terminated (data[len] == '\0'); free(data) after.
 * id tells whether two names are one file (has_id false for a pipe). */
typedef struct scene_text {
    char *data;
    size_t len;
    scene_file_id id;
} scene_text;

/* Read the whole of path (with allow_stdin, "-" is standard input; else it
 * is a file called "-"). Only a regular file is read: anything else (a
 * folder, a FIFO, a socket, a device) is refused at once, without blocking;
 * standard input may be anything. On failure returns RAST_EIO (why says the
 * system's reason, or what kind of file it is), RAST_ELIMIT (the file is
 * larger than RAST_SCENE_MAX_FILE_BYTES) or RAST_ENOMEM, and out is empty.
 * out->id is the file's identity (standard input's when it is a regular
 * file). */
rast_status scene_read_file(scene_mem *mem, const char *path, bool allow_stdin, scene_text *out,
                            char *why, size_t why_size);

/* The path `rel`, written in the file `base`, as seen from the working
 * folder: rel itself when it is absolute or base has no folder part (or is a
 * pseudo-name such as "<stdin>"), else base's folder followed by rel.
 * NULL when out of memory. */
char *scene_path_join(scene_mem *mem, const char *base, const char *rel);

/* The identity of an existing file (has_id false when it cannot be
 * found), for a scene given as text under a file's name. */
scene_file_id scene_file_id_of(const char *path);

#endif
