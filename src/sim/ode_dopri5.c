/* nutate — Dormand–Prince 5(4) (J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6, 1980),
 * 7 stages with FSAL, local extrapolation (the 5th-order solution is propagated), the
 * 4th-order embedded solution for the error, and Shampine's 4th-order continuous extension
 * as in Hairer's DOPRI5 code (contd5). */
#include "ode_internal.h"

static const double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
static const double a21 = 1.0 / 5.0;
static const double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
static const double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
static const double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
static const double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                    a65 = -5103.0 / 18656.0;
/* 5th-order weights (row 7 of A: FSAL) */
static const double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
/* b - b_hat (the 4th-order weights 5179/57600, 0, 7571/16695, 393/640, -92097/339200,
 * 187/2100, 1/40) */
static const double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                    e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
/* Shampine's dense output */
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

double nt_ode_dopri5_try(nt_ode *o, double h)
{
    int n = o->n;
    double t = o->t;
    const double *y = o->y, *k1 = o->f;
    double *k2 = o->k[1], *k3 = o->k[2], *k4 = o->k[3], *k5 = o->k[4], *k6 = o->k[5];
    double *k7 = o->f_new, *yn = o->y_new, *tmp = o->tmp;
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * a21 * k1[i];
    nt_ode_eval(o, t + c2 * h, tmp, k2);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * (a31 * k1[i] + a32 * k2[i]);
    nt_ode_eval(o, t + c3 * h, tmp, k3);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    nt_ode_eval(o, t + c4 * h, tmp, k4);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    nt_ode_eval(o, t + c5 * h, tmp, k5);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    nt_ode_eval(o, t + h, tmp, k6);
    for (int i = 0; i < n; i++)
        yn[i] = y[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    nt_ode_eval(o, t + h, yn, k7);
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
        double sc = o->def.atol + o->def.rtol * fmax(fabs(y[i]), fabs(yn[i]));
        sum += (e / sc) * (e / sc);
    }
    return sqrt(sum / n);
}

void nt_ode_dopri5_dense(nt_ode *o)
{
    double h = o->t - o->t_old;
    const double *k1 = o->f_old, *k3 = o->k[2], *k4 = o->k[3], *k5 = o->k[4], *k6 = o->k[5];
    const double *k7 = o->f;
    for (int i = 0; i < o->n; i++) {
        double dy = o->y[i] - o->y_old[i];
        double bspl = h * k1[i] - dy;
        o->dense[0][i] = dy;
        o->dense[1][i] = bspl;
        o->dense[2][i] = dy - h * k7[i] - bspl;
        o->dense[3][i] = h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
    }
}
