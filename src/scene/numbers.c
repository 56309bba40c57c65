/* Decimal numbers and hex colours (scene/numbers.h). */
#include "scene/numbers.h"

#include "scene/decimal.h"

#include <math.h>

static bool scene_is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* Length of the decimal number at s, by the grammar
 * [+-]? (D+ ('.' D*)? | '.' D+) ([eE] [+-]? D+)?, or 0. */
static size_t scene_number_length(const char *s, size_t n)
{
    size_t i = 0, digits = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        i++;
    }
    while (i < n && scene_is_digit(s[i])) {
        i++;
        digits++;
    }
    if (i < n && s[i] == '.') {
        i++;
        while (i < n && scene_is_digit(s[i])) {
            i++;
            digits++;
        }
    }
    if (digits == 0) {
        return 0;
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (j < n && (s[j] == '+' || s[j] == '-')) {
            j++;
        }
        size_t exp_digits = 0;
        while (j < n && scene_is_digit(s[j])) {
            j++;
            exp_digits++;
        }
        if (exp_digits > 0) {
            i = j;
        }
    }
    return i;
}

scene_num scene_parse_double(const char *s, size_t n, double *out, size_t *used)
{
    size_t len = scene_number_length(s, n);
    *used = len;
    if (len == 0) {
        return SCENE_NUM_BAD;
    }
    /* A number this long has more digits than a double can tell apart. */
    if (len >= SCENE_DECIMAL_MAX) {
        return SCENE_NUM_RANGE;
    }
    /* Too small for a double reads as 0 (1e-999), as strtod has it. */
    double v = scene_decimal_to_double(s, len);
    if (!isfinite(v)) {
        return SCENE_NUM_RANGE;
    }
    *out = v;
    return SCENE_NUM_OK;
}

scene_num scene_parse_long(const char *s, size_t n, long limit, long *out)
{
    size_t i = 0;
    bool negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        negative = (s[i] == '-');
        i++;
    }
    if (i == n) {
        return SCENE_NUM_BAD;
    }
    long v = 0;
    bool over = false;
    for (; i < n; i++) {
        if (!scene_is_digit(s[i])) {
            return SCENE_NUM_BAD;
        }
        if (!over) {
            v = v * 10 + (s[i] - '0');
            over = (v > limit);
        }
    }
    if (over) {
        return SCENE_NUM_RANGE;
    }
    *out = negative ? -v : v;
    return SCENE_NUM_OK;
}

static int scene_hex_value(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

bool scene_parse_hex_color(const char *s, size_t n, double rgba[4])
{
    if ((n != 7 && n != 9) || s[0] != '#') {
        return false;
    }
    rgba[3] = 1.0;
    for (size_t k = 0; 1 + 2 * k < n; k++) {
        int hi = scene_hex_value(s[1 + 2 * k]);
        int lo = scene_hex_value(s[2 + 2 * k]);
        if (hi < 0 || lo < 0) {
            return false;
        }
        rgba[k] = (double)(hi * 16 + lo) / 255.0;
    }
    return true;
}
