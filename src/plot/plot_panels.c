/* nutate plot — the panel kinds of a simulated run and the panels built from them (see
 * include/nutate/plot_panels.h). One table says, per kind (names and help: the scenario's
 * vocabulary, src/scenario/view.c), its axis label, whether 0 is in range, and where its
 * components' columns are. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/analytic.h"
#include "nutate/plot_panels.h"

#define RAD2DEG (180.0 / NT_PI)
#define RPM_PER_RAD_S (60.0 / (2.0 * NT_PI))

static double *c_omega(const nt_plot_data *r, int k)
{
    return r->omega[k];
}
static double *c_nutation(const nt_plot_data *r, int k)
{
    (void)k;
    return r->nutation;
}
static double *c_drift(const nt_plot_data *r, int k)
{
    return k == 0 ? r->h_rel : r->e_rel;
}
static double *c_momentum(const nt_plot_data *r, int k)
{
    (void)k;
    return r->h;
}
static double *c_energy(const nt_plot_data *r, int k)
{
    (void)k;
    return r->e;
}
static double *c_wheel(const nt_plot_data *r, int k)
{
    return k < r->wheels ? r->wheel[k] : NULL;
}
static double *c_rpy(const nt_plot_data *r, int k)
{
    return r->orbit ? r->rpy[k] : NULL;
}

static const char *const omega_names[] = { "\xcf\x89_x", "\xcf\x89_y", "\xcf\x89_z" };
static const char *const drift_names[] = { "|h|/|h_0| \xe2\x88\x92 1", "E/E_0 \xe2\x88\x92 1" };
static const char *const rpy_names[] = { "roll", "pitch", "yaw" };
static const char *const wheel_names[NT_MAX_WHEELS] = { "wheel 1",  "wheel 2",  "wheel 3",  "wheel 4",
                                                        "wheel 5",  "wheel 6",  "wheel 7",  "wheel 8",
                                                        "wheel 9",  "wheel 10", "wheel 11", "wheel 12",
                                                        "wheel 13", "wheel 14", "wheel 15", "wheel 16" };

typedef struct kind_spec kind_spec;

/* Adds a kind's panels to the set: add_panel (one panel of `components` curves) unless the
 * kind draws more than one panel or curves of several kinds (a simulation, its closed form and
 * its bounds, one panel per axis), which give their own. */
typedef void (*panel_builder)(nt_plot_panel_set *b, const kind_spec *ks, const nt_plot_data *runs, int nruns, int m);

struct kind_spec {
    const char *ylabel; /* markup; '\n' splits lines */
    bool include_zero;
    double min_span;          /* see nt_plot_panel */
    int components;           /* 0: one per wheel */
    const char *const *names; /* component labels (NULL for one component) */
    double *(*column)(const nt_plot_data *, int);
    panel_builder build; /* NULL: add_panel */
};

static void add_panel(nt_plot_panel_set *b, const kind_spec *ks, const nt_plot_data *runs, int nruns, int m);
static void add_jitter_panels(nt_plot_panel_set *b, const kind_spec *ks, const nt_plot_data *runs, int nruns, int m);

static const kind_spec kinds[NT_PLOT_KIND_COUNT] = {
    [NT_PLOT_OMEGA] = { "\xcf\x89 (rad/s)\nbody frame", true, 0.0, 3, omega_names, c_omega, NULL },
    /* A spin with h on the axis has nutation 0 plus integrator noise (1e-13 deg): show at
     * least a millionth of a degree so the noise is not magnified. */
    [NT_PLOT_NUTATION] = { "nutation (deg)", false, 1e-6, 1, NULL, c_nutation, NULL },
    [NT_PLOT_DRIFT] = { "relative change\nfrom t = 0", true, 0.0, 2, drift_names, c_drift, NULL },
    [NT_PLOT_MOMENTUM] = { "|h| (N m s)", false, 0.0, 1, NULL, c_momentum, NULL },
    [NT_PLOT_ENERGY] = { "energy (J)", false, 0.0, 1, NULL, c_energy, NULL },
    [NT_PLOT_WHEELS] = { "wheel speed\n(rpm)", false, 0.0, 0, wheel_names, c_wheel, NULL },
    [NT_PLOT_ATTITUDE] = { "attitude (deg)\nfrom LVLH", true, 0.0, 3, rpy_names, c_rpy, NULL },
    [NT_PLOT_JITTER] = { NULL, true, 0.0, 3, NULL, NULL, add_jitter_panels },
    [NT_PLOT_ATTITUDE_JITTER] = { NULL, true, 0.0, 3, NULL, NULL, add_jitter_panels },
};

