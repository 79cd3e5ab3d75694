/* Torque-free rigid hull: conservation, the axisymmetric closed forms, the asymmetric period. */
#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>

#include "nt_test.h"
#include "nutate/sim.h"
#include "sim/model.h"
#include "sim_fixture.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

static void rigid(nt_scenario *sc, nt_mat3 inertia, nt_vec3 omega)
{
    nt_scenario_default(sc);
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = inertia;
    sc->physics.body.mass = 10.0;
    sc->physics.initial.omega = omega;
    sc->physics.initial.attitude = nt_quat_normalize((nt_quat){ 0.9, 0.1, -0.3, 0.2 });
}

/* A full tensor with products of inertia, spun about no principal axis, for 1000 s (~150
 * turns, ~6000 steps) at DOP853 with rtol 1e-13, atol 1e-15: |h| and the energy drift by less
 * than 1e-12 relative, the vector h (its direction too, which needs the attitude right) by
 * less than 3e-12. The local errors add up roughly linearly over the steps: at rtol 1e-12
 * the same run drifts by ~5e-12, so 1e-12 over 1000 s needs the tighter setting. */
static void test_torque_free_conserves_momentum_and_energy(void)
{
    nt_scenario sc;
    nt_mat3 j = nt_fixture_full_tensor();
    rigid(&sc, j, nt_vec3_make(0.3, 1.0, 0.5));
    nt_fixture_integrator(&sc, NT_METHOD_DOP853, 1e-13, 1e-15);
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s0, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    double dh = 0.0, dhm = 0.0, de = 0.0, dq = 0.0;
    for (int k = 1; k <= 100; k++) {
        ENSURE_OK(nt_sim_advance(sim, 10.0 * k, &s, err), err);
        dh = fmax(dh, nt_fixture_h_drift(&s, &s0));
        dhm = fmax(dhm, fabs(nt_vec3_norm(s.h) - nt_vec3_norm(s0.h)) / nt_vec3_norm(s0.h));
        de = fmax(de, fabs(s.energy - s0.energy) / s0.energy);
        dq = fmax(dq, fabs(nt_quat_norm(s.q) - 1.0));
    }
    printf("  1000 s: d|h|/|h| = %.3g, |dh|/|h| = %.3g, dE/E = %.3g, steps %ld\n", dhm, dh, de,
           nt_sim_get_stats(sim).steps);
    /* the whole vector h is fixed in inertial space, not just its length */
    ENSURE(dhm < 1e-12);
    ENSURE(de < 1e-12);
    ENSURE(dh < 3e-12);
    ENSURE(dq < 1e-15);
    /* h = R J omega checked independently of the model's observe */
    nt_vec3 hb = nt_mat3_mulv(j, s.omega);
    nt_vec3 hi = nt_quat_rotate(s.q, hb);
    ENSURE_NEAR(hi.x, s.h.x, 1e-13);
    ENSURE_NEAR(0.5 * nt_vec3_dot(s.omega, hb), s.energy, 1e-13);
    nt_fixture_sim_destroy(sim, m);
}

/* Axisymmetric body A = B = 10, C = 18, n = 2 rad/s, omega_t = 0.3 rad/s (the retrograde preset):
 * omega_1 + i omega_2 = omega_t e^{i lambda t}, lambda = (C - A)/A n, in the body frame, and the
 * spin axis e3 turns about h at |h|/A in inertial space at the fixed nutation angle
 * tan theta = A omega_t / (C n). Both phases after T = 20 s (32 and ~72 rad) within 1e-9
 * relative at rtol 1e-12 (the phase error is ~1e-11 rad per radian here). */
