/* Located error messages with the include chain (see scene/context.h). */
#include "scene/context.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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
    /* Then where each file was included from, innermost first. */
    for (const scene_file *f = file; f->parent != NULL; f = f->parent) {
        size_t used = strlen(err->message);
        if (used + 1 >= sizeof err->message) {
            break;
        }
        snprintf(err->message + used, sizeof err->message - used, "\n  included from %s:%d:%d",
                 f->parent->name, f->from_line, f->from_col);
    }
    return st;
}

rast_status scene_fail_nomem(rast_error *err, const scene_file *file, int line, int col)
{
    return scene_fail(err, file, line, col, RAST_ENOMEM, "out of memory");
}
