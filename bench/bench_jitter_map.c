/* Where the linear-response jitter estimate holds (docs/imbalance.md, "Where the estimate
 * holds"): the estimate against the full imbalanced-wheel simulation,
 *   1. for the four imbalance presets over their own duration, per axis (a table);
 *   2. over a sweep of wheel speed x static imbalance x altitude for the orbital preset
 *      (rw-orbital-static: Table 1 cubesat held nadir-pointing, the three wheels at one speed), as
 *      a map of the amplitude error, one table per altitude.
 * Each run starts on the steady state (initial.omega = steady) and lasts 10 revolutions of the
 * wheels (at least 1 s), sampled 64 times a revolution; per axis the amplitude is the largest
 * |value| over the run, of the simulation's rate and attitude relative to LVLH and of the
 * estimate evaluated at the simulated wheel angles; the error is the worst relative difference
 * over the axes carrying at least 1 % of the largest, rate and attitude together.
 *
 *   bench_jitter_map [presets|map] [CSV]     (default: both; CSV gets the map's rows)
 *
 * A driver over the library, not a timing benchmark: it prints what it measured and the CPU
 * time it took. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "nutate/analytic.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"
#include "sim/model.h"

#define RPM (2.0 * NT_PI / 60.0)

typedef struct amp {
    nt_vec3 sim_w, sim_a, est_w, est_a;
    nt_vec3 dev_w, dev_a; /* the largest |simulation - estimate| per axis */
    double err;           /* worst relative difference, rate and attitude */
    long steps;
    double fit_err;        /* the map: fitted oscillation amplitude vs the estimate, worst axis */
    double drift;          /* the map: the slow part's excursion over the run / the largest amplitude */
    double wave_w, wave_a; /* the map: largest |simulation - estimate| over the run / the largest
                            * estimated amplitude, rate and attitude */
} amp;

#define NREG 7 /* 1, tau, tau^2, cos, sin of wheel 1's angle and of twice it */

static void vmax(nt_vec3 *m, nt_vec3 v)
{
    for (int i = 0; i < 3; i++)
        nt_vec3_set(m, i, fmax(nt_vec3_get(*m, i), fabs(nt_vec3_get(v, i))));
}

static double worst(nt_vec3 est, nt_vec3 sim)
{
    double big = fmax(est.x, fmax(est.y, est.z)), w = 0.0;
    for (int i = 0; i < 3; i++) {
        double e = nt_vec3_get(est, i), s = nt_vec3_get(sim, i);
        if (e >= 1e-2 * big && e > 0.0)
            w = fmax(w, fabs(s - e) / e);
    }
    return w;
}

/* Simulates sc over `span` s with `dt` between samples; false with err set on failure. */
static bool measure(const nt_scenario *sc, double span, double dt, amp *out, nt_error *err)
{
    memset(out, 0, sizeof *out);
    nt_jitter_estimate est;
    if (nt_jitter_linear_response(&sc->physics, &est, err) != NT_OK)
        return false;
    nt_model *m = NULL;
    nt_sim *sim = NULL;
    if (nt_model_create(&sc->physics, &m, err) != NT_OK || nt_sim_create(m, &sim, err) != NT_OK) {
        nt_model_destroy(m);
        return false;
    }
    bool ok = true;
    long n = (long)ceil(span / dt);
    double ata[NREG * NREG] = { 0 }, atb[6][NREG] = { { 0 } };
    for (long i = 0; i <= n && ok; i++) {
        nt_sample s;
        if (nt_sim_advance(sim, span * (double)i / (double)n, &s, err) != NT_OK) {
            ok = false;
            break;
        }
        nt_vec3 lw, la;
        nt_jitter_evaluate(&est, s.wheel_angle, &lw, &la);
        nt_vec3 sw = nt_jitter_omega_error_at(&sc->physics, &s), sa = nt_jitter_attitude_error_at(&sc->physics, &s);
        vmax(&out->sim_w, sw);
        vmax(&out->sim_a, sa);
        double tau = (double)i / (double)n, th = s.wheel_angle[0];
        double reg[NREG] = { 1.0, tau, tau * tau, cos(th), sin(th), cos(2.0 * th), sin(2.0 * th) };
        double obs[6] = { sw.x, sw.y, sw.z, sa.x, sa.y, sa.z };
        for (int r = 0; r < NREG; r++) {
            for (int c = 0; c < NREG; c++)
                ata[r * NREG + c] += reg[r] * reg[c];
            for (int c = 0; c < 6; c++)
                atb[c][r] += reg[r] * obs[c];
        }
        vmax(&out->est_w, lw);
        vmax(&out->est_a, la);
        vmax(&out->dev_w, nt_vec3_sub(sw, lw));
        vmax(&out->dev_a, nt_vec3_sub(sa, la));
    }
    out->steps = nt_sim_get_stats(sim).steps;
    nt_sim_destroy(sim);
    nt_model_destroy(m);
    out->err = fmax(worst(out->est_w, out->sim_w), worst(out->est_a, out->sim_a));
    /* the fit: wheels at one rate, so wheel 1's angle carries every wheel's phasor; the estimate's
     * per-axis amplitude there is the phasor total (one rate: exact) */
    nt_vec3 fw, fa;
    double drift = 0.0;
    for (int c = 0; c < 6 && ok; c++) {
        double a[NREG * NREG];
        memcpy(a, ata, sizeof a);
        if (!nt_dense_solve(a, atb[c], NREG))
            break;
        nt_vec3_set(c < 3 ? &fw : &fa, c % 3, hypot(atb[c][3], atb[c][4]));
        double slow = fmax(fabs(atb[c][1] + atb[c][2]), fabs(atb[c][1] + 0.5 * atb[c][2]));
        nt_vec3 e = c < 3 ? est.omega_phasor : est.attitude_phasor;
        drift = fmax(drift, slow / fmax(e.x, fmax(e.y, e.z)));
    }
    out->fit_err = fmax(worst(est.omega_phasor, fw), worst(est.attitude_phasor, fa));
    out->drift = drift;
    out->wave_w = fmax(out->dev_w.x, fmax(out->dev_w.y, out->dev_w.z)) /
                  fmax(out->est_w.x, fmax(out->est_w.y, out->est_w.z));
    out->wave_a = fmax(out->dev_a.x, fmax(out->dev_a.y, out->dev_a.z)) /
                  fmax(out->est_a.x, fmax(out->est_a.y, out->est_a.z));
    return ok;
}

