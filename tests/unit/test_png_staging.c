/*
 * How a PNG reaches its target (rast/image.h): the staged file has no name
 * where O_TMPFILE works and a guarded hidden name where it does not; a
 * signal removes that name and still ends the process; a symbolic link is
 * written through; a stream gets the same bytes as a file.
 *
 * Run twice by ctest: as is, and with RAST_TEST_NAMED_TEMP=1 (named
 * temporary files everywhere, as on a filesystem without O_TMPFILE).
 */
#define _GNU_SOURCE /* O_TMPFILE, to ask the filesystem what to expect */

#include "check.h"

#include "rast/image.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[512];
static const uint8_t pixel[4] = {10, 20, 30, 255};

static const char *in_dir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
    return buf;
}

/* How many entries the folder holds (not counting . and ..). */
static int entries(void)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    int n = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    }
    closedir(d);
    return n;
}

/* Whether staging should be unnamed here: the filesystem takes O_TMPFILE
 * and the test did not ask for names. */
static bool expect_unnamed(void)
{
    if (getenv("RAST_TEST_NAMED_TEMP") != NULL) {
        return false;
    }
    int fd = open(dir, O_TMPFILE | O_WRONLY, 0600);
    if (fd >= 0) {
        close(fd);
    }
    return fd >= 0;
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    unsigned char *buf = malloc(1 << 16);
    assert_non_null(buf);
    *n = fread(buf, 1, 1 << 16, f);
    fclose(f);
    return buf;
}

/* A staged file is either unnamed (the folder stays empty) or under its
 * hidden name, and the commit leaves only the target. */
static void staged_file_is_unnamed_or_hidden(void **state)
{
    (void)state;
    char path[600];
    in_dir(path, sizeof path, "staged.png");
    rast_png_pending p;
    assert_ok(
        rast_png_stage_rgba(&p, path, 1, 1, pixel, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT, NULL));
    assert_true(p.fd >= 0);
    if (expect_unnamed()) {
        assert_null(p.temp);
        assert_int_equal(entries(), 0);
    } else {
        assert_non_null(p.temp);
        assert_non_null(strstr(p.temp, "/.staged.png."));
        assert_int_equal(access(p.temp, F_OK), 0);
        assert_int_equal(entries(), 1);
    }
    assert_ok(rast_png_commit(&p, 1, NULL));
    assert_int_equal(entries(), 1);
    assert_int_equal(access(path, F_OK), 0);
    assert_int_equal(unlink(path), 0);
}

/* A discarded file leaves nothing, named or not. */
static void discarded_file_leaves_nothing(void **state)
{
    (void)state;
    char path[600];
    in_dir(path, sizeof path, "dropped.png");
    rast_png_pending p;
    assert_ok(
        rast_png_stage_rgba(&p, path, 1, 1, pixel, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT, NULL));
    rast_png_discard(&p);
    assert_int_equal(p.fd, -1);
    assert_int_equal(entries(), 0);
}

/* In a child: stage a file, then take sig (the guard is installed). The
 * child must die of sig itself, and leave no file. */
static void signal_removes_named_file(int sig)
{
    char path[600];
    in_dir(path, sizeof path, "killed.png");
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        rast_png_remove_temps_on_signals();
        rast_png_pending p;
        if (rast_png_stage_rgba(&p, path, 1, 1, pixel, RAST_PNG_RGBA8, RAST_PNG_LEVEL_DEFAULT,
                                NULL) != RAST_OK) {
            _exit(3);
        }
        raise(sig);
        _exit(4); /* the signal did not end the process */
    }
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFSIGNALED(status));
    assert_int_equal(WTERMSIG(status), sig);
    assert_int_equal(entries(), 0);
}

static void sigint_sigterm_sighup_sigpipe_leave_nothing(void **state)
{
    (void)state;
    signal_removes_named_file(SIGINT);
    signal_removes_named_file(SIGTERM);
    signal_removes_named_file(SIGHUP);
    signal_removes_named_file(SIGPIPE);
}

