/*
 * rast render --stages DIR: the stage pictures (rast/stages.h).
 *
 * Into DIR go world.scene and cube.scene, the scenes derived from the one
 * rendered, and the pictures world.png and cube.png that rast draws of
 * them (each scene is read back from its file, so the picture is exactly
 * what `rast render world.scene` gives and what rast-osmesa can draw too),
 * window.png (the picture with the viewport's outline) and depth.png (the
 * z-buffer as distance from the eye, near bright). Everything is staged and
 * then renamed into place together: a failure leaves DIR as it was.
 */
#include "cli.h"

#include "rast/image.h"
#include "rast/stages.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { STAGE_PNGS = 4, STAGE_SCENES = 2 };

typedef struct stage_files {
    char dir[4096];
    char scene[STAGE_SCENES][4200], temp[STAGE_SCENES][4200];
    rast_png_pending png[STAGE_PNGS];
    int staged;
} stage_files;

static rast_status path_in(const stage_files *f, const char *name, char *out, size_t size,
                           rast_error *err)
{
    if ((size_t)snprintf(out, size, "%s/%s", f->dir, name) >= size) {
        return rast_error_set(err, RAST_EINVAL, "error: --stages: the folder name is too long");
    }
    return RAST_OK;
}

static rast_status make_dir(const char *dir, rast_error *err)
{
    if (mkdir(dir, 0777) == 0 || errno == EEXIST) {
        struct stat st;
        if (stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) {
            return RAST_OK;
        }
        return rast_error_set(err, RAST_EIO, "error: --stages: '%s' is not a folder", dir);
    }
    return rast_error_set(err, RAST_EIO, "error: --stages: cannot make the folder '%s': %s", dir,
                          strerror(errno));
}

/* Write a derived scene into its temporary file. */
static rast_status write_scene(const rast_scene *scene, const char *name, const char *temp,
                               bool cube, rast_error *err)
{
    FILE *out = fopen(temp, "w");
    if (out == NULL) {
        return rast_error_set(err, RAST_EIO, "error: cannot write '%s': %s", temp, strerror(errno));
    }
    rast_status st = cube ? rast_stage_cube_scene(scene, name, out, err)
                          : rast_stage_world_scene(scene, name, out, err);
    if (fclose(out) != 0 && st == RAST_OK) {
        st = rast_error_set(err, RAST_EIO, "error: cannot write '%s': %s", temp, strerror(errno));
    }
    return st;
}

/* Render the scene in file `path` and stage its picture as `target`. */
static rast_status render_staged(const char *path, const char *target, const render_args *a,
                                 rast_png_pending *out, rast_error *err)
{
    rast_scene derived;
    rast_status st = rast_scene_load_file(path, &derived, err);
    if (st != RAST_OK) {
        return st;
    }
    rast_framebuffer fb;
    st = rast_framebuffer_init(&fb, derived.width, derived.height, err);
    if (st == RAST_OK) {
        rast_render_options opt = {0};
        opt.threads = a->threads;
        st = rast_render(&derived, &fb, &opt, NULL, err);
        if (st == RAST_OK) {
            st = rast_png_stage_rgba(out, target, fb.width, fb.height, fb.rgba, RAST_PNG_RGBA8,
                                     a->pic.png_level, err);
        }
        rast_framebuffer_free(&fb);
    }
    rast_scene_free(&derived);
    return st;
}

/* window.png and depth.png, from the frame just drawn. */
static rast_status stage_frame_pictures(stage_files *f, const render_args *a,
                                        const rast_scene *scene, const rast_framebuffer *fb,
                                        rast_error *err)
{
    char path[4200];
    size_t bytes = 4 * (size_t)fb->width * (size_t)fb->height;
    rast_framebuffer copy = *fb;
    copy.rgba = malloc(bytes);
    if (copy.rgba == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the stage pictures");
    }
    memcpy(copy.rgba, fb->rgba, bytes);
    static const uint8_t outline[4] = {255, 220, 50, 255};
    rast_stage_viewport_outline(scene, &copy, outline);
    rast_status st = path_in(f, "window.png", path, sizeof path, err);
    if (st == RAST_OK) {
        st = rast_png_stage_rgba(&f->png[f->staged], path, fb->width, fb->height, copy.rgba,
                                 RAST_PNG_RGBA8, a->pic.png_level, err);
        f->staged += st == RAST_OK;
    }
    if (st == RAST_OK) {
        st = rast_stage_depth_image(scene, fb, copy.rgba, err);
    }
    if (st == RAST_OK) {
        st = path_in(f, "depth.png", path, sizeof path, err);
    }
    if (st == RAST_OK) {
        st = rast_png_stage_rgba(&f->png[f->staged], path, fb->width, fb->height, copy.rgba,
                                 RAST_PNG_RGBA8, a->pic.png_level, err);
        f->staged += st == RAST_OK;
    }
    free(copy.rgba);
    return st;
}

static rast_status stage_all(stage_files *f, const render_args *a, const rast_scene *scene,
                             const rast_framebuffer *fb, rast_error *err)
{
    static const char *const names[STAGE_SCENES] = {"world", "cube"};
    const char *name = a->pic.scene != NULL ? a->pic.scene : "the default scene";
    rast_status st = make_dir(f->dir, err);
    for (int i = 0; st == RAST_OK && i < STAGE_SCENES; i++) {
        char file[64], png[4200];
        snprintf(file, sizeof file, "%s.scene", names[i]);
        st = path_in(f, file, f->scene[i], sizeof f->scene[i], err);
        if (st == RAST_OK) {
            snprintf(file, sizeof file, ".%s.scene.partial", names[i]);
            st = path_in(f, file, f->temp[i], sizeof f->temp[i], err);
        }
        if (st == RAST_OK) {
            st = write_scene(scene, name, f->temp[i], i == 1, err);
        }
        if (st == RAST_OK) {
            snprintf(file, sizeof file, "%s.png", names[i]);
            st = path_in(f, file, png, sizeof png, err);
        }
        if (st == RAST_OK) {
            st = render_staged(f->temp[i], png, a, &f->png[f->staged], err);
            f->staged += st == RAST_OK;
        }
    }
    if (st == RAST_OK) {
        st = stage_frame_pictures(f, a, scene, fb, err);
    }
    return st;
}

rast_status cli_write_stages(const render_args *a, const rast_scene *scene,
                             const rast_framebuffer *fb, rast_error *err)
{
    stage_files *f = calloc(1, sizeof *f);
    if (f == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the stage pictures");
    }
    rast_status st = RAST_OK;
    if ((size_t)snprintf(f->dir, sizeof f->dir, "%s", a->stages) >= sizeof f->dir) {
        st = rast_error_set(err, RAST_EINVAL, "error: --stages: the folder name is too long");
    }
    if (st == RAST_OK) {
        st = stage_all(f, a, scene, fb, err);
    }
    if (st == RAST_OK) {
        st = rast_png_commit(f->png, (size_t)f->staged, err);
        f->staged = 0;
    }
    for (int i = 0; i < STAGE_SCENES; i++) {
        if (f->temp[i][0] == '\0') {
            continue;
        }
        if (st == RAST_OK && rename(f->temp[i], f->scene[i]) != 0) {
            st = rast_error_set(err, RAST_EIO, "error: cannot write '%s': %s", f->scene[i],
                                strerror(errno));
        }
        remove(f->temp[i]); /* gone already when renamed */
    }
    for (int i = 0; i < f->staged; i++) {
        rast_png_discard(&f->png[i]);
    }
    free(f);
    return st;
}
