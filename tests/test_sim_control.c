/* The Lyapunov controller: the hull of the 3-wheel cubesat converges to the target attitude
 * from a 40 deg offset and a tumble, the short way, with h conserved (the control is internal). */
#include "nt_test.h"
#include "nutate/sim.h"
#include "sim_fixture.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

static void controlled(nt_scenario *sc, nt_quat start, nt_quat target, double rpm)
{
    nt_fixture_cubesat(sc, rpm);
    sc->physics.initial.attitude = start;
    sc->physics.initial.omega = nt_vec3_make(0.02, -0.03, 0.01);
    sc->physics.control.law = NT_CONTROL_LYAPUNOV;
    sc->physics.control.k_omega = 0.01;
    sc->physics.control.k_q = 0.001;
    sc->physics.control.target = target;
}

/* Error angle between the hull and the target, rad. */
static double error_angle(nt_quat q, nt_quat target)
{
    nt_quat e = nt_quat_mul(nt_quat_conj(target), q);
    return 2.0 * atan2(sqrt(e.x * e.x + e.y * e.y + e.z * e.z), fabs(e.w));
}

/* Linearised, J theta'' = -k_omega theta' - k_q theta / 2: the slowest pole is ~ -0.06 1/s for
 * J ~ 0.03 kg m^2 (the law cancels the wheels' gyroscopic torque, control.c), so after 400 s the error is < 1e-6 rad and |omega| < 1e-7 rad/s (e^-24 of the
 * start, with margin for the wheels' gyroscopic coupling at 5000 rpm); total h stays within
 * 1e-10 relative, since the wheel torques are internal. The error angle must not grow by more
 * than the initial rate can carry it (40 deg + 5 deg) on the way. */
static void test_lyapunov_converges_to_target(void)
{
    nt_quat target = nt_quat_normalize((nt_quat){ 0.9, 0.1, 0.3, -0.2 });
    nt_quat start = nt_quat_mul(target, nt_quat_from_axis_angle(nt_vec3_make(1, -2, 0.5), 40.0 * NT_PI / 180.0));
    double rpms[2] = { 0.0, 5000.0 };
    for (int c = 0; c < 2; c++) {
        nt_scenario sc;
        controlled(&sc, start, target, rpms[c]);
        nt_model *m;
        nt_sim *sim;
        ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
        nt_sample s0, s;
        ENSURE_OK(nt_sim_advance(sim, 0.0, &s0, err), err);
        double worst = 0.0;
        for (int k = 1; k <= 400; k++) {
            ENSURE_OK(nt_sim_advance(sim, (double)k, &s, err), err);
            worst = fmax(worst, error_angle(s.q, target));
        }
        double e = error_angle(s.q, target);
        printf("  wheels at %.0f rpm: error %.3g deg -> %.3g rad, |omega| %.3g rad/s, max %.2f deg\n", rpms[c],
               error_angle(s0.q, target) * 180 / NT_PI, e, nt_vec3_norm(s.omega), worst * 180 / NT_PI);
        ENSURE(e < 1e-6);
        ENSURE(nt_vec3_norm(s.omega) < 1e-7);
        ENSURE(worst < 45.0 * NT_PI / 180.0);
        ENSURE(nt_vec3_norm(nt_vec3_sub(s.h, s0.h)) <= 1e-10 * fmax(nt_vec3_norm(s0.h), 1e-3));
        nt_fixture_sim_destroy(sim, m);
    }
}

/* Starting 170 deg away about one axis, the -q representation of the same attitude must not
 * matter: the hull turns the short way (through 170 deg, not 190) and converges. */
static void test_lyapunov_takes_the_short_way(void)
{
    nt_quat target = nt_quat_identity();
    nt_quat start = nt_quat_from_axis_angle(nt_vec3_make(0, 0, 1), 170.0 * NT_PI / 180.0);
    for (int sign = -1; sign <= 1; sign += 2) {
        nt_scenario sc;
        nt_quat st = { sign * start.w, sign * start.x, sign * start.y, sign * start.z };
        controlled(&sc, st, target, 0.0);
        sc.physics.initial.omega = nt_vec3_zero();
        nt_model *m;
        nt_sim *sim;
        ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, err), err);
        nt_sample s;
        double worst = 0.0;
        for (int k = 1; k <= 400; k++) {
            ENSURE_OK(nt_sim_advance(sim, (double)k, &s, err), err);
            worst = fmax(worst, error_angle(s.q, target));
        }
        ENSURE(error_angle(s.q, target) < 1e-6);
        ENSURE(worst <= 170.0 * NT_PI / 180.0 + 1e-9);
        nt_fixture_sim_destroy(sim, m);
    }
}

int main(void)
{
    RUN(test_lyapunov_converges_to_target);
    RUN(test_lyapunov_takes_the_short_way);
    return nt_test_finish();
}
