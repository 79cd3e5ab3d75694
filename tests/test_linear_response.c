/* Orbital stabilisation (src/sim/control.c, target_frame = lvlh) and the linear-response jitter
 * estimate (src/sim/linear_response.c):
 * - the general method reproduces the paper's closed forms (analytic_jitter.c) per wheel, part
 *   and axis to 1e-6, under inertial control (with and without the orbit's gravity gradient,
 *   which the closed form leaves out) and on a free hull;
 * - with balanced wheels on a circular orbit the attitude error against LVLH stays below 1e-9
 *   rad over an orbit once the transient has passed, for a target off the principal axes (so the
 *   gravity-gradient feed-forward matters: without it the hold is ~1e-4 rad off);
 * - holding LVLH, the estimate agrees with the simulation within 5 % (measured: ~1e-4) in
 *   amplitude, and initial.omega = steady starts on it (no transient);
 * - the presets rw-static/dynamic-imbalance and rw-orbital-static/dynamic, measured as the
 *   estimate predicts (the first harmonic at the wheel rates, fitted beside a slow part), agree
 *   with it within 5 % on every axis. */
#include <math.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"
#include "sim/model.h"
#include "sim_fixture.h"

#define RPM (2.0 * NT_PI / 60.0)

static void table1(nt_scenario *sc, bool orbit, bool lvlh)
{
    nt_fixture_imbalanced_cubesat(sc, 5000.0);
    const double rpm[3] = { 3000.0, -4000.0, 5000.0 };
    for (int k = 0; k < 3; k++)
        sc->physics.wheels[k].speed = rpm[k] * RPM;
    sc->physics.initial.omega = nt_vec3_zero();
    sc->physics.control.law = NT_CONTROL_LYAPUNOV;
    sc->physics.control.k_omega = 0.01;
    sc->physics.control.k_q = 0.001;
    if (orbit) {
        sc->physics.orbit.enabled = true;
        sc->physics.orbit.radius = 6378137.0 + 500e3;
    }
    if (lvlh)
        sc->physics.control.target_frame = NT_FRAME_LVLH;
}

/* Worst |a - b| / (the wheel's largest amplitude of a), over the axes of two parts. */
static double part_diff(const nt_jitter_part *a, const nt_jitter_part *b)
{
    double big = 0.0, worst = 0.0;
    for (int i = 0; i < 3; i++)
        big = fmax(big, fmax(nt_vec3_get(a->omega_amplitude, i), 0.0));
    double bigA = 0.0;
    for (int i = 0; i < 3; i++)
        bigA = fmax(bigA, nt_vec3_get(a->attitude_amplitude, i));
    if (big == 0.0)
        return nt_vec3_norm(b->omega_amplitude) == 0.0 ? 0.0 : INFINITY;
    for (int i = 0; i < 3; i++) {
        worst = fmax(worst, fabs(nt_vec3_get(a->omega_re, i) - nt_vec3_get(b->omega_re, i)) / big);
        worst = fmax(worst, fabs(nt_vec3_get(a->omega_im, i) - nt_vec3_get(b->omega_im, i)) / big);
        worst = fmax(worst, fabs(nt_vec3_get(a->attitude_re, i) - nt_vec3_get(b->attitude_re, i)) / bigA);
        worst = fmax(worst, fabs(nt_vec3_get(a->attitude_im, i) - nt_vec3_get(b->attitude_im, i)) / bigA);
    }
    return worst;
}

static double reproduce(const nt_scenario *sc, const char *what)
{
    nt_jitter_estimate cf, lr;
    nt_error err;
    ENSURE_OK(nt_jitter_estimate_compute(&sc->physics, &cf, &err), &err);
    ENSURE_OK(nt_jitter_linear_response(&sc->physics, &lr, &err), &err);
    ENSURE(cf.present && lr.present && cf.method == NT_JITTER_CLOSED_FORM && lr.method == NT_JITTER_LINEAR_RESPONSE);
    double worst = 0.0;
    for (int k = 0; k < cf.wheel_count; k++) {
        double s = part_diff(&cf.wheels[k].stat, &lr.wheels[k].stat);
        double d = part_diff(&cf.wheels[k].dyn, &lr.wheels[k].dyn);
        double t = part_diff(&cf.wheels[k].total, &lr.wheels[k].total);
        printf("  %s wheel %d: static %.2e, dynamic %.2e, total %.2e (2 Omega: %.2e of the first)\n", what, k + 1, s, d,
               t, nt_vec3_norm(lr.wheels[k].second.omega_amplitude) / nt_vec3_norm(lr.wheels[k].total.omega_amplitude));
        worst = fmax(worst, fmax(s, fmax(d, t)));
    }
    return worst;
}

