/* scene_dir.h: the folder of bench scenes, in the build tree or installed. */
#include "scene_dir.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Set by tools/rast-bench/CMakeLists.txt; these keep the file readable on
 * its own. */
#ifndef RAST_SOURCE_DIR
#define RAST_SOURCE_DIR "."
#endif
#ifndef RAST_BUILD_BIN_DIR
#define RAST_BUILD_BIN_DIR "./bin"
#endif
#ifndef RAST_BENCH_BIN_TO_SCENES
#define RAST_BENCH_BIN_TO_SCENES "../share/rast/scenes/bench"
#endif
#ifndef RAST_BENCH_INSTALLED_SCENES
#define RAST_BENCH_INSTALLED_SCENES "/usr/local/share/rast/scenes/bench"
#endif

/* buf = a, b and c one after another. */
static rast_status put3(char *buf, size_t size, rast_error *err, const char *a, const char *b,
                        const char *c)
{
    int n = snprintf(buf, size, "%s%s%s", a, b, c);
    if (n < 0 || (size_t)n >= size) {
        return rast_error_set(err, RAST_EINVAL, "the folder of bench scenes is too long: %s%s%s", a,
                              b, c);
    }
    return RAST_OK;
}

/* The folder this program's file is in (Linux names it in /proc), or false
 * when it cannot be told. */
static bool program_folder(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size);
    if (n <= 0 || (size_t)n >= size) {
        return false;
    }
    buf[n] = '\0';
    char *slash = strrchr(buf, '/');
    if (slash == NULL) {
        return false;
    }
    *slash = '\0';
    return true;
}

/* Whether two paths name the same existing folder (by device and inode,
 * so links and spellings do not matter). */
static bool same_folder(const char *a, const char *b)
{
    struct stat sa;
    struct stat sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

rast_status bench_scene_dir(char *buf, size_t size, rast_error *err)
{
    const char *env = getenv("RAST_BENCH_SCENES");
    if (env != NULL && *env != '\0') {
        return put3(buf, size, err, env, "", "");
    }
    char bin[4096];
    if (!program_folder(bin, sizeof bin)) {
        return put3(buf, size, err, RAST_BENCH_INSTALLED_SCENES, "", "");
    }
    if (same_folder(bin, RAST_BUILD_BIN_DIR)) {
        return put3(buf, size, err, RAST_SOURCE_DIR, "/scenes/bench", "");
    }
    /* Each leading "../" of the path takes a folder off the program's. */
    const char *rel = RAST_BENCH_BIN_TO_SCENES;
    char *slash;
    while (strncmp(rel, "../", 3) == 0 && (slash = strrchr(bin, '/')) != NULL && slash != bin) {
        *slash = '\0';
        rel += 3;
    }
    return put3(buf, size, err, bin, "/", rel);
}
