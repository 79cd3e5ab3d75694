/* Axisymmetric closed forms, the spin analysis (docs/interface.md's `info --json` example), and the
 * direct/retrograde thresholds of the solid cylinder and the thin shell. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/scenario.h"

#define DEG (180.0 / NT_PI)

static void example_props(nt_mass_props *mp)
{
    nt_scenario sc;
    memset(&sc, 0, sizeof sc);
    sc.physics.body.shape = NT_SHAPE_AUTO;
    sc.physics.body.mass = 100.0;
    sc.physics.body.has_inertia = true;
    sc.physics.body.inertia = nt_mat3_diag(10, 10, 18);
    nt_system_mass_props(&sc.physics, mp);
}

/* The docs/interface.md example: inertia 10 10 18, omega 0.3 0 2.0. The contract prints 4.76, 8.53,
 * 1.6 and 3.61: the values must round to those digits (half a unit of the last digit). */
static void test_interface_example_spin_numbers(void)
{
    nt_mass_props mp;
    example_props(&mp);
    nt_spin_analysis s;
    nt_spin_analyze(&mp, nt_vec3_make(0.3, 0.0, 2.0), nt_vec3_zero(), &s);
    ENSURE(s.axis_index == 2);
    ENSURE(s.axis.x == 0.0 && s.axis.y == 0.0 && s.axis.z == 1.0);
    ENSURE(s.transverse_equal);
    ENSURE_NEAR(s.transverse_inertia, 10.0, 1e-15);
    ENSURE_NEAR(s.axial_inertia, 18.0, 1e-15);
    ENSURE_NEAR(s.ratio, 1.8, 1e-15);
    ENSURE(s.precession == NT_PRECESSION_RETROGRADE);
    ENSURE(strcmp(nt_precession_name(s.precession), "retrograde") == 0);
    ENSURE_NEAR(s.nutation * DEG, 4.76, 0.005);
    ENSURE_NEAR(s.omega_angle * DEG, 8.53, 0.005);
    ENSURE_NEAR(s.body_rate, 1.6, 0.05);
    ENSURE_NEAR(s.inertial_rate, 3.61, 0.005);
    /* And exactly, from the formulas: tan theta = A w_t/(C n) = 3/36, tan gamma = 0.3/2. */
    ENSURE_NEAR(s.nutation, atan(3.0 / 36.0), 1e-15);
    ENSURE_NEAR(s.omega_angle, atan(0.15), 1e-15);
    ENSURE_REL(s.body_rate, 0.8 * 2.0, 1e-15);
    ENSURE_REL(s.inertial_rate, sqrt(9.0 + 36.0 * 36.0) / 10.0, 1e-15);
    ENSURE_REL(s.h_norm, sqrt(9.0 + 36.0 * 36.0), 1e-15);
    ENSURE_REL(s.energy, 0.5 * (10 * 0.09 + 18 * 4.0), 1e-15);
}

static void test_spin_axis_choice(void)
{
    nt_mass_props mp;
    example_props(&mp);
    int k;
    nt_vec3 a = nt_spin_axis(&mp, nt_vec3_make(2.0, 0.3, 0.1), &k);
    ENSURE(k == 0 && a.x == 1.0);
    /* omega = 0: the largest moment's axis. */
    a = nt_spin_axis(&mp, nt_vec3_zero(), &k);
    ENSURE(k == 2 && a.z == 1.0);
    /* Spinning along -z: the axis points along the spin, so n > 0. */
    a = nt_spin_axis(&mp, nt_vec3_make(0.1, 0.0, -3.0), &k);
    ENSURE(k == 2 && a.z == -1.0);
    nt_spin_analysis s;
    nt_spin_analyze(&mp, nt_vec3_make(0.1, 0.0, -3.0), nt_vec3_zero(), &s);
    ENSURE(s.spin > 0.0);
    ENSURE(s.nutation < 0.1);
    /* Asymmetric: the transverse moment is the mean of the other two and says so. */
    mp.principal_moments = nt_vec3_make(8.0, 12.0, 18.0);
    nt_spin_analyze(&mp, nt_vec3_make(0.3, 0.0, 2.0), nt_vec3_zero(), &s);
    ENSURE(!s.transverse_equal);
    ENSURE_NEAR(s.transverse_inertia, 10.0, 1e-15);
}

