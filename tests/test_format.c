/* nutate — nt_format_double (src/core/format.c, src/core/shortest.c): the shortest decimal that
 * reads back exactly, laid out as printf's %g. Checked on fixed cases; on every power of two
 * (normal and subnormal, both signs); on the first and last 20 000 subnormals and on 200 000
 * random ones; on +-0, +-DBL_MAX, DBL_MIN; and on 10 000 000 random bit patterns (every exponent,
 * both signs): each must read back bit for bit through strtod. A sample (every 250th random
 * pattern, all the powers of two, every 20th to 50th subnormal) is compared with two references
 * built from printf and strtod: the fewest digits of any decimal that reads back (the
 * correctly rounded k-digit decimal or its two k-digit neighbours, k = 1 .. 17) and, among
 * those, the nearest; and the text of the earlier trial of %.15g, %.16g and %.17g, which must
 * be the same bytes wherever that trial found the fewest digits. 100 000 random decimals of
 * 1 to 15 significant digits must come back as exactly that decimal's %.15g text.
 *
 *   test_format [N [K]]   N random patterns (10 000 000), every K-th against the references
 *                         (250); the slow-labelled run (test_format_full) is 20 000 000 and 100. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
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
    static const struct {
        double v;
        const char *want;
    } cases[] = {
        { 0.1, "0.1" },
        { 0.3, "0.3" },
        { 1.0, "1" },
        { 0.0, "0" },
        { -0.0, "-0" },
        { 100.0, "100" },
        { 1e-5, "1e-05" },
        { 1.0 / 3.0, "0.3333333333333333" },
        { 0.1 + 0.2, "0.30000000000000004" },
        { 2.0 / 3.0, "0.6666666666666666" },
        { 101.26, "101.26" },
        { 8.4, "8.4" },
        { DBL_MAX, "1.7976931348623157e+308" },
        { DBL_MIN, "2.2250738585072014e-308" },
        /* the smallest subnormal: 1 digit reads back (its neighbours are 1e-323 away); the
         * earlier trial of %.15g wrote 4.94065645841247e-324 */
        { 4.9406564584124654e-324, "5e-324" },
        { 1e23, "1e+23" },
        { 76807129089116592.0, "7.680712908911659e+16" }, /* 16 digits, though more characters */
        { INFINITY, "inf" },
        { -INFINITY, "-inf" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        ENSURE_MSG(strcmp(fmt(cases[i].v), cases[i].want) == 0, "%.17g: '%s', want '%s'", cases[i].v, fmt(cases[i].v),
                   cases[i].want);
    ENSURE(strcmp(fmt(NAN), "nan") == 0 || strcmp(fmt(NAN), "-nan") == 0);
    /* snprintf's contract: the full length returned, the text cut and terminated */
    char small[4];
    ENSURE(nt_format_double(small, sizeof small, 0.125) == 5 && strcmp(small, "0.1") == 0);
    ENSURE(nt_format_double(NULL, 0, 0.125) == 5);
}

/* The earlier writer: the first of %.15g, %.16g, %.17g that reads back. */
static void trial_format(char *buf, size_t size, double v)
{
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, v);
        if (digits == 17 || strtod(buf, NULL) == v)
            return;
    }
}

static bool reads_back(const char *s, double v)
{
    double back = strtod(s, NULL);
    return memcmp(&back, &v, sizeof v) == 0;
}

/* "d.ddde+x" for digits m (no trailing zeros kept) times 10^x10. */
static int canonical(unsigned long long m, int x10, char *out, size_t size)
{
    while (m % 10 == 0) {
        m /= 10;
        x10++;
    }
    char d[24];
    int k = snprintf(d, sizeof d, "%llu", m);
    snprintf(out, size, "%c%s%se%+03d", d[0], k > 1 ? "." : "", d + 1, x10 + k - 1);
    return k;
}

/* printf's reference for a finite, non-zero v: the fewest significant digits k of any decimal
 * that reads back as v, and the nearest such decimal, as canonical() writes it. For each k the
 * nearest k-digit decimal is printf's correctly rounded %.<k-1>e; when it does not read back,
 * only one of its two k-digit neighbours can (the interval that reads back is convex). */
static int reference_digits(double v, char *want, size_t size)
{
    v = fabs(v);
    unsigned long long p10 = 1; /* 10^(k-1) */
    for (int k = 1; k <= 17; k++, p10 *= 10) {
        char c[64];
        snprintf(c, sizeof c, "%.*e", k - 1, v);
        char *e = strchr(c, 'e');
        int x = atoi(e + 1) - (k - 1); /* c = m * 10^x */
        unsigned long long m = 0;
        for (const char *q = c; q < e; q++)
            if (*q >= '0' && *q <= '9')
                m = m * 10 + (unsigned long long)(*q - '0');
        unsigned long long cand[3] = { m, m + 1, m - 1 };
        int cx[3] = { x, x, x };
        if (m - 1 < p10) { /* below 10^(k-1): the k-digit neighbour is 99..9 a decade down */
            cand[2] = p10 * 10 - 1;
            cx[2] = x - 1;
        }
        for (int i = 0; i < 3; i++) {
            char t[64];
            snprintf(t, sizeof t, "%llue%d", cand[i], cx[i]);
            if (reads_back(t, v)) {
                canonical(cand[i], cx[i], want, size);
                return k;
            }
        }
    }
    return -1;
}

