/* The block kernel with SSE2 (4 lanes), x86-64's baseline: block_simd.h. */
#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>

/* SSE2 has no 32-bit minimum (SSE4.1's pminsd): a compare and a blend. */
static inline __m128i sse2_min_epi32(__m128i a, __m128i b)
{
    __m128i a_greater = _mm_cmpgt_epi32(a, b);
    return _mm_or_si128(_mm_and_si128(a_greater, b), _mm_andnot_si128(a_greater, a));
}

/* The least of the four lanes. */
static inline int sse2_least(__m128i v)
{
    __m128i m = sse2_min_epi32(v, _mm_shuffle_epi32(v, 0x4e));
    m = sse2_min_epi32(m, _mm_shuffle_epi32(m, 0xb1));
    return _mm_cvtsi128_si32(m);
}

#define W  4
#define VF __m128
#define VI __m128i

#define vf_set1(a)      _mm_set1_ps(a)
#define vf_load(p)      _mm_loadu_ps(p)
#define vf_add(a, b)    _mm_add_ps(a, b)
#define vf_mul(a, b)    _mm_mul_ps(a, b)
#define vf_div(a, b)    _mm_div_ps(a, b)
#define vf_max(a, b)    _mm_max_ps(a, b)
#define vf_min(a, b)    _mm_min_ps(a, b)
#define vf_cvt(a)       _mm_cvtps_epi32(a)
#define vi_set1(a)      _mm_set1_epi32((int)(a))
#define vi_load(p)      _mm_loadu_si128((const __m128i *)(const void *)(p))
#define vi_store(p, v)  _mm_storeu_si128((__m128i *)(void *)(p), v)
#define vi_add(a, b)    _mm_add_epi32(a, b)
#define vi_cmpgt(a, b)  _mm_cmpgt_epi32(a, b)
#define vi_min(a, b)    sse2_min_epi32(a, b)
#define vi_least(a)     sse2_least(a)
#define vi_and(a, b)    _mm_and_si128(a, b)
#define vi_or(a, b)     _mm_or_si128(a, b)
#define vi_andnot(m, a) _mm_andnot_si128(m, a)
#define vi_slli(a, n)   _mm_slli_epi32(a, n)
#define vi_bits(a)      _mm_movemask_ps(_mm_castsi128_ps(a))
#define vi_mul_lanes(a, f)                                                                         \
    _mm_set_epi32((a) * ((f) + 3), (a) * ((f) + 2), (a) * ((f) + 1), (a) * (f))
#define KERNEL rast_block_sse2

#include "pipeline/block_simd.h"
#endif
