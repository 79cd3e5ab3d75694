/* Scenario builders shared by the sim tests and bench_sim (as box2d's samples, benchmarks and
 * tests share their scene builders): one definition of each body, so a test and the benchmark
 * that times it run the same satellite; and the setup every sim test repeats (integrator
 * setting, model + simulator, the h drift it measures). static inline: each includer uses only
 * some. The checks stay in the tests (these helpers return results, they assert nothing). */
#ifndef NT_SIM_FIXTURE_H
#define NT_SIM_FIXTURE_H

#include "nutate/scenario.h"
#include "nutate/sim.h"

/* The torque-free body of bench/scipy_torque_free.py: a full tensor with products of inertia
 * (kg m^2, body frame), spun about no principal axis: omega (0.3, 1, 0.5) rad/s, body frame. */
static inline nt_mat3 nt_fixture_full_tensor(void)
{
    return (nt_mat3){ { { 2.0, -0.1, -0.2 }, { -0.1, 3.0, 0.15 }, { -0.2, 0.15, 4.0 } } };
}

static inline void nt_fixture_torque_free(nt_scenario *sc)
{
    nt_scenario_default(sc);
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = nt_fixture_full_tensor();
    sc->physics.initial.omega = nt_vec3_make(0.3, 1.0, 0.5);
    sc->physics.initial.attitude = nt_quat_normalize((nt_quat){ 0.9, 0.1, -0.3, 0.2 });
}

/* The 3U cubesat of the paper's Table 1: hull diag(0.027, 0.03, 0.01) kg m^2, 3.2 kg, three
 * 0.119 kg wheels (axial 1.67e-4, transverse 1.0e-4 kg m^2) along the body axes, each 0.03 m
 * out on its own axis, all at `rpm` relative to the hull; omega (0.01, -0.02, 0.03) rad/s. */
static inline void nt_fixture_cubesat(nt_scenario *sc, double rpm)
{
    nt_scenario_default(sc);
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = nt_mat3_diag(0.027, 0.03, 0.01);
    sc->physics.body.mass = 3.2;
    sc->physics.wheel_count = 3;
    for (int k = 0; k < 3; k++) {
        nt_wheel_def *w = &sc->physics.wheels[k];
        w->axis = nt_vec3_make(k == 0, k == 1, k == 2);
        w->position = nt_vec3_scale(w->axis, 0.03);
        w->mass = 0.119;
        w->axial_inertia = 1.67e-4;
        w->transverse_inertia = 1.0e-4;
        w->speed = rpm * 2.0 * NT_PI / 60.0;
    }
    sc->physics.initial.omega = nt_vec3_make(0.01, -0.02, 0.03);
}

/* The cubesat with every wheel imbalanced at the paper's Table 1 values (static 6.7e-7 kg m,
 * dynamic 1.8e-9 kg m^2), phases 0, 120, 240 deg: bench_sim section 5 and
 * bench/scipy_imbalance.py (the same craft in NumPy). */
static inline void nt_fixture_imbalanced_cubesat(nt_scenario *sc, double rpm)
{
    nt_fixture_cubesat(sc, rpm);
    for (int k = 0; k < 3; k++) {
        sc->physics.wheels[k].static_imbalance = 6.7e-7;
        sc->physics.wheels[k].dynamic_imbalance = 1.8e-9;
        sc->physics.wheels[k].phase = 2.0 * NT_PI * k / 3.0;
    }
}

/* An explicit integrator setting: `method` at rtol / atol (relative, absolute: state units). */
static inline void nt_fixture_integrator(nt_scenario *sc, nt_method method, double rtol, double atol)
{
    sc->physics.integrator.method = method;
    sc->physics.integrator.rtol = rtol;
    sc->physics.integrator.atol = atol;
}

/* The model of sc and a simulator of it. On failure both are NULL (what was made is freed) and
 * err says why; the caller checks the result. */
static inline nt_result nt_fixture_sim_create(const nt_scenario *sc, nt_model **m, nt_sim **sim, nt_error *err)
{
    *m = NULL;
    *sim = NULL;
    nt_result r = nt_model_create(&sc->physics, m, err);
    if (r != NT_OK) {
        *m = NULL;
        return r;
    }
    r = nt_sim_create(*m, sim, err);
    if (r != NT_OK) {
        nt_model_destroy(*m);
        *m = NULL;
        *sim = NULL;
    }
    return r;
}

static inline void nt_fixture_sim_destroy(nt_sim *sim, nt_model *m)
{
    nt_sim_destroy(sim);
    nt_model_destroy(m);
}

/* |h - h0| / |h0|: the drift of the inertial angular momentum vector (its direction too). */
static inline double nt_fixture_h_drift(const nt_sample *s, const nt_sample *s0)
{
    return nt_vec3_norm(nt_vec3_sub(s->h, s0->h)) / nt_vec3_norm(s0->h);
}

#endif
