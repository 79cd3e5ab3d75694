/* Orbit and gravity gradient: two-body motion, the LVLH frame, the pitch libration period and
 * the roll-yaw stability regions (Lagrange, DeBra-Delp) against the linear tests. */
#include "nt_test.h"
#include "nutate/attitude.h"
#include "nutate/sim.h"
#include "sim_fixture.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

static const double deg = NT_PI / 180.0;

static void orbiting(nt_scenario *sc, nt_vec3 moments, nt_vec3 rpy0)
{
    nt_scenario_default(sc);
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = nt_mat3_diag(moments.x, moments.y, moments.z);
    sc->physics.body.mass = 50.0;
    sc->physics.orbit.enabled = true;
    sc->physics.orbit.radius = 7.0e6;
    sc->physics.orbit.gravity_gradient = true;
    sc->physics.initial.frame = NT_FRAME_LVLH;
    sc->physics.initial.omega = nt_vec3_zero();
    nt_euler_seq seq = { 0, 1, 2 };
    sc->physics.initial.attitude = nt_euler_to_quat(seq, rpy0);
}

/* Circular: after one period 2 pi sqrt(r^3/mu) the CM is back to 1e-9 relative, p = M v; an
 * elliptic orbit (e = 0.2, i = 30 deg) reaches apoapsis r_p (1+e)/(1-e) at half its period
 * (1e-9) in the tilted plane. */
static void test_two_body_orbit(void)
{
    nt_scenario sc;
    orbiting(&sc, nt_vec3_make(5, 5, 5), nt_vec3_zero());
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    double period = 2 * NT_PI * sqrt(pow(7.0e6, 3) / sc.physics.orbit.mu);
    nt_sample s0, s;
    ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
    ENSURE(s0.has_orbit);
    ENSURE_OK(nt_sim_advance(sim, period, &s, err), err);
    ENSURE(nt_vec3_norm(nt_vec3_sub(s.r, s0.r)) < 1e-9 * 7.0e6);
    ENSURE_NEAR(s.p.y, 50.0 * s.v.y, 1e-9);
    ENSURE_REL(nt_vec3_norm(s.p), nt_vec3_norm(s0.p), 1e-10); /* |v| at rtol 1e-10 over ~80 steps */
    nt_fixture_sim_destroy(sim, m);

    sc.physics.orbit.eccentricity = 0.2;
    sc.physics.orbit.inclination = 30.0 * deg;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    double a = 7.0e6 / (1.0 - 0.2);
    ENSURE_OK(nt_sim_advance(sim, NT_PI * sqrt(a * a * a / sc.physics.orbit.mu), &s, err), err);
    ENSURE_REL(nt_vec3_norm(s.r), 7.0e6 * 1.2 / 0.8, 1e-9);
    ENSURE_REL(s.r.x, -7.0e6 * 1.2 / 0.8, 1e-9);
    ENSURE_NEAR(s.r.z / s.r.y, 0.0, 1.0); /* at apoapsis r is on -x: the plane shows in v */
    ENSURE_NEAR(atan2(s.v.z, s.v.y), 30.0 * deg - NT_PI, 1e-9);
    nt_fixture_sim_destroy(sim, m);
}

/* An isotropic body (no gravity-gradient torque) started at rest in LVLH on a circular orbit:
 * its inertial rate is the orbit's, which is constant, so it holds LVLH exactly: roll, pitch,
 * yaw stay 0 to 1e-8 rad over an orbit. This pins the LVLH axes and the sign of their rate. */
static void test_lvlh_hold(void)
{
    nt_scenario sc;
    orbiting(&sc, nt_vec3_make(5, 5, 5), nt_vec3_zero());
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    double wc = sqrt(sc.physics.orbit.mu / pow(7.0e6, 3));
    nt_sample s;
    double worst = 0.0;
    for (int k = 0; k <= 60; k++) {
        ENSURE_OK(nt_sim_advance(sim, 100.0 * k, &s, err), err);
        worst = fmax(worst, fmax(fabs(s.rpy.x), fmax(fabs(s.rpy.y), fabs(s.rpy.z))));
    }
    ENSURE(worst < 1e-8);
    /* LVLH axis 2 is the negative orbit normal: the body turns at -wc about its y axis */
    ENSURE_REL(s.omega.y, -wc, 1e-12);
    ENSURE_NEAR(s.omega.x, 0.0, 1e-15);
    nt_fixture_sim_destroy(sim, m);
}

/* Small pitch libration (1 deg) of a body with I1 > I3: period 2 pi / (wc sqrt(3 (I1 - I3)/I2)).
 * Measured between the first and the fifth upward zero crossings of pitch, from samples every
 * 5 s interpolated linearly (a sine's crossing is an inflection point: error ~ (w dt)^3):
 * within 1e-3 (the amplitude's own correction is ~theta0^2/16 = 2e-5). */
