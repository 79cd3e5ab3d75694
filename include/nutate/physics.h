/* nutate — the physics of one satellite: its hull, wheels, damper, controller, orbit, start
 * and integrator (nt_physics_def), their defaults and their validation. All that
 * nt_model_create (sim.h) takes; a scenario (scenario.h) holds one. Units in each field's
 * comment. Owner: the sim module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_PHYSICS_H
#define NUTATE_PHYSICS_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_MAX_WHEELS 16

/* The physical ranges nt_physics_validate accepts (docs/scenario.md, "Limits"): far beyond any
 * spacecraft, yet small enough that products like mass x size^2 and the inertia's determinant
 * stay finite in double. */
#define NT_MAX_DURATION 1.0e7 /* s: about four months of simulated time; beyond that, a typo */
#define NT_MAX_MASS 1.0e9     /* kg: the ISS is 4.2e5 kg */
#define NT_MAX_SIZE 1.0e4     /* m: sides, radii, lengths, offsets */
#define NT_MAX_INERTIA 1.0e15 /* kg m^2: any entry of a tensor, any wheel's or damper's moment */

typedef enum nt_shape {
    NT_SHAPE_BOX,      /* size x y z */
    NT_SHAPE_CYLINDER, /* solid, axis along body z: radius, length */
    NT_SHAPE_SHELL,    /* thin-walled cylinder, axis along body z: radius, length */
    NT_SHAPE_SPHERE,   /* radius */
    NT_SHAPE_AUTO      /* no shape given: drawn as the box or cylinder with the given inertia */
} nt_shape;

typedef struct nt_body_def {
    nt_shape shape;
    double radius;    /* m (cylinder, shell, sphere) */
    double length;    /* m (cylinder, shell), along body z */
    nt_vec3 size;     /* m (box: x y z) */
    double mass;      /* kg */
    bool has_inertia; /* true: `inertia` overrides the shape's */
    nt_mat3 inertia;  /* kg m^2, about the hull CM, body frame */
} nt_body_def;

typedef enum nt_frame { NT_FRAME_INERTIAL, NT_FRAME_LVLH } nt_frame;

typedef struct nt_initial_def {
    nt_vec3 omega;    /* rad/s, body frame, relative to `frame` */
    nt_quat attitude; /* body to `frame`, unit (normalised by the parser) */
    nt_frame frame;
    bool has_euler;       /* attitude was given as euler_deg (kept so euler_sequence may follow) */
    nt_vec3 euler;        /* rad, the angles of euler_deg */
    int euler_sequence;   /* e.g. 313, 123 (default 313) */
    bool attitude_target; /* attitude = target: the controller's target, in its target_frame */
    bool omega_steady;    /* omega = steady (needs attitude_target): the linearised steady state the
                         * controller holds with the wheels at speed, the jitter at t = 0 included;
                         * omega and attitude are then set by the model (nt_model_create) */
} nt_initial_def;

typedef struct nt_wheel_def {
    nt_vec3 axis;              /* unit spin axis, body frame */
    nt_vec3 position;          /* m, axis point nearest the wheel CM, from the hull CM, body frame */
    double mass;               /* kg */
    double axial_inertia;      /* kg m^2 */
    double transverse_inertia; /* kg m^2 */
    double speed;              /* rad/s, initial, relative to the hull (speed_rpm in files) */
    double static_imbalance;   /* kg m (mass x CM offset from the axis) */
    double dynamic_imbalance;  /* kg m^2 (J13 in the wheel frame) */
    double phase;              /* rad, initial wheel angle (phase_deg in files) */
    double friction;           /* N m s, viscous friction on the wheel axis (0: none) */
    double motor_torque;       /* N m, constant motor torque on the wheel (added to control) */
    double max_speed;          /* rad/s, the wheel's rated top speed (max_speed_rpm in files; 0:
                                * none): an event marks when |speed| reaches it (events.h) */
} nt_wheel_def;

typedef struct nt_damper_def {
    bool enabled;
    double inertia; /* kg m^2, the sphere's own, at the hull CM */
    double damping; /* N m s */
} nt_damper_def;

