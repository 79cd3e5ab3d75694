/* nutate — closed-form results the simulation is checked against and `info` reports:
 * torque-free axisymmetric motion (body and space cones, rates, direct or retrograde), the spin
 * analysis of a general body, the torque-free asymmetric body (Jacobi elliptic, Landau &
 * Lifshitz §37) with its polhode and herpolhode, and the linear gravity-gradient stability
 * theory (pitch test, roll-yaw k1-k3 regions). Pure functions, SI units, no I/O.
 * Owner: the sim module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_ANALYTIC_H
#define NUTATE_ANALYTIC_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/massprops.h"
#include "nutate/result.h"
#include "nutate/physics.h"
#include "nutate/sim.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Torque-free axisymmetric body (analytic_axisym.c) ------------------------------------ */

typedef enum nt_precession {
    NT_PRECESSION_NONE,      /* axial = transverse (within 1e-9 relative): omega stays put */
    NT_PRECESSION_DIRECT,    /* axial < transverse (prolate) */
    NT_PRECESSION_RETROGRADE /* axial > transverse (oblate) */
} nt_precession;

/* "none", "direct", "retrograde". */
NT_API const char *nt_precession_name(nt_precession p);

/* From the moments, kg m^2: transverse A, axial C. */
NT_API nt_precession nt_precession_from_moments(double transverse, double axial);

/* Precession type of a homogeneous shape about its z axis: a solid cylinder is retrograde
 * for l/r < sqrt(3), a thin shell for l/r < sqrt(6), a sphere has none; radius, length in m.
 * Box and auto shapes have no axis of their own: NT_PRECESSION_NONE. */
NT_API nt_precession nt_shape_precession(nt_shape shape, double radius, double length);
/* The l/r where that shape's precession changes type: sqrt(3), sqrt(6), or 0 for none. */
NT_API double nt_shape_critical_aspect(nt_shape shape);

/* The motion of a torque-free body with A = B (transverse), C (axial, body z). */
typedef struct nt_axisym_motion {
    double spin;            /* n = omega_z, rad/s (constant) */
    double omega_t;         /* |(omega_x, omega_y)|, rad/s (constant) */
    double body_rate;       /* lambda = (C - A)/A n, rad/s: omega_x + i omega_y turns at it */
    double h;               /* |h|, N m s */
    double precession_rate; /* phi' = |h|/A, rad/s: e_z circles h at it (inertial) */
    double nutation;        /* theta, rad in [0, pi]: angle h to e_z, tan theta = A omega_t/(C n) */
    double gamma;           /* rad in [0, pi]: angle omega to e_z, tan gamma = omega_t / n */
    double body_cone;       /* half-angle of the body cone (omega about e_z) = gamma, rad */
    double space_cone;      /* half-angle of the space cone (omega about h) = |gamma - theta|, rad */
    nt_precession type;
} nt_axisym_motion;

/* a: transverse moment, c: axial moment (kg m^2), omega: rad/s, body frame (axis z). */
NT_API void nt_axisym_analyze(double a, double c, nt_vec3 omega, nt_axisym_motion *dest);

/* ---- Spin analysis of a general body (analytic_spin.c) ------------------------------------ */

/* Unit spin axis, body frame: the system's principal axis nearest omega (rad/s, body frame),
 * signed so that omega . axis >= 0; for omega = 0, the axis of the largest moment. Ties go to
 * the lower principal index. `index` (may be NULL) gets 0..2, the principal moment's. */
NT_API nt_vec3 nt_spin_axis(const nt_mass_props *mp, nt_vec3 omega, int *index);

typedef struct nt_spin_analysis {
    nt_vec3 axis;              /* unit spin axis, body frame (nt_spin_axis) */
    int axis_index;            /* 0..2: which principal moment (ascending) is axial */
    double axial_inertia;      /* C, kg m^2 */
    double transverse_inertia; /* A, kg m^2: the mean of the other two principal moments */
    bool transverse_equal;     /* the other two are equal within 1e-9 relative; when false, A
                                 * is only their mean and the rates below approximate */
    double ratio;              /* C / A */
    nt_precession precession;
    double spin;          /* n = omega . axis, rad/s */
    double omega_t;       /* |omega - n axis|, rad/s */
    nt_vec3 h;            /* N m s, body frame: I omega + wheels' relative momentum */
    double h_norm;        /* |h|, N m s */
    double energy;        /* J, 1/2 omega^T I omega (hull and rigidly-carried parts) */
    double nutation;      /* rad: angle between h and the spin axis */
    double omega_angle;   /* rad: angle between omega and the spin axis */
    double body_rate;     /* rad/s: ((C - A) n + h_w . axis) / A, omega about the axis,
                                 * body frame; h_w . axis = 0 for a rigid body */
    double inertial_rate; /* rad/s: |h| / A, the spin axis about h */
} nt_spin_analysis;

