/* The block kernel with AVX2 (8 lanes), chosen at run time: block_simd.h. */
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

/* The least of the eight lanes. */
static inline int avx2_least(__m256i v)
{
    __m128i m = _mm_min_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
    m = _mm_min_epi32(m, _mm_shuffle_epi32(m, 0x4e));
    m = _mm_min_epi32(m, _mm_shuffle_epi32(m, 0xb1));
    return _mm_cvtsi128_si32(m);
}

#define W  8
#define VF __m256
#define VI __m256i

#define vf_set1(a)      _mm256_set1_ps(a)
#define vf_load(p)      _mm256_loadu_ps(p)
#define vf_add(a, b)    _mm256_add_ps(a, b)
#define vf_mul(a, b)    _mm256_mul_ps(a, b)
#define vf_div(a, b)    _mm256_div_ps(a, b)
#define vf_max(a, b)    _mm256_max_ps(a, b)
#define vf_min(a, b)    _mm256_min_ps(a, b)
#define vf_cvt(a)       _mm256_cvtps_epi32(a)
#define vi_set1(a)      _mm256_set1_epi32((int)(a))
#define vi_load(p)      _mm256_loadu_si256((const __m256i *)(const void *)(p))
#define vi_store(p, v)  _mm256_storeu_si256((__m256i *)(void *)(p), v)
#define vi_add(a, b)    _mm256_add_epi32(a, b)
#define vi_cmpgt(a, b)  _mm256_cmpgt_epi32(a, b)
#define vi_min(a, b)    _mm256_min_epi32(a, b)
#define vi_least(a)     avx2_least(a)
#define vi_and(a, b)    _mm256_and_si256(a, b)
#define vi_or(a, b)     _mm256_or_si256(a, b)
#define vi_andnot(m, a) _mm256_andnot_si256(m, a)
#define vi_slli(a, n)   _mm256_slli_epi32(a, n)
#define vi_bits(a)      _mm256_movemask_ps(_mm256_castsi256_ps(a))
#define vi_mul_lanes(a, f)                                                                         \
    _mm256_mullo_epi32(                                                                            \
        _mm256_set1_epi32(a),                                                                      \
        _mm256_setr_epi32((f), (f) + 1, (f) + 2, (f) + 3, (f) + 4, (f) + 5, (f) + 6, (f) + 7))
#define KERNEL rast_block_avx2

#include "pipeline/block_simd.h"
#endif
