/* nutate — integrator internals shared by ode.c and the per-method steppers. */
#ifndef NT_SIM_ODE_INTERNAL_H
#define NT_SIM_ODE_INTERNAL_H

#include "ode.h"

#define NT_ODE_STAGES 16 /* DOP853 with its three extra dense-output stages */
#define NT_ODE_DENSE 7   /* coefficients of the longest continuous extension */

struct nt_ode {
    int n;
    nt_ode_fn rhs;
    void *ctx;
    nt_ode_def def;
    double t, t_old; /* s: the last accepted step is [t_old, t] */
    double h_next;   /* s: proposed next step (adaptive) */
    double facold;   /* previous error norm, for the PI controller */
    bool rejected_last;
    double *y, *y_old, *y_new; /* state at t, t_old, and the step being tried */
    double *f, *f_old, *f_new; /* derivatives at t, t_old, and the trial point */
    double *k[NT_ODE_STAGES];  /* stage derivatives 1..15 (0 is f_old / f at the start) */
    double *tmp;
    double *dense[NT_ODE_DENSE];
    int dense_terms; /* 3 (RK4 Hermite), 4 (DOPRI5), 7 (DOP853) */
    bool dense_ready;
    long steps, rejected, evals;
    double *block; /* the one allocation behind every array above */
};

static inline void nt_ode_eval(nt_ode *o, double t, const double *y, double *dydt)
{
    o->rhs(t, y, dydt, o->ctx);
    o->evals++;
}

/* Each stepper tries a step of size h from (t, y, f): fills y_new (and f_new when the method
 * needs it for its error estimate) and returns the scaled RMS error norm (0 for RK4). */
double nt_ode_rk4_try(nt_ode *o, double h);
double nt_ode_dopri5_try(nt_ode *o, double h);
double nt_ode_dop853_try(nt_ode *o, double h);
/* Fill o->dense for the accepted step [t_old, t] (y_old, f_old, stages, y, f). */
void nt_ode_rk4_dense(nt_ode *o);
void nt_ode_dopri5_dense(nt_ode *o);
void nt_ode_dop853_dense(nt_ode *o);

extern const double nt_dop853_c[16];
extern const double nt_dop853_a[16][16];
extern const double nt_dop853_b[12];
extern const double nt_dop853_e3[13];
extern const double nt_dop853_e5[13];
extern const double nt_dop853_d[4][16];

#endif