typedef enum nt_control_law { NT_CONTROL_NONE, NT_CONTROL_LYAPUNOV } nt_control_law;

typedef struct nt_control_def {
    nt_control_law law;
    double k_omega;        /* N m s */
    double k_q;            /* N m */
    nt_quat target;        /* body to target_frame */
    nt_frame target_frame; /* inertial (default) or lvlh: hold target relative to the orbit's
                            * LVLH frame (needs [orbit]; src/sim/control.c) */
} nt_control_def;

typedef struct nt_orbit_def {
    bool enabled;
    double radius;       /* m, periapsis radius */
    double eccentricity; /* 0 <= e < 1 */
    double inclination;  /* rad */
    double mu;           /* m^3/s^2 */
    bool gravity_gradient;
} nt_orbit_def;

typedef enum nt_method { NT_METHOD_RK4, NT_METHOD_DOPRI5, NT_METHOD_DOP853 } nt_method;

typedef struct nt_integrator_def {
    nt_method method;
    double rtol; /* relative tolerance (adaptive); 0: the model kind's (nt_model_integrator) */
    double atol; /* absolute tolerance (adaptive); 0: the model kind's */
    double step; /* s: fixed step (rk4), max step (adaptive; 0 = none) */
} nt_integrator_def;

/* What the physics needs: one satellite (hull, wheels, damper, controller, orbit), its start,
 * and how long and how it is integrated. nt_model_create builds a model from this alone; a C
 * user fills one from nt_physics_def_default() with designated initialisers:
 *     nt_physics_def p = nt_physics_def_default();
 *     p.body.mass = 4.0;
 *     p.wheels[p.wheel_count++] = (nt_wheel_def){ ... };  (or from nt_wheel_def_default()) */
typedef struct nt_physics_def {
    double duration; /* s of simulated time */
    nt_body_def body;
    nt_initial_def initial;
    int wheel_count;
    nt_wheel_def wheels[NT_MAX_WHEELS];
    nt_damper_def damper;
    nt_control_def control;
    nt_orbit_def orbit;
    nt_integrator_def integrator;
} nt_physics_def;

/* The defaults of the physics' parts, for C users building one with designated initialisers
 * (nt_wheel_def w = nt_wheel_def_default(); w.speed = 500.0;): a 1 kg unit box and a small
 * wheel about body z at rest. The scenario parser starts from the same values. */
NT_API nt_body_def nt_body_def_default(void);
NT_API nt_wheel_def nt_wheel_def_default(void);
/* At rest, identity attitude, inertial frame, Euler sequence 3-1-3. */
NT_API nt_initial_def nt_initial_def_default(void);
/* Off; a 0.2 kg m^2 sphere at 0.05 N m s when enabled. */
NT_API nt_damper_def nt_damper_def_default(void);
/* No law; gains 0.01 N m s and 0.001 N m, identity target, for when the law is set. */
NT_API nt_control_def nt_control_def_default(void);
/* Off; a 7000 km circular equatorial Earth orbit with gravity gradient when enabled. */
NT_API nt_orbit_def nt_orbit_def_default(void);
/* DOP853 at the model kind's tolerances (rtol, atol 0), no maximum step. */
NT_API nt_integrator_def nt_integrator_def_default(void);
/* A 20 s torque-free run of the default body, no wheels, no orbit; DOP853 at the model
 * kind's tolerances (integrator rtol and atol 0). */
NT_API nt_physics_def nt_physics_def_default(void);

/* Checks the physics for sense (positive masses, SPD inertia with the triangle inequality,
 * wheels that fit, loops that can be integrated in NT_SIM_MAX_STEPS, ...). The message starts
 * with the scenario key at fault, then ": " ("body.mass: must be ..."); a scenario's validation
 * (nt_scenario_validate) adds the file and line. nt_model_create runs it. */
NT_API nt_result nt_physics_validate(const nt_physics_def *p, nt_error *err);

NT_API const char *nt_shape_name(nt_shape s);
NT_API const char *nt_method_name(nt_method m);

#ifdef __cplusplus
}
#endif
#endif
