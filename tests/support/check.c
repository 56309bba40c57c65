/* Numerical assertions and the seeded generator for the test suite. */
#include "check.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <sys/stat.h>

void check_near(double actual, double expected, double tol, const char *what, const char *file,
                int line)
{
    if (!(fabs(actual - expected) <= tol)) {
        print_error("%s = %.10g, expected %.10g (tolerance %g)\n", what, actual, expected, tol);
        _fail(file, line);
    }
}

void check_vec2_near(rast_vec2 a, rast_vec2 e, double tol, const char *file, int line)
{
    if (!(fabs(a.x - e.x) <= tol && fabs(a.y - e.y) <= tol)) {
        print_error("(%.10g, %.10g), expected (%.10g, %.10g) (tolerance %g)\n", a.x, a.y, e.x, e.y,
                    tol);
        _fail(file, line);
    }
}

void check_vec3_near(rast_vec3 a, rast_vec3 e, double tol, const char *file, int line)
{
    if (!(fabs(a.x - e.x) <= tol && fabs(a.y - e.y) <= tol && fabs(a.z - e.z) <= tol)) {
        print_error("(%.10g, %.10g, %.10g), expected (%.10g, %.10g, %.10g) (tolerance %g)\n", a.x,
                    a.y, a.z, e.x, e.y, e.z, tol);
        _fail(file, line);
    }
}

void check_quat_near(rast_quat a, rast_quat e, double tol, const char *file, int line)
{
    check_near(a.w, e.w, tol, "w (scalar)", file, line);
    check_near(a.x, e.x, tol, "x (i)", file, line);
    check_near(a.y, e.y, tol, "y (j)", file, line);
    check_near(a.z, e.z, tol, "z (k)", file, line);
}

static void print_rows(const char *label, const double *m, int n)
{
    print_error("%s\n", label);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            print_error(" %12.6g", m[i * n + j]);
        }
        print_error("\n");
    }
}

static void check_rows(const double *a, const double *e, int n, double tol, const char *file,
                       int line)
{
    for (int i = 0; i < n * n; i++) {
        if (!(fabs(a[i] - e[i]) <= tol)) {
            print_error("entry (%d,%d) = %.10g, expected %.10g (tolerance %g)\n", i / n + 1,
                        i % n + 1, a[i], e[i], tol);
            print_rows("actual:", a, n);
            print_rows("expected:", e, n);
            _fail(file, line);
            return;
        }
    }
}

void check_mat3_near(rast_mat3 a, rast_mat3 e, double tol, const char *file, int line)
{
    check_rows(&a.m[0][0], &e.m[0][0], 3, tol, file, line);
}

void check_mat4_near(rast_mat4 a, rast_mat4 e, double tol, const char *file, int line)
{
    check_rows(&a.m[0][0], &e.m[0][0], 4, tol, file, line);
}

rast_mat4 mat4_rows(double m00, double m01, double m02, double m03, double m10, double m11,
                    double m12, double m13, double m20, double m21, double m22, double m23,
                    double m30, double m31, double m32, double m33)
{
    rast_mat4 r = {
        {{m00, m01, m02, m03}, {m10, m11, m12, m13}, {m20, m21, m22, m23}, {m30, m31, m32, m33}}};
    return r;
}

rast_test_rng rast_test_rng_seed(uint64_t seed)
{
    rast_test_rng r = {seed ? seed : 0x9E3779B97F4A7C15ull};
    return r;
}

static uint64_t next(rast_test_rng *rng)
{
    uint64_t x = rng->state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    rng->state = x;
    return x * 0x2545F4914F6CDD1Dull;
}

double rast_test_rng_uniform(rast_test_rng *rng, double lo, double hi)
{
    double u = (double)(next(rng) >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
}

rast_vec3 rast_test_rng_vec3(rast_test_rng *rng, double lo, double hi)
{
    double x = rast_test_rng_uniform(rng, lo, hi);
    double y = rast_test_rng_uniform(rng, lo, hi);
    double z = rast_test_rng_uniform(rng, lo, hi);
    return rast_vec3_make(x, y, z);
}

rast_vec3 rast_test_rng_direction(rast_test_rng *rng)
{
    for (;;) {
        rast_vec3 v = rast_test_rng_vec3(rng, -1.0, 1.0);
        if (rast_vec3_length(v) >= 0.1) {
            return v;
        }
    }
}

void test_write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL) {
        fail_msg("cannot write %s", path);
    }
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

void test_make_dir(const char *path)
{
    if (mkdir(path, 0777) != 0 && errno != EEXIST) {
        fail_msg("cannot make %s", path);
    }
}