static void test_axisymmetric_body_and_space_cones(void)
{
    double a = 10.0, c = 18.0, n = 2.0, wt = 0.3;
    nt_scenario sc;
    rigid(&sc, nt_mat3_diag(a, a, c), nt_vec3_make(wt, 0.0, n));
    sc.physics.initial.attitude = nt_quat_identity();
    nt_fixture_integrator(&sc, sc.physics.integrator.method, 1e-12, 1e-14); /* the default method */
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    double lambda = (c - a) / a * n;
    double hmag = sqrt(a * a * wt * wt + c * c * n * n);
    double theta = atan2(a * wt, c * n);
    nt_vec3 spin = nt_model_spin_axis(m);
    ENSURE_NEAR(spin.z, 1.0, 0.0);
    nt_sample s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s, err), err);
    nt_vec3 hhat = nt_vec3_normalize(s.h);
    /* the e3 direction's component normal to h, at t = 0, as the reference for the angle */
    nt_vec3 e3 = nt_quat_rotate(s.q, nt_vec3_make(0, 0, 1));
    nt_vec3 ref = nt_vec3_normalize(nt_vec3_madd(e3, hhat, -nt_vec3_dot(e3, hhat)));
    nt_vec3 ref2 = nt_vec3_cross(hhat, ref);
    double phi = 0.0, prev = 0.0;
    double T = 20.0;
    for (int k = 1; k <= 400; k++) {
        double t = T * k / 400.0;
        ENSURE_OK(nt_sim_advance(sim, t, &s, err), err);
        e3 = nt_quat_rotate(s.q, nt_vec3_make(0, 0, 1));
        double ang = atan2(nt_vec3_dot(e3, ref2), nt_vec3_dot(e3, ref));
        double d = ang - prev;
        d -= 2 * NT_PI * floor((d + NT_PI) / (2 * NT_PI));
        phi += d;
        prev = ang;
        ENSURE_NEAR(s.nutation, theta, 1e-10);
    }
    ENSURE_REL(phi, hmag / a * T, 1e-9);
    /* body frame: the complex omega_1 + i omega_2 against omega_t e^{i lambda T}; the phase
     * lambda T = 32 rad is the cumulative count of the rotation, its error |dz| / omega_t */
    double zr = wt * cos(lambda * T), zi = wt * sin(lambda * T);
    double dz = hypot(s.omega.x - zr, s.omega.y - zi) / wt;
    printf("  precession %.15g vs %.15g rad; body-cone phase error %.3g rad of %.1f\n", phi, hmag / a * T, dz,
           lambda * T);
    ENSURE(dz < 1e-9 * lambda * T);
    ENSURE_NEAR(s.omega.z, n, 1e-12);
    nt_fixture_sim_destroy(sim, m);
}

/* Rising zero crossings of omega_1 found on the dense output of each step (bisection to
 * 1e-14 s inside the step), through the integrator directly so the root finding can look
 * back inside the step. Returns the mean period over `count` crossings. */
static double omega_period(const nt_model *m, int axis, int count)
{
    nt_ode *o = nt_ode_create(m->lay.n, m->rhs, (void *)m);
    ENSURE_OK(nt_ode_init(o, &m->ode, 0.0, m->y0, err), err);
    double first = -1.0, last = -1.0, y[NT_STATE_MAX];
    int found = 0;
    for (long steps = 0; found < count && steps < 100000; steps++) {
        if (nt_ode_step(o, err) != NT_OK)
            break;
        double ta = nt_ode_t_old(o), tb = nt_ode_t(o);
        nt_ode_dense(o, ta, y);
        double wa = y[m->lay.omega + axis];
        nt_ode_dense(o, tb, y);
        double wb = y[m->lay.omega + axis];
        if (!(wa < 0.0 && wb >= 0.0))
            continue;
        for (int it = 0; it < 100 && tb - ta > 1e-14; it++) {
            double tm = 0.5 * (ta + tb);
            nt_ode_dense(o, tm, y);
            if (y[m->lay.omega + axis] < 0.0)
                ta = tm;
            else
                tb = tm;
        }
        if (found == 0)
            first = tb;
        last = tb;
        found++;
    }
    nt_ode_destroy(o);
    return found > 1 ? (last - first) / (found - 1) : -1.0;
}

