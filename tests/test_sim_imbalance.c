/* The imbalanced-wheel model (src/sim/imbalanced.c): conservation laws, the work balance with
 * motors, the balanced limit against the gyrostat, and the kind selection.
 *
 * Tolerances. The conservation runs use DOP853 at rtol 1e-12, atol 1e-14 (state units): the
 * integrator's local errors then sum to ~1e-12 relative over the runs here, so 1e-10 leaves two
 * orders of margin yet fails at once for a wrong term (a missing term of A' shows as drift of
 * the order imbalance x rate x time, ~1e-6 here). */
#include <string.h>

#include "nt_test.h"
#include "sim/model.h"
#include "sim_fixture.h"

#define RPM (2.0 * NT_PI / 60.0)

/* A hull with products of inertia and three wheels off the CM, each with both imbalances
 * (exaggerated: 100x the paper's static, 1000x its dynamic, so every coupling term is large),
 * at thousands of rpm of both signs, no control, friction or orbit. */
static void craft(nt_scenario *sc)
{
    nt_fixture_cubesat(sc, 0.0);
    sc->physics.body.inertia = (nt_mat3){
        { { 0.027, 0.001, -0.0005 }, { 0.001, 0.03, 0.0008 }, { -0.0005, 0.0008, 0.01 } }
    };
    const double rpm[3] = { 3000.0, -4500.0, 6000.0 };
    const nt_vec3 pos[3] = { { 0.03, 0.01, -0.02 }, { -0.01, 0.04, 0.015 }, { 0.02, -0.015, 0.05 } };
    for (int k = 0; k < 3; k++) {
        sc->physics.wheels[k].speed = rpm[k] * RPM;
        sc->physics.wheels[k].position = pos[k];
        sc->physics.wheels[k].static_imbalance = 6.7e-5;
        sc->physics.wheels[k].dynamic_imbalance = 1.8e-6;
        sc->physics.wheels[k].phase = 0.7 * k;
    }
    sc->physics.initial.omega = nt_vec3_make(0.02, -0.01, 0.03);
    nt_fixture_integrator(sc, NT_METHOD_DOP853, 1e-12, 1e-14);
}

static double rel(nt_vec3 a, nt_vec3 b, double scale)
{
    return nt_vec3_norm(nt_vec3_sub(a, b)) / scale;
}

static void test_conservation(void)
{
    nt_scenario sc;
    craft(&sc);
    nt_model *m;
    nt_sim *sim;
    nt_error err;
    ENSURE(nt_fixture_sim_create(&sc, &m, &sim, &err) == NT_OK);
    if (!sim)
        return;
    ENSURE(m->kind == NT_MODEL_IMBALANCED);
    nt_sample s0, s;
    nt_model_initial_sample(m, &s0);
    /* p's scale: the momentum of the wheels' offset masses circling (sum m sigma |Omega|). */
    double pscale = 0.0;
    for (int k = 0; k < 3; k++)
        pscale += sc.physics.wheels[k].static_imbalance * fabs(sc.physics.wheels[k].speed);
    double dh = 0.0, de = 0.0, dp = 0.0, moved = 0.0;
    for (int i = 1; i <= 20; i++) {
        ENSURE(nt_sim_advance(sim, 0.1 * i, &s, &err) == NT_OK);
        dh = fmax(dh, rel(s.h, s0.h, nt_vec3_norm(s0.h)));
        de = fmax(de, fabs(s.energy - s0.energy) / s0.energy);
        dp = fmax(dp, nt_vec3_norm(s.p) / pscale);
        moved = fmax(moved, nt_vec3_norm(nt_vec3_sub(s.hull_cm, s0.hull_cm)));
    }
    printf("conservation over 2 s: |dh|/|h| %.2e, dT/T %.2e, |p|/p_scale %.2e, hull CM moved %.3g m, %ld steps\n", dh,
           de, dp, moved, nt_sim_get_stats(sim).steps);
    ENSURE_MSG(dh < 1e-10, "h drift %.3g", dh);
    ENSURE_MSG(de < 1e-10, "energy drift %.3g", de);
    ENSURE_MSG(dp < 1e-10, "p %.3g", dp);
    ENSURE(moved > 1e-7); /* the hull does move about the system CM */
    nt_fixture_sim_destroy(sim, m);
}

/* Motors (the Lyapunov law, a constant motor torque, viscous friction): they are internal, so
 * H stays; T changes by exactly their work, T - T0 = integral sum u_k Omega_k (the work state). */
