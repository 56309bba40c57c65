/* The walk of a line's quad (raster_line.c): the blocks, rows and columns
 * it hands the kernels hold every pixel that the edge test puts inside
 * the quad, for lines and for any convex quad, whatever the tile; and the
 * SIMD kernels then write the plain kernel's bytes, depths and counts. */
#include "check.h"
#include "raster_canvas.h"

#include "pipeline/block.h"
#include "pipeline/stages.h"

#include <math.h>
#include <string.h>

#define W 101
#define H 77

/* A coordinate from lo to hi pixels, on a pixel centre or half way
 * between centres as often as anywhere else: the ties of line.c's rules. */
static double random_coord(rast_test_rng *rng, double lo, double hi)
{
    double v = rast_test_rng_uniform(rng, lo, hi), u = rast_test_rng_uniform(rng, 0, 1);
    if (u < 0.3) {
        return (double)(int64_t)v + 0.5;
    }
    if (u < 0.5) {
        return (double)(int64_t)(v * 2.0) / 2.0;
    }
    return v;
}

static rast_window_vertex random_end(rast_test_rng *rng)
{
    rast_color c = {rast_test_rng_uniform(rng, 0, 1), rast_test_rng_uniform(rng, 0, 1),
                    rast_test_rng_uniform(rng, 0, 1), 1.0};
    rast_window_vertex v = {random_coord(rng, -20, W + 20), random_coord(rng, -20, H + 20),
                            rast_test_rng_uniform(rng, 1e6, 1.6e7), 1.0, c};
    return v;
}

/* A random line of width 1 (about one in five of them nearly axis-aligned
 * or diagonal), shaded as `shading` says; false when setup drew nothing. */
static bool random_shaded_line(rast_test_rng *rng, rast_shading shading, rast_setup_prim *p)
{
    rast_window_vertex a = random_end(rng), b = random_end(rng);
    double u = rast_test_rng_uniform(rng, 0, 1);
    if (u < 0.1) {
        b.y = a.y + rast_test_rng_uniform(rng, -1, 1);
    } else if (u < 0.2) {
        b.y = a.y + (b.x - a.x) * (u < 0.15 ? 1.0 : -1.0);
    }
    return rast_setup_line(&a, &b, shading, H, p) == RAST_SETUP_OK;
}

static bool random_line(rast_test_rng *rng, rast_setup_prim *p)
{
    return random_shaded_line(rng, RAST_SHADE_SMOOTH, p);
}

/* A random convex quad, counter-clockwise, corners on an ellipse. */
static void random_quad(rast_test_rng *rng, rast_setup_prim *p)
{
    double cx = rast_test_rng_uniform(rng, 0, W), cy = rast_test_rng_uniform(rng, 0, H);
    double rx = rast_test_rng_uniform(rng, 0.5, 40), ry = rast_test_rng_uniform(rng, 0.5, 40);
    double t = rast_test_rng_uniform(rng, 0, 6.28318), step[4], sum = 0;
    for (int i = 0; i < 4; i++) {
        step[i] = rast_test_rng_uniform(rng, 0.1, 1.0);
        sum += step[i];
    }
    int64_t x[4], y[4];
    for (int i = 0; i < 4; i++) {
        x[i] = (int64_t)((cx + rx * cos(t)) * 256.0);
        y[i] = (int64_t)((cy + ry * sin(t)) * 256.0);
        t += 6.28318 * step[i] / sum * 0.999;
    }
    memset(p, 0, sizeof *p);
    rast_setup_edges(x, y, 4, p);
    p->shade.oow.a0 = 1.0;
    for (int i = 0; i < 4; i++) {
        rast_shade_constant(&p->shade, i, 0.5);
    }
}

/* Depth and colour planes for a random quad: a sloping depth in the lines'
 * range, and smooth colours unless flat. */
static void shade_quad(rast_test_rng *rng, bool flat, rast_setup_prim *p)
{
    rast_attr_plane z = {rast_test_rng_uniform(rng, 1e6, 1.6e7),
                         rast_test_rng_uniform(rng, -1e4, 1e4),
                         rast_test_rng_uniform(rng, -1e4, 1e4)};
    p->shade.z = z;
    p->shade.constant_mask = 0;
    for (int i = 0; i < 4; i++) {
        rast_attr_plane c = {rast_test_rng_uniform(rng, 0, 1),
                             rast_test_rng_uniform(rng, -0.02, 0.02),
                             rast_test_rng_uniform(rng, -0.02, 0.02)};
        p->shade.cw[i] = c;
        if (flat) {
            rast_shade_constant(&p->shade, i, c.a0);
        }
    }
}

/* Draw p into c in tiles of size x size pixels from (ox, oy), and check
 * that the pixels the kernels shaded are those inside the edges, once. */
