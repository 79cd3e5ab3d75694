/* nutate — the time-series panels of a simulated run: which quantities there are (one table of
 * panel kinds), their columns computed once from a trajectory, and the panels and series built
 * from them for the figure module (plot.h). `nutate plot` and the animation's "view + plots"
 * layout (overlay_plots.h) both draw these, so a panel looks the same in a paper figure and in
 * a video.
 *
 * Adding a kind: a value of nt_plot_kind, its row in the table of src/plot/plot_panels.c
 * (name, help, axis label, components; a builder of its own for a kind of several panels or
 * several curve kinds, e.g. one panel per axis with the simulation, a closed form and its
 * bounds), and its columns in nt_plot_data_compute. Then `nutate plot --panels NAME` and
 * `[view] plots = NAME` both have it. */
#ifndef NUTATE_PLOT_PANELS_H
#define NUTATE_PLOT_PANELS_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/plot.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nt_plot_kind {
    NT_PLOT_OMEGA,     /* angular velocity, body frame (rad/s) */
    NT_PLOT_NUTATION,  /* angle between h and the spin axis (deg) */
    NT_PLOT_DRIFT,     /* |h| and energy, relative change from t = 0 */
    NT_PLOT_MOMENTUM,  /* |h| (N m s) */
    NT_PLOT_ENERGY,    /* kinetic energy (J) */
    NT_PLOT_WHEELS,    /* wheel speeds relative to the hull (rpm) */
    NT_PLOT_ATTITUDE,  /* roll, pitch, yaw from LVLH (deg; needs an orbit) */
    NT_PLOT_JITTER,    /* three panels, omega per body axis: simulation, linear approximation,
                        * estimated bound (rad/s; needs wheels: balanced ones give omega alone) */
    NT_PLOT_ATTITUDE_JITTER, /* the same for the small rotation from the nominal attitude (rad;
                              * needs an imbalanced wheel) */
    NT_PLOT_KIND_COUNT
} nt_plot_kind;

#define NT_PLOT_MAX_PANELS 8

NT_API const char *nt_plot_kind_name(nt_plot_kind k);  /* "omega", ... */
NT_API const char *nt_plot_kind_help(nt_plot_kind k);  /* one line, for usage texts and docs */
/* The kind named by the first len bytes of name (also "rpy" for attitude), or -1. */
NT_API int nt_plot_kind_find(const char *name, size_t len);
/* The names, comma-separated, for messages: "omega, nutation, ...". */
NT_API const char *nt_plot_kind_list(void);
/* Whether a scenario has the quantity (wheels need wheels, attitude an orbit). */
NT_API bool nt_plot_kind_applies(nt_plot_kind k, const nt_physics_def *p);

/* The columns of one run, each `count` long, in the panels' units (deg, rpm). */
typedef struct nt_plot_data {
    int count;
    double *t;                          /* s */
    double *omega[3];                   /* rad/s, body frame */
    double *nutation;                   /* deg */
    double *h_rel, *e_rel;              /* |h|/|h0| - 1, E/E0 - 1 (NaN when the start is 0) */
    double *h, *e;                      /* N m s, J */
    double *wheel[NT_MAX_WHEELS];       /* rpm, relative to the hull */
    double *rpy[3];                     /* deg, 1-2-3 from LVLH; a wrap breaks the line (NaN) */
    int wheels;
    bool orbit;
    /* imbalance jitter: the simulated attitude error, the linear-response estimate (any controller)
     * at the simulated wheel angles, the bounds (2-point horizontal lines over the run) */
    bool jitter;
    double *att[3], *lin_omega[3], *lin_att[3];
    double *omega_err[3];               /* rad/s, with jitter: omega relative to the controller's
                                         * reference rate (= omega holding inertially; the LVLH
                                         * frame's rate taken out holding LVLH) */
    double bound_t[2], bound_omega[3][2][2], bound_att[3][2][2]; /* [axis][+/-][point] */
} nt_plot_data;

/* From a trajectory of `sc` (its samples in time order). NT_ERR_NOMEM. */
NT_API nt_result nt_plot_data_compute(const nt_scenario *sc, const nt_trajectory *traj, nt_plot_data *dest, nt_error *err);
NT_API void nt_plot_data_destroy(nt_plot_data *d);

/* Panels and their series for the figure module: one run gives a colour per component; several
 * give a colour per run, components told apart by line style (the legend keys the styles). */
#define NT_PLOT_MAX_SERIES 256

typedef struct nt_plot_panel_set {
    nt_plot_series series[NT_PLOT_MAX_SERIES];
    int series_count;
    nt_plot_panel panels[NT_PLOT_MAX_PANELS];
    int panel_count;
    char labels[NT_PLOT_MAX_SERIES][96];
} nt_plot_panel_set;

/* Builds panels for kinds[0..nk) (at most 8) from runs[0..nruns); a kind no run has gets an
 * empty panel. The set points into runs: keep them alive while it is drawn. */
NT_API void nt_plot_panel_set_build(nt_plot_panel_set *set, const nt_plot_kind *kinds, int nk, const nt_plot_data *runs,
                                    int nruns);

#ifdef __cplusplus
}
#endif
#endif