static void test_reproduces_closed_form(void)
{
    nt_scenario sc;
    table1(&sc, false, false);
    double a = reproduce(&sc, "inertial, no orbit");
    table1(&sc, true, false);
    double b = reproduce(&sc, "inertial, 500 km, gravity gradient");
    /* one wheel on a free hull (no control) */
    table1(&sc, false, false);
    sc.physics.control.law = NT_CONTROL_NONE;
    double c = reproduce(&sc, "free hull");
    printf("closed forms (10), (12) by the linear response: worst %.3g, %.3g, %.3g of the wheel's amplitude\n", a, b,
           c);
    ENSURE_MSG(a < 1e-6 && b < 1e-6 && c < 1e-6, "%.3g %.3g %.3g", a, b, c);
}

/* Balanced wheels at 5000 rpm, 500 km circular, target 30 deg about (1, 1, 1) from LVLH. */
static void lvlh_hold(nt_scenario *sc)
{
    nt_fixture_cubesat(sc, 5000.0);
    sc->physics.control.law = NT_CONTROL_LYAPUNOV;
    sc->physics.control.k_omega = 0.01;
    sc->physics.control.k_q = 0.001;
    sc->physics.control.target_frame = NT_FRAME_LVLH;
    sc->physics.control.target = nt_quat_from_axis_angle(nt_vec3_normalize(nt_vec3_make(1, 1, 1)),
                                                         30.0 * NT_PI / 180.0);
    sc->physics.orbit.enabled = true;
    sc->physics.orbit.radius = 6378137.0 + 500e3;
    sc->physics.initial.frame = NT_FRAME_LVLH;
    sc->physics.initial.attitude = nt_quat_normalize(
        nt_quat_mul(sc->physics.control.target, (nt_quat){ 1.0, 1e-3, -5e-4, 5e-4 }));
    sc->physics.initial.omega = nt_vec3_make(1e-4, 0.0, -1e-4);
}

static void test_lvlh_hold(void)
{
    nt_scenario sc;
    lvlh_hold(&sc);
    nt_model *m;
    nt_sim *sim;
    nt_error err;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, &err), &err);
    double period = 2.0 * NT_PI * sqrt(pow(sc.physics.orbit.radius, 3) / sc.physics.orbit.mu);
    double worst = 0.0, worst_rate = 0.0, first = 0.0, swing = 0.0, w1min = INFINITY, w1max = -INFINITY;
    nt_sample s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s, &err), &err);
    first = nt_vec3_norm(nt_jitter_attitude_error_at(&sc.physics, &s));
    const double t0 = 400.0;
    for (double t = t0; t <= t0 + period; t += 10.0) {
        ENSURE_OK(nt_sim_advance(sim, t, &s, &err), &err);
        worst = fmax(worst, nt_vec3_norm(nt_jitter_attitude_error_at(&sc.physics, &s)));
        worst_rate = fmax(worst_rate, nt_vec3_norm(nt_jitter_omega_error_at(&sc.physics, &s)));
        w1min = fmin(w1min, s.wheel_speed[0]);
        w1max = fmax(w1max, s.wheel_speed[0]);
    }
    swing = (w1max - w1min) / RPM;
    nt_sim_stats st = nt_sim_get_stats(sim);
    nt_fixture_sim_destroy(sim, m);
    printf("LVLH hold, balanced wheels, 500 km: error %.3g rad at t = 0, at most %.3g rad (rate %.3g rad/s) over "
           "the orbit [%g, %g] s; wheel 1 swings %.0f rpm; %ld steps\n",
           first, worst, worst_rate, t0, t0 + period, swing, st.steps);
    ENSURE(first > 1e-3);
    ENSURE_MSG(worst < 1e-9, "hold error %.3g rad", worst);
    /* the wheels trade the momentum the turning hull sheds: a swing of the order of their speed */
    ENSURE(swing > 1000.0);
    /* (With the gravity-gradient feed-forward taken out of control.c this fails at 5.3e-5 rad:
     * the target is off the principal axes, so the gradient has a torque at the held attitude.) */
}

/* Steady start and the estimate against the simulation, holding nadir (target identity) on
 * 500 km with the gravity gradient, Table 1 imbalances at distinct rates. */
