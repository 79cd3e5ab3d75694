/* nutate — the simulation: a model built from the physics of a scenario (nt_physics_def),
 * integrated with dense output so samples land exactly on requested times. No GL, no I/O.
 *
 * Owner: the sim module. Public fields and signatures here are used by scene, cli and bench;
 * extend them, do not rename them.
 * Threads: any thread, one at a time per nt_sim; a built nt_model is read-only and may be
 * shared; the cancel callback is process-wide, set and read under one lock. */
#ifndef NUTATE_SIM_H
#define NUTATE_SIM_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/massprops.h"
#include "nutate/result.h"
#include "nutate/physics.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The state of the whole system at one instant, with the derived quantities of the CSV. */
typedef struct nt_sample {
    double t;        /* s */
    nt_quat q;       /* body to inertial */
    nt_vec3 omega;   /* rad/s, hull relative to inertial, body frame */
    nt_vec3 h;       /* N m s, total angular momentum about the system CM, inertial frame */
    nt_vec3 p;       /* N s, total linear momentum, inertial frame: the sum of every
                               * part's m v (hull, each wheel), = mass x CM velocity */
    double energy;   /* J, kinetic energy relative to the system CM (rotation of every
                               * part, and the translation of the hull and the wheels about it) */
    double nutation; /* rad, angle between h and the spin axis */
    int wheel_count;
    double wheel_speed[NT_MAX_WHEELS]; /* rad/s, relative to the hull */
    double wheel_angle[NT_MAX_WHEELS]; /* rad */
    bool has_orbit;
    nt_vec3 r;          /* m, inertial position of the system CM */
    nt_vec3 v;          /* m/s, inertial velocity of the system CM */
    nt_vec3 rpy;        /* rad, roll pitch yaw: 1-2-3 from LVLH to body */
    double wheel_work;  /* J, work of the wheels' internal torques since t = 0:
                               * integral of sum_k u_k Omega_k (motor, control, friction) */
    double damper_loss; /* J, energy the damper dissipated since t = 0 */
    nt_vec3 hull_cm;    /* m, the hull CM relative to the system CM, inertial frame
                               * (moves with statically imbalanced wheels; else constant in body) */
} nt_sample;

typedef struct nt_model nt_model;

/* Builds the model (mass properties, wheels, damper, orbit, controller) from the physics of a
 * scenario (checked first with nt_physics_validate: NT_ERR_INPUT names the key at fault); the
 * model keeps a copy of p. A wheel with a nonzero static or dynamic
 * imbalance selects the fully coupled imbalanced-wheel model (src/sim/imbalanced.c), else the
 * gyrostat (src/sim/gyrostat.c). */
NT_API nt_result nt_model_create(const nt_physics_def *p, nt_model **out, nt_error *err);
NT_API void nt_model_destroy(nt_model *model);
/* The physics the model was built from (its copy, valid while the model lives). */
NT_API const nt_physics_def *nt_model_physics(const nt_model *model);
NT_API const nt_mass_props *nt_model_mass_props(const nt_model *model);
/* Unit spin axis, body frame: the principal axis nearest the initial omega. */
NT_API nt_vec3 nt_model_spin_axis(const nt_model *model);
/* The integrator settings the model runs with, defaults applied: the physics' method at its
 * rtol / atol, each of them that is 0 replaced by the model kind's: 1e-13 / 1e-15 for the
 * gyrostat (torque-free bodies keep |h| and energy to ~3e-13 over 1000 s), 1e-10 / 1e-12 for
 * the imbalanced-wheel model (its step is set by the wheels' revolution; docs/benchmarks.md). */
NT_API nt_integrator_def nt_model_integrator(const nt_model *model);
/* The sample at t = 0 (the initial state, with its derived quantities). */
NT_API void nt_model_initial_sample(const nt_model *model, nt_sample *dest);

