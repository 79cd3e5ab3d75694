/* The closed-form jitter (src/sim/analytic_jitter.c) against the full imbalanced-wheel model
 * (src/sim/imbalanced.c): the paper's Table 1 cubesat under the Lyapunov law, and a single
 * wheel on a free hull against the first-order formulas d Omega / J and s Omega rho / J.
 *
 * Fit: after the start (hull at rest at the target, wheels spinning) each omega component and
 * attitude component is least-squares fitted on [T0, T1] by a quadratic (what is left of the
 * controller's slow transient) plus cos and sin of each wheel's simulated angle; a wheel's
 * per-axis amplitude is the modulus of its pair. 1 ms samples resolve the fastest wheel
 * (84 Hz) with 12 samples per period. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "sim/model.h"
#include "sim_fixture.h"

#define RPM (2.0 * NT_PI / 60.0)
#define NREG (3 + 2 * 3)

typedef struct fit {
    nt_vec3 omega[3], attitude[3]; /* per wheel, per axis amplitude */
    double mean_speed[3];          /* rad/s, each wheel's mean rate over the window */
} fit;

/* Simulates sc and fits omega and the attitude (2 q_vec, target identity) on [t0, t1]. */
static bool simulate_fit(const nt_scenario *sc, double t0, double t1, fit *out)
{
    nt_model *m;
    nt_sim *sim;
    nt_error err;
    if (nt_fixture_sim_create(sc, &m, &sim, &err) != NT_OK)
        return false;
    int nw = sc->physics.wheel_count, nreg = 3 + 2 * nw;
    double ata[NREG * NREG] = { 0 }, atb[6][NREG] = { { 0 } };
    const double dt = 1e-3;
    int samples = 0;
    memset(out, 0, sizeof *out);
    for (double t = t0; t <= t1 + 1e-9; t += dt) {
        nt_sample s;
        if (nt_sim_advance(sim, t, &s, &err) != NT_OK) {
            nt_fixture_sim_destroy(sim, m);
            return false;
        }
        double tau = (t - t0) / (t1 - t0), reg[NREG];
        reg[0] = 1.0;
        reg[1] = tau;
        reg[2] = tau * tau;
        for (int k = 0; k < nw; k++) {
            reg[3 + 2 * k] = cos(s.wheel_angle[k]);
            reg[4 + 2 * k] = sin(s.wheel_angle[k]);
        }
        samples++;
        for (int k = 0; k < nw; k++)
            out->mean_speed[k] += s.wheel_speed[k];
        double sg = s.q.w < 0.0 ? -2.0 : 2.0;
        double obs[6] = { s.omega.x, s.omega.y, s.omega.z, sg * s.q.x, sg * s.q.y, sg * s.q.z };
        for (int i = 0; i < nreg; i++) {
            for (int j = 0; j < nreg; j++)
                ata[i * nreg + j] += reg[i] * reg[j];
            for (int c = 0; c < 6; c++)
                atb[c][i] += reg[i] * obs[c];
        }
    }
    nt_fixture_sim_destroy(sim, m);
    for (int k = 0; k < nw; k++)
        out->mean_speed[k] /= samples;
    for (int c = 0; c < 6; c++) {
        double a[NREG * NREG];
        memcpy(a, ata, sizeof a);
        if (!nt_dense_solve(a, atb[c], nreg))
            return false;
        for (int k = 0; k < nw; k++) {
            double amp = hypot(atb[c][3 + 2 * k], atb[c][4 + 2 * k]);
            nt_vec3 *v = c < 3 ? &out->omega[k] : &out->attitude[k];
            nt_vec3_set(v, c % 3, amp);
        }
    }
    return true;
}

/* Table 1 with the wheels on the principal axes, 0.03 m out on their own axes, at three
 * different rates (so each wheel's share can be fitted apart), held at the target. */
static void table1(nt_scenario *sc, bool dynamic)
{
    nt_fixture_cubesat(sc, 0.0);
    const double rpm[3] = { 3000.0, -4000.0, 5000.0 };
    for (int k = 0; k < 3; k++) {
        sc->physics.wheels[k].speed = rpm[k] * RPM;
        sc->physics.wheels[k].phase = 2.0 * k;
        if (dynamic)
            sc->physics.wheels[k].dynamic_imbalance = 1.8e-9;
        else
            sc->physics.wheels[k].static_imbalance = 6.7e-7;
    }
    sc->physics.initial.omega = nt_vec3_zero();
    sc->physics.control.law = NT_CONTROL_LYAPUNOV;
    sc->physics.control.k_omega = 0.01;
    sc->physics.control.k_q = 0.001;
}

