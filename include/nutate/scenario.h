/* nutate — the scenario: a validated description of one satellite, its motion's start, and how
 * to show it. Parsed from an INI file (libinih) or a built-in preset, overridden by --set, then
 * validated in a pass of its own. Keys and units: docs/interface.md. */
#ifndef NUTATE_SCENARIO_H
#define NUTATE_SCENARIO_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_MAX_WHEELS 16
#define NT_NAME_MAX 64
#define NT_TEXT_MAX 256
#define NT_PATH_MAX 1024
#define NT_SCENARIO_MAX_BYTES ((size_t)64 << 20) /* a scenario file's size limit (64 MiB) */
#define NT_SCENARIO_MAX_LINE 8190                /* bytes in one line, its end not counted */

typedef enum nt_shape {
    NT_SHAPE_BOX,      /* size x y z */
    NT_SHAPE_CYLINDER, /* solid, axis along body z: radius, length */
    NT_SHAPE_SHELL,    /* thin-walled cylinder, axis along body z: radius, length */
    NT_SHAPE_SPHERE,   /* radius */
    NT_SHAPE_AUTO      /* no shape given: drawn as the box or cylinder with the given inertia */
} nt_shape;

typedef struct nt_body_def {
    nt_shape shape;
    double radius;     /* m (cylinder, shell, sphere) */
    double length;     /* m (cylinder, shell), along body z */
    nt_vec3 size;      /* m (box: x y z) */
    double mass;       /* kg */
    bool has_inertia;  /* true: `inertia` overrides the shape's */
    nt_mat3 inertia;   /* kg m^2, about the hull CM, body frame */
} nt_body_def;

typedef enum nt_frame { NT_FRAME_INERTIAL, NT_FRAME_LVLH } nt_frame;

typedef struct nt_initial_def {
    nt_vec3 omega;     /* rad/s, body frame, relative to `frame` */
    nt_quat attitude;  /* body to `frame`, unit (normalised by the parser) */
    nt_frame frame;
    bool has_euler;    /* attitude was given as euler_deg (kept so euler_sequence may follow) */
    nt_vec3 euler;     /* rad, the angles of euler_deg */
    int euler_sequence; /* e.g. 313, 123 (default 313) */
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
    double inertia;  /* kg m^2, the sphere's own, at the hull CM */
    double damping;  /* N m s */
} nt_damper_def;

typedef enum nt_control_law { NT_CONTROL_NONE, NT_CONTROL_LYAPUNOV } nt_control_law;

typedef struct nt_control_def {
    nt_control_law law;
    double k_omega;  /* N m s */
    double k_q;      /* N m */
    nt_quat target;  /* body to inertial */
} nt_control_def;

typedef struct nt_orbit_def {
    bool enabled;
    double radius;            /* m, periapsis radius */
    double eccentricity;      /* 0 <= e < 1 */
    double inclination;       /* rad */
    double mu;                /* m^3/s^2 */
    bool gravity_gradient;
} nt_orbit_def;

typedef enum nt_method { NT_METHOD_RK4, NT_METHOD_DOPRI5, NT_METHOD_DOP853 } nt_method;

typedef struct nt_integrator_def {
    nt_method method;
    double rtol;   /* relative tolerance (adaptive); 0: the model kind's (nt_model_integrator) */
    double atol;   /* absolute tolerance (adaptive); 0: the model kind's */
    double step;   /* s: fixed step (rk4), max step (adaptive; 0 = none) */
} nt_integrator_def;

/* The colours of a frame: dark (screens) or light (white background, print-safe: slides, papers). */
typedef enum nt_theme { NT_THEME_DARK, NT_THEME_LIGHT } nt_theme;

/* Where the 3-D camera sits (include/nutate/scene.h explains each). AUTO: lvlh for a scenario
 * with an orbit, else inertial. */
typedef enum nt_view_camera {
    NT_VIEW_CAMERA_AUTO, NT_VIEW_CAMERA_INERTIAL, NT_VIEW_CAMERA_BODY, NT_VIEW_CAMERA_MOMENTUM,
    NT_VIEW_CAMERA_LVLH, NT_VIEW_CAMERA_ORBIT
} nt_view_camera;

