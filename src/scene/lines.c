/* Splitting a file into checked lines (scene/lexer.h). */
#include "scene/lexer.h"

#include <string.h>

void scene_lines_init(scene_lines *lr, const char *text, size_t len, const scene_file *file,
                      rast_error *err)
{
    lr->text = text;
    lr->len = len;
    /* A UTF-8 byte-order mark says nothing rast needs: columns count from
     * after it. */
    lr->pos = (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) ? 3 : 0;
    lr->line = 1;
    lr->file = file;
    lr->err = err;
}

/* Refuse bytes that do not belong in a text file: NUL, the control
 * characters other than tab, and a carriage return not ending the line. */
static rast_status scene_check_text(scene_lines *lr, const char *s, size_t n, int line_no)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        int col = (int)i + 1;
        if (c == '\0') {
            return scene_fail(lr->err, lr->file, line_no, col, RAST_EPARSE,
                              "this is not a text file (it contains a NUL byte)");
        }
        if (c == '\r' && i + 1 < n) {
            return scene_fail(lr->err, lr->file, line_no, col, RAST_EPARSE,
                              "carriage return in the middle of a line (lines must end in LF "
                              "or CRLF)");
        }
        if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
            return scene_fail(lr->err, lr->file, line_no, col, RAST_EPARSE,
                              "this is not a text file (control character 0x%02x)", c);
        }
    }
    return RAST_OK;
}

/* A UTF-16 (or UTF-32) file starts with its byte-order mark, FF FE or FE FF,
 * neither of which can start UTF-8 text. */
static bool scene_is_utf16(const scene_lines *lr)
{
    const unsigned char *u = (const unsigned char *)lr->text;
    return lr->pos == 0 && lr->len >= 2 &&
           ((u[0] == 0xFF && u[1] == 0xFE) || (u[0] == 0xFE && u[1] == 0xFF));
}

rast_status scene_lines_next(scene_lines *lr, const char **line, size_t *len, int *line_no,
                             bool *got)
{
    *got = false;
    if (lr->pos >= lr->len) {
        return RAST_OK;
    }
    if (scene_is_utf16(lr)) {
        return scene_fail(lr->err, lr->file, 1, 1, RAST_EPARSE,
                          "this file is UTF-16 text (it starts with a UTF-16 byte-order mark); "
                          "rast reads UTF-8 (ASCII is UTF-8)");
    }
    const char *start = lr->text + lr->pos;
    size_t rest = lr->len - lr->pos;
    const char *nl = memchr(start, '\n', rest);
    size_t n = (nl != NULL) ? (size_t)(nl - start) : rest;
    int here = lr->line;
    /* Look at no more than one character past the limit, so a huge binary
     * file is refused without scanning all of it. */
    size_t check = (n > RAST_SCENE_MAX_LINE) ? RAST_SCENE_MAX_LINE + 1 : n;
    rast_status st = scene_check_text(lr, start, check, here);
    if (st != RAST_OK) {
        return st;
    }
    if (n > 0 && start[n - 1] == '\r') {
        n--;
    }
    if (n > RAST_SCENE_MAX_LINE) {
        return scene_fail(lr->err, lr->file, here, RAST_SCENE_MAX_LINE + 1, RAST_ELIMIT,
                          "line is longer than %d characters", RAST_SCENE_MAX_LINE);
    }
    lr->pos += (nl != NULL) ? (size_t)(nl - start) + 1 : rest;
    lr->line++;
    *line = start;
    *len = n;
    *line_no = here;
    *got = true;
    return RAST_OK;
}
