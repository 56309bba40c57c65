/*
 * The depth stage's checks (see pipeline/depth.h for the convention: T's z
 * in [0, ZR], larger is nearer, the buffer starts at 0, the test is `>`).
 */
#include "pipeline/depth.h"

#include <math.h>

bool rast_depth_range_valid(double zr)
{
    return isfinite(zr) && zr > 0.0 && zr <= RAST_DEPTH_MAX_RANGE;
}
