/* Gravity-gradient linear theory: the k1-k3 region classifier on known points and on each of
 * the four roll-yaw conditions, k1/k3 of a body as flown in LVLH (rotated), and the pitch
 * libration period against a small-amplitude integration of the nonlinear pitch equation. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"

static void test_classify_known_points(void)
{
    nt_gg_conditions c;
    ENSURE(nt_gg_classify(0.5, 0.2, &c) == NT_GG_LAGRANGE);
    ENSURE(c.k1_gt_k3 && c.product_positive && c.linear_positive && c.discriminant_positive);
    ENSURE(strcmp(nt_gg_region_name(NT_GG_LAGRANGE), "lagrange") == 0);
    /* k1 = -0.5, k3 = -0.9: 1 + 3 k1 + k1 k3 = -0.05 < 0, the only failing condition. */
    ENSURE(nt_gg_classify(-0.5, -0.9, &c) == NT_GG_UNSTABLE);
    ENSURE(c.k1_gt_k3 && c.product_positive && !c.linear_positive);
    /* Inside DeBra-Delp: 1 - 0.15 + 0.025 = 0.875, 0.875^2 - 16 * 0.025 = 0.366 > 0. */
    ENSURE(nt_gg_classify(-0.05, -0.5, &c) == NT_GG_DEBRA_DELP);
    ENSURE(c.k1_gt_k3 && c.product_positive && c.linear_positive && c.discriminant_positive);
    ENSURE(strcmp(nt_gg_region_name(NT_GG_DEBRA_DELP), "debra-delp") == 0);
    /* Only the discriminant fails: 1 - 0.6 + 0.12 = 0.52, 0.52^2 - 16 * 0.12 < 0. */
    ENSURE(nt_gg_classify(-0.2, -0.6, &c) == NT_GG_UNSTABLE);
    ENSURE(c.k1_gt_k3 && c.product_positive && c.linear_positive && !c.discriminant_positive);
    /* Only k1 > k3 fails. */
    ENSURE(nt_gg_classify(0.2, 0.5, &c) == NT_GG_UNSTABLE);
    ENSURE(!c.k1_gt_k3 && c.product_positive && c.linear_positive && c.discriminant_positive);
    /* Only k1 k3 > 0 fails. */
    ENSURE(nt_gg_classify(0.5, -0.2, &c) == NT_GG_UNSTABLE);
    ENSURE(c.k1_gt_k3 && !c.product_positive && c.linear_positive && c.discriminant_positive);
    ENSURE(strcmp(nt_gg_region_name(NT_GG_UNSTABLE), "unstable") == 0);
    ENSURE(nt_gg_classify(-0.8, 0.0, NULL) == NT_GG_UNSTABLE);
}

static nt_orbit_def leo(void)
{
    nt_orbit_def o;
    memset(&o, 0, sizeof o);
    o.enabled = true;
    o.radius = 7.0e6;
    o.mu = 3.986004418e14;
    o.gravity_gradient = true;
    return o;
}

static void test_interface_example_gg(void)
{
    nt_orbit_def o = leo();
    nt_gg_analysis g;
    nt_gg_analyze(nt_mat3_diag(10, 10, 18), nt_quat_identity(), &o, &g);
    ENSURE_NEAR(g.k1, -0.8, 1e-15);
    ENSURE_NEAR(g.k3, 0.0, 1e-15);
    ENSURE(!g.pitch_stable && !g.roll_yaw_stable && g.region == NT_GG_UNSTABLE);
    ENSURE(isinf(g.pitch_period));
    ENSURE_REL(g.orbital_rate, sqrt(o.mu / (7.0e6 * 7.0e6 * 7.0e6)), 1e-15);
    ENSURE(!g.elliptic);
}

/* A Lagrange body (I2 largest along the orbit normal, I3 smallest along nadir) whose body axes
 * are not LVLH's: body x (the smallest moment) flown along nadir by a -90 deg pitch. */
