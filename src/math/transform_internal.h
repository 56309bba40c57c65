/*
 * math/transform_internal.h - helpers shared by the transform sources
 * (translate_scale.c, rotate.c, reflect.c, align.c, rotation_recover.c,
 * camera.c) and the projection sources (parallel.c, perspective.c,
 * clip_volume.c), and rast-osmesa's GL transforms, which must make the same
 * choices. Not part of the public API.
 */
#ifndef RAST_MATH_TRANSFORM_INTERNAL_H
#define RAST_MATH_TRANSFORM_INTERNAL_H

#include "rast/mat.h"
#include "rast/status.h"
#include "rast/vec.h"

#include <math.h>
#include <stdbool.h>

/* sin and cos of an angle in degrees. Whole multiples of 90° give exact
 * 0 and ±1, so R_x(90) or a half turn has clean zeros instead of 6e-17. */
void rast_sincos_deg_(double angle_deg, double *s, double *c);

/* R_{θ,v} of notes §2.6 as a 3x3 block, for a unit axis (α, β, γ) and the
 * sine and cosine of θ. */
rast_mat3 rast_rotation_block_(rast_vec3 unit_axis, double s, double c);

/* A unit vector perpendicular to v (v not zero): v crossed with the
 * coordinate axis it is least aligned with (x, then y, then z on ties). The
 * half turn that aligns a direction with its opposite is about this axis;
 * the choice is the scene format's convention. */
rast_vec3 rast_unit_perpendicular_(rast_vec3 v);

/* a . T_p: a followed by the translation by p. */
rast_mat4 rast_then_translate_(rast_mat4 a, rast_vec3 p);

/* Store m in *out if every entry is finite. Finite inputs can still
 * overflow (a point at 1e200 squared); that is RAST_EINVAL, and *out is left
 * as it was, so no caller hands back an infinity or a NaN. */
static inline rast_status rast_store_finite_(rast_mat4 m, rast_mat4 *out)
{
    if (!rast_mat4_is_finite(m)) {
        return RAST_EINVAL;
    }
    *out = m;
    return RAST_OK;
}

/* The same for a point. */
static inline rast_status rast_store_finite_vec3_(rast_vec3 v, rast_vec3 *out)
{
    if (!rast_vec3_is_finite(v)) {
        return RAST_EINVAL;
    }
    *out = v;
    return RAST_OK;
}

/* A plane a x + b y + c z = d whose four numbers are finite. */
static inline bool rast_plane_is_finite_(rast_plane p)
{
    return isfinite(p.a) && isfinite(p.b) && isfinite(p.c) && isfinite(p.d);
}

/* A plane with a normal: (a, b, c) not all zero. */
static inline bool rast_plane_has_normal_(rast_plane p)
{
    return p.a != 0.0 || p.b != 0.0 || p.c != 0.0;
}

#endif