/* Worst relative difference, over the wheels and the axes where the estimate is not ~0. */
static double compare(const nt_jitter_estimate *est, const fit *f, bool attitude, bool dynamic, const char *what)
{
    double worst = 0.0;
    for (int k = 0; k < est->wheel_count; k++) {
        const nt_jitter_part *p = dynamic ? &est->wheels[k].dyn : &est->wheels[k].stat;
        nt_vec3 e = attitude ? p->attitude_amplitude : p->omega_amplitude;
        nt_vec3 s = attitude ? f->attitude[k] : f->omega[k];
        double big = fmax(e.x, fmax(e.y, e.z));
        for (int i = 0; i < 3; i++) {
            double ei = nt_vec3_get(e, i), si = nt_vec3_get(s, i);
            if (ei < 1e-2 * big)
                continue;
            worst = fmax(worst, fabs(si - ei) / ei);
            printf("  %s wheel %d axis %d: estimate %.4e, simulation %.4e, %+.3f %%\n", what, k + 1, i + 1, ei, si,
                   100.0 * (si - ei) / ei);
        }
    }
    return worst;
}

static void check_table1(bool dynamic)
{
    nt_scenario sc;
    table1(&sc, dynamic);
    fit f;
    ENSURE(simulate_fit(&sc, 6.0, 10.0, &f));
    /* The nominal state is the one the controller settles to: starting at rest, the hull hands
     * the wheels the momentum of the jitter's mean (~J omega, ~0.2 rad/s of wheel rate, 0.06 %
     * of it), and the static jitter scales with the rate. Linearise about the settled rates. */
    nt_scenario nominal = sc;
    for (int k = 0; k < 3; k++) {
        printf("  wheel %d: initial %.6f rad/s, mean over the window %.6f rad/s\n", k + 1, sc.physics.wheels[k].speed,
               f.mean_speed[k]);
        nominal.physics.wheels[k].speed = f.mean_speed[k];
    }
    nt_jitter_estimate est;
    nt_error err;
    ENSURE(nt_jitter_estimate_compute(&nominal.physics, &est, &err) == NT_OK);
    ENSURE(est.present && est.controlled);
    const char *what = dynamic ? "dynamic" : "static";
    double wo = compare(&est, &f, false, dynamic, what);
    double wa = compare(&est, &f, true, dynamic, what);
    printf("Table 1, %s imbalance: worst difference omega %.3f %%, attitude %.3f %%\n", what, 100 * wo, 100 * wa);
    /* The paper reports ~3 % (dynamic) and <= 5 % (static). Here omega agrees to ~3e-5 (the
     * second order: see docs/imbalance.md), checked at 1e-3; the attitude to 5 % on every axis
     * carrying >= 1 % of a wheel's largest amplitude: on the smallest of those the fit still
     * sees the controller's slow attitude transient (16 s time constant) leaking in. */
    ENSURE_MSG(wo < 1e-3 && wa < 0.05, "omega %.3g, attitude %.3g", wo, wa);
}

static void test_table1_dynamic(void)
{
    check_table1(true);
}
static void test_table1_static(void)
{
    check_table1(false);
}

/* One wheel on a free hull (no control), the hull axisymmetric about the wheel's axis z
 * (transverse J_t, axial J_z: system moments about the system CM), at 4000 rpm.
 *
 * Dynamic imbalance, wheel at the CM. The rotating torque -Omega² d w(theta) has amplitude
 * Omega² d; against the hull's inertia alone (first order) it makes |omega_x|, |omega_y| =
 * d Omega / J_t. The wheel's momentum h = Ia Omega adds the gyroscopic -omega x h: in
 * zeta = omega_x + i omega_y, J_t zeta' = i h zeta + F, so the exact linear amplitude is
 * d Omega / (J_t - Ia) (J_t counts the wheel's transverse moment; Ia / J_t = 0.6 % here: the
 * linear estimate includes it, the bare formula does not).
 * Static imbalance, wheel a distance rho from the system CM along x: the offset mass's
 * centripetal force Omega² s acting at rho makes the torque Omega² s rho sin(theta) about z,
 * the wheel's axis, where the hull's effective moment is J_z - Ia (the wheel keeps its own
 * axial momentum): |omega_z| = s Omega rho / (J_z - Ia), no gyroscopic term about h.
 * Second order (what the simulation adds): the imbalance's share of the inertia terms times
 * the response (relative d / Ia, m sigma² / J), the wheel-speed modulation Omega' = -e·omega'
 * (relative |omega| / Omega ~ 1e-7), and here nothing from control or gravity. */