/* mp: the whole system's mass properties; omega: rad/s, body frame; h_wheels: N m s, body
 * frame, the wheels' momentum relative to the hull (sum of J_axial speed axis; zero without
 * wheels). */
NT_API void nt_spin_analyze(const nt_mass_props *mp, nt_vec3 omega, nt_vec3 h_wheels, nt_spin_analysis *dest);

/* Wheels' momentum relative to the hull from the scenario's initial speeds, N m s, body frame. */
NT_API nt_vec3 nt_wheels_momentum(const nt_physics_def *p);

/* ---- Torque-free asymmetric body: Jacobi elliptic solution (analytic_elliptic.c) ---------- */

typedef enum nt_polhode_kind {
    NT_POLHODE_MINOR,      /* h^2 < 2T I2: the polhode circles axis 1 (smallest moment) */
    NT_POLHODE_MAJOR,      /* h^2 > 2T I2: it circles axis 3 (largest moment) */
    NT_POLHODE_SEPARATRIX, /* h^2 = 2T I2 (1e-12 relative): k^2 = 1, no period */
    NT_POLHODE_STEADY      /* omega constant: a sphere-like body, or spin exactly about axis 2 */
} nt_polhode_kind;

NT_API const char *nt_polhode_kind_name(nt_polhode_kind k); /* "minor", "major", "separatrix", "steady" */

/* omega(t) in principal axes (I1 <= I2 <= I3):
 *   omega_a = s_a amp_a cn(u), omega_2 = s_2 amp_2 sn(u), omega_c = s_c amp_c dn(u),
 *   u = rate t + u0, (a, c) = (1, 3) for MAJOR, (3, 1) for MINOR (I1 and I3 swapped). */
typedef struct nt_elliptic_motion {
    double moments[3]; /* I1 <= I2 <= I3, kg m^2 */
    nt_mat3 axes;      /* rows: principal axes in the body frame (identity from invariants) */
    double h2;         /* h^2, N^2 m^2 s^2 */
    double two_t;      /* 2T, J */
    nt_polhode_kind kind;
    int cn_axis, dn_axis; /* 0-based principal indices (a and c above); sn is axis index 1 */
    double k2;            /* parameter m = k^2 of the Jacobi functions, in [0, 1] */
    double quarter;       /* K(k^2), the complete elliptic integral of the first kind */
    double rate;          /* rad/s of the argument u */
    double u0;            /* u at t = 0 */
    double amp[3];        /* rad/s, per principal axis */
    double sign[3];       /* +1 or -1, per principal axis; product +1 */
    double period;        /* s: 4 K / rate, the period of omega(t); INFINITY at the separatrix,
                             * 0 for steady motion */
    nt_vec3 omega0;       /* rad/s, principal axes, the initial omega (steady motion) */
} nt_elliptic_motion;

/* From the moments (kg m^2, any order; sorted ascending) and the invariants h^2 and 2T, with
 * u0 = 0 (omega_2 = 0, omega_a > 0 at t = 0). Errors (NT_ERR_INPUT): moments not positive, or
 * invariants outside 2T I1 <= h^2 <= 2T I3. */
NT_API nt_result nt_elliptic_from_invariants(nt_vec3 moments, double h2, double two_t, nt_elliptic_motion *dest,
                                             nt_error *err);

/* From a body inertia tensor (kg m^2, body frame) and the initial omega (rad/s, body frame):
 * the solution through that state. */
NT_API nt_result nt_elliptic_from_state(nt_mat3 inertia, nt_vec3 omega, nt_elliptic_motion *dest, nt_error *err);

/* omega(t), rad/s, principal axes / body frame; t in s. */
NT_API nt_vec3 nt_elliptic_omega(const nt_elliptic_motion *m, double t);
NT_API nt_vec3 nt_elliptic_omega_body(const nt_elliptic_motion *m, double t);

