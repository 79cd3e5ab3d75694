/* nutate — a small test harness: each test program runs its cases and exits non-zero on any
 * failure, printing what failed with the values and the tolerance.
 *
 *   static void test_box_inertia(void) { ENSURE_NEAR(a, b, 1e-12); }
 *   int main(void) { RUN(test_box_inertia); return nt_test_finish(); }
 */
#ifndef NT_TEST_H
#define NT_TEST_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "nutate/result.h"

static inline const char *nt_test_errmsg(const nt_error *e)
{
    return e ? e->message : "";
}

static int nt_test_failures;
static int nt_test_checks;
static int nt_test_cases;
static int nt_test_cases_failed;

#define ENSURE(cond)                                                                                                   \
    do {                                                                                                               \
        nt_test_checks++;                                                                                              \
        if (!(cond)) {                                                                                                 \
            nt_test_failures++;                                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s\n", __FILE__, __LINE__, #cond);                                         \
        }                                                                                                              \
    } while (0)

#define ENSURE_MSG(cond, ...)                                                                                          \
    do {                                                                                                               \
        nt_test_checks++;                                                                                              \
        if (!(cond)) {                                                                                                 \
            nt_test_failures++;                                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s: ", __FILE__, __LINE__, #cond);                                         \
            fprintf(stderr, __VA_ARGS__);                                                                              \
            fputc('\n', stderr);                                                                                       \
        }                                                                                                              \
    } while (0)

/* |a - b| <= tol */
#define ENSURE_NEAR(a, b, tol)                                                                                         \
    do {                                                                                                               \
        double nt_a_ = (double)(a), nt_b_ = (double)(b), nt_t_ = (double)(tol);                                        \
        nt_test_checks++;                                                                                              \
        if (!(fabs(nt_a_ - nt_b_) <= nt_t_)) {                                                                         \
            nt_test_failures++;                                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s = %.17g, %s = %.17g, |diff| = %.3g > %.3g\n", __FILE__, __LINE__, #a,   \
                    nt_a_, #b, nt_b_, fabs(nt_a_ - nt_b_), nt_t_);                                                     \
        }                                                                                                              \
    } while (0)

/* |a - b| <= tol * |b| */
#define ENSURE_REL(a, b, tol)                                                                                          \
    do {                                                                                                               \
        double nt_a_ = (double)(a), nt_b_ = (double)(b), nt_t_ = (double)(tol);                                        \
        nt_test_checks++;                                                                                              \
        if (!(fabs(nt_a_ - nt_b_) <= nt_t_ * fabs(nt_b_))) {                                                           \
            nt_test_failures++;                                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s = %.17g, %s = %.17g, rel diff = %.3g > %.3g\n", __FILE__, __LINE__, #a, \
                    nt_a_, #b, nt_b_, fabs(nt_a_ - nt_b_) / fabs(nt_b_), nt_t_);                                       \
        }                                                                                                              \
    } while (0)

#define ENSURE_OK(expr, errp)                                                                                          \
    do {                                                                                                               \
        nt_result nt_r_ = (expr);                                                                                      \
        nt_test_checks++;                                                                                              \
        if (nt_r_ != NT_OK) {                                                                                          \
            nt_test_failures++;                                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s returned %d: %s\n", __FILE__, __LINE__, #expr, (int)nt_r_,              \
                    nt_test_errmsg(errp));                                                                             \
        }                                                                                                              \
    } while (0)

#define RUN(fn)                                                                                                        \
    do {                                                                                                               \
        int nt_before_ = nt_test_failures;                                                                             \
        nt_test_cases++;                                                                                               \
        fn();                                                                                                          \
        if (nt_test_failures != nt_before_) {                                                                          \
            nt_test_cases_failed++;                                                                                    \
            fprintf(stderr, "FAIL %s\n", #fn);                                                                         \
        } else {                                                                                                       \
            printf("ok   %s\n", #fn);                                                                                  \
        }                                                                                                              \
    } while (0)

static inline int nt_test_finish(void)
{
    printf("%d cases, %d checks, %d failed checks\n", nt_test_cases, nt_test_checks, nt_test_failures);
    return nt_test_failures == 0 && nt_test_checks > 0 ? 0 : 1;
}

#endif
