/*
 * The lighting statements and their tables (scene/statements.h): the
 * `light` block and the global `ambient` of the main scene file, and an
 * object's `material` block. What they mean is OpenGL 2.1 §2.14.1, as
 * docs/scene-format.md ("Lighting") says; the pipeline's lighting.c
 * computes it.
 */
#include "scene/lighting.h"

#include <math.h>
#include <string.h>

/* `WORD R G B [A]` or `WORD #rrggbb[aa]`: a colour statement's argument. */
static rast_status scene_color_arg(scene_parser *p, const scene_call *c, rast_color *out)
{
    rast_status s = RAST_OK;
    if (c->argc == 2) {
        s = scene_arg_count(p, c->st, c->argc, 3, 4, c->row->usage);
    }
    return (s != RAST_OK) ? s : scene_arg_color(p, &c->st->tok[1], c->argc, out);
}

/* ---- the light block ---- */

enum {
    LIGHT_DIRECTIONAL,
    LIGHT_POINT,
    LIGHT_AMBIENT,
    LIGHT_DIFFUSE,
    LIGHT_SPECULAR,
    LIGHT_ATT,
    LIGHT_ROWS
};

typedef struct scene_light_ctx {
    rast_light light;
    scene_token seen[LIGHT_ROWS];
} scene_light_ctx;

static rast_status scene_light_directional(scene_parser *p, const scene_call *c)
{
    scene_light_ctx *l = c->ctx;
    rast_status s = scene_arg_vec3(p, &c->st->tok[1], &l->light.v);
    rast_vec3 d = l->light.v;
    if (s == RAST_OK && d.x == 0 && d.y == 0 && d.z == 0) {
        s = scene_fail_tok(p, &c->st->tok[1], RAST_EDEGENERATE,
                           "the direction towards a directional light cannot be zero");
    }
    l->light.kind = RAST_LIGHT_DIRECTIONAL;
    return s;
}

static rast_status scene_light_point(scene_parser *p, const scene_call *c)
{
    scene_light_ctx *l = c->ctx;
    l->light.kind = RAST_LIGHT_POINT;
    return scene_arg_vec3(p, &c->st->tok[1], &l->light.v);
}

static rast_status scene_light_ambient(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_light_ctx *)c->ctx)->light.ambient);
}

static rast_status scene_light_diffuse(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_light_ctx *)c->ctx)->light.diffuse);
}

static rast_status scene_light_specular(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_light_ctx *)c->ctx)->light.specular);
}

/* attenuation C L Q: each >= 0 (OpenGL refuses negative ones), not all 0. */
static rast_status scene_light_attenuation(scene_parser *p, const scene_call *c)
{
    rast_light *l = &((scene_light_ctx *)c->ctx)->light;
    double k[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++) {
        const scene_token *t = &c->st->tok[1 + i];
        rast_status s = scene_arg_number(p, t, &k[i]);
        if (s == RAST_OK && k[i] < 0) {
            s = scene_fail_tok(p, t, RAST_EINVAL,
                               "attenuation factors cannot be negative, found %g", k[i]);
        }
        if (s != RAST_OK) {
            return s;
        }
    }
    if (k[0] == 0 && k[1] == 0 && k[2] == 0) {
        return scene_fail_tok(p, &c->st->tok[1], RAST_EINVAL,
                              "attenuation 0 0 0 divides by zero: give C, L or Q above 0");
    }
    l->constant = k[0];
    l->linear = k[1];
    l->quadratic = k[2];
    return RAST_OK;
}

