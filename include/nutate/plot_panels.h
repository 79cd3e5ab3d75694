/* nutate — the time-series panels of a simulated run: their columns computed once from a
 * trajectory, and the panels and series built from them for the figure module (plot.h).
 * `nutate plot` and the animation's "view + plots" layout (plot_video.h) both draw these, so a
 * panel looks the same in a paper figure and in a video.
 *
 * Adding a kind: a value of nt_plot_kind and its name and help (the scenario's vocabulary:
 * nutate/view.h, src/scenario/view.c), its row in the table of src/plot/plot_panels.c (axis
 * label, components; a builder of its own for a kind of several panels or several curve kinds,
 * e.g. one panel per axis with the simulation, a closed form and its bounds), and its columns
 * in nt_plot_data_compute. Then `nutate plot --panels NAME` and `[view] plots = NAME` both
 * have it.
 * Owner: the plot module.
 * Threads: any thread, one at a time per nt_plot_data and nt_plot_panel_set. */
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

#define NT_PLOT_MAX_PANELS 8

/* The columns of one run, each `count` long, in the panels' units (deg, rpm). */
typedef struct nt_plot_data {
    int count;
    double *t;                    /* s */
    double *omega[3];             /* rad/s, body frame */
    double *nutation;             /* deg */
    double *h_rel, *e_rel;        /* |h|/|h0| - 1, E/E0 - 1 (NaN when the start is 0) */
    double *h, *e;                /* N m s, J */
    double *wheel[NT_MAX_WHEELS]; /* rpm, relative to the hull */
    double *rpy[3];               /* deg, 1-2-3 from LVLH; a wrap breaks the line (NaN) */
    int wheels;
    bool orbit;
    /* imbalance jitter: the simulated attitude error, the linear-response estimate (any controller)
     * at the simulated wheel angles, the bounds (2-point horizontal lines over the run) */
    bool jitter;
    double *att[3], *lin_omega[3], *lin_att[3];
    double *omega_err[3]; /* rad/s, with jitter: omega relative to the controller's
                                         * reference rate (= omega holding inertially; the LVLH
                                         * frame's rate taken out holding LVLH) */
    double bound_t[2], bound_omega[3][2][2], bound_att[3][2][2]; /* [axis][+/-][point] */
} nt_plot_data;

/* From a trajectory of `sc` (its samples in time order). NT_ERR_NOMEM. */
NT_API nt_result nt_plot_data_compute(const nt_scenario *sc, const nt_trajectory *traj, nt_plot_data *dest,
                                      nt_error *err);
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
