/*
 * `include "PATH"` (scene/statements.h): read another scene file in place. The
 * path is relative to the including file's folder; a file already being read
 * (found by its device and inode, so two spellings of one file are one) is
 * an include cycle.
 */
#include "scene/files.h"
#include "scene/statements.h"

#include <stdlib.h>
#include <string.h>

const char *scene_add_file(scene_parser *p, const char *name)
{
    rast_scene *sc = p->scene;
    for (size_t i = 0; i < sc->file_count; i++) {
        if (strcmp(sc->files[i], name) == 0) {
            return sc->files[i];
        }
    }
    if (!scene_reserve(p->mem, (void **)&sc->files, &p->file_cap, sc->file_count + 1,
                       sizeof *sc->files)) {
        return NULL;
    }
    char *copy = scene_strdup(p->mem, name);
    if (copy != NULL) {
        sc->files[sc->file_count++] = copy;
    }
    return copy;
}

bool scene_add_input(scene_parser *p, const char *name, scene_file_id id)
{
    rast_scene *sc = p->scene;
    if (!id.has_id) {
        return true;
    }
    for (size_t i = 0; i < sc->input_count; i++) {
        if (sc->inputs[i].dev == id.dev && sc->inputs[i].ino == id.ino) {
            return true;
        }
    }
    if (!scene_reserve(p->mem, (void **)&sc->inputs, &p->input_cap, sc->input_count + 1,
                       sizeof *sc->inputs)) {
        return false;
    }
    sc->inputs[sc->input_count++] = (rast_scene_input){name, id.dev, id.ino};
    return true;
}

/* An include of a file already being read would never end. */
static rast_status scene_check_cycle(scene_parser *p, const scene_token *at, scene_file_id id,
                                     const char *path)
{
    for (const scene_file *f = p->file; f != NULL && id.has_id; f = f->parent) {
        if (f->id.has_id && f->id.dev == id.dev && f->id.ino == id.ino) {
            char shown[SCENE_SHOWN_PATH_SIZE];
            return scene_fail_tok(p, at, RAST_EPARSE,
                                  "include cycle: '%s' is already being read (it includes "
                                  "itself, directly or through other files)",
                                  scene_shown_path(path, shown));
        }
    }
    return RAST_OK;
}

static rast_status scene_include_path(scene_parser *p, const scene_token *at, const char *path)
{
    char why[256] = "";
    scene_text text = {0};
    rast_status s = scene_read_file(p->mem, path, false, &text, why, sizeof why);
    if (s == RAST_ENOMEM) {
        return scene_nomem(p, at);
    }
    if (s != RAST_OK) {
        char shown[SCENE_SHOWN_PATH_SIZE];
        return scene_fail_tok(p, at, s, "cannot read included file '%s': %s",
                              scene_shown_path(path, shown), why);
    }
    s = scene_check_cycle(p, at, text.id, path);
    const char *name = NULL;
    if (s == RAST_OK &&
        ((name = scene_add_file(p, path)) == NULL || !scene_add_input(p, name, text.id))) {
        s = scene_nomem(p, at);
    }
    if (s == RAST_OK) {
        scene_file file = {name, text.id, p->file, at->line, at->col};
        s = scene_parse_file_members(p, &file, text.data, text.len);
    }
    free(text.data);
    return s;
}

rast_status scene_parse_include(scene_parser *p, const scene_call *c)
{
    const scene_stmt *st = c->st;
    const scene_token *at = &st->tok[0];
    rast_status s;
    if (p->includes >= RAST_SCENE_MAX_INCLUDES) {
        return scene_fail_tok(p, at, RAST_ELIMIT, "the scene runs more than %d includes",
                              RAST_SCENE_MAX_INCLUDES);
    }
    if (p->include_depth >= RAST_SCENE_MAX_INCLUDE_DEPTH) {
        return scene_fail_tok(p, at, RAST_ELIMIT, "includes are nested more than %d deep",
                              RAST_SCENE_MAX_INCLUDE_DEPTH);
    }
    p->includes++;
    char *rel = NULL;
    s = scene_arg_path(p, &st->tok[1], &rel);
    if (s != RAST_OK) {
        return s;
    }
    char *path = scene_path_join(p->mem, p->file->name, rel);
    s = (path == NULL) ? scene_nomem(p, at) : scene_include_path(p, at, path);
    free(path);
    free(rel);
    return s;
}