static const scene_statement light_rows[] = {
    [LIGHT_DIRECTIONAL] = {"directional",
                           3,
                           3,
                           SCENE_LINE,
                           "directional DX DY DZ",
                           scene_light_directional,
                           true,
                           NULL,
                           {0},
                           0,
                           NULL},
    [LIGHT_POINT] =
        {"point", 3, 3, SCENE_LINE, "point X Y Z", scene_light_point, true, NULL, {0}, 0, NULL},
    [LIGHT_AMBIENT] = {"ambient",
                       1,
                       4,
                       SCENE_LINE,
                       "ambient R G B [A] | ambient #rrggbb[aa]",
                       scene_light_ambient,
                       true,
                       NULL,
                       {0},
                       0,
                       NULL},
    [LIGHT_DIFFUSE] = {"diffuse",
                       1,
                       4,
                       SCENE_LINE,
                       "diffuse R G B [A] | diffuse #rrggbb[aa]",
                       scene_light_diffuse,
                       true,
                       NULL,
                       {0},
                       0,
                       NULL},
    [LIGHT_SPECULAR] = {"specular",
                        1,
                        4,
                        SCENE_LINE,
                        "specular R G B [A] | specular #rrggbb[aa]",
                        scene_light_specular,
                        true,
                        NULL,
                        {0},
                        0,
                        NULL},
    [LIGHT_ATT] = {"attenuation",
                   3,
                   3,
                   SCENE_LINE,
                   "attenuation C L Q",
                   scene_light_attenuation,
                   true,
                   NULL,
                   {0},
                   0,
                   NULL},
};
const scene_table scene_light_table =
    SCENE_TABLE("In a light block", "in a light block", light_rows);
_Static_assert(sizeof light_rows / sizeof light_rows[0] == LIGHT_ROWS, "a row for each LIGHT_");

/* Each statement once; a light is directional or a point, not both. */
static rast_status scene_light_before(scene_parser *p, const scene_call *call)
{
    scene_light_ctx *l = call->ctx;
    size_t row = scene_row_index(&scene_light_table, call->row);
    size_t other = (row == LIGHT_POINT) ? LIGHT_DIRECTIONAL : LIGHT_POINT;
    const scene_token *w = &call->st->tok[0];
    if ((row == LIGHT_POINT || row == LIGHT_DIRECTIONAL) && l->seen[other].line != 0) {
        return scene_fail_tok(p, w, RAST_EPARSE,
                              "a light is 'directional' or 'point', not both ('%s' is at line %d)",
                              light_rows[other].word, l->seen[other].line);
    }
    return scene_given_once(p, call, &scene_light_table, l->seen, " in this light");
}

static const scene_block scene_light_block = {
    "light",
    "in a light block",
    "a light block",
    {&scene_light_table, NULL},
    NULL,
    scene_light_before,
    NULL,
};

rast_status scene_parse_light(scene_parser *p, const scene_call *call)
{
    scene_token open = call->st->tok[0];
    rast_lighting *lit = &p->scene->lighting;
    if (lit->light_count >= RAST_SCENE_MAX_LIGHTS) {
        return scene_fail_tok(p, &open, RAST_ELIMIT, "a scene has at most %d lights",
                              RAST_SCENE_MAX_LIGHTS);
    }
    scene_light_ctx l;
    memset(&l, 0, sizeof l);
    l.light = rast_light_default();
    l.light.loc = scene_loc_of(p, &open);
    rast_status s = scene_parse_block(p, call->lx, &open, &scene_light_block, &l);
    if (s == RAST_OK) {
        lit->lights[lit->light_count++] = l.light;
    }
    return s;
}

rast_status scene_parse_global_ambient(scene_parser *p, const scene_call *call)
{
    return scene_color_arg(p, call, &p->scene->lighting.ambient);
}

rast_status scene_parse_two_sided(scene_parser *p, const scene_call *call)
{
    static const char *const onoff[] = {"off", "on", NULL};
    int choice = 0;
    rast_status s = scene_arg_choice(p, &call->st->tok[1], onoff, "'two-sided'", &choice);
    p->scene->lighting.two_sided = (choice == 1);
    return s;
}

/* ---- the material block ---- */

enum { MAT_AMBIENT, MAT_DIFFUSE, MAT_SPECULAR, MAT_EMISSION, MAT_SHININESS, MAT_ROWS };