static void check_coverage(canvas *c, const rast_setup_prim *p, int size, int ox, int oy)
{
    memset(c->cov, 0, sizeof *c->cov * W * H);
    for (int ty = oy % size - size; ty < H; ty += size) {
        for (int tx = ox % size - size; tx < W; tx += size) {
            rast_rect tile = {tx, ty, tx + size, ty + size};
            rast_raster_prim(p, &c->t, tile);
        }
    }
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            bool want = x >= p->x0 && x < p->x1 && y >= p->y0 && y < p->y1 && edges_inside(p, x, y);
            if (cov(c, x, y) != (want ? 1u : 0u)) {
                fail_msg("pixel (%d, %d): shaded %u times, inside %d", x, y, cov(c, x, y), want);
            }
        }
    }
}

static void line_walk_shades_exactly_the_inside_pixels(void **state)
{
    (void)state;
    canvas c;
    canvas_init(&c, W, H);
    rast_test_rng rng = rast_test_rng_seed(19);
    int lines = 0, quads = 0;
    for (int iter = 0; iter < 6000; iter++) {
        rast_setup_prim p;
        if (iter % 3 == 2) {
            random_quad(&rng, &p);
            quads++;
        } else if (!random_line(&rng, &p)) {
            continue;
        } else {
            lines++;
        }
        /* Tiles of 64 on the grid, and of odd sizes anywhere. */
        int size = iter % 2 == 0 ? 64 : 5 + iter % 23;
        int ox = iter % 2 == 0 ? 0 : iter % 17, oy = iter % 2 == 0 ? 0 : iter % 13;
        check_coverage(&c, &p, size, ox, oy);
    }
    assert_true(lines > 3000);
    assert_true(quads > 1500);
    canvas_free(&c);
}

/* n random lines that reach the image, and one quad in four (whose spans
 * across the walk hold many pixels), drawn with kernel k into fb (cleared
 * first); counts[0] and [1] the pixels tested and written. The seed
 * chooses the depth test (odd seeds) and flat shading (every third). */
static void draw_lines(rast_block_kernel k, uint64_t seed, int n, rast_framebuffer *fb,
                       uint64_t counts[2])
{
    rast_block_target t = cleared_target(fb);
    rast_rect image = {0, 0, W, H};
    rast_test_rng rng = rast_test_rng_seed(seed);
    bool depth_test = seed % 2 == 1, flat = seed % 3 == 0;
    for (int drawn = 0; drawn < n;) {
        rast_prim p;
        memset(&p, 0, sizeof p);
        if (drawn % 4 == 3) {
            random_quad(&rng, &p.s);
            shade_quad(&rng, flat, &p.s);
        } else if (!random_shaded_line(&rng, flat ? RAST_SHADE_FLAT : RAST_SHADE_SMOOTH, &p.s)) {
            continue;
        }
        if (!rast_prim_finish(&p, depth_test, W, H)) {
            continue;
        }
        rast_prim_raster(&p, image, k, &t);
        drawn++;
    }
    counts[0] = t.tested;
    counts[1] = t.written;
}

static void line_walk_kernels_write_the_plain_bytes(void **state)
{
    (void)state;
    rast_error err;
    rast_framebuffer plain, fast;
    assert_int_equal(rast_framebuffer_init(&plain, W, H, &err), RAST_OK);
    assert_int_equal(rast_framebuffer_init(&fast, W, H, &err), RAST_OK);
    const rast_simd kinds[] = {RAST_SIMD_SSE2, RAST_SIMD_AVX2};
    int compared = 0;
    for (size_t s = 0; s < sizeof kinds / sizeof kinds[0]; s++) {
        if (!rast_simd_supported(kinds[s])) {
            continue;
        }
        for (uint64_t seed = 1; seed <= 10; seed++) {
            uint64_t slow[2], quick[2];
            draw_lines(rast_block_c, seed, 2000, &plain, slow);
            draw_lines(rast_simd_kernel(kinds[s]), seed, 2000, &fast, quick);
            size_t pixels = (size_t)W * (size_t)H;
            assert_memory_equal(plain.rgba, fast.rgba, 4 * pixels);
            assert_memory_equal(plain.depth, fast.depth, sizeof *plain.depth * pixels);
            assert_true(slow[0] == quick[0]);
            assert_true(slow[1] == quick[1]);
            assert_true(slow[1] > 5000);
            compared++;
        }
    }
    rast_framebuffer_free(&plain);
    rast_framebuffer_free(&fast);
    if (compared == 0) {
        skip(); /* no SIMD kernel on this machine */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(line_walk_shades_exactly_the_inside_pixels),
        cmocka_unit_test(line_walk_kernels_write_the_plain_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
