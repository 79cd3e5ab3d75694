/* nutate plot — axis ranges and "nice" ticks: multiples of 1, 2 or 5 times a power of ten,
 * labelled with a common power of ten or an offset when plain decimals would be unreadable. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "nutate/plot.h"

/* Tolerance, in steps, for a tick sitting on a range end: the range ends come from data and
 * padding arithmetic, so 0..7.3 must still contain 0 when lo is -1e-17. */
#define TICK_EPS 1e-9

static int tick_count(double lo, double hi, double step, double *first_k)
{
    double k0 = ceil(lo / step - TICK_EPS);
    double k1 = floor(hi / step + TICK_EPS);
    *first_k = k0;
    double n = k1 - k0 + 1.0;
    return n < 0.0 ? 0 : (n > 1e9 ? 1000000000 : (int)n);
}

/* Replaces the ASCII '-' of a formatted number by U+2212 MINUS SIGN (typographic minus). */
static void put_number(char *buf, size_t size, const char *num)
{
    if (num[0] == '-')
        snprintf(buf, size, "\xe2\x88\x92%s", num + 1);
    else
        snprintf(buf, size, "%s", num);
}

void nt_plot_ticks_compute(double lo, double hi, int max_count, nt_plot_ticks *dest)
{
    if (!dest)
        return;
    memset(dest, 0, sizeof *dest);
    if (max_count < 2)
        max_count = 2;
    if (max_count > NT_PLOT_MAX_TICKS)
        max_count = NT_PLOT_MAX_TICKS;
    if (!isfinite(lo) || !isfinite(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (!(hi > lo)) {
        double half = lo != 0.0 ? fabs(lo) * 0.01 : 1.0;
        hi = lo + half;
        lo -= half;
    }
    double span = hi - lo;
    /* Start one decade below the step that would give max_count ticks, walk up 1-2-5. */
    double decade = pow(10.0, floor(log10(span / max_count)) - 1.0);
    static const double mult[3] = { 1.0, 2.0, 5.0 };
    double step = decade, k0 = 0.0;
    int count = 0;
    for (int guard = 0; guard < 30; guard++) {
        int decades = guard / 3; /* whole decades above the first */
        step = mult[guard % 3] * decade * pow(10.0, decades);
        count = tick_count(lo, hi, step, &k0);
        if (count <= max_count && count >= 1)
            break;
    }
    if (count < 1 || count > max_count) { /* cannot happen for finite ranges; be safe */
        count = 1;
        k0 = 0.0;
    }
    dest->count = count;
    dest->step = step;
    for (int i = 0; i < count; i++) {
        double v = (k0 + i) * step;
        dest->values[i] = fabs(v) < step * TICK_EPS ? 0.0 : v;
    }

    /* Offset for a narrow range far from zero: the labels then show small differences. */
    double far = fmax(fabs(lo), fabs(hi));
    if (step < 1e-4 * far) {
        double p = 10.0 * pow(10.0, ceil(log10(span))); /* a round number well past the span */
        dest->offset = round((lo + hi) / 2.0 / p) * p;
    }
    double big = 0.0;
    for (int i = 0; i < count; i++)
        big = fmax(big, fabs(dest->values[i] - dest->offset));
    if (big == 0.0)
        big = step;
    if (big < 1e-2 || big >= 1e5)
        dest->exponent = (int)floor(log10(big) + 1e-12);
    double scaled = step / pow(10.0, dest->exponent);
    int dec = (int)-floor(log10(scaled) + 1e-9);
    dest->decimals = dec < 0 ? 0 : (dec > 15 ? 15 : dec);
}

void nt_plot_tick_label(const nt_plot_ticks *t, double value, char *buf, size_t size)
{
    if (!t || !buf)
        return;
    double d = (value - t->offset) / pow(10.0, t->exponent);
    double scaled_step = t->step / pow(10.0, t->exponent);
    if (fabs(d) < scaled_step * 1e-6)
        d = 0.0;
    char num[64];
    snprintf(num, sizeof num, "%.*f", t->decimals, d);
    if (strspn(num, "-0.") == strlen(num)) /* "-0.00" */
        snprintf(num, sizeof num, "%.*f", t->decimals, 0.0);
    put_number(buf, size, num);
}

void nt_plot_ticks_note(const nt_plot_ticks *t, char *buf, size_t size)
{
    if (!t || !buf)
        return;
    char scale[64] = "", off[96] = "";
    if (t->exponent != 0) {
        char e[16], em[32];
        snprintf(e, sizeof e, "%d", t->exponent);
        put_number(em, sizeof em, e);
        snprintf(scale, sizeof scale,
                 "\xc3\x97"
                 "10^{%s}",
                 em);
    }
    if (t->offset != 0.0) {
        /* Significant digits down to the decade of the step: enough to state the offset. */
        int prec = (int)floor(log10(fabs(t->offset))) - (int)floor(log10(t->step)) + 1;
        prec = prec < 1 ? 1 : (prec > 17 ? 17 : prec);
        char num[48], n2[64];
        snprintf(num, sizeof num, "%.*g", prec, fabs(t->offset));
        put_number(n2, sizeof n2, num);
        snprintf(off, sizeof off, "%s%s", t->offset < 0.0 ? "\xe2\x88\x92 " : "+ ", n2);
    }
    if (scale[0] && off[0])
        snprintf(buf, size, "%s %s", scale, off);
    else if (off[0])
        snprintf(buf, size, "%s", off);
    else
        snprintf(buf, size, "%s", scale);
}

void nt_plot_axis_range(double min, double max, double pad, bool include_zero, double *lo, double *hi)
{
    if (!lo || !hi)
        return;
    if (!isfinite(min) || !isfinite(max) || min > max) {
        min = 0.0;
        max = include_zero ? 1.0 : 0.0;
    }
    if (include_zero) {
        min = fmin(min, 0.0);
        max = fmax(max, 0.0);
    }
    double span = max - min;
    double far = fmax(fabs(min), fabs(max));
    /* Flat data, or variation below 1e-9 of its size (integrator noise: tolerances are 1e-10
     * or more): show it as a line in the middle rather than magnify the noise. */
    if (span <= 1e-9 * far || span == 0.0) {
        double c = 0.5 * (min + max);
        double half = far > 0.0 ? 0.01 * far : 1.0;
        *lo = c - half;
        *hi = c + half;
        return;
    }
    *lo = min - pad * span;
    *hi = max + pad * span;
}
