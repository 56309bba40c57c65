/*
 * scene/lighting.h - the lighting statements (lighting.c): the `light`
 * block and the global `ambient` (main scene file), an object's `material`
 * block, and the tables of the two blocks. Not part of the public API.
 */
#ifndef RAST_SCENE_LIGHTING_H
#define RAST_SCENE_LIGHTING_H

#include "scene/statements.h"

#include "rast/scene.h"

#include <stdbool.h>

/* light { ... }: one more light, at most RAST_SCENE_MAX_LIGHTS. */
rast_status scene_parse_light(scene_parser *p, const scene_call *call);
/* ambient R G B [A]: the global ambient light. */
rast_status scene_parse_global_ambient(scene_parser *p, const scene_call *call);
/* two-sided on|off: GL_LIGHT_MODEL_TWO_SIDE. */
rast_status scene_parse_two_sided(scene_parser *p, const scene_call *call);
/* material { ... } into *m; *colors_material says whether the vertex
 * colours still stand for the ambient and diffuse colour (the block gave
 * neither). */
rast_status scene_parse_material(scene_parser *p, const scene_call *call, rast_material *m,
                                 bool *colors_material);
/* A shininess: a number in OpenGL's 0 .. 128. */
rast_status scene_arg_shininess(scene_parser *p, const scene_token *t, double *out);

#endif
