/*
 * Decimal numbers to doubles (scene/decimal.h, through scene/numbers.h):
 * bit for bit what the C library's strtod gives in the C locale, on the
 * cases known to break converters and on a million seeded random numbers of
 * every shape the scene and OBJ grammar allows: short and long, 17 to 20
 * digits, leading and trailing zeros, signs, exponents near the fast path's
 * edges, subnormal, huge, and decimal expansions of the midpoints between
 * neighbouring doubles. Also: the same in a locale whose decimal point is a
 * comma, when the system has one.
 */
#include "check.h"

#include "scene/decimal.h"
#include "scene/numbers.h"

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { RANDOM_CASES = 1000000 };

/* Each number is compared both ways: the converter alone, and
 * scene_parse_double, which must take all of it and say RANGE exactly when
 * strtod overflows. */
static void check_one(const char *s)
{
    size_t n = strlen(s);
    char *end = NULL;
    double want = strtod(s, &end);
    if (end != s + n) {
        fail_msg("the test made '%s', which strtod does not read whole", s);
    }
    double got = scene_decimal_to_double(s, n);
    if (memcmp(&got, &want, sizeof got) != 0) {
        fail_msg("'%s': read %.17g (%a), strtod says %.17g (%a)", s, got, got, want, want);
    }
    double parsed = 0;
    size_t used = 0;
    scene_num r = scene_parse_double(s, n, &parsed, &used);
    assert_int_equal(used, n);
    if (isfinite(want)) {
        assert_int_equal(r, SCENE_NUM_OK);
        assert_memory_equal(&parsed, &want, sizeof want);
    } else {
        assert_int_equal(r, SCENE_NUM_RANGE);
    }
}

static const char *const hard_cases[] = {
    /* zero, signs, the grammar's corners */
    "0",
    "-0",
    "+0",
    "0.",
    ".0",
    "-.0",
    "0e0",
    "-0e-999999",
    "0.000e+99999",
    "00000000",
    "1.",
    ".5",
    "+.5e-0",
    "5E3",
    "1.e5",
    "-1.5E+2",
    /* short decimals, the OBJ files' kind */
    "0.1",
    "0.2",
    "0.3",
    "-0.000031",
    "1.180000",
    "1.179135",
    "-0.007859",
    "0.123456",
    /* the fast path's edges: 2^53, 10^22, folded exponents */
    "9007199254740991",
    "9007199254740992",
    "9007199254740993",
    "9007199254740994",
    "9007199254740995",
    "18014398509481993",
    "4503599627370496.5",
    "4503599627370497.5",
    "1e22",
    "1e-22",
    "1e23",
    "1e-23",
    "123e20",
    "123e-20",
    "9e30",
    "9007199254740991e22",
    "9007199254740991e-22",
    "900719925474099e23",
    "1e37",
    "10000000000000000000000e0",
    "1.00000000000000000000000000",
    "100000000000000000000000000000e-30",
    /* 17 to 20 significant digits */
    "1448997445238699",
    "3.0540412e5",
    "0.500000000000000166533453693773481063544750213623046875",
    "1.50000000000000011102230246251565404236316680908203125",
    "9007199254740991.4999999999999999999999999999999995",
    "62.5364939768271845828",
    "8.10109172351e-10",
    "12345678901234567890",
    "1234567890123456789012345",
    "1.00000005960464477550",
    "1.0000000596046447755",
    "9.5367431640625e-7",
    "3.518437208883201171875e13",
    "7.038531e-26",
    "8.533e+68",
    "4.1006e-184",
    "9.998e+307",
    "9.9538452227e-280",
    "6.47660115e-260",
    "7.4e+47",
    "5.92e+48",
    "7.35e+66",
    "8.32116e+55",
    /* the normal / subnormal boundary and the smallest numbers */
    "2.2250738585072011e-308",
    "2.2250738585072012e-308",
    "2.2250738585072014e-308",
    "2.2250738585072009e-308",
    "4.4501477170144023e-308",
    "2.225073858507201136057409796709131975934819546351645648e-308",
    "4.9406564584124654e-324",
    "2.4703282292062327e-324",
    "2.4703282292062328e-324",
    "2.47032822920623272e-324",
    "1e-324",
    "5e-324",
    "3e-324",
    "1e-400",
    "-1e-400",
    /* the largest numbers and overflow */
    "1.7976931348623157e308",
    "1.7976931348623158e308",
    "1.7976931348623159e308",
    "1e308",
    "1e309",
    "-1e309",
    "179769313486231580793728971405303415079934132710037826936173778980444"
    "968292764750946649017977587207096330286416692887910946555547851940402"
    "630657488671505820681908902000708383676273854845817711531764475730270"
    "069855571366959622842914819860834936475292719074168444365510704342711"
    "559699508093042880177904174497791.9999999999999999999999",
    /* clamped exponents */
    "1e99999999999999999999",
    "1e-99999999999999999999",
    "0.0000001e100006",
    "1000000e-100006",
};

static void known_hard_cases(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof hard_cases / sizeof hard_cases[0]; i++) {
        check_one(hard_cases[i]);
    }
}

/* The longest number taken: 511 characters, and one character more is out
 * of range whatever it says. */
static void longest_numbers(void **state)
{
    (void)state;
    char s[SCENE_DECIMAL_MAX + 1];
    memset(s, '0', sizeof s);
    s[0] = '1';
    s[1] = '.';
    s[SCENE_DECIMAL_MAX - 2] = '1';
    s[SCENE_DECIMAL_MAX - 1] = '\0';
    check_one(s); /* 1.000...0001: the last digit matters to no double */
    memcpy(s + SCENE_DECIMAL_MAX - 6, "e-300", 6);
    check_one(s);
    memset(s, '9', SCENE_DECIMAL_MAX);
    s[SCENE_DECIMAL_MAX] = '\0';
    double v = 0;
    size_t used = 0;
    assert_int_equal(scene_parse_double(s, SCENE_DECIMAL_MAX, &v, &used), SCENE_NUM_RANGE);
}

