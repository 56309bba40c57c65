/* Command-line pieces shared by the programs (see args/args.h). */
#include "args/args.h"

#include "rast/image.h"
#include "rast/scene.h"

#include <stddef.h>
#include <string.h>

bool rast_args_option(int argc, char **argv, int *i, const char *name, const char **value)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0 || (arg[n] != '\0' && arg[n] != '=')) {
        return false;
    }
    if (arg[n] == '=') {
        *value = arg + n + 1;
    } else {
        *value = (*i + 1 < argc) ? argv[++*i] : NULL;
    }
    return true;
}

/* A decimal number from lo to hi in the n characters at s. */
static bool digits(const char *s, size_t n, long lo, long hi, int *out)
{
    if (n == 0 || n > 9) {
        return false;
    }
    long v = 0;
    for (size_t k = 0; k < n; k++) {
        if (s[k] < '0' || s[k] > '9') {
            return false;
        }
        v = v * 10 + (s[k] - '0');
    }
    if (v < lo || v > hi) {
        return false;
    }
    *out = (int)v;
    return true;
}

bool rast_args_int(const char *s, long lo, long hi, int *out)
{
    return digits(s, strlen(s), lo, hi, out);
}

bool rast_args_png_level(const char *s, int *level)
{
    return rast_args_int(s, RAST_PNG_LEVEL_MIN, RAST_PNG_LEVEL_MAX, level);
}

bool rast_args_size(const char *s, int *width, int *height)
{
    const char *x = strchr(s, 'x');
    return x != NULL && digits(s, (size_t)(x - s), 1, RAST_IMAGE_MAX_SIZE, width) &&
           digits(x + 1, strlen(x + 1), 1, RAST_IMAGE_MAX_SIZE, height);
}
