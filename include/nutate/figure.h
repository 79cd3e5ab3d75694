/* nutate — figures of simulated scenarios: what `nutate plot` draws, as library calls. Each
 * scenario is simulated at a sample rate fit for its fastest motion, its series go into stacked
 * panels sharing the time axis (nutate/plot_panels.h), several scenarios overlay one colour each
 * with a legend; and the k1-k3 gravity-gradient stability map with scenarios marked.
 *
 *   nt_figure_def def = nt_figure_def_default();
 *   def.scenarios = &sc; def.scenario_count = 1;
 *   nt_figure *fig; nt_figure_create(&def, &fig, &err);      (simulates)
 *   nt_figure_write(fig, "omega.svg", &err); nt_figure_destroy(fig);
 *
 * Owner: the study module.
 * Threads: any thread, one at a time per nt_figure; different ones in parallel. */
#ifndef NUTATE_FIGURE_H
#define NUTATE_FIGURE_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/analytic.h"
#include "nutate/export.h"
#include "nutate/plot.h"
#include "nutate/plot_panels.h"
#include "nutate/result.h"
#include "nutate/scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_FIGURE_MAX_SCENARIOS 64

typedef struct nt_figure_def {
    const nt_scenario *scenarios; /* validated, borrowed until nt_figure_create returns */
    int scenario_count;           /* 1 .. NT_FIGURE_MAX_SCENARIOS */
    const nt_plot_kind *panels;   /* top to bottom; NULL or 0 of them: nt_figure_default_panels */
    int panel_count;              /* at most NT_PLOT_MAX_PANELS */
    double rate;                  /* samples per simulated s; 0: nt_figure_sample_count's rule */
    const char *title;            /* NULL: composite_title, else the scenario's title or name */
    const char *composite_title;  /* a composite's own title, or NULL */
    double width, height;         /* px (PNG) or pt (SVG, PDF); 0: from the other at 16:10, taller
                                    * beyond four panels; both 0: 1600 px (PNG) or 800 pt wide */
} nt_figure_def;

NT_API nt_figure_def nt_figure_def_default(void);

/* Samples for a run of sc at `rate` Hz (> 0), or automatic: 24 a period of the fastest motion
 * (|omega|, each wheel's speed plus |omega| since its imbalance shakes the hull at it, the
 * orbit's mean motion), within 1001..60001; always 2..2000001. */
NT_API int nt_figure_sample_count(const nt_scenario *sc, double rate);
/* Simulates sc with nt_figure_sample_count samples and computes its series. dest is replaced;
 * free it with nt_plot_data_destroy. Errors are prefixed with the scenario's name. */
NT_API nt_result nt_figure_run(const nt_scenario *sc, double rate, nt_plot_data *dest, nt_error *err);
/* The default panels: omega, nutation, drift, then wheels and attitude where a scenario has
 * wheels or an orbit. Returns how many were written to dest (NT_PLOT_MAX_PANELS room). */
NT_API int nt_figure_default_panels(const nt_scenario *scenarios, int n, nt_plot_kind *dest);
/* The index in def->panels (after defaults) of the first panel that no scenario has data for
 * (wheels, an orbit, an imbalanced wheel), or -1 when every panel applies. */
NT_API int nt_figure_missing_panel(const nt_figure_def *def);
/* Before any work: a figure `width` x `height` px (0: that side follows the other at 16:10;
 * both 0: the default) written to path as a PNG (a .png path, any case; SVG and PDF have no
 * pixels) is NT_ERR_INPUT past NT_LIMIT_FRAME_PIXELS (nutate/limits.h). */
NT_API nt_result nt_figure_check_pixels(const char *path, int width, int height, nt_error *err);
/* One scenario's subtitle: name, mass, principal moments, initial rate, integrator. */
NT_API void nt_figure_subtitle(const nt_scenario *sc, char *buf, size_t size);

typedef struct nt_figure nt_figure;

/* Simulates every scenario and lays out the panels, legend, title and size. */
NT_API nt_result nt_figure_create(const nt_figure_def *def, nt_figure **out, nt_error *err);
/* Writes the figure; the extension picks the format (.png, .svg, .pdf). Whole or not at all. */
NT_API nt_result nt_figure_write(const nt_figure *fig, const char *path, nt_error *err);
/* destroy(NULL) does nothing. */
NT_API void nt_figure_destroy(nt_figure *fig);

/* A scenario's point on the stability map: the gravity-gradient analysis of its system inertia
 * in LVLH axes, the body along LVLH (as_flown false: the equilibrium of the linear theory) or at
 * the attitude flown at t = 0 (as `nutate info` reports it). */
NT_API nt_result nt_figure_map_point(const nt_scenario *sc, bool as_flown, nt_gg_analysis *dest, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
