/* Outputs that would overwrite an input or each other (args/outputs.h). */
#define _XOPEN_SOURCE 700 /* realpath */

#include "args/outputs.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Which file an output names: an existing one by device and inode, a new
 * one by its folder's real path and its name. */
typedef struct output_id {
    bool exists;
    unsigned long long dev, ino;
    char where[PATH_MAX + NAME_MAX + 2];
} output_id;

static void output_id_of(const rast_output *o, output_id *id)
{
    const char *path = o->path;
    struct stat sb;
    bool found = o->is_stdout ? fstat(STDOUT_FILENO, &sb) == 0 : stat(path, &sb) == 0;
    memset(id, 0, sizeof *id);
    if (found) {
        id->exists = true;
        id->dev = (unsigned long long)sb.st_dev;
        id->ino = (unsigned long long)sb.st_ino;
        return;
    }
    const char *slash = strrchr(path, '/');
    const char *name = (slash == NULL) ? path : slash + 1;
    char folder[PATH_MAX], real[PATH_MAX];
    if (slash == NULL) {
        snprintf(folder, sizeof folder, ".");
    } else {
        snprintf(folder, sizeof folder, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    }
    if (realpath(folder, real) != NULL) {
        snprintf(id->where, sizeof id->where, "%s/%s", real, name);
    } else {
        snprintf(id->where, sizeof id->where, "%s", path);
    }
}

static bool same_output(const output_id *a, const output_id *b)
{
    if (a->exists != b->exists) {
        return false;
    }
    return a->exists ? (a->dev == b->dev && a->ino == b->ino) : strcmp(a->where, b->where) == 0;
}

static const rast_scene_input *input_clash(const output_id *id, const rast_scene_input *inputs,
                                           size_t n)
{
    for (size_t i = 0; i < n && id->exists; i++) {
        if (inputs[i].dev == id->dev && inputs[i].ino == id->ino) {
            return &inputs[i];
        }
    }
    return NULL;
}

bool rast_outputs_distinct(const rast_output *outputs, size_t n_outputs,
                           const rast_scene_input *inputs, size_t n_inputs, char *msg,
                           size_t msg_size)
{
    for (size_t i = 0; i < n_outputs; i++) {
        const rast_output *o = &outputs[i];
        if (o->path == NULL) {
            continue;
        }
        output_id id, other;
        output_id_of(o, &id);
        const rast_scene_input *in = input_clash(&id, inputs, n_inputs);
        if (in != NULL) {
            snprintf(msg, msg_size, "%s '%s' would overwrite the input '%s'", o->option, o->path,
                     in->name);
            return false;
        }
        for (size_t j = 0; j < i; j++) {
            if (outputs[j].path == NULL) {
                continue;
            }
            output_id_of(&outputs[j], &other);
            if (same_output(&other, &id)) {
                snprintf(msg, msg_size, "%s '%s' and %s '%s' name the same file", outputs[j].option,
                         outputs[j].path, o->option, o->path);
                return false;
            }
        }
    }
    return true;
}

bool rast_input_of_path(const char *path, rast_scene_input *out)
{
    struct stat sb;
    if (stat(path, &sb) != 0) {
        return false;
    }
    *out = (rast_scene_input){path, (unsigned long long)sb.st_dev, (unsigned long long)sb.st_ino};
    return true;
}
