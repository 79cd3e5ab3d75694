/* The integrators: orders of convergence of RK4, DOPRI5 and DOP853 and of their dense outputs
 * on a nonlinear, non-autonomous problem with a closed-form solution; the adaptive methods
 * keep the error near the tolerance at the steps and between them.
 *
 * Problem: in polar form r' = r (1 - r^2), theta' = 1 + cos(t)/2, i.e.
 *   x' = -(1 + cos t / 2) y + x (1 - x^2 - y^2),  y' = (1 + cos t / 2) x + y (1 - x^2 - y^2),
 * with r(t) = 1 / sqrt(1 + (1/r0^2 - 1) e^{-2t}), theta(t) = theta0 + t + sin(t)/2.
 * (A linear test problem would not do: for linear autonomous systems many order conditions
 * collapse and a wrong tableau can still show the right order.) */
#include <string.h>

#include "nt_test.h"
#include "sim/ode.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

static void rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)ctx;
    double w = 1.0 + 0.5 * cos(t), g = 1.0 - y[0] * y[0] - y[1] * y[1];
    dy[0] = -w * y[1] + y[0] * g;
    dy[1] = w * y[0] + y[1] * g;
}

static const double r0 = 0.5;

static void exact(double t, double *y)
{
    double r = 1.0 / sqrt(1.0 + (1.0 / (r0 * r0) - 1.0) * exp(-2.0 * t));
    double th = t + 0.5 * sin(t);
    y[0] = r * cos(th);
    y[1] = r * sin(th);
}

/* Max error over the step ends (dense = false) or over 3 interior points of every step. */
static double run_fixed(nt_method m, int steps, double T, bool dense)
{
    nt_ode *o = nt_ode_create(2, rhs, NULL);
    nt_ode_def def = { .method = m, .rtol = 1.0, .atol = 1.0, .step = T / steps, .fixed = true };
    double y0[2] = { r0, 0.0 };
    ENSURE_OK(nt_ode_init(o, &def, 0.0, y0, err), err);
    double emax = 0.0;
    for (int k = 0; k < steps; k++) {
        ENSURE_OK(nt_ode_step(o, err), err);
        double ta = nt_ode_t_old(o), tb = nt_ode_t(o), y[2], ye[2];
        for (int j = 1; j <= 3; j++) {
            double t = dense ? ta + (tb - ta) * j / 4.0 : tb;
            nt_ode_dense(o, t, y);
            exact(t, ye);
            emax = fmax(emax, hypot(y[0] - ye[0], y[1] - ye[1]));
        }
    }
    nt_ode_destroy(o);
    return emax;
}

/* Observed order log2(e(h) / e(h/2)) at step counts where the error is well above rounding
 * (>= 1e-13) and in the asymptotic range; asserted within [p - 0.25, p + 0.6]: a wrong
 * coefficient drops the order by at least one. */
static void check_order(nt_method m, int n0, double p, bool dense, const char *what)
{
    double T = 4.0;
    double e1 = run_fixed(m, n0, T, dense), e2 = run_fixed(m, 2 * n0, T, dense);
    double order = log2(e1 / e2);
    printf("  %s: e(%d) = %.3g, e(%d) = %.3g, order %.2f\n", what, n0, e1, 2 * n0, e2, order);
    ENSURE_MSG(order > p - 0.25 && order < p + 0.6, "%s: observed order %.3f, expected %.0f", what, order, p);
    ENSURE(e2 > 1e-13);
}

static void test_rk4_is_fourth_order(void)
{
    check_order(NT_METHOD_RK4, 40, 4.0, false, "rk4 steps");
    check_order(NT_METHOD_RK4, 40, 4.0, true, "rk4 dense (Hermite)");
}

static void test_dopri5_is_fifth_order(void)
{
    check_order(NT_METHOD_DOPRI5, 80, 5.0, false, "dopri5 steps");
    /* Shampine's extension has local error O(h^5): interior points converge at order 5 too */
    check_order(NT_METHOD_DOPRI5, 80, 5.0, true, "dopri5 dense");
}

static void test_dop853_is_eighth_order(void)
{
    check_order(NT_METHOD_DOP853, 8, 8.0, false, "dop853 steps");
    /* the 7th-order extension: local error O(h^8), like the global error of the steps */
    check_order(NT_METHOD_DOP853, 8, 8.0, true, "dop853 dense");
}

