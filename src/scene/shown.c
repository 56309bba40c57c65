/* Words from a file as messages quote them (scene/shown.h). */
#include "scene/shown.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Code points that print as nothing or as a blank. */
static bool shown_invisible(uint32_t c)
{
    static const uint32_t ranges[][2] = {
        {0x0080, 0x00A0}, {0x00AD, 0x00AD},   {0x034F, 0x034F},   {0x061C, 0x061C},
        {0x115F, 0x1160}, {0x1680, 0x1680},   {0x17B4, 0x17B5},   {0x180B, 0x180F},
        {0x2000, 0x200F}, {0x2028, 0x202F},   {0x205F, 0x206F},   {0x3000, 0x3000},
        {0x3164, 0x3164}, {0xFE00, 0xFE0F},   {0xFEFF, 0xFEFF},   {0xFFA0, 0xFFA0},
        {0xFFF0, 0xFFFB}, {0x1D173, 0x1D17A}, {0xE0000, 0xE0FFF},
    };
    for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
        if (c >= ranges[i][0] && c <= ranges[i][1]) {
            return true;
        }
    }
    return false;
}

/* The length of the valid UTF-8 sequence at s[0..n) that starts with a
 * byte of 0x80 or more, and its code point; 0 when it is not valid (cut
 * short, overlong, a surrogate, past U+10FFFF). */
static size_t shown_utf8(const unsigned char *s, size_t n, uint32_t *cp)
{
    size_t len = (s[0] >= 0xF0) ? 4 : (s[0] >= 0xE0) ? 3 : (s[0] >= 0xC0) ? 2 : 0;
    if (len == 0 || s[0] > 0xF4 || len > n) {
        return 0;
    }
    uint32_t c = s[0] & (0x7F >> len);
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80) {
            return 0;
        }
        c = (c << 6) | (s[i] & 0x3F);
    }
    static const uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < least[len] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
        return 0;
    }
    *cp = c;
    return len;
}

/* The first `most` bytes of s[0..n) into buf, which has room for 4 for
 * each and the NUL. */
static const char *shown_quote(const char *s, size_t n, size_t most, char *buf, size_t size)
{
    const unsigned char *u = (const unsigned char *)s;
    size_t limit = (n < most) ? n : most;
    size_t out = 0;
    for (size_t i = 0; i < limit;) {
        uint32_t cp = 0;
        size_t len = (u[i] < 0x80) ? 1 : shown_utf8(u + i, n - i, &cp);
        if (len > limit - i && len > 1) {
            break; /* a whole character, or none of it */
        }
        if (len == 1 && u[i] >= 0x20 && u[i] != 0x7F) {
            buf[out++] = s[i];
        } else if (len <= 1) {
            out += (size_t)snprintf(buf + out, size - out, "\\x%02X", u[i]);
            len = 1;
        } else if (shown_invisible(cp)) {
            out += (size_t)snprintf(buf + out, size - out, "<U+%04X>", (unsigned)cp);
        } else {
            for (size_t k = 0; k < len; k++) {
                buf[out++] = s[i + k];
            }
        }
        i += len;
    }
    buf[out] = '\0';
    return buf;
}

const char *scene_shown(const char *s, size_t n, char *buf)
{
    return shown_quote(s, n, SCENE_SHOWN_BYTES, buf, SCENE_SHOWN_SIZE);
}

const char *scene_shown_path(const char *path, char *buf)
{
    return shown_quote(path, strlen(path), SCENE_SHOWN_PATH_BYTES, buf, SCENE_SHOWN_PATH_SIZE);
}