/* I = diag(2, 3, 4) spun near the major axis (h^2 > 2T I2) and near the minor one
 * (h^2 < 2T I2: I1 and I3 swap in the formula): the period of omega (Landau & Lifshitz §37)
 *   P = 4 K(k^2) sqrt(I1 I2 I3 / ((I3 - I2)(h^2 - 2T I1))),
 *   k^2 = (I2 - I1)(2T I3 - h^2) / ((I3 - I2)(h^2 - 2T I1)),
 * K from GSL, against the simulated one over 10 periods at the default tolerance: 1e-8
 * relative (crossing times are located to ~1e-10 s, periods are ~5-10 s). */
static void test_asymmetric_period_matches_elliptic_formula(void)
{
    double i1 = 2.0, i2 = 3.0, i3 = 4.0;
    nt_vec3 starts[2] = { { 0.4, 0.2, 1.0 }, { 1.0, 0.2, 0.4 } };
    for (int c = 0; c < 2; c++) {
        nt_scenario sc;
        rigid(&sc, nt_mat3_diag(i1, i2, i3), starts[c]);
        nt_model *m;
        ENSURE_OK(nt_model_create(&sc.physics, &m, err), err);
        nt_vec3 w = starts[c];
        double h2 = i1 * i1 * w.x * w.x + i2 * i2 * w.y * w.y + i3 * i3 * w.z * w.z;
        double e2 = i1 * w.x * w.x + i2 * w.y * w.y + i3 * w.z * w.z; /* 2T */
        double a = i1, b = i3;
        if (h2 < e2 * i2) {
            a = i3;
            b = i1;
        }
        double k2 = (i2 - a) * (e2 * b - h2) / ((b - i2) * (h2 - e2 * a));
        double period = 4.0 * gsl_sf_ellint_Kcomp(sqrt(k2), GSL_PREC_DOUBLE) *
                        sqrt(i1 * i2 * i3 / ((b - i2) * (h2 - e2 * a)));
        /* the cn-like component crosses zero: omega_1 near the major axis, omega_3 near the minor */
        double sim_period = omega_period(m, c == 0 ? 0 : 2, 11);
        printf("  case %d: k^2 = %.6f, period %.15g s (formula), %.15g s (simulated)\n", c, k2, period, sim_period);
        ENSURE(k2 > 0.0 && k2 < 1.0);
        ENSURE_REL(sim_period, period, 1e-8);
        nt_model_destroy(m);
    }
}

/* Samples land on the requested times, repeat requests give the same state, and going back is
 * an error; a trajectory is the same as advancing by hand. */
static void test_advance_and_trajectory(void)
{
    nt_scenario sc;
    rigid(&sc, nt_mat3_diag(2, 3, 4), nt_vec3_make(0.4, 0.2, 1.0));
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample a, b;
    ENSURE_OK(nt_sim_advance(sim, 1.25, &a, err), err);
    ENSURE_OK(nt_sim_advance(sim, 1.25, &b, err), err);
    ENSURE(a.t == 1.25 && a.omega.x == b.omega.x && a.q.w == b.q.w);
    ENSURE(nt_sim_advance(sim, 1.0, &b, err) == NT_ERR_INPUT);
    nt_trajectory tr;
    ENSURE_OK(nt_trajectory_compute(m, 0.25, 6, &tr, err), err);
    ENSURE(tr.count == 6);
    ENSURE(tr.samples[5].t == 1.25);
    ENSURE_NEAR(tr.samples[5].omega.x, a.omega.x, 1e-15);
    nt_trajectory_destroy(&tr);
    nt_trajectory_destroy(NULL);
    nt_sim_destroy(sim);
    nt_sim_destroy(NULL);
    nt_model_destroy(m);
    nt_model_destroy(NULL);
}

int main(void)
{
    RUN(test_torque_free_conserves_momentum_and_energy);
    RUN(test_axisymmetric_body_and_space_cones);
    RUN(test_asymmetric_period_matches_elliptic_formula);
    RUN(test_advance_and_trajectory);
    return nt_test_finish();
}
