/* nutate — the integrator driver: storage, initial step, step-size control, dense output.
 *
 * Step-size control is Hairer's (DOPRI5/DOP853 codes): with the error norm
 *   err = sqrt(1/n sum_i (e_i / sc_i)^2),  sc_i = atol + rtol max(|y_i(t)|, |y_i(t+h)|),
 * a step is accepted when err <= 1 and the next step is
 *   h_new = h / clamp(err^(1/(p+1) - 0.75 beta) / facold^beta / safe, 1/facmax, 1/facmin)
 * (a PI controller with beta = 0.04 for DOPRI5, the plain controller beta = 0 for DOP853, as
 * in Hairer's defaults), never growing right after a rejection, and capped at `step` when
 * that is > 0. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ode_internal.h"

nt_ode *nt_ode_create(int n, nt_ode_fn f, void *ctx)
{
    if (n <= 0 || !f)
        return NULL;
    nt_ode *o = calloc(1, sizeof *o);
    if (!o)
        return NULL;
    int arrays = 3 + 3 + NT_ODE_STAGES + 1 + NT_ODE_DENSE;
    o->block = calloc((size_t)arrays * (size_t)n, sizeof(double));
    if (!o->block) {
        free(o);
        return NULL;
    }
    double *p = o->block;
    o->y = p;
    p += n;
    o->y_old = p;
    p += n;
    o->y_new = p;
    p += n;
    o->f = p;
    p += n;
    o->f_old = p;
    p += n;
    o->f_new = p;
    p += n;
    for (int s = 0; s < NT_ODE_STAGES; s++) {
        o->k[s] = p;
        p += n;
    }
    o->tmp = p;
    p += n;
    for (int d = 0; d < NT_ODE_DENSE; d++) {
        o->dense[d] = p;
        p += n;
    }
    o->n = n;
    o->rhs = f;
    o->ctx = ctx;
    return o;
}

void nt_ode_destroy(nt_ode *o)
{
    if (!o)
        return;
    free(o->block);
    free(o);
}

static double rms_norm(const nt_ode *o, const double *v, const double *ya, const double *yb)
{
    double sum = 0.0;
    for (int i = 0; i < o->n; i++) {
        double sc = o->def.atol + o->def.rtol * fmax(fabs(ya[i]), fabs(yb[i]));
        double e = v[i] / sc;
        sum += e * e;
    }
    return sqrt(sum / o->n);
}

static int method_order(nt_method m)
{
    return m == NT_METHOD_DOP853 ? 8 : (m == NT_METHOD_DOPRI5 ? 5 : 4);
}

/* Hairer's HINIT: a step whose explicit-Euler error is about 0.01 in the error norm, then
 * checked against the change of f over it so the first step is of the right scale. */
static double initial_step(nt_ode *o)
{
    double d0 = rms_norm(o, o->y, o->y, o->y);
    double d1 = rms_norm(o, o->f, o->y, o->y);
    double h0 = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * d0 / d1;
    if (o->def.step > 0.0)
        h0 = fmin(h0, o->def.step);
    for (int i = 0; i < o->n; i++)
        o->tmp[i] = o->y[i] + h0 * o->f[i];
    nt_ode_eval(o, o->t + h0, o->tmp, o->f_new);
    for (int i = 0; i < o->n; i++)
        o->y_new[i] = o->f_new[i] - o->f[i];
    double d2 = rms_norm(o, o->y_new, o->y, o->y) / h0;
    double dm = fmax(d1, d2);
    double h1 = dm <= 1e-15 ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / dm, 1.0 / method_order(o->def.method));
    double h = fmin(100.0 * h0, h1);
    if (o->def.step > 0.0)
        h = fmin(h, o->def.step);
    return h;
}

nt_result nt_ode_init(nt_ode *o, const nt_ode_def *def, double t0, const double *y0, nt_error *err)
{
    o->def = *def;
    if (def->method == NT_METHOD_RK4 || def->fixed) {
        if (!(def->step > 0.0) || !isfinite(def->step))
            return nt_error_set(err, NT_ERR_INPUT, "integrator: a fixed-step method needs a step > 0 s");
    }
    if (def->method == NT_METHOD_RK4) {
        o->dense_terms = 3;
    } else {
        if (!(def->rtol > 0.0) || !(def->atol >= 0.0) || !(def->step >= 0.0))
            return nt_error_set(err, NT_ERR_INPUT, "integrator: rtol must be > 0, atol and step >= 0");
        o->dense_terms = def->method == NT_METHOD_DOP853 ? 7 : 4;
    }
    o->t = o->t_old = t0;
    memcpy(o->y, y0, (size_t)o->n * sizeof(double));
    memcpy(o->y_old, y0, (size_t)o->n * sizeof(double));
    o->steps = o->rejected = o->evals = 0;
    o->facold = 1e-4;
    o->rejected_last = false;
    o->dense_ready = false;
    nt_ode_eval(o, t0, o->y, o->f);
    memcpy(o->f_old, o->f, (size_t)o->n * sizeof(double));
    for (int i = 0; i < o->n; i++)
        if (!isfinite(o->y[i]) || !isfinite(o->f[i]))
            return nt_error_set(err, NT_ERR_NUMERIC, "integrator: the initial state is not finite");
    o->h_next = (def->method == NT_METHOD_RK4 || def->fixed) ? def->step : initial_step(o);
    return NT_OK;
}

