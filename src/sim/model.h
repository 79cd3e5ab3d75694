/* nutate — the simulation model (private to src/sim): the state layout, the constants the
 * right-hand side needs, and the model "kind" that picks the equations.
 *
 * A kind is a pair of functions: rhs (y' = f(t, y), the integrator's callback) and observe
 * (the state -> nt_sample with h, p, energy, nutation...). Two kinds: the gyrostat
 * (gyrostat.c: rigid hull + balanced wheels + damper + orbit + gravity gradient + control) and
 * the imbalanced-wheel model (imbalanced.c: the same with the hull translating about the system
 * CM, 6 + n DOF, the translation eliminated through the CM), chosen in nt_model_create when a
 * wheel has an imbalance. Both use the same state layout. */
#ifndef NT_SIM_MODEL_H
#define NT_SIM_MODEL_H

#include "nutate/massprops.h"
#include "nutate/orbit.h"
#include "nutate/analytic.h"
#include "nutate/sim.h"
#include "ode.h"

#define NT_STATE_MAX (7 + 2 * NT_MAX_WHEELS + 3 + 6 + 2 + 16)

typedef enum nt_model_kind {
    NT_MODEL_GYROSTAT,  /* rigid hull, balanced wheels, damper, orbit, gravity gradient, control */
    NT_MODEL_IMBALANCED /* the same with wheels whose CM and principal axes turn with them (imbalanced.c) */
} nt_model_kind;

/* Offsets of each part of the state vector; -1 when the part is absent. */
typedef struct nt_state_layout {
    int n;           /* state size */
    int q;           /* 4: quaternion body -> inertial, integrated unconstrained */
    int omega;       /* 3: rad/s, hull w.r.t. inertial, body frame */
    int wheel_speed; /* n_w: rad/s, relative to the hull */
    int wheel_angle; /* n_w: rad, relative to the hull (not wrapped) */
    int damper;      /* 3: rad/s, the damper sphere w.r.t. inertial, body components */
    int r, v;        /* 3 + 3: m, m/s, system CM, inertial frame */
    int work;        /* 1: J, integral of sum_k u_k Omega_k (internal wheel torques' work) */
    int loss;        /* 1: J, integral of the damper's dissipation c |omega_s - omega|^2 */
} nt_state_layout;

typedef void (*nt_model_rhs_fn)(double t, const double *y, double *dydt, void *model);
typedef void (*nt_model_observe_fn)(const nt_model *model, double t, const double *y, nt_sample *dest);

struct nt_model {
    nt_model_kind kind;
    nt_physics_def physics; /* what it was built from */
    nt_mass_props mp;       /* whole system about its CM (massprops.c) */
    nt_state_layout lay;
    double y0[NT_STATE_MAX]; /* initial state at t = 0 */
    nt_ode_def ode;          /* integrator settings, defaults applied */
    nt_vec3 spin_axis;       /* unit, body frame */
    nt_model_rhs_fn rhs;
    nt_model_observe_fn observe;

    /* gyrostat constants (gyrostat.c explains each) */
    int nw;
    nt_vec3 wheel_axis[NT_MAX_WHEELS];    /* unit, body frame */
    double wheel_ia[NT_MAX_WHEELS];       /* kg m^2, axial inertia */
    double wheel_friction[NT_MAX_WHEELS]; /* N m s */
    double wheel_motor[NT_MAX_WHEELS];    /* N m, constant motor torque */
    nt_mat3 j_rigid;   /* kg m^2: hull + wheels frozen to it, about the system CM (no damper sphere) */
    nt_mat3 j_eff;     /* j_rigid - sum_k Ia_k e_k e_kᵀ, kg m^2 */
    nt_mat3 j_eff_inv; /* its inverse, 1/(kg m^2) */
    bool has_damper;
    double damper_j; /* kg m^2 */
    double damper_c; /* N m s */
    bool has_orbit, gravity_gradient;
    double mu;                           /* m^3/s^2 */
    bool control;                        /* Lyapunov law through the wheels */
    double k_omega;                      /* N m s */
    double k_q;                          /* N m */
    nt_quat target;                      /* body -> the target frame */
    bool target_lvlh;                    /* the target is held relative to LVLH (control.c) */
    double wheel_pinv[NT_MAX_WHEELS][3]; /* pseudo-inverse of the wheel-axis matrix [e_1 .. e_n] */

