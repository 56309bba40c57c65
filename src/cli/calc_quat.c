/*
 * rast calc quat (calc.h): the quaternions of chapter 5.
 *
 *   quat A               S(a), V(a), the conjugate, |a|, a^-1 (§5.1-§5.3),
 *                        the polar form r(cos theta + I sin theta) (§5.5)
 *   quat A times B       ab by the matrix method, (a0 a1 a2 a3) . M(b) (§5.4)
 *   quat A plus|minus B  the sum or difference
 *   quat A power N       a^N (N a whole number, negative too) and its polar form
 *   quat A sqrt          the two square roots (chapter 5 tutorial 5)
 */
#include "cli/calc.h"

#include "cli.h"

#include "notation/notation.h"

#include "rast/quaternion.h"

#include <stdlib.h>
#include <string.h>

static bool read_quat(const calc_args *a, size_t word, rast_quat *out)
{
    double part[4];
    if (!calc_written(a->words[word], "ijk", word + 1, part)) {
        return false;
    }
    *out = rast_quat_make(part[0], part[1], part[2], part[3]);
    return true;
}

static void say_quat(const char *name, rast_quat q, int digits)
{
    printf("%s = ", name);
    notation_quat(stdout, q, digits);
    printf("\n");
}

static void say_vec3(rast_vec3 v, int digits)
{
    const double c[3] = {v.x, v.y, v.z};
    notation_tuple(stdout, c, 3, digits);
}

/* "a = r(cos theta + I sin theta) with theta = ..., I = ..." (§5.5). */
static void say_polar(const char *name, const rast_quat_polar *p, int digits)
{
    char b[2][64];
    printf("%s = %s(cos %s + I sin %s)", name, notation_number(p->r, digits, b[0], sizeof b[0]),
           notation_number(p->half_angle_deg, digits, b[1], sizeof b[1]), b[1]);
    printf(" with I = ");
    say_vec3(p->axis, digits);
    printf(", parallel to ");
    say_vec3(notation_small_numbers(p->axis), digits);
    printf("\n");
}

static int about_one(rast_quat q, int digits)
{
    char b[2][64];
    say_quat("a", q, digits);
    printf("S(a) = %s, V(a) = ", notation_number(q.w, digits, b[0], sizeof b[0]));
    say_vec3(rast_quat_vector(q), digits);
    printf("\n");
    say_quat("conjugate", rast_quat_conj(q), digits);
    printf("|a| = %s, |a|^2 = %s\n", notation_number(rast_quat_norm(q), digits, b[0], sizeof b[0]),
           notation_number(rast_quat_norm2(q), digits, b[1], sizeof b[1]));
    rast_quat inv;
    rast_quat_polar polar;
    if (rast_quat_inverse(q, &inv) != RAST_OK || rast_quat_to_polar(q, &polar) != RAST_OK) {
        printf("a = 0 has no inverse and no polar form\n");
        return EXIT_OK;
    }
    say_quat("a^-1", inv, digits);
    say_polar("a", &polar, digits);
    printf("as a rotation, a / |a| turns p -> q p q^-1 by 2 theta = %s about I\n",
           notation_number(2 * polar.half_angle_deg, digits, b[0], sizeof b[0]));
    return EXIT_OK;
}

/* ab = (a0 a1 a2 a3) . M(b), the matrix shown (§5.4). */
static int times(rast_quat qa, rast_quat qb, int digits)
{
    say_quat("a", qa, digits);
    say_quat("b", qb, digits);
    rast_mat4 mb = rast_quat_product_matrix(qb);
    notation_matrix4(stdout, "M(b)", &mb, digits);
    rast_quat_row row = rast_quat_row_mul_mat4(rast_quat_to_row(qa), mb);
    printf("ab = (a0 a1 a2 a3) . M(b) = ");
    notation_tuple(stdout, row.a, 4, digits);
    printf("\n");
    say_quat("ab", rast_quat_from_row(row), digits);
    return EXIT_OK;
}

static int power(rast_quat q, const char *word, int digits)
{
    int n = 0;
    char *end = NULL;
    long v = strtol(word, &end, 10);
    if (*word == '\0' || *end != '\0' || v < -1000 || v > 1000) {
        return calc_usage_error("power wants a whole number from -1000 to 1000, not '%s'", word);
    }
    n = (int)v;
    rast_quat out;
    rast_quat_polar polar;
    if (rast_quat_pow(q, n, &out) != RAST_OK || rast_quat_pow_polar(q, n, &polar) != RAST_OK) {
        fprintf(stderr,
                "rast calc: a^%d has no value here (a = 0 with a power below 1, or too "
                "large)\n",
                n);
        return EXIT_RENDER;
    }
    say_quat("a", q, digits);
    char name[32];
    snprintf(name, sizeof name, "a^%d", n);
    say_quat(name, out, digits);
    say_polar(name, &polar, digits);
    return EXIT_OK;
}

static int roots(rast_quat q, int digits)
{
    rast_quat s[2];
    if (rast_quat_sqrt(q, s) != RAST_OK) {
        fprintf(stderr, "rast calc: this quaternion's square roots are not one pair (a negative "
                        "real number has a whole sphere of them)\n");
        return EXIT_RENDER;
    }
    say_quat("a", q, digits);
    say_quat("s1", s[0], digits);
    say_quat("s2", s[1], digits);
    return EXIT_OK;
}

int calc_quat(const calc_args *a)
{
    rast_quat qa, qb;
    if (a->word_count < 2 || a->word_count > 4) {
        return calc_usage_error("quat wants A, A times|plus|minus B, A power N or A sqrt");
    }
    if (!read_quat(a, 1, &qa)) {
        return EXIT_RENDER;
    }
    if (a->word_count == 2) {
        return about_one(qa, a->digits);
    }
    const char *op = a->words[2];
    if (a->word_count == 3 && strcmp(op, "sqrt") == 0) {
        return roots(qa, a->digits);
    }
    if (a->word_count == 4 && strcmp(op, "power") == 0) {
        return power(qa, a->words[3], a->digits);
    }
    bool binary = strcmp(op, "times") == 0 || strcmp(op, "plus") == 0 || strcmp(op, "minus") == 0;
    if (!binary || a->word_count != 4) {
        return calc_usage_error("quat: '%s' is not times, plus, minus, power N or sqrt here", op);
    }
    if (!read_quat(a, 3, &qb)) {
        return EXIT_RENDER;
    }
    if (strcmp(op, "times") == 0) {
        return times(qa, qb, a->digits);
    }
    say_quat(strcmp(op, "plus") == 0 ? "a + b" : "a - b",
             strcmp(op, "plus") == 0 ? rast_quat_add(qa, qb) : rast_quat_sub(qa, qb), a->digits);
    return EXIT_OK;
}
