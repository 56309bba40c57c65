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
    "# notes' unit cube A..H (§3.2.1 example 1) and pyramid OBCD (§2.6), seen\n"
    "# through a perspective camera from the left, so that the pyramid shows its\n"
    "# faces OCD and BCD and the cube its faces on top, in front and on the left.\n"
    "# The cube is coloured by position: A(0,0,0) black, B(1,0,0) red, C(1,1,0)\n"
    "# yellow, D(0,1,0) green, E(0,1,1) cyan, F(0,0,1) blue, G(1,0,1) magenta,\n"
    "# H(1,1,1) white; red grows along x, green along y and blue along z. Black\n"
    "# and blue cannot stand out from the background (docs/scenes.md, the\n"
    "# contrast rule), so the corners are labelled; B is behind the cube.\n"
    "# The pyramid keeps its colours O white, B red, C green, D light blue.\n"
    "size 512 512\n"
    "background 0.08 0.08 0.1\n"
    "\n"
    "camera {\n"
    "    eye -1.5 2.4 4\n"
    "    at -0.2 0.55 0\n"
    "    up 0 1 0\n"
    "    near 1\n"
    "    far 10\n"
    "    fov 45\n"
    "}\n"
    "\n"
    "# The unit cube, moved so that A lies at (0.2, 0, -0.5).\n"
    "object cube {\n"
    "    color position\n"
    "    cull back\n"
    "    translate 0.2 0 -0.5\n"
    "}\n"
    "\n"
    "# The pyramid OBCD turned 45 degrees about the axis j + k through C (the\n"
    "# worked example of notes §2.6; its images O' = (0.5, 0.146, -0.146),\n"
    "# B' = (1.207, 0.646, -0.646), C' = C, D' = (1, 0.293, 0.707)), then moved\n"
    "# by (-1.5, 0, 0.3).\n"
    "object pyramid {\n"
    "    colors 1 1 1  1 0 0  0 1 0  #4d80ff\n"
    "    cull back\n"
    "    rotate 45 about 0 1 1 through 0 1 0\n"
    "    translate -1.5 0 0.3\n"
    "}\n"
    "\n"
    "# Labels: the titles, the corners of the cube that show (the world point is\n"
    "# the corner plus (0.2, 0, -0.5)) and the images of the pyramid's corners\n"
    "# (plus (-1.5, 0, 0.3)). A label's box stands up and to the right of its\n"
    "# point, so the labels of A, F, G and O' are given beside their corners, where\n"
    "# the box lies on the background.\n"
    "label \"3.2.1 ex.1: unit cube A..H (B behind)\" at -0.05 1.35 -0.5\n"
    "label \"2.6: OBCD turned 45 deg about j + k through C\" at -2 -0.3 0.3\n"
    "label \"A\" at 0.05 -0.05 -0.5\n"
    "label \"C\" at 1.2 1 -0.5\n"
    "label \"D\" at 0.2 1 -0.5\n"
    "label \"E\" at 0.2 1 0.5\n"
    "label \"F\" at 0.2 -0.18 0.5\n"
    "label \"G\" at 1.25 0 0.5\n"
    "label \"H\" at 1.2 1 0.5\n"
    "label \"O'\" at -1 -0.09 0.154\n"
    "label \"B'\" at -0.293 0.646 -0.346\n"
    "label \"C'\" at -1.5 1 0.3\n"
    "label \"D'\" at -0.5 0.293 1.007\n";

rast_status rast_scene_load_default(rast_scene *out, rast_error *err)
{
    return scene_load_text(default_scene_text, strlen(default_scene_text), "<default scene>", NULL,
                           out, err);
}
