/* The viscous spherical damper: |h| kept, energy strictly decreasing by exactly the dissipated
 * work, and Explorer I's flat spin. */
#include "nt_test.h"
#include "nutate/sim.h"
#include "sim_fixture.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

/* A prolate hull (A = 10, C = 5 kg m^2) spun at 1 rad/s about its minor (symmetry) axis with a
 * 5.2 deg wobble and a damper J = 1 kg m^2, c = 1 N m s. */
static void explorer(nt_scenario *sc)
{
    nt_scenario_default(sc);
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = nt_mat3_diag(10, 10, 5);
    sc->physics.initial.omega = nt_vec3_make(0.05, 0, 1.0);
    sc->physics.damper.enabled = true;
    sc->physics.damper.inertia = 1.0;
    sc->physics.damper.damping = 1.0;
}

/* Sampled every second for 600 s at the default tolerance (1e-13 for this model kind; the
 * bounds date from the earlier 1e-10 and hold a fortiori): |h| within 1e-10 relative (~1e-11 then), energy strictly decreasing from sample to sample while it still changes
 * by more than the integration noise (the decrease per second is >= 1e-6 J until the spin is
 * flat; afterwards the check is |dE| below 1e-9 J), and E(0) - E(t) = the dissipated energy to
 * 1e-9 relative. The end state is the flat spin: nutation within 1 deg of 90 deg and
 * E = |h|^2 / (2 A_sys), A_sys = 10 + 1 (the sphere spins with the hull at the end), 1e-6. */
static void test_damper_keeps_h_and_explorer_goes_flat(void)
{
    nt_scenario sc;
    explorer(&sc);
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    /* the system inertia carries the sphere: massprops adds J_d E at the CM */
    ENSURE_NEAR(nt_model_mass_props(m)->inertia.m[0][0], 11.0, 1e-12);
    ENSURE_NEAR(nt_model_mass_props(m)->inertia.m[2][2], 6.0, 1e-12);
    nt_sample s0, prev, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    prev = s0;
    double dh = 0.0;
    int increases = 0;
    for (int k = 1; k <= 600; k++) {
        ENSURE_OK(nt_sim_advance(sim, (double)k, &s, err), err);
        dh = fmax(dh, fabs(nt_vec3_norm(s.h) - nt_vec3_norm(s0.h)) / nt_vec3_norm(s0.h));
        double de = s.energy - prev.energy;
        if (s.nutation < 89.0 * NT_PI / 180.0 ? !(de < 0.0) : !(de < 1e-9))
            increases++;
        prev = s;
    }
    double hn = nt_vec3_norm(s.h);
    printf("  600 s: d|h|/|h| = %.3g, E %.9g -> %.9g J, loss %.9g J, nutation %.4f deg\n", dh, s0.energy, s.energy,
           s.damper_loss, s.nutation * 180.0 / NT_PI);
    ENSURE(dh < 1e-10);
    ENSURE(increases == 0);
    ENSURE_REL(s0.energy - s.energy, s.damper_loss, 1e-9);
    ENSURE_NEAR(s.nutation, NT_PI / 2, 1.0 * NT_PI / 180.0);
    ENSURE_REL(s.energy, hn * hn / (2.0 * 11.0), 1e-6);
    nt_fixture_sim_destroy(sim, m);
}

/* An oblate hull (C > A) spun about its major axis with the same damper: the wobble decays
 * (energy sink on a major-axis spin is stabilising), nutation from 6.2 deg to < 0.1 deg. */
static void test_damper_damps_major_axis_wobble(void)
{
    nt_scenario sc;
    explorer(&sc);
    sc.physics.body.inertia = nt_mat3_diag(5, 5, 10);
    sc.physics.initial.omega = nt_vec3_make(0.2, 0, 1.0);
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    nt_sample s0, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    ENSURE_OK(nt_sim_advance(sim, 600.0, &s, err), err);
    printf("  oblate: nutation %.3f -> %.5f deg\n", s0.nutation * 180 / NT_PI, s.nutation * 180 / NT_PI);
    ENSURE(s0.nutation > 5.0 * NT_PI / 180.0);
    ENSURE(s.nutation < 0.1 * NT_PI / 180.0);
    nt_fixture_sim_destroy(sim, m);
}

int main(void)
{
    RUN(test_damper_keeps_h_and_explorer_goes_flat);
    RUN(test_damper_damps_major_axis_wobble);
    return nt_test_finish();
}
