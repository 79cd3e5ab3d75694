/* nutate — Dormand–Prince 8(5,3) after Hairer's DOP853: 12 stages per step (the 13th, at the
 * new point, is reused as the next step's first: FSAL), an error estimate that blends the
 * 5th- and 3rd-order embedded solutions,
 *   err = |h| sum(e5/sc)^2 / sqrt(n (sum(e5/sc)^2 + 0.01 sum(e3/sc)^2)),
 * and a 7th-order continuous extension that costs three more stages, computed only for steps
 * in which a dense output is asked for. The tableau is in ode_dop853_tableau.c. */
#include "ode_internal.h"

/* Pointers to the 16 stage derivatives: 0 is f at the step's start, 12 the FSAL point. */
static void stages(const nt_ode *o, bool accepted, const double *k[16])
{
    for (int s = 0; s < 16; s++)
        k[s] = o->k[s];
    k[0] = accepted ? o->f_old : o->f;
    k[12] = accepted ? o->f : o->f_new;
}

/* dest = base + h sum_r a[r] k[r], r < s, skipping the tableau's zeros. */
static void combine(int n, double *dest, const double *base, double h, const double *a, int s,
                    const double *const k[16])
{
    for (int i = 0; i < n; i++)
        dest[i] = base[i];
    for (int r = 0; r < s; r++) {
        if (a[r] == 0.0)
            continue;
        double c = h * a[r];
        const double *kr = k[r];
        for (int i = 0; i < n; i++)
            dest[i] += c * kr[i];
    }
}

double nt_ode_dop853_try(nt_ode *o, double h)
{
    int n = o->n;
    double t = o->t;
    const double *y = o->y;
    const double *k[16];
    stages(o, false, k);
    for (int s = 1; s < 12; s++) {
        combine(n, o->tmp, y, h, nt_dop853_a[s], s, k);
        nt_ode_eval(o, t + nt_dop853_c[s] * h, o->tmp, o->k[s]);
    }
    combine(n, o->y_new, y, h, nt_dop853_b, 12, k);
    double err5 = 0.0, err3 = 0.0;
    for (int i = 0; i < n; i++) {
        double e5 = 0.0, e3 = 0.0;
        for (int r = 0; r < 12; r++) {
            if (nt_dop853_e3[r] == 0.0)
                continue; /* e5 and e3 share their zeros (stages 2-5) */
            e5 += nt_dop853_e5[r] * k[r][i];
            e3 += nt_dop853_e3[r] * k[r][i];
        }
        double sc = o->def.atol + o->def.rtol * fmax(fabs(y[i]), fabs(o->y_new[i]));
        err5 += (e5 / sc) * (e5 / sc);
        err3 += (e3 / sc) * (e3 / sc);
    }
    if (err5 == 0.0 && err3 == 0.0)
        return 0.0;
    return fabs(h) * err5 / sqrt(n * (err5 + 0.01 * err3));
}

void nt_ode_dop853_dense(nt_ode *o)
{
    int n = o->n;
    double h = o->t - o->t_old;
    /* the three extra stages of the continuous extension */
    const double *k[16];
    stages(o, true, k);
    for (int s = 13; s < 16; s++) {
        combine(n, o->tmp, o->y_old, h, nt_dop853_a[s], s, k);
        nt_ode_eval(o, o->t_old + nt_dop853_c[s] * h, o->tmp, o->k[s]);
    }
    for (int i = 0; i < n; i++) {
        double dy = o->y[i] - o->y_old[i];
        o->dense[0][i] = dy;
        o->dense[1][i] = h * o->f_old[i] - dy;
        o->dense[2][i] = 2.0 * dy - h * (o->f[i] + o->f_old[i]);
        for (int d = 0; d < 4; d++) {
            double acc = 0.0;
            for (int r = 0; r < 16; r++)
                acc += nt_dop853_d[d][r] * k[r][i];
            o->dense[3 + d][i] = h * acc;
        }
    }
}