static void presets(void)
{
    const char *names[] = { "rw-static-imbalance", "rw-dynamic-imbalance", "rw-orbital-static", "rw-orbital-dynamic" };
    printf(
        "| preset | axis | ω estimate (rad/s) | ω simulation | difference | attitude estimate (rad) | attitude simulation | difference |\n");
    printf("|---|---|---|---|---|---|---|---|\n");
    for (int p = 0; p < 4; p++) {
        nt_scenario sc;
        nt_error err = { 0 };
        amp a;
        if (nt_scenario_load(&sc, names[p], &err) != NT_OK ||
            !measure(&sc, sc.physics.duration, 2.0 * NT_PI / (64.0 * sc.physics.wheels[0].speed), &a, &err)) {
            fprintf(stderr, "bench_jitter_map: %s: %s\n", names[p], err.message);
            continue;
        }
        for (int i = 0; i < 3; i++) {
            double ew = nt_vec3_get(a.est_w, i), sw = nt_vec3_get(a.sim_w, i);
            double ea = nt_vec3_get(a.est_a, i), sa = nt_vec3_get(a.sim_a, i);
            printf("| %s | %c | %.4e | %.4e | %+.3f %% | %.4e | %.4e | %+.3f %% |\n", i == 0 ? names[p] : "", "xyz"[i],
                   ew, sw, 100.0 * (sw - ew) / ew, ea, sa, 100.0 * (sa - ea) / ea);
        }
    }
}

static void map(FILE *csv)
{
    const double rpm[] = { 1, 3, 10, 30, 100, 300, 1000, 3000, 10000 };
    const double imb[] = { 6.7e-7, 1e-5, 1e-4, 1e-3, 3e-3 };
    const double alt[] = { 300e3, 800e3, 2000e3 };
    const int nr = 9, ni = 5, na = 3;
    if (csv)
        fprintf(csv,
                "altitude_m,speed_rpm,static_imbalance_kgm,omega_est,omega_sim,attitude_est,attitude_sim,peak_error,"
                "fit_error,drift,wave_omega,wave_attitude,steps\n");
    for (int a = 0; a < na; a++) {
        printf("\naltitude %.0f km: largest |simulation - estimate| over the run, of the largest estimated "
               "amplitude: rate / attitude\n\n",
               alt[a] / 1e3);
        printf("| static imbalance (kg m) |");
        for (int r = 0; r < nr; r++)
            printf(" %g rpm |", rpm[r]);
        printf("\n|---|");
        for (int r = 0; r < nr; r++)
            printf("---|");
        printf("\n");
        for (int i = 0; i < ni; i++) {
            printf("| %g |", imb[i]);
            for (int r = 0; r < nr; r++) {
                nt_scenario sc;
                nt_error err = { 0 };
                if (nt_scenario_load(&sc, "rw-orbital-static", &err) != NT_OK) {
                    printf(" %s |", err.message);
                    continue;
                }
                sc.physics.orbit.radius = 6378137.0 + alt[a];
                for (int k = 0; k < sc.physics.wheel_count; k++) {
                    sc.physics.wheels[k].speed = rpm[r] * RPM;
                    sc.physics.wheels[k].static_imbalance = imb[i];
                }
                double rev = 2.0 * NT_PI / (rpm[r] * RPM), span = fmax(10.0 * rev, 1.0);
                sc.physics.duration = span;
                amp m;
                if (!measure(&sc, span, rev / 64.0, &m, &err)) {
                    printf(" fails: %s |", err.message);
                    continue;
                }
                double e = m.wave_w * 100.0, d = m.wave_a * 100.0;
                printf(e < 0.01 ? " %.0e %%" : e < 10 ? " %.2f %%" : " %.0f %%", e);
                printf(d < 0.01 ? " / %.0e %% |" : d < 10 ? " / %.2f %% |" : " / %.0f %% |", d);
                if (csv)
                    fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld\n",
                            alt[a], rpm[r], imb[i], fmax(m.est_w.x, fmax(m.est_w.y, m.est_w.z)),
                            fmax(m.sim_w.x, fmax(m.sim_w.y, m.sim_w.z)), fmax(m.est_a.x, fmax(m.est_a.y, m.est_a.z)),
                            fmax(m.sim_a.x, fmax(m.sim_a.y, m.sim_a.z)), m.err, m.fit_err, m.drift, m.wave_w, m.wave_a,
                            m.steps);
            }
            printf("\n");
            fflush(stdout);
        }
    }
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "both";
    FILE *csv = argc > 2 ? fopen(argv[2], "w") : NULL;
    clock_t c0 = clock();
    if (strcmp(what, "map") != 0)
        presets();
    if (strcmp(what, "presets") != 0)
        map(csv);
    if (csv)
        fclose(csv);
    printf("\nCPU %.1f s\n", (double)(clock() - c0) / CLOCKS_PER_SEC);
    return 0;
}
