/* The depth floor (block.h): the bound that lets a SIMD kernel skip a
 * block is never below the depth a pixel of the block can reach, and
 * drawing with floors writes the bytes, depths and counts of the plain
 * kernel, which has none. */
#include "check.h"
#include "raster_canvas.h"

#include "pipeline/block.h"
#include "pipeline/block_pixel.h"
#include "pipeline/stages.h"

#include <math.h>
#include <string.h>

/* The largest 24-bit depth a pixel of job's rows reaches, computed as the
 * kernels compute it. */
static uint32_t deepest_reach(const rast_block_job *j)
{
    uint32_t top = 0;
    for (int r = j->row0; r < j->row1; r++) {
        rast_row_values v = rast_row_start(j, r);
        for (int k = 0; k < RAST_BLOCK_SIZE; k++) {
            double before;
            uint32_t q = rast_pixel_depth(v.z + j->dzdx * (float)k, 1.0f, &before);
            top = q > top ? q : top;
        }
    }
    return top;
}

/* A slope of one of several sizes: flat, a pixel's worth of depth units,
 * steep, or so steep that a corner far outside [0, 1] comes back into it
 * within the block (where the float roundings are largest). */
static float random_slope(rast_test_rng *rng)
{
    static const double scale[5] = {0.0, 1e-7, 1e-4, 1e-2, 20.0};
    return (float)rast_test_rng_uniform(rng, -1.0, 1.0) * (float)scale[(int)(rng->state % 5u)];
}

static void the_bound_never_hides_a_pixel_that_passes(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(24);
    int hidden_just_above = 0, tried = 0;
    for (int iter = 0; iter < 200000; iter++) {
        rast_block_job j;
        memset(&j, 0, sizeof j);
        double reach = iter % 3 == 0 ? 100.0 : 0.1;
        j.z = (float)rast_test_rng_uniform(&rng, -reach, 1.0 + reach);
        j.dzdx = random_slope(&rng);
        j.dzdy = random_slope(&rng);
        bool whole = iter % 2 == 0;
        j.row0 = whole ? 0 : (int)rast_test_rng_uniform(&rng, 0, 7.99);
        j.row1 = whole ? 8 : j.row0 + 1 + (int)rast_test_rng_uniform(&rng, 0, 7.99 - j.row0);
        rast_block_floor_steps(&j);
        uint32_t top = deepest_reach(&j);
        if (top == 0) {
            continue; /* every pixel fails against any floor */
        }
        /* A block stored at top - 1 lets that pixel through. */
        assert_false(rast_block_hidden(&j, top - 1));
        /* Over all eight rows the bound is tight: it hides what lies
         * behind the slack (which the rounding may use up once below the
         * exact plane and once above it). */
        if (whole && top < 16777000u) { /* not clamped at the near limit */
            tried++;
            hidden_just_above +=
                rast_block_hidden(&j, top + (uint32_t)(2.0 * (j.zslack + 8.0 * fabs(j.z)) + 12.0));
        }
    }
    assert_true(tried > 40000);
    assert_int_equal(hidden_just_above, tried);
}

/* A random triangle over a 64 x 64 image, flat in depth or tilted, at a
 * depth of its own. */
static void random_triangle(rast_test_rng *rng, rast_window_vertex v[3])
{
    double z = rast_test_rng_uniform(rng, 1e6, 1.5e7);
    double tilt = rast_test_rng_uniform(rng, 0, 1) < 0.5 ? 0.0 : 2e5;
    double cx = rast_test_rng_uniform(rng, -4, 68), cy = rast_test_rng_uniform(rng, -4, 68);
    for (int i = 0; i < 3; i++) {
        rast_color c = {rast_test_rng_uniform(rng, 0, 1), rast_test_rng_uniform(rng, 0, 1),
                        rast_test_rng_uniform(rng, 0, 1), 1.0};
        rast_window_vertex w = {cx + rast_test_rng_uniform(rng, -24, 24),
                                cy + rast_test_rng_uniform(rng, -24, 24),
                                z + rast_test_rng_uniform(rng, -tilt, tilt), 1.0, c};
        v[i] = w;
    }
}

/* Draw n random triangles, depth-tested, into fb (cleared first) with
 * kernel k, keeping depth floors in `floor` (one 64 x 64 tile) when it is
 * not NULL. */
static void draw(rast_block_kernel k, uint32_t *floor, uint64_t seed, int n, rast_framebuffer *fb,
                 uint64_t *tested, uint64_t *written)
{
    static const uint8_t grey[4] = {40, 40, 40, 255};
    rast_framebuffer_clear(fb, grey, 0);
    rast_block_target t = rast_block_target_of(fb, 16777215.0);
    if (floor != NULL) {
        memset(floor, 0, 64 * sizeof *floor);
        t.floor = floor;
    }
    rast_test_rng rng = rast_test_rng_seed(seed);
    for (int i = 0; i < n; i++) {
        rast_window_vertex v[3];
        random_triangle(&rng, v);
        draw_triangle(v, RAST_SHADE_SMOOTH, k, fb, &t);
    }
    *tested = t.tested;
    *written = t.written;
}

static void drawing_with_floors_writes_the_plain_bytes(void **state)
{
    (void)state;
    if (!rast_simd_supported(RAST_SIMD_SSE2)) {
        skip(); /* floors are a SIMD kernel's */
    }
    rast_error err;
    rast_framebuffer plain, fast;
    assert_int_equal(rast_framebuffer_init(&plain, 64, 64, &err), RAST_OK);
    assert_int_equal(rast_framebuffer_init(&fast, 64, 64, &err), RAST_OK);
    uint32_t floor[64];
    const rast_simd kinds[2] = {RAST_SIMD_SSE2, RAST_SIMD_AVX2};
    for (int kind = 0; kind < 2; kind++) {
        if (!rast_simd_supported(kinds[kind])) {
            continue;
        }
        for (uint64_t seed = 1; seed <= 10; seed++) {
            uint64_t tested_plain, written_plain, tested_fast, written_fast;
            draw(rast_block_c, NULL, seed, 1200, &plain, &tested_plain, &written_plain);
            draw(rast_simd_kernel(kinds[kind]), floor, seed, 1200, &fast, &tested_fast,
                 &written_fast);
            size_t pixels = 64 * 64;
            assert_memory_equal(plain.rgba, fast.rgba, 4 * pixels);
            assert_memory_equal(plain.depth, fast.depth, sizeof *plain.depth * pixels);
            assert_true(tested_plain == tested_fast);
            assert_true(written_plain == written_fast);
            /* Most pixels were met many times and passed a few: floors
             * had blocks to hide. */
            assert_true(tested_plain > 6 * written_plain);
            /* Every floor is at most its block's least depth, and most
             * were raised from the clear value. */
            int raised = 0;
            for (int b = 0; b < 64; b++) {
                int bx = b % 8 * 8, by = b / 8 * 8;
                for (int y = by; y < by + 8; y++) {
                    for (int x = bx; x < bx + 8; x++) {
                        assert_true(floor[b] <= fast.depth[y * 64 + x]);
                    }
                }
                raised += floor[b] > 0;
            }
            assert_true(raised > 48);
        }
    }
    rast_framebuffer_free(&plain);
    rast_framebuffer_free(&fast);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_bound_never_hides_a_pixel_that_passes),
        cmocka_unit_test(drawing_with_floors_writes_the_plain_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
