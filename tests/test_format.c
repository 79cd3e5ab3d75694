/* nutate — nt_format_double (src/core/format.c): the shortest of %.15g/%.16g/%.17g that reads
 * back exactly. Checked on fixed cases, on 200 000 random bit patterns (every exponent, both
 * signs, subnormals: each must read back bit for bit, in no more significant digits than
 * %.17g's and in fewer for some), and on
 * 100 000 random decimals of 1 to 15 significant digits (each must come back as exactly that
 * decimal's %.15g text: the short form a person typed). */
#include <float.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/format.h"

static uint64_t g_state = 0x9E3779B97F4A7C15u;

static uint64_t next_u64(void) /* splitmix64: reproducible, no libc rand */
{
    uint64_t z = (g_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

static const char *fmt(double v)
{
    static char buf[NT_FORMAT_DOUBLE_MAX];
    nt_format_double(buf, sizeof buf, v);
    return buf;
}

static void test_fixed_cases(void)
{
    static const struct { double v; const char *want; } cases[] = {
        { 0.1, "0.1" }, { 0.3, "0.3" }, { 1.0, "1" }, { 0.0, "0" }, { -0.0, "-0" }, { 100.0, "100" },
        { 1e-5, "1e-05" }, { 1.0 / 3.0, "0.3333333333333333" }, { 0.1 + 0.2, "0.30000000000000004" },
        { 2.0 / 3.0, "0.6666666666666666" }, { 101.26, "101.26" }, { 8.4, "8.4" },
        { DBL_MAX, "1.7976931348623157e+308" }, { DBL_MIN, "2.2250738585072014e-308" },
        /* the smallest subnormal: 15 digits already read back (its neighbours are 1e-323 away) */
        { 4.9406564584124654e-324, "4.94065645841247e-324" }, { 1e23, "1e+23" },
        { 76807129089116592.0, "7.680712908911659e+16" }, /* 16 digits, though more characters */
        { INFINITY, "inf" }, { -INFINITY, "-inf" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        ENSURE_MSG(strcmp(fmt(cases[i].v), cases[i].want) == 0, "%.17g: '%s', want '%s'", cases[i].v,
                   fmt(cases[i].v), cases[i].want);
    ENSURE(strcmp(fmt(NAN), "nan") == 0 || strcmp(fmt(NAN), "-nan") == 0);
    /* snprintf's contract: the full length returned, the text cut and terminated */
    char small[4];
    ENSURE(nt_format_double(small, sizeof small, 0.125) == 5 && strcmp(small, "0.1") == 0);
    ENSURE(nt_format_double(NULL, 0, 0.125) == 5);
}

/* Significant digits of a %g text: the mantissa's digits, leading zeros not counted. */
static int sig_digits(const char *s)
{
    int n = 0;
    bool lead = true;
    for (; *s && *s != 'e'; s++) {
        if (*s < '0' || *s > '9')
            continue;
        if (lead && *s == '0')
            continue;
        lead = false;
        n++;
    }
    return n;
}

static void test_random_bits_round_trip(void)
{
    int bad = 0, longer = 0, n17 = 0;
    for (int i = 0; i < 200000; i++) {
        uint64_t bits = next_u64();
        double v;
        memcpy(&v, &bits, sizeof v);
        if (!isfinite(v))
            continue;
        char buf[NT_FORMAT_DOUBLE_MAX], ref[NT_FORMAT_DOUBLE_MAX];
        nt_format_double(buf, sizeof buf, v);
        snprintf(ref, sizeof ref, "%.17g", v);
        int n = sig_digits(buf), m = sig_digits(ref);
        double back = strtod(buf, NULL);
        if (memcmp(&back, &v, sizeof v) != 0 && bad++ < 5)
            fprintf(stderr, "  %s reads back as %.17g, not %.17g\n", buf, back, v);
        if (n > m && longer++ < 5)
            fprintf(stderr, "  %s has more digits than %s\n", buf, ref);
        n17 += n == m;
    }
    ENSURE_MSG(bad == 0, "%d of 200000 random doubles did not read back exactly", bad);
    ENSURE_MSG(longer == 0, "%d with more digits than %%.17g", longer);
    /* about half of all doubles need only 16 digits: far more than 1 in 10 must be shorter */
    ENSURE_MSG(n17 < 180000, "%d of 200000 written with 17 digits", n17);
}

static void test_short_decimals_stay_short(void)
{
    int bad = 0;
    for (int i = 0; i < 100000; i++) {
        int digits = 1 + (int)(next_u64() % 15);
        uint64_t mant = next_u64() % 1000000000000000u; /* < 1e15 */
        int exp10 = (int)(next_u64() % 40) - 20;
        char typed[64], want[64], mdigits[20];
        snprintf(mdigits, sizeof mdigits, "%015llu", (unsigned long long)mant);
        mdigits[0] = (char)('1' + (char)(next_u64() % 9)); /* a leading digit that is not 0 */
        snprintf(typed, sizeof typed, "%s%c.%.*se%d", (next_u64() & 1) ? "-" : "", mdigits[0], digits - 1,
                 mdigits + 1, exp10);
        double v = strtod(typed, NULL);
        snprintf(want, sizeof want, "%.15g", v);
        if (strcmp(fmt(v), want) != 0 && bad++ < 5)
            fprintf(stderr, "  typed %s: '%s', want '%s'\n", typed, fmt(v), want);
    }
    ENSURE_MSG(bad == 0, "%d of 100000 short decimals not written in their short form", bad);
}

/* The one number reader: whole strings for options, tokens for scenario lists. */
static void test_parse(void)
{
    double v = -1.0;
    ENSURE(nt_parse_double("0.1", &v) && v == 0.1);
    ENSURE(nt_parse_double("-2e3", &v) && v == -2000.0);
    ENSURE(!nt_parse_double("", &v) && !nt_parse_double("1x", &v) && !nt_parse_double("1 ", &v));
    ENSURE(!nt_parse_double("inf", &v) && !nt_parse_double("nan", &v) && !nt_parse_double("1e999", &v));
    ENSURE(!nt_parse_double("1e-400", &v)); /* underflow: ERANGE, refused like overflow */
    int i = 0;
    ENSURE(nt_parse_int("-42", &i) && i == -42);
    ENSURE(!nt_parse_int("4.2", &i) && !nt_parse_int("99999999999", &i));
    const char *end;
    ENSURE(nt_parse_double_at("1.5, 2", ",", &end, &v) == NT_PARSE_OK && v == 1.5 && *end == ',');
    ENSURE(nt_parse_double_at("1.5,2", NULL, &end, &v) == NT_PARSE_NOT_A_NUMBER);
    ENSURE(nt_parse_double_at("abc", ",", &end, &v) == NT_PARSE_NOT_A_NUMBER);
    ENSURE(nt_parse_double_at("1e999 2", ",", &end, &v) == NT_PARSE_NOT_FINITE);
}

int main(void)
{
    RUN(test_parse);
    RUN(test_fixed_cases);
    RUN(test_random_bits_round_trip);
    RUN(test_short_decimals_stay_short);
    return nt_test_finish();
}
