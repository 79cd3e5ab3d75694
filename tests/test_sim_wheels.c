/* Balanced reaction wheels (gyrostat): internal torques keep the total angular momentum, the
 * energy changes by exactly the work of the wheel torques, the motor's reaction on the hull
 * has its closed form, and a wheel's momentum stabilises a minor-axis spin (dual spin). */
#include "nt_test.h"
#include "nutate/sim.h"
#include "sim_fixture.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

/* The cubesat of sim_fixture.h with its wheels moved off their axes' lines (so the system CM
 * and the parallel-axis terms matter) and at 5000, -3000 and 4000 rpm. */
static void cubesat(nt_scenario *sc)
{
    nt_fixture_cubesat(sc, 0.0);
    double rpm[3] = { 5000, -3000, 4000 };
    nt_vec3 pos[3] = { { 0.03, 0.01, 0.0 }, { 0.0, 0.03, -0.02 }, { 0.01, 0.0, 0.04 } };
    for (int k = 0; k < 3; k++) {
        sc->physics.wheels[k].position = pos[k];
        sc->physics.wheels[k].speed = rpm[k] * 2.0 * NT_PI / 60.0;
    }
    sc->physics.initial.attitude = nt_quat_normalize((nt_quat){ 0.8, 0.2, 0.1, -0.3 });
}

/* Motor torques (1e-4, -2e-4, 5e-5 N m) and viscous friction (1e-6 N m s) act between the
 * hull and each wheel: over 60 s the inertial h stays fixed to 1e-12 relative (DOP853 at
 * rtol 1e-12, atol 1e-14: h is a sum of terms each of the size of h, computed to ~1e-15, and the
 * integration error is ~1e-13), and E(t) - E(0) equals the integrated work sum u_k Omega_k
 * to 1e-9 of that work (the work, -18 J here, mostly friction, is integrated as an extra state with the same
 * error control, so both sides carry the integration error of ~1e-12 J). */
static void test_internal_torques_conserve_h_and_energy_balances(void)
{
    nt_scenario sc;
    cubesat(&sc);
    double motor[3] = { 1e-4, -2e-4, 5e-5 };
    for (int k = 0; k < 3; k++) {
        sc.physics.wheels[k].motor_torque = motor[k];
        sc.physics.wheels[k].friction = 1e-6;
    }
    nt_fixture_integrator(&sc, NT_METHOD_DOP853, 1e-12, 1e-14);
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s0, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    double dh = 0.0;
    for (int k = 1; k <= 60; k++) {
        ENSURE_OK(nt_sim_advance(sim, (double)k, &s, err), err);
        dh = fmax(dh, nt_fixture_h_drift(&s, &s0));
    }
    double de = s.energy - s0.energy;
    printf("  60 s: |dh|/|h| = %.3g; dE = %.15g J, work = %.15g J (rel diff %.3g)\n", dh, de, s.wheel_work,
           fabs(de - s.wheel_work) / fabs(s.wheel_work));
    ENSURE(dh < 1e-12);
    ENSURE(fabs(s.wheel_work) > 1e-3); /* the test means something: the work is not ~0 */
    ENSURE_REL(de, s.wheel_work, 1e-9);
    ENSURE(s.wheel_count == 3);
    nt_fixture_sim_destroy(sim, m);
}

/* Without motor torques or friction the wheel speeds change only by the hull's motion
 * (Ia (e·omega' + Omega') = 0), h and E are conserved: 1e-12 and 1e-11 relative over 60 s at
 * the default tolerance (1e-13 for the gyrostat; the bounds date from the earlier 1e-10: the
 * wheels' energy is 5e3 times the hull's, so relative energy error is small even though the
 * hull's share moves). */
static void test_free_wheels_conserve_h_and_energy(void)
{
    nt_scenario sc;
    cubesat(&sc);
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s0, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    ENSURE_OK(nt_sim_advance(sim, 60.0, &s, err), err);
    ENSURE(nt_fixture_h_drift(&s, &s0) < 1e-12);
    ENSURE_REL(s.energy, s0.energy, 1e-11);
    /* the absolute axial rate of each wheel, e_k·omega + Omega_k, is conserved */
    for (int k = 0; k < 3; k++)
        ENSURE_NEAR(nt_vec3_get(s.omega, k) + s.wheel_speed[k], nt_vec3_get(s0.omega, k) + s0.wheel_speed[k], 1e-8);
    ENSURE_NEAR(s.wheel_work, 0.0, 0.0);
    nt_fixture_sim_destroy(sim, m);
}

/* One wheel on the symmetry axis of a hull diag(1, 1, 2) spinning at 0.5 rad/s, motor
 * u = 1e-3 N m: omega stays on z and J_eff omega_3' = -u with J_eff = C_hull = 2 (the wheel's
 * axial moment is carried by Omega), so omega_3 = 0.5 - u t / 2 and
 * Omega = Omega_0 + u t (1/Ia + 1/2). Closed form to 1e-11 at t = 10 s. */