static void swap(double **a, double **b)
{
    double *t = *a;
    *a = *b;
    *b = t;
}

/* Makes the trial point the current one. */
static void accept(nt_ode *o, double h)
{
    swap(&o->y_old, &o->y);
    swap(&o->y, &o->y_new);
    swap(&o->f_old, &o->f);
    swap(&o->f, &o->f_new);
    o->t_old = o->t;
    o->t += h;
    o->steps++;
    o->dense_ready = false;
}

static bool all_finite(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

nt_result nt_ode_step(nt_ode *o, nt_error *err)
{
    nt_method m = o->def.method;
    if (m == NT_METHOD_RK4 || o->def.fixed) {
        double h = o->def.step;
        if (m == NT_METHOD_RK4)
            nt_ode_rk4_try(o, h);
        else if (m == NT_METHOD_DOPRI5)
            nt_ode_dopri5_try(o, h);
        else
            nt_ode_dop853_try(o, h);
        if (!all_finite(o->y_new, o->n))
            return nt_error_set(err, NT_ERR_NUMERIC, "integrator: the state became non-finite at t = %g s", o->t);
        if (m != NT_METHOD_DOPRI5)
            nt_ode_eval(o, o->t + h, o->y_new, o->f_new);
        accept(o, h);
        return NT_OK;
    }
    const double safe = 0.9;
    const double beta = m == NT_METHOD_DOPRI5 ? 0.04 : 0.0;
    const double facc1 = m == NT_METHOD_DOPRI5 ? 1.0 / 0.2 : 1.0 / 0.333; /* largest shrink */
    const double facc2 = m == NT_METHOD_DOPRI5 ? 1.0 / 10.0 : 1.0 / 6.0;  /* largest growth */
    const double expo1 = 1.0 / method_order(m) - 0.75 * beta;
    for (int tries = 0;; tries++) {
        double h = o->h_next;
        if (o->def.step > 0.0 && h > o->def.step)
            h = o->def.step;
        if (h <= 10.0 * DBL_EPSILON * fmax(1.0, fabs(o->t)) || tries > 200)
            return nt_error_set(err, NT_ERR_NUMERIC,
                                "integrator: step size underflow at t = %.17g s (h = %g s): the motion is too fast "
                                "or stiff for the tolerances: check body.inertia, damper.*, wheel speeds, or loosen "
                                "integrator.rtol / integrator.atol",
                                o->t, h);
        double e = m == NT_METHOD_DOP853 ? nt_ode_dop853_try(o, h) : nt_ode_dopri5_try(o, h);
        if (!isfinite(e) || !all_finite(o->y_new, o->n)) {
            o->h_next = 0.1 * h;
            o->rejected++;
            o->rejected_last = true;
            continue;
        }
        double fac11 = pow(e, expo1);
        if (e <= 1.0) {
            double fac = fac11 / pow(o->facold, beta);
            fac = fmax(facc2, fmin(facc1, fac / safe));
            double h_new = h / fac;
            if (o->rejected_last)
                h_new = fmin(h_new, h);
            o->facold = fmax(e, 1e-4);
            if (m == NT_METHOD_DOP853)
                nt_ode_eval(o, o->t + h, o->y_new, o->f_new); /* FSAL: DOPRI5 has it already */
            accept(o, h);
            o->h_next = h_new;
            o->rejected_last = false;
            return NT_OK;
        }
        o->h_next = h / fmin(facc1, fac11 / safe);
        o->rejected++;
        o->rejected_last = true;
    }
}

void nt_ode_dense(nt_ode *o, double t, double *y)
{
    int n = o->n;
    double h = o->t - o->t_old;
    if (h <= 0.0) {
        memcpy(y, o->y, (size_t)n * sizeof(double));
        return;
    }
    if (t == o->t) {
        memcpy(y, o->y, (size_t)n * sizeof(double));
        return;
    }
    if (!o->dense_ready) {
        if (o->def.method == NT_METHOD_DOP853)
            nt_ode_dop853_dense(o);
        else if (o->def.method == NT_METHOD_DOPRI5)
            nt_ode_dopri5_dense(o);
        else
            nt_ode_rk4_dense(o);
        o->dense_ready = true;
    }
    /* Every extension is written in Hairer's nested form
     *   y(t_old + s h) = y_old + s (F0 + (1-s) (F1 + s (F2 + (1-s) (F3 + s (F4 + ...)))))
     * whose first three terms are the cubic Hermite interpolant of (y_old, f_old, y, f). */
    double s = (t - o->t_old) / h, s1 = 1.0 - s;
    int terms = o->dense_terms;
    for (int i = 0; i < n; i++) {
        double acc = o->dense[terms - 1][i];
        for (int d = terms - 2; d >= 0; d--)
            acc = o->dense[d][i] + ((d % 2 == 0) ? s1 : s) * acc;
        y[i] = o->y_old[i] + s * acc;
    }
}

double nt_ode_t(const nt_ode *o)
{
    return o->t;
}
double nt_ode_t_old(const nt_ode *o)
{
    return o->t_old;
}
const double *nt_ode_y(const nt_ode *o)
{
    return o->y;
}
long nt_ode_steps(const nt_ode *o)
{
    return o->steps;
}
long nt_ode_rejected(const nt_ode *o)
{
    return o->rejected;
}
long nt_ode_evals(const nt_ode *o)
{
    return o->evals;
}