/* ---- Columns ------------------------------------------------------------------------------ */

void nt_plot_data_destroy(nt_plot_data *r)
{
    if (!r)
        return;
    free(r->t);
    for (int k = 0; k < 3; k++) {
        free(r->omega[k]);
        free(r->rpy[k]);
        free(r->att[k]);
        free(r->lin_omega[k]);
        free(r->lin_att[k]);
        free(r->omega_err[k]);
    }
    free(r->nutation);
    free(r->h_rel);
    free(r->e_rel);
    free(r->h);
    free(r->e);
    for (int k = 0; k < NT_MAX_WHEELS; k++)
        free(r->wheel[k]);
    memset(r, 0, sizeof *r);
}

static double *column(int n)
{
    return calloc((size_t)(n > 0 ? n : 1), sizeof(double));
}

/* Wrapped angles (deg) jump by ~360 at +-180: break the line there instead of drawing the jump. */
static void break_wraps(double *y, int n)
{
    for (int i = n - 1; i > 0; i--)
        if (isfinite(y[i]) && isfinite(y[i - 1]) && fabs(y[i] - y[i - 1]) > 180.0)
            y[i] = NAN;
}

nt_result nt_plot_data_compute(const nt_scenario *sc, const nt_trajectory *traj, nt_plot_data *r, nt_error *err)
{
    if (!sc || !traj || !r)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_data_compute: %s is NULL", !sc ? "sc" : !traj ? "traj" : "r");
    memset(r, 0, sizeof *r);
    int n = traj->count;
    r->count = n;
    r->wheels = sc->physics.wheel_count;
    r->orbit = sc->physics.orbit.enabled;
    bool ok = (r->t = column(n)) && (r->nutation = column(n)) && (r->h_rel = column(n)) && (r->e_rel = column(n)) &&
              (r->h = column(n)) && (r->e = column(n));
    for (int k = 0; k < 3; k++)
        ok = ok && (r->omega[k] = column(n)) && (r->rpy[k] = column(n));
    for (int k = 0; k < r->wheels; k++)
        ok = ok && (r->wheel[k] = column(n));
    nt_jitter_estimate est;
    nt_result res = nt_jitter_linear_response(&sc->physics, &est, err);
    if (res != NT_OK) {
        nt_plot_data_destroy(r);
        return res;
    }
    r->jitter = est.present;
    for (int k = 0; k < 3 && r->jitter; k++)
        ok = ok && (r->att[k] = column(n)) && (r->lin_omega[k] = column(n)) && (r->lin_att[k] = column(n)) &&
             (r->omega_err[k] = column(n));
    if (!ok) {
        nt_plot_data_destroy(r);
        return nt_error_set(err, NT_ERR_NOMEM, "plot data: out of memory (%d samples)", n);
    }
    double h0 = n > 0 ? nt_vec3_norm(traj->samples[0].h) : 0.0, e0 = n > 0 ? traj->samples[0].energy : 0.0;
    for (int i = 0; i < n; i++) {
        const nt_sample *s = &traj->samples[i];
        r->t[i] = s->t;
        r->omega[0][i] = s->omega.x;
        r->omega[1][i] = s->omega.y;
        r->omega[2][i] = s->omega.z;
        r->nutation[i] = s->nutation * RAD2DEG;
        r->h[i] = nt_vec3_norm(s->h);
        r->e[i] = s->energy;
        r->h_rel[i] = h0 > 0.0 ? r->h[i] / h0 - 1.0 : NAN;
        r->e_rel[i] = e0 > 0.0 ? s->energy / e0 - 1.0 : NAN;
        for (int k = 0; k < r->wheels; k++)
            r->wheel[k][i] = s->wheel_speed[k] * RPM_PER_RAD_S;
        r->rpy[0][i] = s->rpy.x * RAD2DEG;
        r->rpy[1][i] = s->rpy.y * RAD2DEG;
        r->rpy[2][i] = s->rpy.z * RAD2DEG;
        if (r->jitter) {
            nt_vec3 a = nt_jitter_attitude_error_at(&sc->physics, s), we = nt_jitter_omega_error_at(&sc->physics, s),
                    lw, la;
            nt_jitter_evaluate(&est, s->wheel_angle, &lw, &la);
            for (int k = 0; k < 3; k++) {
                r->att[k][i] = nt_vec3_get(a, k);
                r->omega_err[k][i] = nt_vec3_get(we, k);
                r->lin_omega[k][i] = nt_vec3_get(lw, k);
                r->lin_att[k][i] = nt_vec3_get(la, k);
            }
        }
    }
    r->bound_t[0] = n > 0 ? r->t[0] : 0.0;
    r->bound_t[1] = n > 0 ? r->t[n - 1] : 0.0;
    for (int k = 0; k < 3 && r->jitter; k++)
        for (int sgn = 0; sgn < 2; sgn++)
            for (int pt = 0; pt < 2; pt++) {
                r->bound_omega[k][sgn][pt] = (sgn ? -1.0 : 1.0) * nt_vec3_get(est.omega_amplitude, k);
                r->bound_att[k][sgn][pt] = (sgn ? -1.0 : 1.0) * nt_vec3_get(est.attitude_amplitude, k);
            }
    for (int k = 0; k < 3; k++)
        break_wraps(r->rpy[k], n);
    return NT_OK;
}