static void orbital_vs_sim(bool dynamic, double *worst_omega, double *worst_att)
{
    nt_scenario sc;
    table1(&sc, true, true);
    for (int k = 0; k < 3; k++) {
        if (dynamic)
            sc.physics.wheels[k].static_imbalance = 0.0;
        else
            sc.physics.wheels[k].dynamic_imbalance = 0.0;
    }
    sc.physics.initial.attitude_target = true;
    sc.physics.initial.omega_steady = true;
    sc.physics.initial.frame = NT_FRAME_LVLH;
    nt_jitter_estimate est;
    nt_error err;
    ENSURE_OK(nt_jitter_linear_response(&sc.physics, &est, &err), &err);
    ENSURE(est.present && est.lvlh && est.controlled);
    nt_jitter_estimate cf;
    ENSURE_OK(nt_jitter_estimate_compute(&sc.physics, &cf, &err), &err);
    ENSURE(!cf.present); /* no closed form for orbital stabilisation */
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, &err), &err);
    nt_vec3 sim_w = nt_vec3_zero(), sim_a = nt_vec3_zero(), lin_w = nt_vec3_zero(), lin_a = nt_vec3_zero();
    double resid = 0.0;
    for (double t = 0.0; t <= 0.5 + 1e-9; t += 2.5e-4) {
        nt_sample s;
        ENSURE_OK(nt_sim_advance(sim, t, &s, &err), &err);
        nt_vec3 w = nt_jitter_omega_error_at(&sc.physics, &s), a = nt_jitter_attitude_error_at(&sc.physics, &s), lw, la;
        nt_jitter_evaluate(&est, s.wheel_angle, &lw, &la);
        for (int i = 0; i < 3; i++) {
            nt_vec3_set(&sim_w, i, fmax(nt_vec3_get(sim_w, i), fabs(nt_vec3_get(w, i))));
            nt_vec3_set(&sim_a, i, fmax(nt_vec3_get(sim_a, i), fabs(nt_vec3_get(a, i))));
            nt_vec3_set(&lin_w, i, fmax(nt_vec3_get(lin_w, i), fabs(nt_vec3_get(lw, i))));
            nt_vec3_set(&lin_a, i, fmax(nt_vec3_get(lin_a, i), fabs(nt_vec3_get(la, i))));
        }
        resid = fmax(resid, nt_vec3_norm(nt_vec3_sub(w, lw)) / nt_vec3_norm(est.omega_amplitude));
    }
    nt_fixture_sim_destroy(sim, m);
    *worst_omega = *worst_att = 0.0;
    double bw = fmax(lin_w.x, fmax(lin_w.y, lin_w.z)), ba = fmax(lin_a.x, fmax(lin_a.y, lin_a.z));
    for (int i = 0; i < 3; i++) {
        double ew = nt_vec3_get(lin_w, i), sw = nt_vec3_get(sim_w, i), ea = nt_vec3_get(lin_a, i),
               sa = nt_vec3_get(sim_a, i);
        printf("  %s axis %d: omega estimate %.4e sim %.4e (%+.4f %%), attitude estimate %.4e sim %.4e (%+.4f %%)\n",
               dynamic ? "dynamic" : "static", i + 1, ew, sw, 100 * (sw - ew) / ew, ea, sa, 100 * (sa - ea) / ea);
        if (ew > 1e-2 * bw)
            *worst_omega = fmax(*worst_omega, fabs(sw - ew) / ew);
        if (ea > 1e-2 * ba)
            *worst_att = fmax(*worst_att, fabs(sa - ea) / ea);
    }
    printf("  %s: worst omega %.3g, attitude %.3g; |omega - linear| at most %.3g of the bound from t = 0\n",
           dynamic ? "dynamic" : "static", *worst_omega, *worst_att, resid);
    /* the steady start: the simulation follows the estimate from the first sample */
    ENSURE_MSG(resid < 0.01, "steady start off by %.3g of the bound", resid);
}

static void test_orbital_vs_simulation(void)
{
    double ws, as, wd, ad;
    orbital_vs_sim(false, &ws, &as);
    orbital_vs_sim(true, &wd, &ad);
    ENSURE_MSG(ws < 0.05 && as < 0.05 && wd < 0.05 && ad < 0.05, "%.3g %.3g %.3g %.3g", ws, as, wd, ad);
}

