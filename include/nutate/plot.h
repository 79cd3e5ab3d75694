/* nutate — publication-quality figures with Cairo: stacked time-series panels sharing one
 * horizontal axis, and the gravity-gradient k1-k3 stability diagram. The caller hands over data
 * (series arrays, labels with units, colours); the module lays out, draws and writes PNG, SVG or
 * PDF (by the path's extension) under a temporary name beside the target, renamed when complete.
 * Text is DejaVu Sans loaded by path, hinting off, so output is reproducible.
 *
 * Labels take a small markup: `_x` or `_{...}` subscript, `^x` or `^{...}` superscript
 * ("ω_x (rad/s)", "×10^{-3}"); `\_` and `\^` are literal characters.
 * Owner: the plot module.
 * Threads: any thread, one at a time per cairo context; fonts load under a lock. */
#ifndef NUTATE_PLOT_H
#define NUTATE_PLOT_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/analytic.h"
#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Output formats (plot_writer.c) ------------------------------------------------------- */

typedef enum nt_plot_format { NT_PLOT_FORMAT_PNG, NT_PLOT_FORMAT_SVG, NT_PLOT_FORMAT_PDF } nt_plot_format;

/* From the extension of `path` (.png .svg .pdf, any case); anything else is NT_ERR_INPUT. */
NT_API nt_result nt_plot_format_from_path(const char *path, nt_plot_format *dest, nt_error *err);

/* ---- Axis ticks (plot_ticks.c) ------------------------------------------------------------ */

#define NT_PLOT_MAX_TICKS 32

typedef struct nt_plot_ticks {
    int count;                        /* ticks inside [lo, hi] */
    double values[NT_PLOT_MAX_TICKS]; /* ascending, exact multiples of step (0 snapped to 0) */
    double step;                      /* 1, 2 or 5 times a power of ten */
    int exponent;                     /* labels show (value - offset) / 10^exponent */
    double offset;                    /* 0 unless the range is narrow far from zero */
    int decimals;                     /* digits after the point in every label */
} nt_plot_ticks;

/* Ticks at the multiples of the smallest 1-2-5 step that puts at most max_count (2..32) of
 * them inside [lo, hi] (e.g. 0..7.3 with 7 -> 0 2 4 6). lo >= hi is widened around lo. Labels
 * use a common power of ten when the ticks are all below 1e-2 or from 1e5 up, and an offset
 * when the range is narrow (step < 1e-4 of its distance from zero). */
NT_API void nt_plot_ticks_compute(double lo, double hi, int max_count, nt_plot_ticks *dest);

/* The label of a tick value in markup (U+2212 minus sign, `decimals` digits). */
NT_API void nt_plot_tick_label(const nt_plot_ticks *t, double value, char *buf, size_t size);

/* The note for the axis end ("×10^{-3}", "+5000", "×10^{-9} + 96.5"), "" when none. */
NT_API void nt_plot_ticks_note(const nt_plot_ticks *t, char *buf, size_t size);

/* The range [lo, hi] a panel shows for data in [min, max]: padded by `pad` of the span on
 * both sides (0.05 typical), zero included when asked, a flat or empty range widened. */
NT_API void nt_plot_axis_range(double min, double max, double pad, bool include_zero, double *lo, double *hi);

/* ---- Styles ------------------------------------------------------------------------------- */

typedef struct nt_plot_rgb {
    double r, g, b;
} nt_plot_rgb; /* 0..1 each */

/* A series colour that stands for the theme's ink (near-black on the light theme, near-white
 * on the dark one): for lines a print figure would draw black, such as the jitter bounds. */
#define NT_PLOT_INK ((nt_plot_rgb){ -1.0, -1.0, -1.0 })

/* The Tableau 10 palette (matplotlib's default cycle), index taken modulo 10. */
NT_API nt_plot_rgb nt_plot_palette(int index);

typedef enum nt_plot_dash { NT_PLOT_SOLID, NT_PLOT_DASHED, NT_PLOT_DOTTED, NT_PLOT_DASHDOT } nt_plot_dash;

/* ---- Time-series figure (plot_figure.c) --------------------------------------------------- */

typedef struct nt_plot_series {
    const char *label; /* legend text (markup); NULL or "": not in the panel's legend */
    const double *x;   /* count values of the shared axis (time, s), ascending */
    const double *y;   /* count values in the panel's unit; a non-finite value breaks the line */
    int count;
    nt_plot_rgb color;
    nt_plot_dash dash;
} nt_plot_series;

typedef struct nt_plot_panel {
    const char *ylabel; /* quantity and unit (markup), e.g. "ω (rad/s)" */
    const nt_plot_series *series;
    int series_count;
    bool include_zero; /* the vertical range includes 0 */
    bool legend;       /* list the labelled series right of the plot area */
    double min_span;   /* the vertical range spans at least this (panel unit; 0: no
                                    * minimum), so integrator noise about a constant stays flat */
} nt_plot_panel;

/* Light: the print figure, dark ink on white. Dark: light ink on a dark background (the
 * animation's), drawn over whatever is there. */
typedef enum nt_plot_theme { NT_PLOT_THEME_LIGHT, NT_PLOT_THEME_DARK } nt_plot_theme;

