/*
 * check.h - assertions for numerical tests on top of cmocka.
 *
 * The notes print answers to a few decimal places; a test checks to that
 * precision with assert_near(actual, printed, tol), where tol is half a unit
 * of the last printed place (0.005 for two places). Exact answers (fractions,
 * integers) use a tight tolerance such as 1e-9.
 *
 * The random property tests draw from rast_test_rng, a fixed-seed generator,
 * so every run tests the same inputs and a failure can be reproduced.
 */
#ifndef RAST_TEST_CHECK_H
#define RAST_TEST_CHECK_H

#include <setjmp.h> /* cmocka needs these four before it */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "rast/mat.h"
#include "rast/quaternion.h"
#include "rast/vec.h"

void check_near(double actual, double expected, double tol, const char *what, const char *file,
                int line);
void check_vec2_near(rast_vec2 actual, rast_vec2 expected, double tol, const char *file, int line);
void check_vec3_near(rast_vec3 actual, rast_vec3 expected, double tol, const char *file, int line);
void check_mat3_near(rast_mat3 actual, rast_mat3 expected, double tol, const char *file, int line);
void check_mat4_near(rast_mat4 actual, rast_mat4 expected, double tol, const char *file, int line);

void check_quat_near(rast_quat actual, rast_quat expected, double tol, const char *file, int line);

#define assert_near(a, e, tol)      check_near((a), (e), (tol), #a, __FILE__, __LINE__)
#define assert_vec2_near(a, e, tol) check_vec2_near((a), (e), (tol), __FILE__, __LINE__)
#define assert_vec3_near(a, e, tol) check_vec3_near((a), (e), (tol), __FILE__, __LINE__)
#define assert_mat3_near(a, e, tol) check_mat3_near((a), (e), (tol), __FILE__, __LINE__)
#define assert_mat4_near(a, e, tol) check_mat4_near((a), (e), (tol), __FILE__, __LINE__)
#define assert_quat_near(a, e, tol) check_quat_near((a), (e), (tol), __FILE__, __LINE__)
#define assert_ok(expr)             assert_int_equal((expr), RAST_OK)

/* A 3x3 or 4x4 matrix written as the notes print it, row by row. */
#define MAT3(...) rast_mat3_make(__VA_ARGS__)
rast_mat4 mat4_rows(double m00, double m01, double m02, double m03, double m10, double m11,
                    double m12, double m13, double m20, double m21, double m22, double m23,
                    double m30, double m31, double m32, double m33);
#define MAT4(...) mat4_rows(__VA_ARGS__)

/* Test fixtures on disk: write text to a file, make a folder (an existing
 * one is fine); either fails the test when it cannot. */
void test_write_file(const char *path, const char *text);
void test_make_dir(const char *path);

/* Deterministic pseudo-random numbers (xorshift64*) for property tests. */
typedef struct rast_test_rng {
    uint64_t state;
} rast_test_rng;

rast_test_rng rast_test_rng_seed(uint64_t seed);
/* Uniform in [lo, hi). */
double rast_test_rng_uniform(rast_test_rng *rng, double lo, double hi);
/* A vector with components uniform in [-1, 1), at least 0.1 long. */
rast_vec3 rast_test_rng_direction(rast_test_rng *rng);
rast_vec3 rast_test_rng_vec3(rast_test_rng *rng, double lo, double hi);

/* How many random cases each property test draws. */
#define PROPERTY_CASES 1000

#endif