static void test_motor_reaction_closed_form(void)
{
    nt_scenario sc;
    nt_scenario_default(&sc);
    sc.physics.body.has_inertia = true;
    sc.physics.body.inertia = nt_mat3_diag(1, 1, 2);
    sc.physics.initial.omega = nt_vec3_make(0, 0, 0.5);
    sc.physics.wheel_count = 1;
    sc.physics.wheels[0].axis = nt_vec3_make(0, 0, 3); /* normalised by the model */
    sc.physics.wheels[0].position = nt_vec3_zero();
    sc.physics.wheels[0].axial_inertia = 0.01;
    sc.physics.wheels[0].transverse_inertia = 0.006; /* a rotor that can exist (axial <= 2 x this); on
                                                      * x and y only, where omega stays 0 */
    sc.physics.wheels[0].speed = 100.0;
    sc.physics.wheels[0].motor_torque = 1e-3;
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s;
    ENSURE_OK(nt_sim_advance(sim, 10.0, &s, err), err);
    ENSURE_NEAR(s.omega.z, 0.5 - 1e-3 * 10.0 / 2.0, 1e-11);
    ENSURE_NEAR(s.omega.x, 0.0, 1e-14);
    ENSURE_NEAR(s.wheel_speed[0], 100.0 + 1e-3 * 10.0 * (1.0 / 0.01 + 0.5), 1e-9);
    /* angle = integral of Omega: Omega_0 t + u (1/Ia + 1/2) t^2 / 2 */
    ENSURE_NEAR(s.wheel_angle[0], 100.0 * 10.0 + 1e-3 * (100.0 + 0.5) * 50.0, 1e-8);
    nt_fixture_sim_destroy(sim, m);
}

/* Dual spin: a prolate hull (A = 10, C = 5 kg m^2) spinning at 1 rad/s about its minor axis
 * with a damper (J = 1 kg m^2, c = 1 N m s) nutates out to a flat spin without a wheel (see
 * test_sim_damper); with a wheel on the spin axis carrying h_w = 20 N m s, well above the
 * (A - C) omega_3 = 5 N m s that the energy-sink argument requires, the nutation decays
 * instead: from 1.2 deg (h now includes h_w) to below 0.5 deg in 600 s, never above its start
 * (+0.1 deg allowed), while without the wheel it grows from 5.2 deg to beyond 80 deg. */
static void run_dual_spin(double hw, double *max_nut, double *end_nut, double *start_nut)
{
    nt_scenario sc;
    nt_scenario_default(&sc);
    sc.physics.body.has_inertia = true;
    sc.physics.body.inertia = nt_mat3_diag(10, 10, 5);
    sc.physics.initial.omega = nt_vec3_make(0.05, 0, 1.0);
    sc.physics.damper.enabled = true;
    sc.physics.damper.inertia = 1.0;
    sc.physics.damper.damping = 1.0;
    if (hw > 0.0) {
        sc.physics.wheel_count = 1;
        sc.physics.wheels[0].axis = nt_vec3_make(0, 0, 1);
        sc.physics.wheels[0].position = nt_vec3_zero();
        sc.physics.wheels[0].mass = 1.0;
        sc.physics.wheels[0].axial_inertia = 0.05;
        sc.physics.wheels[0].transverse_inertia = 0.03;
        sc.physics.wheels[0].speed = hw / 0.05;
    }
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s;
    *max_nut = 0.0;
    for (int k = 0; k <= 600; k++) {
        ENSURE_OK(nt_sim_advance(sim, (double)k, &s, err), err);
        if (k == 0)
            *start_nut = s.nutation;
        *max_nut = fmax(*max_nut, s.nutation);
    }
    *end_nut = s.nutation;
    nt_fixture_sim_destroy(sim, m);
}

static void test_dual_spin_wheel_stabilises_minor_axis_spin(void)
{
    double deg = NT_PI / 180.0, mx, end, start;
    run_dual_spin(0.0, &mx, &end, &start);
    printf("  no wheel: nutation %.2f -> %.2f deg (max %.2f)\n", start / deg, end / deg, mx / deg);
    ENSURE(end > 80.0 * deg);
    run_dual_spin(20.0, &mx, &end, &start);
    printf("  wheel 20 N m s: nutation %.2f -> %.4f deg (max %.2f)\n", start / deg, end / deg, mx / deg);
    ENSURE(end < 0.5 * deg);
    ENSURE(mx < start + 0.1 * deg);
}

int main(void)
{
    RUN(test_internal_torques_conserve_h_and_energy_balances);
    RUN(test_free_wheels_conserve_h_and_energy);
    RUN(test_motor_reaction_closed_form);
    RUN(test_dual_spin_wheel_stabilises_minor_axis_spin);
    return nt_test_finish();
}