/* Kinematic identities the closed forms must satisfy (they are not how they are computed):
 * omega = phi' h/|h| + psi' e_z with psi' = -lambda: n = phi' cos theta - lambda and
 * omega_t = phi' sin theta; the angle between omega and h is the space cone's half-angle. */
static void check_axisym(double a, double c, nt_vec3 w)
{
    nt_axisym_motion m;
    nt_axisym_analyze(a, c, w, &m);
    double scale = fmax(fabs(w.z), 1.0);
    ENSURE_NEAR(m.precession_rate * cos(m.nutation) - m.body_rate, w.z, 1e-13 * scale);
    ENSURE_NEAR(m.precession_rate * sin(m.nutation), m.omega_t, 1e-13 * scale);
    nt_vec3 h = nt_vec3_make(a * w.x, a * w.y, c * w.z);
    ENSURE_NEAR(m.space_cone, nt_vec3_angle(w, h), 1e-13);
    ENSURE_NEAR(m.body_cone, nt_vec3_angle(w, nt_vec3_make(0, 0, 1)), 1e-13);
    ENSURE_NEAR(m.nutation, nt_vec3_angle(h, nt_vec3_make(0, 0, 1)), 1e-13);
    ENSURE_REL(m.h, nt_vec3_norm(h), 1e-15);
    /* Oblate: omega beyond h from the spin direction (gamma > theta); prolate: between them.
     * Spinning against e_z (n < 0) the angles from -e_z are pi minus those from e_z. */
    double g = w.z < 0.0 ? NT_PI - m.gamma : m.gamma;
    double th = w.z < 0.0 ? NT_PI - m.nutation : m.nutation;
    if (c > a)
        ENSURE(g > th && m.type == NT_PRECESSION_RETROGRADE);
    else if (c < a)
        ENSURE(g < th && m.type == NT_PRECESSION_DIRECT);
}

static void test_axisym_closed_forms_consistent(void)
{
    check_axisym(10, 18, nt_vec3_make(0.3, 0.0, 2.0));
    check_axisym(18, 10, nt_vec3_make(0.3, -0.2, 2.0));
    check_axisym(5, 6, nt_vec3_make(-1.0, 0.5, -0.7)); /* spin against e_z */
    check_axisym(5, 1, nt_vec3_make(0.01, 0.02, 4.0));
    nt_axisym_motion m;
    nt_axisym_analyze(4, 4, nt_vec3_make(1, 1, 1), &m);
    ENSURE(m.type == NT_PRECESSION_NONE && m.body_rate == 0.0 && m.space_cone < 1e-15);
}

/* The body rate against Euler's equations for a gyrostat (wheel momentum hw along z):
 * I w' = -w x (I w + h_w), integrated by RK4 at 1e-4 s for 1 s (global error ~1e-16 per unit
 * of rate^5, far below the 1e-9 asserted); the angle of (wx, wy) advances at the body rate. */
static nt_vec3 gyro_rhs(nt_vec3 w, double a, double c, double hw)
{
    nt_vec3 h = nt_vec3_make(a * w.x, a * w.y, c * w.z + hw);
    nt_vec3 t = nt_vec3_neg(nt_vec3_cross(w, h));
    return nt_vec3_make(t.x / a, t.y / a, t.z / c);
}

