/* nutate — the ODE integrators of the simulation (private to src/sim): fixed-step RK4 and the
 * adaptive Dormand–Prince pairs 5(4) and 8(5,3), each with dense output, for y' = f(t, y).
 *
 * Use: create, init at (t0, y0), then call nt_ode_step repeatedly; each call takes one
 * accepted step [t_old, t]. nt_ode_dense evaluates the continuous extension of that last
 * step at any time inside it (RK4: cubic Hermite, 4th-order local error like the method;
 * DOPRI5: Shampine's 4th-order extension; DOP853: Hairer's 7th-order one). */
#ifndef NT_SIM_ODE_H
#define NT_SIM_ODE_H

#include <stdbool.h>

#include "nutate/result.h"
#include "nutate/physics.h"

/* dydt = f(t, y); y and dydt have n entries. */
typedef void (*nt_ode_fn)(double t, const double *y, double *dydt, void *ctx);

typedef struct nt_ode nt_ode;

typedef struct nt_ode_def {
    nt_method method;
    double rtol; /* relative tolerance (adaptive methods) */
    double atol; /* absolute tolerance (adaptive methods) */
    double step; /* s: the step of RK4 (> 0), the max step of adaptive ones (0 = none) */
    bool fixed;  /* adaptive methods: take `step` every time, no error control (order tests) */
} nt_ode_def;

nt_ode *nt_ode_create(int n, nt_ode_fn f, void *ctx);
void nt_ode_destroy(nt_ode *ode);
nt_result nt_ode_init(nt_ode *ode, const nt_ode_def *def, double t0, const double *y0, nt_error *err);
/* One accepted step; NT_ERR_NUMERIC on step-size underflow or a non-finite state. */
nt_result nt_ode_step(nt_ode *ode, nt_error *err);
/* y(t) for t in [nt_ode_t_old, nt_ode_t] from the last step's dense output. */
void nt_ode_dense(nt_ode *ode, double t, double *y);
double nt_ode_t(const nt_ode *ode);
double nt_ode_t_old(const nt_ode *ode);
const double *nt_ode_y(const nt_ode *ode);
long nt_ode_steps(const nt_ode *ode);
long nt_ode_rejected(const nt_ode *ode);
long nt_ode_evals(const nt_ode *ode);

#endif
