/* nutate — the classical fixed-step Runge–Kutta method of order 4, with a cubic Hermite dense
 * output (from y and f at both ends of the step: local error O(h^4), global O(h^4) like the
 * method itself, so samples between grid points keep the method's accuracy). */
#include "ode_internal.h"

double nt_ode_rk4_try(nt_ode *o, double h)
{
    int n = o->n;
    double t = o->t;
    const double *y = o->y, *k1 = o->f;
    double *k2 = o->k[1], *k3 = o->k[2], *k4 = o->k[3], *tmp = o->tmp;
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + 0.5 * h * k1[i];
    nt_ode_eval(o, t + 0.5 * h, tmp, k2);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + 0.5 * h * k2[i];
    nt_ode_eval(o, t + 0.5 * h, tmp, k3);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * k3[i];
    nt_ode_eval(o, t + h, tmp, k4);
    for (int i = 0; i < n; i++)
        o->y_new[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    return 0.0;
}

void nt_ode_rk4_dense(nt_ode *o)
{
    double h = o->t - o->t_old;
    for (int i = 0; i < o->n; i++) {
        double dy = o->y[i] - o->y_old[i];
        o->dense[0][i] = dy;
        o->dense[1][i] = h * o->f_old[i] - dy;
        o->dense[2][i] = 2.0 * dy - h * (o->f[i] + o->f_old[i]);
    }
}
