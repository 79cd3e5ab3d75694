/* Scenario builders shared by the sim tests and bench_sim (as box2d's samples, benchmarks and
 * tests share their scene builders): one definition of each body, so a test and the benchmark
 * that times it run the same satellite. static inline: each includer uses only some. */
#ifndef NT_SIM_FIXTURE_H
#define NT_SIM_FIXTURE_H

#include "nutate/scenario.h"

/* The torque-free body of bench/scipy_torque_free.py: a full tensor with products of inertia
 * (kg m^2, body frame), spun about no principal axis: omega (0.3, 1, 0.5) rad/s, body frame. */
static inline nt_mat3 nt_fixture_full_tensor(void)
{
    return (nt_mat3){ { { 2.0, -0.1, -0.2 }, { -0.1, 3.0, 0.15 }, { -0.2, 0.15, 4.0 } } };
}

static inline void nt_fixture_torque_free(nt_scenario *sc)
{
    nt_scenario_default(sc);
    sc->body.has_inertia = true;
    sc->body.inertia = nt_fixture_full_tensor();
    sc->initial.omega = nt_vec3_make(0.3, 1.0, 0.5);
    sc->initial.attitude = nt_quat_normalize((nt_quat){ 0.9, 0.1, -0.3, 0.2 });
}

/* The 3U cubesat of the paper's Table 1: hull diag(0.027, 0.03, 0.01) kg m^2, 3.2 kg, three
 * 0.119 kg wheels (axial 1.67e-4, transverse 1.0e-4 kg m^2) along the body axes, each 0.03 m
 * out on its own axis, all at `rpm` relative to the hull; omega (0.01, -0.02, 0.03) rad/s. */
static inline void nt_fixture_cubesat(nt_scenario *sc, double rpm)
{
    nt_scenario_default(sc);
    sc->body.has_inertia = true;
    sc->body.inertia = nt_mat3_diag(0.027, 0.03, 0.01);
    sc->body.mass = 3.2;
    sc->wheel_count = 3;
    for (int k = 0; k < 3; k++) {
        nt_wheel_def *w = &sc->wheels[k];
        w->axis = nt_vec3_make(k == 0, k == 1, k == 2);
        w->position = nt_vec3_scale(w->axis, 0.03);
        w->mass = 0.119;
        w->axial_inertia = 1.67e-4;
        w->transverse_inertia = 1.0e-4;
        w->speed = rpm * 2.0 * NT_PI / 60.0;
    }
    sc->initial.omega = nt_vec3_make(0.01, -0.02, 0.03);
}

#endif
