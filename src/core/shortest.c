/* nutate — the shortest decimal that reads back as a double (shortest.h): Ulf Adams' Ryu
 * algorithm ("Ryū: fast float-to-string conversion", PLDI 2018), written for nutate.
 *
 * A double is m2 * 2^e2. Every decimal strictly inside (or, for an even m2, on) the interval
 * halfway to its two neighbours, [4 m2 - 1 - s, 4 m2 + 2] * 2^(e2 - 2) (s = 1 except at a
 * power of two, whose lower neighbour is nearer), reads back as it. The three bounds are
 * multiplied by 2^e2 / 10^q for a q chosen so that they keep 17 to 18 digits, using a 125-bit
 * power of five (shortest_tables.h) and 64 x 128-bit products; then digits are removed from
 * the right while the bounds still differ, and the last one rounds the middle. Whether the
 * dropped part of a bound was exactly zero (a decimal on the bound) is known only for small q:
 * it is tracked there, exactly, and beyond it never happens. tests/test_format.c checks it
 * against strtod and against printf's correctly rounded digits. */
#include "shortest.h"

#include <stdbool.h>
#include <string.h>

#include "shortest_tables.h"

__extension__ typedef unsigned __int128 nt_u128;

enum { MANTISSA_BITS = 52, EXPONENT_BIAS = 1023 };

/* ceil(log2(5^e)) for e >= 1, and 1 for e = 0 (exact for 0 <= e <= 3528). */
static int pow5_bits(int e)
{
    return (int)(((uint32_t)e * 1217359u) >> 19) + 1;
}

/* floor(log10(2^e)), 0 <= e <= 1650. */
static uint32_t log10_pow2(int e)
{
    return ((uint32_t)e * 78913u) >> 18;
}

/* floor(log10(5^e)), 0 <= e <= 2620. */
static uint32_t log10_pow5(int e)
{
    return ((uint32_t)e * 732923u) >> 20;
}

static bool multiple_of_pow5(uint64_t v, uint32_t p)
{
    uint32_t count = 0;
    while (v % 5 == 0 && v > 0) {
        v /= 5;
        count++;
    }
    return count >= p;
}

static bool multiple_of_pow2(uint64_t v, uint32_t p)
{
    return (v & ((1ull << p) - 1)) == 0;
}

/* (m * mul) >> j, mul a 128-bit table entry, j >= 64. */
static uint64_t mul_shift(uint64_t m, const uint64_t mul[2], int j)
{
    nt_u128 lo = (nt_u128)m * mul[0];
    nt_u128 hi = (nt_u128)m * mul[1];
    return (uint64_t)(((lo >> 64) + hi) >> (j - 64));
}

nt_decimal nt_shortest_decimal(double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    uint64_t mantissa = bits & ((1ull << MANTISSA_BITS) - 1);
    uint32_t biased = (uint32_t)((bits >> MANTISSA_BITS) & 0x7ffu);

    int e2;
    uint64_t m2;
    if (biased == 0) { /* subnormal */
        e2 = 1 - EXPONENT_BIAS - MANTISSA_BITS - 2;
        m2 = mantissa;
    } else {
        e2 = (int)biased - EXPONENT_BIAS - MANTISSA_BITS - 2;
        m2 = (1ull << MANTISSA_BITS) | mantissa;
    }
    bool accept_bounds = (m2 & 1) == 0; /* ties to even: an even m2 owns its bounds */
    uint64_t mv = 4 * m2;
    uint32_t mm_shift = mantissa != 0 || biased <= 1; /* 0: a power of two, lower gap halved */

    /* The bounds, scaled: vm < vr < vp (digits), times 10^e10. */
    uint64_t vr, vp, vm;
    int e10;
    bool vm_trailing_zeros = false, vr_trailing_zeros = false;
    if (e2 >= 0) {
        uint32_t q = log10_pow2(e2) - (e2 > 3);
        e10 = (int)q;
        int k = NT_POW5_INV_BITS + pow5_bits((int)q) - 1;
        int i = -e2 + (int)q + k;
        vr = mul_shift(4 * m2, nt_pow5_inv[q], i);
        vp = mul_shift(4 * m2 + 2, nt_pow5_inv[q], i);
        vm = mul_shift(4 * m2 - 1 - mm_shift, nt_pow5_inv[q], i);
        if (q <= 21) {
            /* Only one of mv - 1 - s, mv, mv + 2 can be a multiple of 5. */
            if (mv % 5 == 0)
                vr_trailing_zeros = multiple_of_pow5(mv, q);
            else if (accept_bounds)
                vm_trailing_zeros = multiple_of_pow5(mv - 1 - mm_shift, q);
            else
                vp -= multiple_of_pow5(mv + 2, q); /* the upper bound itself is excluded */
        }
    } else {
        uint32_t q = log10_pow5(-e2) - (-e2 > 1);
        e10 = (int)q + e2;
        int i = -e2 - (int)q;
        int k = pow5_bits(i) - NT_POW5_BITS;
        int j = (int)q - k;
        vr = mul_shift(4 * m2, nt_pow5[i], j);
        vp = mul_shift(4 * m2 + 2, nt_pow5[i], j);
        vm = mul_shift(4 * m2 - 1 - mm_shift, nt_pow5[i], j);
        if (q <= 1) {
            /* mv = 4 m2 has two trailing zero bits; mv - 1 - s has one iff s = 1. */
            vr_trailing_zeros = true;
            if (accept_bounds)
                vm_trailing_zeros = mm_shift == 1;
            else
                --vp; /* mv + 2 has one: the excluded upper bound is exact, step below it */
        } else if (q < 63) {
            vr_trailing_zeros = multiple_of_pow2(mv, q);
        }
    }

    /* Remove digits while the bounds still differ in what is left. */
    int removed = 0;
    uint32_t last_removed = 0;
    uint64_t out;
    if (vm_trailing_zeros || vr_trailing_zeros) {
        /* The exact case (rare): track whether everything removed was zero. */
        while (vp / 10 > vm / 10) {
            vm_trailing_zeros &= vm % 10 == 0;
            vr_trailing_zeros &= last_removed == 0;
            last_removed = (uint32_t)(vr % 10);
            vr /= 10;
            vp /= 10;
            vm /= 10;
            ++removed;
        }
        if (vm_trailing_zeros) {
            while (vm % 10 == 0) {
                vr_trailing_zeros &= last_removed == 0;
                last_removed = (uint32_t)(vr % 10);
                vr /= 10;
                vp /= 10;
                vm /= 10;
                ++removed;
            }
        }
        if (vr_trailing_zeros && last_removed == 5 && vr % 2 == 0)
            last_removed = 4; /* exactly half way: to the even digit */
        out = vr + ((vr == vm && (!accept_bounds || !vm_trailing_zeros)) || last_removed >= 5);
    } else {
        bool round_up = false;
        if (vp / 100 > vm / 100) { /* two at a time first: most doubles lose at least two */
            round_up = vr % 100 >= 50;
            vr /= 100;
            vp /= 100;
            vm /= 100;
            removed += 2;
        }
        while (vp / 10 > vm / 10) {
            round_up = vr % 10 >= 5;
            vr /= 10;
            vp /= 10;
            vm /= 10;
            ++removed;
        }
        out = vr + (vr == vm || round_up);
    }
    int exponent = e10 + removed;
    while (out % 10 == 0) { /* a round-up can end in zeros; they are no digits of the value */
        out /= 10;
        exponent++;
    }
    return (nt_decimal){ .digits = out, .exponent = exponent };
}
