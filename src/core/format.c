/* nutate — shortest round-trip text for a double (nutate/format.h).
 *
 * Why not always %.17g: it round-trips, but prints 0.1 as 0.10000000000000001, which a reader
 * of the CSV takes for noise. The digits are the shortest that read back (src/core/shortest.c,
 * no printf and no strtod); they are laid out as printf's %.<P>g would lay them out, with
 * P = 15 for up to 15 digits and P = the digit count for 16 and 17: the text earlier versions
 * wrote by trying %.15g, %.16g and %.17g with strtod, for every double for which that trial
 * found the shortest digits (all but a few powers of two and subnormals, where the trial
 * wrote more digits than needed). tests/test_format.c checks it against strtod and printf.
 * And the one number reader (scenario values, --set, the command's options). */
#include "nutate/format.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shortest.h"

/* clang-format off: tables laid out as they read */
static const char two_digits[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                                 "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                                 "8081828384858687888990919293949596979899";

static const uint64_t pow10[17] = { 1u,
                                    10u,
                                    100u,
                                    1000u,
                                    10000u,
                                    100000u,
                                    1000000u,
                                    10000000u,
                                    100000000u,
                                    1000000000u,
                                    10000000000u,
                                    100000000000u,
                                    1000000000000u,
                                    10000000000000u,
                                    100000000000000u,
                                    1000000000000000u,
                                    10000000000000000u };
/* clang-format on */

/* v < 10^4 as four digits, v < 10^8 as eight (leading zeros kept). */
static void put4(char *p, uint32_t v)
{
    memcpy(p, two_digits + 2 * (v / 100), 2);
    memcpy(p + 2, two_digits + 2 * (v % 100), 2);
}

static void put8(char *p, uint32_t v)
{
    put4(p, v / 10000);
    put4(p + 4, v % 10000);
}

/* The text of a finite v into tmp (room for NT_FORMAT_DOUBLE_MAX); returns its length. */
static int format_finite(char *tmp, double v)
{
    char *p = tmp;
    if (signbit(v))
        *p++ = '-';
    if (v == 0) {
        *p++ = '0';
        return (int)(p - tmp);
    }
    nt_decimal d = nt_shortest_decimal(v);
    int n = 1;
    while (n < 17 && d.digits >= pow10[n])
        n++;
    /* All 17 places, leading zeros included, in three independent parts; the digits are the
     * last n of them. */
    char all[17];
    uint32_t hi = (uint32_t)(d.digits / 10000000000000000u);
    uint64_t rest = d.digits % 10000000000000000u;
    all[0] = (char)('0' + (char)hi);
    put8(all + 1, (uint32_t)(rest / 100000000u));
    put8(all + 9, (uint32_t)(rest % 100000000u));
    const char *digits = all + 17 - n;
    int x = d.exponent + n - 1; /* the exponent of the first digit */
    int precision = n > 15 ? n : 15;
    if (x < -4 || x >= precision) { /* d.ddde+XX */
        *p++ = digits[0];
        if (n > 1) {
            *p++ = '.';
            memcpy(p, digits + 1, (size_t)(n - 1));
            p += n - 1;
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100)
            *p++ = (char)('0' + ax / 100);
        *p++ = (char)('0' + ax / 10 % 10);
        *p++ = (char)('0' + ax % 10);
    } else if (x < 0) { /* 0.000ddd */
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -x - 1; i++)
            *p++ = '0';
        memcpy(p, digits, (size_t)n);
        p += n;
    } else { /* ddd.ddd or ddd000 */
        for (int i = 0; i <= x; i++)
            *p++ = i < n ? digits[i] : '0';
        if (n > x + 1) {
            *p++ = '.';
            memcpy(p, digits + x + 1, (size_t)(n - x - 1));
            p += n - x - 1;
        }
    }
    return (int)(p - tmp);
}

int nt_format_double(char *buf, size_t size, double v)
{
    char tmp[NT_FORMAT_DOUBLE_MAX];
    int n = isfinite(v) ? format_finite(tmp, v) : snprintf(tmp, sizeof tmp, "%.17g", v);
    if (size > 0 && buf) {
        size_t len = (size_t)n < size ? (size_t)n : size - 1;
        memcpy(buf, tmp, len);
        buf[len] = 0;
    }
    return n;
}

nt_parse_status nt_parse_double_at(const char *s, const char *stops, const char **end, double *out)
{
    if (!s || !end || !out)
        return NT_PARSE_NOT_A_NUMBER;
    char *e;
    errno = 0;
    double v = strtod(s, &e);
    *end = e;
    if (e == s || (*e && !isspace((unsigned char)*e) && !(stops && strchr(stops, *e))))
        return NT_PARSE_NOT_A_NUMBER;
    if (!isfinite(v) || errno == ERANGE)
        return NT_PARSE_NOT_FINITE;
    *out = v;
    return NT_PARSE_OK;
}

bool nt_parse_double(const char *s, double *out)
{
    if (!s || !*s)
        return false;
    const char *end;
    double v;
    if (nt_parse_double_at(s, NULL, &end, &v) != NT_PARSE_OK || *end)
        return false;
    *out = v;
    return true;
}

bool nt_parse_int(const char *s, int *out)
{
    if (!s || !*s)
        return false;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (*end || errno == ERANGE || v < -2147483647L || v > 2147483647L)
        return false;
    *out = (int)v;
    return true;
}
