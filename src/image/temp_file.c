/*
 * Temporary files for staged PNGs: unnamed until committed where O_TMPFILE
 * works, named and guarded where it does not (image/temp_file.h).
 */
#define _GNU_SOURCE /* O_TMPFILE */

#include "image/temp_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The longest hidden name: a path the system can open, and its extra ".",
 * "." and "XXXXXX". */
#define HIDDEN_MAX (PATH_MAX + 16)

/* "DIR/.NAME.XXXXXX" for path "DIR/NAME" (DIR "." when path has no slash,
 * "" for "/NAME") into t, which has HIDDEN_MAX bytes; *dir_len is the length
 * of its folder part. False when the name does not fit. The name is made
 * in place, not allocated, so that committing a staged file asks for no
 * memory: a commit of several files must not fail after the first rename. */
static bool hidden_template(char t[HIDDEN_MAX], const char *path, size_t *dir_len)
{
    const char *slash = strrchr(path, '/');
    const char *name = (slash != NULL) ? slash + 1 : path;
    const char *dir = (slash != NULL) ? path : ".";
    size_t n = (slash != NULL) ? (size_t)(slash - path) : 1;
    *dir_len = n;
    if (n > PATH_MAX) {
        return false;
    }
    int len = snprintf(t, HIDDEN_MAX, "%.*s/.%s.XXXXXX", (int)n, dir, name);
    return len > 0 && len < HIDDEN_MAX;
}

#ifdef O_TMPFILE
/* Replace the trailing XXXXXX of t with six letters and digits drawn from
 * the clock, the process and the attempt number. */
static void fill_suffix(char *t, unsigned attempt)
{
    static const char digits[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t x = (uint64_t)ts.tv_nsec ^ ((uint64_t)ts.tv_sec << 30) ^ ((uint64_t)getpid() << 40) ^
                 ((uint64_t)attempt * 0x9e3779b97f4a7c15u);
    x ^= x >> 31; /* splitmix64's finaliser */
    x *= 0xbf58476d1ce4e5b9u;
    x ^= x >> 27;
    char *s = t + strlen(t) - 6;
    for (int i = 0; i < 6; i++, x /= 62) {
        s[i] = digits[x % 62];
    }
}

/* The name through which an unnamed file can be linked into a folder. */
static void proc_fd_path(char *buf, size_t n, int fd)
{
    snprintf(buf, n, "/proc/self/fd/%d", fd);
}

/* An unnamed file in the folder, or -1: *fallback says whether the
 * filesystem refused O_TMPFILE itself (then a named file is made instead)
 * rather than the folder being unusable (errno says why). */
static int open_unnamed(const char *t, size_t dir_len, bool *fallback)
{
    *fallback = getenv("RAST_TEST_NAMED_TEMP") != NULL;
    if (*fallback) {
        return -1;
    }
    char *dir = malloc(dir_len + 1);
    if (dir == NULL) {
        errno = ENOMEM;
        return -1;
    }
    memcpy(dir, t, dir_len);
    dir[dir_len] = '\0';
    int fd = open(dir_len == 0 ? "/" : dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
    int e = errno;
    free(dir);
    char link[64];
    if (fd >= 0) {
        proc_fd_path(link, sizeof link, fd);
        if (access(link, F_OK) == 0) {
            return fd;
        }
        close(fd); /* no /proc to link it through: take a name instead */
        *fallback = true;
        return -1;
    }
    *fallback = (e == EOPNOTSUPP || e == EISDIR || e == EINVAL);
    errno = e;
    return -1;
}
#endif

int temp_file_target(const char *path, char **target)
{
    struct stat sb;
    if (lstat(path, &sb) == 0 && S_ISLNK(sb.st_mode)) {
        *target = realpath(path, NULL);
        return *target != NULL ? 0 : errno;
    }
    *target = malloc(strlen(path) + 1);
    if (*target == NULL) {
        return ENOMEM;
    }
    strcpy(*target, path);
    return 0;
}

/* A named file, recorded in the guard before any signal can see it. */
static int create_named(char *t)
{
    sigset_t old;
    temp_guard_hold(&old);
    int fd = mkstemp(t);
    int e = errno;
    if (fd >= 0 && !temp_guard_add(t)) {
        unlink(t);
        close(fd);
        fd = -1;
        e = EMFILE; /* more named temporary files at once than the guard holds */
    }
    temp_guard_release(&old);
    errno = e;
    return fd;
}

int temp_file_create(rast_png_pending *p)
{
    p->fd = -1;
    p->temp = NULL;
    size_t dir_len = 0;
    char name[HIDDEN_MAX];
    if (!hidden_template(name, p->target, &dir_len)) {
        return ENAMETOOLONG; /* checked here, so the commit cannot meet it */
    }
#ifdef O_TMPFILE
    bool fallback = true;
    p->fd = open_unnamed(name, dir_len, &fallback);
    if (p->fd >= 0 || !fallback) {
        return p->fd >= 0 ? 0 : errno;
    }
#else
    (void)dir_len;
#endif
    char *t = malloc(strlen(name) + 1);
    if (t == NULL) {
        return ENOMEM;
    }
    strcpy(t, name);
    p->fd = create_named(t);
    if (p->fd < 0) {
        int e = errno;
        free(t);
        return e;
    }
    p->temp = t;
    return 0;
}

#ifdef O_TMPFILE
/* Link the unnamed file to a fresh hidden name beside the target, then
 * rename that over the target; on failure no name is left. */
static int link_and_rename(rast_png_pending *p)
{
    size_t dir_len = 0;
    char t[HIDDEN_MAX];
    if (!hidden_template(t, p->target, &dir_len)) {
        return ENAMETOOLONG;
    }
    char link[64];
    proc_fd_path(link, sizeof link, p->fd);
    int e = EEXIST;
    for (unsigned attempt = 0; attempt < 100 && e == EEXIST; attempt++) {
        fill_suffix(t, attempt);
        e = linkat(AT_FDCWD, link, AT_FDCWD, t, AT_SYMLINK_FOLLOW) == 0 ? 0 : errno;
    }
    if (e == 0 && rename(t, p->target) != 0) {
        e = errno;
        unlink(t);
    }
    return e;
}
#endif

int temp_file_commit(rast_png_pending *p)
{
    sigset_t old;
    temp_guard_hold(&old);
    int e = 0;
    if (p->temp != NULL) {
        e = rename(p->temp, p->target) == 0 ? 0 : errno;
        if (e != 0) {
            unlink(p->temp);
        }
        temp_guard_remove(p->temp);
    }
#ifdef O_TMPFILE
    else {
        e = link_and_rename(p);
    }
#endif
    temp_guard_release(&old);
    close(p->fd);
    p->fd = -1;
    free(p->temp);
    p->temp = NULL;
    return e;
}

void temp_file_discard(rast_png_pending *p)
{
    if (p->temp != NULL) {
        sigset_t old;
        temp_guard_hold(&old);
        unlink(p->temp);
        temp_guard_remove(p->temp);
        temp_guard_release(&old);
    }
    if (p->fd >= 0) {
        close(p->fd);
    }
    p->fd = -1;
    free(p->temp);
    p->temp = NULL;
}