/* The attitude the controller of p holds at the sample s (body to inertial): control.target for
 * target_frame = inertial, q_LVLH(s->r, s->v) ⊗ target for lvlh (src/sim/control.c); the target
 * alone when s has no orbit. NULL p or s: the identity. */
NT_API nt_quat nt_control_reference(const nt_physics_def *p, const nt_sample *s);
/* The rate of that reference, rad/s, body axes of s: zero for inertial holding, the LVLH frame's
 * inertial rate (r x v)/|r|^2 brought into the body for lvlh. NULL p or s: zero. */
NT_API nt_vec3 nt_control_reference_rate(const nt_physics_def *p, const nt_sample *s);

/* The controller's slowest time constant near its reference, s: the slow root of
 * J s² + k_omega s + k_q / 2 = 0 for the largest principal moment J (about 2 k_omega / k_q when
 * overdamped, 2 J / k_omega when not; J / k_omega with k_q = 0). 0 without control or for NULL. */
NT_API double nt_control_transient(const nt_physics_def *p);

typedef struct nt_sim_stats {
    long steps;     /* accepted steps */
    long rejected;  /* rejected steps */
    long rhs_evals; /* right-hand-side evaluations */
} nt_sim_stats;

typedef struct nt_sim nt_sim;

/* The work bound (docs/scenario.md "Limits"): no run takes more than this many integrator
 * steps, and one whose step has fallen so low that finishing would need more is stopped early
 * with NT_ERR_NUMERIC, naming the step, the simulated time and the keys to change. At 1-10 µs
 * a step, the bound is minutes of computing; the presets need 1e2 to 1e4 steps. A fixed
 * step (rk4's, or an adaptive method's max step) that would need more over the duration is
 * refused as bad input by nt_scenario_validate. */
#define NT_SIM_MAX_STEPS 100000000L

/* Cancellation, process-wide (signals are): while should_stop(user) returns true, nt_sim_advance
 * and everything built on it (nt_trajectory_compute) return NT_ERR_INTERRUPTED within one
 * integrator step, a few µs, whatever the integrator is doing; it is asked once a step, so it
 * must be cheap (read a flag a signal handler sets). The command sets it to its signal
 * handler's flag; NULL (the default) turns it off. */
typedef bool (*nt_sim_cancel_fn)(void *user);
NT_API void nt_sim_set_cancel(nt_sim_cancel_fn should_stop, void *user);
/* Whether the function nt_sim_set_cancel set says stop now (false when none is set): for work
 * built on a finished trajectory (the export) to stop as the integration does. */
NT_API bool nt_sim_cancel_requested(void);

NT_API nt_result nt_sim_create(const nt_model *model, nt_sim **out, nt_error *err);
NT_API void nt_sim_destroy(nt_sim *sim);
/* Integrates forward to time t (>= the last time reached) and fills out with the state at t,
 * interpolated by the method's dense output (accurate to the integrator's tolerance); out may
 * be NULL (only advances). */
NT_API nt_result nt_sim_advance(nt_sim *sim, double t, nt_sample *out, nt_error *err);
NT_API nt_sim_stats nt_sim_get_stats(const nt_sim *sim);

/* A run sampled at t_k = k * dt, k = 0 .. count-1. */
typedef struct nt_trajectory {
    int count;
    double dt; /* s */
    nt_sample *samples;
} nt_trajectory;

NT_API nt_result nt_trajectory_compute(const nt_model *model, double dt, int count, nt_trajectory *dest, nt_error *err);
NT_API void nt_trajectory_destroy(nt_trajectory *traj);
/* The state at time t (s): linear interpolation between the bracketing samples (quaternion by
 * normalised lerp on the shorter arc), clamped to the trajectory's span. A NULL or empty
 * trajectory, or a NULL dest, leaves dest as it is. */
NT_API void nt_trajectory_sample_at(const nt_trajectory *traj, double t, nt_sample *dest);

#ifdef __cplusplus
}
#endif
#endif
