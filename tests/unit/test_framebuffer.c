/* Framebuffers and images: allocation, limits and clearing (rast/image.h). */
#include "check.h"

#include "rast/image.h"

#include <string.h>

static void framebuffer_starts_black_with_depth_zero(void **state)
{
    (void)state;
    rast_framebuffer fb;
    rast_error err;
    assert_ok(rast_framebuffer_init(&fb, 5, 3, &err));
    assert_int_equal(fb.width, 5);
    assert_int_equal(fb.height, 3);
    assert_non_null(fb.rgba);
    assert_non_null(fb.depth);
    for (size_t i = 0; i < 5 * 3; i++) {
        assert_int_equal(fb.depth[i], 0);
        for (size_t c = 0; c < 4; c++) {
            assert_int_equal(fb.rgba[4 * i + c], 0);
        }
    }
    rast_framebuffer_free(&fb);
    assert_null(fb.rgba);
    assert_null(fb.depth);
    assert_int_equal(fb.width, 0);
    rast_framebuffer_free(&fb); /* a freed framebuffer can be freed again */
}

static void framebuffer_clear_fills_every_pixel(void **state)
{
    (void)state;
    rast_framebuffer fb;
    assert_ok(rast_framebuffer_init(&fb, 7, 2, NULL));
    const uint8_t grey[4] = {10, 20, 30, 40};
    rast_framebuffer_clear(&fb, grey, 0xabcdefu);
    for (size_t i = 0; i < 7 * 2; i++) {
        assert_memory_equal(fb.rgba + 4 * i, grey, 4);
        assert_int_equal(fb.depth[i], 0xabcdefu);
    }
    rast_framebuffer_free(&fb);
}

static void framebuffer_rejects_bad_sizes(void **state)
{
    (void)state;
    rast_framebuffer fb = {.width = 9};
    rast_error err;
    assert_int_equal(rast_framebuffer_init(&fb, 0, 4, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "framebuffer"));
    assert_null(fb.rgba);
    assert_int_equal(fb.width, 0);
    assert_int_equal(rast_framebuffer_init(&fb, 4, -1, &err), RAST_EINVAL);
    assert_int_equal(rast_framebuffer_init(&fb, RAST_IMAGE_MAX_SIZE + 1, 1, &err), RAST_ELIMIT);
    assert_int_equal(err.status, RAST_ELIMIT);
    assert_int_equal(rast_framebuffer_init(&fb, 1, RAST_IMAGE_MAX_SIZE + 1, &err), RAST_ELIMIT);
    assert_null(fb.depth);
    /* The largest size is accepted by the check (without allocating). */
    size_t n = 0;
    assert_ok(rast_image_check_size(RAST_IMAGE_MAX_SIZE, RAST_IMAGE_MAX_SIZE, "x", &n, &err));
    assert_int_equal(n, (size_t)RAST_IMAGE_MAX_SIZE * RAST_IMAGE_MAX_SIZE);
    assert_int_equal(rast_image_check_size(-3, 2, "thing.png", &n, &err), RAST_EINVAL);
    assert_non_null(strstr(err.message, "thing.png"));
}

static void image_init_and_free(void **state)
{
    (void)state;
    rast_image img;
    assert_ok(rast_image_init(&img, 3, 4, NULL));
    assert_int_equal(img.width, 3);
    assert_int_equal(img.height, 4);
    for (size_t i = 0; i < 3 * 4 * 4; i++) {
        assert_int_equal(img.rgba[i], 0);
    }
    rast_image_free(&img);
    assert_null(img.rgba);
    rast_image_free(&img);
    rast_error err;
    assert_int_equal(rast_image_init(&img, 1, 0, &err), RAST_EINVAL);
    assert_null(img.rgba);
    assert_int_equal(rast_image_init(&img, 20000, 1, &err), RAST_ELIMIT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(framebuffer_starts_black_with_depth_zero),
        cmocka_unit_test(framebuffer_clear_fills_every_pixel),
        cmocka_unit_test(framebuffer_rejects_bad_sizes),
        cmocka_unit_test(image_init_and_free),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
