/* child.h: fork, run the driver, read the runs back from a temporary file.
 * Parent and child are the same program, so the records are the structs'
 * own bytes; the pointers in them are only flags and are replaced. */
#include "child.h"

#include "gl_run.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* What the child says first: whether it got the driver. */
typedef struct child_header {
    rast_status status;
    char message[RAST_ERROR_MAX];
    bench_driver driver;
} child_header;

static size_t picture_bytes(const bench_scene *bs)
{
    return (size_t)bs->scene.width * (size_t)bs->scene.height * 4;
}

/* The child's whole life. It leaves with _exit: the parent owns everything
 * it inherited (the scenes, stdio buffers), and Mesa's exit handlers belong
 * to a process that is going on. */
static _Noreturn void child_main(FILE *out, bench_renderer which, bench_scene *scenes, size_t n,
                                 int threads, int warmup, int frames, bool client_arrays)
{
    child_header h;
    memset(&h, 0, sizeof h);
    rast_error err = {0};
    bench_gl gl;
    h.status = bench_gl_start(&gl, which, threads, &h.driver, &err);
    snprintf(h.message, sizeof h.message, "%s", err.message);
    bool ok = fwrite(&h, sizeof h, 1, out) == 1;
    for (size_t i = 0; ok && h.status == RAST_OK && i < n; i++) {
        if (!scenes[i].loaded) {
            continue;
        }
        bench_gl_run(&gl, which, &scenes[i], warmup, frames, client_arrays);
        bench_run *run = &scenes[i].runs[which];
        ok = fwrite(run, sizeof *run, 1, out) == 1 &&
             (run->first == NULL || fwrite(run->first, picture_bytes(&scenes[i]), 1, out) == 1);
        free(run->first);
        run->first = NULL;
    }
    if (h.status == RAST_OK) {
        bench_gl_stop(&gl);
    }
    ok = fflush(out) == 0 && ok;
    _exit(ok ? 0 : 1);
}

static rast_status read_runs(FILE *in, bench_renderer which, bench_scene *scenes, size_t n,
                             rast_error *err)
{
    for (size_t i = 0; i < n; i++) {
        if (!scenes[i].loaded) {
            continue;
        }
        bench_run *run = &scenes[i].runs[which];
        if (fread(run, sizeof *run, 1, in) != 1) {
            memset(run, 0, sizeof *run);
            return rast_error_set(err, RAST_EIO, "the %s process gave no result for %s",
                                  bench_renderer_name(which), scenes[i].path);
        }
        if (run->first != NULL) {
            size_t bytes = picture_bytes(&scenes[i]);
            run->first = malloc(bytes);
            if (run->first == NULL || fread(run->first, bytes, 1, in) != 1) {
                free(run->first);
                run->first = NULL;
                return rast_error_set(err, RAST_EIO, "the %s process's picture of %s is cut short",
                                      bench_renderer_name(which), scenes[i].path);
            }
        }
    }
    return RAST_OK;
}

/* Wait for the child; an error unless it ended normally with status 0. */
static rast_status wait_child(pid_t pid, bench_renderer which, rast_error *err)
{
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return rast_error_set(err, RAST_EIO, "lost the %s process: %s",
                                  bench_renderer_name(which), strerror(errno));
        }
    }
    if (WIFSIGNALED(status)) {
        return rast_error_set(err, RAST_EIO, "the %s process died of signal %d",
                              bench_renderer_name(which), WTERMSIG(status));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return rast_error_set(err, RAST_EIO, "the %s process could not write its results",
                              bench_renderer_name(which));
    }
    return RAST_OK;
}

rast_status bench_child_run(bench_renderer which, bench_scene *scenes, size_t n, int threads,
                            int warmup, int frames, bool client_arrays, bench_driver *driver,
                            rast_error *err)
{
    memset(driver, 0, sizeof *driver);
    FILE *tmp = tmpfile();
    if (tmp == NULL) {
        return rast_error_set(err, RAST_EIO, "no temporary file for the %s results: %s",
                              bench_renderer_name(which), strerror(errno));
    }
    /* Nothing buffered may be written twice, once by each process. */
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        fclose(tmp);
        return rast_error_set(err, RAST_EIO, "cannot start the %s process: %s",
                              bench_renderer_name(which), strerror(errno));
    }
    if (pid == 0) {
        child_main(tmp, which, scenes, n, threads, warmup, frames, client_arrays);
    }
    rast_status st = wait_child(pid, which, err);
    child_header h;
    memset(&h, 0, sizeof h);
    if (st == RAST_OK) {
        rewind(tmp);
        if (fread(&h, sizeof h, 1, tmp) != 1) {
            st = rast_error_set(err, RAST_EIO, "the %s process said nothing",
                                bench_renderer_name(which));
        }
    }
    if (st == RAST_OK) {
        *driver = h.driver;
        st = h.status == RAST_OK ? read_runs(tmp, which, scenes, n, err)
                                 : rast_error_set(err, h.status, "%s", h.message);
    }
    fclose(tmp);
    return st;
}