static void test_motor_work(void)
{
    nt_scenario sc;
    craft(&sc);
    sc.physics.control.law = NT_CONTROL_LYAPUNOV;
    sc.physics.control.k_omega = 0.01;
    sc.physics.control.k_q = 0.001;
    sc.physics.wheels[0].motor_torque = 2e-4;
    sc.physics.wheels[1].friction = 1e-6;
    nt_model *m;
    nt_sim *sim;
    nt_error err;
    ENSURE(nt_fixture_sim_create(&sc, &m, &sim, &err) == NT_OK);
    if (!sim)
        return;
    nt_sample s0, s;
    nt_model_initial_sample(m, &s0);
    double dh = 0.0, dw = 0.0, work = 0.0;
    for (int i = 1; i <= 20; i++) {
        ENSURE(nt_sim_advance(sim, 0.1 * i, &s, &err) == NT_OK);
        dh = fmax(dh, rel(s.h, s0.h, nt_vec3_norm(s0.h)));
        dw = fmax(dw, fabs(s.energy - s0.energy - s.wheel_work) / s0.energy);
        work = fmax(work, fabs(s.wheel_work) / s0.energy);
    }
    printf("with motors over 2 s: |dh|/|h| %.2e, |T - T0 - W|/T0 %.2e (|W|/T0 up to %.3g)\n", dh, dw, work);
    ENSURE_MSG(dh < 1e-10, "h drift %.3g", dh);
    ENSURE_MSG(dw < 1e-10, "work balance %.3g", dw);
    ENSURE(work > 1e-3); /* the motors really did work */
    nt_fixture_sim_destroy(sim, m);
}

/* The imbalanced model with every imbalance zero is the gyrostat: the same omega to 1e-12
 * relative over 10 s (both at rtol 1e-13; the two differ by rounding in A's solve, which the
 * error control turns into slightly different steps, each within the tolerance). The cubesat
 * with wheels off the CM, products of inertia, control and an orbit with gravity gradient. */
static void test_balanced_limit(void)
{
    nt_scenario sc;
    craft(&sc);
    for (int k = 0; k < 3; k++)
        sc.physics.wheels[k].static_imbalance = sc.physics.wheels[k].dynamic_imbalance = 0.0;
    sc.physics.control.law = NT_CONTROL_LYAPUNOV;
    sc.physics.control.k_omega = 0.01;
    sc.physics.control.k_q = 0.001;
    sc.physics.orbit.enabled = true;
    sc.physics.orbit.gravity_gradient = true;
    nt_fixture_integrator(&sc, NT_METHOD_DOP853, 1e-13, 1e-15);
    nt_model *mg, *mi;
    nt_error err;
    ENSURE(nt_model_create(&sc.physics, &mg, &err) == NT_OK);
    ENSURE(mg->kind == NT_MODEL_GYROSTAT); /* no imbalance: the gyrostat is chosen */
    ENSURE(nt_model_create_kind(&sc.physics, NT_MODEL_IMBALANCED, &mi, &err) == NT_OK);
    nt_sim *sg, *si;
    ENSURE(nt_sim_create(mg, &sg, &err) == NT_OK);
    ENSURE(nt_sim_create(mi, &si, &err) == NT_OK);
    double worst = 0.0, wmax = 0.0;
    for (int i = 1; i <= 100; i++) {
        nt_sample a, b;
        ENSURE(nt_sim_advance(sg, 0.1 * i, &a, &err) == NT_OK);
        ENSURE(nt_sim_advance(si, 0.1 * i, &b, &err) == NT_OK);
        wmax = fmax(wmax, nt_vec3_norm(a.omega));
        worst = fmax(worst, nt_vec3_norm(nt_vec3_sub(a.omega, b.omega)));
        if (i == 100) {
            ENSURE_REL(b.energy, a.energy, 1e-12);
            ENSURE(rel(b.h, a.h, nt_vec3_norm(a.h)) < 1e-12);
            ENSURE(rel(b.hull_cm, a.hull_cm, nt_vec3_norm(a.hull_cm)) < 1e-12); /* the same fixed offset */
            ENSURE(rel(b.p, a.p, nt_vec3_norm(a.p)) < 1e-12);                   /* M v of the orbit */
        }
    }
    printf("balanced limit over 10 s: max |omega_imb - omega_gyro| / max |omega| = %.2e\n", worst / wmax);
    ENSURE_MSG(worst / wmax < 1e-12, "%.3g", worst / wmax);
    nt_sim_destroy(sg);
    nt_sim_destroy(si);
    nt_model_destroy(mg);
    nt_model_destroy(mi);
}

int main(void)
{
    RUN(test_conservation);
    RUN(test_motor_work);
    RUN(test_balanced_limit);
    return nt_test_finish();
}