static void test_body_rate_matches_euler_equations(void)
{
    double a = 10, c = 18, hw = 5.0;
    nt_mass_props mp;
    example_props(&mp);
    nt_vec3 w = nt_vec3_make(0.3, 0.0, 2.0);
    nt_spin_analysis s;
    nt_spin_analyze(&mp, w, nt_vec3_make(0, 0, hw), &s);
    ENSURE_REL(s.body_rate, (8.0 * 2.0 + 5.0) / 10.0, 1e-15);
    double dt = 1e-4;
    int steps = 10000;
    for (int i = 0; i < steps; i++) {
        nt_vec3 k1 = gyro_rhs(w, a, c, hw);
        nt_vec3 k2 = gyro_rhs(nt_vec3_madd(w, k1, dt / 2), a, c, hw);
        nt_vec3 k3 = gyro_rhs(nt_vec3_madd(w, k2, dt / 2), a, c, hw);
        nt_vec3 k4 = gyro_rhs(nt_vec3_madd(w, k3, dt), a, c, hw);
        w = nt_vec3_madd(w, nt_vec3_add(nt_vec3_add(k1, k4), nt_vec3_scale(nt_vec3_add(k2, k3), 2.0)), dt / 6);
    }
    double angle = atan2(w.y, w.x);
    double expect = remainder(s.body_rate * dt * steps, 2.0 * NT_PI);
    ENSURE_NEAR(angle, expect, 1e-9);
}

/* l/r = sqrt(3) (solid) and sqrt(6) (shell) separate retrograde (shorter) from direct. */
static void test_shape_thresholds(void)
{
    double r = 0.8;
    ENSURE_REL(nt_shape_critical_aspect(NT_SHAPE_CYLINDER), sqrt(3.0), 1e-15);
    ENSURE_REL(nt_shape_critical_aspect(NT_SHAPE_SHELL), sqrt(6.0), 1e-15);
    ENSURE(nt_shape_precession(NT_SHAPE_CYLINDER, r, r * (sqrt(3.0) - 0.01)) == NT_PRECESSION_RETROGRADE);
    ENSURE(nt_shape_precession(NT_SHAPE_CYLINDER, r, r * (sqrt(3.0) + 0.01)) == NT_PRECESSION_DIRECT);
    ENSURE(nt_shape_precession(NT_SHAPE_SHELL, r, r * (sqrt(6.0) - 0.01)) == NT_PRECESSION_RETROGRADE);
    ENSURE(nt_shape_precession(NT_SHAPE_SHELL, r, r * (sqrt(6.0) + 0.01)) == NT_PRECESSION_DIRECT);
    /* A solid cylinder between the two thresholds is direct, the shell of it retrograde. */
    ENSURE(nt_shape_precession(NT_SHAPE_CYLINDER, r, 2.0 * r) == NT_PRECESSION_DIRECT);
    ENSURE(nt_shape_precession(NT_SHAPE_SHELL, r, 2.0 * r) == NT_PRECESSION_RETROGRADE);
    ENSURE(nt_shape_precession(NT_SHAPE_SPHERE, r, 0) == NT_PRECESSION_NONE);
    /* The same from the inertia formulas of massprops. */
    nt_mat3 i = nt_inertia_shell(3.0, r, r * (sqrt(6.0) + 0.01));
    ENSURE(nt_precession_from_moments(i.m[0][0], i.m[2][2]) == NT_PRECESSION_DIRECT);
    i = nt_inertia_cylinder(3.0, r, r * (sqrt(3.0) - 0.01));
    ENSURE(nt_precession_from_moments(i.m[0][0], i.m[2][2]) == NT_PRECESSION_RETROGRADE);
}

static void test_wheels_momentum(void)
{
    nt_scenario sc;
    memset(&sc, 0, sizeof sc);
    sc.physics.wheel_count = 2;
    sc.physics.wheels[0].axis = nt_vec3_make(0, 0, 2);
    sc.physics.wheels[0].axial_inertia = 1.67e-4;
    sc.physics.wheels[0].speed = 500.0;
    sc.physics.wheels[1].axis = nt_vec3_make(1, 0, 0);
    sc.physics.wheels[1].axial_inertia = 1e-4;
    sc.physics.wheels[1].speed = -100.0;
    nt_vec3 h = nt_wheels_momentum(&sc.physics);
    ENSURE_REL(h.z, 1.67e-4 * 500.0, 1e-15);
    ENSURE_REL(h.x, -1e-2, 1e-15);
    ENSURE(h.y == 0.0);
}

int main(void)
{
    RUN(test_interface_example_spin_numbers);
    RUN(test_spin_axis_choice);
    RUN(test_axisym_closed_forms_consistent);
    RUN(test_body_rate_matches_euler_equations);
    RUN(test_shape_thresholds);
    RUN(test_wheels_momentum);
    return nt_test_finish();
}