/* How the scenario is shown; zero means "auto" where the comment says so. */
typedef struct nt_view_def {
    bool show_h;          /* angular momentum arrow */
    bool show_omega;      /* angular velocity arrow */
    bool show_axes;       /* body axes */
    bool show_cones;      /* body and space cones (axisymmetric bodies) */
    bool show_trace;      /* traces of the tips of omega and the spin axis */
    bool show_labels;     /* text labels on the arrows */
    double trace_seconds; /* s of trace kept (0 = auto) */
    double camera_distance; /* m (0 = auto framing) */
    double azimuth;       /* rad, camera around the inertial z axis */
    double elevation;     /* rad, camera above the inertial x-y plane */
    double time_scale;    /* simulated s per video s (0 = auto: 1 up to 60 s, else a 20 s video) */
    double magnify;       /* the hull's attitude deviation from the controller's target is drawn
                           * this many times larger (1: as it is; needs [control] otherwise) */
    int plot_count;       /* time-series panels beside the 3-D view (0: none) */
    int plots[8];         /* nt_plot_kind values (plot_panels.h), top to bottom */
    int theme;            /* nt_theme */
    int camera;           /* nt_view_camera */
    bool show_params;     /* the parameter box (axisymmetric bodies: A, C, n, lambda, phi') */
    bool show_ellipsoid;  /* Poinsot: the energy ellipsoid with polhode and separatrix, rolling
                           * on the invariable plane (inertial camera) */
} nt_view_def;

/* A caption of the scenario's own, shown on the frame from t for a few seconds. */
#define NT_MAX_CAPTIONS 32
/* Where a caption sits in the 3-D view: low (the default), under the title band, or centred. */
typedef enum nt_caption_position { NT_CAPTION_BOTTOM, NT_CAPTION_TOP, NT_CAPTION_CENTER } nt_caption_position;
typedef struct nt_caption_def {
    double t;                /* s of simulated time */
    char text[NT_TEXT_MAX];  /* UTF-8 */
    double duration;         /* s of simulated time it holds before it fades; 0: 3 s of video */
    int position;            /* nt_caption_position */
} nt_caption_def;

/* What the physics needs: one satellite (hull, wheels, damper, controller, orbit), its start,
 * and how long and how it is integrated. nt_model_create builds a model from this alone; a C
 * user fills one from nt_physics_def_default() with designated initialisers:
 *     nt_physics_def p = nt_physics_def_default();
 *     p.body.mass = 4.0;
 *     p.wheels[p.wheel_count++] = (nt_wheel_def){ ... };  (or from nt_wheel_def_default()) */
typedef struct nt_physics_def {
    double duration;                    /* s of simulated time */
    nt_body_def body;
    nt_initial_def initial;
    int wheel_count;
    nt_wheel_def wheels[NT_MAX_WHEELS];
    nt_damper_def damper;
    nt_control_def control;
    nt_orbit_def orbit;
    nt_integrator_def integrator;
} nt_physics_def;

/* Where each key was set, for errors found after parsing. */
typedef struct nt_key_origin {
    char key[NT_NAME_MAX];  /* "section.key", e.g. "body.mass", "wheel.1.axis" */
    int line;               /* 1-based line in `file`, 0 for --set */
} nt_key_origin;

#define NT_MAX_KEYS 256

/* The parse record: where the scenario came from and which keys and sections it set, so that
 * errors found after parsing name "file:line: key", and a file's choices can be told from
 * defaults (a composite's own duration, a figure's theme: src/study/). The physics and the view
 * never read it; a scenario built in C may leave it zero. */
typedef struct nt_scenario_record {
    char file[NT_PATH_MAX];            /* source for messages: path, "preset:NAME" */
    bool shape_given;                  /* [body] shape was set (else inertia-only bodies are AUTO) */
    bool duration_given;               /* [scenario] duration was set */
    bool wheel_defined[NT_MAX_WHEELS]; /* [wheel.N] sections seen */
    bool caption_defined[NT_MAX_CAPTIONS]; /* [caption.N] sections seen */
    int key_count;
    nt_key_origin keys[NT_MAX_KEYS];
} nt_scenario_record;

