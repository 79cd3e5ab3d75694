/* nutate — the figure inside the animation: the "view + plots" layout (the 3-D view with a
 * column of time-series panels beside it, or below it in a tall pane, growing with time, a
 * cursor at the current time) and the captions (events the simulation finds and the
 * scenario's own [caption.N]) faded in and out on the view.
 *
 * The panels are nt_plot_panel_set's (plot_panels.h), drawn by the figure module's two
 * layers (plot.h): the frame layer (axes, ticks, labels, legends) once per size, cached as an
 * opaque image; per frame that image is copied and the curves up to t and the cursor drawn
 * over it. The columns are computed once from the trajectory. Used by nt_frame_render.
 * Owner: the plot module.
 * Threads: any thread, one at a time per nt_plot_video; different ones in parallel. */
#ifndef NUTATE_PLOT_VIDEO_H
#define NUTATE_PLOT_VIDEO_H

#include <stdbool.h>

#include "nutate/events.h"
#include "nutate/export.h"
#include "nutate/overlay.h"
#include "nutate/pane.h"
#include "nutate/plot_panels.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_plot_rect {
    int x, y, width, height;
} nt_plot_rect; /* px, y down */

/* Whether a frame of sc at t needs the run past t: its panels' ranges are the whole run's, and
 * its captions' events may be confirmed later (a flip is one when the spin axis has gone over). */
NT_API bool nt_plot_video_whole_run(const nt_scenario *sc);

/* Splits a pane for a scenario with [view] plots: the plots take the right 40 % of a pane at
 * least 1.2 times as wide as tall, else the bottom 40 %. Without plots the view is the pane
 * and the plots rect is empty, as they are for a pane under 480 x 270 px (the column's text
 * would be too small to read); returns whether there are plots. */
NT_API bool nt_plot_video_split(const nt_scenario *sc, nt_plot_rect pane, nt_plot_rect *view, nt_plot_rect *plots);

/* Caption timing, in video seconds from the event: fade in over 0.3 s, hold, fade out over
 * 0.5 s. An event's caption holds 2 s (gone 2.5 s after it); a [caption.N] holds its
 * `duration` (s simulated), or 3 s of video without one. */
#define NT_CAPTION_FADE_IN 0.3
#define NT_CAPTION_HOLD 2.0
#define NT_CAPTION_HOLD_OWN 3.0
#define NT_CAPTION_FADE_OUT 0.5
/* Opacity 0..1 of an event's caption at t_event (s simulated) at time t (s simulated). */
NT_API double nt_caption_alpha(double t, double t_event, double time_scale);
/* The same for a caption held `hold` s of video from t_event before it fades. */
NT_API double nt_caption_alpha_hold(double t, double t_event, double hold, double time_scale);
/* How long (s of video) the caption of e holds at time_scale (s simulated per video s). 0 for NULL. */
NT_API double nt_caption_hold(const nt_event *e, double time_scale);

typedef struct nt_plot_video nt_plot_video;

/* From a pane's scenario, model and trajectory (kept by pointer: they must outlive it) and the
 * clock of the panes shown with it (the longest duration is the shared time axis). */
NT_API nt_result nt_plot_video_create(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                                      nt_video_clock clock, nt_plot_video **out, nt_error *err);
NT_API void nt_plot_video_destroy(nt_plot_video *v);

/* The panels drawn (the same set `nutate plot --panels` builds for these kinds) and the
 * captions shown (events and the scenario's captions, in time order). */
NT_API const nt_plot_panel_set *nt_plot_video_panels(const nt_plot_video *v);
NT_API const nt_event_list *nt_plot_video_captions(const nt_plot_video *v);

/* Draws the panels into `rect` of the canvas at time t (s). No panels: nothing. */
NT_API nt_result nt_plot_video_draw_plots(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect rect,
                                          double t, nt_error *err);
/* Draws the captions visible at t, centred low in `view` above `bottom` px. */
NT_API nt_result nt_plot_video_draw_captions(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect view,
                                             double bottom, double t, nt_error *err);
/* The same with the header's bottom given (`top`, px below view's top): captions at position
 * top stack down from under it, centred ones from the middle, low ones up from `bottom`. */
NT_API nt_result nt_plot_video_draw_captions_in(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect view,
                                                double top, double bottom, double t, nt_error *err);
/* The boxes (px, canvas) of the captions nt_plot_video_draw_captions_in would draw with the same
 * arguments, at most max into dest, *count of them: the label placer keeps clear of them.
 * NT_ERR_INPUT for NULLs. */
NT_API nt_result nt_plot_video_caption_boxes(nt_plot_video *v, nt_plot_rect view, double top, double bottom, double t,
                                             nt_overlay_box *dest, int max, int *count, nt_error *err);

#ifdef __cplusplus
}
#endif
#endif
