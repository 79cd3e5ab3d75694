/* nutate — shortest round-trip text for a double (nutate/format.h).
 *
 * Why not always %.17g: it round-trips, but prints 0.1 as 0.10000000000000001, which a reader
 * of the CSV takes for noise. Why these three: a double has 15.95 decimal digits, so every
 * decimal with at most 15 significant digits survives the trip decimal -> double -> %.15g
 * (the double is within half an ulp, 1.1e-16 relative, of the decimal, far inside %.15g's
 * rounding step of 1e-15); %.15g therefore finds every value that was typed, or computed
 * exactly, in 15 digits or fewer. Values that need more get 16 or 17 digits, and 17 always
 * round-trip (IEEE 754-2008, 5.12.2). tests/test_format.c checks 300 000 random doubles.
 * And the one number reader (scenario values, --set, the command's options). */
#include "nutate/format.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int nt_format_double(char *buf, size_t size, double v)
{
    char tmp[NT_FORMAT_DOUBLE_MAX];
    int n = 0;
    if (!isfinite(v)) {
        n = snprintf(tmp, sizeof tmp, "%.17g", v);
    } else {
        int digits = 15;
        for (; digits <= 17; digits++) {
            n = snprintf(tmp, sizeof tmp, "%.*g", digits, v);
            if (digits == 17 || strtod(tmp, NULL) == v)
                break;
        }
        /* Fewest significant digits, not fewest characters: near 1e16 %.16g's
         * 7.680712908911659e+16 is longer than %.17g's 76807129089116592, whose last digit is
         * not information. */
    }
    if (size > 0) {
        size_t len = (size_t)n < size ? (size_t)n : size - 1;
        memcpy(buf, tmp, len);
        buf[len] = 0;
    }
    return n;
}

nt_parse_status nt_parse_double_at(const char *s, const char *stops, const char **end, double *out)
{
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
