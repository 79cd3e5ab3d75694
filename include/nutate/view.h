/* nutate — how a scenario is shown: the view's settings (nt_view_def) and their vocabulary,
 * the colour themes, the camera placements and the time-series panel kinds, with the names a
 * scenario file and `nutate plot --panels` use. The scenario owns them; scene, overlay and plot
 * read them. Owner: the scenario module.
 * Threads: any thread; the panel names list fills once (pthread_once). */
#ifndef NUTATE_VIEW_H
#define NUTATE_VIEW_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/physics.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The time-series panels a run can show (plot_panels.h builds them). Adding a kind: a value
 * here, its name and help in src/scenario/view.c, its row in src/plot/plot_panels.c. */
typedef enum nt_plot_kind {
    NT_PLOT_OMEGA,           /* angular velocity, body frame (rad/s) */
    NT_PLOT_NUTATION,        /* angle between h and the spin axis (deg) */
    NT_PLOT_DRIFT,           /* |h| and energy, relative change from t = 0 */
    NT_PLOT_MOMENTUM,        /* |h| (N m s) */
    NT_PLOT_ENERGY,          /* kinetic energy (J) */
    NT_PLOT_WHEELS,          /* wheel speeds relative to the hull (rpm) */
    NT_PLOT_ATTITUDE,        /* roll, pitch, yaw from LVLH (deg; needs an orbit) */
    NT_PLOT_JITTER,          /* three panels, omega per body axis: simulation, linear approximation,
                        * estimated bound (rad/s; needs wheels: balanced ones give omega alone) */
    NT_PLOT_ATTITUDE_JITTER, /* the same for the small rotation from the nominal attitude (rad;
                              * needs an imbalanced wheel) */
    NT_PLOT_KIND_COUNT
} nt_plot_kind;

NT_API const char *nt_plot_kind_name(nt_plot_kind k); /* "omega", ... */
NT_API const char *nt_plot_kind_help(nt_plot_kind k); /* one line, for usage texts and docs */
/* The kind named by the first len bytes of name (also "rpy" for attitude), or -1. */
NT_API int nt_plot_kind_find(const char *name, size_t len);
/* The names, comma-separated, for messages: "omega, nutation, ...". */
NT_API const char *nt_plot_kind_list(void);
/* Whether a scenario has the quantity (wheels need wheels, attitude an orbit). */
NT_API bool nt_plot_kind_applies(nt_plot_kind k, const nt_physics_def *p);

/* The colours of a frame: dark (screens) or light (white background, print-safe: slides, papers). */
typedef enum nt_theme { NT_THEME_DARK, NT_THEME_LIGHT } nt_theme;

/* Where the 3-D camera sits (include/nutate/scene.h explains each). AUTO: lvlh for a scenario
 * with an orbit, else inertial. */
typedef enum nt_view_camera {
    NT_VIEW_CAMERA_AUTO,
    NT_VIEW_CAMERA_INERTIAL,
    NT_VIEW_CAMERA_BODY,
    NT_VIEW_CAMERA_MOMENTUM,
    NT_VIEW_CAMERA_LVLH,
    NT_VIEW_CAMERA_ORBIT
} nt_view_camera;

/* How the scenario is shown; zero means "auto" where the comment says so. */
typedef struct nt_view_def {
    bool show_h;            /* angular momentum arrow */
    bool show_omega;        /* angular velocity arrow */
    bool show_axes;         /* body axes */
    bool show_cones;        /* body and space cones (axisymmetric bodies) */
    bool show_trace;        /* traces of the tips of omega and the spin axis */
    bool show_labels;       /* text labels on the arrows */
    double trace_seconds;   /* s of trace kept (0 = auto) */
    double camera_distance; /* m (0 = auto framing) */
    double azimuth;         /* rad, camera around the inertial z axis */
    double elevation;       /* rad, camera above the inertial x-y plane */
    double time_scale;      /* simulated s per video s (0 = auto: 1 up to 60 s, else a 20 s video) */
    double magnify;         /* the hull's attitude deviation from the controller's target is drawn
                           * this many times larger (1: as it is; needs [control] otherwise) */
    int plot_count;         /* time-series panels beside the 3-D view (0: none) */
    nt_plot_kind plots[8];  /* top to bottom */
    nt_theme theme;
    nt_view_camera camera;
    bool show_params;    /* the parameter box (axisymmetric bodies: A, C, n, lambda, phi') */
    bool show_ellipsoid; /* Poinsot: the energy ellipsoid with polhode and separatrix, rolling
                           * on the invariable plane (inertial camera) */
} nt_view_def;

NT_API nt_view_def nt_view_def_default(void);

#ifdef __cplusplus
}
#endif
#endif
