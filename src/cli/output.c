/*
 * Where `rast render` writes its pictures: files, staged and committed
 * together (rast/image.h), or standard output for the one named "-".
 *
 * With an output on standard output, the other output (a file) is staged
 * first, the PNG is streamed, and only then is the file committed: a stream
 * that fails leaves the file as it was.
 */
#include "cli.h"

#include "rast/image.h"

#include <string.h>

bool cli_is_stdout(const char *path)
{
    return path != NULL && strcmp(path, "-") == 0;
}

bool cli_writes_stdout(const render_args *a)
{
    return cli_is_stdout(a->pic.output) || cli_is_stdout(a->pic.depth_out);
}

const char *cli_output_name(const char *path)
{
    return cli_is_stdout(path) ? "standard output" : path;
}

/* One picture to standard output: the colour when -o is "-", else the depth. */
static rast_status stream_stdout(const render_args *a, const rast_framebuffer *fb,
                                 rast_png_format format, double zr, rast_error *err)
{
    if (cli_is_stdout(a->pic.output)) {
        return rast_png_stream_rgba(stdout, "<stdout>", fb->width, fb->height, fb->rgba, format,
                                    a->pic.png_level, err);
    }
    return rast_png_stream_depth(stdout, "<stdout>", fb, zr, a->pic.png_level, err);
}

rast_status cli_write_frame(const render_args *a, const rast_framebuffer *fb,
                            rast_png_format format, double zr, rast_error *err)
{
    if (!cli_writes_stdout(a)) {
        return rast_png_write_frame(a->pic.output, a->pic.depth_out, fb, format, zr,
                                    a->pic.png_level, err);
    }
    rast_png_pending file;
    bool staged = false;
    rast_status st = RAST_OK;
    if (cli_is_stdout(a->pic.output) && a->pic.depth_out != NULL) {
        st = rast_png_stage_depth(&file, a->pic.depth_out, fb, zr, a->pic.png_level, err);
        staged = st == RAST_OK;
    } else if (!cli_is_stdout(a->pic.output)) {
        st = rast_png_stage_rgba(&file, a->pic.output, fb->width, fb->height, fb->rgba, format,
                                 a->pic.png_level, err);
        staged = st == RAST_OK;
    }
    if (st == RAST_OK) {
        st = stream_stdout(a, fb, format, zr, err);
    }
    if (staged && st == RAST_OK) {
        return rast_png_commit(&file, 1, err);
    }
    if (staged) {
        rast_png_discard(&file);
    }
    return st;
}