static void test_body_as_flown_in_lvlh(void)
{
    nt_orbit_def o = leo();
    nt_gg_analysis g;
    nt_quat q = nt_quat_from_axis_angle(nt_vec3_make(0, 1, 0), -0.5 * NT_PI);
    nt_gg_analyze(nt_mat3_diag(10, 25, 20), q, &o, &g);
    /* In LVLH: I1 = 20, I2 = 25, I3 = 10 (rotation to rounding, 1e-14 of the moments). */
    ENSURE_NEAR(g.moments.x, 20.0, 1e-13);
    ENSURE_NEAR(g.moments.y, 25.0, 1e-13);
    ENSURE_NEAR(g.moments.z, 10.0, 1e-13);
    ENSURE(g.misalignment < 1e-15);
    ENSURE_NEAR(g.k1, 15.0 / 20.0, 1e-13);
    ENSURE_NEAR(g.k3, 5.0 / 10.0, 1e-13);
    ENSURE(g.pitch_stable && g.roll_yaw_stable && g.region == NT_GG_LAGRANGE);
    double wc = sqrt(o.mu / (7.0e6 * 7.0e6 * 7.0e6));
    ENSURE_REL(g.pitch_period, 2.0 * NT_PI / (wc * sqrt(3.0 * 10.0 / 25.0)), 1e-13);
    /* The same body unrotated is not stable in pitch (I1 = 10 < I3 = 20). */
    nt_gg_analyze(nt_mat3_diag(10, 25, 20), nt_quat_identity(), &o, &g);
    ENSURE(!g.pitch_stable && g.region == NT_GG_UNSTABLE);
    /* Tilted 10 deg in yaw: products of inertia appear and are reported. */
    nt_gg_analyze(nt_mat3_diag(20, 25, 10), nt_quat_from_axis_angle(nt_vec3_make(0, 0, 1), 0.17), &o, &g);
    ENSURE(g.misalignment > 0.01);
    /* Elliptic orbit: the mean motion sqrt(mu/a^3), a = r_p/(1 - e). */
    o.eccentricity = 0.1;
    nt_gg_analyze(nt_mat3_diag(20, 25, 10), nt_quat_identity(), &o, &g);
    double a = 7.0e6 / 0.9;
    ENSURE(g.elliptic);
    ENSURE_REL(g.orbital_rate, sqrt(o.mu / (a * a * a)), 1e-15);
}

/* Nonlinear planar pitch about a circular orbit's LVLH: theta'' = -3/2 wc^2 (I1 - I3)/I2
 * sin(2 theta). At 1e-4 rad amplitude the nonlinearity shifts the period by ~theta^2/16 ~ 1e-9;
 * RK4 at 1/2000 of the period errs ~1e-13; zero crossings by linear interpolation between
 * steps that bracket them err ~step^2 theta''' ~ 1e-7 of the period. Asserted to 1e-5. */
static void test_pitch_period_matches_integration(void)
{
    nt_orbit_def o = leo();
    nt_gg_analysis g;
    nt_mat3 inertia = nt_mat3_diag(20, 25, 10);
    nt_gg_analyze(inertia, nt_quat_identity(), &o, &g);
    double wc = g.orbital_rate, k = 1.5 * wc * wc * (20.0 - 10.0) / 25.0;
    double dt = g.pitch_period / 2000.0, th = 1e-4, om = 0.0, t = 0.0;
    double crossings[3];
    int n = 0;
    for (int i = 0; i < 20000 && n < 3; i++) {
        /* RK4 on (theta, theta'). */
        double a1 = om, b1 = -k * sin(2 * th);
        double a2 = om + 0.5 * dt * b1, b2 = -k * sin(2 * (th + 0.5 * dt * a1));
        double a3 = om + 0.5 * dt * b2, b3 = -k * sin(2 * (th + 0.5 * dt * a2));
        double a4 = om + dt * b3, b4 = -k * sin(2 * (th + dt * a3));
        double nth = th + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        double nom = om + dt / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
        if (th > 0.0 && nth <= 0.0)
            crossings[n++] = t + dt * th / (th - nth);
        th = nth;
        om = nom;
        t += dt;
    }
    ENSURE(n == 3);
    ENSURE_REL(crossings[2] - crossings[0], 2.0 * g.pitch_period, 1e-5);
}

int main(void)
{
    RUN(test_classify_known_points);
    RUN(test_interface_example_gg);
    RUN(test_body_as_flown_in_lvlh);
    RUN(test_pitch_period_matches_integration);
    return nt_test_finish();
}