#define NT_MAX_PANES 8

/* A scenario file: what to simulate (physics), how to show it (view, captions, title), or,
 * for a composite ([scenario] panes = a b ...), which other scenarios to show side by side
 * (it then has no body of its own), and the parse record. */
typedef struct nt_scenario {
    char name[NT_NAME_MAX];          /* preset name or file stem */
    char title[NT_TEXT_MAX];         /* UTF-8 */
    char description[NT_TEXT_MAX];   /* UTF-8 */
    nt_physics_def physics;
    nt_view_def view;
    int caption_count;               /* highest N of the [caption.N] sections */
    nt_caption_def captions[NT_MAX_CAPTIONS];
    int pane_count;                  /* a composite's panes: presets or paths relative to this file */
    char panes[NT_MAX_PANES][NT_PATH_MAX];
    nt_scenario_record record;
} nt_scenario;

/* The defaults of a scenario's parts, for C users building one with designated initialisers
 * (nt_wheel_def w = nt_wheel_def_default(); w.speed = 500.0;): a 1 kg unit box, a small
 * wheel about body z at rest, and the view's usual vectors, trace and camera angles. The
 * parser starts from the same values (nt_scenario_default). */
NT_API nt_body_def nt_body_def_default(void);
NT_API nt_wheel_def nt_wheel_def_default(void);
NT_API nt_view_def nt_view_def_default(void);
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
/* At t = 0 with no text (a caption without text is not shown). */
NT_API nt_caption_def nt_caption_def_default(void);
/* A 20 s torque-free run of the default body, no wheels, no orbit; DOP853 at the model
 * kind's tolerances (integrator rtol and atol 0). */
NT_API nt_physics_def nt_physics_def_default(void);

/* Checks the physics for sense (positive masses, SPD inertia with the triangle inequality,
 * wheels that fit, loops that can be integrated in NT_SIM_MAX_STEPS, ...); the message names
 * the scenario key at fault ("body.mass: must be ..."). nt_model_create runs it. */
NT_API nt_result nt_physics_validate(const nt_physics_def *p, nt_error *err);

/* Defaults for everything (a 20 s torque-free box); call before parsing. */
NT_API void nt_scenario_default(nt_scenario *sc);

/* Parses INI text (UTF-8, optional BOM, LF or CRLF) into sc, on top of its current values.
 * `file` names the source in messages. Errors: NT_ERR_INPUT with "file:line: key: why". */
NT_API nt_result nt_scenario_parse(nt_scenario *sc, const char *file, const char *text, nt_error *err);

/* Loads a scenario from a path or a preset name (a path wins when the file exists; a name with
 * no such preset and no such file is an error). Defaults, parse, no validation. */
NT_API nt_result nt_scenario_load(nt_scenario *sc, const char *path_or_preset, nt_error *err);

/* Applies one "section.key=value" override with the same parsing as the file. */
NT_API nt_result nt_scenario_set(nt_scenario *sc, const char *assignment, nt_error *err);

/* Checks the physics (as nt_physics_validate), the view, the captions and the panels;
 * messages name the file and line where the offending key was set. */
NT_API nt_result nt_scenario_validate(const nt_scenario *sc, nt_error *err);

/* Line where "section.key" was set, 0 when not set or set by --set. */
NT_API int nt_scenario_key_line(const nt_scenario *sc, const char *key);
/* Whether a file or --set gave "section.key" (else it has its default). */
NT_API bool nt_scenario_key_given(const nt_scenario *sc, const char *key);

/* Built-in presets: the files of examples/ compiled in. */
typedef struct nt_preset {
    const char *name;        /* file stem */
    const char *description; /* the `description` key of [scenario] */
    const char *text;        /* the file's text */
} nt_preset;
NT_API int nt_preset_count(void);
NT_API const nt_preset *nt_preset_get(int index);
NT_API const nt_preset *nt_preset_find(const char *name);

NT_API const char *nt_shape_name(nt_shape s);
NT_API const char *nt_method_name(nt_method m);

#ifdef __cplusplus
}
#endif
#endif
