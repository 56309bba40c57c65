/* Zeroed pixel buffers on huge pages where there are any (image/pages.h). */
#define _DEFAULT_SOURCE /* madvise and MADV_HUGEPAGE */

#include "image/pages.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define HUGE_PAGE ((size_t)2 << 20)

/* bytes zeroed on memory aligned to a huge page and marked for huge pages;
 * NULL when the buffer is smaller than one or the system has none. */
static void *huge_zeroed(size_t bytes)
{
#ifdef MADV_HUGEPAGE
    if (bytes < HUGE_PAGE || bytes > SIZE_MAX - HUGE_PAGE) {
        return NULL;
    }
    size_t whole = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
    void *p = aligned_alloc(HUGE_PAGE, whole);
    if (p != NULL) {
        /* Only a request: where the kernel declines, the pages are the
         * ordinary ones and nothing else changes. */
        (void)madvise(p, whole, MADV_HUGEPAGE);
        memset(p, 0, bytes);
    }
    return p;
#else
    (void)bytes;
    return NULL;
#endif
}

void *rast_pages_zeroed_(size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size) {
        return NULL;
    }
    void *p = huge_zeroed(count * size);
    return p != NULL ? p : calloc(count, size);
}