static void test_pitch_libration_period(void)
{
    nt_vec3 inertia = { 8, 10, 4 };
    nt_scenario sc;
    orbiting(&sc, inertia, nt_vec3_make(0, 1.0 * deg, 0));
    nt_model *m;
    nt_sim *sim;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
    double wc = sqrt(sc.physics.orbit.mu / pow(7.0e6, 3));
    double expected = 2 * NT_PI / (wc * sqrt(3.0 * (inertia.x - inertia.z) / inertia.y));
    nt_sample s;
    double prev_t = 0.0, prev_p = 1.0 * deg, first = -1.0, last = -1.0;
    int crossings = 0;
    for (int k = 1; crossings < 5 && k < 20000; k++) {
        ENSURE_OK(nt_sim_advance(sim, 5.0 * k, &s, err), err);
        if (prev_p < 0.0 && s.rpy.y >= 0.0) {
            double tc = prev_t + (s.t - prev_t) * (-prev_p) / (s.rpy.y - prev_p);
            if (crossings == 0)
                first = tc;
            last = tc;
            crossings++;
        }
        prev_t = s.t;
        prev_p = s.rpy.y;
        ENSURE(fabs(s.rpy.x) < 1e-6 && fabs(s.rpy.z) < 1e-6); /* pitch decouples */
    }
    double period = (last - first) / 4.0;
    printf("  pitch libration %.6f s, linear theory %.6f s\n", period, expected);
    ENSURE_REL(period, expected, 1e-3);
    nt_fixture_sim_destroy(sim, m);
}

/* Linearised stability about LVLH (docs/physics.md): pitch needs I1 > I3, roll-yaw with
 * k1 = (I2 - I3)/I1, k3 = (I2 - I1)/I3 needs k1 > k3, k1 k3 > 0, 1 + 3k1 + k1k3 > 0 and
 * (1 + 3k1 + k1k3)^2 > 16 k1k3. */
static bool linear_stable(nt_vec3 i)
{
    double k1 = (i.y - i.z) / i.x, k3 = (i.y - i.x) / i.z, b = 1 + 3 * k1 + k1 * k3;
    return i.x > i.z && k1 > k3 && k1 * k3 > 0 && b > 0 && b * b > 16 * k1 * k3;
}

/* From 1 deg in roll, pitch and yaw, at rest in LVLH, for 10 orbits: every angle stays below
 * 30 deg exactly for the inertias the linear test calls stable. The grid has one Lagrange body
 * (k1 > k3 > 0), one DeBra-Delp body (k1 = -0.03, k3 = -0.7), and unstable ones: pitch
 * (I3 > I1), k1 k3 < 0, and both k negative but outside DeBra-Delp (growth ~50x per orbit).
 * The DeBra-Delp point sits well inside its region on purpose: near the region's edge
 * (k1 = -0.05, k3 = -0.95, linearly stable) the 1 deg motion was seen to diverge to 76 deg,
 * since there the linear stability is not backed by a definite energy (the region is only
 * gyroscopically stable) and the nonlinear coupling with pitch drives the roll-yaw modes. */
static void test_gravity_gradient_stability_regions(void)
{
    /* with I2 = 1: I1 = (1 - k3) / (1 - k1 k3), I3 = 1 - k1 I1 */
    double k1dd = -0.03, k3dd = -0.7;
    double i1dd = (1.0 - k3dd) / (1.0 - k1dd * k3dd), i3dd = 1.0 - k1dd * i1dd;
    nt_vec3 grid[5] = { { 8, 10, 4 }, { i1dd, 1.0, i3dd }, { 4, 10, 8 }, { 10, 8, 4 }, { 10, 4, 7 } };
    bool expect[5] = { true, true, false, false, false };
    for (int g = 0; g < 5; g++) {
        ENSURE(linear_stable(grid[g]) == expect[g]); /* the grid covers what it claims */
        nt_scenario sc;
        orbiting(&sc, grid[g], nt_vec3_make(1.0 * deg, 1.0 * deg, 1.0 * deg));
        nt_model *m;
        nt_sim *sim;
        ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
        double period = 2 * NT_PI * sqrt(pow(7.0e6, 3) / sc.physics.orbit.mu);
        nt_sample s;
        double worst = 0.0;
        for (int k = 0; k <= 1000; k++) {
            ENSURE_OK(nt_sim_advance(sim, 10.0 * period * k / 1000.0, &s, err), err);
            worst = fmax(worst, fmax(fabs(s.rpy.x), fmax(fabs(s.rpy.y), fabs(s.rpy.z))));
        }
        double k1 = (grid[g].y - grid[g].z) / grid[g].x, k3 = (grid[g].y - grid[g].x) / grid[g].z;
        printf("  k1 = %6.3f k3 = %6.3f: linear %s, max angle %.2f deg (%ld steps)\n", k1, k3,
               expect[g] ? "stable  " : "unstable", worst / deg, nt_sim_get_stats(sim).steps);
        ENSURE_MSG((worst < 30.0 * deg) == linear_stable(grid[g]), "case %d: max angle %g deg", g, worst / deg);
        nt_fixture_sim_destroy(sim, m);
    }
}

int main(void)
{
    RUN(test_two_body_orbit);
    RUN(test_lvlh_hold);
    RUN(test_pitch_libration_period);
    RUN(test_gravity_gradient_stability_regions);
    return nt_test_finish();
}