/* Polhode: `count` points of omega (rad/s, body frame) at t = i period / count, i = 0..count-1
 * (one closed loop). NT_ERR_INPUT at the separatrix (not closed); steady motion repeats the
 * one point. */
NT_API nt_result nt_elliptic_polhode(const nt_elliptic_motion *m, int count, nt_vec3 *points, nt_error *err);

/* Herpolhode: omega (rad/s, inertial frame) at t = i dt, i = 0..count-1, for the body whose
 * attitude at t = 0 is q0 (body to inertial). The attitude follows in closed form except its
 * rotation about h (Euler 3-1-3 about h: phi' = |h| (I1 w1^2 + I2 w2^2)/(I1^2 w1^2 + I2^2 w2^2),
 * L&L §37), integrated by Simpson's rule on `substeps` (>= 2, even) intervals per dt.
 * Optionally returns the attitudes (body to inertial) in `attitudes` (may be NULL). */
NT_API nt_result nt_elliptic_herpolhode(const nt_elliptic_motion *m, nt_quat q0, double dt, int count, int substeps,
                                        nt_vec3 *points, nt_quat *attitudes, nt_error *err);

/* ---- Gravity gradient, linear theory about LVLH (analytic_gg.c) --------------------------- */

typedef enum nt_gg_region {
    NT_GG_UNSTABLE,
    NT_GG_LAGRANGE,  /* k1 > k3 > 0, all four roll-yaw conditions */
    NT_GG_DEBRA_DELP /* k1, k3 < 0, all four roll-yaw conditions */
} nt_gg_region;

NT_API const char *nt_gg_region_name(nt_gg_region r); /* "unstable", "lagrange", "debra-delp" */

/* The roll-yaw conditions: k1 > k3, k1 k3 > 0, 1 + 3 k1 + k1 k3 > 0,
 * (1 + 3 k1 + k1 k3)^2 - 16 k1 k3 > 0 (dimensionless). */
typedef struct nt_gg_conditions {
    bool k1_gt_k3;
    bool product_positive;
    bool linear_positive;
    bool discriminant_positive;
} nt_gg_conditions;

/* Region of (k1, k3) in the stability diagram; `cond` (may be NULL) gets the four tests. Since
 * k1 > k3 is equivalent to I1 > I3 for a real body, a point in either region is also pitch
 * stable. */
NT_API nt_gg_region nt_gg_classify(double k1, double k3, nt_gg_conditions *cond);

typedef struct nt_gg_analysis {
    nt_mat3 inertia_lvlh; /* kg m^2, the system inertia in LVLH axes (1 along-track, 2 negative
                             * orbit normal, 3 nadir) for the body at the given attitude */
    nt_vec3 moments;      /* kg m^2, its diagonal: I1, I2, I3 about the LVLH axes */
    double misalignment;  /* largest |product of inertia| / largest moment: 0 when the body's
                             * principal axes lie along LVLH, as the linear theory assumes */
    double k1, k3;        /* (I2 - I3)/I1, (I2 - I1)/I3 */
    bool pitch_stable;    /* I1 > I3 */
    nt_gg_conditions cond;
    bool roll_yaw_stable; /* all four conditions */
    nt_gg_region region;
    double orbital_rate;    /* rad/s: sqrt(mu / r^3) circular; sqrt(mu / a^3), the mean motion,
                             * a = r_p / (1 - e), for an elliptic orbit (the linear theory is for
                             * circular orbits; the mean motion is its usual stand-in) */
    bool elliptic;          /* orbital_rate is the mean motion of an elliptic orbit */
    double pitch_frequency; /* rad/s: omega_c sqrt(3 (I1 - I3)/I2) when pitch stable, else 0 */
    double pitch_period;    /* s: 2 pi / pitch_frequency; INFINITY when pitch unstable */
} nt_gg_analysis;

/* inertia: kg m^2, body frame; body_to_lvlh: the attitude of the body relative to LVLH
 * (identity: body axes 1, 2, 3 along LVLH's); orbit: its radius, eccentricity and mu. */
NT_API void nt_gg_analyze(nt_mat3 inertia, nt_quat body_to_lvlh, const nt_orbit_def *orbit, nt_gg_analysis *dest);

/* ---- Reaction-wheel imbalance jitter (analytic_jitter.c) ---------------------------------- */

