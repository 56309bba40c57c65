/*
 * Which block kernel runs: the best this CPU has, or the one RAST_SIMD
 * names (c, sse2 or avx2), so that a test can force each path and compare
 * their pictures. The build never assumes more than the baseline: AVX2 is
 * used only after the CPU says it has it.
 */
#include "pipeline/block.h"

#include <stdlib.h>
#include <string.h>

static const char *const simd_names[] = {"c", "sse2", "avx2"};

const char *rast_simd_name(rast_simd s)
{
    return simd_names[s];
}

bool rast_simd_supported(rast_simd s)
{
    switch (s) {
    case RAST_SIMD_C:
        return true;
#if defined(RAST_HAVE_X86_KERNELS)
    case RAST_SIMD_SSE2:
        return true; /* part of x86-64 */
    case RAST_SIMD_AVX2:
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
#else
    default:
        return false;
#endif
    }
    return false;
}

rast_simd rast_simd_choose(void)
{
    const char *want = getenv("RAST_SIMD");
    for (int s = RAST_SIMD_C; want != NULL && s <= RAST_SIMD_AVX2; s++) {
        if (strcmp(want, simd_names[s]) == 0 && rast_simd_supported((rast_simd)s)) {
            return (rast_simd)s;
        }
    }
    return rast_simd_supported(RAST_SIMD_AVX2)   ? RAST_SIMD_AVX2
           : rast_simd_supported(RAST_SIMD_SSE2) ? RAST_SIMD_SSE2
                                                 : RAST_SIMD_C;
}

rast_block_kernel rast_simd_kernel(rast_simd s)
{
#if defined(RAST_HAVE_X86_KERNELS)
    if (s == RAST_SIMD_AVX2) {
        return rast_block_avx2;
    }
    if (s == RAST_SIMD_SSE2) {
        return rast_block_sse2;
    }
#endif
    (void)s;
    return rast_block_c;
}