/* ---- Panels ------------------------------------------------------------------------------- */

static const nt_plot_rgb key_grey = { 0.35, 0.35, 0.35 };
static const nt_plot_dash component_dash[4] = { NT_PLOT_SOLID, NT_PLOT_DASHED, NT_PLOT_DOTTED, NT_PLOT_DASHDOT };

static void add_series(nt_plot_panel_set *b, const char *label, const double *t, const double *y, int n,
                       nt_plot_rgb color, nt_plot_dash dash)
{
    if (b->series_count == NT_PLOT_MAX_SERIES)
        return;
    nt_plot_series *s = &b->series[b->series_count];
    snprintf(b->labels[b->series_count], sizeof b->labels[0], "%s", label ? label : "");
    *s = (nt_plot_series){ b->labels[b->series_count], t, y, y ? n : 0, color, dash };
    b->series_count++;
}

static void add_panel(nt_plot_panel_set *b, const kind_spec *ks, const nt_plot_data *runs, int nruns, int m)
{
    int first = b->series_count;
    bool multi = nruns > 1;
    if (multi && m > 1)
        for (int k = 0; k < m; k++)
            add_series(b, ks->names[k], NULL, NULL, 0, key_grey, component_dash[k % 4]);
    for (int r = 0; r < nruns; r++)
        for (int k = 0; k < m; k++) {
            double *y = ks->column(&runs[r], k);
            if (!y)
                continue;
            if (multi)
                add_series(b, NULL, runs[r].t, y, runs[r].count, nt_plot_palette(r), component_dash[k % 4]);
            else
                add_series(b, m > 1 ? ks->names[k] : NULL, runs[r].t, y, runs[r].count, nt_plot_palette(k),
                           NT_PLOT_SOLID);
        }
    nt_plot_panel *p = &b->panels[b->panel_count++];
    *p = (nt_plot_panel){
        ks->ylabel, &b->series[first], b->series_count - first, ks->include_zero, m > 1, ks->min_span
    };
}

/* The paper's Figs 3-8, one panel per body axis: the simulation (solid), the closed form's
 * linear approximation (dashed), the estimated bound +-A (dotted, horizontal). One run: a
 * colour per curve kind; several: a colour per run. */
