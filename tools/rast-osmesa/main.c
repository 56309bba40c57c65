/*
 * rast-osmesa - the reference renderer: a rast scene drawn by OpenGL.
 *
 *     rast-osmesa [SCENE] -o OUT.png [--size WxH] [--rgb] [--depth-out D.png]
 *                 [--png-level N] [--verbose]
 *
 * It reads SCENE with rast's own parser (no SCENE: rast's embedded default
 * scene; "-": standard input), draws it with OSMesa (Mesa's llvmpipe) using
 * only OpenGL 1.x fixed-function calls (gl_scene.c), and writes the PNG the
 * way `rast render` does: RGBA8 unless --rgb, the same --size and
 * --png-level rules. Compare
 * the two pictures with rast-diff (docs/validation.md).
 *
 * Exit codes, as rast's: 0 ok, 1 scene or render error, 2 usage (an output
 * that is one of the scene's files, or both outputs one file, is a usage
 * error, found before drawing). A failed render writes nothing: the picture
 * is written only when complete, and the writer replaces the file
 * atomically.
 */
#include "gl_scene.h"

#include "args/args.h"
#include "args/picture.h"

#include "rast/image.h"
#include "rast/scene.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXIT_OK = 0, EXIT_RENDER = 1, EXIT_USAGE = 2 };

static const char usage_text[] =
    "usage: rast-osmesa [SCENE] -o OUT.png [options]\n"
    "\n"
    "Draw SCENE (a .scene file; - reads standard input; none draws the embedded\n"
    "default scene) with OpenGL through OSMesa, as a reference for rast render.\n"
    "\n"
    "options:\n"
    "  -o, --output OUT.png   where to write the image (required)\n"
    "  --size WxH             image size in pixels, overriding the scene's (1..16384)\n"
    "  --depth-out D.png      also write the depth buffer as 16-bit grey, near bright\n"
    "  --rgb                  write RGB instead of RGBA\n" RAST_ARGS_PNG_LEVEL_HELP
    "  -v, --verbose          print the renderer, Mesa's version, LP_NUM_THREADS and\n"
    "                         every GL call that builds a transform, on stderr\n"
    "  -h, --help             show this help and exit\n"
    "\n"
    "A failed render writes nothing and leaves an existing OUT.png untouched. An\n"
    "output that is the scene, a file it includes or reads, or the other output is\n"
    "refused (exit 2) before drawing.\n";

typedef struct osm_args {
    rast_picture_args pic; /* scene, -o, --size, ... (args/picture.h) */
    bool verbose;
} osm_args;

/* rast-osmesa's own option: -v, --verbose. */
static rast_option_result osm_option(const rast_picture_program *prog, int argc, char **argv,
                                     int *i)
{
    (void)argc;
    osm_args *a = prog->ctx;
    if (strcmp(argv[*i], "-v") == 0 || strcmp(argv[*i], "--verbose") == 0) {
        a->verbose = true;
        return RAST_OPTION_TAKEN;
    }
    return RAST_OPTION_NOT_MINE;
}

static rast_args_result parse_args(int argc, char **argv, osm_args *a)
{
    memset(a, 0, sizeof *a);
    const rast_picture_program prog = {"rast-osmesa", usage_text, osm_option, a};
    return rast_picture_args_parse(argc, argv, &prog, &a->pic);
}

/* ---- rendering ---- */

typedef struct osm_frame {
    OSMesaContext ctx;
    int width, height;
    uint8_t *rgba; /* width * height * 4, bottom row first (OSMESA_Y_UP) */
} osm_frame;

static rast_status frame_open(osm_frame *fr, int width, int height, rast_error *err)
{
    size_t pixels = 0;
    rast_status st = rast_image_check_size(width, height, "image", &pixels, err);
    if (st != RAST_OK) {
        return st;
    }
    fr->width = width;
    fr->height = height;
    fr->rgba = calloc(pixels, 4);
    if (fr->rgba == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for a %dx%d image", width, height);
    }
    /* RGBA, a 24-bit depth buffer, no stencil or accumulation buffer. */
    fr->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (fr->ctx == NULL || !OSMesaMakeCurrent(fr->ctx, fr->rgba, GL_UNSIGNED_BYTE, width, height)) {
        return rast_error_set(err, RAST_EINVAL, "cannot create a %dx%d OSMesa context", width,
                              height);
    }
    /* Row 0 of the buffer is the bottom row: window y up, as rast's
     * framebuffer (rast/image.h), so no flip is needed before the writer. */
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return RAST_OK;
}

