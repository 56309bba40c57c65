/*
 * Pixel buffers (image/pages.h): zeroed at every size, also when the memory
 * was used and freed before, aligned to a huge page when large, and NULL
 * when the size overflows. A 1920x1080 framebuffer starts black with depth
 * 0 like a small one.
 */
#include "check.h"

#include "image/pages.h"
#include "rast/image.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static void assert_all_zero(const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (p[i] != 0) {
            fail_msg("byte %zu of %zu is %u, not 0", i, n, p[i]);
        }
    }
}

/* Small and large buffers, each allocated after the same size was filled
 * with garbage and freed, so that reused memory would show. */
static void buffers_are_zeroed_after_reuse(void **state)
{
    (void)state;
    const size_t sizes[] = {1, 4096, ((size_t)2 << 20) - 4, (size_t)2 << 20, 9000000};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        for (int round = 0; round < 3; round++) {
            unsigned char *p = rast_pages_zeroed_(sizes[k], 1);
            assert_non_null(p);
            assert_all_zero(p, sizes[k]);
            memset(p, 0xab, sizes[k]);
            free(p);
        }
    }
}

static void large_buffers_sit_on_a_huge_page_boundary(void **state)
{
    (void)state;
    void *p = rast_pages_zeroed_(1920 * 1080, 4);
    assert_non_null(p);
#if defined(__linux__)
    assert_int_equal((uintptr_t)p % ((uintptr_t)2 << 20), 0);
#endif
    free(p);
}

static void overflowing_size_is_null(void **state)
{
    (void)state;
    assert_null(rast_pages_zeroed_(SIZE_MAX / 2 + 1, 2));
    assert_null(rast_pages_zeroed_(SIZE_MAX, SIZE_MAX));
}

static void full_hd_framebuffer_starts_black(void **state)
{
    (void)state;
    for (int round = 0; round < 2; round++) {
        rast_framebuffer fb;
        assert_ok(rast_framebuffer_init(&fb, 1920, 1080, NULL));
        assert_all_zero(fb.rgba, (size_t)1920 * 1080 * 4);
        assert_all_zero((const unsigned char *)fb.depth, (size_t)1920 * 1080 * 4);
        rast_framebuffer_clear(&fb, (const uint8_t[4]){1, 2, 3, 4}, 0xffffffffu);
        rast_framebuffer_free(&fb);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(buffers_are_zeroed_after_reuse),
        cmocka_unit_test(large_buffers_sit_on_a_huge_page_boundary),
        cmocka_unit_test(overflowing_size_is_null),
        cmocka_unit_test(full_hd_framebuffer_starts_black),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