static void single_wheel(nt_scenario *sc, bool dynamic)
{
    nt_fixture_cubesat(sc, 0.0);
    sc->physics.body.inertia = nt_mat3_diag(0.03, 0.03, 0.01);
    sc->physics.wheel_count = 1;
    nt_wheel_def *w = &sc->physics.wheels[0];
    w->axis = nt_vec3_make(0, 0, 1);
    w->speed = 4000.0 * RPM;
    w->phase = 0.3;
    w->position = dynamic ? nt_vec3_zero() : nt_vec3_make(0.05, 0.0, 0.0);
    if (dynamic)
        w->dynamic_imbalance = 1.8e-9;
    else
        w->static_imbalance = 6.7e-7;
    sc->physics.initial.omega = nt_vec3_zero();
}

static void test_single_dynamic(void)
{
    nt_scenario sc;
    single_wheel(&sc, true);
    nt_jitter_estimate est;
    nt_error err;
    ENSURE(nt_jitter_estimate_compute(&sc.physics, &est, &err) == NT_OK);
    ENSURE(!est.controlled);
    nt_model *m;
    ENSURE(nt_model_create(&sc.physics, &m, &err) == NT_OK);
    double jt = m->mp.inertia.m[0][0], ia = sc.physics.wheels[0].axial_inertia, om = sc.physics.wheels[0].speed;
    nt_model_destroy(m);
    double first = 1.8e-9 * om / jt, linear = 1.8e-9 * om / (jt - ia);
    fit f;
    ENSURE(simulate_fit(&sc, 0.0, 2.0, &f));
    printf("single dynamic: d Omega / J_t %.5e, d Omega / (J_t - Ia) %.5e, estimate %.5e %.5e, simulation %.5e %.5e\n",
           first, linear, est.wheels[0].dyn.omega_amplitude.x, est.wheels[0].dyn.omega_amplitude.y, f.omega[0].x,
           f.omega[0].y);
    /* the library's linear solve is the closed form (to rounding) */
    ENSURE_REL(est.wheels[0].dyn.omega_amplitude.x, linear, 1e-9);
    ENSURE_REL(est.wheels[0].dyn.omega_amplitude.y, linear, 1e-9);
    /* simulation vs the linear amplitude: the second-order terms, ~d / Ia = 1e-5 relative */
    ENSURE_REL(f.omega[0].x, linear, 1e-3);
    ENSURE_REL(f.omega[0].y, linear, 1e-3);
    ENSURE(f.omega[0].z < 1e-3 * linear);
    /* and the bare first-order formula, within the gyroscopic share Ia / J_t */
    ENSURE_REL(f.omega[0].x, first, 1.2 * ia / jt);
}

static void test_single_static(void)
{
    nt_scenario sc;
    single_wheel(&sc, false);
    nt_jitter_estimate est;
    nt_error err;
    ENSURE(nt_jitter_estimate_compute(&sc.physics, &est, &err) == NT_OK);
    nt_model *m;
    ENSURE(nt_model_create(&sc.physics, &m, &err) == NT_OK);
    double jz = m->mp.inertia.m[2][2], ia = sc.physics.wheels[0].axial_inertia, om = sc.physics.wheels[0].speed;
    double rho = sc.physics.wheels[0].position.x - m->mp.cm.x; /* from the system CM */
    nt_model_destroy(m);
    double linear = 6.7e-7 * om * rho / (jz - ia);
    fit f;
    ENSURE(simulate_fit(&sc, 0.0, 2.0, &f));
    printf("single static: rho %.4f m, s Omega rho / (J_z - Ia) %.5e, estimate %.5e, simulation %.5e\n", rho, linear,
           est.wheels[0].stat.omega_amplitude.z, f.omega[0].z);
    ENSURE_REL(est.wheels[0].stat.omega_amplitude.z, linear, 1e-9);
    ENSURE_REL(f.omega[0].z, linear, 1e-3);
    ENSURE(f.omega[0].x < 1e-3 * linear && f.omega[0].y < 1e-3 * linear);
}

int main(void)
{
    RUN(test_single_dynamic);
    RUN(test_single_static);
    RUN(test_table1_dynamic);
    RUN(test_table1_static);
    return nt_test_finish();
}
