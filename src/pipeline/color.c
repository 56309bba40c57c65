/* Colours to RGBA8 (see pipeline/color.h for the rounding rule). */
#include "pipeline/color.h"

void rast_color_to_rgba8(rast_color c, uint8_t out[4])
{
    out[0] = rast_unorm8(c.r);
    out[1] = rast_unorm8(c.g);
    out[2] = rast_unorm8(c.b);
    out[3] = rast_unorm8(c.a);
}
