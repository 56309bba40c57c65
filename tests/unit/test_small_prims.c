/* The small-primitive path: setup's coverage of boxes of at most 4 x 4
 * pixels (rast_setup_cover) is the rasteriser's exact edge test, and the
 * covered-pixel kernel (rast_block_cover) writes the bytes, depths and
 * counts that the plain block kernel writes for the same triangles. */
#include "check.h"
#include "raster_canvas.h"

#include "pipeline/block.h"
#include "pipeline/stages.h"

#include <string.h>

/* A vertex at snapped position (sx, sy) (1/256 pixel from the centre of
 * pixel 0), so that ties on pixel centres are as common as they can be. */
static rast_window_vertex snapped_vertex(int64_t sx, int64_t sy, double z, double oow, rast_color c)
{
    rast_window_vertex v = {(double)sx / 256.0 + 0.5, (double)sy / 256.0 + 0.5, z, oow, c};
    return v;
}

/* A random corner near (cx, cy) pixels: on a centre, a half or an edge
 * of a pixel, or anywhere, within `reach` pixels. */
static int64_t random_coordinate(rast_test_rng *rng, int centre, double reach)
{
    double u = rast_test_rng_uniform(rng, 0.0, 1.0);
    int64_t at = (int64_t)(rast_test_rng_uniform(rng, -reach, reach) * 256.0);
    if (u < 0.3) {
        at = at / 256 * 256; /* on a pixel centre's row or column */
    } else if (u < 0.5) {
        at = at / 128 * 128; /* half way between centres */
    }
    return (int64_t)centre * 256 + at;
}

static void random_triangle(rast_test_rng *rng, int cx, int cy, double reach,
                            rast_window_vertex v[3])
{
    for (int i = 0; i < 3; i++) {
        rast_color c = {rast_test_rng_uniform(rng, 0, 1), rast_test_rng_uniform(rng, 0, 1),
                        rast_test_rng_uniform(rng, 0, 1), 1.0};
        v[i] = snapped_vertex(random_coordinate(rng, cx, reach), random_coordinate(rng, cy, reach),
                              rast_test_rng_uniform(rng, 1e6, 1.6e7),
                              rast_test_rng_uniform(rng, 0.2, 1.0), c);
    }
}

static void small_boxes_are_covered_by_the_edge_test(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(502);
    int covered = 0, empty = 0, large = 0;
    for (int iter = 0; iter < 200000; iter++) {
        rast_window_vertex v[3];
        /* Around pixel (-1, 2): boxes that start left of the image too. */
        random_triangle(&rng, -1, 2, iter % 4 == 0 ? 4.0 : 2.5, v);
        const rast_window_vertex *pv[3] = {&v[0], &v[1], &v[2]};
        rast_setup_prim p;
        if (rast_setup_triangle(pv, RAST_CULL_NONE, RAST_SHADE_SMOOTH, &p) != RAST_SETUP_OK ||
            p.x0 >= p.x1 || p.y0 >= p.y1) {
            continue;
        }
        bool small = p.x1 - p.x0 <= RAST_COVER_SIZE && p.y1 - p.y0 <= RAST_COVER_SIZE;
        assert_int_equal(p.covered, small);
        if (!small) {
            large++;
            continue;
        }
        for (int dy = 0; dy < RAST_COVER_SIZE; dy++) {
            for (int dx = 0; dx < RAST_COVER_SIZE; dx++) {
                bool in_box = dx < p.x1 - p.x0 && dy < p.y1 - p.y0;
                bool want = in_box && edges_inside(&p, p.x0 + dx, p.y0 + dy);
                bool got = (p.cover >> (RAST_COVER_SIZE * dy + dx)) & 1u;
                assert_int_equal(got, want);
            }
        }
        covered += p.cover != 0;
        empty += p.cover == 0;
    }
    /* Enough of each kind that the comparison means something. */
    assert_true(covered > 50000);
    assert_true(empty > 5000);
    assert_true(large > 1000);
}

/* Draw n random small triangles at random places of a w x h image with
 * kernel k, depth-tested, into fb (cleared first); the pixel counts. */
static void draw_small_triangles(rast_block_kernel k, uint64_t seed, int n, rast_framebuffer *fb,
                                 uint64_t *tested, uint64_t *written)
{
    rast_test_rng rng = rast_test_rng_seed(seed);
    rast_block_target t = cleared_target(fb);
    for (int i = 0; i < n; i++) {
        rast_window_vertex v[3];
        int cx = (int)rast_test_rng_uniform(&rng, -2, fb->width + 2);
        int cy = (int)rast_test_rng_uniform(&rng, -2, fb->height + 2);
        random_triangle(&rng, cx, cy, i % 3 == 0 ? 5.0 : 2.0, v);
        draw_triangle(v, i % 5 == 0 ? RAST_SHADE_FLAT : RAST_SHADE_SMOOTH, k, fb, &t);
    }
    *tested = t.tested;
    *written = t.written;
}

static void covered_kernel_writes_the_plain_bytes(void **state)
{
    (void)state;
    if (!rast_simd_supported(RAST_SIMD_SSE2)) {
        skip(); /* no SIMD kernel, so the covered path is never taken */
    }
    rast_simd simd = rast_simd_supported(RAST_SIMD_AVX2) ? RAST_SIMD_AVX2 : RAST_SIMD_SSE2;
    rast_error err;
    rast_framebuffer plain, fast;
    assert_int_equal(rast_framebuffer_init(&plain, 37, 29, &err), RAST_OK);
    assert_int_equal(rast_framebuffer_init(&fast, 37, 29, &err), RAST_OK);
    for (uint64_t seed = 1; seed <= 20; seed++) {
        uint64_t tested_plain, written_plain, tested_fast, written_fast;
        draw_small_triangles(rast_block_c, seed, 3000, &plain, &tested_plain, &written_plain);
        draw_small_triangles(rast_simd_kernel(simd), seed, 3000, &fast, &tested_fast,
                             &written_fast);
        size_t pixels = (size_t)plain.width * (size_t)plain.height;
        assert_memory_equal(plain.rgba, fast.rgba, 4 * pixels);
        assert_memory_equal(plain.depth, fast.depth, sizeof *plain.depth * pixels);
        assert_true(tested_plain == tested_fast);
        assert_true(written_plain == written_fast);
        assert_true(written_plain > 1000);
    }
    rast_framebuffer_free(&plain);
    rast_framebuffer_free(&fast);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(small_boxes_are_covered_by_the_edge_test),
        cmocka_unit_test(covered_kernel_writes_the_plain_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
