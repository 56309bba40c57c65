/*
 * math/angle_internal.h - the one step every degree form of an angle-giving
 * function shares: convert the radian twin's result on success. Not part of
 * the public API.
 */
#ifndef RAST_MATH_ANGLE_INTERNAL_H
#define RAST_MATH_ANGLE_INTERNAL_H

#include "rast/status.h"
#include "rast/vec.h"

/* *angle_deg = angle_rad in degrees when st is RAST_OK; st either way. The
 * radian result must be computed before the call (arguments are evaluated
 * in no fixed order). */
static inline rast_status rast_deg_result_(rast_status st, double angle_rad, double *angle_deg)
{
    if (st == RAST_OK) {
        *angle_deg = rast_rad_to_deg(angle_rad);
    }
    return st;
}

#endif