typedef struct scene_material_ctx {
    rast_material *m;
    scene_token seen[MAT_ROWS];
} scene_material_ctx;

static rast_status scene_mat_ambient(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_material_ctx *)c->ctx)->m->ambient);
}

static rast_status scene_mat_diffuse(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_material_ctx *)c->ctx)->m->diffuse);
}

static rast_status scene_mat_specular(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_material_ctx *)c->ctx)->m->specular);
}

static rast_status scene_mat_emission(scene_parser *p, const scene_call *c)
{
    return scene_color_arg(p, c, &((scene_material_ctx *)c->ctx)->m->emission);
}

rast_status scene_arg_shininess(scene_parser *p, const scene_token *t, double *out)
{
    double v = 0;
    rast_status s = scene_arg_number(p, t, &v);
    if (s == RAST_OK && !(v >= 0 && v <= 128)) {
        s = scene_fail_tok(p, t, RAST_EINVAL,
                           "the shininess lies between 0 and 128 (OpenGL's range), found %g", v);
    }
    if (s == RAST_OK) {
        *out = v;
    }
    return s;
}

static rast_status scene_mat_shininess(scene_parser *p, const scene_call *c)
{
    return scene_arg_shininess(p, &c->st->tok[1], &((scene_material_ctx *)c->ctx)->m->shininess);
}

static const scene_statement material_rows[] = {
    [MAT_AMBIENT] = {"ambient",
                     1,
                     4,
                     SCENE_LINE,
                     "ambient R G B [A] | ambient #rrggbb[aa]",
                     scene_mat_ambient,
                     true,
                     NULL,
                     {0},
                     0,
                     NULL},
    [MAT_DIFFUSE] = {"diffuse",
                     1,
                     4,
                     SCENE_LINE,
                     "diffuse R G B [A] | diffuse #rrggbb[aa]",
                     scene_mat_diffuse,
                     true,
                     NULL,
                     {0},
                     0,
                     NULL},
    [MAT_SPECULAR] = {"specular",
                      1,
                      4,
                      SCENE_LINE,
                      "specular R G B [A] | specular #rrggbb[aa]",
                      scene_mat_specular,
                      true,
                      NULL,
                      {0},
                      0,
                      NULL},
    [MAT_EMISSION] = {"emission",
                      1,
                      4,
                      SCENE_LINE,
                      "emission R G B [A] | emission #rrggbb[aa]",
                      scene_mat_emission,
                      true,
                      NULL,
                      {0},
                      0,
                      NULL},
    [MAT_SHININESS] = {"shininess",
                       1,
                       1,
                       SCENE_LINE,
                       "shininess S",
                       scene_mat_shininess,
                       true,
                       NULL,
                       {0},
                       0,
                       NULL},
};
const scene_table scene_material_table =
    SCENE_TABLE("In a material block", "in a material block", material_rows);
_Static_assert(sizeof material_rows / sizeof material_rows[0] == MAT_ROWS, "a row for each MAT_");

static rast_status scene_material_before(scene_parser *p, const scene_call *call)
{
    scene_material_ctx *m = call->ctx;
    return scene_given_once(p, call, &scene_material_table, m->seen, " in this material");
}

static const scene_block scene_material_block = {
    "material",
    "in a material block",
    "a material block",
    {&scene_material_table, NULL},
    NULL,
    scene_material_before,
    NULL,
};

rast_status scene_parse_material(scene_parser *p, const scene_call *call, rast_material *m,
                                 bool *colors_material)
{
    scene_token open = call->st->tok[0];
    scene_material_ctx c;
    memset(&c, 0, sizeof c);
    c.m = m;
    rast_status s = scene_parse_block(p, call->lx, &open, &scene_material_block, &c);
    /* The vertex colours stay the ambient and diffuse colour unless the
     * block gives one of them. */
    *colors_material = c.seen[MAT_AMBIENT].line == 0 && c.seen[MAT_DIFFUSE].line == 0;
    return s;
}
