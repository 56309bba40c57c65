/*
 * image/image_internal.h - what the image modules share and the public
 * header does not show.
 */
#ifndef RAST_IMAGE_INTERNAL_H
#define RAST_IMAGE_INTERNAL_H

#include "rast/status.h"

/* The error of an allocation that failed for a width x height `what`
 * ("image", "framebuffer"): RAST_ENOMEM. */
rast_status rast_image_no_memory(rast_error *err, const char *what, int width, int height);

#endif