static void frame_close(osm_frame *fr)
{
    if (fr->ctx != NULL) {
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(fr->ctx);
    }
    free(fr->rgba);
    memset(fr, 0, sizeof *fr);
}

static void print_renderer(void)
{
    const char *threads = getenv("LP_NUM_THREADS");
    fprintf(stderr, "rast-osmesa: GL_RENDERER %s\n", (const char *)glGetString(GL_RENDERER));
    fprintf(stderr, "rast-osmesa: GL_VERSION %s\n", (const char *)glGetString(GL_VERSION));
    fprintf(stderr, "rast-osmesa: LP_NUM_THREADS %s\n", threads != NULL ? threads : "unset");
}

/* OSMesa's depth words as rast's framebuffer holds depth: the 24-bit
 * values (the low bits of each 32-bit word), bottom row first. NULL (and no
 * error) when no depth picture was asked for. */
static rast_status read_depth(const osm_frame *fr, uint32_t **out, rast_error *err)
{
    GLint w = 0, h = 0, bytes = 0;
    void *buf = NULL;
    if (!OSMesaGetDepthBuffer(fr->ctx, &w, &h, &bytes, &buf) || buf == NULL || bytes != 4 ||
        w != fr->width || h != fr->height) {
        return rast_error_set(err, RAST_EINVAL, "cannot read OSMesa's depth buffer");
    }
    size_t n = (size_t)w * (size_t)h;
    uint32_t *depth = malloc(n * sizeof *depth);
    if (depth == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "out of memory for the depth image");
    }
    const uint32_t *raw = buf;
    for (size_t i = 0; i < n; i++) {
        depth[i] = raw[i] & 0xffffffu;
    }
    *out = depth;
    return RAST_OK;
}

/* Both PNGs go to temporary files and are renamed into place only when both
 * are complete (as in rast render), so a failed depth write leaves an
 * existing OUT.png as it was. */
static rast_status write_outputs(const osm_args *a, const rast_scene *sc, const osm_frame *fr,
                                 rast_error *err)
{
    uint32_t *depth = NULL;
    if (a->pic.depth_out != NULL) {
        rast_status st = read_depth(fr, &depth, err);
        if (st != RAST_OK) {
            return st;
        }
    }
    rast_framebuffer fb = {fr->width, fr->height, fr->rgba, depth};
    double zr = sc->viewport.zr <= 16777215.0 ? sc->viewport.zr : 16777215.0;
    rast_png_format format = a->pic.rgb ? RAST_PNG_RGB8 : RAST_PNG_RGBA8;
    rast_status st = rast_png_write_frame(a->pic.output, a->pic.depth_out, &fb, format, zr,
                                          a->pic.png_level, err);
    free(depth);
    return st;
}

static rast_status render(const osm_args *a, const rast_scene *sc, rast_error *err)
{
    osm_frame fr = {0};
    rast_status st = frame_open(&fr, sc->width, sc->height, err);
    if (st == RAST_OK) {
        if (a->verbose) {
            print_renderer();
        }
        st = gl_scene_draw(sc, a->verbose ? stderr : NULL, err);
    }
    if (st == RAST_OK) {
        st = write_outputs(a, sc, &fr, err);
    }
    frame_close(&fr);
    return st;
}

int main(int argc, char **argv)
{
    rast_png_remove_temps_on_signals();
    osm_args a;
    rast_args_result parsed = parse_args(argc, argv, &a);
    if (parsed != RAST_ARGS_RUN) {
        return rast_args_stop_code(parsed);
    }
    rast_error err = {0};
    rast_scene scene;
    bool clash = false;
    rast_status st =
        rast_picture_scene_load(&a.pic, "rast-osmesa", false, false, &scene, &clash, &err);
    if (clash) {
        return EXIT_USAGE;
    }
    if (st == RAST_OK) {
        st = render(&a, &scene, &err);
        rast_scene_free(&scene);
    }
    if (st != RAST_OK) {
        rast_error_report(stderr, "rast-osmesa", st, &err);
        return EXIT_RENDER;
    }
    if (a.verbose) {
        fprintf(stderr, "rast-osmesa: wrote %s\n", a.pic.output);
    }
    return EXIT_OK;
}
