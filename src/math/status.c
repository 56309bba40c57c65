/* rast_status names and located error messages (see rast/status.h). */
#include "rast/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *rast_status_name(rast_status status)
{
    switch (status) {
    case RAST_OK:
        return "ok";
    case RAST_EDEGENERATE:
        return "degenerate input";
    case RAST_EINVAL:
        return "invalid argument";
    case RAST_EPARSE:
        return "parse error";
    case RAST_EIO:
        return "input/output error";
    case RAST_ENOMEM:
        return "out of memory";
    case RAST_ELIMIT:
        return "limit exceeded";
    }
    return "unknown status";
}

rast_status rast_error_set(rast_error *err, rast_status status, const char *fmt, ...)
{
    if (err != NULL) {
        va_list ap;
        va_start(ap, fmt);
        err->status = status;
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return status;
}

/* `FILE:LINE:COL: error: message` in err (just `error: message` when file
 * is NULL): the location first, then the message in what room is left, so
 * a long message is cut, never the location. */
static void error_vat(rast_error *err, rast_status status, const char *file, int line, int col,
                      const char *fmt, va_list ap)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 0)))
#endif
    ;

static void error_vat(rast_error *err, rast_status status, const char *file, int line, int col,
                      const char *fmt, va_list ap)
{
    int n = (file != NULL)
                ? snprintf(err->message, sizeof err->message, "%s:%d:%d: error: ", file, line, col)
                : snprintf(err->message, sizeof err->message, "error: ");
    size_t used = (n < 0) ? 0 : (size_t)n;
    if (used < sizeof err->message) {
        vsnprintf(err->message + used, sizeof err->message - used, fmt, ap);
    }
    err->status = status;
}

rast_status rast_error_at(rast_error *err, rast_status status, const char *file, int line, int col,
                          const char *fmt, ...)
{
    if (err != NULL) {
        va_list ap;
        va_start(ap, fmt);
        error_vat(err, status, file, line, col, fmt, ap);
        va_end(ap);
    }
    return status;
}

rast_status rast_error_at_loc(rast_error *err, rast_status status, rast_source_loc loc,
                              const char *fmt, ...)
{
    if (err == NULL) {
        return status;
    }
    va_list ap;
    va_start(ap, fmt);
    error_vat(err, status, loc.file, loc.line > 0 ? loc.line : 1, loc.col > 0 ? loc.col : 1, fmt,
              ap);
    va_end(ap);
    return status;
}

void rast_error_report(FILE *out, const char *program, rast_status status, const rast_error *err)
{
    const char *msg =
        (err != NULL && err->message[0] != '\0') ? err->message : rast_status_name(status);
    if (strstr(msg, ": error: ") != NULL) {
        fprintf(out, "%s\n", msg);
    } else if (strncmp(msg, "error: ", 7) == 0) {
        fprintf(out, "%s: %s\n", program, msg); /* no location: the program says who */
    } else {
        fprintf(out, "%s: error: %s\n", program, msg);
    }
}
