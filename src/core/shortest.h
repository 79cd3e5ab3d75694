/* nutate — the shortest decimal that reads back as a given double (src/core/shortest.c).
 * Internal to the library (nutate/format.h writes it as text). Thread rule: pure, any thread. */
#ifndef NT_SHORTEST_H
#define NT_SHORTEST_H

#include <stdint.h>

/* A finite, non-zero |v| as digits * 10^exponent: digits has the fewest significant digits
 * (1 to 17, no trailing zero) of any decimal that rounds to v (round to nearest, ties to even,
 * as strtod reads), and of those it is the nearest to v (ties: the even one). The sign is not
 * part of it. */
typedef struct nt_decimal {
    uint64_t digits; /* 1 .. 99999999999999999 */
    int exponent;    /* power of ten, -343 .. 308 */
} nt_decimal;

nt_decimal nt_shortest_decimal(double v);

#endif
