/* Whole-file reading and relative paths for the scene reader (scene/files.h). */
#include "scene/files.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The system's reason for errno e, copied into why. */
static void scene_reason(int e, char *why, size_t why_size)
{
    if (why_size == 0) {
        return;
    }
    if (e == 0 || strerror_r(e, why, why_size) != 0) {
        snprintf(why, why_size, "read error");
    }
}

/* Read everything f holds into out; the caller has opened f. size is what
 * fstat said the file holds (0 when unknown): the buffer starts that large,
 * with room to see the end, so a file that does not grow is read without a
 * copy. */
static rast_status scene_read_stream(scene_mem *mem, FILE *f, size_t size, scene_text *out,
                                     char *why, size_t why_size)
{
    size_t cap = 0, len = 0;
    size_t first = (size < (size_t)RAST_SCENE_MAX_FILE_BYTES) ? size : RAST_SCENE_MAX_FILE_BYTES;
    char *data = NULL;
    for (;;) {
        size_t need = (cap == 0) ? first + 2 : len + 4096 + 1;
        if (cap - len < 2 && !scene_reserve(mem, (void **)&data, &cap, need, 1)) {
            free(data);
            return RAST_ENOMEM;
        }
        size_t got = fread(data + len, 1, cap - len - 1, f);
        len += got;
        if (len > (size_t)RAST_SCENE_MAX_FILE_BYTES) {
            free(data);
            snprintf(why, why_size, "the file is larger than %ld bytes",
                     (long)RAST_SCENE_MAX_FILE_BYTES);
            return RAST_ELIMIT;
        }
        if (got == 0) {
            break;
        }
    }
    if (ferror(f)) {
        scene_reason(errno, why, why_size);
        free(data);
        return RAST_EIO;
    }
    data[len] = '\0';
    out->data = data;
    out->len = len;
    return RAST_OK;
}

static scene_file_id scene_id_from_stat(const struct stat *sb)
{
    scene_file_id id = {true, (unsigned long long)sb->st_dev, (unsigned long long)sb->st_ino};
    return id;
}

/* Why a file of this type is not read; NULL for a regular file. A folder
 * keeps the system's own words. */
static const char *scene_refusal(mode_t mode)
{
    if (S_ISREG(mode)) {
        return NULL;
    }
    if (S_ISDIR(mode)) {
        return strerror(EISDIR);
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO (named pipe), not a regular file";
    }
    if (S_ISSOCK(mode)) {
        return "a socket, not a regular file";
    }
    if (S_ISCHR(mode) || S_ISBLK(mode)) {
        return "a device, not a regular file";
    }
    return "not a regular file";
}

/* Open path for reading only when it is a regular file. The open does not
 * wait (O_NONBLOCK: a FIFO with no writer would block it), the type is
 * checked on the open file itself, and only then is blocking mode restored
 * for the reads. Returns the descriptor (*sb its status), or -1 with why
 * filled. */
static int scene_open_regular(const char *path, struct stat *sb, char *why, size_t why_size)
{
    errno = 0;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        int e = errno;
        const char *refused = (stat(path, sb) == 0) ? scene_refusal(sb->st_mode) : NULL;
        if (refused != NULL) { /* a socket cannot be opened at all */
            snprintf(why, why_size, "%s", refused);
        } else {
            scene_reason(e, why, why_size);
        }
        return -1;
    }
    if (fstat(fd, sb) != 0) {
        scene_reason(errno, why, why_size);
        close(fd);
        return -1;
    }
    const char *refused = scene_refusal(sb->st_mode);
    if (refused != NULL) {
        snprintf(why, why_size, "%s", refused);
        close(fd);
        return -1;
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
        scene_reason(errno, why, why_size);
        close(fd);
        return -1;
    }
    return fd;
}

/* Standard input is a regular file when it was redirected from one; then
 * it has an identity like any other file. */
static scene_file_id scene_stdin_id(void)
{
    struct stat sb;
    scene_file_id none = {false, 0, 0};
    if (fstat(STDIN_FILENO, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        return none;
    }
    return scene_id_from_stat(&sb);
}

rast_status scene_read_file(scene_mem *mem, const char *path, bool allow_stdin, scene_text *out,
                            char *why, size_t why_size)
{
    out->data = NULL;
    out->len = 0;
    out->id = (scene_file_id){false, 0, 0};
    if (allow_stdin && strcmp(path, "-") == 0) {
        rast_status st = scene_read_stream(mem, stdin, 0, out, why, why_size);
        out->id = scene_stdin_id();
        return st;
    }
    struct stat sb;
    int fd = scene_open_regular(path, &sb, why, why_size);
    if (fd < 0) {
        return RAST_EIO;
    }
    size_t size = sb.st_size > 0 ? (size_t)sb.st_size : 0; /* a regular file's */
    FILE *f = fdopen(fd, "rb");
    if (f == NULL) {
        int e = errno;
        scene_reason(e, why, why_size);
        close(fd);
        /* Out of memory is not a file that cannot be read: a reader that
         * only warns about a missing file must still fail. */
        return e == ENOMEM ? RAST_ENOMEM : RAST_EIO;
    }
    errno = 0;
    rast_status st = scene_read_stream(mem, f, size, out, why, why_size);
    fclose(f);
    out->id = scene_id_from_stat(&sb);
    return st;
}

char *scene_path_join(scene_mem *mem, const char *base, const char *rel)
{
    const char *slash = (base[0] == '<') ? NULL : strrchr(base, '/');
    if (rel[0] == '/' || slash == NULL) {
        return scene_strdup(mem, rel);
    }
    size_t dir_len = (size_t)(slash - base) + 1;
    size_t rel_len = strlen(rel);
    char *out = scene_malloc(mem, dir_len + rel_len + 1);
    if (out != NULL) {
        memcpy(out, base, dir_len);
        memcpy(out + dir_len, rel, rel_len + 1);
    }
    return out;
}

scene_file_id scene_file_id_of(const char *path)
{
    struct stat sb;
    scene_file_id none = {false, 0, 0};
    if (path[0] == '<' || stat(path, &sb) != 0) {
        return none;
    }
    return scene_id_from_stat(&sb);
}