    /* imbalanced-wheel constants (imbalanced.c explains each); body frame, origin the hull CM */
    double mass;                       /* kg, hull + wheels */
    double wheel_mass[NT_MAX_WHEELS];  /* kg */
    nt_vec3 wheel_pos[NT_MAX_WHEELS];  /* m, axis point nearest the wheel CM */
    nt_vec3 wheel_a[NT_MAX_WHEELS];    /* unit, the wheel frame's x axis at wheel angle 0 */
    nt_vec3 wheel_b[NT_MAX_WHEELS];    /* unit, e_k x a_k: the wheel frame's y axis at angle 0 */
    double wheel_sigma[NT_MAX_WHEELS]; /* m, CM offset from the axis (static_imbalance / mass) */
    double wheel_d[NT_MAX_WHEELS];     /* kg m^2, J13 in the wheel frame (dynamic_imbalance) */
    nt_vec3 cm0;                       /* m, system CM with every offset mass on its axis */
    nt_mat3 j_hull_o;                  /* kg m^2, hull + balanced wheels about the hull CM (no damper) */
};

static inline nt_vec3 nt_get3(const double *y, int at)
{
    return (nt_vec3){ y[at], y[at + 1], y[at + 2] };
}
static inline void nt_put3(double *y, int at, nt_vec3 v)
{
    y[at] = v.x;
    y[at + 1] = v.y;
    y[at + 2] = v.z;
}

/* gyrostat.c: the parts both kinds share. shared_rhs writes the quaternion's, the damper
 * sphere's and the orbit's derivatives and returns the torque of the sphere and of gravity
 * gradient (with the system inertia j about the CM, body frame) on the hull, N m.
 * shared_observe fills q, omega, t, the damper's part of h and energy, h (inertial), the
 * nutation, the orbit's r, v, p = M v and rpy from h_body (hull + wheels, N m s) and energy. */
/* gyrostat.c: the gravity-gradient torque on the system of inertia j (kg m^2, body) at
 * attitude q and orbital position r (m, inertial), N m, body frame. */
nt_vec3 nt_model_gg_torque(const nt_model *m, nt_quat q, nt_vec3 r, nt_mat3 j);
nt_vec3 nt_model_shared_rhs(const nt_model *m, const double *y, nt_quat q, nt_vec3 w, nt_mat3 j, double *dy);
void nt_model_shared_observe(const nt_model *m, double t, const double *y, nt_vec3 h_body, double energy, nt_sample *s);

void nt_gyrostat_setup(nt_model *m);
void nt_gyrostat_rhs(double t, const double *y, double *dydt, void *model);
void nt_gyrostat_observe(const nt_model *m, double t, const double *y, nt_sample *dest);

/* imbalanced.c */
void nt_imbalanced_setup(nt_model *m);
void nt_imbalanced_rhs(double t, const double *y, double *dydt, void *model);
void nt_imbalanced_observe(const nt_model *m, double t, const double *y, nt_sample *dest);
/* nt_wheel_frame (the wheel frame at angle 0): include/nutate/massprops.h. */
/* analytic_jitter.c: a x = b for a dense n x n row-major a (overwritten), b becomes x; Gaussian
 * elimination with partial pivoting; false when singular. */
bool nt_dense_solve(double *a, double *b, int n);
/* analytic_jitter.c: the step estimate and the phasor total of an estimate whose wheels are set. */
void nt_jitter_step_and_phasor(const nt_physics_def *p, nt_jitter_estimate *e);
/* linear_response.c: the linear-response estimate of p, and (y_steady, may be NULL) the held
 * state it linearises about plus the response's value at t = 0, in the imbalanced model's
 * layout; nt_linear_response_steady writes that into y (the model's layout; initial.omega =
 * steady). */
nt_result nt_linear_response_state(const nt_physics_def *p, nt_jitter_estimate *dest, double *y_steady, nt_error *err);
void nt_linear_response_steady(const nt_model *m, double *y);
/* nt_model_create with the kind forced (tests: the imbalanced model with zero imbalance). */
nt_result nt_model_create_kind(const nt_physics_def *p, nt_model_kind kind, nt_model **out, nt_error *err);

/* control.c: wheel motor torques u (N m, one per wheel) of the Lyapunov law at the state y
 * (its orbit, for lvlh); h is the hull + wheels angular momentum J omega + h_w, body frame,
 * N m s; j the system inertia about the CM (kg m^2, body frame) the gravity gradient uses. */
void nt_control_wheel_torques(const nt_model *m, const double *y, nt_quat q, nt_vec3 omega, nt_vec3 h, nt_mat3 j,
                              double *u);
void nt_control_setup(nt_model *m);

#endif
