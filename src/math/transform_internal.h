/*
 * math/transform_internal.h - helpers shared by the transform sources
 * (translate_scale.c, rotate.c, reflect.c, align.c, rotation_recover.c,
 * camera.c). Not part of the public API.
 */
#ifndef RAST_MATH_TRANSFORM_INTERNAL_H
#define RAST_MATH_TRANSFORM_INTERNAL_H

#include "rast/mat.h"
#include "rast/vec.h"

/* sin and cos of an angle in degrees. Whole multiples of 90° give exact
 * 0 and ±1, so R_x(90) or a half turn has clean zeros instead of 6e-17. */
void rast_sincos_deg_(double degrees, double *s, double *c);

/* R_{θ,v} of notes §2.6 as a 3x3 block, for a unit axis (α, β, γ) and the
 * sine and cosine of θ. */
rast_mat3 rast_rotation_block_(rast_vec3 unit_axis, double s, double c);

/* a . T_p: a followed by the translation by p. */
rast_mat4 rast_then_translate_(rast_mat4 a, rast_vec3 p);

#endif