static unsigned pick(rast_test_rng *rng, unsigned n)
{
    return (unsigned)rast_test_rng_uniform(rng, 0, n);
}

static size_t put_digits(rast_test_rng *rng, char *s, unsigned count)
{
    for (unsigned i = 0; i < count; i++) {
        s[i] = (char)('0' + pick(rng, 10));
    }
    return count;
}

/* How many digits a part of a random number has: mostly few, often 15 to
 * 20 (around the fast path's 2^53 and 19-digit limits), sometimes many. */
static unsigned digit_count(rast_test_rng *rng)
{
    switch (pick(rng, 8)) {
    case 0:
        return 0;
    case 1:
    case 2:
    case 3:
        return 1 + pick(rng, 7);
    case 4:
    case 5:
        return 15 + pick(rng, 6);
    case 6:
        return 20 + pick(rng, 30);
    default:
        return pick(rng, 200);
    }
}

/* A number by the grammar, its parts chosen at random. */
static void random_shape(rast_test_rng *rng, char *s)
{
    size_t k = 0;
    unsigned sign = pick(rng, 4);
    if (sign < 2) {
        s[k++] = sign ? '-' : '+';
    }
    unsigned zeros = pick(rng, 4) == 0 ? pick(rng, 30) : 0;
    memset(s + k, '0', zeros);
    k += zeros;
    k += put_digits(rng, s + k, digit_count(rng));
    if (pick(rng, 3) != 0) {
        s[k++] = '.';
        unsigned fzeros = pick(rng, 4) == 0 ? pick(rng, 30) : 0;
        memset(s + k, '0', fzeros);
        k += fzeros;
        k += put_digits(rng, s + k, digit_count(rng));
    }
    if (k == 0 || !(s[k - 1] >= '0' && s[k - 1] <= '9')) {
        s[k++] = (char)('0' + pick(rng, 10)); /* at least one digit */
    }
    static const unsigned spans[] = {0, 25, 25, 50, 350, 350, 400, 2000000};
    unsigned span = spans[pick(rng, 8)];
    if (span > 0) {
        s[k++] = pick(rng, 2) ? 'e' : 'E';
        unsigned esign = pick(rng, 3);
        if (esign < 2) {
            s[k++] = esign ? '-' : '+';
        }
        k += (size_t)sprintf(s + k, "%0*u", (int)(1 + pick(rng, 4)), pick(rng, span));
    }
    s[k] = '\0';
}

/* A random double's bits (normal, subnormal, huge), printed to a random
 * number of digits, or the exact midpoint between it and the next double,
 * printed to 17 to 60 digits: the ties and near-ties. */
static void random_double(rast_test_rng *rng, char *s)
{
    uint64_t bits = 0;
    for (int i = 0; i < 4; i++) {
        bits = (bits << 16) | pick(rng, 65536);
    }
    bits &= ~((uint64_t)1 << 63);
    if (pick(rng, 3) == 0) {
        bits &= ((uint64_t)1 << 52) - 1; /* subnormal */
    }
    double x;
    memcpy(&x, &bits, sizeof x);
    if (!(x < DBL_MAX)) {
        x = nextafter(DBL_MAX, 0); /* so that the next double is finite */
    }
    const char *sign = pick(rng, 2) ? "-" : "";
    if (pick(rng, 2)) {
        sprintf(s, "%s%.*e", sign, (int)pick(rng, 21), x);
    } else {
        long double mid = ((long double)x + (long double)nextafter(x, INFINITY)) / 2;
        sprintf(s, "%s%.*Le", sign, (int)(16 + pick(rng, 45)), mid);
    }
}

static void random_numbers_match_strtod(void **state)
{
    (void)state;
    rast_test_rng rng = rast_test_rng_seed(20260901);
    char s[SCENE_DECIMAL_MAX + 64];
    for (int i = 0; i < RANDOM_CASES; i++) {
        if (pick(&rng, 4) == 0) {
            random_double(&rng, s);
        } else {
            random_shape(&rng, s);
        }
        if (strlen(s) < SCENE_DECIMAL_MAX) {
            check_one(s);
        }
    }
}

/* Where the locale writes 1,5, the scene's 1.5 is still 1.5, on both
 * paths. */
static void comma_locale_reads_the_same(void **state)
{
    (void)state;
    static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8",  "fr_FR.UTF-8",
                                        "fr_FR.utf8",  "nl_NL.UTF-8", "ru_RU.UTF-8"};
    const char *fast = "1.5", *slow = "1.2345678901234567890123e-5";
    double want_slow = strtod(slow, NULL);
    const char *found = NULL;
    for (size_t i = 0; i < sizeof names / sizeof names[0] && found == NULL; i++) {
        found = setlocale(LC_NUMERIC, names[i]);
    }
    if (found == NULL) {
        skip(); /* no such locale on this system */
    }
    bool comma = strcmp(localeconv()->decimal_point, ",") == 0;
    double a = scene_decimal_to_double(fast, strlen(fast));
    double b = scene_decimal_to_double(slow, strlen(slow));
    setlocale(LC_NUMERIC, "C");
    assert_true(comma);
    assert_true(a == 1.5);
    assert_memory_equal(&b, &want_slow, sizeof b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(known_hard_cases),
        cmocka_unit_test(longest_numbers),
        cmocka_unit_test(random_numbers_match_strtod),
        cmocka_unit_test(comma_locale_reads_the_same),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