/* A signal the program ignores stays ignored. */
static void ignored_signal_stays_ignored(void **state)
{
    (void)state;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        signal(SIGHUP, SIG_IGN);
        rast_png_remove_temps_on_signals();
        raise(SIGHUP);
        _exit(0);
    }
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
}

/* Writing to a symbolic link replaces the file it leads to; the link stays.
 * A link that leads nowhere is refused and creates nothing. */
static void symbolic_link_is_written_through(void **state)
{
    (void)state;
    char real[600], link[600], dangling[600];
    in_dir(real, sizeof real, "real.png");
    in_dir(link, sizeof link, "link.png");
    in_dir(dangling, sizeof dangling, "dangling.png");
    FILE *f = fopen(real, "w");
    assert_non_null(f);
    fputs("old\n", f);
    fclose(f);
    assert_int_equal(symlink("real.png", link), 0);
    assert_ok(rast_png_write_rgba(link, 1, 1, pixel, RAST_PNG_RGBA8, NULL));
    struct stat sb;
    assert_int_equal(lstat(link, &sb), 0);
    assert_true(S_ISLNK(sb.st_mode));
    rast_image img;
    assert_ok(rast_png_read(real, &img, NULL));
    assert_int_equal(img.rgba[0], 10);
    rast_image_free(&img);

    assert_int_equal(symlink("nowhere/x.png", dangling), 0);
    rast_error err;
    assert_int_equal(rast_png_write_rgba(dangling, 1, 1, pixel, RAST_PNG_RGBA8, &err), RAST_EIO);
    assert_non_null(strstr(err.message, "symbolic link"));
    assert_int_equal(entries(), 3);
    unlink(real);
    unlink(link);
    unlink(dangling);
}

/* A stream gets exactly the bytes a file would. */
static void stream_matches_file(void **state)
{
    (void)state;
    uint32_t depth[6] = {0, 1, 2, 3, 4, 5};
    uint8_t rgba[24];
    for (int i = 0; i < 24; i++) {
        rgba[i] = (uint8_t)(i * 11);
    }
    rast_framebuffer fb = {3, 2, rgba, depth};
    char file[600], streamed[600];
    in_dir(file, sizeof file, "file.png");
    in_dir(streamed, sizeof streamed, "stream.png");
    for (int depth_too = 0; depth_too < 2; depth_too++) {
        FILE *out = fopen(streamed, "wb");
        assert_non_null(out);
        if (depth_too) {
            assert_ok(rast_png_write_depth(file, &fb, 5.0, NULL));
            assert_ok(
                rast_png_stream_depth(out, "<stdout>", &fb, 5.0, RAST_PNG_LEVEL_DEFAULT, NULL));
        } else {
            assert_ok(rast_png_write_rgba(file, 3, 2, rgba, RAST_PNG_RGB8, NULL));
            assert_ok(rast_png_stream_rgba(out, "<stdout>", 3, 2, rgba, RAST_PNG_RGB8,
                                           RAST_PNG_LEVEL_DEFAULT, NULL));
        }
        assert_int_equal(fclose(out), 0);
        size_t na = 0, nb = 0;
        unsigned char *a = slurp(file, &na), *b = slurp(streamed, &nb);
        assert_true(na > 8);
        assert_int_equal(na, nb);
        assert_memory_equal(a, b, na);
        free(a);
        free(b);
    }
    unlink(file);
    unlink(streamed);
}

static int make_dir(void **state)
{
    (void)state;
    char parent[400];
    snprintf(parent, sizeof parent, "%s/tests", RAST_BINARY_DIR);
    mkdir(parent, 0755);
    snprintf(dir, sizeof dir, "%s/png-staging-XXXXXX", parent);
    return mkdtemp(dir) == NULL ? -1 : 0;
}

static int remove_dir(void **state)
{
    (void)state;
    return rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(staged_file_is_unnamed_or_hidden),
        cmocka_unit_test(discarded_file_leaves_nothing),
        cmocka_unit_test(sigint_sigterm_sighup_sigpipe_leave_nothing),
        cmocka_unit_test(ignored_signal_stays_ignored),
        cmocka_unit_test(symbolic_link_is_written_through),
        cmocka_unit_test(stream_matches_file),
    };
    return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
