/*
 * image/pages.h - zeroed pixel buffers that are cheap to touch the first
 * time. Not part of the public API.
 *
 * A fresh buffer of megabytes costs little to allocate and much to touch
 * first: the kernel maps it one 4 KB page at a time, one fault each, and a
 * 1920x1080 colour and depth buffer is 16 MB, 4000 faults. Where the system
 * offers transparent huge pages on request (Linux's MADV_HUGEPAGE), a
 * buffer of at least one huge page (2 MB) is aligned to one and asks for
 * them, so the same buffer takes 8 faults. Elsewhere, and for small
 * buffers, it is plain calloc. Either way the memory is zeroed and freed
 * with free().
 */
#ifndef RAST_IMAGE_PAGES_H
#define RAST_IMAGE_PAGES_H

#include <stddef.h>

/* count * size zeroed bytes, or NULL when out of memory or when the product
 * overflows. */
void *rast_pages_zeroed_(size_t count, size_t size);

#endif
