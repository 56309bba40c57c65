/*
 * pipeline/tile_fill.h - a run of 32-bit words set to one value, with
 * stores that go around the cache: how the tiler clears a tile that no
 * primitive of the frame touches.
 *
 * An ordinary store to a line that is not in the cache first reads the line
 * from memory; for a tile that is only cleared and never drawn that read
 * is wasted, and the line then takes cache space from the tiles being
 * drawn. Streaming stores (SSE2's movntdq, part of every x86-64) write
 * whole lines without reading them. They are weakly ordered, so a thread
 * that used them fences before it publishes its work (rast_fill_fence).
 * Elsewhere the fill is a plain loop.
 */
#ifndef RAST_PIPELINE_TILE_FILL_H
#define RAST_PIPELINE_TILE_FILL_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* n words from p (4-byte aligned) set to value. */
static inline void rast_fill_streaming(void *p, size_t n, uint32_t value)
{
    unsigned char *bytes = p;
    size_t i = 0;
#if defined(__SSE2__)
    for (; i < n && ((uintptr_t)(bytes + 4 * i) & 15u) != 0; i++) {
        memcpy(bytes + 4 * i, &value, 4);
    }
    __m128i v = _mm_set1_epi32((int)value);
    for (; i + 4 <= n; i += 4) {
        _mm_stream_si128((__m128i *)(void *)(bytes + 4 * i), v);
    }
#endif
    for (; i < n; i++) {
        memcpy(bytes + 4 * i, &value, 4);
    }
}

/* Order the streaming stores before whatever the thread stores next (the
 * release of the lock that hands its work back). */
static inline void rast_fill_fence(void)
{
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

#endif