static void add_jitter_panels(nt_plot_panel_set *b, const kind_spec *ks, const nt_plot_data *runs, int nruns, int m)
{
    static const char *const ylabels[2][3] = {
        { "\xcf\x89_x (rad/s)", "\xcf\x89_y (rad/s)", "\xcf\x89_z (rad/s)" },
        { "attitude x (rad)\nfrom nominal", "attitude y (rad)\nfrom nominal", "attitude z (rad)\nfrom nominal" },
    };
    bool attitude = ks == &kinds[NT_PLOT_ATTITUDE_JITTER];
    bool multi = nruns > 1;
    (void)m;
    for (int k = 0; k < 3 && b->panel_count < NT_PLOT_MAX_PANELS; k++) {
        int first = b->series_count;
        bool balanced = false;
        for (int r = 0; r < nruns; r++) {
            const nt_plot_data *d = &runs[r];
            if (!d->jitter) {
                /* Balanced wheels (a composite's reference pane): omega alone, nothing to
                 * approximate or bound; its attitude error is not computed. */
                if (!attitude) {
                    add_series(b, b->series_count == first ? "simulation" : NULL, d->t, d->omega[k], d->count,
                               multi ? nt_plot_palette(r) : nt_plot_palette(3), NT_PLOT_SOLID);
                    balanced = true;
                }
                continue;
            }
            const double *sim = attitude ? d->att[k] : d->omega_err[k];
            const double *lin = attitude ? d->lin_att[k] : d->lin_omega[k];
            const double(*bound)[2] = attitude ? d->bound_att[k] : d->bound_omega[k];
            nt_plot_rgb cs = multi ? nt_plot_palette(r) : nt_plot_palette(3);
            nt_plot_rgb cl = multi ? nt_plot_palette(r) : nt_plot_palette(0);
            nt_plot_rgb cb = multi ? nt_plot_palette(r) : NT_PLOT_INK; /* black on paper, light on dark */
            bool first_run = b->series_count == first;
            add_series(b, first_run ? "simulation" : NULL, d->t, sim, d->count, cs, NT_PLOT_SOLID);
            add_series(b, first_run ? "linear approximation" : NULL, d->t, lin, d->count, cl, NT_PLOT_DASHED);
            add_series(b, first_run ? "estimated bound" : NULL, d->bound_t, bound[0], 2, cb, NT_PLOT_DOTTED);
            add_series(b, NULL, d->bound_t, bound[1], 2, cb, NT_PLOT_DOTTED);
        }
        nt_plot_panel *p = &b->panels[b->panel_count++];
        /* One legend, on the top panel: the three panels draw the same three kinds of line. */
        /* A balanced run alone is flat up to the gravity gradient's nano-radians per second:
         * at least 1e-6 rad/s of range keeps it flat, below the smallest jitter worth a
         * plot (the dynamic-imbalance preset's is 6e-5 rad/s). */
        double span = balanced && b->series_count - first == 1 ? 1e-6 : 0.0;
        *p = (nt_plot_panel){ ylabels[attitude][k], &b->series[first], b->series_count - first, true, k == 0, span };
    }
}

void nt_plot_panel_set_build(nt_plot_panel_set *b, const nt_plot_kind *qs, int nq, const nt_plot_data *runs, int nruns)
{
    if (!b || !qs || !runs)
        return;
    b->series_count = 0;
    b->panel_count = 0;
    int wheels = 0;
    for (int r = 0; r < nruns; r++)
        wheels = runs[r].wheels > wheels ? runs[r].wheels : wheels;
    for (int i = 0; i < nq && b->panel_count < NT_PLOT_MAX_PANELS; i++) {
        if (qs[i] < 0 || qs[i] >= NT_PLOT_KIND_COUNT)
            continue;
        const kind_spec *ks = &kinds[qs[i]];
        int m = ks->components > 0 ? ks->components : (wheels > 0 ? wheels : 1);
        (ks->build ? ks->build : add_panel)(b, ks, runs, nruns, m);
        if (qs[i] == NT_PLOT_WHEELS && wheels == 1)
            b->panels[b->panel_count - 1].legend = false;
    }
}
