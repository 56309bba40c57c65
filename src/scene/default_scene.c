/*
 * The embedded default scene (rast/scene.h): the same text as
 * scenes/default.scene, so `rast render` has something worth looking at
 * without a scene file. A test checks that both give the same model.
 */
#include "scene/loader.h"

#include "rast/scene.h"

#include <string.h>

static const char default_scene_text[] =
    "# The default scene (what `rast render` draws without a scene file): the\n"
    "# notes' unit cube A..H (§3.2.1 example 1) and pyramid OBCD (§2.6), each\n"
    "# coloured by where its vertices lie, seen through a perspective camera.\n"
    "size 512 512\n"
    "background 0.08 0.08 0.1\n"
    "\n"
    "camera {\n"
    "    eye 1.2 2.6 4\n"
    "    at -0.2 0.55 0\n"
    "    up 0 1 0\n"
    "    near 1\n"
    "    far 10\n"
    "    fov 45\n"
    "}\n"
    "\n"
    "# The unit cube: A(0,0,0) is black, B red, C yellow, ..., H(1,1,1) white.\n"
    "object cube {\n"
    "    color position\n"
    "    cull back\n"
    "    translate 0.2 0 -0.5\n"
    "}\n"
    "\n"
    "# The pyramid OBCD: O black, B red, C green, D blue; turned 45 degrees\n"
    "# about the axis j + k through C (the worked example of notes §2.6).\n"
    "object pyramid {\n"
    "    color position\n"
    "    cull back\n"
    "    rotate 45 about 0 1 1 through 0 1 0\n"
    "    translate -1.5 0 0.3\n"
    "}\n";

rast_status rast_scene_load_default(rast_scene *out, rast_error *err)
{
    return scene_load_text(default_scene_text, strlen(default_scene_text), "<default scene>", NULL,
                           out, err);
}
