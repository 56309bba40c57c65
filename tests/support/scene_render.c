/* One frame of a scene built in code (see scene_render.h). */
#include "scene_render.h"

#include "check.h"
#include "scene_build.h"

void scene_render(const rast_scene *s, rast_framebuffer *fb, rast_render_stats *st)
{
    rast_error err;
    assert_ok(rast_framebuffer_init(fb, s->width, s->height, &err));
    assert_ok(rast_render(s, fb, NULL, st, &err));
}

void scene_render_free(rast_scene *s, rast_framebuffer *fb)
{
    rast_framebuffer_free(fb);
    scene_build_free(s);
}

void scene_from_text(const char *text, rast_scene *s)
{
    rast_error err = {0};
    rast_status st = rast_scene_load_string(text, "t.scene", s, &err);
    if (st != RAST_OK) {
        print_error("%s\n", err.message);
    }
    assert_ok(st);
}
