/* nutate — a pane: one scenario with its model and trajectory, drawn side by side with others
 * on one time axis, and the one clock of the panes shown together (the scene, the frame, the
 * in-video plots and the study all run on it). Owner: the scenario module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_PANE_H
#define NUTATE_PANE_H

#include "nutate/export.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Any pointer may be NULL where the reader says so (nt_video_clock_of: model and trajectory). */
typedef struct nt_pane {
    const nt_scenario *scenario;
    const nt_model *model;
    const nt_trajectory *trajectory; /* sampled from t = 0; frames at t use samples up to t */
} nt_pane;

/* The animation's time scale: simulated s per video s, `view_time_scale` when positive, else 1
 * up to a minute of simulated time and a 20 s video beyond. */
NT_API double nt_video_time_scale(double duration, double view_time_scale);

/* The one clock of the panes shown together in a video or still: every pane's view, overlay,
 * plots and captions run on it. */
typedef struct nt_video_clock {
    double duration;   /* s of simulated time: the longest pane's */
    double time_scale; /* simulated s per video s, nt_video_time_scale(duration, the first pane's
                         * view.time_scale that is set) */
} nt_video_clock;

/* The clock of panes shown together: the longest pane's duration (its
 * scenario's, or its trajectory's span where the scenario has none) and the time scale of the
 * first pane whose view.time_scale is set, else the automatic one of that duration. The study
 * (nutate/study.h) and nt_frame_render use it, so every pane's view, overlay, plots and
 * captions share one clock however long each pane's own run is. trajectory may be NULL. */
NT_API nt_video_clock nt_video_clock_of(const nt_pane *panes, int count);
/* Frames of a video of the clock at fps frames per second: round(duration / time_scale * fps),
 * at least 1; a double so that callers can check limits before converting. */
NT_API double nt_video_clock_frames(nt_video_clock clock, int fps);

#ifdef __cplusplus
}
#endif
#endif