/* The fit itself (src/sim/jitter_fit.c), on a made-up run of a free hull: omega is a wheel-rate
 * harmonic of known phasor over a slow quadratic; the fit returns the phasor's modulus and the
 * slow part's half range to rounding, the estimate (absent) zero. */
static void test_fit_recovers_harmonic(void)
{
    nt_scenario sc;
    nt_fixture_imbalanced_cubesat(&sc, 5000.0);
    sc.physics.control.law = NT_CONTROL_NONE;
    nt_jitter_estimate none = { 0 };
    enum { N = 4001 };
    static nt_sample s[N];
    double W = 5000.0 * RPM, T = 0.3;
    for (int i = 0; i < N; i++) {
        double t = T * i / (N - 1), th = W * t + 0.3, tau = 2.0 * t / T - 1.0;
        memset(&s[i], 0, sizeof s[i]);
        s[i].t = t;
        s[i].q = sc.physics.initial.attitude;
        s[i].wheel_count = 3;
        for (int k = 0; k < 3; k++)
            s[i].wheel_angle[k] = th + 2.0 * k;
        s[i].omega = (nt_vec3){ 3e-4 * cos(th) - 4e-4 * sin(th) + 1e-6 * tau * tau, 2e-5 * sin(th) + 5e-7 * tau, 0.0 };
    }
    nt_jitter_fit f;
    nt_error err;
    ENSURE_OK(nt_jitter_fit_harmonics(&sc.physics, &none, s, N, &f, &err), &err);
    ENSURE(f.frequencies == 1);
    ENSURE_MSG(fabs(f.omega_harmonic.x - 5e-4) < 1e-12 && fabs(f.omega_harmonic.y - 2e-5) < 1e-12 &&
                   f.omega_harmonic.z < 1e-15,
               "%.12g %.12g %.3g", f.omega_harmonic.x, f.omega_harmonic.y, f.omega_harmonic.z);
    ENSURE_MSG(fabs(f.omega_slow.x - 0.5e-6) < 1e-12 && fabs(f.omega_slow.y - 5e-7) < 1e-12, "%.12g %.12g",
               f.omega_slow.x, f.omega_slow.y);
    ENSURE(nt_vec3_norm(f.est_omega_harmonic) == 0.0);
    ENSURE(nt_jitter_fit_harmonics(&sc.physics, &none, s, 8, &f, &err) == NT_ERR_INPUT);
    ENSURE(nt_jitter_fit_harmonics(NULL, &none, s, N, &f, NULL) == NT_ERR_INPUT);
    ENSURE(nt_jitter_relative_error((nt_vec3){ 1.0, 2.0, 1e-3 }, (nt_vec3){ 1.04, 1.0, 1.0 }) == 0.5);
}

/* The scenario's run over its duration, 64 samples a turn of wheel 1, fitted as
 * nt_jitter_fit_harmonics does (the run's harmonics beside the estimate's at its wheel angles). */
static nt_jitter_fit fit_run(const nt_physics_def *p, const nt_jitter_estimate *est)
{
    nt_error err;
    nt_model *m = NULL;
    nt_trajectory tr = { 0 };
    nt_jitter_fit f = { 0 };
    ENSURE_OK(nt_model_create(p, &m, &err), &err);
    int n = (int)ceil(p->duration * p->wheels[0].speed / (2.0 * NT_PI) * 64.0) + 1;
    ENSURE_OK(nt_trajectory_compute(m, p->duration / (n - 1), n, &tr, &err), &err);
    ENSURE_OK(nt_jitter_fit_harmonics(p, est, tr.samples, tr.count, &f, &err), &err);
    nt_trajectory_destroy(&tr);
    nt_model_destroy(m);
    return f;
}

/* The presets over their own runs, measured as the estimate predicts: per body axis the first
 * harmonic at the wheel rates fitted beside a slow part (nt_jitter_fit_harmonics), the
 * simulation's against the estimate's at the simulated wheel angles. Every axis within 5 % (the
 * issue's bound; measured ~1e-4). Half the peak-to-peak of the same runs reads the attitude's y
 * axis 13-14 % high: the slow part (two wheels at one rate, phases locked: docs/imbalance.md). */