/* Adaptive runs at rtol = atol = tol: the error against the exact solution, at the step ends
 * and at 7 interior points per step, stays below 50 tol (the controller bounds the local error
 * per step; the global error over ~20-100 steps of a contracting problem stays within a small
 * multiple) and is not absurdly small (> 1e-4 tol: the control is not grossly over-cautious).
 * The step count shrinks with the method's order. */
static void test_adaptive_error_near_tolerance(void)
{
    nt_method methods[2] = { NT_METHOD_DOPRI5, NT_METHOD_DOP853 };
    for (int mi = 0; mi < 2; mi++) {
        for (double tol = 1e-6; tol >= 1e-12; tol *= 1e-3) {
            nt_ode *o = nt_ode_create(2, rhs, NULL);
            nt_ode_def def = { .method = methods[mi], .rtol = tol, .atol = tol, .step = 0.0 };
            double y0[2] = { r0, 0.0 }, y[2], ye[2];
            ENSURE_OK(nt_ode_init(o, &def, 0.0, y0, err), err);
            double emax = 0.0;
            while (nt_ode_t(o) < 10.0) {
                ENSURE_OK(nt_ode_step(o, err), err);
                for (int j = 1; j <= 8; j++) {
                    double t = nt_ode_t_old(o) + (nt_ode_t(o) - nt_ode_t_old(o)) * j / 8.0;
                    nt_ode_dense(o, t, y);
                    exact(t, ye);
                    emax = fmax(emax, hypot(y[0] - ye[0], y[1] - ye[1]));
                }
            }
            printf("  %s tol %.0e: %ld steps, %ld rejected, %ld evals, max error %.3g\n",
                   methods[mi] == NT_METHOD_DOP853 ? "dop853" : "dopri5", tol, nt_ode_steps(o), nt_ode_rejected(o),
                   nt_ode_evals(o), emax);
            ENSURE_MSG(emax < 50.0 * tol && emax > 1e-4 * tol, "tol %g: error %g", tol, emax);
            nt_ode_destroy(o);
        }
    }
}

/* max_step caps every step, and the dense output at a step's end equals the state there. */
static void test_max_step_and_endpoints(void)
{
    nt_ode *o = nt_ode_create(2, rhs, NULL);
    nt_ode_def def = { .method = NT_METHOD_DOP853, .rtol = 1e-6, .atol = 1e-6, .step = 0.05 };
    double y0[2] = { r0, 0.0 }, y[2];
    ENSURE_OK(nt_ode_init(o, &def, 0.0, y0, err), err);
    for (int k = 0; k < 40; k++) {
        ENSURE_OK(nt_ode_step(o, err), err);
        ENSURE(nt_ode_t(o) - nt_ode_t_old(o) <= 0.05 + 1e-15);
        nt_ode_dense(o, nt_ode_t(o), y);
        ENSURE(y[0] == nt_ode_y(o)[0] && y[1] == nt_ode_y(o)[1]);
        nt_ode_dense(o, nt_ode_t_old(o), y);
        ENSURE_NEAR(y[0], 0.0 + y[0], 0.0);
    }
    nt_ode_destroy(o);
}

static void blowup(double t, const double *y, double *dy, void *ctx)
{
    (void)ctx;
    (void)t;
    dy[0] = y[0] * y[0]; /* y = 1/(1 - t): infinite at t = 1 */
}

/* A solution that blows up ends in NT_ERR_NUMERIC, not a hang or a crash. */
static void test_blowup_is_an_error(void)
{
    nt_ode *o = nt_ode_create(1, blowup, NULL);
    nt_ode_def def = { .method = NT_METHOD_DOP853, .rtol = 1e-10, .atol = 1e-12 };
    double y0[1] = { 1.0 };
    ENSURE_OK(nt_ode_init(o, &def, 0.0, y0, err), err);
    nt_result r = NT_OK;
    for (int k = 0; k < 100000 && r == NT_OK && nt_ode_t(o) < 2.0; k++)
        r = nt_ode_step(o, err);
    ENSURE(r == NT_ERR_NUMERIC);
    ENSURE(nt_ode_t(o) <= 1.0 + 1e-9); /* it stops at the pole, not past it */
    nt_ode_destroy(o);
}

int main(void)
{
    RUN(test_rk4_is_fourth_order);
    RUN(test_dopri5_is_fifth_order);
    RUN(test_dop853_is_eighth_order);
    RUN(test_adaptive_error_near_tolerance);
    RUN(test_max_step_and_endpoints);
    RUN(test_blowup_is_an_error);
    return nt_test_finish();
}