/* true when a wheel of p has a nonzero static or dynamic imbalance (the model is then the
 * imbalanced-wheel one, src/sim/imbalanced.c) */
NT_API bool nt_physics_has_imbalance(const nt_physics_def *p);

/* One wheel's steady-state contribution, the particular solution of the linearised motion
 * forced at its rate: omega_k(t) = omega_re cos(theta_k(t)) - omega_im sin(theta_k(t)), the same
 * for the attitude, theta_k the wheel angle (phase at t = 0). Amplitudes are per body axis. */
typedef struct nt_jitter_part {
    nt_vec3 omega_re, omega_im;       /* rad/s, body axes */
    nt_vec3 attitude_re, attitude_im; /* rad: small rotation vector from the nominal attitude */
    nt_vec3 omega_amplitude;          /* rad/s: |omega_re + i omega_im| per axis */
    nt_vec3 attitude_amplitude;       /* rad, likewise */
} nt_jitter_part;

typedef struct nt_jitter_wheel {
    double rate;           /* rad/s, the forcing frequency (signed wheel speed) */
    nt_jitter_part stat;   /* from the static imbalance alone */
    nt_jitter_part dyn;    /* from the dynamic imbalance alone */
    nt_jitter_part total;  /* both (they share the frequency: phasors add) */
    nt_jitter_part second; /* linear response only: both imbalances' response at
                                        * twice the rate, omega(t) = Re[(re + i im) e^{2 i theta}]
                                        * (second order in the imbalance; zero in the closed form) */
} nt_jitter_wheel;

typedef enum nt_jitter_method {
    NT_JITTER_CLOSED_FORM,    /* the paper's closed forms (analytic_jitter.c) */
    NT_JITTER_LINEAR_RESPONSE /* the model's closed loop linearised (linear_response.c) */
} nt_jitter_method;

/* "closed_form", "linear_response". */
NT_API const char *nt_jitter_method_name(nt_jitter_method m);

typedef struct nt_jitter_estimate {
    bool present;    /* a wheel has an imbalance (else the rest is zero) */
    bool controlled; /* linearised under the Lyapunov law (else a free hull) */
    nt_jitter_method method;
    bool lvlh;                  /* the law holds the target relative to LVLH */
    nt_vec3 omega_amplitude;    /* rad/s per body axis: sum over wheels of their totals
                                        * (wheels at different rates drift in phase: the bound) */
    nt_vec3 attitude_amplitude; /* rad per body axis, likewise */
    nt_vec3 omega_phasor;       /* rad/s per body axis: the phasor total at the wheels'
                                        * actual speeds and phases, the largest |sum_k omega_k(t)|
                                        * over the run (exact for wheels at one rate; else sampled
                                        * at 64 points a revolution of the fastest: within 0.12 %) */
    nt_vec3 attitude_phasor;    /* rad per body axis, likewise */
    int wheel_count;
    nt_jitter_wheel wheels[NT_MAX_WHEELS];
    double step;               /* s, the integrator step the fastest imbalanced wheel
                                        * needs at the model's default tolerance (0: none) */
    double fastest_rpm;        /* rpm of that wheel */
    nt_vec3 mean_acceleration; /* rad/s² body (linear response only): the second-order
                                        * mean of the angular acceleration over the first-order
                                        * motion of every wheel together, where the imbalanced
                                        * wheels turn at one |rate| (else zero) */
    nt_vec3 mean_offset;       /* rad body: the attitude offset the controller settles at
                                        * under that mean while the wheels' phases stay locked
                                        * (zero without an attitude loop) */
} nt_jitter_estimate;

/* The closed-form jitter of p's imbalanced wheels (docs/imbalance.md): the motion linearised
 * about the nominal state (the hull at rest at the controller's target, or at rest without
 * control; wheels at their initial speeds), first order in the imbalances, each wheel's
 * forcing solved as a rotating phasor. The damper, friction, motor torques, the orbit and
 * gravity gradient are left out of the estimate. It exists for inertial holding and the free
 * hull: with control.target_frame = lvlh dest->present is false (the linear response is the
 * estimate there). Errors: NT_ERR_INPUT when the model cannot
 * be built or the linear system is singular (a free hull with a wheel at rest). */
NT_API nt_result nt_jitter_estimate_compute(const nt_physics_def *p, nt_jitter_estimate *dest, nt_error *err);

