/* Located error and warning messages with the include chain (see
 * scene/context.h). */
#include "scene/context.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Then where each file was included from, innermost first, as far as the
 * message has room. */
static void scene_append_chain(char *message, size_t size, const scene_file *file)
{
    for (const scene_file *f = file; f->parent != NULL; f = f->parent) {
        size_t used = strlen(message);
        if (used + 1 >= size) {
            break;
        }
        snprintf(message + used, size - used, "\n  included from %s:%d:%d", f->parent->name,
                 f->from_line, f->from_col);
    }
}

rast_status scene_fail(rast_error *err, const scene_file *file, int line, int col, rast_status st,
                       const char *fmt, ...)
{
    if (err == NULL) {
        return st;
    }
    char text[RAST_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    rast_error_at(err, st, file->name, line, col, "%s", text);
    scene_append_chain(err->message, sizeof err->message, file);
    return st;
}

rast_status scene_fail_nomem(rast_error *err, const scene_file *file, int line, int col)
{
    return scene_fail(err, file, line, col, RAST_ENOMEM, "out of memory");
}

/* True when the list has this warning already: the same words at the same
 * place of the same file, however that file was reached. */
static bool scene_warned(const scene_warnings *w, const char *text)
{
    size_t n = strcspn(text, "\n");
    for (size_t i = 0; i < *w->count; i++) {
        const char *old = (*w->list)[i];
        if (strncmp(old, text, n) == 0 && (old[n] == '\0' || old[n] == '\n')) {
            return true;
        }
    }
    return false;
}

bool scene_warn(scene_warnings *w, scene_mem *mem, const scene_file *file, int line, int col,
                const char *fmt, ...)
{
    if (w == NULL || *w->count >= RAST_SCENE_MAX_WARNINGS) {
        return true;
    }
    char text[RAST_ERROR_MAX];
    int n = snprintf(text, sizeof text, "%s:%d:%d: warning: ", file->name, line, col);
    size_t used = (n < 0) ? 0 : (size_t)n;
    if (used < sizeof text) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(text + used, sizeof text - used, fmt, ap);
        va_end(ap);
    }
    scene_append_chain(text, sizeof text, file);
    if (scene_warned(w, text)) {
        return true;
    }
    if (!scene_reserve(mem, (void **)w->list, w->cap, *w->count + 1, sizeof **w->list)) {
        return false;
    }
    char *copy = scene_strdup(mem, text);
    if (copy == NULL) {
        return false;
    }
    (*w->list)[(*w->count)++] = copy;
    return true;
}