typedef struct nt_plot_legend_entry {
    const char *label; /* markup */
    nt_plot_rgb color;
    nt_plot_dash dash;
} nt_plot_legend_entry;

typedef struct nt_plot_figure_def {
    const char *title;                  /* top line, bold; NULL: none */
    const char *subtitle;               /* under it, smaller; NULL: none */
    const char *xlabel;                 /* the shared axis, e.g. "time (s)" */
    double x_min, x_max;                /* shared range; x_max <= x_min: the data's */
    const nt_plot_panel *panels;        /* stacked top to bottom */
    int panel_count;                    /* 1..8 */
    const nt_plot_legend_entry *legend; /* figure legend under the title (one per scenario) */
    int legend_count;
    double width, height; /* px for PNG, pt for SVG/PDF; 0: 1600 x 1000 px, 800 x 500 pt */
    nt_plot_theme theme;  /* default light */
    double scale;         /* sizes of the 1600 x 1000 design times this; 0: min(W/1600, H/1000) */
    bool compact;         /* tighter outer margins (a figure inside a video frame) */
} nt_plot_figure_def;

NT_API nt_plot_figure_def nt_plot_figure_def_default(void);
/* The page colour of a figure in either theme (nt_plot_figure_write paints it for the dark one). */
NT_API nt_plot_rgb nt_plot_background(nt_plot_theme theme);

/* Draws and writes the figure to `path` (format by extension). Errors: NT_ERR_INPUT for a bad
 * extension, an unwritable place or a definition without panels; NT_ERR_IO, NT_ERR_NOMEM. */
NT_API nt_result nt_plot_figure_write(const nt_plot_figure_def *def, const char *path, nt_error *err);

/* The same figure drawn in two layers onto a caller's Cairo context (origin at the figure's
 * top-left corner, user units px), for a figure that grows frame by frame: the frame layer
 * (titles, axes, grid, ticks, labels, legends: everything but the series) once, and the data
 * layer (the series up to x_limit and, with `cursor`, a vertical rule at x_limit and a dot on
 * each curve there) per frame, over a copy of the first. nt_plot_figure_write draws the same
 * two layers. */
typedef struct nt_plot_area {
    double x0, y0, x1, y1;     /* a panel's plot area, user units, y0 top */
    double xlo, xhi, ylo, yhi; /* the ranges it maps */
} nt_plot_area;

typedef struct nt_plot_figure_layout {
    int panel_count;
    nt_plot_area panels[8];
    double scale; /* the design scale used */
} nt_plot_figure_layout;

struct _cairo; /* cairo_t */
NT_API nt_result nt_plot_figure_draw_frame(struct _cairo *cr, double width, double height,
                                           const nt_plot_figure_def *def, nt_plot_figure_layout *dest, nt_error *err);
NT_API void nt_plot_figure_draw_data(struct _cairo *cr, double width, double height, const nt_plot_figure_def *def,
                                     const nt_plot_figure_layout *layout, double x_limit, bool cursor);

/* A series' value at x, linear between samples; false outside its range or at a break. */
NT_API bool nt_plot_series_value(const nt_plot_series *s, double x, double *dest);

/* ---- Gravity-gradient stability map (plot_stability_map.c, plot_gg_regions.c) ------------ */

typedef struct nt_plot_map_point {
    const char *label; /* shown beside the dot (markup) */
    double k1, k3;     /* (I2 - I3)/I1, (I2 - I1)/I3 */
} nt_plot_map_point;

typedef struct nt_plot_stability_map_def {
    const char *title; /* NULL: "Gravity-gradient stability (linear theory)" */
    const nt_plot_map_point *points;
    int point_count;
    double width, height; /* px / pt; 0: 1400 x 1000 px, 700 x 500 pt */
} nt_plot_stability_map_def;

NT_API nt_plot_stability_map_def nt_plot_stability_map_def_default(void);

NT_API nt_result nt_plot_stability_map_write(const nt_plot_stability_map_def *def, const char *path, nt_error *err);

/* The region boundaries, exact (used to fill the map, exposed for tests). The DeBra-Delp region
 * is { k1 in (k1*, 0), max(-1, k3_low(k1)) < k3 < k1 } where the discriminant condition
 * (1 + 3 k1 + k1 k3)^2 = 16 k1 k3 gives k3_low = (7 - 3 k1 - 4 sqrt(3 (1 - k1))) / k1 and it
 * meets k3 = k1 at k1* = (sqrt(45) - 7) / 2. */
NT_API double nt_plot_debra_delp_lower(double k1); /* k3_low(k1), for k1 < 0 */
NT_API double nt_plot_debra_delp_corner(void);     /* k1* = -0.1459... */

/* Outline of a stable region inside the square [-1, 1]^2 as a closed polygon (the last vertex
 * joins the first): NT_GG_LAGRANGE (a triangle) or NT_GG_DEBRA_DELP (the discriminant curve
 * sampled at `samples` >= 2 points). xy gets x0 y0 x1 y1 ...; returns the vertex count, or 0
 * for another region or when max_vertices is too small. */
NT_API int nt_plot_gg_region_outline(nt_gg_region region, int samples, double *xy, int max_vertices);

#ifdef __cplusplus
}
#endif
#endif
