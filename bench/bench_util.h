/* nutate benchmarks — what every benchmark program needs: a monotonic clock and medians. */
#ifndef NT_BENCH_UTIL_H
#define NT_BENCH_UTIL_H

#include <stdlib.h>
#include <time.h>

/* Monotonic wall clock, s. */
static inline double nt_bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int nt_bench_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of n values (sorts v in place). */
static inline double nt_bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, nt_bench_cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#endif
