/*
 * render_default.c - a program of another project that uses librast: it
 * renders rast's embedded default scene through the public API
 * (rast/scene.h, rast/pipeline.h, rast/image.h) and writes it as RGBA PNG.
 *
 *   render_default OUT.png
 */
#include <rast/image.h>
#include <rast/pipeline.h>
#include <rast/scene.h>

#include <stdio.h>

static rast_status render_to(const char *path, rast_error *err)
{
    rast_scene scene;
    rast_status st = rast_scene_load_default(&scene, err);
    if (st == RAST_OK) {
        rast_framebuffer fb = {0};
        st = rast_framebuffer_init(&fb, scene.width, scene.height, err);
        rast_render_options opt = {0};
        rast_render_stats stats;
        if (st == RAST_OK) {
            st = rast_render(&scene, &fb, &opt, &stats, err);
        }
        if (st == RAST_OK) {
            st = rast_png_write_rgba(path, fb.width, fb.height, fb.rgba, RAST_PNG_RGBA8, err);
        }
        rast_framebuffer_free(&fb);
    }
    rast_scene_free(&scene);
    return st;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: render_default OUT.png\n");
        return 2;
    }
    rast_error err;
    rast_status st = render_to(argv[1], &err);
    if (st != RAST_OK) {
        rast_error_report(stderr, "render_default", st, &err);
        return 1;
    }
    return 0;
}