/* The linear-response estimate (src/sim/linear_response.c, docs/imbalance.md): the model's own
 * closed loop linearised about its held state (the hull at the controller's reference, inertial
 * or LVLH, or at rest without control; the wheels at their speeds), each wheel's imbalance
 * forcing taken from the model at its rate and twice it, through the loop's frequency response.
 * Valid for any controller the model has; for inertial holding it reproduces
 * nt_jitter_estimate_compute to ~1e-7. dest->present is false without an imbalance. Errors:
 * NT_ERR_INPUT for NULL arguments, a model that cannot be built, or a loop singular at a wheel's
 * rate. */
NT_API nt_result nt_jitter_linear_response(const nt_physics_def *p, nt_jitter_estimate *dest, nt_error *err);

/* The linear approximation at time t (s) from the wheel angles theta (rad, one per wheel, as
 * the simulation has them): omega (rad/s, the rate relative to the controller's reference) and
 * attitude (rad), body axes, both harmonics; either may be NULL. */
NT_API void nt_jitter_evaluate(const nt_jitter_estimate *est, const double *theta, nt_vec3 *omega, nt_vec3 *attitude);

/* The attitude the estimate's "attitude" is measured from, as a small rotation vector (rad,
 * body axes): 2 q_e,vec of q_e = nominal* ⊗ q taken the short way, the nominal attitude being
 * the controller's target (or the initial attitude without control). q: body to inertial. */
NT_API nt_vec3 nt_jitter_attitude_error(const nt_physics_def *p, nt_quat q);

/* The same measured from the reference the controller holds at the sample s
 * (nt_control_reference: the target, or the target in the LVLH frame of s's orbit), and the
 * rate relative to it, omega - nt_control_reference_rate (rad/s, body axes). NULL p or s: zero. */
NT_API nt_vec3 nt_jitter_attitude_error_at(const nt_physics_def *p, const nt_sample *s);
NT_API nt_vec3 nt_jitter_omega_error_at(const nt_physics_def *p, const nt_sample *s);

/* The jitter a run shows, measured as the estimate predicts it (src/sim/jitter_fit.c): per
 * body axis of the rate and the attitude relative to the controller's reference
 * (nt_jitter_*_error_at), a least-squares fit over the samples of a slow part (c0 + c1 tau +
 * c2 tau², tau the time scaled to [-1, 1]) and the first harmonic at each wheel rate (imbalanced
 * wheels whose |rate| differs by less than one turn over the samples share one). */
typedef struct nt_jitter_fit {
    nt_vec3 omega_harmonic;        /* rad/s per body axis: the largest |fitted harmonics' sum|
                                        * over the samples (one rate: the modulus) */
    nt_vec3 attitude_harmonic;     /* rad per body axis, likewise */
    nt_vec3 omega_slow;            /* rad/s per body axis: half the range of the slow part over
                                        * the samples (settling, second-order drift) */
    nt_vec3 attitude_slow;         /* rad per body axis, likewise */
    nt_vec3 est_omega_harmonic;    /* rad/s per body axis: the estimate (both harmonics)
                                        * evaluated at the samples' wheel angles, fitted alike */
    nt_vec3 est_attitude_harmonic; /* rad per body axis, likewise */
    nt_vec3 attitude_acceleration; /* rad/s² per body axis: the slow part's curvature 2 c2 /
                                        * (half the window)², its mean angular acceleration;
                                        * compare with nt_jitter_estimate.mean_acceleration */
    int frequencies;               /* the wheel rates fitted (0: no imbalanced wheel turns a
                                        * whole turn over the samples; the harmonics are zero) */
} nt_jitter_fit;

/* Fits samples[0..count) of a run of p (at least 4 samples per unknown, times increasing), and
 * est (nt_jitter_linear_response of p) evaluated at their wheel angles. Errors: NT_ERR_INPUT for
 * NULL arguments, too few samples, or a singular fit. */
NT_API nt_result nt_jitter_fit_harmonics(const nt_physics_def *p, const nt_jitter_estimate *est,
                                         const nt_sample *samples, int count, nt_jitter_fit *dest, nt_error *err);

/* The worst relative difference |measured - estimate| / estimate over the body axes whose
 * estimate is at least 1 % of the largest (0 when the estimate is zero). */
NT_API double nt_jitter_relative_error(nt_vec3 estimate, nt_vec3 measured);

#ifdef __cplusplus
}
#endif
#endif