/* Our text as canonical() writes it; returns its significant digits. */
static int normalise(const char *s, char *out, size_t size)
{
    unsigned long long m = 0;
    int after_point = 0, i = 0;
    bool point = false;
    for (; s[i] && s[i] != 'e'; i++) {
        if (s[i] == '.')
            point = true;
        else if (s[i] >= '0' && s[i] <= '9') {
            m = m * 10 + (unsigned long long)(s[i] - '0');
            after_point += point;
        }
    }
    int x10 = (s[i] == 'e' ? atoi(s + i + 1) : 0) - after_point;
    return canonical(m, x10, out, size);
}

/* One double checked: reads back; with `ref`, the references agree. Returns false on a fault
 * (reported up to a few times through *bad). */
static bool check_one(double v, bool ref, int *bad, int *differs_trial)
{
    char buf[NT_FORMAT_DOUBLE_MAX];
    int len = nt_format_double(buf, sizeof buf, v);
    bool ok = len == (int)strlen(buf) && reads_back(buf, v);
    if (ok && ref && v != 0) {
        char want[64], got[64];
        int k = reference_digits(v, want, sizeof want);
        int n = normalise(buf, got, sizeof got);
        ok = n == k && strcmp(want, got) == 0;
        if (!ok && (*bad)++ < 5)
            fprintf(stderr, "  %.17g: '%s' (%s, %d digits), reference %s (%d digits)\n", v, buf, got, n, want, k);
        char trial[64];
        trial_format(trial, sizeof trial, v);
        if (strcmp(trial, buf) != 0) {
            char tn[64];
            int tk = normalise(trial, tn, sizeof tn);
            (*differs_trial)++;
            if (tk <= k && (*bad)++ < 5) /* the trial's digits were the fewest: same bytes */
                fprintf(stderr, "  %.17g: '%s', the trial wrote '%s' in as few digits\n", v, buf, trial);
            ok = ok && tk > k;
        }
        return ok;
    }
    if (!ok && (*bad)++ < 5)
        fprintf(stderr, "  %.17g: '%s' does not read back\n", v, buf);
    return ok;
}

static long g_count = 10000000;
static long g_every = 250;

static void test_random_bits(void)
{
    int bad = 0, differs = 0;
    long checked = 0, refs = 0;
    for (long i = 0; i < g_count; i++) {
        uint64_t bits = next_u64();
        double v;
        memcpy(&v, &bits, sizeof v);
        if (!isfinite(v))
            continue;
        bool ref = i % g_every == 0;
        check_one(v, ref, &bad, &differs);
        checked++;
        refs += ref;
    }
    ENSURE_MSG(bad == 0, "%d of %ld random doubles wrong (%ld against the references)", bad, checked, refs);
    fprintf(stderr,
            "  %ld random doubles read back, %ld against the references (%d differ from the trial, "
            "all in fewer digits)\n",
            checked, refs, differs);
}

static void test_powers_of_two(void)
{
    int bad = 0, differs = 0;
    for (int e = -1074; e <= 1023; e++)
        for (int sign = 1; sign >= -1; sign -= 2)
            check_one(sign * ldexp(1.0, e), true, &bad, &differs);
    ENSURE_MSG(bad == 0, "%d of 4196 powers of two wrong", bad);
    fprintf(stderr, "  4196 powers of two: %d written in fewer digits than the trial's\n", differs);
}

static void test_subnormals_and_limits(void)
{
    int bad = 0, differs = 0;
    for (uint64_t m = 1; m <= 20000; m++) {
        uint64_t top = (1ull << 52) - m;
        double lo, hi;
        memcpy(&lo, &m, sizeof lo);
        memcpy(&hi, &top, sizeof hi);
        check_one(lo, m % 20 == 0, &bad, &differs);
        check_one(-hi, m % 20 == 0, &bad, &differs);
    }
    for (int i = 0; i < 200000; i++) {
        uint64_t m = next_u64() & ((1ull << 52) - 1);
        double v;
        memcpy(&v, &m, sizeof v);
        check_one(v, i % 50 == 0, &bad, &differs);
    }
    const double limits[] = { 0.0,
                              -0.0,
                              DBL_MAX,
                              -DBL_MAX,
                              DBL_MIN,
                              -DBL_MIN,
                              DBL_TRUE_MIN,
                              nextafter(DBL_MIN, 0),
                              nextafter(DBL_MAX, 0),
                              1.0,
                              nextafter(1.0, 2),
                              nextafter(1.0, 0),
                              1e22,
                              1e23,
                              9007199254740993.0,
                              5e-324 };
    for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++)
        check_one(limits[i], true, &bad, &differs);
    ENSURE_MSG(bad == 0, "%d subnormals or limits wrong", bad);
    ENSURE(strcmp(fmt(-0.0), "-0") == 0 && strcmp(fmt(0.0), "0") == 0);
    ENSURE(strcmp(fmt(-DBL_MAX), "-1.7976931348623157e+308") == 0);
    ENSURE(strcmp(fmt(DBL_TRUE_MIN), "5e-324") == 0);
    ENSURE(strcmp(fmt(nextafter(DBL_MIN, 0)), "2.225073858507201e-308") == 0);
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
        snprintf(typed, sizeof typed, "%s%c.%.*se%d", (next_u64() & 1) ? "-" : "", mdigits[0], digits - 1, mdigits + 1,
                 exp10);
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

int main(int argc, char **argv)
{
    if (argc > 1)
        g_count = atol(argv[1]);
    if (argc > 2)
        g_every = atol(argv[2]) > 0 ? atol(argv[2]) : 1;
    RUN(test_parse);
    RUN(test_fixed_cases);
    RUN(test_powers_of_two);
    RUN(test_subnormals_and_limits);
    RUN(test_random_bits);
    RUN(test_short_decimals_stay_short);
    return nt_test_finish();
}