static void test_presets_vs_simulation(void)
{
    const char *names[] = { "rw-static-imbalance", "rw-dynamic-imbalance", "rw-orbital-static", "rw-orbital-dynamic" };
    for (int p = 0; p < 4; p++) {
        nt_scenario sc;
        nt_error err;
        ENSURE_OK(nt_scenario_load(&sc, names[p], &err), &err);
        nt_jitter_estimate est;
        ENSURE_OK(nt_jitter_linear_response(&sc.physics, &est, &err), &err);
        nt_jitter_fit f = fit_run(&sc.physics, &est);
        for (int i = 0; i < 3; i++) {
            double ew = nt_vec3_get(f.est_omega_harmonic, i), sw = nt_vec3_get(f.omega_harmonic, i);
            double ea = nt_vec3_get(f.est_attitude_harmonic, i), sa = nt_vec3_get(f.attitude_harmonic, i);
            printf("  %s %c: omega estimate %.4e sim %.4e (%+.4f %%), attitude estimate %.4e sim %.4e (%+.4f %%), "
                   "slow part %.2e rad\n",
                   names[p], "xyz"[i], ew, sw, 100 * (sw - ew) / ew, ea, sa, 100 * (sa - ea) / ea,
                   nt_vec3_get(f.attitude_slow, i));
            ENSURE_MSG(fabs(sw - ew) < 0.05 * ew && fabs(sa - ea) < 0.05 * ea, "%s axis %d: %.4g %.4g", names[p], i,
                       sw / ew, sa / ea);
        }
    }
}

/* The second-order mean (linear_response.c): rw-static-imbalance's three statically imbalanced
 * wheels at one rate drift off the target at a constant angular acceleration the first-order
 * solution leaves out; the estimate's mean_acceleration matches the run's (the slow part's
 * curvature over 0.1 s, nt_jitter_fit_harmonics) within 10 % on every axis carrying a tenth of
 * the largest (measured 2-5 %: over 0.1 s the rate loop, k_omega / J = 1/s about z, has
 * already taken a few percent off). One imbalanced wheel alone, or the wheels at distinct rates:
 * no mean (the run shows none either: docs/imbalance.md). */
static void test_mean_acceleration(void)
{
    nt_scenario sc;
    nt_error err;
    ENSURE_OK(nt_scenario_load(&sc, "rw-static-imbalance", &err), &err);
    sc.physics.duration = 0.1;
    nt_jitter_estimate est;
    ENSURE_OK(nt_jitter_linear_response(&sc.physics, &est, &err), &err);
    nt_jitter_fit f = fit_run(&sc.physics, &est);
    nt_vec3 e = est.mean_acceleration, s = f.attitude_acceleration;
    double big = fmax(fabs(e.x), fmax(fabs(e.y), fabs(e.z)));
    for (int i = 0; i < 3; i++) {
        double ei = nt_vec3_get(e, i), si = nt_vec3_get(s, i);
        printf("  axis %c: mean acceleration estimate %+.4e, run %+.4e rad/s^2 (%+.2f %%); held offset %+.3e rad\n",
               "xyz"[i], ei, si, 100.0 * (si - ei) / ei, nt_vec3_get(est.mean_offset, i));
        if (fabs(ei) >= 0.1 * big)
            ENSURE_MSG(fabs(si - ei) < 0.1 * fabs(ei), "axis %d: %.4g against %.4g", i, si, ei);
    }
    ENSURE(big > 1e-7);
    /* the law holds it at 2 J a / k_q while the phases stay locked: ~7e-5 rad about y here */
    ENSURE_NEAR(est.mean_offset.y, 2.0 * 0.03 * e.y / sc.physics.control.k_q, 0.05 * fabs(est.mean_offset.y));
    nt_scenario one = sc;
    one.physics.wheels[1].static_imbalance = one.physics.wheels[2].static_imbalance = 0.0;
    nt_jitter_estimate e1;
    ENSURE_OK(nt_jitter_linear_response(&one.physics, &e1, &err), &err);
    ENSURE_MSG(nt_vec3_norm(e1.mean_acceleration) < 1e-3 * big, "one wheel: %.3g", nt_vec3_norm(e1.mean_acceleration));
    one = sc;
    one.physics.wheels[2].speed *= 1.2;
    ENSURE_OK(nt_jitter_linear_response(&one.physics, &e1, &err), &err);
    ENSURE(nt_vec3_norm(e1.mean_acceleration) == 0.0);
}

int main(void)
{
    RUN(test_reproduces_closed_form);
    RUN(test_lvlh_hold);
    RUN(test_orbital_vs_simulation);
    RUN(test_fit_recovers_harmonic);
    RUN(test_presets_vs_simulation);
    RUN(test_mean_acceleration);
    return nt_test_finish();
}
