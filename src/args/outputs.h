/*
 * args/outputs.h - refusing outputs that would overwrite an input, or each
 * other, before anything is written (rast, rast-osmesa, rast-diff).
 *
 * Two names are one file when stat gives the same device and inode, so
 * "./o.png", a hard link and a symbolic link are all caught. An output that
 * does not exist yet is known by its folder's real path and its own name;
 * it can only clash with another output (an input exists). Standard output
 * is known by what it is open on.
 */
#ifndef RAST_ARGS_OUTPUTS_H
#define RAST_ARGS_OUTPUTS_H

#include "rast/scene.h"

#include <stdbool.h>
#include <stddef.h>

/* An output a program is about to write: the option that named it (for the
 * message) and its path; a NULL path is skipped. With is_stdout the output
 * is standard output (the path, "-", names it in the message). */
typedef struct rast_output {
    const char *option;
    const char *path;
    bool is_stdout;
} rast_output;

/* Whether every output differs from every input and from every other
 * output. When not, msg holds one sentence naming the clash, such as
 * "-o 's.scene' would overwrite the input 's.scene'". */
bool rast_outputs_distinct(const rast_output *outputs, size_t n_outputs,
                           const rast_scene_input *inputs, size_t n_inputs, char *msg,
                           size_t msg_size);

/* path as an input (for files other than a scene's, such as rast-diff's
 * PNGs): false when it cannot be found, and then it cannot clash. */
bool rast_input_of_path(const char *path, rast_scene_input *out);

#endif
